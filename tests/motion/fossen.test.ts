import { describe, expect, it } from 'vitest';
import { FossenModel, FossenModelError, eulerRateMatrixZyx } from '../../src/motion/fossen/model.js';
import { rotationMatrixZyx } from '../../src/math/rotation.js';
import { bargeCoefficients } from '../../src/motion/fossen/bargeCoefficients.js';
import { add6, freeDecay, peakMagnitudes } from './fossenHelpers.js';
import { FREE_DECAY } from './tolerances.js';

const zeros = (): number[][] => Array.from({ length: 6 }, () => [0, 0, 0, 0, 0, 0]);
const diag = (d: number[]): number[][] => d.map((v, i) => d.map((_, j) => (i === j ? v : 0)));

function matmul3(a: number[][], b: number[][]): number[][] {
  return a.map((row) => [0, 1, 2].map((j) => row[0]! * b[0]![j]! + row[1]! * b[1]![j]! + row[2]! * b[2]![j]!));
}

describe('rotationMatrixZyx and eulerRateMatrixZyx (Fossen 2011, eqs. 2.18, 2.29)', () => {
  it('equals Rz(ψ) Ry(θ) Rx(φ) built from elementary rotations', () => {
    const [phi, theta, psi] = [0.3, -0.4, 2.1];
    const rx = [[1, 0, 0], [0, Math.cos(phi), -Math.sin(phi)], [0, Math.sin(phi), Math.cos(phi)]];
    const ry = [[Math.cos(theta), 0, Math.sin(theta)], [0, 1, 0], [-Math.sin(theta), 0, Math.cos(theta)]];
    const rz = [[Math.cos(psi), -Math.sin(psi), 0], [Math.sin(psi), Math.cos(psi), 0], [0, 0, 1]];
    const expected = matmul3(matmul3(rz, ry), rx);
    const r = rotationMatrixZyx(phi, theta, psi, new Float64Array(9));
    for (let i = 0; i < 3; i++) for (let j = 0; j < 3; j++) expect(r[3 * i + j]).toBeCloseTo(expected[i]![j]!, 14);
  });

  it('maps body rates to Euler rates so that dR/dt = R S(ω)', () => {
    const [phi, theta, psi] = [0.2, 0.35, -1.2];
    const omega = [0.05, -0.03, 0.08];
    const t = eulerRateMatrixZyx(phi, theta, new Float64Array(9));
    const rates = [0, 1, 2].map((i) => t[3 * i]! * omega[0]! + t[3 * i + 1]! * omega[1]! + t[3 * i + 2]! * omega[2]!);
    const h = 1e-6;
    const rp = rotationMatrixZyx(phi + h * rates[0]!, theta + h * rates[1]!, psi + h * rates[2]!, new Float64Array(9));
    const rm = rotationMatrixZyx(phi - h * rates[0]!, theta - h * rates[1]!, psi - h * rates[2]!, new Float64Array(9));
    const r = rotationMatrixZyx(phi, theta, psi, new Float64Array(9));
    const [p, q, w] = omega as [number, number, number];
    const s = [[0, -w, q], [w, 0, -p], [-q, p, 0]];
    for (let i = 0; i < 3; i++) {
      for (let j = 0; j < 3; j++) {
        const numeric = (rp[3 * i + j]! - rm[3 * i + j]!) / (2 * h);
        let rs = 0;
        for (let k = 0; k < 3; k++) rs += r[3 * i + k]! * s[k]![j]!;
        expect(numeric).toBeCloseTo(rs, 8);
      }
    }
  });
});

describe('FossenModel free decay of a box barge (acceptance: period 1 %, log decrement 2 %)', () => {
  const zeta = 0.05;
  const coefficients = bargeCoefficients({
    length: 100,
    beam: 20,
    draft: 5,
    kg: 6,
    radiiOfGyration: [7, 26, 27],
    dampingRatios: [0, 0, zeta, zeta, zeta, 0],
  });
  const cases = [
    { dof: 2, name: 'heave', initial: 0.5 },
    { dof: 3, name: 'roll', initial: 0.05 },
    { dof: 4, name: 'pitch', initial: 0.01 },
  ];
  for (const { dof, name, initial } of cases) {
    it(`${name}: period, logarithmic decrement and decaying peaks`, () => {
      const { periods, measuredPeriod, dampedPeriod, diagonalPeriod, peaks, measuredDecrement, logDecrement } = freeDecay(coefficients, dof, initial);
      expect(periods.length).toBeGreaterThan(3);
      expect(Math.abs(measuredPeriod / dampedPeriod - 1)).toBeLessThan(FREE_DECAY.period);
      // The formula with the DOF's own diagonal inertia:
      expect(Math.abs(measuredPeriod / diagonalPeriod - 1)).toBeLessThan(0.01);
      expect(peaks.length).toBeGreaterThan(6);
      for (let k = 1; k < peaks.length; k++) expect(peaks[k]!).toBeLessThan(peaks[k - 1]!);
      expect(Math.abs(measuredDecrement / logDecrement - 1)).toBeLessThan(FREE_DECAY.decrement);
    });
  }

  it('undamped roll keeps its amplitude (never grows, loses < 0.05 % over 10 periods)', () => {
    const undamped = { ...coefficients, damping: zeros() };
    const model = new FossenModel(undamped);
    model.setState({ pose: [0, 0, 0, 0.05, 0, 0] });
    const samples: number[] = [];
    for (let k = 0; k < 5000; k++) {
      model.advance(0.02);
      samples.push(model.pose[3]!);
    }
    const peaks = peakMagnitudes(samples);
    const first = peaks[0]!;
    for (const p of peaks) {
      expect(p).toBeLessThan(0.05 * (1 + 1e-6));
      expect(p).toBeGreaterThan(first * (1 - 5e-4));
    }
  });
});

