/**
 * A live measurement source over WebSocket (the browser's `WebSocket`, or any constructor of the same shape passed
 * as `WebSocket`, e.g. a fake in tests or the `ws` package in Node). Messages are JSON lines: each message holds one
 * or more lines, each line one JSON object:
 *
 * - header: `{"type":"header","channels":["time [s]","psv.heave [m]","psv.roll [deg]",…],"nominalStep":0.25,
 *   "source":"psv-recording.csv"}` — the channel cells exactly as a CSV header (see `readMeasurementCsv`), time
 *   first; `nominalStep` [s] and `source` are optional. A header starts a session; the samples that follow use it.
 * - sample: `{"type":"sample","t":12.25,"values":[0.12,1.5,…]}` — `t` in the header's time unit and one value per
 *   channel after the time, in the header's units (converted to SI here); `null` marks a missing value.
 *   (`type` may be left out when `t` is given.)
 * - end: `{"type":"end","reason":"…"}` — the source finished (the socket may stay open).
 *
 * The checks are those of the CSV reader, made incrementally: a sample out of time order or repeating the last
 * time is dropped with a warning; a step longer than `gapTolerance × nominal step` is reported as a gap (the
 * buffer's records split into segments there, nothing is interpolated); a missing value is kept as NaN with a
 * warning; a line that is not JSON, a sample with the wrong number of values or before any header is dropped with a
 * warning naming the message and line. A header with an unknown channel or unit is refused (`onError`); samples are
 * then ignored until a valid header arrives, and the buffer keeps its last good data. A new session whose first
 * sample is not after the buffer's last one (a restarted source) or whose channels differ clears the buffer.
 *
 * When the socket closes without {@link MeasurementStream.close} having been called, the stream reconnects after
 * `reconnect.delay` seconds, doubling up to `reconnect.maxDelay`, at most `reconnect.attempts` times in a row.
 * Library code: nothing is printed; everything is reported through the callbacks.
 */
import { TwinError } from './errors.js';
import { jsonErrorPosition } from '../io/text.js';
import { ignoreWarnings, type WarningHandler } from '../warnings.js';
import { CHANNEL_FORMS, ChannelProblem, classifyChannel, splitHeaderCell, unitFactor, unitsOf, type MeasurementChannel } from './channels.js';
import { ProcessRecorder } from '../simulation/process.js';
import { checkGapTolerance, MeasurementRecord, medianStep } from './record.js';

/** Largest buffer a stream keeps [samples]: 1 000 000 (2.8 h at 100 Hz; 8 MB per channel). */
const MAX_CAPACITY = 1_000_000;

/** The part of the browser's WebSocket the stream uses. */
export interface WebSocketLike {
  /** Called when the connection opens. */
  onopen: ((event: unknown) => void) | null;
  /** Called with each message; `data` is a string for text frames. */
  onmessage: ((event: { data: unknown }) => void) | null;
  /** Called when the connection closes (also after a failed connection). */
  onclose: ((event: { code: number; reason: string }) => void) | null;
  /** Called on a connection error (a close follows). */
  onerror: ((event: unknown) => void) | null;
  /** Closes the connection. */
  close(code?: number, reason?: string): void;
}

/** A WebSocket constructor (the browser's `WebSocket`, or a fake). */
export type WebSocketConstructor = new (url: string) => WebSocketLike;

/** Connection state of a {@link MeasurementStream}. */
export type StreamState = 'idle' | 'connecting' | 'open' | 'reconnecting' | 'closed' | 'failed';

/** Reconnection after an unexpected close. */
export interface ReconnectOptions {
  /** First delay [s]; default 0.5. */
  delay?: number;
  /** Longest delay [s]; default 8. */
  maxDelay?: number;
  /** Attempts in a row before giving up (state `failed`); default 10. */
  attempts?: number;
}

