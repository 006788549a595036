import { describe, expect, it } from 'vitest';
import { choleskyFactor, choleskySolve, isPositiveDefinite } from '../../src/math/cholesky.js';

// A = M Mᵀ + n I for a fixed M: symmetric positive definite with a known determinant check through L.
function spd(n: number): Float64Array {
  const m = new Float64Array(n * n);
  for (let i = 0; i < n * n; i++) m[i] = Math.sin(1.7 * i + 0.3);
  const a = new Float64Array(n * n);
  for (let i = 0; i < n; i++) for (let j = 0; j < n; j++) {
    let s = i === j ? n : 0;
    for (let k = 0; k < n; k++) s += m[i * n + k]! * m[j * n + k]!;
    a[i * n + j] = s;
  }
  return a;
}

describe('cholesky', () => {
  it('factors A = L Lᵀ with L lower triangular and ln det A = 2 Σ ln Lii', () => {
    const n = 5;
    const a = spd(n);
    const l = Float64Array.from(a);
    const logDet = choleskyFactor(l, n);
    for (let i = 0; i < n; i++) for (let j = 0; j < n; j++) {
      if (j > i) expect(l[i * n + j]).toBe(0);
      let s = 0;
      for (let k = 0; k < n; k++) s += l[i * n + k]! * l[j * n + k]!;
      expect(s).toBeCloseTo(a[i * n + j]!, 10);
    }
    // 2×2 closed form: det [[4, 2], [2, 3]] = 8.
    const b = Float64Array.of(4, 2, 2, 3);
    expect(choleskyFactor(b, 2)).toBeCloseTo(Math.log(8), 14);
    expect(logDet).toBeGreaterThan(0);
  });

  it('solves A x = b into out (aliasing b allowed) and returns out', () => {
    const n = 4;
    const a = spd(n);
    const x = Float64Array.of(1, -2, 0.5, 3);
    const b = new Float64Array(n);
    for (let i = 0; i < n; i++) for (let j = 0; j < n; j++) b[i] += a[i * n + j]! * x[j]!;
    const l = Float64Array.from(a);
    choleskyFactor(l, n);
    const out = new Float64Array(n);
    expect(choleskySolve(l, n, b, out)).toBe(out);
    for (let i = 0; i < n; i++) expect(out[i]).toBeCloseTo(x[i]!, 12);
    const alias = Float64Array.from(b);
    choleskySolve(l, n, alias, alias);
    for (let i = 0; i < n; i++) expect(alias[i]).toBeCloseTo(x[i]!, 12);
  });

  it('says NaN / false for an indefinite matrix, and floors the pivot when asked', () => {
    const indefinite = Float64Array.of(1, 2, 2, 1);
    const work = new Float64Array(4);
    expect(isPositiveDefinite(indefinite, 2, work)).toBe(false);
    expect(indefinite[3]).toBe(1);
    expect(isPositiveDefinite(spd(3), 3, new Float64Array(9))).toBe(true);
    expect(choleskyFactor(Float64Array.from(indefinite), 2)).toBeNaN();
    const floored = Float64Array.from(indefinite);
    expect(Number.isFinite(choleskyFactor(floored, 2, { floor: 1e-12 }))).toBe(true);
    expect(floored[3]).toBeCloseTo(1e-6, 12);
  });
});
