import { describe, expect, it } from 'vitest';
import { PM_TP_OVER_T1, PM_TP_OVER_TZ, SpectrumError, bretschneider, bretschneiderSpectrum, cos2sSpreading, discretiseSpreading, jonswap, jonswapSpectrum, spectralMoments, tabulatedSpectrum, type HydroWarning } from '../../src/index.js';
import { jonswapNormalisation } from '../../src/environment/spectra.js';
import { SPECTRA } from './tolerances.js';

import { DNV_GAMMAS, dnvPeriods, GAMMA_3_4, jonswapHsRatio, NORMALISATION_GAMMAS, pmMoments, trapezoid } from './spectraChecks.js';

const SQRT_PI = Math.sqrt(Math.PI);

/** The Pierson–Moskowitz formula written out here, not taken from the library. */
function pm(omega: number, hs: number, tp: number): number {
  const wp = (2 * Math.PI) / tp;
  return (5 / 16) * hs * hs * wp ** 4 * omega ** -5 * Math.exp(-1.25 * (wp / omega) ** 4);
}

describe('jonswap', () => {
  it.each(NORMALISATION_GAMMAS)('is normalised so that 4√m0 = Hs for γ = %s', (gamma) => {
    expect(Math.abs(jonswapHsRatio(gamma) - 1)).toBeLessThan(SPECTRA.normalisation);
  });

  it('equals the Pierson–Moskowitz formula for γ = 1 and the peak-enhanced form otherwise', () => {
    const hs = 2;
    const tp = 8;
    const wp = (2 * Math.PI) / tp;
    for (const w of [0.5 * wp, 0.9 * wp, wp, 1.3 * wp, 3 * wp]) {
      expect(jonswap(w, { hs, tp, gamma: 1 })).toBeCloseTo(pm(w, hs, tp), 12);
      const sigma = w <= wp ? 0.07 : 0.09;
      const r = Math.exp(-((w - wp) ** 2) / (2 * sigma * sigma * wp * wp));
      const expected = jonswapNormalisation(3.3) * pm(w, hs, tp) * 3.3 ** r;
      expect(jonswap(w, { hs, tp, gamma: 3.3 })).toBeCloseTo(expected, 12);
    }
    expect(jonswap(0, { hs, tp })).toBe(0);
    expect(jonswap(-1, { hs, tp })).toBe(0);
  });

  it('peaks at ωp', () => {
    const s = jonswapSpectrum({ hs: 1, tp: 10, gamma: 3.3 });
    const wp = (2 * Math.PI) / 10;
    expect(s.density(wp)).toBeGreaterThan(s.density(wp * 0.99));
    expect(s.density(wp)).toBeGreaterThan(s.density(wp * 1.01));
  });

  it('has a normalisation close to DNV-RP-C205’s approximation 1 − 0.287 ln γ', () => {
    for (const gamma of [1, 2, 3.3, 5, 7]) {
      expect(jonswapNormalisation(gamma) / (1 - 0.287 * Math.log(gamma))).toBeCloseTo(1, 1); // within 5 %
      expect(Math.abs(jonswapNormalisation(gamma) / (1 - 0.287 * Math.log(gamma)) - 1)).toBeLessThan(0.03);
    }
  });

  it('has mean and zero-crossing periods matching DNV-RP-C205 eq. 3.5.5.8 fits within 1 %', () => {
    for (const gamma of DNV_GAMMAS) {
      const { tz, tzFit, t1, t1Fit } = dnvPeriods(gamma);
      expect(Math.abs(tz / tzFit - 1)).toBeLessThan(SPECTRA.dnvPeriodFits);
      expect(Math.abs(t1 / t1Fit - 1)).toBeLessThan(SPECTRA.dnvPeriodFits);
    }
  });

  it('rejects invalid parameters with a message that names them', () => {
    expect(() => jonswap(1, { hs: -1, tp: 8 })).toThrow(/hs must be a significant wave height ≥ 0 in m, got -1/);
    expect(() => jonswap(1, { hs: 1, tp: 0 })).toThrow(SpectrumError);
    expect(() => jonswap(1, { hs: 1, tp: 0 })).toThrow(/tp must be a peak period > 0 in s, got 0/);
    expect(() => jonswap(1, { hs: 1, tp: 8, gamma: 0 })).toThrow(/gamma must be a peak enhancement factor > 0/);
    expect(() => jonswapSpectrum({ hs: 1, tp: 8, sigmaA: -0.1 })).toThrow(/sigmaA and sigmaB must be positive/);
  });

  it('warns about γ outside 1 … 7 and about seas steeper than 1/15', () => {
    const warnings: HydroWarning[] = [];
    jonswapSpectrum({ hs: 2, tp: 10, gamma: 9 }, { onWarning: (w) => warnings.push(w) });
    expect(warnings.map((w) => w.code)).toEqual(['spectrum.gamma-out-of-range']);
    warnings.length = 0;
    jonswapSpectrum({ hs: 10, tp: 5 }, { onWarning: (w) => warnings.push(w) });
    expect(warnings.map((w) => w.code)).toEqual(['spectrum.steep-sea']);
    expect(warnings[0]!.message).toMatch(/steepness 2πHs\/\(gTp²\) = 0\.256 > 1\/15/);
    warnings.length = 0;
    jonswapSpectrum({ hs: 2, tp: 10 }, { onWarning: (w) => warnings.push(w) });
    expect(warnings).toEqual([]);
  });

  it('keeps all but ≈ 0.1 % of m0 inside its default band', () => {
    const s = jonswapSpectrum({ hs: 3, tp: 11, gamma: 3.3 });
    const inBand = spectralMoments(s).m0;
    expect(4 * Math.sqrt(inBand) / 3).toBeGreaterThan(0.999);
    expect(4 * Math.sqrt(inBand) / 3).toBeLessThan(1);
  });
});

