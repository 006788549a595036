/**
 * Statistics of what a {@link ProcessRecorder} holds, per channel: mean, standard deviation, minimum, maximum
 * (those four by the one {@link StreamingStatistics}), the number of slack events (a tension that falls to zero)
 * and the time spent above a limit; and a CSV table of them. (Live statistics are a `StreamingStatistics` sink of
 * the scenario; the spectral statistics of a measured record are `spectralStatistics` in twin/.)
 *
 * Definitions. Samples (tᵢ, xᵢ), i = 0 … n − 1, times ascending:
 * - mean and std are over the samples (population std √(Σ(x − x̄)²/n)); for a uniformly sampled record they are
 *   the time averages.
 * - a slack event is a sample at or below `slackThreshold` (default 0) whose previous sample was above it: a
 *   line that starts slack and stays slack has none, one that goes slack twice has two.
 * - the time above `limit` is the time the straight line between consecutive samples spends above the limit
 *   (exact for a piecewise-linear record), in s.
 */
import { VesselHydroError } from '../errors.js';
import { csvField, csvNumber as fmt } from './csvCells.js';
import type { ProcessRecorder } from './process.js';
import { StreamingStatistics, type ChannelSummary } from './streamingStatistics.js';

/** Options of `channelStatistics` and {@link recorderStatistics}. */
export interface ChannelStatisticsOptions {
  /** Limit for {@link ChannelStatistics.timeAboveLimit} (the channel's unit); default +∞ (no time above). */
  limit?: number;
  /** A sample at or below this value is slack (the channel's unit); default 0. */
  slackThreshold?: number;
}

/** Statistics of one channel of a run (in the channel's unit; times in s): its summary and more. */
export interface ChannelStatistics extends ChannelSummary {
  /** Number of samples. */
  count: number;
  /** Time from the first to the last sample [s]. */
  duration: number;
  /** Number of falls to or below `slackThreshold` from above it. */
  slackEvents: number;
  /** Time above `limit` [s] (linear between samples). */
  timeAboveLimit: number;
  /** The limit used (+∞ when none). */
  limit: number;
}

/**
 * Statistics of one channel from its sample times [s] and values (module-internal: {@link recorderStatistics}
 * is the public form).
 * @throws VesselHydroError `statistics.invalid-input` for arrays of different lengths, no sample, times that go back, or a non-finite value
 */
export function channelStatistics(time: ArrayLike<number>, values: ArrayLike<number>, options: Readonly<ChannelStatisticsOptions> = {}): ChannelStatistics {
  const n = values.length;
  if (time.length !== n) throw new VesselHydroError('statistics.invalid-input', `channelStatistics: ${time.length} times but ${n} values; give one time per value.`, { field: 'values' });
  if (n === 0) throw new VesselHydroError('statistics.invalid-input', 'channelStatistics: no samples.', { field: 'values' });
  const limit = options.limit ?? Infinity;
  const slackThreshold = options.slackThreshold ?? 0;
  if (Number.isNaN(limit) || !Number.isFinite(slackThreshold)) {
    throw new VesselHydroError('statistics.invalid-input', `channelStatistics: limit must be a number (Infinity for none) and slackThreshold finite, got ${limit} and ${slackThreshold}.`, { field: Number.isNaN(limit) ? 'limit' : 'slackThreshold' });
  }
  const summary = new StreamingStatistics(1);
  const sample = [0];
  let slackEvents = 0;
  let timeAboveLimit = 0;
  for (let i = 0; i < n; i++) {
    const t = time[i]!;
    const x = values[i]!;
    if (!Number.isFinite(x)) throw new VesselHydroError('statistics.invalid-input', `channelStatistics: value[${i}] is ${x}; every sample must be finite.`, { field: `values[${i}]` });
    if (!Number.isFinite(t) || (i > 0 && t < time[i - 1]!)) throw new VesselHydroError('statistics.invalid-input', `channelStatistics: time[${i}] = ${t} s is not finite or goes back from ${time[i - 1]} s; times must be ascending.`, { field: `time[${i}]` });
    sample[0] = x;
    summary.record(t, sample);
    if (i === 0) continue;
    const x0 = values[i - 1]!;
    if (x0 > slackThreshold && x <= slackThreshold) slackEvents++;
    timeAboveLimit += timeAbove(t - time[i - 1]!, x0, x, limit);
  }
  return { count: n, duration: time[n - 1]! - time[0]!, mean: summary.mean(0), std: summary.std(0), min: summary.min(0), max: summary.max(0), slackEvents, timeAboveLimit, limit };
}

