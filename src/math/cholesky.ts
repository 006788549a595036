/**
 * Cholesky decomposition A = L Lᵀ of a small dense symmetric positive definite matrix (row-major Float64Array),
 * in place, and the two triangular solves that use it (Golub & Van Loan 2013, Algorithm 4.2.1).
 * One algorithm, one file (STYLE.md rule 11): every Cholesky in the library is this one.
 */

/** Options of {@link choleskyFactor}. */
export interface CholeskyOptions {
  /**
   * When set, a pivot d ≤ `floor` is replaced by `floor` instead of failing (a regularised factor for nearly
   * singular normal equations); default: no floor, a non-positive pivot fails.
   */
  floor?: number;
}

/**
 * Factors the symmetric n×n `a` (only its lower triangle is read) in place into its lower Cholesky factor L
 * (the strict upper triangle is zeroed). Returns ln det A = 2 Σ ln Lᵢᵢ, or NaN when a pivot is not positive
 * (A is not positive definite; `a` is then partly overwritten).
 */
export function choleskyFactor(a: Float64Array, n: number, options?: Readonly<CholeskyOptions>): number {
  const floor = options?.floor;
  let logDet = 0;
  for (let j = 0; j < n; j++) {
    let d = a[j * n + j]!;
    for (let p = 0; p < j; p++) d -= a[j * n + p]! * a[j * n + p]!;
    if (!(d > 0) || (floor !== undefined && d < floor)) {
      if (floor === undefined) return NaN;
      d = floor;
    }
    const root = Math.sqrt(d);
    a[j * n + j] = root;
    logDet += 2 * Math.log(root);
    for (let i = j + 1; i < n; i++) {
      let s = a[i * n + j]!;
      for (let p = 0; p < j; p++) s -= a[i * n + p]! * a[j * n + p]!;
      a[i * n + j] = s / root;
    }
    for (let p = j + 1; p < n; p++) a[j * n + p] = 0;
  }
  return logDet;
}

/** Whether the symmetric n×n `a` is positive definite; `work` (length ≥ n²) receives the attempted factor, `a` is left alone. */
export function isPositiveDefinite(a: ArrayLike<number>, n: number, work: Float64Array): boolean {
  for (let k = 0; k < n * n; k++) work[k] = a[k]!;
  return Number.isFinite(choleskyFactor(work, n));
}

/**
 * Solves L Lᵀ x = b with the factor `l` of {@link choleskyFactor}; writes x into `out` (length n; may alias `b`)
 * and returns it.
 */
export function choleskySolve(l: Float64Array, n: number, b: ArrayLike<number>, out: Float64Array): Float64Array {
  for (let i = 0; i < n; i++) {
    let s = b[i]!;
    for (let p = 0; p < i; p++) s -= l[i * n + p]! * out[p]!;
    out[i] = s / l[i * n + i]!;
  }
  for (let i = n - 1; i >= 0; i--) {
    let s = out[i]!;
    for (let p = i + 1; p < n; p++) s -= l[p * n + i]! * out[p]!;
    out[i] = s / l[i * n + i]!;
  }
  return out;
}
