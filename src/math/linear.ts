/**
 * Small dense linear solvers for the 6N×6N systems of the frequency-domain equation of motion: LU with partial
 * pivoting (Golub & Van Loan, Matrix Computations, 4th ed., Alg. 3.4.1), real and complex, working in place on
 * caller-owned typed arrays so that a loop over periods and headings allocates nothing.
 * Complex matrices are interleaved row-major: element (i, j) has its real part at 2(i·n + j) and imaginary part
 * at 2(i·n + j) + 1; complex vectors are interleaved (re, im) pairs.
 */

import type { ReadonlyMatrix } from './matrix.js';
import { VesselHydroError } from '../errors.js';

/** Thrown when a pivot is exactly zero (or not finite): the matrix is singular and the system has no unique solution. */
export class SingularMatrixError extends VesselHydroError {
  /** Zero-based matrix column at which elimination found no usable pivot (not a text column: no file is read here). */
  declare readonly column: number;
  /** `what` names the matrix in the message (e.g. the RAO system) and goes into `field`; `column` is the 0-based pivot column. Code `linear.singular`. */
  constructor(column: number, what: string) {
    super('linear.singular', `${what} is singular: no non-zero pivot in column ${column} (0-based). Check that every DOF has mass/inertia and that the matrix is not all zeros in that row.`, { field: what });
    this.name = 'SingularMatrixError';
    this.column = column;
  }
}

/**
 * Factors the n×n real matrix `a` (row-major) in place into P·A = L·U (unit lower L below the diagonal, U on and
 * above it); `pivots[k]` receives the row swapped with row k. Allocates nothing.
 * @throws SingularMatrixError when a pivot column is zero
 */
export function realLuFactor(a: Float64Array, n: number, pivots: Int32Array): void {
  for (let k = 0; k < n; k++) {
    let best = k;
    let bestAbs = Math.abs(a[k * n + k]!);
    for (let i = k + 1; i < n; i++) {
      const value = Math.abs(a[i * n + k]!);
      if (value > bestAbs) {
        bestAbs = value;
        best = i;
      }
    }
    if (!(bestAbs > 0) || !Number.isFinite(bestAbs)) throw new SingularMatrixError(k, 'Real matrix');
    pivots[k] = best;
    if (best !== k) {
      for (let j = 0; j < n; j++) {
        const t = a[k * n + j]!;
        a[k * n + j] = a[best * n + j]!;
        a[best * n + j] = t;
      }
    }
    const pivot = a[k * n + k]!;
    for (let i = k + 1; i < n; i++) {
      const factor = a[i * n + k]! / pivot;
      a[i * n + k] = factor;
      if (factor === 0) continue;
      for (let j = k + 1; j < n; j++) a[i * n + j] = a[i * n + j]! - factor * a[k * n + j]!;
    }
  }
}

/**
 * Solves A·x = b with the factors of {@link realLuFactor}; `out` may alias `b`. Returns `out`.
 */
export function realLuSolve(lu: Float64Array, n: number, pivots: Int32Array, b: ArrayLike<number>, out: Float64Array): Float64Array {
  if (out !== b) for (let i = 0; i < n; i++) out[i] = b[i]!;
  for (let k = 0; k < n; k++) {
    const p = pivots[k]!;
    if (p !== k) {
      const t = out[k]!;
      out[k] = out[p]!;
      out[p] = t;
    }
  }
  for (let i = 1; i < n; i++) {
    let sum = out[i]!;
    for (let j = 0; j < i; j++) sum -= lu[i * n + j]! * out[j]!;
    out[i] = sum;
  }
  for (let i = n - 1; i >= 0; i--) {
    let sum = out[i]!;
    for (let j = i + 1; j < n; j++) sum -= lu[i * n + j]! * out[j]!;
    out[i] = sum / lu[i * n + i]!;
  }
  return out;
}

/**
 * Factors the n×n complex matrix `a` (interleaved row-major, length 2n²) in place into P·A = L·U, choosing the
 * pivot of largest |re| + |im| in each column. `pivots[k]` receives the row swapped with row k. Allocates nothing.
 * @throws SingularMatrixError when a pivot column is zero
 */
