/**
 * What `solveBem` says about its own answer (docs/BEM.md, "Warnings and errors"): before the solve, panels too
 * coarse for the shortest wave (`bem.coarse-mesh`) and a keel too close to the seabed for its panels
 * (`bem.seabed-clearance`); after each period, non-finite coefficients (an error, `bem.non-finite`) and negative
 * diagonal damping (`bem.negative-damping`, naming the body, DOF and period).
 * @internal
 */
import { dispersionOmega, waveNumber } from '../../environment/waves.js';
import { VesselHydroError } from '../../errors.js';
import type { WarningHandler } from '../../warnings.js';
import type { PanelMesh } from '../mesh/panelMesh.js';
import { meshSize } from '../mesh/validate.js';
import type { PanelSet } from './rankine.js';

/** Panels per wavelength below which the mesh counts as too coarse (panels longer than λ/6). */
export const PANELS_PER_WAVELENGTH = 6;

/** Diagonal damping below −this × ρωL³ (translations) or ρωL⁵ (rotations), L the body's size, is reported as negative. */
export const NEGATIVE_DAMPING_TOLERANCE = 1e-6;

const DOF_NAMES = ['surge', 'sway', 'heave', 'roll', 'pitch', 'yaw'];

/** The longest edge [m] of panel `p` of `set`. */
function longestEdge(set: PanelSet, p: number): number {
  const c = set.corners;
  const n = set.sides[p]!;
  let longest = 0;
  for (let a = 0; a < n; a++) {
    const b = 12 * p + 3 * ((a + 1) % n), at = 12 * p + 3 * a;
    longest = Math.max(longest, Math.hypot(c[b]! - c[at]!, c[b + 1]! - c[at + 1]!, c[b + 2]! - c[at + 2]!));
  }
  return longest;
}

/**
 * Warns (`bem.coarse-mesh`) when panels of `set` (hulls and lids) within half a wavelength of the free surface are
 * longer than λ/{@link PANELS_PER_WAVELENGTH} at the shortest of `periods` [s] (λ from the dispersion relation at
 * depth `depth` [m], gravity `g` [m/s²]), naming the panels per wavelength, the size to use and the periods affected.
 */
export function warnCoarseMesh(set: PanelSet, periods: Float64Array, depth: number, g: number, onWarning: WarningHandler): void {
  const shortest = periods[0]!;
  const k = waveNumber((2 * Math.PI) / shortest, depth, g);
  const lambda = (2 * Math.PI) / k;
  let coarsest = 0;
  let coarse = 0;
  let near = 0;
  for (let p = 0; p < set.count; p++) {
    if (set.centroids[3 * p + 2]! < -0.5 * lambda) continue;
    near++;
    const size = longestEdge(set, p);
    if (size > lambda / PANELS_PER_WAVELENGTH) coarse++;
    coarsest = Math.max(coarsest, size);
  }
  if (coarse === 0) return;
  // the shortest period this mesh resolves: λ = 6 × its coarsest panel
  const limit = (2 * Math.PI) / dispersionOmega((2 * Math.PI) / (PANELS_PER_WAVELENGTH * coarsest), depth, g);
  const affected = periods.filter((t) => t < limit).length;
  const fmt = (x: number): string => x.toPrecision(3);
  onWarning({
    code: 'bem.coarse-mesh',
    message: `solveBem: at the shortest period ${fmt(shortest)} s the wavelength is ${fmt(lambda)} m, and ${coarse} of the ${near} panels within λ/2 of the free surface (hulls and lids) are longer than λ/${PANELS_PER_WAVELENGTH} = ${fmt(lambda / PANELS_PER_WAVELENGTH)} m (the longest ${fmt(coarsest)} m: ${fmt(lambda / coarsest)} panels per wavelength). Results at the ${affected} period(s) below ${fmt(limit)} s may be wrong (spikes in A and B, negative damping): use panels of at most ${fmt(lambda / PANELS_PER_WAVELENGTH)} m, or periods of ${fmt(limit)} s and longer with this mesh.`,
  });
}

