/** The one interpolation module: binary search of a sorted axis and linear interpolation. */
import { describe, expect, it } from 'vitest';
import { bracketIndex, cellFraction, interpolateLinear, inverseMonotone } from '../../src/math/interpolate.js';

describe('bracketIndex', () => {
  const axis = Float64Array.from([0, 1, 2.5, 4, 10]);

  it('returns the cell holding the value, clamped at both ends', () => {
    expect([0, 0.5, 1, 2.4999, 2.5, 9.99, 10].map((x) => bracketIndex(axis, x))).toEqual([0, 0, 1, 1, 2, 3, 3]);
    expect([-5, 11, Infinity].map((x) => bracketIndex(axis, x))).toEqual([0, 3, 3]);
    // Agrees with a linear scan on every one of 1000 random points of a random sorted axis.
    const random = Array.from({ length: 37 }, (_, k) => Math.sin(k * 12.9898) * 43758.5453 % 1).map(Math.abs).sort((a, b) => a - b);
    for (let k = 0; k < 1000; k++) {
      const x = ((k * 0.618034) % 1) * (random[36]! - random[0]!) + random[0]!;
      let scan = 0;
      while (scan < random.length - 2 && random[scan + 1]! <= x) scan++;
      expect(bracketIndex(random, x)).toBe(scan);
    }
  });

  it('gives the fraction within a cell, clamped, 0.5 for a zero-width cell', () => {
    expect(cellFraction(axis, 2, 3.25)).toBe(0.5);
    expect([cellFraction(axis, 0, -1), cellFraction(axis, 0, 2), cellFraction([1, 1], 0, 1)]).toEqual([0, 1, 0.5]);
  });
});

describe('interpolateLinear and inverseMonotone', () => {
  const x = [0, 1, 3];
  const f = [10, 20, 0];

  it('is exact for a linear function and constant outside the table', () => {
    expect(interpolateLinear(x, f, 0.25)).toBe(12.5);
    expect(interpolateLinear(x, f, 2)).toBe(10);
    expect([interpolateLinear(x, f, -1), interpolateLinear(x, f, 5)]).toEqual([10, 0]);
    const line = Float64Array.from({ length: 11 }, (_, k) => 3 * k - 7);
    const xs = Float64Array.from({ length: 11 }, (_, k) => k);
    expect(interpolateLinear(xs, line, 6.3)).toBeCloseTo(3 * 6.3 - 7, 13);
  });

  it('inverts a monotone table: inverse(F(x)) = x, clamped outside F', () => {
    const xs = [0, 1, 2, 4];
    const cdf = [0, 0.1, 0.6, 1];
    expect(inverseMonotone(xs, cdf, 0.35)).toBeCloseTo(1.5, 14);
    expect(inverseMonotone(xs, cdf, 0.8)).toBeCloseTo(3, 14);
    expect([inverseMonotone(xs, cdf, -1), inverseMonotone(xs, cdf, 2)]).toEqual([0, 4]);
    for (const at of [0.3, 1.7, 3.9]) expect(inverseMonotone(xs, cdf, interpolateLinear(xs, cdf, at))).toBeCloseTo(at, 12);
  });
});