describe('FossenModel kinematics and Coriolis terms', () => {
  it('a free rigid body spinning in yaw moves in a straight line in the earth frame (C_RB, eq. 3.46)', () => {
    const mass = 2e5;
    const model = new FossenModel({
      mass: diag([mass, mass, mass, 3e6, 5e6, 5e6]),
      addedMass: zeros(),
      damping: zeros(),
      restoring: zeros(),
    });
    model.setState({ pose: [0, 0, 0, 0, 0, 0], velocity: [2, 0, 0, 0, 0, 0.3] });
    model.advance(10);
    const pose = Array.from(model.pose);
    expect(pose[0]).toBeCloseTo(20, 5);
    expect(pose[1]).toBeCloseTo(0, 5);
    expect(pose[5]).toBeCloseTo(3, 6);
    // Body-frame velocity is the earth velocity [2, 0] seen from axes turned by ψ = 3 rad.
    expect(model.velocity[0]).toBeCloseTo(2 * Math.cos(3), 5);
    expect(model.velocity[1]).toBeCloseTo(-2 * Math.sin(3), 5);
  });

  it('without the Coriolis terms the same body turns in a circle (the terms matter)', () => {
    const mass = 2e5;
    const model = new FossenModel({
      mass: diag([mass, mass, mass, 3e6, 5e6, 5e6]),
      addedMass: zeros(),
      damping: zeros(),
      restoring: zeros(),
      coriolis: 'none',
    });
    model.setState({ pose: [0, 0, 0, 0, 0, 0], velocity: [2, 0, 0, 0, 0, 0.3] });
    model.advance(10);
    // Circle of radius u/r: x = R sin ψ, y = R (1 − cos ψ).
    const radius = 2 / 0.3;
    expect(model.pose[0]).toBeCloseTo(radius * Math.sin(3), 5);
    expect(model.pose[1]).toBeCloseTo(radius * (1 - Math.cos(3)), 5);
  });

  it('conserves kinetic energy ½ νᵀ M ν with full added-mass coupling and no damping or restoring', () => {
    const c = bargeCoefficients({ length: 100, beam: 20, draft: 5, kg: 6 });
    const addedMass = c.addedMass.map((row) => row.slice());
    addedMass[1]![3] = addedMass[3]![1] = -2.4e6;
    const model = new FossenModel({ mass: c.mass, addedMass, damping: zeros(), restoring: zeros() });
    const total = add6(c.mass, addedMass);
    const energy = (nu: ArrayLike<number>): number => {
      let e = 0;
      for (let i = 0; i < 6; i++) for (let j = 0; j < 6; j++) e += 0.5 * nu[i]! * total[i]![j]! * nu[j]!;
      return e;
    };
    model.setState({ pose: [0, 0, 0, 0, 0, 0], velocity: [1.5, 0.4, 0.1, 0.02, 0.01, 0.05] });
    const e0 = energy(model.velocity);
    model.advance(60);
    expect(Math.abs(energy(model.velocity) / e0 - 1)).toBeLessThan(1e-6);
  });
});

