/**
 * A panel mesh of the wetted hull of a Vessel.js ship specification, from its table of offsets.
 *
 * Surface: the one `Hull` models and integrates for the library's hydrostatics (src/ship/Hull.ts): half-breadths
 * linear in height along each station column (nulls resolved as `Hull` does) and linear between stations, with
 * steps where the table repeats a waterline (a horizontal face between the two rows) or a station (a transverse
 * face between the two columns). The mesh has the port and starboard sides y = ±b(x, z) with their step faces, the
 * flat bottom at the lowest waterline of the table, and the end sections where the hull is cut off square (a
 * transom), cut exactly at the waterline. The side points lie on a grid (hullGrid.ts): columns at every station and
 * between them at most `panelSize` apart, rows at every waterline below the draft and between them at most
 * `panelSize` apart, steps divided likewise. Upright, every panel of the sides spans a piece of the hull's bilinear
 * surface between its corners exactly, so the mesh's hydrostatics (meshHydrostatics integrates that surface) equal
 * the table's; with trim the rows above the highest waterline wholly below the inclined waterline follow it. Where
 * the hull has no breadth (b = 0 on a whole panel) no panel is made, so the two sides never double up. At a step
 * the bottom and end sections meet the step faces vertex to vertex (extra triangles fill the margin), so the mesh
 * is closed.
 *
 * Size: the panel count is estimated before anything is built, and more than `maxPanels` (default
 * {@link MESH_FROM_HULL_MAX_PANELS}) is refused; the mesh built is checked with validatePanelMesh.
 *
 * Frame (CONVENTIONS.md, Frames): the body frame at the reference point — x forward from `originX` (default
 * midships, `midshipBodyOrigin`), y to port, z up from the waterline — rotated by the trim (pitch, positive bow
 * down) so that the calm free surface is z = 0: the earth-frame mesh of the floating ship at rest, its origin on the
 * free surface above the reference point.
 */
import { VesselHydroError } from '../../errors.js';
import type { Hull } from '../../ship/Hull.js';
import type { Ship } from '../../ship/Ship.js';
import type { WarningHandler } from '../../warnings.js';
import { sampleSides, waterlineAt, type Condition, type SideGrid } from './hullGrid.js';
import { meshFromCorners, type PanelMesh } from './panelMesh.js';
import { validatePanelMesh } from './validate.js';

/** Default largest panel count {@link meshFromHull} builds (hull and lid together, estimated before building) [panels]. */
export const MESH_FROM_HULL_MAX_PANELS = 200_000;

/** Options of {@link meshFromHull}. */
export interface MeshFromHullOptions {
  /** Draft at the reference point [m above the baseline]; default, for a `Ship`, the draft of its design floating condition. */
  draft?: number;
  /** Trim [rad], positive bow down (= body-frame pitch); the waterline rises forward by tan(trim) per metre; default 0. */
  trim?: number;
  /** Target panel size [m]: no panel edge longer than this along the length, the height and the bottom's breadth. */
  panelSize: number;
  /** Longitudinal position of the body origin [m from the aft end]; default midships, LOA/2. */
  originX?: number;
  /** Mesh name; default `hull`. */
  name?: string;
  /**
   * Also panel the interior waterplane as `mesh.lid` (z = 0, normals up, the same columns and breadth divisions
   * as the bottom, its edge on the hull's waterline vertices) for irregular-frequency removal; default false.
   */
  lid?: boolean;
  /**
   * Largest number of panels to build [panels], default {@link MESH_FROM_HULL_MAX_PANELS}: the count is estimated
   * from the panel size before anything is built, and a larger one is refused (`mesh.too-many-panels`).
   */
  maxPanels?: number;
  /** Receives the warnings of the mesh's validation (`mesh.open-edges`); default none. */
  onWarning?: WarningHandler;
}

function invalid(field: string, message: string): VesselHydroError {
  return new VesselHydroError('mesh.invalid-option', `meshFromHull: ${message}`, { field });
}

/**
 * Panels the wetted surface of a hull (or of a `Ship`'s hull) floating at `draft` and `trim` (see the module notes):
 * closed at the bottom and the square ends, open at the waterline, normals out of the hull, symmetric about y = 0,
 * with the interior waterplane as `lid` when asked (left out when the waterplane has no area), in the earth frame of
 * the floating ship (x forward from the reference point, z = 0 the free surface) [m].
 * @throws VesselHydroError `mesh.invalid-option` for a panel size that is not positive, a draft at (within 1e-6 LOA) or below the keel
 *   or above the table of offsets, a trim that brings the waterline below the keel within the hull's length, or a
 *   `maxPanels` that is not a positive number, an `originX` farther than 1e6 LOA from the hull; `mesh.too-many-panels` when the mesh would have more than
 *   `maxPanels` panels; a `MeshError` (`mesh.empty`, `mesh.dry`, `mesh.zero-area`, `mesh.duplicate-panel`,
 *   `mesh.not-finite` …) when the table gives no valid mesh at this draft
 */
