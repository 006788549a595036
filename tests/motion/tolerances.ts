/**
 * Tolerances of the motion tests that the validation page (tools/docs/validation.ts) shows: the tests assert these
 * numbers and the page reads them from here, so a changed bound changes both.
 */

/** solveRaos against the BEM `.4` files of data/ (tests/motion/frequency.test.ts), over entries above 1 % of each DOF's maximum. */
export const RAO_VS_BEM = Object.freeze({
  /** Largest relative |ξ| error [-]. */
  amplitude: 0.005,
  /** Largest phase error [deg]. */
  phaseDeg: 2,
});

/** FossenModel free decay against the damped single-mode oscillator (tests/motion/fossen.test.ts). */
export const FREE_DECAY = Object.freeze({
  /** |mean up-crossing period / damped period − 1| [-]. */
  period: 1e-4,
  /** |mean logarithmic decrement of the peaks / 2πζ/√(1 − ζ²) − 1| [-]. */
  decrement: 1e-4,
});
