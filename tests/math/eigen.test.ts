// The Jacobi eigensolver of src/math/eigen.ts against the definition: A v = λ v for every pair, orthonormal vectors,
// Σλ = trace, and the smallest eigenvalue of a matrix built from known eigenvalues.
import { describe, expect, it } from 'vitest';
import { smallestEigenvalue, symmetricEigen } from '../../src/math/eigen.js';

function symmetric(n: number, seed: number): Float64Array {
  let s = seed;
  const next = (): number => {
    s = (s * 16807) % 2147483647;
    return s / 2147483647 - 0.5;
  };
  const a = new Float64Array(n * n);
  for (let i = 0; i < n; i++) for (let j = 0; j <= i; j++) a[i * n + j] = a[j * n + i] = next() * 1e6;
  return a;
}

describe('symmetricEigen', () => {
  for (const n of [1, 6, 12]) {
    it(`n = ${n}: A v = λ v, VᵀV = I, Σλ = trace`, () => {
      const a = symmetric(n, 11 + n);
      const values = new Float64Array(n);
      const v = new Float64Array(n * n);
      symmetricEigen(a.slice(), n, values, v);
      let trace = 0;
      for (let i = 0; i < n; i++) trace += a[i * n + i]!;
      expect(values.reduce((x, y) => x + y, 0)).toBeCloseTo(trace, 3);
      for (let k = 0; k < n; k++) {
        for (let i = 0; i < n; i++) {
          let av = 0;
          for (let j = 0; j < n; j++) av += a[i * n + j]! * v[j * n + k]!;
          expect(Math.abs(av - values[k]! * v[i * n + k]!)).toBeLessThan(1e-8 * 1e6);
        }
        for (let m = 0; m < n; m++) {
          let dot = 0;
          for (let i = 0; i < n; i++) dot += v[i * n + k]! * v[i * n + m]!;
          expect(dot).toBeCloseTo(k === m ? 1 : 0, 12);
        }
      }
    });
  }

  it('smallestEigenvalue of Q diag(λ) Qᵀ with a Householder Q is the smallest λ', () => {
    const n = 5;
    const lambda = [3, -2.5, 7, 0.5, 1];
    const u = [0.3, -0.1, 0.8, 0.2, -0.4];
    const norm = Math.hypot(...u);
    const q = Array.from({ length: n }, (_, i) => Array.from({ length: n }, (_, j) => (i === j ? 1 : 0) - (2 * u[i]! * u[j]!) / (norm * norm)));
    const a = new Float64Array(n * n);
    for (let i = 0; i < n; i++) for (let j = 0; j < n; j++) for (let k = 0; k < n; k++) a[i * n + j] = a[i * n + j]! + q[i]![k]! * lambda[k]! * q[j]![k]!;
    expect(smallestEigenvalue(a, n, new Float64Array(n), new Float64Array(n * n))).toBeCloseTo(-2.5, 12);
  });
});
