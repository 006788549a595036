/**
 * Gauss–Legendre quadrature rules (Abramowitz & Stegun 1964, Table 25.4): ∫₋₁¹ f(x) dx ≈ Σ wᵢ f(xᵢ), exact for
 * polynomials of degree 2n − 1. Plain arrays (read-only by type; a frozen array of numbers reads slower); a hot loop
 * copies the one it needs into a local first.
 */

/** Nodes of the 8-point rule on [−1, 1], ascending. */
export const GAUSS_LEGENDRE_8_NODES: readonly number[] = [-0.9602898564975363, -0.7966664774136267, -0.525532409916329, -0.1834346424956498, 0.1834346424956498, 0.525532409916329, 0.7966664774136267, 0.9602898564975363];

/** Weights of the 8-point rule on [−1, 1] (they sum to 2). */
export const GAUSS_LEGENDRE_8_WEIGHTS: readonly number[] = [0.1012285362903763, 0.2223810344533745, 0.3137066458778873, 0.362683783378362, 0.362683783378362, 0.3137066458778873, 0.2223810344533745, 0.1012285362903763];

/** Nodes of the 4-point rule mapped to [0, 1] ((1 + xᵢ)/2), ascending. */
export const GAUSS_LEGENDRE_4_UNIT_NODES: readonly number[] = [0.06943184420297371, 0.33000947820757187, 0.6699905217924281, 0.9305681557970262];

/** Weights of the 4-point rule on [0, 1] (wᵢ/2; they sum to 1). */
export const GAUSS_LEGENDRE_4_UNIT_WEIGHTS: readonly number[] = [0.17392742256872692, 0.3260725774312731, 0.3260725774312731, 0.17392742256872692];
