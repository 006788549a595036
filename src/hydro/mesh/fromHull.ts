/**
 * A panel mesh of the wetted hull of a Vessel.js ship specification, from its table of offsets.
 *
 * Surface: the one `Hull` models and integrates for the library's hydrostatics (src/ship/Hull.ts): half-breadths
 * linear in height along each station column (nulls resolved as `Hull` does) and linear between stations. The mesh
 * has the port and starboard sides y = ±b(x, z), the flat bottom at the lowest waterline of the table, and the end
 * sections where the hull is cut off square (a transom), cut exactly at the waterline. Columns of panels run at every
 * station of the table and between them at most `panelSize` apart; rows at every waterline of the table below the
 * draft and between them at most `panelSize` apart (with trim the rows follow the inclined waterline). Where the
 * hull has no breadth (b = 0 on a whole panel) no panel is made, so the two sides never double up.
 *
 * Frame (CONVENTIONS.md, Frames): the body frame at the reference point — x forward from `originX` (default
 * midships, `midshipBodyOrigin`), y to port, z up from the waterline — rotated by the trim (pitch, positive bow
 * down) so that the calm free surface is z = 0: the earth-frame mesh of the floating ship at rest, its origin on the
 * free surface above the reference point.
 */
import { VesselHydroError } from '../../errors.js';
import { bracketIndex } from '../../math/interpolate.js';
import type { Hull } from '../../ship/Hull.js';
import type { Ship } from '../../ship/Ship.js';
import { meshFromCorners, type PanelMesh } from './panelMesh.js';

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
}

/** What a column of panels is: `x` [m] and the blend t of station columns j and j + 1. */
interface Column {
  x: number;
  j: number;
  t: number;
}

/** The hull surface sampled at the mesh's columns and levels, and how a spec-frame point becomes a mesh corner. */
interface SideGrid {
  columns: Column[];
  /** Number of levels (rows of points) per column. */
  nk: number;
  /** Height [m above the baseline] of the side point of column c at level k, at `c * nk + k`. */
  heights: Float64Array;
  /** Half-breadth [m] of the side point of column c at level k, at `c * nk + k`. */
  breadths: Float64Array;
  /** Breadth-wise divisions of the bottom, the end sections and the lid. */
  nm: number;
  /** Height of the flat bottom [m above the baseline]. */
  zBottom: number;
  originX: number;
  draft: number;
  cos: number;
  sin: number;
}

/** The floating condition the mesh is made for. */
interface Condition {
  hull: Hull;
  draft: number;
  trim: number;
  size: number;
}

function invalid(field: string, message: string): VesselHydroError {
  return new VesselHydroError('mesh.invalid-option', `meshFromHull: ${message}`, { field });
}

/**
 * Panels the wetted surface of a hull (or of a `Ship`'s hull) floating at `draft` and `trim` (see the module notes):
 * closed at the bottom and the square ends, open at the waterline, normals out of the hull, symmetric about y = 0,
 * with the interior waterplane as `lid` when asked, in the earth frame of the floating ship (x forward from the reference point, z = 0 the free surface) [m].
 * @throws VesselHydroError `mesh.invalid-option` for a panel size that is not positive, a draft at or below the keel
 *   or above the table of offsets, or a trim that brings the waterline below the keel within the hull's length
 */
export function meshFromHull(source: Ship | Hull, options: MeshFromHullOptions): PanelMesh {
  const condition = checkedCondition(source, options);
  const originX = options.originX ?? 0.5 * condition.hull.loa;
  checkWaterlineAlongHull(condition, originX);
  const grid = sampleSides(condition, originX);
  const corners: number[] = [];
  addSidePanels(grid, corners);
  addBottomPanels(grid, corners);
  addEndPanels(grid, corners);
  const mesh = meshFromCorners(corners, { name: options.name ?? 'hull', dropDegenerate: true }).mesh;
  if (options.lid !== true) return mesh;
  corners.length = 0;
  addLidPanels(grid, corners);
  return { ...mesh, lid: meshFromCorners(corners, { name: `${options.name ?? 'hull'} (lid)`, dropDegenerate: true }).mesh };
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
  return { hull, draft, trim, size };
}

