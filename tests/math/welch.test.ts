// Welch's cross-spectral density (src/math/welch.ts) against independent results: the variance and line powers of
// sums of sinusoids, white noise (flat density σ²/(π fs), scatter from its degrees of freedom), detrending and windows.
import { describe, expect, it } from 'vitest';
import { SeededRandom } from '../../src/index.js';
import { defaultSegmentLength, detrend, spectralWindow, welchCrossSpectralDensity } from '../../src/math/welch.js';

describe('detrend', () => {
  it('removes a line exactly and leaves a zero-mean remainder orthogonal to the index', () => {
    const x = Array.from({ length: 50 }, (_, i) => 3 + 0.2 * i + Math.sin(i));
    const d = detrend(x, 'linear');
    const pure = detrend(Array.from({ length: 50 }, (_, i) => 3 + 0.2 * i), 'linear');
    for (const v of pure) expect(Math.abs(v)).toBeLessThan(1e-12);
    expect(d.reduce((a, b) => a + b, 0)).toBeCloseTo(0, 10);
    expect(d.reduce((a, b, i) => a + b * i, 0)).toBeCloseTo(0, 9);
    expect(detrend([1, 2, 6], 'mean')).toEqual(Float64Array.from([-2, -1, 3]));
  });
});

describe('spectralWindow', () => {
  it('periodic Hann: ½(1 − cos 2πn/N), Σw² = 3N/8; rectangular: ones', () => {
    const w = spectralWindow('hann', 16);
    expect(w[0]).toBe(0);
    expect(w[8]).toBeCloseTo(1, 15);
    expect(w[4]).toBeCloseTo(0.5, 15);
    expect(w.reduce((s, v) => s + v * v, 0)).toBeCloseTo((3 * 16) / 8, 12);
    expect(spectralWindow('rectangular', 5)).toEqual(Float64Array.from([1, 1, 1, 1, 1]));
  });
});

describe('defaultSegmentLength', () => {
  it('is the largest power of two ≤ N/4, at least 16 and at most N', () => {
    expect([10, 64, 100, 4096, 4095].map(defaultSegmentLength)).toEqual([10, 16, 16, 1024, 512]);
  });
});

describe('welchCrossSpectralDensity', () => {
  const dt = 0.5;
  const n = 4096;
  it('a sum of sinusoids: each line integrates to its variance A²/2 and the total to the record variance', () => {
    const lines = [
      { a: 1.5, w: 0.6, p: 0.3 },
      { a: 0.7, w: 1.3, p: 2.0 },
    ];
    const x = Array.from({ length: n }, (_, i) => lines.reduce((s, l) => s + l.a * Math.cos(l.w * i * dt + l.p), 0));
    const cs = welchCrossSpectralDensity([x], dt, { segmentLength: 512 });
    expect(cs.segments).toBe(15);
    const dw = cs.resolution;
    for (const l of lines) {
      let power = 0;
      for (let k = 0; k < cs.omega.length; k++) if (Math.abs(cs.omega[k]! - l.w) < 4 * dw) power += cs.re[k]! * dw;
      expect(power / (l.a * l.a / 2)).toBeCloseTo(1, 2);
      // the peak sits on the line's frequency
      let best = 0;
      for (let k = 0; k < cs.omega.length; k++) if (Math.abs(cs.omega[k]! - l.w) < 4 * dw && cs.re[k]! > cs.re[best]!) best = k;
      expect(Math.abs(cs.omega[best]! - l.w)).toBeLessThanOrEqual(dw / 2);
    }
    let total = 0;
    for (let k = 0; k < cs.omega.length; k++) total += cs.re[k]! * dw;
    expect(total).toBeCloseTo(1.5 ** 2 / 2 + 0.7 ** 2 / 2, 2);
  });

  it('white noise: flat density σ²/(π fs), ∫ S dω = σ², and the scatter of the estimate matches its degrees of freedom', () => {
    const random = new SeededRandom(20261217);
    const sigma = 0.8;
    const m = 65536;
    const x = Float64Array.from({ length: m }, () => sigma * random.normal());
    const cs = welchCrossSpectralDensity([x], dt, { segmentLength: 256 });
    const level = (sigma * sigma * dt) / Math.PI;
    let total = 0;
    let mean = 0;
    let sq = 0;
    const F = cs.omega.length;
    for (let k = 0; k < F; k++) total += cs.re[k]! * cs.resolution * (k === 0 || k === F - 1 ? 0.5 : 1);
    for (let k = 1; k < F - 1; k++) {
      mean += cs.re[k]!;
      sq += cs.re[k]! ** 2;
    }
    mean /= F - 2;
    const variance = sq / (F - 2) - mean * mean;
    expect(mean / level).toBeCloseTo(1, 1);
    expect(total / (sigma * sigma)).toBeCloseTo(1, 1);
    // var Ŝ ≈ 2S²/ν (chi-square with ν equivalent degrees of freedom)
    expect(Math.sqrt(variance / (2 * level * level / cs.degreesOfFreedom))).toBeGreaterThan(0.85);
    expect(Math.sqrt(variance / (2 * level * level / cs.degreesOfFreedom))).toBeLessThan(1.15);
  });
});