export function meshFromHull(source: Ship | Hull, options: MeshFromHullOptions): PanelMesh {
  const condition = checkedCondition(source, options);
  const originX = options.originX ?? 0.5 * condition.hull.loa;
  if (!(Math.abs(originX - 0.5 * condition.hull.loa) <= 1e6 * condition.hull.loa)) throw invalid('originX', `originX must be a finite number of metres from the aft end within 1e6 LOA of the hull (the mesh loses its precision farther away), got ${originX}.`);
  checkWaterlineAlongHull(condition, originX);
  const grid = sampleSides(condition, originX, options.lid === true);
  const { hull, draft } = condition;
  if (!(draft - hull.bottomZ > 1e-6 * hull.loa)) throw invalid('draft', `draft ${draft} m is within 1e-6 LOA of the lowest waterline of the offsets table (${hull.bottomZ} m): the wetted surface is too thin to mesh.`);
  const corners: number[] = [];
  addSidePanels(grid, corners);
  addBottomPanels(grid, corners);
  addEndPanels(grid, corners);
  const name = options.name ?? 'hull';
  const mesh = meshFromCorners(corners, { name, dropDegenerate: true }).mesh;
  validatePanelMesh(mesh, options.onWarning !== undefined ? { onWarning: options.onWarning } : {});
  if (options.lid !== true) return mesh;
  corners.length = 0;
  addLidPanels(grid, corners);
  const lid = meshFromCorners(corners, { name: `${name} (lid)`, dropDegenerate: true }).mesh;
  return lid.panelCount > 0 ? { ...mesh, lid } : mesh;
}

/** The hull, draft, trim and panel size of the options, checked (draft within the table of offsets). */
function checkedCondition(source: Ship | Hull, options: MeshFromHullOptions): Condition {
  const hull: Hull = 'structure' in source ? source.structure.hull : source;
  const draft = options.draft ?? ('structure' in source ? source.floatingCondition().draft : Number.NaN);
  const trim = options.trim ?? 0;
  const size = options.panelSize;
  if (!(size > 0) || !Number.isFinite(size)) throw invalid('panelSize', `panelSize must be a positive number of metres, got ${size}.`);
  if (!Number.isFinite(draft)) throw invalid('draft', `draft must be a finite number of metres above the baseline (required for a Hull), got ${options.draft}.`);
  if (!(Math.abs(trim) < Math.PI / 4)) throw invalid('trim', `trim must be an angle in rad smaller than π/4 in magnitude, got ${trim}.`);
  const zBottom = hull.waterlineZ[0]!;
  const zTop = hull.waterlineZ[hull.waterlineCount - 1]!;
  if (!(draft > zBottom)) throw invalid('draft', `draft ${draft} m is at or below the lowest waterline of the offsets table (${zBottom} m): nothing is wetted.`);
  if (draft > zTop * (1 + 1e-12)) throw invalid('draft', `draft ${draft} m is above the highest waterline of the offsets table (${zTop} m): the hull is unknown there.`);
  const maxPanels = options.maxPanels ?? MESH_FROM_HULL_MAX_PANELS;
  if (!(maxPanels > 0)) throw invalid('maxPanels', `maxPanels must be a positive number of panels, got ${maxPanels}.`);
  return { hull, draft, trim, size, maxPanels };
}

/** Throws unless the trimmed waterline stays within the table of offsets at both ends of the hull. */
function checkWaterlineAlongHull({ hull, draft, trim }: Condition, originX: number): void {
  const xs = hull.stationX;
  const zBottom = hull.waterlineZ[0]!;
  const zTop = hull.waterlineZ[hull.waterlineCount - 1]!;
  const tan = Math.tan(trim);
  for (const x of [xs[0]!, xs[hull.stationCount - 1]!]) {
    const z = waterlineAt(draft, originX, tan, x);
    if (!(z > zBottom)) throw invalid('trim', `at trim ${trim} rad the waterline is ${z.toFixed(3)} m above the baseline at x = ${x} m, at or below the keel (${zBottom} m); the mesher needs the whole length wetted.`);
    if (z > zTop * (1 + 1e-12)) throw invalid('trim', `at trim ${trim} rad the waterline is ${z.toFixed(3)} m above the baseline at x = ${x} m, above the highest waterline of the offsets table (${zTop} m).`);
  }
}

