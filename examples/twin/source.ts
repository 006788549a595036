/**
 * The measured side of the twin page: either a whole recording (the bundled CSV or an uploaded one) played back
 * on the page's clock, or a live WebSocket stream whose newest sample sets the time. Either way the page asks
 * for the measured pose of the first body at a time and for a record of the last window to estimate from.
 * A bad file or a refused header never replaces the current data ("the twin keeps its last good state").
 */
import { MeasurementRecord, ProcessRecorder, readMeasurementCsv, type DefaultUnits, type HydroWarning, type MeasurementChannel, type StreamCounts, type StreamState } from 'vessel-hydro';
import type { StreamCommand, StreamEvent } from './stream.worker.js';

/** One line of the page's message list. */
export interface TwinMessage {
  /** `error` (refused input, lost connection), `warning` (a defect in the data) or `info`. */
  level: 'error' | 'warning' | 'info';
  /** The message text. */
  text: string;
}

/** Arrival of one streamed sample: its time [s] and the page's clock when it arrived [ms, performance.now()]. */
export interface Arrival {
  t: number;
  wall: number;
}

const MAX_MESSAGES = 200;
const DOFS = ['surge', 'sway', 'heave', 'roll', 'pitch', 'yaw'];
const MAX_ARRIVALS = 200_000;

/** `units` for messages: `time s, length m, angle deg`. */
function describeUnits(units: DefaultUnits): string {
  return Object.entries(units).filter(([, unit]) => unit !== undefined).map(([quantity, unit]) => `${quantity} ${unit}`).join(', ');
}

/**
 * The page side of a live stream: the WebSocket and the library's `MeasurementStream` run in a Web Worker
 * (./stream.worker.ts); this mirror keeps the accepted samples in a `ProcessRecorder` for the plots and the
 * estimator.
 */
export class LiveStream {
  /** Samples accepted by the worker's stream (undefined before the first header). */
  buffer: ProcessRecorder<MeasurementChannel> | undefined;
  /** The worker stream's counters, as of its last message. */
  counts: StreamCounts = { messages: 0, samples: 0, dropped: 0, gaps: 0, missing: 0 };
  /** Connection state. */
  state: StreamState = 'connecting';
  /** Nominal step [s] (NaN until known). */
  nominalStep = NaN;
  /** The source named by the header (file name), or the URL. */
  source: string;
  private readonly worker = new Worker(new URL('./stream.worker.ts', import.meta.url), { type: 'module' });

  constructor(readonly url: string, handlers: { onSample(t: number, arrivedAt: number): void; onMessage(level: TwinMessage['level'], text: string): void; onRestart(): void }) {
    this.source = url;
    this.worker.onmessage = (event: MessageEvent<StreamEvent>) => {
      const e = event.data;
      if (e.type === 'header') {
        const same = this.buffer && this.buffer.channels.length === e.channels.length && this.buffer.channels.every((c, i) => c.name === e.channels[i]!.name && c.factor === e.channels[i]!.factor);
        if (!same) this.buffer = new ProcessRecorder({ channels: e.channels, capacity: 20_000 });
        this.source = e.source;
        this.nominalStep = e.nominalStep;
        handlers.onMessage('info', `${url}: header of ${e.source}: ${e.channels.map((c) => `${c.name} [${c.unit}]`).join(', ')}.`);
      } else if (e.type === 'sample') {
        const b = this.buffer;
        if (!b) return;
        this.counts = e.counts;
        this.nominalStep = e.nominalStep;
        // The worker's stream checked the order within a session: an earlier time is a restarted source.
        const restarted = b.length > 0 && !(e.t > b.lastTime);
        if (restarted) b.clear();
        b.record(e.t, e.values);
        // Epoch ms of the arrival in the worker, on this page's performance.now() clock.
        handlers.onSample(e.t, e.arrivedAt - performance.timeOrigin);
        if (restarted) handlers.onRestart();
      } else if (e.type === 'warning') {
        this.counts = e.counts;
        handlers.onMessage('warning', e.message);
      } else if (e.type === 'error') handlers.onMessage('error', e.message);
      else {
        this.state = e.state;
        handlers.onMessage(e.state === 'failed' ? 'error' : 'info', e.message);
      }
    };
    this.worker.onerror = (event) => handlers.onMessage('error', `${url}: the stream worker failed: ${event.message}`);
    this.command({ type: 'connect', url });
  }

  /** Closes the connection (the samples stay). */
  close(): void {
    this.command({ type: 'close' });
    this.state = 'closed';
  }

