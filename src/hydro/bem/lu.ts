/**
 * Blocked complex LU factorisation with partial pivoting for the dense panel-method systems (LAPACK getrf order:
 * panel of `BLOCK` columns factored unblocked, row swaps applied to whole rows, U12 by a unit-lower triangular
 * solve, trailing update A22 −= L21·U12 as a cache-tiled complex matrix product, four columns of L per pass, then
 * two, then one). Every element still receives its updates −l_ik·u_kj one at a time in increasing k, as in the
 * unblocked algorithm, so the blocking, the tile and the columns per pass change the speed, not a bit of the result.
 * Interleaved row-major storage and pivot semantics as `complexLuFactor` of math/linear.ts, so `complexLuSolve`
 * solves with its result. Allocates nothing.
 * @internal
 */
import { SingularMatrixError } from '../../math/linear.js';

const BLOCK = 48;
const TILE = 384;

/** Factors the n×n interleaved complex matrix `a` in place (P·A = L·U); `pivots[k]` is the row swapped with row k. */
export function blockedComplexLu(a: Float64Array, n: number, pivots: Int32Array): void {
  const rowLength = 2 * n;
  for (let kb = 0; kb < n; kb += BLOCK) {
    const b = Math.min(BLOCK, n - kb);
    const kEnd = kb + b;
    // 1. Panel: columns kb … kEnd−1, rows kb … n−1.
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
      if (!(bestAbs > 0) || !Number.isFinite(bestAbs)) throw new SingularMatrixError(k, 'Panel-method influence matrix');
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
    if (kEnd >= n) break;
    // 2. U12 = L11⁻¹ A12 (rows kb … kEnd−1, columns kEnd … n−1).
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
    // 3. A22 −= L21 U12, tiled over columns so the U12 tile stays in cache; four rows of U12 per pass over a row
    //    of A22 (fewer loads and stores of A22 than two; about 10 % faster for the ~900-row PSV systems).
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
}
