/**
 * One cell of a time-domain operability study ("largest hawser tension in 3 h for this Hs, Tp, heading"): a
 * {@link Scenario} advanced headless for a transient and a duration, with the streaming statistics of its channels
 * after the transient. A page that simulates live feeds the same {@link StreamingStatistics} as a sink of its
 * scenario, so both give the same numbers for the same model, step and seed.
 */
import { VesselHydroError } from '../errors.js';
import type { Scenario } from './scenario.js';
import { StreamingStatistics, type ChannelSummary } from './streamingStatistics.js';

/** Options of {@link runTimeDomain}. */
export interface RunTimeDomainOptions {
  /** Simulated time after the transient [s] (e.g. 10 800 for 3 h). */
  duration: number;
  /** Simulated time [s] from the scenario's current time whose samples do not count (ramp-up, start transient); default 0. */
  transient?: number;
  /** Called with the fraction done (0 … 1), about every `progressInterval` simulated seconds and at the end. */
  onProgress?: (fraction: number) => void;
  /** Simulated seconds between progress calls; default 60. */
  progressInterval?: number;
  /** Checked at each progress call; returning true stops the run early (`stopped` in the result). */
  shouldStop?: () => boolean;
}

/** What {@link runTimeDomain} returns. */
export interface TimeDomainRunResult {
  /** Each channel's summary over the samples after the transient, in the order of `scenario.channels`. */
  statistics: ChannelSummary[];
  /** Samples in the statistics (one per clock step after the transient). */
  samples: number;
  /** Simulation time at the end [s]. */
  time: number;
  /** Wall-clock time of the run [ms]. */
  elapsedMs: number;
  /** True when `shouldStop` ended the run early. */
  stopped: boolean;
}

/**
 * Advances `scenario` from its current time by `transient + duration` seconds (whole clock steps) and returns the
 * statistics of its channels sampled at every step after the transient. A model that diverges throws its own error
 * (e.g. the time and DOF at which it did), which propagates.
 * @throws VesselHydroError `simulation.invalid-option` for a duration that is not a positive finite time or a transient that is not a finite time ≥ 0
 */
export function runTimeDomain(scenario: Scenario, options: Readonly<RunTimeDomainOptions>): TimeDomainRunResult {
  const { duration, transient = 0 } = options;
  if (!(duration > 0) || !Number.isFinite(duration)) {
    throw new VesselHydroError('simulation.invalid-option', `runTimeDomain: duration must be a positive time in s, got ${duration}.`, { field: 'duration' });
  }
  if (!(transient >= 0) || !Number.isFinite(transient)) {
    throw new VesselHydroError('simulation.invalid-option', `runTimeDomain: transient must be a time ≥ 0 in s, got ${transient}.`, { field: 'transient' });
  }
  const started = Date.now();
  const step = scenario.clock.fixedStep;
  const statistics = new StreamingStatistics({ channelCount: scenario.channels.length, from: scenario.time + transient });
  const total = Math.round((transient + duration) / step);
  const progressSteps = Math.max(1, Math.round((options.progressInterval ?? 60) / step));
  let stopped = false;
  scenario.addSink(statistics);
  try {
    for (let done = 0; done < total;) {
      const steps = Math.min(progressSteps, total - done);
      scenario.advance(steps * step);
      done += steps;
      if (done < total) {
        options.onProgress?.(done / total);
        if (options.shouldStop?.()) {
          stopped = true;
          break;
        }
      }
    }
  } finally {
    scenario.removeSink(statistics);
  }
  if (!stopped) options.onProgress?.(1);
  return { statistics: statistics.summary(), samples: statistics.count, time: scenario.time, elapsedMs: Date.now() - started, stopped };
}
