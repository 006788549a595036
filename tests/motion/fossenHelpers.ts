/**
 * Shared measurement helpers for the Fossen tests: zero up-crossings and peaks of a sampled signal, and the
 * exact single-mode reference (effective inertia with the unrestrained DOFs eliminated), and the free-decay
 * measurement shared by tests/motion/fossen.test.ts and the validation page (tools/docs/validation.ts).
 */
import { FossenModel } from '../../src/motion/fossen/model.js';
import type { BargeCoefficients } from '../../src/motion/fossen/bargeCoefficients.js';

/** Times of zero up-crossings of samples `x` taken every `dt` from t = 0 (linear interpolation). */
export function upCrossings(x: ArrayLike<number>, dt: number): number[] {
  const out: number[] = [];
  for (let i = 1; i < x.length; i++) {
    const a = x[i - 1]!, b = x[i]!;
    if (a < 0 && b >= 0) out.push((i - 1 + a / (a - b)) * dt);
  }
  return out;
}

/** |value| of local extrema (parabolic refinement through three samples), in time order. */
export function peakMagnitudes(x: ArrayLike<number>): number[] {
  const out: number[] = [];
  for (let i = 1; i < x.length - 1; i++) {
    const a = x[i - 1]!, b = x[i]!, c = x[i + 1]!;
    if ((b > a && b >= c) || (b < a && b <= c)) {
      const denom = a - 2 * b + c;
      const s = denom === 0 ? 0 : (0.5 * (a - c)) / denom;
      out.push(Math.abs(b - 0.25 * (a - c) * s));
    }
  }
  return out;
}

/**
 * Effective inertia of DOF `i` when the DOFs in `free` (no restoring, no damping) move with it:
 * M_ii − M_iF M_FF⁻¹ M_Fi (their momentum stays zero). `m` is M_RB + M_A as rows.
 */
export function effectiveInertia(m: number[][], i: number, free: number[]): number {
  // Solve M_FF x = M_Fi by Gaussian elimination (small, well conditioned).
  const n = free.length;
  const a = free.map((r) => free.map((c) => m[r]![c]!));
  const rhs = free.map((r) => m[r]![i]!);
  for (let k = 0; k < n; k++) {
    for (let r = k + 1; r < n; r++) {
      const f = a[r]![k]! / a[k]![k]!;
      for (let c = k; c < n; c++) a[r]![c]! -= f * a[k]![c]!;
      rhs[r]! -= f * rhs[k]!;
    }
  }
  const x = new Array<number>(n).fill(0);
  for (let k = n - 1; k >= 0; k--) {
    let s = rhs[k]!;
    for (let c = k + 1; c < n; c++) s -= a[k]![c]! * x[c]!;
    x[k] = s / a[k]![k]!;
  }
  let s = m[i]![i]!;
  for (let k = 0; k < n; k++) s -= m[i]![free[k]!]! * x[k]!;
  return s;
}

/** Elementwise sum of two 6×6 matrices. */
export function add6(a: number[][], b: number[][]): number[][] {
  return a.map((row, i) => row.map((v, j) => v + b[i]![j]!));
}

/** A free decay of one DOF by FossenModel and its single-mode reference (see {@link freeDecay}). */
export interface FreeDecay {
  /** Sample interval [s] and the 3001 samples of the DOF from t = 0 [m or rad]. */
  dt: number;
  samples: number[];
  /** Analytic damped period 2π/ω_d [s] and logarithmic decrement 2πζ/√(1 − ζ²) of the single mode. */
  dampedPeriod: number;
  logDecrement: number;
  /** The period 2π√((M + A)_ii / C_ii) with the DOF's own diagonal inertia [s]. */
  diagonalPeriod: number;
  /** Periods between zero up-crossings [s] and their mean. */
  periods: number[];
  measuredPeriod: number;
  /** Peak magnitudes above 10⁻³ of the release, and the decrements ln(pₖ/pₖ₊₂) of peaks 2 … 9, with their mean. */
  peaks: number[];
  decrements: number[];
  measuredDecrement: number;
  /** The analytic decay x₀e^{−ζωₙt}(cos ω_d t + ζ/√(1−ζ²) sin ω_d t) released from rest at x₀. */
  exact: (t: number) => number;
}

/**
 * Releases `dof` from rest at `initial` (every other DOF at zero) in a FossenModel of `coefficients` and measures its
 * period and decrement against the single mode whose inertia is M + A with surge, sway and yaw eliminated (they have
 * no restoring and keep zero momentum): the procedure of tests/motion/fossen.test.ts and of the validation page.
 */
export function freeDecay(coefficients: BargeCoefficients, dof: number, initial: number): FreeDecay {
  const model = new FossenModel(coefficients);
  const pose = [0, 0, 0, 0, 0, 0];
  pose[dof] = initial;
  model.setState({ pose, velocity: [0, 0, 0, 0, 0, 0] });
  const dt = 0.02;
  const samples: number[] = [model.pose[dof]!];
  for (let k = 0; k < 3000; k++) {
    model.advance(dt);
    samples.push(model.pose[dof]!);
  }
  const total = add6(coefficients.mass, coefficients.addedMass);
  const m = effectiveInertia(total, dof, [0, 1, 5]);
  const c = coefficients.restoring[dof]![dof]!;
  const b = coefficients.damping[dof]![dof]!;
  const wn = Math.sqrt(c / m);
  const z = b / (2 * Math.sqrt(c * m));
  const wd = wn * Math.sqrt(1 - z * z);
  const crossings = upCrossings(samples, dt);
  const periods = crossings.slice(1).map((t, i) => t - crossings[i]!);
  const peaks = peakMagnitudes(samples).filter((p) => p > 1e-3 * initial);
  // Peaks alternate in sign every half period: two steps apart = one full period.
  const decrements = peaks.slice(2, 10).map((p, k) => Math.log(peaks[k]! / p));
  return {
    dt,
    samples,
    dampedPeriod: (2 * Math.PI) / wd,
    logDecrement: (2 * Math.PI * z) / Math.sqrt(1 - z * z),
    diagonalPeriod: 2 * Math.PI * Math.sqrt(total[dof]![dof]! / c),
    periods,
    measuredPeriod: periods.reduce((s, v) => s + v, 0) / periods.length,
    peaks,
    decrements,
    measuredDecrement: decrements.reduce((s, v) => s + v, 0) / decrements.length,
    exact: (t) => initial * Math.exp(-z * wn * t) * (Math.cos(wd * t) + (z / Math.sqrt(1 - z * z)) * Math.sin(wd * t)),
  };
}
