// Transfer tables and synthetic records of the twin against independent values: jensenMotions itself at the grid
// points; a record sample by sample against the sum of the sea's components through the table, written out here;
// its statistics against those seaResponseStatistics computes from the same sea's components (variance and, under
// way, the zero-crossing period in encounter frequency, to the beating of a 2 h record), the noise level asked for
// and the elevation's Hs.
import { describe, expect, it } from 'vitest';
import { cos2sSpreading, dofChannel, irregularSea, jensenMotions, jonswapSpectrum, seaResponseStatistics, transferFromRaoTable } from '../../src/index.js';
import { raoTableFromJensen } from '../../src/twin/transfer.js';
import { synthesizeMeasurements } from '../../src/twin/synthesize.js';
import { TwinError } from '../../src/twin/errors.js';
import { thrown } from '../helpers/thrown.js';
import { hsSamplingSpread } from './vessels.js';

const hull = { length: 80, beam: 18, draft: 5.8, blockCoefficient: 0.7, waterplaneCoefficient: 0.85, gmt: 2.1, speed: 4 };

describe('raoTableFromJensen', () => {
  it('holds jensenMotions at every grid point (heave, roll, pitch; surge, sway, yaw zero)', () => {
    const table = raoTableFromJensen(hull, { periods: [4, 7, 10, 15], headings: [0, 1, 2, 3, 4, 5] });
    for (let p = 0; p < 4; p++) {
      for (let h = 0; h < 6; h++) {
        const m = jensenMotions(hull, { omega: (2 * Math.PI) / table.periods[p]!, heading: table.headings[h]! });
        expect(table.value(p, h, 2)).toEqual(m.heave);
        expect(table.value(p, h, 3)).toEqual(m.roll);
        expect(table.value(p, h, 4)).toEqual(m.pitch);
        for (const d of [0, 1, 5]) expect(table.value(p, h, d)).toEqual({ re: 0, im: 0 });
      }
    }
  });
  it('default grid: 80 periods 2–40 s, headings every 5°; interpolation within 1 % of the model between grid points', () => {
    const table = raoTableFromJensen(hull);
    expect(table.periods.length).toBe(80);
    expect(table.periods[0]).toBeCloseTo(2, 12);
    expect(table.periods[79]).toBeCloseTo(40, 12);
    expect(table.headings.length).toBe(72);
    const w = (2 * Math.PI) / 9.3;
    const b = 2.2;
    const m = jensenMotions(hull, { omega: w, heading: b });
    const t = table.interpolate(w, b, 2);
    expect(Math.hypot(t.re - m.heave.re, t.im - m.heave.im) / Math.hypot(m.heave.re, m.heave.im)).toBeLessThan(0.01);
  });
});

