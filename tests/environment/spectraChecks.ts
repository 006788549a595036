/**
 * The spectral checks shared by tests/environment/spectra.test.ts and the validation page (tools/docs/validation.ts):
 * Pierson–Moskowitz moments against their closed forms, the JONSWAP normalisation 4√m₀ = Hs by an independent
 * trapezoidal rule, and JONSWAP Tz, T1 against DNV-RP-C205's polynomial fits (eq. 3.5.5.8).
 */
import { bretschneiderSpectrum, jonswap, jonswapSpectrum, spectralMoments } from '../../src/environment/spectra.js';

/** Γ(3/4) (Abramowitz & Stegun table 6.1), an independent reference value. */
export const GAMMA_3_4 = 1.2254167024651776;

/** Plain trapezoidal ∫ f on a fine uniform grid: an integrator independent of the library's Simpson/Gauss code. */
export function trapezoid(f: (x: number) => number, a: number, b: number, n = 400_000): number {
  const h = (b - a) / n;
  let s = 0.5 * (f(a) + f(b));
  for (let i = 1; i < n; i++) s += f(a + i * h);
  return s * h;
}

/** The Pierson–Moskowitz sea of the moment check: Hs [m], Tp [s]. */
export const PM_CASE = Object.freeze({ hs: 2.5, tp: 9 });

/**
 * m₀, m₁, m₂ of `bretschneiderSpectrum(PM_CASE)` by spectralMoments (ω from 0.3 ωp to 400 ωp) and their closed forms
 * m_n = Hs²/16 · ωpⁿ (5/4)^{n/4} Γ(1 − n/4).
 */
export function pmMoments(): { computed: [number, number, number]; exact: [number, number, number] } {
  const { hs, tp } = PM_CASE;
  const wp = (2 * Math.PI) / tp;
  const m = spectralMoments(bretschneiderSpectrum({ hs, tp }), { omegaMin: 0.3 * wp, omegaMax: 400 * wp, intervals: 400_000 });
  const m0 = (hs * hs) / 16;
  return { computed: [m.m0, m.m1, m.m2], exact: [m0, m0 * wp * 1.25 ** 0.25 * GAMMA_3_4, m0 * wp * wp * Math.sqrt(1.25) * Math.sqrt(Math.PI)] };
}

/** The peak enhancements of the normalisation check. */
export const NORMALISATION_GAMMAS: readonly number[] = Object.freeze([1, 1.5, 2, 3.3, 5, 7, 10]);

/** 4√m₀ / Hs of jonswap(ω; Hs 3.7 m, Tp 9.3 s, γ) integrated by {@link trapezoid} from 0.2 ωp to 60 ωp. */
export function jonswapHsRatio(gamma: number): number {
  const hs = 3.7;
  const tp = 9.3;
  const wp = (2 * Math.PI) / tp;
  const m0 = trapezoid((w) => jonswap(w, { hs, tp, gamma }), 0.2 * wp, 60 * wp, 30_000);
  return (4 * Math.sqrt(m0)) / hs;
}

/** The peak enhancements of the DNV-RP-C205 check. */
export const DNV_GAMMAS: readonly number[] = Object.freeze([1, 2, 3.3, 5, 7]);

/** Tz = 2π√(m₀/m₂) and T1 = 2π m₀/m₁ of a JONSWAP sea (Hs 2 m, Tp 10 s, γ) and DNV-RP-C205's fits of them [s]. */
export function dnvPeriods(gamma: number): { tz: number; tzFit: number; t1: number; t1Fit: number } {
  const tp = 10;
  const s = jonswapSpectrum({ hs: 2, tp, gamma });
  const m = spectralMoments(s, { omegaMin: 0.1 * s.omegaMin, omegaMax: (40 * (2 * Math.PI)) / tp, intervals: 200_000 });
  return {
    tz: 2 * Math.PI * Math.sqrt(m.m0 / m.m2),
    tzFit: tp * (0.6673 + 0.05037 * gamma - 0.00623 * gamma ** 2 + 0.0003341 * gamma ** 3),
    t1: (2 * Math.PI * m.m0) / m.m1,
    t1Fit: tp * (0.7303 + 0.04936 * gamma - 0.006556 * gamma ** 2 + 0.000361 * gamma ** 3),
  };
}