/** Options of a {@link MeasurementStream}. */
export interface MeasurementStreamOptions {
  /** WebSocket URL, e.g. `ws://127.0.0.1:8765`. */
  url: string;
  /** WebSocket constructor; default `globalThis.WebSocket`. */
  WebSocket?: WebSocketConstructor;
  /** Samples kept in the buffer, a whole number from 2 to 1 000 000; default 20 000. */
  capacity?: number;
  /** A step longer than `gapTolerance × nominal step` is a gap: a number ≥ 1; default 1.5. */
  gapTolerance?: number;
  /** Nominal step [s], positive; default the header's `nominalStep`, else the median of the session's first 8 steps. */
  nominalStep?: number;
  /** `error` (default): a header with an unknown channel is refused; `ignore`: that channel is skipped with a warning. */
  unknownChannels?: 'error' | 'ignore';
  /** `false` for no reconnection; default `{ delay: 0.5, maxDelay: 8, attempts: 10 }`. */
  reconnect?: boolean | ReconnectOptions;
  /** A header was accepted: the channels of the new session. */
  onHeader?: (channels: readonly MeasurementChannel[], source: string) => void;
  /** A sample was accepted: time [s] and SI values in channel order (the array is reused: copy what you keep). */
  onSample?: (time: number, values: Float64Array) => void;
  /** Defects in the data (dropped lines and samples, gaps, missing values); the stream goes on. */
  onWarning?: WarningHandler;
  /**
   * A refused header, a connection that could not be made, or any error while handling a message (one thrown by
   * the callbacks too; without `onError` it is thrown); the buffer keeps its data.
   */
  onError?: (error: TwinError) => void;
  /** The connection state changed; `message` says why. */
  onState?: (state: StreamState, message: string) => void;
}

/** Counters of what a stream received. */
export interface StreamCounts {
  /** Messages received. */
  messages: number;
  /** Samples accepted. */
  samples: number;
  /** Samples or lines dropped (bad JSON, out of order, repeated, wrong size, no header). */
  dropped: number;
  /** Gaps seen. */
  gaps: number;
  /** Missing values (null or NaN) kept as NaN. */
  missing: number;
}

/** A live measurement stream over WebSocket with the CSV reader's checks, made incrementally (module comment). */
export class MeasurementStream {
  /** The URL connected to. */
  readonly url: string;
  /** What was received. */
  readonly counts: StreamCounts = { messages: 0, samples: 0, dropped: 0, gaps: 0, missing: 0 };
  private readonly options: MeasurementStreamOptions;
  private readonly Socket: WebSocketConstructor;
  private readonly reconnect: Required<ReconnectOptions> | undefined;
  private readonly warn: WarningHandler;
  private socket: WebSocketLike | undefined;
  private _state: StreamState = 'idle';
  private attempt = 0;
  private timer: ReturnType<typeof setTimeout> | undefined;
  private wanted = false;
  private _buffer: ProcessRecorder<MeasurementChannel> | undefined;
  private channels: MeasurementChannel[] = [];
  private keep: number[] = [];
  private timeScale = 1;
  private valueCount = 0;
  private sessionSamples = 0;
  private sessionStart: number[] = [];
  private headerStep = NaN;
  private _nominalStep = NaN;
  private source = '';
  private scratch = new Float64Array(0);
  private lastGoodTime = NaN;
  private readonly capacity: number;
  private readonly gapTolerance: number;

