import { VesselHydroError } from '../errors.js';
import { csvField, csvNumber as fmt } from './csvCells.js';
import type { Channel } from '../channel.js';
import type { Sink } from './sink.js';

/** Options of a {@link ProcessRecorder}. */
export interface ProcessRecorderOptions<C extends Channel = Channel> {
  /** The recorded quantities, in the order of the `values` given to {@link ProcessRecorder.record}. */
  channels: readonly C[];
  /** Number of samples kept; older samples are overwritten (ring buffer). Default 2000. */
  capacity?: number;
}

/**
 * The one ring buffer of samples (time + one value per channel) in preallocated typed arrays: the process of the
 * seed paper's taxonomy (the history of states of a scenario, its own sink), and the twin's live measurements
 * (`ProcessRecorder<MeasurementChannel>`, snapshotted by `MeasurementRecord.fromRecorder`). Plots read it;
 * {@link toCSV} exports it. Recording allocates nothing.
 */
export class ProcessRecorder<C extends Channel = Channel> implements Sink {
  /** The recorded channels. */
  readonly channels: readonly C[];
  /** Maximum number of samples kept. */
  readonly capacity: number;
  private readonly times: Float64Array;
  private readonly values: Float64Array; // capacity × channelCount, row-major by sample
  private head = 0; // index of the next write
  private count = 0;

  /** An empty ring buffer for `channels` holding `capacity` samples (default 2000); throws VesselHydroError `process.invalid-option` for a capacity < 2 or no channel. */
  constructor(options: ProcessRecorderOptions<C>) {
    const { channels, capacity = 2000 } = options;
    if (!Number.isInteger(capacity) || capacity < 2) {
      throw new VesselHydroError('process.invalid-option', `ProcessRecorder: capacity must be an integer ≥ 2, got ${capacity}`, { field: 'capacity' });
    }
    if (channels.length === 0) throw new VesselHydroError('process.invalid-option', 'ProcessRecorder: give at least one channel {name, unit}', { field: 'channels' });
    this.channels = [...channels];
    this.capacity = capacity;
    this.times = new Float64Array(capacity);
    this.values = new Float64Array(capacity * channels.length);
  }

  /** Number of samples held (≤ capacity). */
  get length(): number {
    return this.count;
  }

  /** Time [s] of the newest sample, or NaN when empty. */
  get lastTime(): number {
    return this.count === 0 ? NaN : this.times[(this.head - 1 + this.capacity) % this.capacity]!;
  }

  /** Time [s] of the oldest sample held, or NaN when empty. */
  get firstTime(): number {
    return this.count === 0 ? NaN : this.times[(this.head - this.count + this.capacity) % this.capacity]!;
  }

  /** Value of channel `channel` in the newest sample, or NaN when empty. */
  lastValue(channel: number): number {
    return this.count === 0 ? NaN : this.values[((this.head - 1 + this.capacity) % this.capacity) * this.channels.length + channel]!;
  }

  /** Appends one sample: time [s] and one value per channel (extra values are ignored, missing ones are NaN). */
  record(time: number, values: ArrayLike<number>): void {
    const n = this.channels.length;
    this.times[this.head] = time;
    const base = this.head * n;
    for (let c = 0; c < n; c++) this.values[base + c] = c < values.length ? values[c]! : NaN;
    this.head = (this.head + 1) % this.capacity;
    if (this.count < this.capacity) this.count++;
  }

  /** Forgets every sample. */
  clear(): void {
    this.head = 0;
    this.count = 0;
  }

  private slot(i: number): number {
    if (!(i >= 0 && i < this.count)) throw new VesselHydroError('process.index-out-of-range', `ProcessRecorder: sample ${i} out of range 0..${this.count - 1}`, { field: 'i' });
    return (this.head - this.count + i + this.capacity) % this.capacity;
  }

  /** Time [s] of sample `i` (0 = oldest held). */
  time(i: number): number {
    return this.times[this.slot(i)]!;
  }

  /** Value of channel `channel` at sample `i` (0 = oldest held). */
  value(channel: number, i: number): number {
    return this.values[this.slot(i) * this.channels.length + channel]!;
  }

  /** Index of the channel named `name`, or −1. */
  channelIndex(name: string): number {
    return this.channels.findIndex((c) => c.name === name);
  }

  /**
   * Writes the held samples in chronological order: times into `outTime` and channel `channels[k]` into
   * `outSeries[k]` (each at least `length` long). Returns the number of samples written. Allocates nothing.
   * (Two outputs, so both come last, after the input, in the order time, series: the out-parameter rule.)
   */
  copyInto(channels: readonly number[], outTime: Float64Array | number[], outSeries: readonly (Float64Array | number[])[]): number {
    const n = this.channels.length;
    const start = (this.head - this.count + this.capacity) % this.capacity;
    for (let i = 0; i < this.count; i++) {
      const s = (start + i) % this.capacity;
      outTime[i] = this.times[s]!;
      for (let k = 0; k < channels.length; k++) outSeries[k]![i] = this.values[s * n + channels[k]!]!;
    }
    return this.count;
  }

  /** Chronological copy of the times [s] and of every channel (allocates; for export and tests). */
  toArrays(): { time: number[]; values: number[][] } {
    const time: number[] = [];
    const values: number[][] = this.channels.map(() => []);
    for (let i = 0; i < this.count; i++) {
      time.push(this.time(i));
      for (let c = 0; c < this.channels.length; c++) values[c]!.push(this.value(c, i));
    }
    return { time, values };
  }

  /**
   * The recorded time series as CSV (RFC 4180): header `time [s],<name> [<unit>],…`, one row per sample,
   * numbers with `digits` significant digits (default 10). Names with commas or quotes are quoted.
   */
  toCSV(digits = 10): string {
    const header = ['time [s]', ...this.channels.map((c) => `${c.name} [${c.unit}]`)].map(csvField).join(',');
    const rows: string[] = [header];
    for (let i = 0; i < this.count; i++) {
      const cells = [fmt(this.time(i), digits)];
      for (let c = 0; c < this.channels.length; c++) cells.push(fmt(this.value(c, i), digits));
      rows.push(cells.join(','));
    }
    return rows.join('\n') + '\n';
  }
}
