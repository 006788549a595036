import { describe, expect, it } from 'vitest';
import { wrapAngle, wrapSignedAngle } from '../../src/math/angle.js';

describe('angle wrapping', () => {
  it('wrapAngle: into [0, 2π), keeping the angle modulo 2π', () => {
    const PI = Math.PI;
    expect([0, PI, 2 * PI, -PI / 2, 5 * PI, -7 * PI].map(wrapAngle)).toEqual([0, PI, 0, 1.5 * PI, PI, PI].map((v) => expect.closeTo(v, 12)));
    for (const a of [-20, -3.2, 0.4, 7, 123.4]) {
      const w = wrapAngle(a);
      expect(w).toBeGreaterThanOrEqual(0);
      expect(w).toBeLessThan(2 * PI);
      expect(Math.cos(w)).toBeCloseTo(Math.cos(a), 12);
      expect(Math.sin(w)).toBeCloseTo(Math.sin(a), 12);
    }
  });

  it('wrapSignedAngle: into (−π, π], π stays π', () => {
    const PI = Math.PI;
    expect(wrapSignedAngle(PI)).toBe(PI);
    expect(wrapSignedAngle(-PI)).toBe(PI);
    expect(wrapSignedAngle(1.5 * PI)).toBeCloseTo(-0.5 * PI, 12);
    expect(wrapSignedAngle(-0.25)).toBeCloseTo(-0.25, 12);
  });
});
