import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import {
  IrregularResponse,
  PM_TP_OVER_TZ,
  ResponseError,
  bretschneiderSpectrum,
  cos2sSpreading,
  dofChannel,
  dofChannels,
  encounterFrequency,
  Environment,
  waveNumber,
  irregularSea,
  jensenMotions,
  jonswapSpectrum,
  logFrequencies,
  momentsOfTable,
  mostProbableMaximum,
  parseWamit4,
  pointMotionChannel,
  raoTableFromWamit4,
  relativeMotionChannel,
  responseSpectra,
  responseStatistics,
  seaResponseStatistics,
  spectralMoments,
  statisticsFromMoments,
  tabulatedSpectrum,
  transferFromJensen,
  transferFromRaoTable,
  type Complex,
  type TransferFunction,
} from '../../src/index.js';

const ZERO: Complex = { re: 0, im: 0 };

/** Measured variance and mean zero-up-crossing period of a record. */
function measure(values: Float64Array, dt: number): { variance: number; tz: number } {
  let mean = 0;
  for (const v of values) mean += v;
  mean /= values.length;
  let variance = 0;
  let crossings = 0;
  for (let i = 0; i < values.length; i++) {
    variance += (values[i]! - mean) ** 2;
    if (i > 0 && values[i - 1]! < mean && values[i]! >= mean) crossings++;
  }
  return { variance: variance / values.length, tz: ((values.length - 1) * dt) / crossings };
}

/** A heave-like oscillator RAO and a roll-like RAO ∝ sin β, both with a phase, for 6 DOF. */
const oscillator =
  (omegaN: number, zeta: number): TransferFunction =>
  (omega, heading, dof) => {
    const r = omega / omegaN;
    const den = { re: 1 - r * r, im: 2 * zeta * r };
    const d2 = den.re * den.re + den.im * den.im;
    const h = { re: den.re / d2, im: -den.im / d2 };
    if (dof === 2) return h;
    if (dof === 3) return { re: 0.05 * Math.sin(heading) * h.re, im: 0.05 * Math.sin(heading) * h.im };
    return ZERO;
  };

