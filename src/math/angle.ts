/** Angle wrapping [rad]: one rule for the whole library (the heading folds of the twin, the heading axis of TransferGrid). */

const TWO_PI = 2 * Math.PI;

/** The angle `a` [rad] wrapped into [0, 2π). */
export function wrapAngle(a: number): number {
  return ((a % TWO_PI) + TWO_PI) % TWO_PI;
}

/** The angle `a` [rad] wrapped into (−π, π]. */
export function wrapSignedAngle(a: number): number {
  const w = wrapAngle(a);
  return w > Math.PI ? w - TWO_PI : w;
}
