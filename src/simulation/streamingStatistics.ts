/**
 * Streaming statistics of a run: the mean, standard deviation, minimum and maximum of every channel, updated one
 * sample at a time as a {@link Sink} of a `Scenario` (a page's live table, one cell of a time-domain operability
 * study). The spectral statistics of a finished record are `spectralStatistics` (twin/); the statistics of what a
 * recorder holds, with slack events and time above a limit, are `recorderStatistics`.
 */
import { VesselHydroError } from '../errors.js';
import type { Sink } from './sink.js';

/** Mean, standard deviation, smallest and largest value of one channel over a run (the channel's units). */
export interface ChannelSummary {
  /** Mean. */
  mean: number;
  /** Population standard deviation √(Σ(x − mean)²/n). */
  std: number;
  /** Smallest sample. */
  min: number;
  /** Largest sample. */
  max: number;
}

/** Options of {@link StreamingStatistics}. */
export interface StreamingStatisticsOptions {
  /** Number of channels (≥ 0), in the order of the values given to {@link StreamingStatistics.record}. */
  channelCount: number;
  /**
   * Time [s] after which samples count (the ramp-up and start transient before it do not): a sample counts when
   * its time is later than `from` (by more than 1e-9 relative, so that round-off does not count the sample at
   * `from` itself). Default −∞: every sample counts.
   */
  from?: number;
}

/**
 * Running mean, standard deviation, minimum and maximum of several channels with Welford's recurrence (Welford
 * 1962, Technometrics 4(3); Knuth, TAOCP vol. 2, 4.2.2), which does not lose the variance to cancellation when the
 * mean is large (a hawser's pretension under a small dynamic part). {@link record} allocates nothing.
 */
export class StreamingStatistics implements Sink {
  /** Number of channels. */
  readonly channelCount: number;
  /** Time after which samples count [s] (−∞: all). */
  readonly from: number;
  /** Samples counted since construction or the last {@link clear}. */
  count = 0;
  private readonly after: number;
  private readonly means: Float64Array;
  private readonly squares: Float64Array;
  private readonly mins: Float64Array;
  private readonly maxs: Float64Array;

  /**
   * Empty statistics of `options.channelCount` channels (or of `options` channels, given as a number).
   * @throws VesselHydroError `simulation.invalid-option` for a channel count that is not a whole number ≥ 0 or a `from` that is NaN
   */
  constructor(options: number | Readonly<StreamingStatisticsOptions>) {
    const { channelCount, from = -Infinity } = typeof options === 'number' ? { channelCount: options } : options;
    if (!Number.isInteger(channelCount) || channelCount < 0) {
      throw new VesselHydroError('simulation.invalid-option', `StreamingStatistics: channelCount must be a whole number ≥ 0, got ${channelCount}.`, { field: 'channelCount' });
    }
    if (Number.isNaN(from)) throw new VesselHydroError('simulation.invalid-option', 'StreamingStatistics: from must be a time in s (or -Infinity), got NaN.', { field: 'from' });
    this.channelCount = channelCount;
    this.from = from;
    this.after = Number.isFinite(from) ? from + 1e-9 * Math.max(1, Math.abs(from)) : from;
    this.means = new Float64Array(channelCount);
    this.squares = new Float64Array(channelCount);
    this.mins = new Float64Array(channelCount).fill(Infinity);
    this.maxs = new Float64Array(channelCount).fill(-Infinity);
  }

  /** Adds the sample `values` (`values[i]` for channel i) taken at `time` [s] if it is after {@link from}. */
  record(time: number, values: ArrayLike<number>): void {
    if (!(time > this.after)) return;
    this.count++;
    const n = this.count;
    for (let i = 0; i < this.channelCount; i++) {
      const x = values[i]!;
      const delta = x - this.means[i]!;
      this.means[i] += delta / n;
      this.squares[i] += delta * (x - this.means[i]!);
      if (x < this.mins[i]!) this.mins[i] = x;
      if (x > this.maxs[i]!) this.maxs[i] = x;
    }
  }

  /** Forgets every sample. */
  clear(): void {
    this.count = 0;
    this.means.fill(0);
    this.squares.fill(0);
    this.mins.fill(Infinity);
    this.maxs.fill(-Infinity);
  }

  /** Mean of channel `i` (NaN before the first sample). */
  mean(i: number): number {
    return this.count > 0 ? this.means[i]! : NaN;
  }

  /** Population standard deviation of channel `i` (NaN before the first sample). */
  std(i: number): number {
    return this.count > 0 ? Math.sqrt(Math.max(0, this.squares[i]! / this.count)) : NaN;
  }

  /** Smallest sample of channel `i` (NaN before the first sample). */
  min(i: number): number {
    return this.count > 0 ? this.mins[i]! : NaN;
  }

  /** Largest sample of channel `i` (NaN before the first sample). */
  max(i: number): number {
    return this.count > 0 ? this.maxs[i]! : NaN;
  }

  /** Summary of channel `i`, or null before the first sample (allocates). */
  channel(i: number): ChannelSummary | null {
    return this.count > 0 ? { mean: this.mean(i), std: this.std(i), min: this.min(i), max: this.max(i) } : null;
  }

  /** Every channel's summary (allocates; not for a hot loop). */
  summary(): ChannelSummary[] {
    return Array.from({ length: this.channelCount }, (_, i) => ({ mean: this.mean(i), std: this.std(i), min: this.min(i), max: this.max(i) }));
  }
}