describe('response statistics from spectra', () => {
  const hs = 3;
  const tp = 10;
  const spectrum = bretschneiderSpectrum({ hs, tp });
  const wide = { omega: logFrequencies(0.3 * (2 * Math.PI) / tp, 200, 6000) };

  it('of a unit transfer function are the wave statistics: Hs and Tz = Tp / (5π/4)^{1/4}', () => {
    const unit: TransferFunction = (_w, _b, dof) => (dof === 2 ? { re: 1, im: 0 } : ZERO);
    const [heave] = responseStatistics(unit, { spectrum, heading: 0 }, [dofChannel(2, 6)], wide);
    expect(heave!.significant / hs).toBeCloseTo(1, 4);
    expect(heave!.significantAmplitude).toBeCloseTo(heave!.significant / 2, 12);
    expect(heave!.rms).toBeCloseTo(hs / 4, 3);
    expect(heave!.zeroCrossingPeriod / (tp / PM_TP_OVER_TZ)).toBeCloseTo(1, 3);
    expect(heave!.name).toBe('heave');
  });

  it('of a velocity channel have m0 equal to the wave m2 (H = iω)', () => {
    const unit: TransferFunction = (_w, _b, dof) => (dof === 2 ? { re: 1, im: 0 } : ZERO);
    const channel = { name: 'heave velocity', weights: [0, 0, 1, 0, 0, 0], derivative: 1 as const };
    const [v] = responseStatistics(unit, { spectrum, heading: 0 }, [channel], wide);
    const m = spectralMoments(spectrum, { omegaMin: wide.omega[0], omegaMax: 200, intervals: 400_000 });
    expect(v!.m0 / m.m2).toBeCloseTo(1, 3);
    const custom = { name: 'iω', transfer: (w: number): Complex => ({ re: 0, im: w }) };
    const [c] = responseStatistics(undefined, { spectrum, heading: 0 }, [custom], wide);
    expect(c!.m0 / v!.m0).toBeCloseTo(1, 12);
  });

  it('of a damped oscillator in white noise give m0 = π S0 / (2 k c) (k = 1, m = 1/ωn², c = 2ζ/ωn)', () => {
    const s0 = 0.2;
    const white = tabulatedSpectrum({ omega: [1e-3, 1e3], density: [s0, s0] });
    for (const [omegaN, zeta] of [
      [1, 0.05],
      [0.6, 0.1],
    ] as const) {
      const omega = logFrequencies(1e-3, 1e3, 20_000);
      const [heave] = responseStatistics(oscillator(omegaN, zeta), { spectrum: white, heading: 0 }, [dofChannel(2, 6)], { omega });
      const c = (2 * zeta) / omegaN;
      expect(heave!.m0 / ((Math.PI * s0) / (2 * c))).toBeCloseTo(1, 3);
    }
  });

  it('average |H|² over the cos^{2s} spreading: E[sin²(β0 + θ)] = 3/4 at β0 = 90°, 1/4 at β0 = 0 for s = 1', () => {
    const roll: TransferFunction = (_w, b, dof) => (dof === 3 ? { re: Math.sin(b), im: 0 } : ZERO);
    const channels = [dofChannel(3, 6)];
    const long = responseStatistics(roll, { spectrum, heading: Math.PI / 2 }, channels, wide)[0]!;
    const beam = responseStatistics(roll, { spectrum, heading: Math.PI / 2, spreading: cos2sSpreading(1) }, channels, { ...wide, directions: 41 })[0]!;
    const following = responseStatistics(roll, { spectrum, heading: 0, spreading: cos2sSpreading(1) }, channels, { ...wide, directions: 41 })[0]!;
    expect(beam.m0 / long.m0).toBeCloseTo(0.75, 3);
    expect(following.m0 / long.m0).toBeCloseTo(0.25, 3);
    // Turning the body by ψ is the same as turning the waves by −ψ.
    const turned = responseStatistics(roll, { spectrum, heading: Math.PI }, channels, { ...wide, bodyHeading: Math.PI / 2 })[0]!;
    expect(turned.m0 / long.m0).toBeCloseTo(1, 12);
  });

  it('give response spectra |H|² S_ζ at each frequency', () => {
    const h = oscillator(0.7, 0.08);
    const [r] = responseSpectra(h, { spectrum, heading: 0 }, [dofChannel(2, 6)], { omega: [0.4, 0.7, 1.1] });
    for (let k = 0; k < 3; k++) {
      const w = r!.omega[k]!;
      const v = h(w, 0, 2);
      expect(r!.density[k]).toBeCloseTo((v.re ** 2 + v.im ** 2) * spectrum.density(w), 14);
    }
  });

  it('have the moments of their own response spectra (momentsOfTable) at zero speed', () => {
    const h = oscillator(0.7, 0.08);
    const sea = { spectrum, heading: 1, spreading: cos2sSpreading(2) };
    const channels = [dofChannel(2, 6), dofChannel(3, 6)];
    const spectra = responseSpectra(h, sea, channels);
    const stats = responseStatistics(h, sea, channels);
    for (let c = 0; c < 2; c++) {
      const m = momentsOfTable(spectra[c]!.omega, spectra[c]!.density);
      expect(m.m0 / stats[c]!.m0).toBeCloseTo(1, 12);
      expect(m.m2 / stats[c]!.m2).toBeCloseTo(1, 12);
      expect(m.m4 / stats[c]!.m4).toBeCloseTo(1, 12);
    }
  });

  it('turn moments into periods, bandwidth and most probable maximum', () => {
    const s = statisticsFromMoments({ m0: 4, m1: 2, m2: 1.5, m4: 1 }, 3600, 'x');
    expect(s.meanPeriod).toBeCloseTo((2 * Math.PI * 4) / 2, 12);
    expect(s.zeroCrossingPeriod).toBeCloseTo(2 * Math.PI * Math.sqrt(4 / 1.5), 12);
    expect(s.bandwidth).toBeCloseTo(Math.sqrt(1 - 1.5 ** 2 / 4), 12);
    expect(s.mostProbableMaximum).toBeCloseTo(2 * Math.sqrt(2 * Math.log(3600 / s.zeroCrossingPeriod)), 12);
    expect(mostProbableMaximum(1, 1, 1)).toBe(0);
    expect(() => mostProbableMaximum(1, 1, 0)).toThrow(/durationS must be a positive duration in s, got 0/);
  });

  it('give a most probable maximum close to the exact mode of the largest of n Rayleigh amplitudes', () => {
    // Largest of n Rayleigh(σ = 1) amplitudes has density n F^{n−1} f; its mode, found here numerically,
    // tends to √(2 ln n).
    for (const n of [1000, 10_000]) {
      let best = 0;
      let bestX = 0;
      for (let x = 1; x < 6; x += 1e-4) {
        const f = x * Math.exp(-0.5 * x * x);
        const F = 1 - Math.exp(-0.5 * x * x);
        const p = n * Math.pow(F, n - 1) * f;
        if (p > best) {
          best = p;
          bestX = x;
        }
      }
      const tz = 8;
      const m0 = 1;
      const m2 = (2 * Math.PI / tz) ** 2;
      expect(Math.abs(mostProbableMaximum(m0, m2, n * tz) / bestX - 1)).toBeLessThan(0.01);
    }
  });
});

