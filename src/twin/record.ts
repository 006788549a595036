/**
 * The measured side of the digital twin: one record type for every source (CSV file, live WebSocket stream,
 * synthesis). Columnar typed arrays in SI units (m, rad, N, m/s², s): the sample times, and one array per channel —
 * the 6-DOF earth-frame pose of each body origin (CONVENTIONS.md: x, y, z, roll, pitch, yaw), optional
 * accelerations at named points, line and hawser tensions, wave elevations.
 *
 * A record is split into segments: maximal runs of samples at the nominal step with every value finite. A gap in
 * time or a missing value (NaN) ends a segment; nothing is ever interpolated across one. The estimator gets a
 * window from one segment only ({@link MeasurementRecord.toSeaStateInput}).
 */
import { TwinError } from './errors.js';
import { DOF_NAMES, type DofName } from '../hydro/dofs.js';
import type { ChannelRecord } from '../channel.js';
import type { ProcessRecorder } from '../simulation/process.js';
import type { MeasurementChannel } from './channels.js';

/** Default gap tolerance: a step longer than 1.5 × the nominal step is a gap. */
export const DEFAULT_GAP_TOLERANCE = 1.5;

/**
 * The gap tolerance of a reader's options (default {@link DEFAULT_GAP_TOLERANCE}): a number ≥ 1 (a step equal to the
 * nominal step is never a gap; Infinity: no gaps); `where` names the reader in the message.
 * @throws TwinError `twin.invalid-option` (field `gapTolerance`) for NaN, a number below 1 or a non-number
 */
export function checkGapTolerance(gapTolerance: number | undefined, where: string): number {
  if (gapTolerance === undefined) return DEFAULT_GAP_TOLERANCE;
  if (!(typeof gapTolerance === 'number' && gapTolerance >= 1)) throw new TwinError('invalid-option', `${where}: option gapTolerance must be a number ≥ 1 (a step longer than gapTolerance × the nominal step is a gap), got ${gapTolerance}.`, 'gapTolerance');
  return gapTolerance;
}

/** A run of samples `start ≤ i < end` (indices into the record) at the nominal step with every value finite. */
export interface RecordSegment {
  /** Index of the first sample. */
  start: number;
  /** One past the index of the last sample. */
  end: number;
}

/** The pose channels of one measured body: one array per DOF (surge … yaw), undefined when not measured. */
export interface MeasuredBody {
  /** Body name (the `<body>` of its `<body>.<dof>` channels). */
  name: string;
  /** Per DOF (surge, sway, heave [m]; roll, pitch, yaw [rad]) the measured values, or undefined. */
  pose: readonly (Float64Array | undefined)[];
}

/** One channel with its values [SI]. */
export interface MeasuredSeries {
  /** The channel (name, unit in the source, kind). */
  channel: MeasurementChannel;
  /** Values in SI units (m, rad, N, m/s²), one per sample. */
  values: Float64Array;
}

/**
 * The record `estimateSeaState` takes (API.md), as plain arrays (to post to a worker): the one record type with
 * times [s] at a constant step and the measured motions of one body origin (surge, sway, heave [m]; roll, pitch, yaw [rad]).
 */
export type SeaStateInput = ChannelRecord<DofName, number[]>;

/** Which samples {@link MeasurementRecord.toSeaStateInput} takes. */
export interface SeaStateInputOptions {
  /** Body index or name; default 0 (the first body of the header). */
  body?: number | string;
  /** Segment: `longest` (default) or `last`, or an index into `segments`. */
  segment?: 'longest' | 'last' | number;
  /** Only the last `window` seconds of the segment [s]; default the whole segment. */
  window?: number;
}

/** Constructor data of a {@link MeasurementRecord}. */
export interface MeasurementRecordData {
  /** Sample times [s], strictly ascending. */
  time: Float64Array;
  /** The channels, in column order. */
  channels: readonly MeasurementChannel[];
  /** Values [SI] per channel (same order), each as long as `time`. */
  values: readonly Float64Array[];
  /** Nominal sample step [s]; default the median step of `time`. */
  nominalStep?: number;
  /** Gap tolerance: steps longer than `gapTolerance × nominalStep` split segments; default 1.5. */
  gapTolerance?: number;
  /** Where the record came from (file name, URL), for messages. */
  source?: string;
}

/** Options of {@link MeasurementRecord.fromRecorder}. */
export interface SnapshotOptions {
  /** Only the samples of the last `lastSeconds` seconds [s]; default all held. */
  lastSeconds?: number;
  /** Nominal sample step [s]; default the median step. */
  nominalStep?: number;
  /** Gap tolerance (× nominal step); default 1.5. */
  gapTolerance?: number;
  /** Where the samples came from (URL), for messages. */
  source?: string;
}

