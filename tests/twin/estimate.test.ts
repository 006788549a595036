// estimateSeaState beyond the synthetic-truth table: the non-parametric (Bayesian) directional estimate, heave-only
// data (the 180° ambiguity it cannot resolve is reported), the standard errors against the scatter over 16 seeds,
// and bad input with its exact messages.
import { describe, expect, it } from 'vitest';
import { estimateSeaState } from '../../src/twin/estimate.js';
import { synthesizeMeasurements } from '../../src/twin/synthesize.js';
import { VesselHydroError } from '../../src/errors.js';
import { TwinError } from '../../src/twin/errors.js';
import { thrown } from '../helpers/thrown.js';
import { report } from '../helpers/report.js';
import { psvTable } from './vessels.js';

const DEG = Math.PI / 180;
const angleError = (a: number, b: number): number => Math.abs((((a - b) % (2 * Math.PI)) + 3 * Math.PI) % (2 * Math.PI) - Math.PI);
const table = psvTable(0);

describe('the Bayesian directional estimate (zero speed, PSV)', () => {
  // Drawn at random once, not used for tuning: [Hs, Tp, heading°, seed, s].
  const CASES: [number, number, number, number, number][] = [
    [2.71, 9.6, 135, 1618033988, 5.2],
    [3.9, 12.3, 255, 1414213562, 7.1],
  ];
  for (const [hs, tp, hdg, seed, s] of CASES) {
    it(`Hs ${hs} m, Tp ${tp} s, β ${hdg}°: Hs within 15 %, Tp within 10 %, mean direction within 20°, S(ω, β) ≥ 0 integrating to Hs`, () => {
      const record = synthesizeMeasurements(table, { hs, tp, heading: hdg * DEG, spreading: s, seed });
      const { heave, roll, pitch } = record.channels;
      const estimate = estimateSeaState({ time: record.time, channels: { heave, roll, pitch } }, table);
      const d = estimate.directional!;
      expect(Math.abs(d.hs / hs - 1)).toBeLessThan(0.15);
      expect(Math.abs(d.tp / tp - 1)).toBeLessThan(0.1);
      expect(angleError(d.heading, hdg * DEG) / DEG).toBeLessThan(20);
      let m0 = 0;
      const dw = d.omega[1]! - d.omega[0]!;
      const db = d.headings[1]! - d.headings[0]!;
      for (const v of d.density) {
        expect(v).toBeGreaterThanOrEqual(0);
        m0 += v * dw * db;
      }
      expect(4 * Math.sqrt(m0)).toBeCloseTo(d.hs, 9);
      expect(d.uncertainty.hs).toBeGreaterThan(0);
      expect(d.uncertainty.heading).toBeGreaterThan(0);
      expect(Number.isFinite(d.abic)).toBe(true);
    }, 60_000);
  }
});

describe('heave alone', () => {
  it('gives Hs and Tp but cannot tell the mirrored headings apart: flagged, and the heading is one of β, −β, π ± β', () => {
    const hdg = 40;
    const record = synthesizeMeasurements(table, { hs: 2.4, tp: 10.5, heading: hdg * DEG, spreading: 6, seed: 271828182 });
    const estimate = estimateSeaState({ time: record.time, channels: { heave: record.channels.heave } }, table, { directional: false });
    expect(Math.abs(estimate.hs / 2.4 - 1)).toBeLessThan(0.1);
    expect(Math.abs(estimate.tp / 10.5 - 1)).toBeLessThan(0.1);
    expect(estimate.diagnostics.headingAmbiguous).toBe(true);
    const candidates = [hdg, -hdg, 180 - hdg, 180 + hdg].map((h) => angleError(estimate.heading, h * DEG) / DEG);
    expect(Math.min(...candidates)).toBeLessThan(15);
    // the fitted model spectrum carries the measured variance (over the fitted bins)
    const { measured, modelled, bins, components } = estimate.diagnostics;
    expect(components).toEqual([{ i: 0, j: 0, part: 'auto' }]);
    let a = 0;
    let b = 0;
    for (let k = bins[0]; k <= bins[1]; k++) {
      a += measured.re[k]! * measured.resolution;
      b += modelled[k - bins[0]]! * measured.resolution;
    }
    expect(b / a).toBeGreaterThan(0.9);
    expect(b / a).toBeLessThan(1.1);
  }, 60_000);
});

