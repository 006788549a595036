import { describe, expect, it } from 'vitest';
import { partialFractionZeros } from '../../src/math/partialFractionZeros.js';

describe('partialFractionZeros', () => {
  it('σ(s) = 1 + 1/(s + 1) + 1/(s + 2): the zeros of s² + 5s + 5, (−5 ± √5)/2, to 1e-12', () => {
    const zeros = partialFractionZeros([{ re: -1, im: 0 }, { re: -2, im: 0 }], [{ re: 1, im: 0 }, { re: 1, im: 0 }]);
    const sorted = zeros.map((z) => z.re).sort((a, b) => a - b);
    expect(Math.abs(sorted[0]! - (-5 - Math.sqrt(5)) / 2)).toBeLessThan(1e-12);
    expect(Math.abs(sorted[1]! - (-5 + Math.sqrt(5)) / 2)).toBeLessThan(1e-12);
    for (const z of zeros) expect(Math.abs(z.im)).toBeLessThan(1e-12);
  });

  it('a conjugate pair of poles with conjugate residues gives conjugate zeros, each a zero of σ to 1e-12', () => {
    const q = [{ re: -0.2, im: 1.5 }, { re: -0.2, im: -1.5 }, { re: -0.7, im: 0 }];
    const rho = [{ re: 0.3, im: 0.4 }, { re: 0.3, im: -0.4 }, { re: -0.1, im: 0 }];
    const zeros = partialFractionZeros(q, rho);
    expect(zeros.length).toBe(3);
    for (const z of zeros) {
      let re = 1;
      let im = 0;
      q.forEach((p, j) => {
        const dr = z.re - p.re;
        const di = z.im - p.im;
        const d = dr * dr + di * di;
        re += (rho[j]!.re * dr + rho[j]!.im * di) / d;
        im += (rho[j]!.im * dr - rho[j]!.re * di) / d;
      });
      expect(Math.hypot(re, im)).toBeLessThan(1e-12);
      expect(zeros.some((other) => Math.hypot(other.re - z.re, other.im + z.im) < 1e-10)).toBe(true);
    }
  });
});
