import { describe, expect, it } from 'vitest';
import { projectPsd, psdScratch } from '../../src/math/psdProjection.js';

describe('projectPsd', () => {
  it('[[1, 2], [2, 1]] (eigenvalues 3, −1) goes to its positive part 1.5·[[1, 1], [1, 1]] and reports −1', () => {
    const m = Float64Array.of(1, 2, 2, 1);
    const least = projectPsd(m, 2, psdScratch(2));
    expect(least).toBeCloseTo(-1, 12);
    for (const v of m) expect(v).toBeCloseTo(1.5, 12);
  });

  it('leaves a positive definite matrix alone and returns 0', () => {
    const m = Float64Array.of(4, 1, 0, 1, 3, 1, 0, 1, 2);
    const copy = Float64Array.from(m);
    expect(projectPsd(m, 3, psdScratch(3))).toBe(0);
    expect(m).toEqual(copy);
  });
});