/** Height of the (trimmed) waterline [m above the baseline] at x [m from the aft end]. */
function waterlineAt(draft: number, originX: number, tan: number, x: number): number {
  return draft + (x - originX) * tan;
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

/** Columns: every station, and between stations at most `size` apart (a repeated station gives two columns). */
function meshColumns(xs: Float64Array, size: number): Column[] {
  const nSt = xs.length;
  const columns: Column[] = [];
  for (let j = 0; j < nSt - 1; j++) {
    const dx = xs[j + 1]! - xs[j]!;
    const n = dx > 0 ? Math.max(1, Math.ceil(dx / size - 1e-9)) : 1;
    for (let k = 0; k < n; k++) columns.push({ x: xs[j]! + (dx * k) / n, j, t: k / n });
  }
  columns.push({ x: xs[nSt - 1]!, j: nSt - 2, t: 1 });
  return columns;
}

/** Rows: fractions s of the height from the bottom to the waterline, at every table waterline below the draft. */
function meshFractions(zs: Float64Array, draft: number, size: number): number[] {
  const zBottom = zs[0]!;
  const levels: number[] = [zBottom];
  for (let i = 1; i < zs.length; i++) {
    const top = Math.min(zs[i]!, draft);
    const bottom = levels[levels.length - 1]!;
    if (top > bottom) {
      const n = Math.max(1, Math.ceil((top - bottom) / size - 1e-9));
      for (let k = 1; k <= n; k++) levels.push(bottom + ((top - bottom) * k) / n);
    }
    if (zs[i]! >= draft) break;
  }
  const fractions = levels.map((z) => (z - zBottom) / (draft - zBottom));
  fractions[fractions.length - 1] = 1;
  return fractions;
}

/** Half-breadth [m] of station column j of the hull at height z (linear between waterlines; the end rows beyond the table). */
function stationBreadth(hull: Hull, j: number, z: number): number {
  const zs = hull.waterlineZ;
  const hb = hull.halfBreadth;
  const nSt = hull.stationCount;
  const nWl = hull.waterlineCount;
  if (z <= zs[0]!) return hb[j]!;
  if (z >= zs[nWl - 1]!) return hb[(nWl - 1) * nSt + j]!;
  const lo = bracketIndex(zs, z);
  const mu = (z - zs[lo]!) / (zs[lo + 1]! - zs[lo]!);
  return (1 - mu) * hb[lo * nSt + j]! + mu * hb[(lo + 1) * nSt + j]!;
}

/** The side points (height, half-breadth) at every column and level, and the breadth-wise division count. */
function sampleSides({ hull, draft, trim, size }: Condition, originX: number): SideGrid {
  const zBottom = hull.waterlineZ[0]!;
  const columns = meshColumns(hull.stationX, size);
  const fractions = meshFractions(hull.waterlineZ, draft, size);
  const tan = Math.tan(trim);
  // Breadths below 1e-9 of the beam are rounding residue of the interpolation: no hull there.
  const floor = 1e-9 * hull.boa;
  const nc = columns.length;
  const nk = fractions.length;
  const heights = new Float64Array(nc * nk);
  const breadths = new Float64Array(nc * nk);
  for (let c = 0; c < nc; c++) {
    const col = columns[c]!;
    const zw = waterlineAt(draft, originX, tan, col.x);
    for (let k = 0; k < nk; k++) {
      const z = zBottom + fractions[k]! * (zw - zBottom);
      heights[c * nk + k] = z;
      const b = (1 - col.t) * stationBreadth(hull, col.j, z) + (col.t > 0 ? col.t * stationBreadth(hull, col.j + 1, z) : 0);
      breadths[c * nk + k] = b > floor ? b : 0;
    }
  }
  // Breadth-wise divisions of the bottom and the end sections (one count for all, so their edges match).
  let widest = 0;
  for (let c = 0; c < nc; c++) widest = Math.max(widest, breadths[c * nk]!);
  for (const c of [0, nc - 1]) for (let k = 0; k < nk; k++) widest = Math.max(widest, breadths[c * nk + k]!);
  const nm = Math.max(1, Math.ceil((2 * widest) / size - 1e-9));
  return { columns, nk, heights, breadths, nm, zBottom, originX, draft, cos: Math.cos(trim), sin: Math.sin(trim) };
}

/** Appends one corner given in the spec frame to `out`, in the mesh frame; `onWaterline` pins z to 0 exactly. */
function addCorner(g: SideGrid, x: number, y: number, z: number, onWaterline: boolean, out: number[]): void {
  const xb = x - g.originX;
  const zb = z - g.draft;
  out.push(xb * g.cos + zb * g.sin, y, onWaterline ? 0 : -xb * g.sin + zb * g.cos);
}

/** Appends the side point of column c at level k, on the port (sign 1) or starboard (sign −1) side. */
function addSidePoint(g: SideGrid, c: number, k: number, sign: number, out: number[]): void {
  const i = c * g.nk + k;
  addCorner(g, g.columns[c]!.x, sign * g.breadths[i]!, g.heights[i]!, k === g.nk - 1, out);
}

/** Appends point m of the nm breadth-wise divisions across column c at level k. */
function addAcrossPoint(g: SideGrid, c: number, k: number, m: number, out: number[]): void {
  const i = c * g.nk + k;
  const b = g.breadths[i]!;
  addCorner(g, g.columns[c]!.x, -b + (2 * b * m) / g.nm, g.heights[i]!, k === g.nk - 1, out);
}

/** Port and starboard side panels, skipping those with no breadth. */
function addSidePanels(g: SideGrid, out: number[]): void {
  const { nk, breadths } = g;
  for (let c = 0; c < g.columns.length - 1; c++) {
    for (let k = 0; k < nk - 1; k++) {
      if (breadths[c * nk + k]! + breadths[c * nk + k + 1]! + breadths[(c + 1) * nk + k]! + breadths[(c + 1) * nk + k + 1]! === 0) continue; // no breadth: no panel
      // Port (y = +b): counter-clockwise seen from port.
      addSidePoint(g, c, k, 1, out);
      addSidePoint(g, c, k + 1, 1, out);
      addSidePoint(g, c + 1, k + 1, 1, out);
      addSidePoint(g, c + 1, k, 1, out);
      // Starboard (y = −b): the mirror image, order reversed.
      addSidePoint(g, c, k, -1, out);
      addSidePoint(g, c + 1, k, -1, out);
      addSidePoint(g, c + 1, k + 1, -1, out);
      addSidePoint(g, c, k + 1, -1, out);
    }
  }
}

/** Appends point m across column c of the bottom at the lowest waterline. */
function addBottomPoint(g: SideGrid, c: number, m: number, out: number[]): void {
  const b = g.breadths[c * g.nk]!;
  addCorner(g, g.columns[c]!.x, -b + (2 * b * m) / g.nm, g.zBottom, false, out);
}

/** The flat bottom at the lowest waterline, seen from below. */
function addBottomPanels(g: SideGrid, out: number[]): void {
  const { nk, nm, breadths } = g;
  for (let c = 0; c < g.columns.length - 1; c++) {
    if (breadths[c * nk]! + breadths[(c + 1) * nk]! === 0) continue;
    for (let m = 0; m < nm; m++) {
      addBottomPoint(g, c, m, out);
      addBottomPoint(g, c, m + 1, out);
      addBottomPoint(g, c + 1, m + 1, out);
      addBottomPoint(g, c + 1, m, out);
    }
  }
}

/** Square ends (transom aft, a cut-off bow forward), seen from aft and from forward. */
function addEndPanels(g: SideGrid, out: number[]): void {
  const { nk, nm, breadths } = g;
  const last = g.columns.length - 1;
  for (const [c, aft] of [[0, true], [last, false]] as const) {
    for (let k = 0; k < nk - 1; k++) {
      if (breadths[c * nk + k]! + breadths[c * nk + k + 1]! === 0) continue;
      for (let m = 0; m < nm; m++) {
        if (aft) {
          addAcrossPoint(g, c, k, m, out);
          addAcrossPoint(g, c, k + 1, m, out);
          addAcrossPoint(g, c, k + 1, m + 1, out);
          addAcrossPoint(g, c, k, m + 1, out);
        } else {
          addAcrossPoint(g, c, k, m, out);
          addAcrossPoint(g, c, k, m + 1, out);
          addAcrossPoint(g, c, k + 1, m + 1, out);
          addAcrossPoint(g, c, k + 1, m, out);
        }
      }
    }
  }
}

/** The lid: the waterplane inside the waterline, seen from above. */
function addLidPanels(g: SideGrid, out: number[]): void {
  const { nk, nm, breadths } = g;
  const top = nk - 1;
  for (let c = 0; c < g.columns.length - 1; c++) {
    if (breadths[c * nk + top]! + breadths[(c + 1) * nk + top]! === 0) continue;
    for (let m = 0; m < nm; m++) {
      addAcrossPoint(g, c, top, m, out);
      addAcrossPoint(g, c + 1, top, m, out);
      addAcrossPoint(g, c + 1, top, m + 1, out);
      addAcrossPoint(g, c, top, m + 1, out);
    }
  }
}