describe('Pierson–Moskowitz / Bretschneider moments', () => {
  const hs = 2.5;
  const tp = 9;
  const wp = (2 * Math.PI) / tp;
  const s = bretschneiderSpectrum({ hs, tp });

  it('match m_n = Hs²/16 · ωpⁿ (5/4)^{n/4} Γ(1 − n/4) for n = 0, 1, 2', () => {
    const { computed, exact } = pmMoments();
    expect(Math.abs(computed[0] / exact[0] - 1)).toBeLessThan(SPECTRA.moment01);
    expect(Math.abs(computed[1] / exact[1] - 1)).toBeLessThan(SPECTRA.moment01);
    expect(Math.abs(computed[2] / exact[2] - 1)).toBeLessThan(SPECTRA.moment2);
  });

  it('has m4 growing like ln(ωmax), as the ω⁻⁵ tail requires', () => {
    // m4 = (5/16) Hs² ωp⁴ ∫ ω⁻¹ e^{−1.25 (ωp/ω)⁴} dω: doubling ωmax adds (5/16) Hs² ωp⁴ ln 2.
    const a = spectralMoments(s, { omegaMin: 0.3 * wp, omegaMax: 50 * wp, intervals: 200_000 }).m4;
    const b = spectralMoments(s, { omegaMin: 0.3 * wp, omegaMax: 100 * wp, intervals: 400_000 }).m4;
    expect((b - a) / ((5 / 16) * hs * hs * wp ** 4 * Math.log(2))).toBeCloseTo(1, 4);
  });

  it('gives ITTC’s 173 Hs² T1⁻⁴ ω⁻⁵ exp(−691 T1⁻⁴ ω⁻⁴) when parameterised by T1', () => {
    const t1 = 7;
    for (const w of [0.5, 0.8, 1.2, 2]) {
      const ittc = (173 * hs * hs) / t1 ** 4 / w ** 5 * Math.exp(-691 / (t1 ** 4 * w ** 4));
      expect(Math.abs(bretschneider(w, { hs, t1 }) / ittc - 1)).toBeLessThan(0.003);
    }
  });

  it('reproduces the Tz or T1 it was given', () => {
    const byTz = bretschneiderSpectrum({ hs, tz: 6.4 });
    const mz = spectralMoments(byTz, { omegaMin: 0.2, omegaMax: 300, intervals: 600_000 });
    expect(2 * Math.PI * Math.sqrt(mz.m0 / mz.m2)).toBeCloseTo(6.4, 2);
    const byT1 = bretschneiderSpectrum({ hs, t1: 6.4 });
    const m1 = spectralMoments(byT1, { omegaMin: 0.2, omegaMax: 300, intervals: 600_000 });
    expect((2 * Math.PI * m1.m0) / m1.m1).toBeCloseTo(6.4, 2);
    expect(PM_TP_OVER_TZ).toBeCloseTo(Math.sqrt(Math.sqrt(1.25) * SQRT_PI), 12);
    expect(PM_TP_OVER_T1).toBeCloseTo(1.25 ** 0.25 * GAMMA_3_4, 12);
  });

  it('equals JONSWAP with γ = 1', () => {
    for (const w of [0.4, 0.7, 1, 1.5]) expect(bretschneider(w, { hs, tp })).toBeCloseTo(jonswap(w, { hs, tp, gamma: 1 }), 14);
  });

  it('demands exactly one period', () => {
    expect(() => bretschneider(1, { hs })).toThrow(/give exactly one of tp, tz or t1 \(in s\), got none/);
    expect(() => bretschneider(1, { hs, tp: 8, tz: 6 })).toThrow(/got tp and tz/);
    expect(() => bretschneiderSpectrum({ hs, tz: -3 })).toThrow(/tz must be a period > 0 in s, got -3/);
  });
});