/** Median of the positive steps of `time` [s], or NaN for fewer than two samples. */
export function medianStep(time: ArrayLike<number>, start = 0, end = time.length): number {
  const steps: number[] = [];
  for (let i = start + 1; i < end; i++) {
    const dt = time[i]! - time[i - 1]!;
    if (dt > 0) steps.push(dt);
  }
  if (steps.length === 0) return NaN;
  steps.sort((a, b) => a - b);
  const mid = steps.length >> 1;
  return steps.length % 2 === 1 ? steps[mid]! : 0.5 * (steps[mid - 1]! + steps[mid]!);
}

/**
 * Splits samples into segments: a new segment starts after a step longer than `gapTolerance × nominalStep`, and a
 * sample with any non-finite value belongs to none.
 */
export function findSegments(time: ArrayLike<number>, values: readonly ArrayLike<number>[], nominalStep: number, gapTolerance = DEFAULT_GAP_TOLERANCE): RecordSegment[] {
  const segments: RecordSegment[] = [];
  let start = -1;
  const limit = gapTolerance * nominalStep;
  for (let i = 0; i < time.length; i++) {
    let finite = Number.isFinite(time[i]!);
    for (let c = 0; c < values.length && finite; c++) finite = Number.isFinite(values[c]![i]!);
    if (!finite) {
      if (start >= 0) segments.push({ start, end: i });
      start = -1;
      continue;
    }
    if (start >= 0 && !(time[i]! - time[i - 1]! <= limit)) {
      segments.push({ start, end: i });
      start = i;
    } else if (start < 0) start = i;
  }
  if (start >= 0) segments.push({ start, end: time.length });
  return segments;
}

/**
 * A measurement record: sample times and channel values in SI units, as columnar typed arrays, with the bodies,
 * point accelerations, tensions and wave elevations it holds and its segments (gap-free, finite runs).
 */
export class MeasurementRecord {
  /** Sample times [s], strictly ascending. */
  readonly time: Float64Array;
  /** Every channel, in column order. */
  readonly channels: readonly MeasurementChannel[];
  /** Values [SI] per channel, in the order of {@link channels}. */
  readonly values: readonly Float64Array[];
  /** The bodies with pose channels, in order of first appearance. */
  readonly bodies: readonly MeasuredBody[];
  /** Point acceleration channels [m/s²]. */
  readonly accelerations: readonly MeasuredSeries[];
  /** Line and hawser tension channels [N]. */
  readonly tensions: readonly MeasuredSeries[];
  /** Wave elevation channels [m]. */
  readonly elevations: readonly MeasuredSeries[];
  /** Nominal sample step [s]. */
  readonly nominalStep: number;
  /** Gap tolerance (× nominal step) the segments were found with. */
  readonly gapTolerance: number;
  /** Gap-free runs of finite samples. */
  readonly segments: readonly RecordSegment[];
  /** Where the record came from (file name, URL), or `record`. */
  readonly source: string;

  /** Wraps the arrays (not copied); throws TwinError `twin.invalid-record` for mismatched lengths or unordered times. */
  constructor(data: MeasurementRecordData) {
    const { time, channels, values } = data;
    const fail = (reason: string, field: string): never => {
      throw new TwinError('invalid-record', `MeasurementRecord: ${reason}`, { field });
    };
    if (channels.length !== values.length) fail(`${channels.length} channels but ${values.length} value arrays`, 'values');
    values.forEach((v, c) => v.length !== time.length && fail(`channel '${channels[c]!.name}' has ${v.length} values for ${time.length} times`, `values[${c}]`));
    for (let i = 1; i < time.length; i++) if (!(time[i]! > time[i - 1]!)) fail(`times must be strictly ascending; sample ${i} (${time[i]} s) follows ${time[i - 1]} s`, `time[${i}]`);
    this.time = time;
    this.channels = channels;
    this.values = values;
    this.source = data.source ?? 'record';
    this.nominalStep = data.nominalStep ?? medianStep(time);
    this.gapTolerance = data.gapTolerance ?? DEFAULT_GAP_TOLERANCE;
    this.segments = time.length === 0 ? [] : findSegments(time, values, Number.isFinite(this.nominalStep) ? this.nominalStep : Infinity, this.gapTolerance);
    const bodies: { name: string; pose: (Float64Array | undefined)[] }[] = [];
    const series = (kind: MeasurementChannel['kind']): MeasuredSeries[] =>
      channels.flatMap((channel, c) => (channel.kind === kind ? [{ channel, values: values[c]! }] : []));
    channels.forEach((channel, c) => {
      if (channel.kind !== 'pose') return;
      let body = bodies.find((b) => b.name === channel.body);
      if (!body) bodies.push((body = { name: channel.body!, pose: [undefined, undefined, undefined, undefined, undefined, undefined] }));
      body.pose[DOF_NAMES.indexOf(channel.dof!)] = values[c]!;
    });
    this.bodies = bodies;
    this.accelerations = series('acceleration');
    this.tensions = series('tension');
    this.elevations = series('elevation');
  }

