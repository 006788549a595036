import { describe, expect, it } from 'vitest';
import { linearFourierIntegrals } from '../../src/math/fourierIntegrals.js';

/** ∫ f cos(wx) and ∫ f sin(wx) of the polyline through (x, f) with the tables the function wants. */
function integrals(x: number[], f: number[], w: number): Float64Array {
  const c = x.map((v) => Math.cos(w * v));
  const s = x.map((v) => Math.sin(w * v));
  return linearFourierIntegrals(x, f, c, s, w, x.length, new Float64Array(2));
}

describe('linearFourierIntegrals', () => {
  it('is exact for a linear f on coarse pieces: ∫₀² x cos wx dx and ∫₀² x sin wx dx in closed form to 1e-13', () => {
    const w = 7.3; // four periods on two pieces: a sampled rule would alias
    const out = integrals([0, 1.2, 2], [0, 1.2, 2], w);
    const cosine = (2 * Math.sin(2 * w)) / w + (Math.cos(2 * w) - 1) / (w * w);
    const sine = (-2 * Math.cos(2 * w)) / w + Math.sin(2 * w) / (w * w);
    expect(Math.abs(out[0]! - cosine)).toBeLessThan(1e-13);
    expect(Math.abs(out[1]! - sine)).toBeLessThan(1e-13);
  });

  it('at w·h < 10⁻² (Simpson branch) and at w = 0 matches the series of the exact integrals; writes into out and returns it', () => {
    // f = 1 + 2x on [0, ½], 4 − 4x on [½, 1]: ∫ f = 5/4, ∫ x f = 13/24, ∫ x² f = 29/96.
    const x = [0, 0.5, 1];
    const f = [1, 2, 0];
    const zero = integrals(x, f, 0);
    expect(zero[0]).toBeCloseTo(1.25, 14);
    expect(zero[1]).toBe(0);
    const w = 1e-3;
    const small = integrals(x, f, w);
    // ∫ f cos wx = ∫ f − (w²/2) ∫ x² f + O(w⁴), ∫ f sin wx = w ∫ x f + O(w³).
    expect(Math.abs(small[0]! - (1.25 - ((w * w) / 2) * (29 / 96)))).toBeLessThan(1e-12);
    expect(Math.abs(small[1]! - w * (13 / 24))).toBeLessThan(1e-9);
    const out = new Float64Array(2);
    expect(linearFourierIntegrals(x, f, [1, 1, 1], [0, 0, 0], 0, 3, out)).toBe(out);
  });
});
