/**
 * The panels of a `solveBem` run: the bodies' hulls followed by their interior lids (irregular-frequency
 * removal), lid normals turned down, and the generalized normals of the 6N rigid-body modes on the hull panels.
 * @internal
 */
import type { PanelMesh } from '../mesh/panelMesh.js';
import type { WarningHandler } from '../../warnings.js';
import { bodyLids, loweredLidHeight } from './lids.js';
import { panelSet, type PanelSet } from './rankine.js';
import { mirrorPairs } from './symmetry.js';

/** What the panels of a run need of a body (a subset of `BemBody`). */
export interface BemPanelsBody {
  readonly mesh: PanelMesh;
  readonly rotationCenter: readonly number[];
  readonly lid?: PanelMesh;
  readonly name?: string;
}

/** The panels of a run: hulls first (body by body), then the lids. */
export interface BemPanels {
  readonly set: PanelSet;
  /** Number of hull panels (the first ones of `set`). */
  readonly hullCount: number;
  /** Body of each hull panel. */
  readonly bodyOf: Int32Array;
}

/**
 * The panel set of `bodies`, with their lids when `irregularFrequencyRemoval` (lids.ts: lid normals down, lids on
 * z = 0 lowered, lids outside their body dropped with a warning to `onWarning`).
 */
export function bemPanels(bodies: readonly BemPanelsBody[], irregularFrequencyRemoval: boolean, onWarning?: WarningHandler): BemPanels {
  const hulls = bodies.map((b) => b.mesh);
  const lids = irregularFrequencyRemoval ? bodyLids(bodies, onWarning) : [];
  const set = panelSet([...hulls, ...lids.map((l) => l.mesh)]);
  let hullCount = 0;
  for (const h of hulls) hullCount += h.panelCount;
  const maxLowering = new Float64Array(set.count - hullCount);
  let q = 0;
  for (const lid of lids) maxLowering.fill(lid.maxLowering, q, (q += lid.mesh.panelCount));
  orientLidDown(set, hullCount, maxLowering);
  const bodyOf = new Int32Array(hullCount);
  let p = 0;
  bodies.forEach((b, ib) => {
    for (let q = 0; q < b.mesh.panelCount; q++) bodyOf[p++] = ib;
  });
  return { set, hullCount, bodyOf };
}

/**
 * Generalized normals of the 6N rigid modes (surge … yaw of each body about its rotation centre) on the hull
 * panels, zero on other bodies and the lids: row j of the returned 6N × n row-major array is n_j on every panel.
 */
export function rigidModes(panels: BemPanels, bodies: readonly BemPanelsBody[]): Float64Array {
  const { set, hullCount, bodyOf } = panels;
  const n = set.count;
  const modes = new Float64Array(6 * bodies.length * n);
  for (let p = 0; p < hullCount; p++) {
    const b = bodyOf[p]!;
    const c = bodies[b]!.rotationCenter;
    const nx = set.normals[3 * p]!, ny = set.normals[3 * p + 1]!, nz = set.normals[3 * p + 2]!;
    const rx = set.centroids[3 * p]! - c[0]!, ry = set.centroids[3 * p + 1]! - c[1]!, rz = set.centroids[3 * p + 2]! - c[2]!;
    const row = 6 * b;
    modes[(row + 0) * n + p] = nx;
    modes[(row + 1) * n + p] = ny;
    modes[(row + 2) * n + p] = nz;
    modes[(row + 3) * n + p] = ry * nz - rz * ny;
    modes[(row + 4) * n + p] = rz * nx - rx * nz;
    modes[(row + 5) * n + p] = rx * ny - ry * nx;
  }
  return modes;
}

/**
 * Whether `solveBem` would use the y = 0 mirror symmetry for these bodies (every hull and lid panel has a mirror image).
 * @internal
 */
export function usesMirrorSymmetry(bodies: readonly BemPanelsBody[], irregularFrequencyRemoval = true): boolean {
  return mirrorPairs(bemPanels(bodies, irregularFrequencyRemoval).set) !== null;
}

/**
 * Lid normals point down, into the body's interior (the side where the extended boundary condition ∂φ/∂n = 0 is
 * imposed, as Capytaine's lid_mesh); corners are reversed with the normal so they stay counter-clockwise about it.
 * A lid panel on z = 0 is lowered by 1 % of its radius (its source would otherwise sit on its own image), at most
 * by `maxLowering` (per lid panel, lids.ts: a tenth of the body's draft).
 */
function orientLidDown(set: PanelSet, hullCount: number, maxLowering: Float64Array): void {
  for (let p = hullCount; p < set.count; p++) {
    const z = loweredLidHeight(set.centroids[3 * p + 2]!, set.radii[p]!, maxLowering[p - hullCount]!);
    if (z !== set.centroids[3 * p + 2]!) {
      const shift = z - set.centroids[3 * p + 2]!;
      set.centroids[3 * p + 2] = set.centroids[3 * p + 2]! + shift;
      for (let v = 0; v < 4; v++) set.corners[12 * p + 3 * v + 2] = set.corners[12 * p + 3 * v + 2]! + shift;
    }
    if (set.normals[3 * p + 2]! <= 0) continue;
    for (let i = 0; i < 3; i++) set.normals[3 * p + i] = -set.normals[3 * p + i]!;
    const sides = set.sides[p]!;
    const c = set.corners;
    for (let a = 0, b = sides - 1; a < b; a++, b--) {
      for (let i = 0; i < 3; i++) {
        const t = c[12 * p + 3 * a + i]!;
        c[12 * p + 3 * a + i] = c[12 * p + 3 * b + i]!;
        c[12 * p + 3 * b + i] = t;
      }
    }
  }
}

