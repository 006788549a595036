// Hostile live sessions for MeasurementStream (issue 24): seeded sequences of good and bad headers, samples with
// overflowing or wrong values and times, junk lines, and absurd options. Nothing is thrown out of `receive` (every
// error goes to onError as a TwinError with a code), and the buffer only ever holds finite, increasing times and
// finite-or-missing (NaN) values.
import { describe, expect, it } from 'vitest';
import { MeasurementStream, TwinError, VesselHydroError, type HydroWarning, type MeasurementStreamOptions, type WebSocketLike } from '../../src/index.js';
import { seeded } from '../helpers/fuzz.js';

class QuietSocket implements WebSocketLike {
  onopen = null;
  onmessage = null;
  onclose = null;
  onerror = null;
  close(): void {}
}

const HEADERS = [
  '{"type":"header","channels":["time [s]","psv.heave [m]","psv.roll [deg]","hawser [kN]"],"nominalStep":0.5}',
  '{"type":"header","channels":["time [min]","psv.heave [mm]","psv.roll [rad]","hawser [MN]"],"nominalStep":1e307}',
  '{"type":"header","channels":["time [ms]","psv.heave [cm]","psv.roll [deg]","hawser [N]"]}',
  '{"type":"header","channels":["time [s]","psv.heave [furlong]","psv.roll [deg]","hawser [kN]"]}',
  '{"type":"header","channels":["time [s]","psv.heave [m]","psv.heave [m]","hawser [kN]"]}',
  '{"type":"header","channels":"time [s]"}',
  '{"type":"header","channels":["t [s]","psv.heave [m]","psv.roll [deg]","hawser [kN]"],"nominalStep":-2}',
];
const HOSTILE_VALUES = ['1e999', '-1e999', '1e306', '-1e306', '1e308', 'null', '"x"', 'true', '[]', '{}', '0', '-0.5', '2'];
const HOSTILE_TIMES = ['1e307', '1e999', '-1e999', '-1', 'null', '"12"', '1e-320', '0', '1e300'];
const JUNK = ['{', 'not json', '[1,2,3]', '"text"', '{"type":"nonsense"}', '{"type":"end","reason":"done"}', '', '{"t":1}', '{"type":"sample","t":1,"values":[1,2]}'];

const OPTIONS: Partial<MeasurementStreamOptions>[] = [{}, { capacity: 5 }, { capacity: 1e12 }, { capacity: 1.5 }, { capacity: Number.NaN }, { gapTolerance: 0 }, { gapTolerance: Number.NaN }, { nominalStep: -1 }, { nominalStep: 0.25 }, { capacity: 2, unknownChannels: 'ignore' }];

/** One message: a header, a sample (good or with a hostile time or value), several lines at once, or junk. */
function message(pick: (n: number) => number, clock: { t: number }): string {
  const kind = pick(10);
  if (kind === 0) return HEADERS[pick(HEADERS.length)]!;
  if (kind === 1) return JUNK[pick(JUNK.length)]!;
  clock.t += pick(8) === 0 ? -1 : 0.5 * (1 + pick(3));
  const values = [String(Math.sin(clock.t)), String(3 * Math.cos(clock.t)), String(100 + clock.t)];
  const t = kind === 2 ? HOSTILE_TIMES[pick(HOSTILE_TIMES.length)]! : String(clock.t);
  if (kind >= 3 && kind <= 5) values[pick(3)] = HOSTILE_VALUES[pick(HOSTILE_VALUES.length)]!;
  const line = `{"type":"sample","t":${t},"values":[${values.join(',')}]}`;
  return kind === 6 ? `${line}\n${JUNK[pick(JUNK.length)]}\n${line}` : line;
}

describe('MeasurementStream on hostile sessions', () => {
  it('200 seeded sessions of 60 messages: no throw out of receive, every error a TwinError, the buffer finite and ordered', () => {
    const pick = seeded(808);
    const counts = { sessions: 0, refusedOptions: 0, samples: 0, errors: 0, missing: 0 };
    for (let s = 0; s < 200; s++) {
      const errors: VesselHydroError[] = [];
      const warnings: HydroWarning[] = [];
      const accepted: number[] = [];
      const insane: number[] = [];
      const options = OPTIONS[pick(OPTIONS.length)]!;
      let stream: MeasurementStream;
      try {
        // (An expect inside onSample would throw into the stream, which routes it to onError: check after.)
        stream = new MeasurementStream({ url: 'ws://fuzz', WebSocket: QuietSocket, onError: (e) => errors.push(e), onWarning: (w) => warnings.push(w), onSample: (t, v) => {
          accepted.push(t);
          if (!Number.isFinite(t) || v.some((x) => !Number.isNaN(x) && !Number.isFinite(x))) insane.push(t);
        }, ...options });
      } catch (error) {
        expect(error).toBeInstanceOf(TwinError);
        expect((error as TwinError).code).toBe('twin.invalid-option');
        expect(['capacity', 'gapTolerance', 'nominalStep']).toContain((error as TwinError).field);
        counts.refusedOptions++;
        continue;
      }
      const clock = { t: 0 };
      stream.receive(HEADERS[pick(3)]!);
      for (let m = 0; m < 60; m++) expect(() => stream.receive(message(pick, clock))).not.toThrow();
      expect(insane).toEqual([]);
      for (const e of errors) {
        expect(e).toBeInstanceOf(TwinError);
        expect(e.code).not.toBe('twin.stream-error'); // nothing threw inside the stream
        expect(e.code).toMatch(/^twin\.[a-z-]+$/);
      }
      for (const w of warnings) expect(w.code).toMatch(/^twin\.[a-z-]+$/);
      const record = stream.toRecord();
      if (record !== undefined) {
        for (let i = 0; i < record.time.length; i++) {
          expect(Number.isFinite(record.time[i]!)).toBe(true);
          if (i > 0) expect(record.time[i]!).toBeGreaterThan(record.time[i - 1]!);
        }
        for (const column of record.values) for (const v of column) expect(Number.isNaN(v) || Number.isFinite(v)).toBe(true);
      }
      expect(stream.counts.samples).toBe(accepted.length);
      counts.sessions++;
      counts.samples += accepted.length;
      counts.errors += errors.length;
      counts.missing += stream.counts.missing;
    }
    expect(counts.refusedOptions).toBeGreaterThan(50);
    expect(counts.sessions).toBeGreaterThan(50);
    expect(counts.samples).toBeGreaterThan(1000);
    expect(counts.errors).toBeGreaterThan(50); // refused headers
    expect(counts.missing).toBeGreaterThan(100); // overflow and null values kept as missing
  });
});
