/**
 * One section of the matrix fit, P h(s) with the damper–spring–mass transfer h(s) = s/(s² + 2ζω₀ s + ω₀²) and a
 * positive semidefinite weight P: h(iω), its impulse response h(t), and the weight P_ij of an entry.
 */

/**
 * One section of the matrix fit: P h(s) with h(s) = s/(s² + 2ζω₀ s + ω₀²) and P = Σ_r λ_r u_r u_rᵀ over its kept
 * eigen-directions (λ_r > 0), positive real and positive semidefinite, hence passive. Realised with two states per
 * direction.
 */
export interface RadiationFitSection {
  /** Natural frequency ω₀ of the section [rad/s]. */
  readonly naturalFrequency: number;
  /** Damping ratio ζ of the section (0 < ζ < 1). */
  readonly dampingRatio: number;
  /** Eigenvalues λ_r > 0 of P [kg/s², kg·m/s², kg·m²/s²; h(s) is in s]. */
  readonly values: Float64Array;
  /** Their unit eigenvectors u_r, one after the other (6N entries each). */
  readonly vectors: Float64Array;
}

/** h(iω) = iω / (ω₀² − ω² + 2iζω₀ω) [s] at ω [rad/s] into out[0] (real part), out[1] (imaginary part); returns `out`. */
export function sectionTransfer(naturalFrequency: number, dampingRatio: number, omega: number, out: Float64Array): Float64Array {
  const dr = naturalFrequency * naturalFrequency - omega * omega;
  const di = 2 * dampingRatio * naturalFrequency * omega;
  const d = dr * dr + di * di;
  out[0] = (omega * di) / d;
  out[1] = (omega * dr) / d;
  return out;
}

/**
 * The impulse response of P_ij h: P_ij h(t) with h(t) = e^{−ζω₀t} (cos ω_d t − ζω₀/ω_d sin ω_d t), ω_d = ω₀√(1 − ζ²),
 * at t ≥ 0 [s], for the weight P_ij = `weight` [units of λ per s].
 */
export function sectionKernel(naturalFrequency: number, dampingRatio: number, weight: number, t: number): number {
  const decay = dampingRatio * naturalFrequency;
  const wd = naturalFrequency * Math.sqrt(1 - dampingRatio * dampingRatio);
  return weight * Math.exp(-decay * t) * (Math.cos(wd * t) - (decay / wd) * Math.sin(wd * t));
}

/** P_ij = Σ_r λ_r u_r,i u_r,j of the section on `dofCount` DOFs [units of λ]. */
export function sectionWeight(section: RadiationFitSection, dofCount: number, i: number, j: number): number {
  let weight = 0;
  for (let r = 0; r < section.values.length; r++) weight += section.values[r]! * section.vectors[r * dofCount + i]! * section.vectors[r * dofCount + j]!;
  return weight;
}