/** Appends one corner given in the spec frame to `out`, in the mesh frame; `onWaterline` pins z to 0 exactly. */
function addCorner(g: SideGrid, x: number, y: number, z: number, onWaterline: boolean, out: number[]): void {
  const xb = x - g.originX;
  const zb = z - g.draft;
  out.push(xb * g.cos + zb * g.sin, y, onWaterline ? 0 : -xb * g.sin + zb * g.cos);
}

/** Appends side point `ref` (= c·nk + k: column c, level k) on the port (sign 1) or starboard (sign −1) side. */
function addSidePoint(g: SideGrid, ref: number, sign: number, out: number[]): void {
  addCorner(g, g.columns[Math.floor(ref / g.nk)]!.x, sign * g.breadths[ref]!, g.heights[ref]!, ref % g.nk === g.nk - 1, out);
}

/** Appends point m of the nm breadth-wise divisions of [−e, e] [m] at the column and height of side point `ref`. */
function addAcrossPoint(g: SideGrid, ref: number, e: number, m: number, out: number[]): void {
  addCorner(g, g.columns[Math.floor(ref / g.nk)]!.x, -e + (2 * e * m) / g.nm, g.heights[ref]!, ref % g.nk === g.nk - 1, out);
}

/** Appends the side points `refs` (3 or 4; a triangle repeats its last) on side `sign`, in this order (port) or reversed (starboard). */
function addSidePanel(g: SideGrid, refs: readonly number[], sign: number, out: number[]): void {
  const n = refs.length;
  for (let k = 0; k < 4; k++) addSidePoint(g, refs[sign > 0 ? Math.min(k, n - 1) : (n - Math.min(k, n - 1)) % n]!, sign, out);
}

/**
 * Port and starboard side panels, skipping those with no breadth; a step panel (two corners at one x, or all four
 * at one height) is split into two triangles where the step changes sign, so that it does not fold.
 */
function addSidePanels(g: SideGrid, out: number[]): void {
  const { nk, breadths: b, heights: h, columns } = g;
  for (let c = 0; c < columns.length - 1; c++) {
    const sameX = columns[c]!.x === columns[c + 1]!.x;
    for (let k = 0; k < nk - 1; k++) {
      const p00 = c * nk + k, p01 = p00 + 1, p10 = p00 + nk, p11 = p10 + 1;
      if (b[p00]! + b[p01]! + b[p10]! + b[p11]! === 0) continue; // no breadth: no panel
      const sameZ = h[p00] === h[p01] && h[p10] === h[p11];
      if (sameX && sameZ) continue; // a line
      const d0 = sameX ? b[p10]! - b[p00]! : b[p01]! - b[p00]!;
      const d1 = sameX ? b[p11]! - b[p01]! : b[p11]! - b[p10]!;
      if ((sameX || sameZ) && d0 * d1 < 0) {
        addFoldedStep(g, [p00, p01, p11, p10], sameX, d0 / (d0 - d1), out);
        continue;
      }
      // Port (y = +b): counter-clockwise seen from port; starboard (y = −b): the mirror image, order reversed.
      addSidePanel(g, [p00, p01, p11, p10], 1, out);
      addSidePanel(g, [p00, p01, p11, p10], -1, out);
    }
  }
}

/**
 * A step panel (corners p00, p01, p11, p10) whose step changes sign at fraction s — along the levels when `sameX`,
 * along the columns otherwise — as two triangles meeting at the crossing point, on both sides.
 */
function addFoldedStep(g: SideGrid, [p00, p01, p11, p10]: readonly number[], sameX: boolean, s: number, out: number[]): void {
  const { breadths: b, heights: h, columns, nk } = g;
  const x0 = columns[Math.floor(p00 / nk)]!.x;
  const x1 = columns[Math.floor(p10 / nk)]!.x;
  const [from, to] = sameX ? [p00, p01] : [p00, p10];
  const x = sameX ? x0 : x0 + s * (x1 - x0);
  const y = b[from]! + s * (b[to]! - b[from]!);
  const z = h[from]! + s * (h[to]! - h[from]!);
  for (const sign of [1, -1]) {
    const triangles = sameX ? [[p00, -1, p10], [-1, p01, p11]] : [[p00, p01, -1], [-1, p11, p10]];
    for (const tri of triangles) {
      const order = sign > 0 ? [0, 1, 2, 2] : [0, 2, 1, 1];
      for (const k of order) {
        const ref = tri[k]!;
        if (ref < 0) addCorner(g, x, sign * y, z, false, out);
        else addSidePoint(g, ref, sign, out);
      }
    }
  }
}

/**
 * One strip of a flat face (the bottom between two columns, an end section between two levels): the side points
 * `low` and `high` (runs of side points at one x and height, breadth ascending from the one the central panels
 * span, e) as nm panels across [−e_low, e_low] → [−e_high, e_high], then on each side the margin between e and the
 * widest point as triangles fanning over the runs, so that every edge meets a step panel's edge. Pattern: (low,
 * lower y), (low, higher y), (high, higher y), (high, lower y), or the reverse when `reverse`.
 */
