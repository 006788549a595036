/**
 * When a finite water depth is deep water for the panel method (docs/BEM.md, "Deep enough"): the finite-depth Green
 * function G_h differs from the deep-water one G_∞ by
 *
 *   - terms in e^{−2kh} (the propagating mode's a₀ against 2K e^{K(z+ζ)}, tanh kh in the dispersion relation, the
 *     incident wave's cosh k(z+h)/cosh kh against e^{kz}): below half the double-precision epsilon (2^{−54}) once
 *     kh ≥ {@link DEEP_KH} = 19 (e^{−38} = 3.1e−17), where tanh kh = 1 in double precision;
 *   - the seabed's image of the non-wave (local) part of G: G_∞ decays like 1/(K² r³) far below the source (its
 *     1/r and the free-surface terms cancel to that order), so G_h − G_∞ ≈ c/(K² h³) with c ≈ 1 over a body small
 *     against h (tests/hydro/bemDepthSwitch.test.ts measures it). Against the body's own influence 1/L (L its
 *     extent) that is L/(K²h³): it reaches round-off only at absurd depths, so the switch takes it below
 *     {@link DEEP_SEABED_TOLERANCE} = 1e−6, far below any panel mesh's discretisation error (≥ 1e−3).
 *
 * With both at the longest period (the smallest K), the whole run uses the deep-water Green function and
 * dispersion relation (the finite-depth correction is then noise, and at kh in the hundreds its quadrature would
 * need thousands of nodes per panel pair).
 * @internal
 */

/** kh above which e^{−2kh} < 2^{−54} (tanh kh = 1 in double precision). */
export const DEEP_KH = 19;

/** Largest relative seabed effect L/(K²h³) that counts as deep water. */
export const DEEP_SEABED_TOLERANCE = 1e-6;

/**
 * The depth [m] the solver uses for water depth `depth` [m], the longest period `longestPeriod` [s], gravity `g`
 * [m/s²] and bodies of extent `extent` [m] (the diagonal of their bounding box): Infinity when the water is deep
 * for the panel method (see the module notes), else `depth`.
 */
export function solverDepth(depth: number, longestPeriod: number, g: number, extent: number): number {
  return depth >= deepWaterDepth(longestPeriod, g, extent) ? Infinity : depth;
}

/**
 * The smallest depth [m] {@link solverDepth} treats as deep water for the longest period `longestPeriod` [s],
 * gravity `g` [m/s²] and body extent `extent` [m].
 */
export function deepWaterDepth(longestPeriod: number, g: number, extent: number): number {
  const omega = (2 * Math.PI) / longestPeriod;
  const K = (omega * omega) / g;
  return Math.max(DEEP_KH / K, Math.cbrt(extent / (K * K * DEEP_SEABED_TOLERANCE)));
}

/** The extent L [m] of the bodies of a run: the diagonal of the box spanned by every body's panel centroids. */
export function bodiesExtent(meshes: readonly { readonly centroids: Float64Array; readonly panelCount: number }[]): number {
  let x0 = Infinity, y0 = Infinity, z0 = Infinity, x1 = -Infinity, y1 = -Infinity, z1 = -Infinity;
  for (const { centroids: c, panelCount } of meshes) {
    for (let p = 0; p < panelCount; p++) {
      x0 = Math.min(x0, c[3 * p]!);
      x1 = Math.max(x1, c[3 * p]!);
      y0 = Math.min(y0, c[3 * p + 1]!);
      y1 = Math.max(y1, c[3 * p + 1]!);
      z0 = Math.min(z0, c[3 * p + 2]!);
      z1 = Math.max(z1, c[3 * p + 2]!);
    }
  }
  return Math.hypot(x1 - x0, y1 - y0, z1 - z0);
}
