/**
 * Tolerances of tests/environment/spectra.test.ts that the validation page (tools/docs/validation.ts) shows: the
 * test asserts these numbers and the page reads them from here.
 */
export const SPECTRA = Object.freeze({
  /** Pierson–Moskowitz m₀ and m₁ by spectralMoments against their closed forms, relative [-]. */
  moment01: 5e-6,
  /** Pierson–Moskowitz m₂ against its closed form, relative [-] (the ω⁻¹ tail converges slowest). */
  moment2: 5e-5,
  /** JONSWAP normalisation |4√m₀ / Hs − 1| for every γ [-]. */
  normalisation: 5e-6,
  /** JONSWAP Tz and T1 against the DNV-RP-C205 polynomial fits, relative [-]. */
  dnvPeriodFits: 0.01,
});
