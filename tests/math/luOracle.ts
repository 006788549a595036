/**
 * Test oracle: the unblocked complex LU with partial pivoting (Golub & Van Loan, Matrix Computations, 4th ed.,
 * Alg. 3.4.1), the form src/math/lu.ts's blocked `complexLuFactor` must reproduce bit for bit. Same storage and
 * pivots (interleaved row-major; `pivots[k]` is the row swapped with row k).
 */
import { SingularMatrixError } from '../../src/math/lu.js';

/**
 * Factors the n×n complex matrix `a` (interleaved row-major, length 2n²) in place into P·A = L·U, choosing the
 * pivot of largest |re| + |im| in each column. `pivots[k]` receives the row swapped with row k. Allocates nothing.
 */
export function unblockedComplexLuFactor(a: Float64Array, n: number, pivots: Int32Array): void {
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