describe('synthesizeMeasurements', () => {
  const table = raoTableFromJensen(hull);
  const record = synthesizeMeasurements(table, { hs: 3, tp: 10, heading: 2.5, spreading: 4, speed: 4, duration: 7200, noise: 0, seed: 99 });
  it('each sample is the sum of the sea’s components through the table at the moving ship (e^{+iωt}, encounter phase, none above the table)', () => {
    const { sea } = record.truth;
    const transfer = transferFromRaoTable(table);
    const omegaTop = (2 * Math.PI) / table.periods[0]!;
    // Response of DOF d at time t: Σ Re{H(ωᵢ, βᵢ) Aᵢ e^{i(ωᵢ t − kᵢ cos βᵢ U t + φᵢ)}}, the ship at x = U t (heading 0).
    const expected = (d: number | null, t: number): number => {
      let sum = 0;
      for (let i = 0; i < sea.count; i++) {
        const w = sea.omega[i]!;
        const h = d === null ? { re: 1, im: 0 } : w > omegaTop * (1 + 1e-9) ? { re: 0, im: 0 } : transfer(w, sea.direction[i]!, d);
        const psi = w * t - sea.waveNumber[i]! * Math.cos(sea.direction[i]!) * 4 * t + sea.phase[i]!;
        sum += sea.amplitude[i]! * (h.re * Math.cos(psi) - h.im * Math.sin(psi));
      }
      return sum;
    };
    for (const [name, d] of [['heave', 2], ['roll', 3], ['pitch', 4], ['waveElevation', null]] as const) {
      const x = record.channels[name];
      const scale = Math.sqrt(x.reduce((a, v) => a + v * v, 0) / x.length);
      for (let i = 0; i < x.length; i += 997) expect(Math.abs(x[i]! - expected(d, record.time[i]!)), `${name} at t = ${record.time[i]} s`).toBeLessThan(1e-9 * scale);
    }
  });
  it('variance and encounter-frequency zero-crossing period of each DOF match seaResponseStatistics of the same sea within 4 % and 1.5 % (a 2 h record)', () => {
    const stats = seaResponseStatistics(transferFromRaoTable(table), record.truth.sea, [2, 3, 4].map((d) => dofChannel(d, 6)), { speed: 4 });
    // The record is exact (test above); what remains is its finite length: components closer than ~1/T in encounter
    // frequency beat instead of averaging out (seed 99: variance +0.1 %, +2.0 %, −3.4 %; Tz +1.0 %, +0.7 %, +1.2 %).
    ['heave', 'roll', 'pitch'].forEach((name, c) => {
      const x = record.channels[name as 'heave']!;
      const mean = x.reduce((a, b) => a + b, 0) / x.length;
      const variance = x.reduce((a, b) => a + (b - mean) ** 2, 0) / x.length;
      expect(Math.abs(variance / stats[c]!.m0 - 1), name).toBeLessThan(0.04);
      let crossings = 0;
      for (let i = 1; i < x.length; i++) if (x[i - 1]! - mean < 0 && x[i]! - mean >= 0) crossings++;
      const tz = 7200 / crossings;
      expect(Math.abs(tz / stats[c]!.zeroCrossingPeriod - 1), name).toBeLessThan(0.015);
    });
    // the elevation at the ship: Hs of the synthesised sea (4√ of its variance; −0.17 % with seed 99)
    const z = record.channels.waveElevation;
    const zm = z.reduce((a, b) => a + b, 0) / z.length;
    expect(Math.abs((4 * Math.sqrt(z.reduce((a, b) => a + (b - zm) ** 2, 0) / z.length)) / (4 * Math.sqrt(record.truth.sea.variance)) - 1)).toBeLessThan(0.005);
    expect(record.time.length).toBe(14401);
    expect(record.time[1]).toBe(0.5);
  });
  it('adds white noise of the asked fraction of each channel’s standard deviation, seeded', () => {
    const clean = synthesizeMeasurements(table, { hs: 2, tp: 8, heading: 1, noise: 0, seed: 5, duration: 1200 });
    const noisy = synthesizeMeasurements(table, { hs: 2, tp: 8, heading: 1, noise: 0.05, seed: 5, duration: 1200 });
    const again = synthesizeMeasurements(table, { hs: 2, tp: 8, heading: 1, noise: 0.05, seed: 5, duration: 1200 });
    expect(again.channels.roll).toEqual(noisy.channels.roll);
    const d = noisy.channels.roll.map((v, i) => v - clean.channels.roll[i]!);
    const std = Math.sqrt(d.reduce((a, b) => a + b * b, 0) / d.length);
    // The standard deviation of 2401 Gaussian samples scatters by 1/√(2n) = 1.4 % (seed 5: −2.2 %).
    expect(Math.abs(std / noisy.truth.noiseStd.roll - 1)).toBeLessThan(0.035);
    const x = clean.channels.roll;
    const m = x.reduce((a, b) => a + b, 0) / x.length;
    expect(noisy.truth.noiseStd.roll / Math.sqrt(x.reduce((a, b) => a + (b - m) ** 2, 0) / x.length)).toBeCloseTo(0.05, 6);
    expect(noisy.truth.noiseStd.yaw).toBe(0);
  });
  it('bad input: twin.invalid-input with the field and the exact message', () => {
    const refusal = (run: () => unknown): [string, string | undefined, string] => {
      const e = thrown(run, TwinError);
      return [e.code, e.field, e.message];
    };
    expect(refusal(() => synthesizeMeasurements(table, { hs: 2, tp: 8, heading: 0, duration: 0 }))).toEqual(['twin.invalid-input', 'duration', 'synthesizeMeasurements: duration must be a positive time in s, got 0.']);
    expect(refusal(() => synthesizeMeasurements(table, { hs: 2, tp: 8, heading: 0, body: 1 }))).toEqual(['twin.invalid-input', 'body', 'synthesizeMeasurements: body 1 is not in the 1-body transfer table.']);
  });
});

describe('hsSamplingSpread (the test helper behind the synthetic-truth bounds)', () => {
  // The Hs a 20-minute record realises scatters over independent phase draws as the helper predicts: the sample
  // standard deviation of 4σ over 30 seeds (its own relative scatter ≈ 1/√58 ≈ 13 %) within 35 % of the prediction.
  for (const [tp, headingDeg, speed] of [[14, 0, 0], [13, 30, 5]] as const) {
    it(`Tp ${tp} s, β ${headingDeg}°, U ${speed} m/s, encountered elevation at the ship`, () => {
      const spectrum = jonswapSpectrum({ hs: 3, tp });
      const duration = 1200;
      const n = 2401;
      const deviations: number[] = [];
      let predicted = 0;
      for (let seed = 1; seed <= 30; seed++) {
        const sea = irregularSea(spectrum, { count: 1500, binning: 'uniform', seed, heading: (headingDeg * Math.PI) / 180, spreading: cos2sSpreading(4) });
        predicted += hsSamplingSpread(sea, speed, duration) / 30;
        let sum = 0;
        let sum2 = 0;
        for (let i = 0; i < n; i++) {
          const t = i * 0.5;
          const z = sea.elevation(speed * t, 0, t);
          sum += z;
          sum2 += z * z;
        }
        deviations.push((4 * Math.sqrt(sum2 / n - (sum / n) ** 2)) / (4 * Math.sqrt(sea.variance)) - 1);
      }
      const mean = deviations.reduce((a, b) => a + b, 0) / deviations.length;
      const std = Math.sqrt(deviations.reduce((a, d) => a + (d - mean) ** 2, 0) / (deviations.length - 1));
      expect(predicted).toBeGreaterThan(0.02);
      expect(std / predicted, `sample σ ${(100 * std).toFixed(2)} %, predicted ${(100 * predicted).toFixed(2)} %`).toBeGreaterThan(0.65);
      expect(std / predicted, `sample σ ${(100 * std).toFixed(2)} %, predicted ${(100 * predicted).toFixed(2)} %`).toBeLessThan(1.35);
    }, 60_000);
  }
});
