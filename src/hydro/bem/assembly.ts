/**
 * Right-hand sides and pressure integrals of the panel method (docs/BEM.md), e^{−iωt} as inside the solver:
 * radiation ∂φ_j/∂n = n_j, diffraction ∂φ_D/∂n = −∂φ_I/∂n of the incident wave, and the integrals ∫ φ n_i dS over
 * the hull panels that give the forces.
 * @internal
 */
import { waveNumber } from '../../environment/waves.js';
import type { BemPanels } from './panels.js';

/** The wave of one period: ω [rad/s], K = ω²/g [1/m], the propagating wavenumber k₀ [1/m] (= K in deep water), depth h [m], g [m/s²]. */
export interface BemWave {
  readonly omega: number;
  readonly k: number;
  readonly k0: number;
  readonly depth: number;
  readonly g: number;
}

/** The {@link BemWave} of period `period` [s] at depth `depth` [m] (Infinity: deep water) and gravity `g` [m/s²]. */
export function bemWave(period: number, depth: number, g: number): BemWave {
  const omega = (2 * Math.PI) / period;
  const k = (omega * omega) / g;
  // finite depth: k0 tanh k0h = K (incident wave, Green function's propagating mode)
  const k0 = depth === Infinity ? k : waveNumber(omega, depth, g);
  return { omega, k, k0, depth, g };
}

/** Radiation right-hand side of mode `j`: ∂φ_j/∂n = n_j (interleaved, all `n` panels; the rows of `modes`) into `out`; returns `out`. */
export function radiationRhsInto(modes: Float64Array, j: number, n: number, out: Float64Array): Float64Array {
  for (let p = 0; p < n; p++) {
    out[2 * p] = modes[j * n + p]!;
    out[2 * p + 1] = 0;
  }
  return out;
}

/** The incident wave on the panels for one heading: its potential on the hull and the diffraction right-hand side. */
export interface IncidentWave {
  /** φ_I at the hull panel centroids (interleaved). */
  readonly potential: Float64Array;
  /** −∂φ_I/∂n on all panels (interleaved; zero on the lids). */
  readonly rhs: Float64Array;
}

/**
 * The incident wave φ_I = −(i g/ω) Z(z) e^{ik₀(x cos β + y sin β)} (unit amplitude, Z = e^{kz} in deep water,
 * cosh k₀(z+h)/cosh k₀h at depth h) travelling towards `beta` [rad], on `panels`, into `out`; returns `out`.
 */
export function incidentWaveInto(panels: BemPanels, wave: BemWave, beta: number, out: IncidentWave): IncidentWave {
  const { set, hullCount } = panels;
  const { omega, k, k0, depth, g } = wave;
  const cb = Math.cos(beta);
  const sb = Math.sin(beta);
  const rhs = out.rhs;
  const incident = out.potential;
  rhs.fill(0);
  for (let p = 0; p < hullCount; p++) {
    const x = set.centroids[3 * p]!, y = set.centroids[3 * p + 1]!, z = set.centroids[3 * p + 2]!;
    // cosh k0(z+h)/cosh k0h (e^{kz} in deep water) and its z derivative ratio tanh k0(z+h)
    const amp = (g / omega) * (depth === Infinity ? Math.exp(k * z) : (Math.exp(k0 * z) + Math.exp(-k0 * (z + 2 * depth))) / (1 + Math.exp(-2 * k0 * depth)));
    const th = k0 * (x * cb + y * sb);
    // −i (g/ω) e^{kz} (cos θ + i sin θ) = (g/ω) e^{kz} (sin θ − i cos θ)
    const pr = amp * Math.sin(th);
    const pi = -amp * Math.cos(th);
    incident[2 * p] = pr;
    incident[2 * p + 1] = pi;
    // ∇φ_I = φ_I (ik cos β, ik sin β, k): ∂φ_I/∂n = φ_I (ik (nx cos β + ny sin β) + k nz)
    const nh = k0 * (set.normals[3 * p]! * cb + set.normals[3 * p + 1]! * sb);
    const nv = (depth === Infinity ? k : k0 * Math.tanh(k0 * (z + depth))) * set.normals[3 * p + 2]!;
    const dnRe = pr * nv - pi * nh;
    const dnIm = pi * nv + pr * nh;
    rhs[2 * p] = -dnRe;
    rhs[2 * p + 1] = -dnIm;
  }
  return out;
}

/**
 * ∫ φ n_i dS over the hull panels for every mode i of `modes` (6N rows of n), φ interleaved on the hull panels,
 * into `out` (interleaved, 6N); returns `out`.
 */
export function modeIntegralsInto(panels: BemPanels, modes: Float64Array, phi: Float64Array, out: Float64Array): Float64Array {
  const { set, hullCount } = panels;
  const n = set.count;
  const nDof = modes.length / n;
  for (let i = 0; i < nDof; i++) {
    let re = 0;
    let im = 0;
    for (let p = 0; p < hullCount; p++) {
      const w = modes[i * n + p]! * set.areas[p]!;
      re += phi[2 * p]! * w;
      im += phi[2 * p + 1]! * w;
    }
    out[2 * i] = re;
    out[2 * i + 1] = im;
  }
  return out;
}