/** Time [s] the straight line from `x0` to `x1` over `dt` spends above `limit`. */
function timeAbove(dt: number, x0: number, x1: number, limit: number): number {
  if (!(dt > 0) || (x0 <= limit && x1 <= limit)) return 0;
  if (x0 > limit && x1 > limit) return dt;
  return x0 > limit ? (dt * (x0 - limit)) / (x0 - x1) : (dt * (x1 - limit)) / (x1 - x0);
}

/** Statistics of a recorder channel with its name and unit. */
export interface NamedChannelStatistics extends ChannelStatistics {
  /** Channel name. */
  name: string;
  /** Channel unit. */
  unit: string;
}

/** Options of {@link recorderStatistics}. */
export interface RecorderStatisticsOptions {
  /** Limits per channel name (for the time above the limit). */
  limits?: Readonly<Record<string, number>>;
  /** Slack threshold of every channel; default 0. */
  slackThreshold?: number;
  /** Only the samples at or after this time [s] (e.g. after a ramp-up); default all held. */
  from?: number;
  /** Names of the channels to summarise; default all. */
  channels?: readonly string[];
}

/**
 * Statistics of the samples a {@link ProcessRecorder} holds, per channel (in its order, or `channels`' order).
 * @throws VesselHydroError `statistics.invalid-input` for an unknown channel name or no sample after `from`
 */
export function recorderStatistics(recorder: ProcessRecorder, options: Readonly<RecorderStatisticsOptions> = {}): NamedChannelStatistics[] {
  const { time, values } = recorder.toArrays();
  const from = options.from ?? -Infinity;
  let first = 0;
  while (first < time.length && time[first]! < from) first++;
  if (first >= time.length) throw new VesselHydroError('statistics.invalid-input', `recorderStatistics: no sample at or after ${from} s (the recorder holds ${time.length} samples).`, { field: 'from' });
  const names = options.channels ?? recorder.channels.map((c) => c.name);
  return names.map((name) => {
    const index = recorder.channelIndex(name);
    if (index < 0) throw new VesselHydroError('statistics.invalid-input', `recorderStatistics: no channel named '${name}' (channels: ${recorder.channels.map((c) => c.name).join(', ')}).`, { field: 'channels' });
    const limit = options.limits?.[name];
    const stats = channelStatistics(time.slice(first), values[index]!.slice(first), { ...(limit !== undefined && { limit }), ...(options.slackThreshold !== undefined && { slackThreshold: options.slackThreshold }) });
    return { name, unit: recorder.channels[index]!.unit, ...stats };
  });
}

/**
 * A CSV table (RFC 4180) of channel statistics, one row per channel: `channel,unit,samples,duration [s],mean,std,
 * min,max,slack events,limit,time above limit [s]`, numbers with `digits` significant digits (default 10).
 */
export function statisticsToCSV(statistics: readonly NamedChannelStatistics[], digits = 10): string {
  const header = 'channel,unit,samples,duration [s],mean,std,min,max,slack events,limit,time above limit [s]';
  const rows = statistics.map((s) => [csvField(s.name), csvField(s.unit), String(s.count), fmt(s.duration, digits), fmt(s.mean, digits), fmt(s.std, digits), fmt(s.min, digits), fmt(s.max, digits), String(s.slackEvents), fmt(s.limit, digits), fmt(s.timeAboveLimit, digits)].join(','));
  return [header, ...rows].join('\n') + '\n';
}