describe('FossenModel clock: fixed steps, accumulator, pause, max sub-steps', () => {
  const coefficients = bargeCoefficients({ length: 100, beam: 20, draft: 5, kg: 6, dampingRatios: [0, 0, 0.05, 0.05, 0.05, 0] });

  it('the state at a clock time does not depend on how the time was split into advance calls', () => {
    const a = new FossenModel(coefficients);
    const b = new FossenModel(coefficients);
    const initial = { pose: [0, 0, 0.3, 0.04, 0.01, 0] };
    a.setState(initial);
    b.setState(initial);
    a.advance(12.345);
    let t = 0;
    let k = 0;
    while (t < 12.345 - 1e-12) {
      const dt = Math.min(k % 3 === 0 ? 1 / 60 : 1 / 144, 12.345 - t);
      b.advance(dt);
      t += dt;
      k++;
    }
    expect(b.time).toBeCloseTo(a.time, 10);
    // The dense output between steps equals a run whose step grid lands exactly on that time.
    const c = new FossenModel({ ...coefficients, fixedStep: 12.345 / 60 });
    c.setState(initial);
    c.advance(12.345);
    for (let i = 0; i < 6; i++) expect(a.pose[i]).toBeCloseTo(c.pose[i]!, 7);
    for (let i = 0; i < 6; i++) expect(b.pose[i]).toBeCloseTo(a.pose[i]!, 9);
    for (let i = 0; i < 6; i++) expect(b.velocity[i]).toBeCloseTo(a.velocity[i]!, 9);
  });

  it('advance(dt) always integrates exactly dt (no clock, pause or sub-step limit of its own); reset returns to the last setState', () => {
    const model = new FossenModel({ ...coefficients, fixedStep: 0.1 });
    model.setState({ pose: [0, 0, 0.3, 0, 0, 0] });
    model.advance(20);
    expect(model.time).toBeCloseTo(20, 12);
    const z20 = model.pose[2]!;
    model.reset(5);
    expect(model.time).toBe(5);
    expect(Array.from(model.pose)).toEqual([0, 0, 0.3, 0, 0, 0]);
    // Time-invariant equations: the same 20 s from t = 5 end in the same state.
    model.advance(20);
    expect(model.pose[2]).toBeCloseTo(z20, 12);
  });

  it('afterStep sees every fixed step end, on the grid, outside the integrator', () => {
    const times: number[] = [];
    const model = new FossenModel({ ...coefficients, fixedStep: 0.25, afterStep: (t) => times.push(t) });
    model.setState({ pose: [0, 0, 0.3, 0, 0, 0], time: 10 });
    for (let k = 0; k < 7; k++) model.advance(0.1);
    // The grid runs ahead of the clock by less than one step: 10.7 s of clock needs steps up to 10.75 s.
    expect(times).toEqual([10.25, 10.5, 10.75]);
    expect(model.time).toBeCloseTo(10.7, 12);
  });

  it('a throwing force leaves the state and the clock where they were', () => {
    let fail = false;
    const model = new FossenModel({
      ...coefficients,
      forces: () => {
        if (fail) throw new Error('mooring line out of reach');
      },
    });
    model.setState({ pose: [0, 0, 0.3, 0, 0, 0] });
    model.advance(1);
    const pose = Array.from(model.pose);
    fail = true;
    expect(() => model.advance(1)).toThrow('mooring line out of reach');
    expect(model.time).toBe(1);
    expect(Array.from(model.pose)).toEqual(pose);
    fail = false;
    model.advance(1);
    expect(model.time).toBe(2);
    // A failure after some completed steps stops the clock at the last of them.
    let calls = 0;
    let snapping = true;
    const late = new FossenModel({
      ...coefficients,
      forces: () => {
        if (snapping && ++calls > 100) throw new Error('line snapped');
      },
    });
    late.setState({ pose: [0, 0, 0.3, 0, 0, 0] });
    expect(() => late.advance(2)).toThrow('line snapped');
    const stopped = late.time;
    expect(stopped).toBeGreaterThan(0);
    expect(stopped).toBeLessThan(2);
    expect(Math.abs(stopped / late.fixedStep - Math.round(stopped / late.fixedStep))).toBeLessThan(1e-9);
    snapping = false;
    late.advance(0.1); // continues from there without complaint
    expect(late.time).toBeCloseTo(stopped + 0.1, 12);
  });

  it('rejects bad input with the field and the fix', () => {
    expect(() => new FossenModel({ ...coefficients, damping: [[1, 2, 3]] })).toThrow(FossenModelError);
    expect(() => new FossenModel({ ...coefficients, damping: [[1, 2, 3]] })).toThrow(
      'FossenModel: damping: must be a 6×6 matrix given as 6 rows of 6 numbers, got 1 entries',
    );
    const bad = coefficients.restoring.map((r) => r.slice());
    bad[2]![3] = Number.NaN;
    expect(() => new FossenModel({ ...coefficients, restoring: bad })).toThrow(
      'FossenModel: restoring[2][3]: must be a finite number in SI units, got NaN',
    );
    const model = new FossenModel(coefficients);
    expect(() => model.setState({ pose: [0, 0, 0] })).toThrow('FossenModel: setState.pose: needs 6 numbers');
    expect(() => model.advance(-1)).toThrow('FossenModel: advance(dt): dt must be a finite number of seconds ≥ 0, got -1');
    expect(() => new FossenModel({ ...coefficients, mass: zeros(), addedMass: zeros() })).toThrow(/singular/);
  });
});
