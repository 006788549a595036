import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { readWamit } from '../../src/io/wamit.js';
import type { HydroWarning } from '../../src/warnings.js';
import { DriftError, DriftLoads, meanDriftCoefficients, meanDriftLoad, slowDriftStd } from '../../src/hydro/drift.js';
import { irregularSea, IrregularSea } from '../../src/environment/irregular.js';
import { cos2sSpreading, jonswapSpectrum } from '../../src/environment/spectra.js';
import { FossenModel } from '../../src/motion/fossen/model.js';
import { thrown } from '../helpers/thrown.js';

const data = (ext: string): string => readFileSync(new URL(`../../data/barge/barge.${ext}`, import.meta.url), 'utf8');
const db = readWamit({ '1': data('1'), '3': data('3'), hst: data('hst'), '8': data('8') }, { baseName: 'barge' });
const diag = (values: readonly number[]): number[][] => values.map((v, i) => values.map((_, j) => (i === j ? v : 0)));

// Surge of the moored barge at low frequency: rigid mass + added mass of the longest period, a mooring spring for a
// 120 s natural period and 10 % of critical damping.
const mass = 1.025e7 + db.addedMassAt(25, 'surge', 'surge');
const stiffness = mass * ((2 * Math.PI) / 120) ** 2;
const damping = 2 * 0.1 * Math.sqrt(stiffness * mass);

/** Mean and std of surge of the FossenModel (other DOFs held stiff) under `loads`, after `skip` s. */
function fossenSurge(loads: DriftLoads, duration: number, skip: number): { mean: number; std: number } {
  const model = new FossenModel({
    mass: diag([1.025e7, 1e9, 1e9, 1e12, 1e12, 1e12]),
    addedMass: diag([mass - 1.025e7, 0, 0, 0, 0, 0]),
    damping: diag([damping, 1e9, 1e9, 1e12, 1e12, 1e12]),
    restoring: diag([stiffness, 1e9, 1e9, 1e12, 1e12, 1e12]),
    coriolis: 'none',
    fixedStep: 2,
    forces: (t, pose, velocity, out) => {
      loads.addLoads(t, pose, velocity, out);
      out[1] = 0;
      out[5] = 0; // surge only
    },
  });
  const xs: number[] = [];
  for (let t = 0; t < duration; t += 2) {
    model.advance(2);
    if (model.time >= skip) xs.push(model.pose[0]!);
  }
  return moments(xs);
}

/** The same surge oscillator m ẍ + b ẋ + k x = F_x(t) by classical RK4 at Δt = 1 s (a small independent integration). */
function rk4Surge(loads: DriftLoads, duration: number, skip: number): { mean: number; std: number } {
  const dt = 1;
  let x = 0;
  let v = 0;
  const force = (t: number) => loads.evaluate(t)[0]!;
  const xs: number[] = [];
  let f0 = force(0);
  for (let t = 0; t < duration; t += dt) {
    const fh = force(t + dt / 2);
    const f1 = force(t + dt);
    const acc = (f: number, xx: number, vv: number) => (f - damping * vv - stiffness * xx) / mass;
    const k1x = v, k1v = acc(f0, x, v);
    const k2x = v + 0.5 * dt * k1v, k2v = acc(fh, x + 0.5 * dt * k1x, v + 0.5 * dt * k1v);
    const k3x = v + 0.5 * dt * k2v, k3v = acc(fh, x + 0.5 * dt * k2x, v + 0.5 * dt * k2v);
    const k4x = v + dt * k3v, k4v = acc(f1, x + dt * k3x, v + dt * k3v);
    x += (dt / 6) * (k1x + 2 * k2x + 2 * k3x + k4x);
    v += (dt / 6) * (k1v + 2 * k2v + 2 * k3v + k4v);
    f0 = f1;
    if (t + dt >= skip) xs.push(x);
  }
  return moments(xs);
}

