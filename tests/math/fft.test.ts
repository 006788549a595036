// The discrete Fourier transform (src/math/fft.ts) against independent results: the O(N²) DFT sum for radix-2 and
// Bluestein lengths, Parseval's theorem, the inverse of the forward transform, and a pure tone landing in its bin.
import { describe, expect, it } from 'vitest';
import { SeededRandom } from '../../src/index.js';
import { fft, nextPowerOfTwo } from '../../src/math/fft.js';
import { thrown } from '../helpers/thrown.js';

function naiveDft(re: Float64Array, im: Float64Array): [Float64Array, Float64Array] {
  const n = re.length;
  const outR = new Float64Array(n);
  const outI = new Float64Array(n);
  for (let k = 0; k < n; k++) {
    for (let j = 0; j < n; j++) {
      const a = (-2 * Math.PI * ((k * j) % n)) / n;
      outR[k] += re[j]! * Math.cos(a) - im[j]! * Math.sin(a);
      outI[k] += re[j]! * Math.sin(a) + im[j]! * Math.cos(a);
    }
  }
  return [outR, outI];
}

describe('fft', () => {
  for (const n of [1, 2, 8, 64, 3, 7, 12, 100, 243]) {
    it(`length ${n}: equals the direct DFT sum, inverts, and keeps Parseval's Σ|x|² = Σ|X|²/N`, () => {
      const random = new SeededRandom(n);
      const re = Float64Array.from({ length: n }, () => random.normal());
      const im = Float64Array.from({ length: n }, () => random.normal());
      const [dr, di] = naiveDft(re, im);
      const r = Float64Array.from(re);
      const i = Float64Array.from(im);
      fft(r, i);
      let scale = 0;
      for (let k = 0; k < n; k++) scale = Math.max(scale, Math.hypot(dr[k]!, di[k]!));
      for (let k = 0; k < n; k++) {
        expect(Math.abs(r[k]! - dr[k]!)).toBeLessThan(1e-11 * scale);
        expect(Math.abs(i[k]! - di[k]!)).toBeLessThan(1e-11 * scale);
      }
      let timeEnergy = 0;
      let freqEnergy = 0;
      for (let k = 0; k < n; k++) {
        timeEnergy += re[k]! ** 2 + im[k]! ** 2;
        freqEnergy += (r[k]! ** 2 + i[k]! ** 2) / n;
      }
      expect(freqEnergy).toBeCloseTo(timeEnergy, 9);
      fft(r, i, true);
      for (let k = 0; k < n; k++) {
        expect(r[k]!).toBeCloseTo(re[k]!, 11);
        expect(i[k]!).toBeCloseTo(im[k]!, 11);
      }
    });
  }

  for (const n of [64, 90]) {
    it(`length ${n}: the tone cos(2π·5n/N) is N/2 in bins 5 and N − 5 and zero elsewhere`, () => {
      const re = Float64Array.from({ length: n }, (_, j) => Math.cos((2 * Math.PI * 5 * j) / n));
      const im = new Float64Array(n);
      fft(re, im);
      for (let k = 0; k < n; k++) {
        const expected = k === 5 || k === n - 5 ? n / 2 : 0;
        expect(Math.abs(re[k]! - expected)).toBeLessThan(1e-11 * n);
        expect(Math.abs(im[k]!)).toBeLessThan(1e-11 * n);
      }
    });
  }

  it('rejects parts of different lengths: fft.size-mismatch naming im', () => {
    const e = thrown(() => fft(new Float64Array(4), new Float64Array(3)));
    expect(e.code).toBe('fft.size-mismatch');
    expect(e.field).toBe('im');
    expect(e.message).toBe('fft: re has 4 entries but im has 3; give both parts the same length.');
  });
});

describe('nextPowerOfTwo', () => {
  it('is the smallest power of two ≥ n', () => {
    expect([0, 1, 2, 3, 4, 5, 1000, 1024, 1025].map(nextPowerOfTwo)).toEqual([1, 1, 2, 4, 4, 8, 1024, 1024, 2048]);
  });
});
