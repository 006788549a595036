// The live WebSocket source (src/twin/stream.ts) with a fake WebSocket: the CSV reader's checks made incrementally
// (order, repeats, gaps, missing values, unknown channels, bad JSON lines) with their exact messages, units to SI,
// a refused header keeping the last good data, a restarted source, and reconnection after a dropped socket.
import { afterEach, describe, expect, it, vi } from 'vitest';
import { MeasurementStream, VesselHydroError, type HydroWarning, type StreamState, type WebSocketLike } from '../../src/index.js';

/** A fake socket the test drives: `open()`, `send(text)`, `drop(code)`. */
class FakeSocket implements WebSocketLike {
  static made: FakeSocket[] = [];
  onopen: ((event: unknown) => void) | null = null;
  onmessage: ((event: { data: unknown }) => void) | null = null;
  onclose: ((event: { code: number; reason: string }) => void) | null = null;
  onerror: ((event: unknown) => void) | null = null;
  closed: { code?: number; reason?: string } | undefined;
  constructor(readonly url: string) {
    FakeSocket.made.push(this);
  }
  close(code?: number, reason?: string): void {
    this.closed = { ...(code !== undefined && { code }), ...(reason !== undefined && { reason }) };
  }
  open(): void {
    this.onopen?.({});
  }
  send(data: unknown): void {
    this.onmessage?.({ data });
  }
  drop(code = 1006, reason = ''): void {
    this.onerror?.({});
    this.onclose?.({ code, reason });
  }
}

const URL = 'ws://ship:8765';
const HEADER = JSON.stringify({ type: 'header', channels: ['time [s]', 'psv.heave [m]', 'psv.roll [deg]', 'hawser [kN]'], nominalStep: 0.5, source: 'test.csv' });
const sample = (t: number, values: unknown[] = [1, 2, 3]): string => JSON.stringify({ type: 'sample', t, values });

function setup(options: Partial<ConstructorParameters<typeof MeasurementStream>[0]> = {}) {
  FakeSocket.made = [];
  const warnings: HydroWarning[] = [];
  const errors: VesselHydroError[] = [];
  const states: [StreamState, string][] = [];
  const samples: { t: number; v: number[] }[] = [];
  const stream = new MeasurementStream({
    url: URL,
    WebSocket: FakeSocket,
    onWarning: (w) => warnings.push(w),
    onError: (e) => errors.push(e),
    onState: (s, m) => states.push([s, m]),
    onSample: (t, v) => samples.push({ t, v: Array.from(v) }),
    ...options,
  });
  stream.connect();
  const socket = FakeSocket.made[0]!;
  socket.open();
  return { stream, socket, warnings, errors, states, samples };
}

afterEach(() => {
  vi.useRealTimers();
});

