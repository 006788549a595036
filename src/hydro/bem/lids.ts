/**
 * The interior lids of a `solveBem` run (irregular-frequency removal, docs/BEM.md "Where the lid goes"): each
 * body's own `lid`, else its mesh's, else a {@link waterplaneLid} of the mesh. A lid panel must lie inside the body,
 * above its keel: the default lid and lid panels given on z = 0 are lowered by
 * min({@link LID_DEPTH_FRACTION} × panel size, {@link LID_DRAFT_FRACTION} × draft), so a shallow body keeps its lid
 * between the free surface and the keel. When more than 1 % of a lid's area lies outside the body (a wrong lid, one
 * below a body too shallow for it, the default lid over a moonpool) its outside panels are removed with a
 * `bem.lid-dropped` warning (all of them: the body is solved without a lid).
 * @internal
 */
import { VesselHydroError } from '../../errors.js';
import type { WarningHandler } from '../../warnings.js';
import { waterplaneLid } from '../mesh/lid.js';
import { createPanelMesh, type PanelMesh } from '../mesh/panelMesh.js';
import { windingNumber } from '../mesh/validate.js';
import { panelSet } from './rankine.js';

/** A lid panel on z = 0 is lowered by this fraction of its size (its source would otherwise sit on its own image)… */
export const LID_DEPTH_FRACTION = 0.01;
/** …but by at most this fraction of the body's draft (the depth of its keel below z = 0). */
export const LID_DRAFT_FRACTION = 0.1;
/** A lid is dropped when more than this fraction of its area lies outside the body. */
const LID_OUTSIDE_AREA = 0.01;

/** What the lids of a run need of a body (a subset of `BemBody`). */
export interface LidBody {
  readonly mesh: PanelMesh;
  readonly lid?: PanelMesh;
  readonly name?: string;
}

/** The lid of one body, with the largest lowering [m] its panels on z = 0 may get. */
export interface BodyLid {
  /** The lid panels (earth frame [m]). */
  readonly mesh: PanelMesh;
  /** {@link LID_DRAFT_FRACTION} × the body's draft [m]. */
  readonly maxLowering: number;
}

/** The draft of a body [m]: the depth of its lowest vertex below z = 0. */
function draftOf(mesh: PanelMesh): number {
  let lowest = 0;
  for (let k = 2; k < mesh.vertices.length; k += 3) lowest = Math.min(lowest, mesh.vertices[k]!);
  return -lowest;
}

/**
 * The default lid of a body: {@link waterplaneLid} with cells of the hull's mean panel size, lowered by
 * min(1 % of that size, 10 % of the draft); none for a body that does not pierce the free surface.
 */
function defaultLid(mesh: PanelMesh, draft: number): PanelMesh | null {
  let area = 0;
  for (let p = 0; p < mesh.panelCount; p++) area += mesh.areas[p]!;
  const size = Math.sqrt(area / Math.max(1, mesh.panelCount));
  try {
    return waterplaneLid(mesh, { panelSize: size, z: -Math.min(LID_DEPTH_FRACTION * size, LID_DRAFT_FRACTION * draft) });
  } catch (error) {
    if (error instanceof VesselHydroError && error.code === 'mesh.no-waterline') return null;
    throw error;
  }
}

/**
 * The height [m] a lid panel of centroid height `z` [m] and radius `radius` [m] gets in the solve: lowered by
 * min(1 % of its radius, `maxLowering`) when it lies on z = 0, else unchanged.
 */
export function loweredLidHeight(z: number, radius: number, maxLowering: number): number {
  return z > -1e-3 * radius ? -Math.min(LID_DEPTH_FRACTION * radius, maxLowering) : z;
}

/** Which panels of `lid` (lowered as in the solve) have their centres outside the body `mesh`, and their share of the lid's area. */
function panelsOutside(lid: PanelMesh, mesh: PanelMesh, maxLowering: number): { outside: Uint8Array; fraction: number } {
  const set = panelSet([lid]);
  const outside = new Uint8Array(set.count);
  let area = 0;
  let total = 0;
  for (let p = 0; p < set.count; p++) {
    const z = loweredLidHeight(set.centroids[3 * p + 2]!, set.radii[p]!, maxLowering);
    total += set.areas[p]!;
    if (!(z < 0) || windingNumber(mesh, set.centroids[3 * p]!, set.centroids[3 * p + 1]!, z) < 0.5) {
      outside[p] = 1;
      area += set.areas[p]!;
    }
  }
  return { outside, fraction: total > 0 ? area / total : 0 };
}

/**
 * The lid of each body that has one (see the module notes), in body order. When more than 1 % of a lid's area lies
 * outside its body (below the keel, over a moonpool, beyond the waterline) those panels are removed, and `onWarning`
 * hears of it (`bem.lid-dropped`; a lid with no panel left is dropped).
 */
export function bodyLids(bodies: readonly LidBody[], onWarning?: WarningHandler): BodyLid[] {
  const lids: BodyLid[] = [];
  bodies.forEach((body, ib) => {
    const draft = draftOf(body.mesh);
    const lid = body.lid ?? body.mesh.lid ?? defaultLid(body.mesh, draft);
    if (!lid || lid.panelCount === 0) return;
    const maxLowering = LID_DRAFT_FRACTION * draft;
    const { outside, fraction } = panelsOutside(lid, body.mesh, maxLowering);
    if (fraction <= LID_OUTSIDE_AREA) {
      lids.push({ mesh: lid, maxLowering });
      return;
    }
    const kept: number[] = [];
    for (let p = 0; p < lid.panelCount; p++) if (!outside[p]) kept.push(...lid.panels.subarray(4 * p, 4 * p + 4));
    const name = body.name ?? `body ${ib + 1}`;
    const removed = lid.panelCount - kept.length / 4;
    const what = kept.length === 0 ? 'solved without a lid' : `solved with the other ${kept.length / 4}`;
    onWarning?.({ code: 'bem.lid-dropped', message: `solveBem: ${name}: ${removed} of the ${lid.panelCount} panels of its interior lid (irregular-frequency removal), ${(100 * fraction).toPrecision(3)} % of its area, lie outside the body (below the keel at ${(-draft).toPrecision(4)} m, over a moonpool, or beyond the waterline); ${what}. Give a lid inside the waterline, just below z = 0 and above the keel, or set irregularFrequencyRemoval: false.` });
    if (kept.length > 0) lids.push({ mesh: createPanelMesh(lid.vertices, Uint32Array.from(kept), lid.name), maxLowering });
  });
  return lids;
}
