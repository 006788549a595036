/**
 * Phasors e^{iψᵢ} of many wave components, kept as separate cos and sin arrays (the layout the summing loops of the
 * excitation, the drift and the response synthesis read): exact values, and the advance by one time step as a
 * complex product, (cᵢ + i sᵢ)(cos ωᵢδ + i sin ωᵢδ), which costs four multiplications instead of a cosine and a
 * sine. Callers re-anchor on exact values every few dozen steps so that rounding cannot accumulate.
 */

/**
 * cos(ωᵢ t + φᵢ) into `cos` and sin(ωᵢ t + φᵢ) into `sin` for every component (φ = 0 when `phase` is null), e.g.
 * with t = δ the step rotations of {@link rotatePhasors}. `omega` [rad/s], `t` [s], `phase` [rad]. Allocates nothing.
 */
export function phasorsInto(omega: ArrayLike<number>, t: number, phase: ArrayLike<number> | null, cos: Float64Array, sin: Float64Array): void {
  const count = omega.length;
  for (let i = 0; i < count; i++) {
    const psi = phase === null ? omega[i]! * t : omega[i]! * t + phase[i]!;
    cos[i] = Math.cos(psi);
    sin[i] = Math.sin(psi);
  }
}

/**
 * Advances every phasor (cos[i], sin[i]) by its step rotation (stepCos[i], stepSin[i]) in place:
 * (c + i s)(rc + i rs) = (c·rc − s·rs) + i(s·rc + c·rs). Allocates nothing.
 */
export function rotatePhasors(stepCos: ArrayLike<number>, stepSin: ArrayLike<number>, cos: Float64Array, sin: Float64Array): void {
  const count = stepCos.length;
  for (let i = 0; i < count; i++) {
    const c = cos[i]!;
    const s = sin[i]!;
    cos[i] = c * stepCos[i]! - s * stepSin[i]!;
    sin[i] = s * stepCos[i]! + c * stepSin[i]!;
  }
}