describe('MeasurementStream: samples and units', () => {
  it('accepts a header and samples (one per message or several JSON lines in one), converting to SI', () => {
    const { stream, socket, warnings, samples, states } = setup();
    expect(states.map((s) => s[0])).toEqual(['connecting', 'open']);
    socket.send(HEADER);
    socket.send(sample(0, [0.5, 90, 2]));
    socket.send(`${sample(0.5, [0.25, -45, 1])}\n${JSON.stringify({ t: 1, values: [0, 0, 0] })}\n`);
    expect(warnings).toEqual([]);
    expect(samples.map((s) => s.t)).toEqual([0, 0.5, 1]);
    expect(samples[0]!.v[0]).toBe(0.5);
    expect(samples[0]!.v[1]).toBeCloseTo(Math.PI / 2, 15);
    expect(samples[0]!.v[2]).toBe(2000);
    const record = stream.toRecord()!;
    expect(record.source).toBe('test.csv');
    expect(record.nominalStep).toBe(0.5);
    expect(Array.from(record.time)).toEqual([0, 0.5, 1]);
    expect(record.toSeaStateInput().channels.roll![1]).toBeCloseTo(-Math.PI / 4, 15);
    expect(stream.counts).toEqual({ messages: 3, samples: 3, dropped: 0, gaps: 0, missing: 0 });
  });

  it('drops samples out of order and repeated times, reports gaps and keeps missing values as NaN', () => {
    const { stream, socket, warnings } = setup();
    socket.send(HEADER);
    for (const t of [0, 0.5, 1]) socket.send(sample(t));
    socket.send(sample(0.75)); // message 5
    socket.send(sample(1)); // message 6
    socket.send(sample(3)); // message 7: gap of 2 s = 4 × 0.5 s
    socket.send(sample(3.5, [null, 2, 3])); // message 8
    expect(warnings).toEqual([
      { code: 'twin.out-of-order', message: `${URL}, message 5: time 0.75 s is earlier than the last sample's 1 s (out of order); dropped.` },
      { code: 'twin.duplicate-sample', message: `${URL}, message 6: repeats the time 1 s of the last sample; dropped.` },
      { code: 'twin.gap', message: `${URL}, message 7: gap of 2 s after 1 s, 4.0 × the nominal step 0.5 s; records split into segments there, nothing is interpolated.` },
      { code: 'twin.missing-value', message: `${URL}, message 8: psv.heave is missing (null), kept as a missing value; the record is split into segments around it.` },
    ]);
    const record = stream.toRecord()!;
    expect(Array.from(record.time)).toEqual([0, 0.5, 1, 3, 3.5]);
    expect(record.segments).toEqual([{ start: 0, end: 3 }, { start: 3, end: 4 }]);
    expect(stream.counts).toMatchObject({ samples: 5, dropped: 2, gaps: 1, missing: 1 });
  });

  it('finds the nominal step from the first steps when the header gives none', () => {
    const { stream, socket, warnings } = setup();
    socket.send(JSON.stringify({ type: 'header', channels: ['time [s]', 'a.heave [m]'] }));
    for (let i = 0; i < 12; i++) socket.send(JSON.stringify({ t: 0.2 * i, values: [i] }));
    socket.send(JSON.stringify({ t: 4, values: [0] }));
    expect(stream.nominalStep).toBeCloseTo(0.2, 12);
    expect(warnings.map((w) => w.code)).toEqual(['twin.gap']);
  });

  it('reports bad JSON lines, wrong messages and wrong sizes with message, line and column, and goes on', () => {
    const { socket, warnings, samples } = setup();
    socket.send(sample(0)); // before any header
    socket.send(HEADER);
    socket.send(`${sample(0)}\n{"t": 0.5, "values": [1, 2,`);
    socket.send('[1, 2]');
    socket.send(JSON.stringify({ type: 'hello' }));
    socket.send(sample(1, [1, 2]));
    socket.send(sample(1, [1, 'x', 3]));
    socket.send(JSON.stringify({ t: 'soon', values: [1, 2, 3] }));
    socket.send(sample(0.5));
    expect(samples.map((s) => s.t)).toEqual([0, 0.5]);
    const messages = warnings.map((w) => `${w.code}: ${w.message}`);
    expect(messages[0]).toBe(`twin.stream-no-header: ${URL}, message 1: sample before any header; send {"type":"header","channels":[…]} first. Dropped.`);
    expect(messages[1]).toMatch(new RegExp(`^twin\\.stream-json: ${URL}, message 3, line 2, column 28: not JSON \\(.*\\); the line is skipped\\.$`));
    expect(messages.slice(2)).toEqual([
      `twin.stream-message: ${URL}, message 4: a JSON object {"type": "header" | "sample" | "end", …} was expected; the line is skipped.`,
      `twin.stream-message: ${URL}, message 5: unknown message type "hello"; use "header", "sample" or "end".`,
      `twin.stream-sample: ${URL}, message 6: "values" must be an array of 3 numbers (the header's channels after the time), got 2. Dropped.`,
      `twin.stream-sample: ${URL}, message 7: psv.roll is "x", not a number. Dropped.`,
      `twin.stream-sample: ${URL}, message 8: "t" is "soon", not a finite number; every sample needs its time. Dropped.`,
    ]);
  });
});