function moments(xs: readonly number[]): { mean: number; std: number } {
  const mean = xs.reduce((a, b) => a + b, 0) / xs.length;
  return { mean, std: Math.sqrt(xs.reduce((a, b) => a + (b - mean) ** 2, 0) / xs.length) };
}

describe('mean drift coefficients between grid points', () => {
  it('equal the database at grid points, interpolate linearly in ω and β (wrapping past 315° to 360°), fall to 0 at ω = 0', () => {
    const iP = db.periodIndex(8);
    const at = meanDriftCoefficients(db, db.omegas[iP]!, db.headings[1]!);
    expect(Array.from(at)).toEqual(Array.from(db.meanDriftLoads(iP, 1)));
    const omega = 0.5 * (db.omegas[iP]! + db.omegas[iP + 1]!);
    const mid = meanDriftCoefficients(db, omega, db.headings[1]!);
    expect(mid[0]).toBeCloseTo(0.5 * (db.meanDriftLoads(iP, 1)[0]! + db.meanDriftLoads(iP + 1, 1)[0]!), 6);
    const wrap = meanDriftCoefficients(db, db.omegas[iP]!, (337.5 * Math.PI) / 180);
    expect(wrap[1]).toBeCloseTo(0.5 * (db.meanDriftLoads(iP, 7)[1]! + db.meanDriftLoads(iP, 0)[1]!), 6);
    expect(meanDriftCoefficients(db, -2 * Math.PI + db.omegas[iP]!, 0)[0]).toBe(0);
    const long = db.omegas[db.periods.length - 1]!;
    expect(meanDriftCoefficients(db, 0.5 * long, 0)[0]).toBeCloseTo(0.5 * db.meanDriftLoads(db.periods.length - 1, 0)[0]!, 9);
  });

  it('refuse a database without drift; a direction outside a half-circle grid is interpolated across the gap (the grid rule), warned once per DriftLoads', () => {
    const noDrift = readWamit({ '1': data('1'), '3': data('3') });
    expect(thrown(() => meanDriftCoefficients(noDrift, 1, 0), DriftError).code).toBe('drift.no-coefficients');
    const one = '10 1 1 1 1';
    const three = ['10 0 1 1 0 1 0', '10 90 1 1 0 1 0', '10 180 1 1 0 1 0'].join('\n');
    const half = readWamit({ '1': one, '3': three, '8': ['0', '90', '180'].map((b) => `10 ${b} ${b} 1 1 0 1 0`).join('\n') });
    expect(meanDriftCoefficients(half, (2 * Math.PI) / 10, Math.PI / 4)[0]).toBeCloseTo(1025 * 9.81, 6);
    // Until this change: DriftError drift.heading-out-of-range. Now −45° lies 3/4 of the way across the 180°–360° gap.
    const period10 = (2 * Math.PI) / 10;
    expect(meanDriftCoefficients(half, period10, -Math.PI / 4)[0]).toBeCloseTo(1025 * 9.81, 6);
    const warnings: HydroWarning[] = [];
    const sea = irregularSea(jonswapSpectrum({ hs: 2, tp: 10 }), { count: 20, seed: 3, heading: -Math.PI / 4 });
    new DriftLoads({ database: half, sea, onWarning: (w) => warnings.push(w) });
    // One warning per kind for the 20 components: the gap, and the periods shorter than the only tabulated 10 s.
    expect(warnings.map((w) => w.code).sort()).toEqual(['drift.heading-gap', 'drift.period-extrapolated']);
    expect(warnings.filter((w) => w.code === 'drift.heading-gap')).toEqual([{ code: 'drift.heading-gap', message: 'DriftLoads: heading -45.0° lies in a 180° gap between the table\'s headings; the mean drift is interpolated across it and may be meaningless. Run the BEM code for that heading.' }]);
  });
});