describe('point and relative motion channels', () => {
  it('give heave + y·roll − x·pitch vertically and match a small rigid rotation of the point', () => {
    const p = [30, -8, 12] as const;
    const ch = pointMotionChannel({ dofCount: 12, body: 1, point: p, derivative: 2, name: 'crane tip' });
    expect(Array.from(ch.weights)).toEqual([0, 0, 0, 0, 0, 0, 0, 0, 1, -8, -30, 0]);
    expect(ch.derivative).toBe(2);
    // Small rotation (roll a, pitch b, yaw c) of the point by the exact rotation matrix R = Rz Ry Rx.
    const [a, b, c] = [1e-6, -2e-6, 3e-6];
    const t = [0.1e-3, -0.2e-3, 0.3e-3];
    const rotate = (v: readonly number[]): number[] => {
      const [x, y, z] = v as [number, number, number];
      const y1 = y * Math.cos(a) - z * Math.sin(a);
      const z1 = y * Math.sin(a) + z * Math.cos(a);
      const x2 = x * Math.cos(b) + z1 * Math.sin(b);
      const z2 = -x * Math.sin(b) + z1 * Math.cos(b);
      return [x2 * Math.cos(c) - y1 * Math.sin(c), x2 * Math.sin(c) + y1 * Math.cos(c), z2];
    };
    const moved = rotate(p);
    const dofs = [...t, a, b, c];
    for (const [axis, idx] of [['x', 0], ['y', 1], ['z', 2]] as const) {
      const w = pointMotionChannel({ dofCount: 6, point: p, direction: axis }).weights;
      const linear = dofs.reduce((s, q, d) => s + q * w[d]!, 0);
      // second-order terms are O(angle² · |r|) ≈ 1e-10 m
      expect(linear).toBeCloseTo(t[idx]! + moved[idx]! - p[idx], 9);
    }
  });

  it('give zero elongation for a common translation and the tension of a stretched hawser', () => {
    const hawser = relativeMotionChannel({ dofCount: 12, a: { body: 0, point: [10, -28, 5] }, b: { body: 1, point: [12, 28, 5] }, direction: [2, 56, 0], scale: 1e6 });
    const w = hawser.weights;
    const common = [1, 2, 0, 0, 0, 0, 1, 2, 0, 0, 0, 0];
    expect(common.reduce((s, q, d) => s + q * w[d]!, 0)).toBeCloseTo(0, 6);
    const e = [2 / Math.hypot(2, 56), 56 / Math.hypot(2, 56)];
    const stretch = [0, 0, 0, 0, 0, 0, 0, 0.5, 0, 0, 0, 0];
    expect(stretch.reduce((s, q, d) => s + q * w[d]!, 0)).toBeCloseTo(1e6 * 0.5 * e[1]!, 6);
  });

  it('reject bad bodies, points and directions', () => {
    expect(() => pointMotionChannel({ dofCount: 6, body: 1, point: [0, 0, 0] })).toThrow(/body 1 has no DOFs 6 … 11 in a 6-DOF model/);
    expect(() => pointMotionChannel({ dofCount: 6, point: [0, Number.NaN, 0] })).toThrow(/point must be three finite coordinates/);
    expect(() => pointMotionChannel({ dofCount: 6, point: [0, 0, 0], direction: [0, 0, 0] })).toThrow(/direction vector must be non-zero/);
    expect(() => dofChannel(6, 6)).toThrow(/dof must be an integer in 0 … 5, got 6/);
    const unit: TransferFunction = () => ZERO;
    expect(() => responseStatistics(unit, { spectrum: bretschneiderSpectrum({ hs: 1, tp: 8 }), heading: 0 }, [dofChannel(2, 12)])).toThrow(
      /channel 0 \('body 0 heave'\) has 12 weights for a 6-DOF transfer function; build it with dofCount: 6/,
    );
  });
});