  /** Ends the worker. */
  terminate(): void {
    this.worker.terminate();
  }

  /** The buffer (or its last `lastSeconds` seconds) as a record; undefined before any sample. */
  toRecord(lastSeconds?: number): MeasurementRecord | undefined {
    if (!this.buffer || this.buffer.length === 0) return undefined;
    return MeasurementRecord.fromRecorder(this.buffer, { ...(lastSeconds !== undefined && { lastSeconds }), nominalStep: this.nominalStep, source: this.source });
  }

  private command(c: StreamCommand): void {
    this.worker.postMessage(c);
  }
}

/** The current measured source of the page. */
export class TwinSource {
  /** `file` (a whole recording) or `stream` (WebSocket). */
  mode: 'file' | 'stream' = 'file';
  /** The recording in file mode (the last good one). */
  record: MeasurementRecord | undefined;
  /** The live stream (while connecting, and in stream mode). */
  stream: LiveStream | undefined;
  /** Where the data come from (file name or URL). */
  label = '';
  /** Messages, newest last. */
  readonly messages: TwinMessage[] = [];
  /** Arrivals of streamed samples (for the rate check of the browser test). */
  readonly arrivals: Arrival[] = [];
  /** Called when something the page shows changed (a message, a state, a new session). */
  onChange: () => void = () => undefined;
  /** Called when a new source replaced the previous one (the page rebuilds its scenario). */
  onNewSource: () => void = () => undefined;
  private mappedBuffer: ProcessRecorder<MeasurementChannel> | undefined;
  private readonly poseChannels = new Int8Array(6);

  /** Adds a message to the list (bounded). */
  say(level: TwinMessage['level'], text: string): void {
    this.messages.push({ level, text });
    if (this.messages.length > MAX_MESSAGES) this.messages.splice(0, this.messages.length - MAX_MESSAGES);
    this.onChange();
  }

  /**
   * Reads a CSV recording; throws (keeping the current source) when it is refused. Header cells without a unit
   * are read in `units` (columns named by a DOF alone belong to the body `vessel`), each with a warning. The
   * warnings are listed; returns a one-line summary.
   */
  loadCsv(text: string, fileName: string, units: DefaultUnits = {}): string {
    const warnings: HydroWarning[] = [];
    const record = readMeasurementCsv(text, { fileName, units, body: 'vessel', onWarning: (w) => warnings.push(w) });
    if (record.bodies.length === 0) throw new Error(`${fileName}: no pose channel (<body>.heave, .roll, .pitch …); the twin needs the motions of a vessel.`);
    const body = record.bodies[0]!;
    if (!body.pose[2] && !body.pose[3] && !body.pose[4]) throw new Error(`${fileName}: body '${body.name}' has none of heave, roll, pitch; the sea state is estimated from those.`);
    this.stopStream();
    this.mode = 'file';
    this.record = record;
    this.label = fileName;
    for (const w of warnings) this.say('warning', w.message);
    const assumed = warnings.filter((w) => w.code === 'twin.unit-assumed').length;
    const summary = `${fileName}: ${record.length} samples, ${record.duration.toFixed(0)} s at ${(1 / record.nominalStep).toFixed(2)} Hz, ${record.segments.length} segment${record.segments.length === 1 ? '' : 's'}${warnings.length ? `, ${warnings.length} warnings` : ''}${assumed ? ` (${assumed} column${assumed === 1 ? '' : 's'} without units read as ${describeUnits(units)})` : ''}.`;
    this.say('info', summary);
    this.onNewSource();
    return summary;
  }

  /** Connects to a WebSocket URL (JSON lines, src/twin/stream.ts); the current data stay until the first sample. */
  connect(url: string): void {
    this.stopStream();
    this.arrivals.length = 0;
    let first = true;
    this.stream = new LiveStream(url, {
      onMessage: (level, text) => this.say(level, text),
      onRestart: () => this.onNewSource(),
      onSample: (t, wall) => {
        if (this.arrivals.length < MAX_ARRIVALS) this.arrivals.push({ t, wall });
        if (first) {
          // The first sample switches the page over: until then the previous data stay on show.
          first = false;
          this.mode = 'stream';
          this.label = url;
          this.onNewSource();
        }
      },
    });
    this.onChange();
  }

  /** Closes the stream (its data stay on show). */
  disconnect(): void {
    this.stream?.close();
  }

  /** Connection state of the stream (`idle` without one). */
  get state(): StreamState {
    return this.stream ? this.stream.state : 'idle';
  }

