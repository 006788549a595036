/**
 * Numerical zero on the pages' charts. A panel method returns the roll RAO of a symmetric hull in head seas as
 * ~1e-10 deg/m (round-off), not 0; autoscaled, that noise fills the chart like a real response. The rule: a
 * computed curve whose largest |value| is at most {@link NUMERICAL_ZERO} times a reference scale of the same
 * quantity is drawn as zero and its legend says so. The reference is the largest value of the same quantity over
 * the DOFs of the same kind (translations surge/sway/heave, rotations roll/pitch/yaw) at the same heading, over all
 * periods: roll is compared with pitch and yaw, sway with surge and heave.
 */

/** Relative floor: a curve at most 10⁻⁶ of its reference is numerical zero (BEM round-off is ~10⁻¹⁰ of it). */
export const NUMERICAL_ZERO = 1e-6;

/** Legend text of a curve drawn as numerical zero. */
export const ZERO_LABEL = '≈ 0 (numerical zero: below 10⁻⁶ of the other DOFs, e.g. by symmetry)';

/** Largest |value| of `values` (0 for none; NaN entries ignored). */
export function maxAbs(values: readonly number[]): number {
  let m = 0;
  for (const v of values) if (Math.abs(v) > m) m = Math.abs(v);
  return m;
}

/** Whether `values` is numerical zero against `reference` (> 0): max |value| ≤ NUMERICAL_ZERO × reference. */
export function isNumericalZero(values: readonly number[], reference: number): boolean {
  return reference > 0 && maxAbs(values) <= NUMERICAL_ZERO * reference;
}

/** DOFs of the same kind as `dof` (0–2 translations, 3–5 rotations) within one body of six. */
export function sameKindDofs(dof: number): number[] {
  const first = dof - (dof % 6) + (dof % 6 >= 3 ? 3 : 0);
  return [first, first + 1, first + 2];
}