describe('tabulatedSpectrum', () => {
  const source = jonswapSpectrum({ hs: 2, tp: 8, gamma: 2 });
  const omega = Array.from({ length: 600 }, (_, i) => source.omegaMin + ((source.omegaMax - source.omegaMin) * i) / 599);
  const density = omega.map((w) => source.density(w));
  const table = tabulatedSpectrum({ omega, density }, { source: 'hindcast.csv' });

  it('interpolates linearly and is zero outside the table', () => {
    expect(table.density(omega[10]!)).toBe(density[10]);
    const mid = 0.5 * (omega[10]! + omega[11]!);
    expect(table.density(mid)).toBeCloseTo(0.5 * (density[10]! + density[11]!), 14);
    expect(table.density(omega[0]! * 0.9)).toBe(0);
    expect(table.density(omega[599]! * 1.1)).toBe(0);
  });

  it('has the Hs and Tp of the spectrum it samples', () => {
    expect(table.hs / 2).toBeCloseTo(1, 3);
    expect(Math.abs(table.tp / 8 - 1)).toBeLessThan(0.01);
    expect(table.kind).toBe('table');
  });

  it('starts its band at the first positive frequency', () => {
    const t = tabulatedSpectrum({ omega: [0, 0.4, 0.8, 1.6], density: [0.1, 1, 0.5, 0] });
    expect(t.omegaMin).toBe(0.4);
    expect(t.omegaMax).toBe(1.6);
    expect(t.density(0)).toBe(0.1);
    expect(t.hs).toBeCloseTo(4 * Math.sqrt(0.5 * (0.1 + 1) * 0.4 + 0.5 * 1.5 * 0.4 + 0.5 * 0.5 * 0.8), 12);
  });

  it('names the bad entry and the source', () => {
    expect(() => tabulatedSpectrum({ omega: [0.1, 0.3, 0.2], density: [0, 1, 0] }, { source: 'a.csv' })).toThrow(
      'tabulatedSpectrum (a.csv): omega[2] = 0.2 is not greater than omega[1] = 0.3; sort the table by frequency and remove duplicates.',
    );
    expect(() => tabulatedSpectrum({ omega: [0.1, 0.2], density: [0, -1] })).toThrow(/density\[1\] = -1 must be a spectral density ≥ 0/);
    expect(() => tabulatedSpectrum({ omega: [0.1, 0.2], density: [1] })).toThrow(/omega has 2 entries but density has 1/);
    expect(() => tabulatedSpectrum({ omega: [0.1, 0.2], density: [0, 0] })).toThrow(/holds no energy/);
    expect(() => tabulatedSpectrum({ omega: [0.1, Number.NaN], density: [0, 1] })).toThrow(/omega\[1\] = NaN/);
  });
});

describe('cos2sSpreading', () => {
  it.each([
    [1, 'full-angle'],
    [2, 'full-angle'],
    [4.5, 'full-angle'],
    [1, 'half-angle'],
    [10, 'half-angle'],
    [40, 'half-angle'],
  ] as const)('integrates to 1 (s = %s, %s)', (s, form) => {
    const d = cos2sSpreading(s, form);
    expect(trapezoid((t) => d.density(t), -Math.PI, Math.PI, 200_000)).toBeCloseTo(1, 6);
    expect(d.density(0.3)).toBeCloseTo(d.density(-0.3), 14);
    expect(d.density(d.halfWidth + 0.01)).toBe(0);
  });

  it('is (2/π) cos²θ for the full-angle form with s = 1', () => {
    const d = cos2sSpreading(1);
    for (const t of [0, 0.4, 1, 1.5]) expect(d.density(t)).toBeCloseTo((2 / Math.PI) * Math.cos(t) ** 2, 12);
  });

  it('discretises with weights that sum to 1 and give E[cos²θ] = 3/4 for s = 1', () => {
    const q = discretiseSpreading(cos2sSpreading(1), 31);
    let sum = 0;
    let c2 = 0;
    q.weights.forEach((w, j) => {
      sum += w;
      c2 += w * Math.cos(q.angles[j]!) ** 2;
    });
    expect(sum).toBeCloseTo(1, 12);
    // ∫ (2/π) cos⁴θ dθ over [−π/2, π/2] = 3/4
    expect(c2).toBeCloseTo(0.75, 3);
    expect(q.angles[15]).toBeCloseTo(0, 14);
  });

  it('rejects a bad exponent or form', () => {
    expect(() => cos2sSpreading(0)).toThrow(/s must be a positive spreading exponent/);
    expect(() => cos2sSpreading(2, 'quarter' as never)).toThrow(/form must be 'full-angle' or 'half-angle', got 'quarter'/);
    expect(() => discretiseSpreading(cos2sSpreading(1), 0)).toThrow(/count must be an integer ≥ 1, got 0/);
  });
});