describe('MeasurementStream: headers, restarts and connection', () => {
  it('refuses a header with an unknown channel or unit; samples are ignored and the last good data kept', () => {
    const { stream, socket, errors, warnings } = setup();
    socket.send(HEADER);
    socket.send(sample(0));
    socket.send(sample(0.5));
    socket.send(JSON.stringify({ type: 'header', channels: ['time [s]', 'psv.heave [m]', 'engine rpm [m]'] }));
    socket.send(JSON.stringify({ type: 'header', channels: ['time [s]', 'psv.heave [furlong]'] }));
    socket.send(sample(1));
    expect(errors.map((e) => [e.code, e.message])).toEqual([
      ['twin.unknown-channel', `${URL}, message 4, channel 3: channel 'engine rpm [m]' is not a measurement the twin knows; name it <body>.<surge|sway|heave|roll|pitch|yaw>, <body>.<point>.<ax|ay|az>, a tension with a force unit (N, kN, MN), or wave / <probe>.elevation. Samples are ignored until a valid header arrives; the twin keeps its last data.`],
      ['twin.unknown-unit', expect.stringMatching(/^ws:\/\/ship:8765, message 5, channel 2: channel 'psv.heave' has the unknown unit 'furlong'; use one of s, ms, .* Samples are ignored until a valid header arrives; the twin keeps its last data\.$/)],
    ]);
    expect(warnings.map((w) => w.code)).toEqual(['twin.stream-no-header']);
    expect(Array.from(stream.toRecord()!.time)).toEqual([0, 0.5]);
    // With unknownChannels: 'ignore' the channel is skipped and the rest kept.
    const second = setup({ unknownChannels: 'ignore' });
    second.socket.send(JSON.stringify({ type: 'header', channels: ['time [s]', 'engine rpm [m]', 'psv.heave [cm]'] }));
    second.socket.send(sample(0, [1500, 250]));
    expect(second.samples).toEqual([{ t: 0, v: [2.5] }]);
    expect(second.warnings.map((w) => w.code)).toEqual(['twin.unknown-channel']);
    // A header left with no channel besides the time is refused.
    const third = setup({ unknownChannels: 'ignore' });
    third.socket.send(JSON.stringify({ type: 'header', channels: ['time [s]', 'engine rpm [m]'] }));
    expect(third.errors.map((e) => e.code)).toEqual(['twin.no-channels']);
    expect(third.stream.buffer).toBeUndefined();
  });

  it('starts the buffer again when a new session restarts its time (a replay from the start)', () => {
    const { stream, socket, states, warnings } = setup();
    socket.send(HEADER);
    for (const t of [0, 0.5, 1, 1.5]) socket.send(sample(t));
    socket.send(HEADER);
    socket.send(sample(0));
    socket.send(sample(0.5));
    expect(warnings).toEqual([]);
    expect(Array.from(stream.toRecord()!.time)).toEqual([0, 0.5]);
    expect(states.at(-1)![1]).toBe(`${URL}: the source restarted at 0 s (before the last sample, 1.5 s); the buffer starts again.`);
  });

  it('reconnects after a dropped socket with a doubling delay, keeps its data, and gives up after the attempts', () => {
    vi.useFakeTimers();
    const { stream, socket, states, errors } = setup({ reconnect: { delay: 0.5, maxDelay: 1, attempts: 2 } });
    socket.send(HEADER);
    socket.send(sample(0));
    socket.drop(1006);
    expect(stream.state).toBe('reconnecting');
    expect(states.at(-1)![1]).toBe(`${URL}: connection closed (code 1006); reconnecting in 0.5 s.`);
    vi.advanceTimersByTime(499);
    expect(FakeSocket.made.length).toBe(1);
    vi.advanceTimersByTime(1);
    expect(FakeSocket.made.length).toBe(2);
    FakeSocket.made[1]!.drop(1006); // could not connect
    expect(states.at(-1)![1]).toBe(`${URL}: could not connect (code 1006); reconnecting in 1.0 s.`);
    vi.advanceTimersByTime(1000);
    FakeSocket.made[2]!.drop(1006);
    expect(stream.state).toBe('failed');
    expect(errors.map((e) => e.message)).toEqual([`${URL}: could not connect (code 1006); gave up after 2 attempts. The twin keeps its last data; connect again when the source is back.`]);
    expect(Array.from(stream.toRecord()!.time)).toEqual([0]);
    // A connection that opens resets the count; close() stops reconnecting.
    stream.connect();
    FakeSocket.made[3]!.open();
    expect(stream.state).toBe('open');
    stream.close();
    expect(FakeSocket.made[3]!.closed).toEqual({ code: 1000, reason: 'closed by the page' });
    expect(stream.state).toBe('closed');
    vi.advanceTimersByTime(60_000);
    expect(FakeSocket.made.length).toBe(4);
  });

  it('reports a URL the WebSocket constructor refuses, and a missing WebSocket', () => {
    class Refusing extends FakeSocket {
      constructor(url: string) {
        super(url);
        throw new SyntaxError(`The URL '${url}' is invalid.`);
      }
    }
    const errors: VesselHydroError[] = [];
    const stream = new MeasurementStream({ url: 'ship:8765', WebSocket: Refusing, onError: (e) => errors.push(e) });
    stream.connect();
    expect(stream.state).toBe('failed');
    expect(errors[0]!.message).toBe("ship:8765: cannot connect (The URL 'ship:8765' is invalid.); give a URL such as ws://127.0.0.1:8765.");
    const saved = (globalThis as { WebSocket?: unknown }).WebSocket;
    (globalThis as { WebSocket?: unknown }).WebSocket = undefined;
    try {
      expect(() => new MeasurementStream({ url: URL })).toThrow('MeasurementStream: no WebSocket here; pass options.WebSocket (e.g. the ws package in Node).');
    } finally {
      (globalThis as { WebSocket?: unknown }).WebSocket = saved;
    }
  });
});

