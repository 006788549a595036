/**
 * The nearest positive semidefinite matrix in the Frobenius norm (Higham 1988, "Computing a nearest symmetric
 * positive semidefinite matrix", Linear Algebra Appl. 103): the symmetric matrix with its negative eigenvalues set
 * to zero.
 */
import { isPositiveDefinite } from './cholesky.js';
import { symmetricEigen } from './eigen.js';

/** Scratch of {@link projectPsd} for n×n matrices. */
export interface PsdScratch {
  /** n² entries. */
  readonly work: Float64Array;
  /** n eigenvalues. */
  readonly values: Float64Array;
  /** n² entries, eigenvectors as columns. */
  readonly vectors: Float64Array;
}

/** A {@link PsdScratch} for n×n matrices. */
export function psdScratch(n: number): PsdScratch {
  return { work: new Float64Array(n * n), values: new Float64Array(n), vectors: new Float64Array(n * n) };
}

/**
 * Projects the symmetric n×n `m` (row-major) in place onto the positive semidefinite cone and returns its smallest
 * eigenvalue before (0 when `m` is positive definite, which a Cholesky factorisation shows without the eigensolve;
 * `m` is then left alone, as it is when the smallest eigenvalue is not negative).
 */
export function projectPsd(m: Float64Array, n: number, scratch: PsdScratch): number {
  const { work, values, vectors } = scratch;
  if (isPositiveDefinite(m, n, work)) return 0;
  work.set(m);
  symmetricEigen(work, n, values, vectors);
  let least = Infinity;
  for (let k = 0; k < n; k++) least = Math.min(least, values[k]!);
  if (least >= 0) return least;
  m.fill(0);
  for (let k = 0; k < n; k++) {
    const lambda = values[k]!;
    if (!(lambda > 0)) continue;
    for (let i = 0; i < n; i++) {
      const vi = lambda * vectors[i * n + k]!;
      for (let j = 0; j < n; j++) m[i * n + j] = m[i * n + j]! + vi * vectors[j * n + k]!;
    }
  }
  return least;
}
