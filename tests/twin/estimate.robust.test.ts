// Issue 24: estimateSeaState on hostile records. A dead sensor (all zero, or constant through toSeaStateInput of a
// CSV), amplitudes ×1e±150, one 1e300 spike or a 1e-6 s step gave an internal SpectrumError ("jonswap: gamma … got
// NaN") or a silent Hs 0 m, Tp 5 s, γ 3.3 with NaN uncertainties; a constant channel that the linear detrend left at
// round-off gave heading 180° for a 150° sea; speed 1e6 m/s ran over 60 s. Now an unusable channel is named in a
// `twin.channel-dropped` warning and the estimate is the one of the other channels (the same numbers as leaving it
// out); none left is `twin.no-usable-channel`; the analysis runs at a power-of-two scale, so results scale with the
// amplitudes; options are bounded.
import { describe, expect, it } from 'vitest';
import { estimateSeaState, type MotionRecord, type SeaStateEstimate } from '../../src/twin/estimate.js';
import { synthesizeMeasurements } from '../../src/twin/synthesize.js';
import { TwinError } from '../../src/twin/errors.js';
import { ProcessRecorder, readMeasurementCsv, type HydroWarning } from '../../src/index.js';
import { thrown } from '../helpers/thrown.js';
import { psvTable } from './vessels.js';

const DEG = Math.PI / 180;
const table = psvTable(0);
// A 10-minute record at 2 Hz of a 150° sea (short enough for a quick fit; the parametric estimate only).
const source = synthesizeMeasurements(table, { hs: 2.5, tp: 10, heading: 150 * DEG, spreading: 5, seed: 3, duration: 600 });
const { heave, roll, pitch } = source.channels;
const OPTIONS = { directional: false, minimumDuration: 300 } as const;

/** The estimate and the warnings it gave. */
function estimate(record: MotionRecord, options = {}): { e: SeaStateEstimate; warnings: HydroWarning[] } {
  const warnings: HydroWarning[] = [];
  const e = estimateSeaState(record, table, { ...OPTIONS, ...options, onWarning: (w) => warnings.push(w) });
  return { e, warnings };
}
const numbers = (e: SeaStateEstimate): number[] => [e.hs, e.tp, e.gamma, e.heading, e.spreading, e.uncertainty.hs, e.uncertainty.tp, e.uncertainty.gamma];
let heavePitchOnly: SeaStateEstimate | null = null;
const withoutRoll = (): SeaStateEstimate => (heavePitchOnly ??= estimate({ time: source.time, channels: { heave, pitch } }).e);

describe('a dead sensor is named and left out; the estimate is that of the other channels', () => {
  for (const [label, value] of [['all zero', 0], ['constant 0.1 rad', 0.1]] as const) {
    it(`roll ${label}: a twin.channel-dropped warning naming roll, and the numbers of heave + pitch alone`, () => {
      const { e, warnings } = estimate({ time: source.time, channels: { heave, roll: roll.map(() => value), pitch } });
      expect(warnings.map((w) => w.code)).toEqual(['twin.channel-dropped']);
      expect(warnings[0]!.message).toBe(`estimateSeaState: channel roll is constant (${value === 0 ? 'all zero' : 'every sample 0.1'}): a dead sensor; the estimate uses the other channels.`);
      expect(e.diagnostics.channels).toEqual(['heave', 'pitch']);
      expect(e.diagnostics.dropped.map((d) => [d.channel, d.reason])).toEqual([['roll', 'constant']]);
      expect(numbers(e)).toEqual(numbers(withoutRoll()));
      expect(Math.abs(e.heading / DEG - 150)).toBeLessThan(15);
    }, 120_000);
  }
  it('through readMeasurementCsv and toSeaStateInput of a CSV whose roll column is stuck at 0 deg: the same warning and numbers', () => {
    const recorder = new ProcessRecorder({ channels: [{ name: 'psv.heave', unit: 'm' }, { name: 'psv.roll', unit: 'deg' }, { name: 'psv.pitch', unit: 'deg' }], capacity: source.time.length });
    source.time.forEach((t, i) => recorder.record(t, [heave[i]!, 0, (pitch[i]! * 180) / Math.PI]));
    const input = readMeasurementCsv(recorder.toCSV(17), { fileName: 'dead-roll.csv' }).toSeaStateInput();
    const { e, warnings } = estimate(input);
    expect(warnings.map((w) => w.message)).toEqual(['estimateSeaState: channel roll is constant (all zero): a dead sensor; the estimate uses the other channels.']);
    const reference = withoutRoll();
    expect(Math.abs(e.hs / reference.hs - 1)).toBeLessThan(1e-6);
    expect(Math.abs(e.tp / reference.tp - 1)).toBeLessThan(1e-6);
  }, 120_000);
  it('every channel dead: twin.no-usable-channel naming each (it was a NaN fit)', () => {
    const e = thrown(() => estimateSeaState({ time: source.time, channels: { heave: heave.map(() => 0), roll: roll.map(() => 0.02) } }, table), TwinError);
    expect([e.code, e.field]).toEqual(['twin.no-usable-channel', 'channels.heave']);
    expect(e.message).toBe('estimateSeaState: no channel can be used: channel heave is constant (all zero): a dead sensor; channel roll is constant (every sample 0.02): a dead sensor. Check the sensors or give other channels.');
  });
  it('a channel stuck at one value for more than half of the record is dropped as stuck', () => {
    const stuck = roll.map((v, i) => (i < 0.6 * roll.length ? 0.01 : v));
    const { e, warnings } = estimate({ time: source.time, channels: { heave, roll: stuck, pitch } });
    expect(e.diagnostics.dropped.map((d) => [d.channel, d.reason])).toEqual([['roll', 'stuck']]);
    expect(warnings[0]!.message).toBe('estimateSeaState: channel roll holds the value 0.01 for more than half of the record: a stuck sensor; the estimate uses the other channels.');
    expect(numbers(e)).toEqual(numbers(withoutRoll()));
  }, 120_000);
});

