// The blocked complex LU of the panel-method solver (src/hydro/bem/lu.ts) against the unblocked one of
// math/linear.ts: the same pivots and, since every element receives its updates one at a time in increasing k in
// both, the same factors bit for bit, for sizes that exercise the partial blocks and the 4/2/1-column passes of the
// trailing update (not multiples of 48 or 4, and larger than one 384-column tile); the factors solve A x = b.
import { describe, it, expect } from 'vitest';
import { blockedComplexLu } from '../../src/hydro/bem/lu.js';
import { complexLuFactor, complexLuSolve } from '../../src/math/linear.js';

function randomMatrix(n: number, seed: number): Float64Array {
  let s = seed;
  const next = (): number => {
    s = (s * 16807) % 2147483647;
    return s / 2147483647 - 0.5;
  };
  return Float64Array.from({ length: 2 * n * n }, next);
}

describe('blockedComplexLu', () => {
  for (const n of [1, 5, 47, 50, 203, 437]) {
    it(`n = ${n}: the factors and pivots of the unblocked LU, bit for bit; they solve A x = b`, () => {
      const a = randomMatrix(n, 7 + n);
      const blocked = a.slice();
      const plain = a.slice();
      const pb = new Int32Array(n);
      const pp = new Int32Array(n);
      blockedComplexLu(blocked, n, pb);
      complexLuFactor(plain, n, pp);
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
