/**
 * Radiation damping two ways, for tests of energy consistency of the panel method.
 * @internal
 */
import { modeIntegralsInto, radiationRhsInto } from './assembly.js';
import { kochinInto } from './drift.js';
import { InfluenceSystem } from './influenceSystem.js';
import { bemPanels, rigidModes } from './panels.js';
import type { BemBody } from './solver.js';
import { validateBemInput } from './validate.js';

/** Directions of the far-field energy integral. */
const N_THETA = 360;

/**
 * Radiation damping of every DOF two ways at one period [s]: near field (pressure on the hull, B_jj = −ρω Im ∫φ_j n_j
 * dS as in `solveBem`) and far field from the Kochin function H_j(θ) = Σ_p σ_p A_p e^{k z_p} e^{−ik(x_p cos θ + y_p
 * sin θ)} of the source strengths (all panels, lid included): the radiated wave φ ≈ 2πik e^{kz} √(2/(πkR))
 * e^{i(kR − π/4)} H(θ) carries the power ρω|φ|²/4 per unit crest length, so B_jj = 4πρωk ∫₀^{2π} |H_j|² dθ.
 * Deep water; ρ [kg/m³] default 1025, g [m/s²] default 9.81.
 * @internal
 */
export function dampingNearAndFar(bodies: readonly BemBody[], period: number, options: { rho?: number; g?: number; irregularFrequencyRemoval?: boolean } = {}): { near: Float64Array; far: Float64Array } {
  const rho = options.rho ?? 1025;
  const g = options.g ?? 9.81;
  validateBemInput(bodies, { periods: [period], headings: [] }, Infinity);
  const panels = bemPanels(bodies, options.irregularFrequencyRemoval !== false);
  const n = panels.set.count;
  const omega = (2 * Math.PI) / period;
  const k = (omega * omega) / g;
  const system = new InfluenceSystem(panels.set, panels.hullCount);
  system.factor(k);
  const modes = rigidModes(panels, bodies);
  const nDof = 6 * bodies.length;
  const near = new Float64Array(nDof);
  const far = new Float64Array(nDof);
  const rhs = new Float64Array(2 * n);
  const sigma = new Float64Array(2 * n);
  const phi = new Float64Array(2 * panels.hullCount);
  const integrals = new Float64Array(2 * nDof);
  const h = new Float64Array(4);
  for (let j = 0; j < nDof; j++) {
    radiationRhsInto(modes, j, n, rhs);
    modeIntegralsInto(panels, modes, system.hullPotential(rhs, phi), integrals);
    near[j] = -rho * omega * integrals[2 * j + 1]!;
    system.sourceStrengths(rhs, sigma);
    let integral = 0;
    for (let t = 0; t < N_THETA; t++) {
      kochinInto(panels.set, sigma, k, (2 * Math.PI * t) / N_THETA, h);
      integral += h[0]! * h[0]! + h[1]! * h[1]!;
    }
    far[j] = 4 * Math.PI * rho * omega * k * integral * ((2 * Math.PI) / N_THETA);
  }
  return { near, far };
}