describe('one 1e300 spike', () => {
  it('heave with one sample of 1e300: dropped, naming the sample and its time; the estimate is that of roll + pitch (it was Hs 0, NaN uncertainties)', () => {
    const spiked = [...heave];
    spiked[500] = 1e300;
    const { e, warnings } = estimate({ time: source.time, channels: { heave: spiked, roll, pitch } });
    expect(e.diagnostics.dropped.map((d) => [d.channel, d.reason])).toEqual([['heave', 'spike']]);
    expect(warnings[0]!.message).toMatch(/^estimateSeaState: channel heave sample 500 \(t = 250 s\) is 1e\+300, [0-9.]+e\+[0-9]+ robust standard deviations from the median -?[0-9.e-]+ \(more than 100\): a spike; repair or cut it out; the estimate uses the other channels\.$/);
    const reference = estimate({ time: source.time, channels: { roll, pitch } }).e;
    expect(numbers(e)).toEqual(numbers(reference));
    expect(e.hs).toBeGreaterThan(0);
  }, 120_000);
});

describe('scale: amplitudes ×1e±150 give the estimate scaled, not an overflow', () => {
  it('×1e150 and ×1e-150: Hs and σ(Hs) scale by the factor, Tp, γ, heading and s are unchanged (it was Hs 0, Tp 5 s, NaN)', () => {
    const base = estimate({ time: source.time, channels: { heave, roll, pitch } }).e;
    for (const factor of [1e150, 1e-150]) {
      const scaled = estimate({ time: source.time, channels: { heave: heave.map((v) => v * factor), roll: roll.map((v) => v * factor), pitch: pitch.map((v) => v * factor) } }).e;
      expect(Math.abs(scaled.hs / (base.hs * factor) - 1), `hs ×${factor}`).toBeLessThan(1e-9);
      expect(Math.abs(scaled.uncertainty.hs / (base.uncertainty.hs * factor) - 1)).toBeLessThan(1e-6);
      for (const k of ['tp', 'gamma', 'heading', 'spreading'] as const) expect(Math.abs(scaled[k] / base[k] - 1), `${k} ×${factor}`).toBeLessThan(1e-9);
      expect(Math.abs(scaled.spectrum.density[40]! / (base.spectrum.density[40]! * factor * factor) - 1)).toBeLessThan(1e-9);
      expect(Math.abs(scaled.diagnostics.measured.re[7 * 9]! / (base.diagnostics.measured.re[7 * 9]! * factor * factor) - 1)).toBeLessThan(1e-9);
    }
  }, 180_000);
  it('a channel 40 orders of magnitude below the others is dropped (check its units)', () => {
    const { e } = estimate({ time: source.time, channels: { heave, roll: roll.map((v) => v * 1e-40), pitch } });
    expect(e.diagnostics.dropped.map((d) => [d.channel, d.reason])).toEqual([['roll', 'scale']]);
  }, 120_000);
});

describe('time step and options', () => {
  it('a 1e-6 s step: twin.window-too-short saying the resolution leaves no bin in the band (it was a flat-channel error about 0.00 rad/s)', () => {
    const time = source.time.map((_, i) => i * 1e-6);
    const e = thrown(() => estimateSeaState({ time, channels: { heave, roll, pitch } }, table, { minimumDuration: 0 }), TwinError);
    expect([e.code, e.field]).toEqual(['twin.window-too-short', 'time']);
    expect(e.message).toMatch(/^estimateSeaState: the Welch resolution 2\.45e\+4 rad\/s \(segments of 256 samples × 0\.000001 s\) leaves 0 frequency bins up to 3\.50 rad\/s, fewer than 8; give a longer record/);
    const one = [...source.time];
    for (let i = 600; i < one.length; i++) one[i] = one[i]! - 0.5 + 1e-6;
    expect(thrown(() => estimateSeaState({ time: one, channels: { heave } }, table), TwinError).code).toBe('twin.uneven-time');
  });
  it('speed 1e6 m/s is twin.invalid-option at once (it ran over 60 s), as are bad ranges, prior, encounterMax and minimumDuration', () => {
    const record = { time: source.time, channels: { heave } };
    const started = performance.now();
    const fast = thrown(() => estimateSeaState(record, table, { speed: 1e6 }), TwinError);
    expect(performance.now() - started).toBeLessThan(1000);
    expect([fast.code, fast.field, fast.message]).toEqual(['twin.invalid-option', 'speed', 'estimateSeaState: speed 1000000 m/s is beyond ±50 m/s (97 knots, faster than any ship whose motions RAOs describe); give the speed in m/s.']);
    const bad: [object, string][] = [
      [{ tpRange: [25, 3] }, 'tpRange'],
      [{ gammaRange: [0.5, 7] }, 'gammaRange'],
      [{ spreadingRange: [0, 40] }, 'spreadingRange'],
      [{ gammaPrior: { mean: 3.3, sigmaLn: 0 } }, 'gammaPrior'],
      [{ encounterMax: NaN }, 'encounterMax'],
      [{ minimumDuration: -1 }, 'minimumDuration'],
    ];
    for (const [options, field] of bad) {
      const e = thrown(() => estimateSeaState(record, table, options), TwinError);
      expect([e.code, e.field], JSON.stringify(options)).toEqual(['twin.invalid-option', field]);
    }
  });
});