  /**
   * A stream for `options.url`; call {@link connect} to open it. Throws TwinError `twin.no-websocket` when no
   * constructor is available, `twin.invalid-option` for a `capacity`, `gapTolerance` or `nominalStep` out of range.
   */
  constructor(options: MeasurementStreamOptions) {
    this.options = options;
    this.url = options.url;
    const capacity = options.capacity ?? 20_000;
    if (!(Number.isInteger(capacity) && capacity >= 2 && capacity <= MAX_CAPACITY)) {
      throw new TwinError('invalid-option', `MeasurementStream ${options.url}: option capacity must be a whole number of samples from 2 to ${MAX_CAPACITY}, got ${capacity}.`, 'capacity');
    }
    this.capacity = capacity;
    this.gapTolerance = checkGapTolerance(options.gapTolerance, `MeasurementStream ${options.url}`);
    if (options.nominalStep !== undefined && !(options.nominalStep > 0 && Number.isFinite(options.nominalStep))) {
      throw new TwinError('invalid-option', `MeasurementStream ${options.url}: option nominalStep must be a positive, finite time step in s, got ${options.nominalStep}.`, 'nominalStep');
    }
    const Socket = options.WebSocket ?? (globalThis as { WebSocket?: WebSocketConstructor }).WebSocket;
    if (!Socket) throw new TwinError('no-websocket', 'MeasurementStream: no WebSocket here; pass options.WebSocket (e.g. the ws package in Node).', { field: 'WebSocket' });
    this.Socket = Socket;
    const r = options.reconnect ?? true;
    this.reconnect = r === false ? undefined : { delay: 0.5, maxDelay: 8, attempts: 10, ...(r === true ? {} : r) };
    this.warn = options.onWarning ?? ignoreWarnings;
  }

  /** The connection state. */
  get state(): StreamState {
    return this._state;
  }

  /** The buffer of accepted samples of the current channels (undefined before the first valid header). */
  get buffer(): ProcessRecorder<MeasurementChannel> | undefined {
    return this._buffer;
  }

  /** Nominal step [s] of the current session (NaN until known). */
  get nominalStep(): number {
    return this._nominalStep;
  }

  /** A snapshot of the buffer (or its last `lastSeconds` seconds) as a record; undefined before any sample. */
  toRecord(lastSeconds?: number): MeasurementRecord | undefined {
    if (!this._buffer || this._buffer.length === 0) return undefined;
    return MeasurementRecord.fromRecorder(this._buffer, {
      ...(lastSeconds !== undefined && { lastSeconds }),
      nominalStep: this._nominalStep,
      gapTolerance: this.gapTolerance,
      source: this.source || this.url,
    });
  }

  /** Opens the connection (again, after {@link close}). */
  connect(): void {
    this.wanted = true;
    this.attempt = 0;
    this.open();
  }

  /** Closes the connection and stops reconnecting; the buffer is kept. */
  close(): void {
    this.wanted = false;
    if (this.timer !== undefined) clearTimeout(this.timer);
    this.timer = undefined;
    const socket = this.socket;
    this.socket = undefined;
    if (socket) {
      socket.onclose = socket.onmessage = socket.onerror = socket.onopen = null;
      socket.close(1000, 'closed by the page');
    }
    this.setState('closed', `${this.url}: closed.`);
  }

  private setState(state: StreamState, message: string): void {
    this._state = state;
    this.options.onState?.(state, message);
  }