describe('DriftLoads', () => {
  const spectrum = jonswapSpectrum({ hs: 3, tp: 8 });

  it('mean drift of the seeded components equals 2∫S D dω within 0.2 %; with cos² spreading, 2∫∫S G D dβ dω equals a double-sum sea within 0.5 %', () => {
    const heading = Math.PI / 6;
    const sea = irregularSea(spectrum, { count: 400, seed: 7, heading });
    const loads = new DriftLoads({ database: db, sea });
    const expected = meanDriftLoad({ database: db, spectrum, heading, points: 2000 });
    for (const dof of [0, 1, 5]) expect(Math.abs(loads.mean[dof]! / expected[dof]! - 1), `dof ${dof}`).toBeLessThan(0.002);
    // Spreading: components on a regular (ω, θ) grid with Aᵢⱼ² = 2 S(ωᵢ) Δω G(θⱼ) Δθ (an independent quadrature).
    const spreading = cos2sSpreading(1);
    const omega: number[] = [];
    const amplitude: number[] = [];
    const direction: number[] = [];
    const nw = 300;
    const nt = 90;
    const dw = (spectrum.omegaMax - spectrum.omegaMin) / nw;
    const dt = Math.PI / nt;
    for (let i = 0; i < nw; i++) {
      for (let j = 0; j < nt; j++) {
        const w = spectrum.omegaMin + (i + 0.5) * dw;
        const theta = -Math.PI / 2 + (j + 0.5) * dt;
        omega.push(w);
        direction.push(heading + theta);
        amplitude.push(Math.sqrt(2 * spectrum.density(w) * dw * spreading.density(theta) * dt));
      }
    }
    const grid = new IrregularSea({ omega, amplitude, direction, phase: omega.map(() => 0) });
    const spread = new DriftLoads({ database: db, sea: grid, model: 'mean' });
    const spreadExpected = meanDriftLoad({ database: db, spectrum, heading, spreading, points: 400, directions: 41 });
    for (const dof of [0, 1, 5]) expect(Math.abs(spread.mean[dof]! / spreadExpected[dof]! - 1), `spread dof ${dof}`).toBeLessThan(0.005);
  });

  it("Newman's force equals the double sum Σᵢ Σⱼ AᵢAⱼ ½(Dᵢ + Dⱼ) cos(ψᵢ − ψⱼ) and ramps up as r²", () => {
    const sea = irregularSea(spectrum, { count: 25, seed: 3, heading: 0.3 });
    const loads = new DriftLoads({ database: db, sea, rampDuration: 100 });
    const d = Array.from({ length: sea.count }, (_, i) => meanDriftCoefficients(db, sea.omega[i]!, sea.direction[i]!));
    for (const t of [150, 433.3, 1000]) {
      const out = new Float64Array(6);
      loads.addLoads(t, out, out, out);
      for (const dof of [0, 1, 5]) {
        let sum = 0;
        for (let i = 0; i < sea.count; i++) {
          for (let j = 0; j < sea.count; j++) {
            const psi = sea.omega[i]! * t + sea.phase[i]! - sea.omega[j]! * t - sea.phase[j]!;
            sum += sea.amplitude[i]! * sea.amplitude[j]! * 0.5 * (d[i]![dof]! + d[j]![dof]!) * Math.cos(psi);
          }
        }
        expect(out[dof]! / sum - 1).toBeCloseTo(0, 9);
      }
    }
    const early = loads.evaluate(25)[0]!;
    const full = new DriftLoads({ database: db, sea }).evaluate(25)[0]!;
    expect(early / full).toBeCloseTo((0.5 * (1 - Math.cos(Math.PI / 4))) ** 2, 12);
  });

  it("Newman's force at a time-domain model's half steps over 3 h (phases by rotation), and at scattered times, equals the double sum to 2e-12 of its range", () => {
    const sea = irregularSea(spectrum, { count: 40, seed: 5, heading: 0.2 });
    const d = Array.from({ length: sea.count }, (_, i) => meanDriftCoefficients(db, sea.omega[i]!, sea.direction[i]!));
    const doubleSum = (t: number): number => {
      let sum = 0;
      for (let i = 0; i < sea.count; i++) {
        for (let j = 0; j < sea.count; j++) {
          const psi = sea.omega[i]! * t + sea.phase[i]! - sea.omega[j]! * t - sea.phase[j]!;
          sum += sea.amplitude[i]! * sea.amplitude[j]! * 0.5 * (d[i]![0]! + d[j]![0]!) * Math.cos(psi);
        }
      }
      return sum;
    };
    const h = 0.05;
    const start = 12.3;
    const loads = new DriftLoads({ database: db, sea });
    const errors: number[] = [];
    const values: number[] = [];
    // CumminsModel's stage times start + (n + θ) h, θ = 0, ½, ½, 1 (the repeated ones are cached).
    for (let n = 0; n < 216000; n++) {
      for (const theta of [0, 0.5, 0.5, 1]) {
        const t = start + (n + theta) * h;
        const value = loads.evaluate(t)[0]!;
        if (n % 4999 === 0 && theta === 0.5) {
          const expected = doubleSum(t);
          errors.push(Math.abs(value - expected));
          values.push(Math.abs(expected));
        }
      }
    }
    const range = Math.max(...values);
    expect(range).toBeGreaterThan(0);
    expect(Math.max(...errors) / range).toBeLessThan(2e-12); // 6.7e-13 measured
    // Scattered times (each one exact), going back and forth.
    for (const t of [5000.01, 3.7, 10799.95, 10799.975, 10800, 10800.025, 7.1, 7.1, 2000]) {
      expect(Math.abs(loads.evaluate(t)[0]! - doubleSum(t)) / range, `t = ${t}`).toBeLessThan(2e-12);
    }
  });

  it('mean offset under mean drift equals K⁻¹F̄ to 1e-6 (FossenModel surge), and under Newman slow drift within 0.2 % over 10 h (RK4 surge oscillator)', () => {
    const sea = irregularSea(spectrum, { count: 200, seed: 11 });
    const meanLoads = new DriftLoads({ database: db, sea, model: 'mean' });
    const expected = meanLoads.mean[0]! / stiffness;
    expect(expected).toBeGreaterThan(0.5);
    const steady = fossenSurge(meanLoads, 3000, 2000);
    expect(Math.abs(steady.mean / expected - 1)).toBeLessThan(1e-6);
    const slow = rk4Surge(new DriftLoads({ database: db, sea }), 36000, 600);
    expect(Math.abs(slow.mean / expected - 1)).toBeLessThan(0.002); // 0.10 % with seed 11
  });

  it('slow-drift surge std of two 5 h runs (RK4 surge oscillator) within 2 % of the frequency-domain estimate (Newman force spectrum through the surge admittance)', () => {
    const estimate = slowDriftStd({ database: db, spectrum, heading: 0, dof: 0, mass, stiffness, damping });
    const stds: number[] = [];
    for (const seed of [21, 22]) {
      const sea = irregularSea(spectrum, { count: 200, seed });
      stds.push(rk4Surge(new DriftLoads({ database: db, sea }), 18000, 600).std);
    }
    const rms = Math.sqrt(stds.reduce((a, s) => a + s * s, 0) / stds.length);
    expect(estimate).toBeGreaterThan(0.1);
    expect(Math.abs(rms / estimate - 1)).toBeLessThan(0.02); // 1.6 % with seeds 21, 22
  });

  it('a user sea with one component gives the regular-wave drift A² D', () => {
    const omega = db.omegas[db.periodIndex(6)]!;
    const sea = new IrregularSea({ omega: [omega], amplitude: [1.5], direction: [0], phase: [0.4] });
    const loads = new DriftLoads({ database: db, sea });
    expect(loads.evaluate(12.3)[0]).toBeCloseTo(2.25 * db.meanDriftLoads(db.periodIndex(6), 0)[0]!, 6);
  });
});
