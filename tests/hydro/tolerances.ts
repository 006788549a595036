/**
 * Tolerances of tests/hydro/bemSpecHull.test.ts (solveBem against Capytaine on the PSV of specs/, same panels) that
 * the validation page (tools/docs/bemValidation.ts) shows: the test asserts these numbers and the page reads them
 * from here. Measures as in tests/helpers/bemReference.ts.
 */
export const BEM_SPEC_HULL = Object.freeze({
  /** Added mass, entry (i, j) against √(sᵢ sⱼ) [-]. */
  addedMass: 0.03,
  /** Radiation damping, the same measure [-]. */
  damping: 0.03,
  /** Exciting force |X − X_ref| against the DOF's peak [-]. */
  excitation: 0.03,
  /** Exciting-force phase where the reference is ≥ 10 % of the peak [deg]. */
  excitationPhaseDeg: 4,
  /** RAOs |ξ − ξ_ref| against the DOF's peak [-]. */
  rao: 0.03,
  /** Restoring (heave, roll, pitch) against the spec's offsets hydrostatics, diagonal scale [-]. */
  restoring: 0.01,
});