  /** Number of samples. */
  get length(): number {
    return this.time.length;
  }

  /** Time from the first to the last sample [s] (0 for fewer than two samples). */
  get duration(): number {
    return this.time.length < 2 ? 0 : this.time[this.time.length - 1]! - this.time[0]!;
  }

  /** Values [SI] of the channel named `name`, or undefined. */
  series(name: string): Float64Array | undefined {
    const c = this.channels.findIndex((ch) => ch.name === name);
    return c < 0 ? undefined : this.values[c];
  }

  /** The measured body with index or name `body`; throws TwinError `twin.unknown-body`. */
  body(body: number | string = 0): MeasuredBody {
    const found = typeof body === 'number' ? this.bodies[body] : this.bodies.find((b) => b.name === body);
    if (!found) {
      const names = this.bodies.map((b) => b.name).join(', ') || 'none';
      throw new TwinError('unknown-body', `${this.source}: no measured body ${typeof body === 'number' ? `#${body}` : `'${body}'`}; the record has ${names}.`, { field: 'body' });
    }
    return found;
  }

  /** A record of samples `start ≤ i < end` (copies; same channels, nominal step and tolerance). */
  slice(start: number, end = this.length): MeasurementRecord {
    return new MeasurementRecord({
      time: this.time.slice(start, end),
      channels: this.channels,
      values: this.values.map((v) => v.slice(start, end)),
      nominalStep: this.nominalStep,
      gapTolerance: this.gapTolerance,
      source: this.source,
    });
  }

  /**
   * A snapshot of the samples a live source's ring buffer holds (or of those in its last `lastSeconds` seconds) as
   * a record; copies.
   */
  static fromRecorder(recorder: ProcessRecorder<MeasurementChannel>, options: SnapshotOptions = {}): MeasurementRecord {
    const n = recorder.length;
    let first = 0;
    if (options.lastSeconds !== undefined && n > 0) {
      const from = recorder.lastTime - options.lastSeconds;
      while (first < n - 1 && recorder.time(first) < from) first++;
    }
    const size = n - first;
    const time = new Float64Array(size);
    const values = recorder.channels.map(() => new Float64Array(size));
    for (let i = 0; i < size; i++) {
      time[i] = recorder.time(first + i);
      for (let c = 0; c < values.length; c++) values[c]![i] = recorder.value(c, first + i);
    }
    return new MeasurementRecord({
      time,
      channels: recorder.channels,
      values,
      ...(options.nominalStep !== undefined && Number.isFinite(options.nominalStep) && { nominalStep: options.nominalStep }),
      ...(options.gapTolerance !== undefined && { gapTolerance: options.gapTolerance }),
      ...(options.source !== undefined && { source: options.source }),
    });
  }

  /**
   * The motions of one body over one segment (or its last `window` seconds) in the shape `estimateSeaState`
   * takes (API.md): `{ time, channels: { heave, roll, pitch, … } }` in m and rad, measured DOFs only. Never spans a
   * gap; throws TwinError `twin.no-segment` when the record has no gap-free run of two or more samples.
   */
  toSeaStateInput(options: SeaStateInputOptions = {}): SeaStateInput {
    const body = this.body(options.body ?? 0);
    const choice = options.segment ?? 'longest';
    let segment: RecordSegment | undefined;
    if (typeof choice === 'number') segment = this.segments[choice];
    else if (choice === 'last') segment = this.segments[this.segments.length - 1];
    else for (const s of this.segments) if (!segment || s.end - s.start > segment.end - segment.start) segment = s;
    if (!segment || segment.end - segment.start < 2) {
      throw new TwinError('no-segment', `${this.source}: no gap-free run of finite samples${typeof choice === 'number' ? ` at segment ${choice}` : ''} to estimate from (${this.segments.length} segments in ${this.length} samples).`, { field: 'segment' });
    }
    let start = segment.start;
    if (options.window !== undefined) {
      const from = this.time[segment.end - 1]! - options.window;
      while (start < segment.end - 2 && this.time[start]! < from - 1e-9 * Math.abs(from)) start++;
    }
    const channels: Partial<Record<DofName, number[]>> = {};
    body.pose.forEach((values, d) => {
      if (values) channels[DOF_NAMES[d]!] = Array.from(values.subarray(start, segment.end));
    });
    return { time: Array.from(this.time.subarray(start, segment.end)), channels };
  }
}