  private stopStream(): void {
    if (this.stream) {
      this.stream.close();
      this.stream.terminate();
      this.stream = undefined;
    }
  }

  /** The record of the last `seconds` seconds before `time` [s] (file: the recording up to `time`; stream: its buffer). */
  window(time: number, seconds: number): MeasurementRecord | undefined {
    if (this.mode === 'stream') return this.stream?.toRecord(seconds);
    const r = this.record;
    if (!r) return undefined;
    const end = upperIndex(r.time, time);
    let start = end;
    while (start > 0 && r.time[start - 1]! >= time - seconds) start--;
    return end - start >= 2 ? r.slice(start, end) : undefined;
  }

  /** First and last time [s] of the current data (NaN when none). */
  span(): { start: number; end: number } {
    if (this.mode === 'stream') {
      const b = this.stream?.buffer;
      return b && b.length > 0 ? { start: b.firstTime, end: b.lastTime } : { start: NaN, end: NaN };
    }
    const r = this.record;
    return r && r.length > 0 ? { start: r.time[0]!, end: r.time[r.length - 1]! } : { start: NaN, end: NaN };
  }

  /**
   * Writes the measured pose of the first body at `time` into `out` (6 values, earth frame): in a recording,
   * linear between two samples of the same segment, the last finite sample across a gap (drawing only; the
   * estimator never sees interpolated values); in a stream, the newest sample. Returns false when there is none.
   */
  poseAt(time: number, out: Float64Array): boolean {
    if (this.mode === 'stream') {
      const b = this.stream?.buffer;
      if (!b || b.length === 0) return false;
      if (this.mappedBuffer !== b) {
        // Channel of each DOF of the first body in this buffer (−1: not measured); found once per buffer.
        const first = b.channels.find((c) => c.kind === 'pose')?.body;
        this.poseChannels.fill(-1);
        b.channels.forEach((c, k) => {
          if (c.kind === 'pose' && c.body === first) this.poseChannels[DOFS.indexOf(c.dof!)] = k;
        });
        this.mappedBuffer = b;
      }
      // The samples around `time` (the newest when `time` is past it): linear between two samples one nominal
      // step apart, the earlier one across a gap (drawing only).
      let lo = 0;
      let hi = b.length;
      while (lo < hi) {
        const mid = (lo + hi) >> 1;
        if (b.time(mid) <= time) lo = mid + 1;
        else hi = mid;
      }
      const i = Math.max(0, lo - 1);
      const j = Math.min(b.length - 1, i + 1);
      const step = this.stream!.nominalStep;
      const span = b.time(j) - b.time(i);
      const f = j > i && span <= 1.5 * (Number.isFinite(step) ? step : span) ? Math.min(1, Math.max(0, (time - b.time(i)) / span)) : 0;
      for (let d = 0; d < 6; d++) {
        const k = this.poseChannels[d]!;
        if (k < 0) {
          out[d] = 0;
          continue;
        }
        const a = b.value(k, i);
        const c = b.value(k, j);
        if (Number.isFinite(a) && Number.isFinite(c)) out[d] = a + f * (c - a);
        else if (Number.isFinite(a)) out[d] = a; // a missing value keeps the last drawn one
      }
      return true;
    }
    const r = this.record;
    if (!r || r.length === 0) return false;
    const body = r.bodies[0]!;
    const i = Math.max(0, upperIndex(r.time, time) - 1);
    const segment = r.segments.find((s) => i >= s.start && i < s.end);
    const j = segment && i + 1 < segment.end ? i + 1 : i;
    const f = j > i ? Math.min(1, Math.max(0, (time - r.time[i]!) / (r.time[j]! - r.time[i]!))) : 0;
    for (let d = 0; d < 6; d++) {
      const v = body.pose[d];
      if (!v) {
        out[d] = 0;
        continue;
      }
      const a = v[i]!;
      const b = v[j]!;
      if (Number.isFinite(a) && Number.isFinite(b)) out[d] = a + f * (b - a);
      else if (Number.isFinite(a)) out[d] = a;
    }
    return true;
  }
}

/** Number of entries of the ascending `values` that are ≤ `x`. */
function upperIndex(values: Float64Array, x: number): number {
  let lo = 0;
  let hi = values.length;
  while (lo < hi) {
    const mid = (lo + hi) >> 1;
    if (values[mid]! <= x) lo = mid + 1;
    else hi = mid;
  }
  return lo;
}
