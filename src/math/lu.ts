/**
 * LU factorisation with partial pivoting (Golub & Van Loan, Matrix Computations, 4th ed., Alg. 3.4.1), real and
 * complex, working in place on caller-owned typed arrays so that a loop over periods and headings allocates nothing:
 * the 6N×6N equation of motion (solveRaos), M + A∞ (CumminsModel) and the dense panel-method systems (solveBem,
 * the complex factor is blocked for those).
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

/** Columns per panel of the blocked complex LU (LAPACK's NB). */
const BLOCK = 48;
/** Columns of A22 per tile of the trailing update, so that the U12 tile stays in cache. */
const TILE = 384;

/**
 * Factors the n×n complex matrix `a` (interleaved row-major, length 2n²) in place into P·A = L·U, choosing the
 * pivot of largest |re| + |im| in each column; `pivots[k]` receives the row swapped with row k. Allocates nothing.
 *
 * Blocked as LAPACK's getrf, for the dense panel-method systems of hundreds to thousands of rows: a panel of
 * `BLOCK` columns factored unblocked (Golub & Van Loan Alg. 3.4.1), row swaps applied to whole rows, U12 by a
 * unit-lower triangular solve, the trailing update A22 −= L21·U12 as a cache-tiled complex matrix product, four
 * columns of L per pass, then two, then one. Every element still receives its updates −l_ik·u_kj one at a time in
 * increasing k, as in the unblocked algorithm, so the blocking, the tile and the columns per pass change the speed,
 * not a bit of the result (tests/math/lu.test.ts checks this against the unblocked form); a system of at most
 * `BLOCK` rows (the 6N×6N equation of motion) is one panel, the unblocked algorithm itself.
 * @throws SingularMatrixError when a pivot column is zero
 */
export function complexLuFactor(a: Float64Array, n: number, pivots: Int32Array): void {
  for (let kb = 0; kb < n; kb += BLOCK) {
    const kEnd = Math.min(kb + BLOCK, n);
    factorPanel(a, n, kb, kEnd, pivots);
    if (kEnd >= n) break;
    solveBlockRow(a, n, kb, kEnd);
    subtractBlockProduct(a, n, kb, kEnd);
  }
}

/** Step 1 of {@link complexLuFactor}: the panel of columns kb … kEnd−1 (rows kb … n−1), unblocked, with pivoting. */
function factorPanel(a: Float64Array, n: number, kb: number, kEnd: number, pivots: Int32Array): void {
  const rowLength = 2 * n;
  for (let k = kb; k < kEnd; k++) {
    let best = k;
    let bestAbs = -1;
    for (let i = k; i < n; i++) {
      const at = i * rowLength + 2 * k;
      const value = Math.abs(a[at]!) + Math.abs(a[at + 1]!);
      if (value > bestAbs) {
        bestAbs = value;
        best = i;
      }
    }
    if (!(bestAbs > 0) || !Number.isFinite(bestAbs)) throw new SingularMatrixError(k, 'Complex matrix');
    pivots[k] = best;
    if (best !== k) {
      const r0 = k * rowLength;
      const r1 = best * rowLength;
      for (let j = 0; j < rowLength; j++) {
        const t = a[r0 + j]!;
        a[r0 + j] = a[r1 + j]!;
        a[r1 + j] = t;
      }
    }
    const kk = k * rowLength + 2 * k;
    const pr = a[kk]!;
    const pi = a[kk + 1]!;
    const p2 = pr * pr + pi * pi;
    const invRe = pr / p2;
    const invIm = -pi / p2;
    for (let i = k + 1; i < n; i++) {
      const ik = i * rowLength + 2 * k;
      const xr = a[ik]!;
      const xi = a[ik + 1]!;
      const fr = xr * invRe - xi * invIm;
      const fi = xr * invIm + xi * invRe;
      a[ik] = fr;
      a[ik + 1] = fi;
      if (fr === 0 && fi === 0) continue;
      // update the rest of the panel row
      let u = kk + 2;
      let x = ik + 2;
      const xEnd = i * rowLength + 2 * kEnd;
      for (; x < xEnd; x += 2, u += 2) {
        const ur = a[u]!;
        const ui = a[u + 1]!;
        a[x] = a[x]! - (fr * ur - fi * ui);
        a[x + 1] = a[x + 1]! - (fr * ui + fi * ur);
      }
    }
  }
}

