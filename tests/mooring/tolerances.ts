/**
 * Tolerances of tests/mooring/moorpy.test.ts that the validation page (tools/docs/validation.ts) shows: the test
 * asserts these numbers and the page reads them from here.
 */
export const MOORPY = Object.freeze({
  /** Fairlead H and V against MoorPy, relative to max(|value|, 10⁻³ of the line's scale) [-]. */
  tension: 1e-3,
  /** Fairlead stiffness entries against MoorPy, relative to max(|entry|, 10⁻³ of the diagonal scale) [-]. */
  stiffness: 0.01,
});