/**
 * Warns (`bem.seabed-clearance`) when a hull panel of `mesh` (body `name`) reaches closer to the seabed at depth
 * `depth` [m] than its own size: the panels cannot resolve the flow in the gap.
 */
export function warnSeabedClearance(mesh: PanelMesh, name: string, depth: number, onWarning: WarningHandler): void {
  if (depth === Infinity) return;
  let worst = -1;
  let worstRatio = 1;
  for (let p = 0; p < mesh.panelCount; p++) {
    let lowest = 0;
    for (let v = 0; v < 4; v++) lowest = Math.min(lowest, mesh.vertices[3 * mesh.panels[4 * p + v]! + 2]!);
    const size = Math.sqrt(mesh.areas[p]!);
    const ratio = (lowest + depth) / size;
    if (ratio < worstRatio) {
      worstRatio = ratio;
      worst = p;
    }
  }
  if (worst < 0) return;
  const size = Math.sqrt(mesh.areas[worst]!);
  onWarning({
    code: 'bem.seabed-clearance',
    message: `solveBem: ${name}: panel ${worst + 1} is ${(worstRatio * size).toPrecision(3)} m above the seabed (depth ${depth} m) but ${size.toPrecision(3)} m in size; the panels cannot resolve the flow between the keel and the seabed (added mass and damping there may be wrong by orders of magnitude). Use panels smaller than the keel clearance near the keel, or check the depth.`,
  });
}

/** Per DOF of every body, the scale of its diagonal damping per unit ω [kg/s per rad/s]: ρL³ (translations), ρL⁵ (rotations), L the body's size. */
export function dampingScales(meshes: readonly PanelMesh[], rho: number): Float64Array {
  const scales = new Float64Array(6 * meshes.length);
  meshes.forEach((mesh, ib) => {
    const L = meshSize(mesh);
    for (let i = 0; i < 6; i++) scales[6 * ib + i] = rho * L ** (i < 3 ? 3 : 5);
  });
  return scales;
}

/**
 * Returns `values`, or throws `bem.non-finite` naming `what` (e.g. "the restoring matrix") when one of them is NaN or infinite.
 * @throws VesselHydroError `bem.non-finite`
 */
export function requireFinite(values: Float64Array, what: string): Float64Array {
  const bad = values.findIndex((v) => !Number.isFinite(v));
  if (bad < 0) return values;
  throw new VesselHydroError('bem.non-finite', `solveBem: ${what} is not finite (${values[bad]} at entry ${bad}); the panel method failed for this input (check the mesh, depth, period, rho and g for extreme values).`, { field: 'periods' });
}

/**
 * Checks the coefficients of one period [s] (`a`, `b` row-major 6N×6N, `excitation` interleaved): non-finite →
 * error; diagonal damping below −{@link NEGATIVE_DAMPING_TOLERANCE} × scale × ω → one `bem.negative-damping` warning
 * naming each such DOF of the bodies `names`.
 * @throws VesselHydroError `bem.non-finite` naming the period
 */
export function checkPeriod(period: number, a: Float64Array, b: Float64Array, excitation: Float64Array, scales: Float64Array, names: readonly string[], onWarning: WarningHandler): void {
  for (const [what, values] of [['added mass', a], ['damping', b], ['exciting force', excitation]] as const) requireFinite(values, `the ${what} at period ${period} s`);
  const nDof = scales.length;
  const omega = (2 * Math.PI) / period;
  const negative: string[] = [];
  for (let i = 0; i < nDof; i++) {
    const value = b[i * nDof + i]!;
    if (value < -NEGATIVE_DAMPING_TOLERANCE * scales[i]! * omega) negative.push(`${names[Math.floor(i / 6)]} ${DOF_NAMES[i % 6]} B${i + 1}${i + 1} = ${value.toPrecision(3)}`);
  }
  if (negative.length > 0) {
    onWarning({ code: 'bem.negative-damping', message: `solveBem: negative diagonal radiation damping at period ${period} s: ${negative.join(', ')} (kg/s, kg·m²/s). Damping cannot be negative; the mesh is too coarse for this period (see bem.coarse-mesh) or the geometry is unusual: refine the panels or drop the period.` });
  }
}
