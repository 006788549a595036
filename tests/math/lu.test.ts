// src/math/lu.ts: real and complex LU with partial pivoting, the 6N×6N solves of solveRaos and CumminsModel and the
// dense panel-method systems of solveBem. The complex factor is blocked; against the unblocked algorithm
// (tests/math/luOracle.ts) it gives the same pivots and, since every element receives its updates one at a time in
// increasing k in both, the same factors bit for bit, for sizes that exercise the partial blocks and the 4/2/1-column
// passes of the trailing update (not multiples of 48 or 4, and larger than one 384-column tile).
import { describe, expect, it } from 'vitest';
import { SingularMatrixError } from '../../src/index.js';
import { complexLuFactor, complexLuSolve, realLuFactor, realLuSolve, solveRealSystem } from '../../src/math/lu.js';
import { unblockedComplexLuFactor } from './luOracle.js';

/** Deterministic pseudo-random numbers in [−1, 1). */
function random(seed: number): () => number {
  let state = seed;
  return () => {
    state = (state * 1664525 + 1013904223) % 4294967296;
    return state / 2147483648 - 1;
  };
}

describe('dense LU with partial pivoting (the 6N×6N solver of solveRaos)', () => {
  it('complex: recovers a chosen x from b = A·x, also with a zero on the diagonal (needs pivoting)', () => {
    for (const n of [1, 6, 12, 24]) {
      const next = random(n);
      const a = Float64Array.from({ length: 2 * n * n }, next);
      a[0] = 0; // a zero leading pivot: only partial pivoting can factor this
      a[1] = 0;
      const x = Float64Array.from({ length: 2 * n }, next);
      const b = new Float64Array(2 * n);
      for (let i = 0; i < n; i++) {
        for (let j = 0; j < n; j++) {
          const ar = a[2 * (i * n + j)]!;
          const ai = a[2 * (i * n + j) + 1]!;
          b[2 * i] = b[2 * i]! + ar * x[2 * j]! - ai * x[2 * j + 1]!;
          b[2 * i + 1] = b[2 * i + 1]! + ar * x[2 * j + 1]! + ai * x[2 * j]!;
        }
      }
      if (n === 1) {
        a[0] = 2;
        a[1] = -1;
        b[0] = 2 * x[0]! + x[1]!;
        b[1] = 2 * x[1]! - x[0]!;
      }
      const pivots = new Int32Array(n);
      complexLuFactor(a, n, pivots);
      const out = new Float64Array(2 * n);
      expect(complexLuSolve(a, n, pivots, b, out)).toBe(out);
      for (let k = 0; k < 2 * n; k++) expect(out[k]).toBeCloseTo(x[k]!, 10);
      // In place: out may alias b.
      complexLuSolve(a, n, pivots, b, b);
      for (let k = 0; k < 2 * n; k++) expect(b[k]).toBeCloseTo(x[k]!, 10);
    }
  });
  it('real: solves a permutation-needing system and matches the convenience solver', () => {
    const a = [[0, 2, 1], [1, 0, 0], [3, 1, 4]];
    const x = [1, -2, 0.5];
    const b = a.map((row) => row.reduce((sum, v, j) => sum + v * x[j]!, 0));
    const solved = solveRealSystem(a, b);
    solved.forEach((v, i) => expect(v).toBeCloseTo(x[i]!, 13));
    const lu = Float64Array.from(a.flat());
    const pivots = new Int32Array(3);
    realLuFactor(lu, 3, pivots);
    const out = realLuSolve(lu, 3, pivots, b, new Float64Array(3));
    out.forEach((v, i) => expect(v).toBeCloseTo(x[i]!, 13));
  });
  it('a singular matrix throws SingularMatrixError naming the column', () => {
    const a = Float64Array.from([1, 0, 2, 0, 2, 0, 4, 0]); // rows (1, 2) and (2, 4): rank 1
    expect(() => complexLuFactor(a, 2, new Int32Array(2))).toThrow(SingularMatrixError);
    expect(() => complexLuFactor(Float64Array.from([1, 0, 2, 0, 2, 0, 4, 0]), 2, new Int32Array(2))).toThrow('Complex matrix is singular: no non-zero pivot in column 1 (0-based). Check that every DOF has mass/inertia and that the matrix is not all zeros in that row.');
    expect(() => solveRealSystem([[1, 2], [2, 4]], [1, 2])).toThrow('Real matrix is singular: no non-zero pivot in column 1 (0-based).');
  });
});

describe('complexLuFactor: blocked, the unblocked algorithm bit for bit', () => {
  for (const n of [1, 5, 47, 50, 203, 437]) {
    it(`n = ${n}: the factors and pivots of the unblocked LU, bit for bit; they solve A x = b`, () => {
      const next = random(7 + n);
      const a = Float64Array.from({ length: 2 * n * n }, next);
      const blocked = a.slice();
      const plain = a.slice();
      const pb = new Int32Array(n);
      const pp = new Int32Array(n);
      complexLuFactor(blocked, n, pb);
      unblockedComplexLuFactor(plain, n, pp);
      expect(Array.from(pb)).toEqual(Array.from(pp));
      expect(blocked.every((v, i) => v === plain[i])).toBe(true);
      // residual of A x = b with b = A·1
      const b = new Float64Array(2 * n);
      for (let i = 0; i < n; i++) {
        for (let j = 0; j < n; j++) {
          b[2 * i] = b[2 * i]! + a[2 * (i * n + j)]!;
          b[2 * i + 1] = b[2 * i + 1]! + a[2 * (i * n + j) + 1]!;
        }
      }
      const x = complexLuSolve(blocked, n, pb, b, new Float64Array(2 * n));
      for (let i = 0; i < n; i++) {
        expect(x[2 * i]).toBeCloseTo(1, 8);
        expect(x[2 * i + 1]).toBeCloseTo(0, 8);
      }
    });
  }
});