  private open(): void {
    this.setState(this.attempt === 0 ? 'connecting' : 'reconnecting', `${this.url}: connecting${this.attempt > 0 ? ` (attempt ${this.attempt + 1})` : ''}…`);
    let socket: WebSocketLike;
    try {
      socket = new this.Socket(this.url);
    } catch (e) {
      this.wanted = false;
      const error = new TwinError('stream-url', `${this.url}: cannot connect (${e instanceof Error ? e.message : String(e)}); give a URL such as ws://127.0.0.1:8765.`, { field: 'url', cause: e });
      this.setState('failed', error.message);
      this.options.onError?.(error);
      return;
    }
    this.socket = socket;
    let opened = false;
    socket.onopen = () => {
      opened = true;
      this.attempt = 0;
      this.setState('open', `${this.url}: connected.`);
    };
    socket.onmessage = (event) => this.receive(event.data);
    socket.onerror = () => undefined; // the close that follows reports it
    socket.onclose = (event) => {
      if (this.socket !== socket) return;
      this.socket = undefined;
      const why = `${this.url}: ${opened ? 'connection closed' : 'could not connect'}${event.code ? ` (code ${event.code}${event.reason ? `, ${event.reason}` : ''})` : ''}`;
      if (!this.wanted) return;
      if (!this.reconnect || this.attempt >= this.reconnect.attempts) {
        this.wanted = false;
        const error = new TwinError('stream-closed', `${why}; ${this.reconnect ? `gave up after ${this.attempt} attempts` : 'not reconnecting'}. The twin keeps its last data; connect again when the source is back.`, { field: 'url' });
        this.setState('failed', error.message);
        this.options.onError?.(error);
        return;
      }
      const delay = Math.min(this.reconnect.maxDelay, this.reconnect.delay * 2 ** this.attempt);
      this.attempt++;
      this.setState('reconnecting', `${why}; reconnecting in ${delay.toFixed(1)} s.`);
      this.timer = setTimeout(() => {
        this.timer = undefined;
        if (this.wanted) this.open();
      }, delay * 1000);
    };
  }

  /**
   * Handles one message's text (one or more JSON lines), as if received from the socket; for sources other than
   * a WebSocket (a file read line by line, a worker).
   */
  receive(data: unknown): void {
    this.counts.messages++;
    const message = this.counts.messages;
    if (typeof data !== 'string') {
      this.drop(`message ${message}: not text (binary frames are not supported); send JSON lines.`, 'twin.stream-message');
      return;
    }
    const lines = data.split(/\r\n|\n|\r/);
    for (let l = 0; l < lines.length; l++) {
      const text = lines[l]!.trim();
      if (text === '') continue;
      const where = `message ${message}${lines.length > 1 ? `, line ${l + 1}` : ''}`;
      let parsed: unknown;
      try {
        parsed = JSON.parse(text);
      } catch (e) {
        const at = jsonErrorPosition(text, e instanceof Error ? e.message : '');
        this.drop(`${where}, column ${at.column}: not JSON (${e instanceof Error ? e.message : String(e)}); the line is skipped.`, 'twin.stream-json');
        continue;
      }
      try {
        this.handle(parsed, where);
      } catch (e) {
        if (!this.options.onError) throw e;
        const error = e instanceof TwinError ? e : new TwinError('stream-error', `${this.url}, ${where}: ${e instanceof Error ? e.message : String(e)}`, { cause: e });
        this.options.onError(error);
      }
    }
  }

  private drop(reason: string, code: string): void {
    this.counts.dropped++;
    this.warn({ code, message: `${this.url}, ${reason}` });
  }

  private handle(object: unknown, where: string): void {
    if (typeof object !== 'object' || object === null || Array.isArray(object)) {
      this.drop(`${where}: a JSON object {"type": "header" | "sample" | "end", …} was expected; the line is skipped.`, 'twin.stream-message');
      return;
    }
    const o = object as Record<string, unknown>;
    const type = o.type ?? ('t' in o ? 'sample' : undefined);
    if (type === 'header') this.header(o, where);
    else if (type === 'sample') this.sample(o, where);
    else if (type === 'end') this.options.onState?.(this._state, `${this.url}: the source ended${typeof o.reason === 'string' ? ` (${o.reason})` : ''}.`);
    else this.drop(`${where}: unknown message type ${JSON.stringify(type)}; use "header", "sample" or "end".`, 'twin.stream-message');
  }

  private refuse(reason: string, code: string): void {
    // A refused header: samples are ignored until a valid one; the buffer keeps the last good data.
    this.valueCount = -1;
    // Every code here is a `twin.*` code (the header's own or classifyChannel's).
    this.options.onError?.(new TwinError(code.replace(/^twin\./, ''), `${this.url}, ${reason} Samples are ignored until a valid header arrives; the twin keeps its last data.`, { field: 'channels' }));
  }