export function complexLuFactor(a: Float64Array, n: number, pivots: Int32Array): void {
  for (let k = 0; k < n; k++) {
    let best = k;
    let bestAbs = -1;
    for (let i = k; i < n; i++) {
      const at = 2 * (i * n + k);
      const value = Math.abs(a[at]!) + Math.abs(a[at + 1]!);
      if (value > bestAbs) {
        bestAbs = value;
        best = i;
      }
    }
    if (!(bestAbs > 0) || !Number.isFinite(bestAbs)) throw new SingularMatrixError(k, 'Complex matrix');
    pivots[k] = best;
    if (best !== k) {
      for (let j = 0; j < 2 * n; j++) {
        const t = a[2 * k * n + j]!;
        a[2 * k * n + j] = a[2 * best * n + j]!;
        a[2 * best * n + j] = t;
      }
    }
    const kk = 2 * (k * n + k);
    const pr = a[kk]!;
    const pi = a[kk + 1]!;
    const pAbs2 = pr * pr + pi * pi;
    // 1/pivot = conj(pivot)/|pivot|²
    const invRe = pr / pAbs2;
    const invIm = -pi / pAbs2;
    for (let i = k + 1; i < n; i++) {
      const ik = 2 * (i * n + k);
      const xr = a[ik]!;
      const xi = a[ik + 1]!;
      const fr = xr * invRe - xi * invIm;
      const fi = xr * invIm + xi * invRe;
      a[ik] = fr;
      a[ik + 1] = fi;
      if (fr === 0 && fi === 0) continue;
      for (let j = k + 1; j < n; j++) {
        const kj = 2 * (k * n + j);
        const ij = 2 * (i * n + j);
        const ur = a[kj]!;
        const ui = a[kj + 1]!;
        a[ij] = a[ij]! - (fr * ur - fi * ui);
        a[ij + 1] = a[ij + 1]! - (fr * ui + fi * ur);
      }
    }
  }
}

/**
 * Solves A·x = b (complex, interleaved) with the factors of {@link complexLuFactor}; `out` (length 2n) may alias
 * `b`. Returns `out`. Allocates nothing.
 */
export function complexLuSolve(lu: Float64Array, n: number, pivots: Int32Array, b: ArrayLike<number>, out: Float64Array): Float64Array {
  if (out !== b) for (let i = 0; i < 2 * n; i++) out[i] = b[i]!;
  for (let k = 0; k < n; k++) {
    const p = pivots[k]!;
    if (p !== k) {
      const tr = out[2 * k]!;
      const ti = out[2 * k + 1]!;
      out[2 * k] = out[2 * p]!;
      out[2 * k + 1] = out[2 * p + 1]!;
      out[2 * p] = tr;
      out[2 * p + 1] = ti;
    }
  }
  for (let i = 1; i < n; i++) {
    let sr = out[2 * i]!;
    let si = out[2 * i + 1]!;
    for (let j = 0; j < i; j++) {
      const ij = 2 * (i * n + j);
      const lr = lu[ij]!;
      const li = lu[ij + 1]!;
      const xr = out[2 * j]!;
      const xi = out[2 * j + 1]!;
      sr -= lr * xr - li * xi;
      si -= lr * xi + li * xr;
    }
    out[2 * i] = sr;
    out[2 * i + 1] = si;
  }
  for (let i = n - 1; i >= 0; i--) {
    let sr = out[2 * i]!;
    let si = out[2 * i + 1]!;
    for (let j = i + 1; j < n; j++) {
      const ij = 2 * (i * n + j);
      const ur = lu[ij]!;
      const ui = lu[ij + 1]!;
      const xr = out[2 * j]!;
      const xi = out[2 * j + 1]!;
      sr -= ur * xr - ui * xi;
      si -= ur * xi + ui * xr;
    }
    const ii = 2 * (i * n + i);
    const dr = lu[ii]!;
    const di = lu[ii + 1]!;
    const d2 = dr * dr + di * di;
    out[2 * i] = (sr * dr + si * di) / d2;
    out[2 * i + 1] = (si * dr - sr * di) / d2;
  }
  return out;
}

/** Convenience: solves the real system A·x = b (A as number[][]) and returns a new x. Allocates; not for hot loops. */
export function solveRealSystem(a: ReadonlyMatrix, b: readonly number[]): number[] {
  const n = b.length;
  if (a.length !== n || a.some((row) => row.length !== n)) throw new VesselHydroError('linear.size-mismatch', `solveRealSystem: A must be ${n}×${n} to match b.`, { field: 'a' });
  const lu = new Float64Array(n * n);
  for (let i = 0; i < n; i++) for (let j = 0; j < n; j++) lu[i * n + j] = a[i]![j]!;
  const pivots = new Int32Array(n);
  realLuFactor(lu, n, pivots);
  return Array.from(realLuSolve(lu, n, pivots, b, new Float64Array(n)));
}
