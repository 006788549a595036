import { describe, expect, it } from 'vitest';
import { waveRamp } from '../../src/environment/ramp.js';

describe('waveRamp', () => {
  it('is ½(1 − cos(π t/T)) inside the ramp, 0 at and before t = 0, 1 from t = T on, and 1 without a ramp', () => {
    expect(waveRamp(7.5, 30)).toBeCloseTo(0.5 * (1 - Math.cos(Math.PI / 4)), 15);
    expect(waveRamp(15, 30)).toBeCloseTo(0.5, 15);
    expect(waveRamp(0, 30)).toBe(0);
    expect(waveRamp(-4, 30)).toBe(0);
    expect(waveRamp(30, 30)).toBe(1);
    expect(waveRamp(1e6, 30)).toBe(1);
    expect(waveRamp(-4, 0)).toBe(1);
  });
});