/** Step 2: U12 = L11⁻¹ A12 (rows kb … kEnd−1, columns kEnd … n−1). */
function solveBlockRow(a: Float64Array, n: number, kb: number, kEnd: number): void {
  const rowLength = 2 * n;
  for (let k = kb; k < kEnd; k++) {
    const rk = k * rowLength;
    for (let i = k + 1; i < kEnd; i++) {
      const ri = i * rowLength;
      const lr = a[ri + 2 * k]!;
      const li = a[ri + 2 * k + 1]!;
      for (let j = 2 * kEnd; j < rowLength; j += 2) {
        const ur = a[rk + j]!;
        const ui = a[rk + j + 1]!;
        a[ri + j] = a[ri + j]! - (lr * ur - li * ui);
        a[ri + j + 1] = a[ri + j + 1]! - (lr * ui + li * ur);
      }
    }
  }
}

/**
 * Step 3: A22 −= L21 U12, tiled over columns so the U12 tile stays in cache; four rows of U12 per pass over a row
 * of A22 (fewer loads and stores of A22 than two; about 10 % faster for the ~900-row PSV systems).
 */
function subtractBlockProduct(a: Float64Array, n: number, kb: number, kEnd: number): void {
  const rowLength = 2 * n;
  for (let j0 = 2 * kEnd; j0 < rowLength; j0 += 2 * TILE) {
    const j1 = Math.min(rowLength, j0 + 2 * TILE);
    for (let i = kEnd; i < n; i++) {
      const ri = i * rowLength;
      let k = kb;
      for (; k + 3 < kEnd; k += 4) {
        const l0r = a[ri + 2 * k]!, l0i = a[ri + 2 * k + 1]!;
        const l1r = a[ri + 2 * k + 2]!, l1i = a[ri + 2 * k + 3]!;
        const l2r = a[ri + 2 * k + 4]!, l2i = a[ri + 2 * k + 5]!;
        const l3r = a[ri + 2 * k + 6]!, l3i = a[ri + 2 * k + 7]!;
        const u0 = k * rowLength;
        const u1 = u0 + rowLength;
        const u2 = u1 + rowLength;
        const u3 = u2 + rowLength;
        for (let j = j0; j < j1; j += 2) {
          const ar = a[u0 + j]!, ai = a[u0 + j + 1]!;
          const br = a[u1 + j]!, bi = a[u1 + j + 1]!;
          const cr = a[u2 + j]!, ci = a[u2 + j + 1]!;
          const dr = a[u3 + j]!, di = a[u3 + j + 1]!;
          a[ri + j] = a[ri + j]! - (l0r * ar - l0i * ai) - (l1r * br - l1i * bi) - (l2r * cr - l2i * ci) - (l3r * dr - l3i * di);
          a[ri + j + 1] = a[ri + j + 1]! - (l0r * ai + l0i * ar) - (l1r * bi + l1i * br) - (l2r * ci + l2i * cr) - (l3r * di + l3i * dr);
        }
      }
      for (; k + 1 < kEnd; k += 2) {
        const l0r = a[ri + 2 * k]!, l0i = a[ri + 2 * k + 1]!;
        const l1r = a[ri + 2 * k + 2]!, l1i = a[ri + 2 * k + 3]!;
        const u0 = k * rowLength;
        const u1 = u0 + rowLength;
        for (let j = j0; j < j1; j += 2) {
          const ar = a[u0 + j]!, ai = a[u0 + j + 1]!;
          const br = a[u1 + j]!, bi = a[u1 + j + 1]!;
          a[ri + j] = a[ri + j]! - (l0r * ar - l0i * ai) - (l1r * br - l1i * bi);
          a[ri + j + 1] = a[ri + j + 1]! - (l0r * ai + l0i * ar) - (l1r * bi + l1i * br);
        }
      }
      if (k < kEnd) {
        const l0r = a[ri + 2 * k]!, l0i = a[ri + 2 * k + 1]!;
        const u0 = k * rowLength;
        for (let j = j0; j < j1; j += 2) {
          const ar = a[u0 + j]!, ai = a[u0 + j + 1]!;
          a[ri + j] = a[ri + j]! - (l0r * ar - l0i * ai);
          a[ri + j + 1] = a[ri + j + 1]! - (l0r * ai + l0i * ar);
        }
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
