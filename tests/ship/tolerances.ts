/**
 * Tolerances of tests/ship/hydrostatics.test.ts that the validation page (tools/docs/validation.ts) shows: the test
 * asserts these numbers and the page reads them from here.
 */
export const HYDROSTATICS = Object.freeze({
  /** Relative error of every quantity of a hull whose offset table is exact (box, prism, wedge): round-off [-]. */
  exactTable: 1e-12,
  /** Relative error of the Wigley hull's coefficients on its 41 × 81 table of offsets (discretisation) [-]. */
  wigley: 0.005,
});
