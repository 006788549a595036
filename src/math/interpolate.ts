/**
 * The one interpolation module: binary search of a sorted axis and piecewise-linear interpolation on it. Every
 * function is allocation-free, so that hot paths (spectral densities, RAO lookups, inverse-CDF sampling) may
 * call it per sample.
 */

/**
 * Index `i` of the cell [axis[i], axis[i + 1]] that holds `at`, by binary search of the ascending `axis`
 * (length ≥ 2): the largest i ≤ length − 2 with axis[i] ≤ at, clamped to 0 below the axis and to length − 2 above.
 * Repeated axis values are allowed (the cell right of them is returned). Allocates nothing.
 */
export function bracketIndex(axis: ArrayLike<number>, at: number): number {
  let lo = 0;
  let hi = axis.length - 1;
  while (hi - lo > 1) {
    const mid = (lo + hi) >> 1;
    if (axis[mid]! <= at) lo = mid;
    else hi = mid;
  }
  return lo;
}

/**
 * Fraction t ∈ [0, 1] of `at` in the cell [axis[i], axis[i + 1]] (clamped), so that a linear interpolant is
 * f[i] + t (f[i + 1] − f[i]); 0.5 for a cell of zero width.
 */
export function cellFraction(axis: ArrayLike<number>, i: number, at: number): number {
  const x0 = axis[i]!;
  const width = axis[i + 1]! - x0;
  if (!(width > 0)) return 0.5;
  const t = (at - x0) / width;
  return t < 0 ? 0 : t > 1 ? 1 : t;
}

/**
 * f(at) by linear interpolation of the table (x ascending, f) with constant extrapolation: f[0] at or below x[0],
 * f[last] at or above x[last]. Units are those of `f`. Allocates nothing.
 */
export function interpolateLinear(x: ArrayLike<number>, f: ArrayLike<number>, at: number): number {
  const last = x.length - 1;
  if (!(at > x[0]!)) return f[0]!;
  if (at >= x[last]!) return f[last]!;
  const lo = bracketIndex(x, at);
  const t = (at - x[lo]!) / (x[lo + 1]! - x[lo]!);
  return f[lo]! + t * (f[lo + 1]! - f[lo]!);
}

/**
 * Inverse of a non-decreasing tabulated function (x, F): the x where F = target, linear in each cell, clamped to
 * x[0] / x[last] outside F's range (e.g. inverse-CDF sampling). Allocates nothing.
 */
export function inverseMonotone(x: ArrayLike<number>, f: ArrayLike<number>, target: number): number {
  const last = f.length - 1;
  if (target <= f[0]!) return x[0]!;
  if (target >= f[last]!) return x[last]!;
  const lo = bracketIndex(f, target);
  const hi = lo + 1;
  const df = f[hi]! - f[lo]!;
  return df > 0 ? x[lo]! + ((target - f[lo]!) / df) * (x[hi]! - x[lo]!) : 0.5 * (x[lo]! + x[hi]!);
}