describe('standard errors', () => {
  // 16 independent 20-minute records of one sea: the sample standard deviation of 16 estimates scatters by
  // 1/√(2·15) ≈ 18 % about the true one, so a factor 1.6 either way (2.6 of those) is a bound a factor-2 error fails.
  // The standard errors are those of a Gaussian sea; the synthesised sea has components of fixed amplitudes (random
  // phases only), whose record-to-record scatter is smaller when few components share a 2π/T-wide frequency bin (the
  // diagonal terms of var m̂0 are missing, see hsSamplingSpread in vessels.ts): 6000 components instead of the default
  // 1500 bring σ(Hs) of the realised Hs from 0.79 to about 0.95 of the Gaussian one (tests/twin/truth.test.ts).
  const seeds = Array.from({ length: 16 }, (_, i) => 11 * (i + 1));
  const FACTOR = 1.6;
  const COMPONENTS = 6000;
  type Name = 'hs' | 'tp' | 'heading' | 'gamma';
  type Ratios = Record<Name, { ratio: number; scatter: number; reported: number }>;
  /** Scatter of the estimates over the seeds / mean reported σ, for one sea [Hs m, Tp s, heading °, s]. */
  const scatterRatios = ([hs, tp, hdg, s]: readonly [number, number, number, number]): Ratios & { gammaMean: number; smallestTpError: number } => {
    const values = { hs: [] as number[], tp: [] as number[], heading: [] as number[], gamma: [] as number[] };
    const reported = { hs: 0, tp: 0, heading: 0, gamma: 0 };
    let smallestTpError = Infinity;
    for (const seed of seeds) {
      const record = synthesizeMeasurements(table, { hs, tp, heading: hdg * DEG, spreading: s, seed, components: COMPONENTS });
      const { heave, roll, pitch } = record.channels;
      const e = estimateSeaState({ time: record.time, channels: { heave, roll, pitch } }, table, { directional: false });
      values.hs.push(e.hs);
      values.tp.push(e.tp);
      values.heading.push(e.heading);
      values.gamma.push(e.gamma);
      smallestTpError = Math.min(smallestTpError, e.uncertainty.tp);
      for (const k of ['hs', 'tp', 'heading', 'gamma'] as const) reported[k] += e.uncertainty[k] / seeds.length;
    }
    const scatter = (x: number[]): number => {
      const m = x.reduce((a, b) => a + b, 0) / x.length;
      return Math.sqrt(x.reduce((a, b) => a + (b - m) ** 2, 0) / (x.length - 1));
    };
    const entry = (k: Name) => ({ ratio: scatter(values[k]) / reported[k], scatter: scatter(values[k]), reported: reported[k] });
    const ratios = { hs: entry('hs'), tp: entry('tp'), heading: entry('heading'), gamma: entry('gamma') };
    const gammaMean = values.gamma.reduce((a, b) => a + b, 0) / seeds.length;
    report(`Hs ${hs} m, Tp ${tp} s, β ${hdg}°, s ${s}: scatter / reported σ over ${seeds.length} seeds: Hs ${ratios.hs.ratio.toFixed(2)}, Tp ${ratios.tp.ratio.toFixed(2)}, β₀ ${ratios.heading.ratio.toFixed(2)}, γ ${ratios.gamma.ratio.toFixed(2)} (mean γ ${gammaMean.toFixed(2)} ± ${ratios.gamma.reported.toFixed(2)} for 3.3)`);
    return { ...ratios, gammaMean, smallestTpError };
  };
  const within = (ratios: Ratios, name: Name): void => {
    const { ratio, scatter, reported } = ratios[name];
    expect(ratio, `${name}: scatter ${scatter} vs reported ${reported}`).toBeGreaterThan(1 / FACTOR);
    expect(ratio, `${name}: scatter ${scatter} vs reported ${reported}`).toBeLessThan(FACTOR);
  };
  // [Hs m, Tp s, heading °, s]. The second sea (another period, heading and spreading: scatter / reported 0.72, 0.88,
  // 0.83) shows the fix is not tuned to one case; each sea takes about 30 s on a loaded machine.
  const SEAS: [number, number, number, number][] = [
    [3, 11, 150, 5],
    [2, 8, 60, 10],
  ];
  for (const sea of SEAS) {
    it(`Hs ${sea[0]} m, Tp ${sea[1]} s, β ${sea[2]}°, s ${sea[3]}: the reported σ(Hs), σ(Tp), σ(β₀) and σ(γ) match the scatter of the estimates over 16 independent seas within a factor 1.6; γ = 3.3 is recovered within 3 σ of the mean; σ(Tp) is not 0.0`, () => {
      const ratios = scatterRatios(sea);
      within(ratios, 'hs');
      within(ratios, 'tp');
      within(ratios, 'heading');
      // Issue 25: γ 5.0 ± 0.5 was shown for a γ = 3.3 recording. The mean of 16 estimates scatters by σ(γ)/4 about
      // the truth when the estimate is unbiased and σ(γ) right (the γ prior pulls towards 3.3, the truth here, so
      // this bounds the bias of the fit, not of the prior); σ(Tp) of a 20-minute record is over 0.05 s, not "± 0.0".
      within(ratios, 'gamma');
      expect(Math.abs(ratios.gammaMean - 3.3)).toBeLessThan((3 * ratios.gamma.reported) / Math.sqrt(seeds.length));
      expect(ratios.smallestTpError).toBeGreaterThan(0.05);
    }, 300_000);
  }
});

