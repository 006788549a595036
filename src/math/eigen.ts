/**
 * Symmetric eigenproblems of the small dense matrices of the library (radiation-memory fits: 6N×6N) by cyclic Jacobi
 * rotations (Golub & Van Loan, Alg. 8.5.3), stopping when the off-diagonal mass falls below 10⁻¹⁵ of the largest
 * entry squared.
 */

/** Eigenvalues and eigenvectors of a symmetric n×n matrix `a` (row-major, overwritten) by cyclic Jacobi rotations; vectors column k of `v`. */
export function symmetricEigen(a: Float64Array, n: number, values: Float64Array, v: Float64Array): void {
  v.fill(0);
  for (let k = 0; k < n; k++) v[k * n + k] = 1;
  let scale = 0;
  for (let k = 0; k < n * n; k++) scale = Math.max(scale, Math.abs(a[k]!));
  const threshold = (1e-15 * scale) ** 2;
  for (let sweep = 0; sweep < 60; sweep++) {
    let off = 0;
    for (let p = 0; p < n; p++) for (let q = p + 1; q < n; q++) off += a[p * n + q]! * a[p * n + q]!;
    if (off <= threshold) break;
    for (let p = 0; p < n; p++) {
      for (let q = p + 1; q < n; q++) {
        const apq = a[p * n + q]!;
        if (apq === 0) continue;
        const theta = (a[q * n + q]! - a[p * n + p]!) / (2 * apq);
        const t = Math.sign(theta || 1) / (Math.abs(theta) + Math.sqrt(theta * theta + 1));
        const c = 1 / Math.sqrt(t * t + 1);
        const s = t * c;
        for (let k = 0; k < n; k++) {
          const akp = a[k * n + p]!;
          const akq = a[k * n + q]!;
          a[k * n + p] = c * akp - s * akq;
          a[k * n + q] = s * akp + c * akq;
        }
        for (let k = 0; k < n; k++) {
          const apk = a[p * n + k]!;
          const aqk = a[q * n + k]!;
          a[p * n + k] = c * apk - s * aqk;
          a[q * n + k] = s * apk + c * aqk;
        }
        for (let k = 0; k < n; k++) {
          const vkp = v[k * n + p]!;
          const vkq = v[k * n + q]!;
          v[k * n + p] = c * vkp - s * vkq;
          v[k * n + q] = s * vkp + c * vkq;
        }
      }
    }
  }
  for (let k = 0; k < n; k++) values[k] = a[k * n + k]!;
}

/** Smallest eigenvalue of the symmetric n×n `a` (row-major, overwritten); `values` and `vectors` (n and n² long) are scratch. */
export function smallestEigenvalue(a: Float64Array, n: number, values: Float64Array, vectors: Float64Array): number {
  symmetricEigen(a, n, values, vectors);
  let least = Infinity;
  for (let k = 0; k < n; k++) least = Math.min(least, values[k]!);
  return least;
}
