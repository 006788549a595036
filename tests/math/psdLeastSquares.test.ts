import { describe, expect, it } from 'vitest';
import { psdLeastSquares } from '../../src/math/psdLeastSquares.js';

describe('psdLeastSquares', () => {
  it('the nearest PSD matrix as a least-squares problem (½‖X − T‖²_F) gives the projection of T to 1e-5', () => {
    // Entries (0,0), (0,1), (1,1); an off-diagonal entry stands for two, so its Gram and right-hand side are doubled.
    const t = [1, 2, 1];
    const pairs = [[0, 0], [0, 1], [1, 1]] as const;
    const grams = pairs.map(([i, j]) => Float64Array.of(i === j ? 1 : 2));
    const rhs = pairs.map(([i, j], e) => Float64Array.of((i === j ? 1 : 2) * t[e]!));
    const { z, iterations } = psdLeastSquares({ n: 2, pairs, cols: 1, psdCount: 1, grams, rhs, maxIterations: 400 });
    expect(iterations).toBeLessThan(400);
    for (const v of z) expect(Math.abs(v - 1.5)).toBeLessThan(1e-5);
  });

  it('a free matrix (psdCount 0) is the plain least-squares solution T', () => {
    const t = [1, 2, 1];
    const pairs = [[0, 0], [0, 1], [1, 1]] as const;
    const grams = pairs.map(() => Float64Array.of(1));
    const rhs = t.map((v) => Float64Array.of(v));
    const { z } = psdLeastSquares({ n: 2, pairs, cols: 1, psdCount: 0, grams, rhs, maxIterations: 400 });
    z.forEach((v, e) => expect(Math.abs(v - t[e]!)).toBeLessThan(1e-5));
  });
});
