/**
 * The zero- and infinite-frequency limits of the added mass (docs/BEM.md, "ω = 0 and ω = ∞"), as Capytaine solves
 * them: at both limits the free-surface condition −ω²φ + g ∂φ/∂z = 0 becomes a rigid wall or a pressure-release
 * plane, the Green function becomes a Rankine source and its image across z = 0, the potential is real (no waves are
 * radiated: zero damping, and no exciting force is defined there), and one real LU per limit gives A for all 6N modes:
 * - ω → 0 (K = ω²/g → 0): ∂φ/∂z = 0 on z = 0, G = 1/r + 1/r₁ (positive image);
 * - ω → ∞ (K → ∞): φ = 0 on z = 0, G = 1/r − 1/r₁ (negative image); at depth h the seabed ∂φ/∂z = 0 adds the images
 *   of the period-4h lattice (sources +1 at z = ζ + 4mh and −2h − ζ + 4mh, −1 at −ζ + 4mh and −2h + ζ + 4mh).
 * At finite depth the ω → 0 limit is not finite for a body that pierces the free surface (the heave flux spreads
 * in a layer of depth h, like a 2-D source: A₃₃ grows as −ln ω), so only A(∞) is given there.
 * No lid is needed: the interior problems of both limits have no eigenvalues (no irregular frequencies).
 * @internal
 */
import { realLuFactor, realLuSolve, SingularMatrixError } from '../../math/lu.js';
import { bemPanels, rigidModes, type BemPanelsBody, type BemPanels } from './panels.js';
import { rankinePanel } from './rankine.js';

/** Added-mass limits of a run, 6N×6N row-major [kg, kg·m, kg·m²]; `zero` is null at finite depth (see the file header). */
export interface AddedMassLimits {
  readonly zero: Float64Array | null;
  readonly infinite: Float64Array;
}

/** Seabed lattice cells (±m periods of 4h) summed at finite depth: the truncation error falls as 1/m² (a cylinder of draft h/2: 0.3 % at 2 cells, 0.02 % at 8). */
const LATTICE_CELLS = 8;

/**
 * A(ω = 0) and A(ω = ∞) of `bodies` (hull panels only, full hydrodynamic interaction) in water of density `rho`
 * [kg/m³] and depth `depth` [m] (Infinity: deep water; then both, else `zero` is null).
 */
export function addedMassLimits(bodies: readonly BemPanelsBody[], rho: number, depth = Infinity): AddedMassLimits {
  const panels = bemPanels(bodies, false);
  const modes = rigidModes(panels, bodies);
  const infinite = limitAddedMass(panels, modes, -1, depth, rho);
  const zero = depth === Infinity ? limitAddedMass(panels, modes, 1, depth, rho) : null;
  return { zero, infinite };
}

/**
 * A_ij = −ρ ∫ φ_j n_i dS with ∂φ_j/∂n = n_j (normals into the fluid), for the image sign `sign` (+1: ω = 0, −1: ω = ∞),
 * from the same source formulation as the solver: K σ = n_j with K_ij = ∂G/∂n_i − 2π δ_ij, φ = S σ with S_ij = G.
 */
function limitAddedMass(panels: BemPanels, modes: Float64Array, sign: 1 | -1, depth: number, rho: number): Float64Array {
  const n = panels.set.count;
  const s = new Float64Array(n * n);
  const k = new Float64Array(n * n);
  assembleLimit(panels, sign, depth, s, k);
  const pivots = new Int32Array(n);
  try {
    realLuFactor(k, n, pivots);
  } catch (error) {
    if (error instanceof SingularMatrixError) throw new SingularMatrixError(error.column, `Panel-method influence matrix at ω = ${sign > 0 ? '0' : '∞'}`);
    throw error;
  }
  const nDof = modes.length / n;
  const a = new Float64Array(nDof * nDof);
  const sigma = new Float64Array(n);
  const phi = new Float64Array(n);
  const areas = panels.set.areas;
  for (let j = 0; j < nDof; j++) {
    realLuSolve(k, n, pivots, modes.subarray(j * n, (j + 1) * n), sigma);
    for (let p = 0; p < n; p++) {
      let v = 0;
      for (let q = 0; q < n; q++) v += s[p * n + q]! * sigma[q]!;
      phi[p] = v;
    }
    for (let i = 0; i < nDof; i++) {
      let integral = 0;
      for (let p = 0; p < n; p++) integral += phi[p]! * modes[i * n + p]! * areas[p]!;
      a[i * nDof + j] = -rho * integral;
    }
  }
  return a;
}

/** S and K (row-major n×n) of the limit Green function: the source, its image across z = 0 with `sign`, and at finite depth the seabed lattice. */
function assembleLimit(panels: BemPanels, sign: 1 | -1, depth: number, s: Float64Array, k: Float64Array): void {
  const set = panels.set;
  const n = set.count;
  const out = new Float64Array(4);
  // Each image as [offset, flip, strength]: Φ of the source panel evaluated at (x, y, offset + flip·z) of the field
  // point is the potential of the panel's image at ζ − offset (flip +1, translated) or offset − ζ (flip −1, mirrored);
  // flip −1 also turns the sign of ∂/∂z.
  const images: [offset: number, flip: 1 | -1, strength: number][] = [];
  if (depth === Infinity) images.push([0, -1, sign]);
  else {
    for (let m = -LATTICE_CELLS; m <= LATTICE_CELLS; m++) {
      const c = 4 * m * depth;
      if (m !== 0) images.push([-c, 1, 1]); // +1 at ζ + c
      images.push([c - 2 * depth, -1, 1], [c, -1, -1], [2 * depth - c, 1, -1]); // +1 at c − 2h − ζ, −1 at c − ζ and at ζ + c − 2h
    }
  }
  for (let i = 0; i < n; i++) {
    const px = set.centroids[3 * i]!, py = set.centroids[3 * i + 1]!, pz = set.centroids[3 * i + 2]!;
    const nx = set.normals[3 * i]!, ny = set.normals[3 * i + 1]!, nz = set.normals[3 * i + 2]!;
    for (let j = 0; j < n; j++) {
      rankinePanel(set, j, px, py, pz, i === j, out);
      let sv = out[0]!;
      let kv = nx * out[1]! + ny * out[2]! + nz * out[3]! - (i === j ? 2 * Math.PI : 0);
      for (const [offset, flip, strength] of images) {
        rankinePanel(set, j, px, py, offset + flip * pz, false, out);
        sv += strength * out[0]!;
        kv += strength * (nx * out[1]! + ny * out[2]! + flip * nz * out[3]!);
      }
      s[i * n + j] = sv;
      k[i * n + j] = kv;
    }
  }
}