describe('MeasurementStream: overflow, options and errors (issue 24)', () => {
  it('a value that overflows once in SI (1e306 kN) is missing with a warning; t = 1e307 min is dropped', () => {
    const { stream, socket, warnings, samples } = setup();
    socket.send(JSON.stringify({ type: 'header', channels: ['time [min]', 'psv.heave [m]', 'hawser [kN]'] }));
    socket.send(JSON.stringify({ type: 'sample', t: 0, values: [1, 1e306] }));
    socket.send('{"type":"sample","t":0.5,"values":[1e999,2]}');
    socket.send(JSON.stringify({ type: 'sample', t: 1e307, values: [1, 2] }));
    expect(samples.map((s) => s.t)).toEqual([0, 30]);
    expect(Number.isNaN(samples[0]!.v[1]!)).toBe(true);
    expect(Number.isNaN(samples[1]!.v[0]!)).toBe(true);
    expect(samples[1]!.v[1]).toBe(2000);
    expect(warnings.map((w) => w.message)).toEqual([
      `${URL}, message 2: hawser is missing (1e+306: Infinity in SI), kept as a missing value; the record is split into segments around it.`,
      `${URL}, message 3: psv.heave is missing (Infinity: Infinity in SI), kept as a missing value; the record is split into segments around it.`,
      `${URL}, message 4: "t" is 1e+307, Infinity s: not a finite time. Dropped.`,
    ]);
    expect(stream.counts).toMatchObject({ samples: 2, dropped: 1, missing: 2 });
    expect(stream.lastTime).toBe(30);
    // A step from the last sample that overflows is dropped too.
    socket.send(JSON.stringify({ type: 'header', channels: ['time [s]', 'psv.heave [m]'] }));
    socket.send(JSON.stringify({ type: 'sample', t: -1.7e308, values: [1] }));
    socket.send(JSON.stringify({ type: 'sample', t: 1.7e308, values: [1] }));
    expect(warnings[warnings.length - 1]!.message).toBe(`${URL}, message 7: "t" is 1.7e+308, 1.7e+308 s: the step from the last sample's -1.7e+308 s is not finite. Dropped.`);
    expect(stream.lastTime).toBe(-1.7e308);
  });
  it('refuses capacity 1e12, 1.5, 1 and NaN at construction (twin.invalid-option), before any message', () => {
    for (const capacity of [1e12, 1.5, 1, Number.NaN, 1_000_001]) {
      const e = (() => {
        try {
          new MeasurementStream({ url: URL, WebSocket: FakeSocket, capacity });
        } catch (error) {
          return error as VesselHydroError;
        }
        throw new Error('accepted');
      })();
      expect(e).toBeInstanceOf(VesselHydroError);
      expect([e.code, e.field]).toEqual(['twin.invalid-option', 'capacity']);
      expect(e.message).toBe(`MeasurementStream ${URL}: option capacity must be a whole number of samples from 2 to 1000000, got ${capacity}.`);
    }
    expect(() => new MeasurementStream({ url: URL, WebSocket: FakeSocket, capacity: 1_000_000 })).not.toThrow();
    expect(() => new MeasurementStream({ url: URL, WebSocket: FakeSocket, gapTolerance: 0 })).toThrow(/option gapTolerance must be a number ≥ 1/);
    expect(() => new MeasurementStream({ url: URL, WebSocket: FakeSocket, nominalStep: -1 })).toThrow(/option nominalStep must be a positive, finite time step in s, got -1/);
  });
  it('an error while handling a message goes to onError (here one thrown by onSample), and the stream goes on', () => {
    let calls = 0;
    const { socket, errors, warnings } = setup({
      onSample: () => {
        calls++;
        if (calls === 1) throw new RangeError('the page failed');
      },
    });
    socket.send(HEADER);
    socket.send(`${sample(0)}\n${sample(0.5)}`);
    expect(calls).toBe(2);
    expect(errors.map((e) => [e.code, e.message])).toEqual([['twin.stream-error', `${URL}, message 2, line 1: the page failed`]]);
    expect(warnings).toEqual([]);
  });
  it('a header nominalStep that overflows in s (1e307 min) or is negative is ignored with a warning', () => {
    const { stream, socket, warnings } = setup();
    socket.send(JSON.stringify({ type: 'header', channels: ['time [min]', 'psv.heave [m]'], nominalStep: 1e307 }));
    expect(Number.isNaN(stream.nominalStep)).toBe(true);
    expect(warnings.map((w) => w.code)).toEqual(['twin.stream-header']);
  });
});