describe('bad input', () => {
  const n = 1200;
  const time = Array.from({ length: n }, (_, i) => i * 0.5);
  const wave = time.map((t) => Math.sin(0.6 * t));
  /** Code and message of a refused estimate (a TwinError, so a VesselHydroError). */
  const refusal = (record: Parameters<typeof estimateSeaState>[0], options = {}): [string, string] => {
    const e = thrown(() => estimateSeaState(record, table, options), TwinError);
    expect(e).toBeInstanceOf(VesselHydroError);
    return [e.code, e.message];
  };
  it('too short a window', () => {
    const short = time.slice(0, 200);
    expect(refusal({ time: short, channels: { heave: wave.slice(0, 200) } })).toEqual(['twin.window-too-short', 'estimateSeaState: the record spans 99.5 s (200 samples); at least 300 s and 64 samples are needed for a spectral estimate (options.minimumDuration).']);
  });
  it('a NaN sample', () => {
    const bad = [...wave];
    bad[17] = NaN;
    expect(refusal({ time, channels: { heave: bad } })).toEqual(['twin.invalid-sample', 'estimateSeaState: channel heave sample 17 (t = 8.5 s) is NaN; repair or cut out non-finite samples before estimating.']);
  });
  it('unsorted and duplicate times', () => {
    const swapped = [...time];
    swapped[5] = time[6]!;
    swapped[6] = time[5]!;
    expect(refusal({ time: swapped, channels: { heave: wave } })).toEqual(['twin.unsorted-time', 'estimateSeaState: time[6] = 2.5 s is not after time[5] = 3 s; sort the samples and remove duplicates.']);
    const duplicate = [...time];
    duplicate[9] = duplicate[8]!;
    expect(refusal({ time: duplicate, channels: { heave: wave } })).toEqual(['twin.unsorted-time', 'estimateSeaState: time[9] = 4 s is not after time[8] = 4 s; sort the samples and remove duplicates.']);
  });
  it('uneven time steps (a gap)', () => {
    const gap = time.map((t, i) => (i >= 600 ? t + 3 : t));
    expect(refusal({ time: gap, channels: { heave: wave } })).toEqual(['twin.uneven-time', 'estimateSeaState: the time step between samples 599 and 600 is 3.5 s but the mean step is 0.502502 s; the spectral analysis needs evenly spaced samples (resample or split the record at the gap).']);
  });
  it('no channels, an unknown channel', () => {
    expect(refusal({ time, channels: {} })).toEqual(['twin.no-channels', 'estimateSeaState: the record has no channels; give at least one of surge, sway, heave, roll, pitch, yaw (m, rad).']);
    expect(refusal({ time, channels: { heel: wave } as never })).toEqual(['twin.unknown-channel', "estimateSeaState: unknown channel 'heel'; the channels are surge, sway, heave, roll, pitch, yaw (m, rad)."]);
  });
  it('a record whose only channel does not vary in the band (a linear drift, which the detrend removes): twin.no-usable-channel', () => {
    expect(refusal({ time, channels: { heave: time.map((t) => 0.01 * t) } })).toEqual(['twin.no-usable-channel', 'estimateSeaState: no channel can be used: channel heave does not vary in the wave band (its spectrum is zero, to round-off of its values, up to 3.49 rad/s encounter frequency). Check the sensors or give other channels.']);
  });
  it('a transfer table without the needed DOF, a body it does not have', () => {
    const e = thrown(() => estimateSeaState({ time, channels: { heave: wave, yaw: wave } }, table), TwinError);
    expect(e.message).toBe('estimateSeaState: the transfer table has no yaw response (all zero) for body 0; drop the yaw channel or use RAOs that include it.');
    expect(e.code).toBe('twin.missing-dof');
    expect(e.field).toBe('channels.yaw');
    expect(refusal({ time, channels: { heave: wave } }, { body: 1 })).toEqual(['twin.invalid-option', 'estimateSeaState: body 1 is not in the transfer table, which has 1 body.']);
  });
});