function addFlatStrip(g: SideGrid, low: readonly number[], high: readonly number[], reverse: boolean, out: number[]): void {
  const eLow = g.breadths[low[0]!]!;
  const eHigh = g.breadths[high[0]!]!;
  const start = out.length;
  if (eLow + eHigh > 0) {
    for (let m = 0; m < g.nm; m++) {
      addAcrossPoint(g, low[0]!, eLow, m, out);
      addAcrossPoint(g, low[0]!, eLow, m + 1, out);
      addAcrossPoint(g, high[0]!, eHigh, m + 1, out);
      addAcrossPoint(g, high[0]!, eHigh, m, out);
    }
  }
  const lastLow = low[low.length - 1]!;
  for (const sign of [1, -1]) {
    const triangle = (a: number, b: number, c: number): void => {
      const refs = sign > 0 ? [a, b, c, c] : [a, c, b, b];
      for (const ref of refs) addSidePoint(g, ref, sign, out);
    };
    for (let q = 0; q + 1 < low.length; q++) triangle(low[q]!, low[q + 1]!, high[0]!);
    for (let r = 0; r + 1 < high.length; r++) triangle(lastLow, high[r + 1]!, high[r]!);
  }
  if (reverse) reverseCorners(start, out);
}

/** Reverses the corner order of every panel in `out` from index `start` on (12 numbers per panel); returns `out`. */
function reverseCorners(start: number, out: number[]): number[] {
  for (let p = start; p < out.length; p += 12) {
    for (let i = 0; i < 3; i++) {
      const t = out[p + 3 + i]!;
      out[p + 3 + i] = out[p + 9 + i]!;
      out[p + 9 + i] = t;
    }
  }
  return out;
}

/**
 * The run of side points at one place ending at `ref` and going back by `stride` while the position is the same
 * (`same(a, b)`), as the list for {@link addFlatStrip}: breadth ascending to `ref` when the run widens towards it,
 * else `ref` alone (the narrow end takes the central panels).
 */
function run(g: SideGrid, ref: number, stride: number, count: number, same: (a: number, b: number) => boolean): number[] {
  let end = ref;
  for (let n = 1; n < count && same(end - stride, ref); n++) end -= stride;
  if (end === ref || !(g.breadths[ref]! > g.breadths[end]!)) return [ref];
  const list: number[] = [];
  for (let r = end; r !== ref + stride; r += stride) list.push(r);
  return list;
}

/** The flat bottom at the lowest waterline, seen from below, strip by strip between columns at different x. */
function addBottomPanels(g: SideGrid, out: number[]): void {
  const { nk, columns, breadths } = g;
  const nc = columns.length;
  const sameX = (a: number, b: number): boolean => columns[a / nk]!.x === columns[b / nk]!.x;
  for (let c = 0; c < nc - 1; c++) {
    if (columns[c]!.x === columns[c + 1]!.x) continue; // a step: no bottom between
    if (breadths[c * nk]! + breadths[(c + 1) * nk]! === 0) continue;
    addFlatStrip(g, run(g, c * nk, nk, c + 1, sameX), run(g, (c + 1) * nk, -nk, nc - c - 1, sameX), false, out);
  }
}

/** Square ends (transom aft, a cut-off bow forward), seen from aft and from forward, row by row between levels at different heights. */
function addEndPanels(g: SideGrid, out: number[]): void {
  const { nk, breadths, heights } = g;
  const sameZ = (a: number, b: number): boolean => heights[a] === heights[b];
  for (const [c, aft] of [[0, true], [g.columns.length - 1, false]] as const) {
    for (let k = 0; k < nk - 1; k++) {
      const ref = c * nk + k;
      if (heights[ref] === heights[ref + 1]) continue; // a step: no end section between
      if (breadths[ref]! + breadths[ref + 1]! === 0) continue;
      addFlatStrip(g, run(g, ref, 1, k + 1, sameZ), run(g, ref + 1, -1, nk - k - 1, sameZ), aft, out);
    }
  }
}

/** The lid: the waterplane inside the waterline, seen from above. */
function addLidPanels(g: SideGrid, out: number[]): void {
  const { nk, columns, breadths } = g;
  const top = nk - 1;
  for (let c = 0; c < columns.length - 1; c++) {
    if (columns[c]!.x === columns[c + 1]!.x) continue;
    if (breadths[c * nk + top]! + breadths[(c + 1) * nk + top]! === 0) continue;
    addFlatStrip(g, [c * nk + top], [(c + 1) * nk + top], true, out);
  }
}