  private header(o: Record<string, unknown>, where: string): void {
    const cells = o.channels;
    if (!Array.isArray(cells) || cells.length < 2 || !cells.every((c) => typeof c === 'string')) {
      this.refuse(`${where}: the header needs "channels": ["time [s]", "<name> [<unit>]", …] (strings, time first).`, 'twin.stream-header');
      return;
    }
    const time = splitHeaderCell(cells[0] as string);
    const tf = time.unit === undefined ? undefined : unitFactor(time.unit);
    if (!/^(?:time|t)$/i.test(time.name) || !tf || tf.quantity !== 'time') {
      this.refuse(`${where}: the first channel is '${String(cells[0])}'; it must be the time with a unit of ${unitsOf('time').join(', ')}, e.g. 'time [s]'.`, 'twin.stream-header');
      return;
    }
    const channels: MeasurementChannel[] = [];
    const keep: number[] = [];
    const names = new Set<string>();
    for (let k = 1; k < cells.length; k++) {
      const { name, unit } = splitHeaderCell(cells[k] as string);
      if (names.has(name)) {
        this.refuse(`${where}: channel '${name}' appears twice in the header.`, 'twin.duplicate-channel');
        return;
      }
      names.add(name);
      const channel = classifyChannel(name, unit);
      if (channel instanceof ChannelProblem) {
        if (channel.code === 'twin.unknown-channel' && this.options.unknownChannels === 'ignore') {
          this.warn({ code: channel.code, message: `${this.url}, ${where}: ${channel.reason} The channel is skipped.` });
          continue;
        }
        this.refuse(`${where}, channel ${k + 1}: ${channel.reason}`, channel.code);
        return;
      }
      channels.push(channel);
      keep.push(k - 1);
    }
    if (channels.length === 0) {
      this.refuse(`${where}: the header has no channel besides the time; name at least one ${CHANNEL_FORMS}.`, 'twin.no-channels');
      return;
    }
    const same = channels.length === this.channels.length && channels.every((c, i) => c.name === this.channels[i]!.name && c.factor === this.channels[i]!.factor);
    if (!same || !this._buffer) this._buffer = new ProcessRecorder({ channels, capacity: this.capacity });
    this.channels = channels;
    this.keep = keep;
    this.timeScale = tf.factor;
    this.valueCount = cells.length - 1;
    this.scratch = new Float64Array(channels.length);
    this.sessionSamples = 0;
    this.sessionStart = [];
    const headerStep = typeof o.nominalStep === 'number' ? o.nominalStep * tf.factor : NaN;
    this.headerStep = headerStep > 0 && Number.isFinite(headerStep) ? headerStep : NaN;
    if (o.nominalStep !== undefined && Number.isNaN(this.headerStep)) this.warn({ code: 'twin.stream-header', message: `${this.url}, ${where}: "nominalStep" ${JSON.stringify(o.nominalStep)} is not a positive, finite step; the step is taken from the samples.` });
    this._nominalStep = this.options.nominalStep ?? this.headerStep;
    this.source = typeof o.source === 'string' ? o.source : '';
    this.options.onHeader?.(channels, this.source || this.url);
  }