describe('IrregularResponse time histories', () => {
  const spectrum = jonswapSpectrum({ hs: 2.5, tp: 9, gamma: 3.3 });

  it('of a unit heave transfer reproduce the elevation at the phase reference point', () => {
    const sea = irregularSea(spectrum, { seed: 5, heading: 0.4, spreading: cos2sSpreading(2) });
    const unit: TransferFunction = (_w, _b, dof) => (dof === 2 ? { re: 1, im: 0 } : ZERO);
    const atOrigin = new IrregularResponse(sea, unit);
    const shifted = new IrregularResponse(sea, unit, { origin: { x: 80, y: -30 } });
    const out = new Float64Array(6);
    for (const t of [0, 17.3, 1234.5]) {
      expect(atOrigin.poseAt(t, out)[2]).toBeCloseTo(sea.elevation(0, 0, t), 10);
      expect(shifted.poseAt(t, out)[2]).toBeCloseTo(sea.elevation(80, -30, t), 10);
    }
  });

  it('give the exact trigonometric sum at every instant of a fixed-step clock and after irregular steps', () => {
    const sea = irregularSea(spectrum, { seed: 15 });
    const stepped = new IrregularResponse(sea, oscillator(0.8, 0.1));
    const a = new Float64Array(6);
    const times: number[] = [];
    for (let j = 0; j < 300; j++) times.push(1000 + j * 0.05);
    times.push(1017.3, 1017.3, 1020, 1020.1, 1020.2, 1020.3, 5, 5.01, 5.02);
    let worst = 0;
    for (const t of times) {
      stepped.poseAt(t, a);
      // Independent sum of the component responses at t.
      let z = 0;
      for (let i = 0; i < sea.count; i++) {
        const h = oscillator(0.8, 0.1)(sea.omega[i]!, sea.direction[i]!, 2);
        const arg = sea.omega[i]! * t + sea.phase[i]!;
        z += sea.amplitude[i]! * (h.re * Math.cos(arg) - h.im * Math.sin(arg));
      }
      worst = Math.max(worst, Math.abs(a[2]! - z));
    }
    expect(worst).toBeLessThan(1e-11);
  });

  it('give velocities and accelerations that are the time derivatives of the motions', () => {
    const sea = irregularSea(spectrum, { seed: 6 });
    const response = new IrregularResponse(sea, oscillator(0.8, 0.1));
    const a = new Float64Array(6);
    const b = new Float64Array(6);
    const v = new Float64Array(6);
    const acc = new Float64Array(6);
    const dt = 1e-4;
    const t = 321;
    response.poseAt(t + dt, a);
    response.poseAt(t - dt, b);
    response.dofRatesAt(t, 1, v);
    expect((a[2]! - b[2]!) / (2 * dt)).toBeCloseTo(v[2]!, 6);
    response.dofRatesAt(t + dt, 1, a);
    response.dofRatesAt(t - dt, 1, b);
    response.dofRatesAt(t, 2, acc);
    expect((a[2]! - b[2]!) / (2 * dt)).toBeCloseTo(acc[2]!, 5);
  });

  it('have the statistics of the spectrum within 3 % on a long record (oscillator RAO, spreading)', () => {
    const sea = irregularSea(spectrum, { seed: 7, heading: 1.3, spreading: cos2sSpreading(2), count: 200 });
    const h = oscillator(0.75, 0.08);
    const crane = pointMotionChannel({ dofCount: 6, point: [20, 8, 15], derivative: 2, name: 'crane acc' });
    const channels = [dofChannel(2, 6), dofChannel(3, 6), crane];
    const response = new IrregularResponse(sea, h, { channels });
    const dt = 0.2;
    const n = 5 * 3600 * 5; // 5 h
    const records = channels.map(() => new Float64Array(n));
    const out = new Float64Array(3);
    for (let j = 0; j < n; j++) {
      response.evaluateChannels(j * dt, out);
      for (let c = 0; c < 3; c++) records[c]![j] = out[c]!;
    }
    const discrete = seaResponseStatistics(h, sea, channels);
    const spectral = responseStatistics(h, { spectrum, heading: 1.3, spreading: cos2sSpreading(2) }, channels, { directions: 31, omega: logFrequencies(spectrum.omegaMin, spectrum.omegaMax, 2000) });
    for (let c = 0; c < 3; c++) {
      const m = measure(records[c]!, dt);
      const measuredSig = 4 * Math.sqrt(m.variance);
      expect(Math.abs(measuredSig / discrete[c]!.significant - 1)).toBeLessThan(0.03);
      expect(Math.abs(measuredSig / spectral[c]!.significant - 1)).toBeLessThan(0.03);
      expect(Math.abs(m.tz / spectral[c]!.zeroCrossingPeriod - 1)).toBeLessThan(0.03);
    }
    // The record tool gives the same samples as evaluate.
    const rec = response.record(6 + 2, 0, dt, new Float64Array(10));
    expect(rec[7]).toBeCloseTo(records[2]![7]!, 12);
  });

  it('from a BEM RAO table (barge, data/) match the spectral statistics within 3 % in every responding DOF', () => {
    const text = readFileSync(new URL('../../data/barge/barge.4', import.meta.url), 'utf8');
    const table = raoTableFromWamit4(parseWamit4(text, { fileName: 'barge.4' }));
    const transfer: TransferFunction = (w, b, d) => table.interpolate(w, b, d);
    const sea7 = jonswapSpectrum({ hs: 2, tp: 11, gamma: 2 });
    const heading = (150 * Math.PI) / 180;
    const sea = irregularSea(sea7, { seed: 3, heading, count: 300 });
    const channels = dofChannels(6);
    expect(channels.map((c) => c.name)).toEqual(['surge', 'sway', 'heave', 'roll', 'pitch', 'yaw']);
    expect(dofChannels(12)[7]!.name).toBe('body 1 sway');
    const response = new IrregularResponse(sea, transfer);
    const dt = 0.25;
    const n = 6 * 3600 * 4;
    const records = channels.map(() => new Float64Array(n));
    const out = new Float64Array(6);
    for (let j = 0; j < n; j++) {
      response.poseAt(j * dt, out);
      for (let d = 0; d < 6; d++) records[d]![j] = out[d]!;
    }
    const spectral = responseStatistics(transfer, { spectrum: sea7, heading }, channels, { omega: logFrequencies(sea7.omegaMin, sea7.omegaMax, 3000) });
    const largest = Math.max(...spectral.slice(0, 3).map((s) => s.significant));
    for (let d = 0; d < 6; d++) {
      if (d < 3 && spectral[d]!.significant < 0.05 * largest) continue;
      if (d === 5 && spectral[d]!.significant < 1e-4) continue;
      const m = measure(records[d]!, dt);
      expect(Math.abs((4 * Math.sqrt(m.variance)) / spectral[d]!.significant - 1), `dof ${d}`).toBeLessThan(0.03);
    }
  });

  it('accept the closed-form (Jensen) model as a transfer function', () => {
    const hull = { length: 100, beam: 16, draft: 6, blockCoefficient: 0.6, waterplaneCoefficient: 0.75, gmt: 1.2 };
    const jensen: TransferFunction = (omega, heading, dof) => {
      if (dof < 2 || dof > 4) return ZERO;
      const m = jensenMotions(hull, { omega, heading });
      return dof === 2 ? m.heave : dof === 3 ? m.roll : m.pitch;
    };
    const sea = irregularSea(spectrum, { seed: 9, heading: Math.PI, count: 100 });
    const response = new IrregularResponse(sea, jensen);
    const stats = seaResponseStatistics(jensen, sea, [dofChannel(2, 6), dofChannel(4, 6)]);
    const dt = 0.25;
    const n = 4 * 3600 * 4;
    const heave = new Float64Array(n);
    const out = new Float64Array(6);
    for (let j = 0; j < n; j++) heave[j] = response.poseAt(j * dt, out)[2]!;
    expect(Math.abs((4 * Math.sqrt(measure(heave, dt).variance)) / stats[0]!.significant - 1)).toBeLessThan(0.03);
    expect(stats[1]!.significant).toBeGreaterThan(0);
  });

  it('from the adapters equal RaoTable.interpolate and jensenMotions', () => {
    const text = readFileSync(new URL('../../data/side-by-side/side-by-side.4', import.meta.url), 'utf8');
    const table = raoTableFromWamit4(parseWamit4(text, { fileName: 'side-by-side.4' }));
    const fromTable = transferFromRaoTable(table);
    for (const [w, b] of [[0.5, 3.0], [0.8, 2.7], [0.8, 2.7], [1.1, 3.5]] as const) {
      for (let d = 0; d < 12; d++) expect(fromTable(w, b, d)).toEqual(table.interpolate(w, b, d));
    }
    const hull = { length: 90, beam: 18, draft: 6, blockCoefficient: 0.65, waterplaneCoefficient: 0.8, gmt: 1.5, speed: 3 };
    const fromJensen = transferFromJensen(hull);
    for (const [w, b] of [[0.6, 2.5], [0.9, 1.2], [0.9, 1.2]] as const) {
      const m = jensenMotions(hull, { omega: w, heading: b });
      expect(fromJensen(w, b, 2)).toEqual(m.heave);
      expect(fromJensen(w, b, 3)).toEqual(m.roll);
      expect(fromJensen(w, b, 4)).toEqual(m.pitch);
      expect(fromJensen(w, b, 0)).toEqual(ZERO);
    }
  });

  it('under way: felt at the encounter frequency, i.e. the elevation at the moving phase reference point', () => {
    const sea = irregularSea(spectrum, { seed: 12, heading: 2.5, spreading: cos2sSpreading(1) });
    const unit: TransferFunction = (_w, _b, dof) => (dof === 2 ? { re: 1, im: 0 } : ZERO);
    const psi = 0.4;
    const speed = 6;
    const moving = new IrregularResponse(sea, unit, { speed, bodyHeading: psi, origin: { x: 20, y: -10 } });
    const out = new Float64Array(6);
    for (const t of [0, 9.5, 333]) {
      const x = 20 + speed * t * Math.cos(psi);
      const y = -10 + speed * t * Math.sin(psi);
      expect(moving.poseAt(t, out)[2]).toBeCloseTo(sea.elevation(x, y, t), 9);
    }
    for (let i = 0; i < sea.count; i++) {
      expect(moving.timeOmega[i]).toBeCloseTo(encounterFrequency(sea.omega[i]!, sea.direction[i]! - psi, speed), 12);
    }
  });

  it('under way: spectral Tz in encounter frequency matches the time history within 3 % (head seas, Jensen hull)', () => {
    const hull = { length: 100, beam: 16, draft: 6, blockCoefficient: 0.6, waterplaneCoefficient: 0.75, gmt: 1.2, speed: 7 };
    const transfer = transferFromJensen(hull);
    const seaSpectrum = jonswapSpectrum({ hs: 3, tp: 10, gamma: 2 });
    const heading = Math.PI - 0.3;
    const sea = irregularSea(seaSpectrum, { seed: 14, heading, count: 200 });
    const channels = [dofChannel(2, 6), dofChannel(4, 6), pointMotionChannel({ dofCount: 6, point: [40, 0, 5], derivative: 2, name: 'bow acc' })];
    const response = new IrregularResponse(sea, transfer, { speed: 7, channels });
    const dt = 0.1;
    const n = 4 * 3600 * 10;
    const records = channels.map(() => new Float64Array(n));
    const out = new Float64Array(3);
    for (let j = 0; j < n; j++) {
      response.evaluateChannels(j * dt, out);
      for (let c = 0; c < 3; c++) records[c]![j] = out[c]!;
    }
    const spectral = responseStatistics(transfer, { spectrum: seaSpectrum, heading }, channels, { speed: 7, omega: logFrequencies(seaSpectrum.omegaMin, seaSpectrum.omegaMax, 2000) });
    const still = responseStatistics(transfer, { spectrum: seaSpectrum, heading }, channels, { omega: logFrequencies(seaSpectrum.omegaMin, seaSpectrum.omegaMax, 2000) });
    const discrete = seaResponseStatistics(transfer, sea, channels, { speed: 7 });
    for (let c = 0; c < 3; c++) {
      const m = measure(records[c]!, dt);
      expect(Math.abs(m.tz / spectral[c]!.zeroCrossingPeriod - 1), channels[c]!.name).toBeLessThan(0.03);
      expect(Math.abs(m.tz / discrete[c]!.zeroCrossingPeriod - 1)).toBeLessThan(0.03);
      expect(Math.abs((4 * Math.sqrt(m.variance)) / spectral[c]!.significant - 1)).toBeLessThan(0.03);
    }
    // Head seas under way: responses oscillate faster than at zero speed, and m0 of a displacement is unchanged.
    expect(spectral[0]!.zeroCrossingPeriod).toBeLessThan(0.85 * still[0]!.zeroCrossingPeriod);
    expect(spectral[0]!.m0).toBeCloseTo(still[0]!.m0, 12);
    expect(spectral[2]!.m0).toBeGreaterThan(1.3 * still[2]!.m0);
  });

  it('under way: m2 of a unit transfer is ∫ (ω − ω²U cos β / g)² S dω (deep water)', () => {
    const unit: TransferFunction = (_w, _b, dof) => (dof === 2 ? { re: 1, im: 0 } : ZERO);
    const s = bretschneiderSpectrum({ hs: 2, tp: 9 });
    const omega = logFrequencies(s.omegaMin, s.omegaMax, 4000);
    for (const beta of [Math.PI, 2.2, 0.9]) {
      const [st] = responseStatistics(unit, { spectrum: s, heading: beta }, [dofChannel(2, 6)], { speed: 5, omega });
      let m2 = 0;
      for (let k = 1; k < omega.length; k++) {
        const f = (w: number): number => (w - (w * w * 5 * Math.cos(beta)) / 9.81) ** 2 * s.density(w);
        m2 += 0.5 * (omega[k]! - omega[k - 1]!) * (f(omega[k]!) + f(omega[k - 1]!));
      }
      expect(st!.m2 / m2).toBeCloseTo(1, 10);
    }
    expect(encounterFrequency(1, Math.PI / 2, 10)).toBeCloseTo(1, 14);
    expect(encounterFrequency(1, Math.PI, 10)).toBeCloseTo(1 + 10 / 9.81, 14);
    expect(encounterFrequency(0.5, 0, 10, new Environment({ depth: 10 }))).toBeCloseTo(0.5 - waveNumber(0.5, 10) * 10, 14);
  });

  it('reject a bad transfer function or output buffer', () => {
    const sea = irregularSea(spectrum, { count: 10 });
    expect(() => new IrregularResponse(sea, 3 as unknown as TransferFunction)).toThrow(ResponseError);
    const nan: TransferFunction = () => ({ re: Number.NaN, im: 0 });
    expect(() => new IrregularResponse(sea, nan)).toThrow(/returned a non-finite value/);
    const ok = new IrregularResponse(sea, () => ZERO, { dofCount: 12 });
    expect(() => ok.poseAt(0, new Float64Array(6))).toThrow(/out has 6 entries, needs 12/);
    expect(() => ok.record(12, 0, 1, new Float64Array(2))).toThrow(/output must be an integer in 0 … 11, got 12/);
  });
});