  private sample(o: Record<string, unknown>, where: string): void {
    if (this.valueCount < 0) {
      this.drop(`${where}: sample after a refused header; dropped.`, 'twin.stream-no-header');
      return;
    }
    if (this.valueCount === 0 || !this._buffer) {
      this.drop(`${where}: sample before any header; send {"type":"header","channels":[…]} first. Dropped.`, 'twin.stream-no-header');
      return;
    }
    const t = o.t;
    const values = o.values;
    if (typeof t !== 'number' || !Number.isFinite(t)) {
      this.drop(`${where}: "t" is ${JSON.stringify(t)}, not a finite number; every sample needs its time. Dropped.`, 'twin.stream-sample');
      return;
    }
    if (!Array.isArray(values) || values.length !== this.valueCount) {
      this.drop(`${where}: "values" must be an array of ${this.valueCount} numbers (the header's channels after the time), got ${Array.isArray(values) ? `${values.length}` : JSON.stringify(values)}. Dropped.`, 'twin.stream-sample');
      return;
    }
    const time = t * this.timeScale;
    const buffer = this._buffer;
    const last = buffer.lastTime;
    if (!Number.isFinite(time) || (buffer.length > 0 && !Number.isFinite(time - last))) {
      this.drop(`${where}: "t" is ${t}, ${time} s: ${Number.isFinite(time) ? `the step from the last sample's ${fmt(last)} s is not finite` : 'not a finite time'}. Dropped.`, 'twin.stream-sample');
      return;
    }
    if (this.sessionSamples === 0 && buffer.length > 0 && !(time > last)) {
      // A restarted source (a replay from its start, a logger reset): a new record.
      buffer.clear();
      this.options.onState?.(this._state, `${this.url}: the source restarted at ${fmt(time)} s (before the last sample, ${fmt(last)} s); the buffer starts again.`);
    } else if (buffer.length > 0 && time <= last) {
      const what = time === last ? `repeats the time ${fmt(time)} s of the last sample` : `time ${fmt(time)} s is earlier than the last sample's ${fmt(last)} s (out of order)`;
      this.drop(`${where}: ${what}; dropped.`, time === last ? 'twin.duplicate-sample' : 'twin.out-of-order');
      return;
    }
    const out = this.scratch;
    if (!this.readValues(values, where, out)) return;
    if (!Number.isFinite(this._nominalStep) && this.sessionStart.length < 9) {
      this.sessionStart.push(time);
      if (this.sessionStart.length === 9) this._nominalStep = medianStep(this.sessionStart);
    }
    const gapTolerance = this.gapTolerance;
    if (buffer.length > 0 && this.sessionSamples > 0 && Number.isFinite(this._nominalStep) && time - last > gapTolerance * this._nominalStep) {
      this.counts.gaps++;
      this.warn({ code: 'twin.gap', message: `${this.url}, ${where}: gap of ${fmt(time - last)} s after ${fmt(last)} s, ${((time - last) / this._nominalStep).toFixed(1)} × the nominal step ${fmt(this._nominalStep)} s; records split into segments there, nothing is interpolated.` });
    }
    buffer.record(time, out);
    this.sessionSamples++;
    this.counts.samples++;
    this.lastGoodTime = time;
    this.options.onSample?.(time, out);
  }

  /**
   * The sample's values in SI into `out`; a value that is null or not finite once in SI (1e999 in the JSON, 1e306 kN
   * once in N) is missing (NaN, with a warning). False, with the sample dropped, when a value is not a number.
   */
  private readValues(values: readonly unknown[], where: string, out: Float64Array): boolean {
    for (let c = 0; c < this.channels.length; c++) {
      const v = values[this.keep[c]!];
      if (v !== null && typeof v !== 'number') {
        this.drop(`${where}: ${this.channels[c]!.name} is ${JSON.stringify(v)}, not a number. Dropped.`, 'twin.stream-sample');
        return false;
      }
      const si = v === null ? NaN : v * this.channels[c]!.factor;
      if (!Number.isFinite(si)) {
        this.counts.missing++;
        this.warn({ code: 'twin.missing-value', message: `${this.url}, ${where}: ${this.channels[c]!.name} is missing (${v === null ? 'null' : `${v}: ${si} in SI`}), kept as a missing value; the record is split into segments around it.` });
      }
      out[c] = Number.isFinite(si) ? si : NaN;
    }
    return true;
  }

  /** Time [s] of the last accepted sample (NaN before any). */
  get lastTime(): number {
    return this.lastGoodTime;
  }
}

function fmt(t: number): string {
  return String(Number(t.toPrecision(6)));
}
