/**
 * The grid of side points meshFromHull panels a hull with: columns at every station of the offsets table (a repeated
 * station, a step, gives a run of columns at one x blending the two station columns), rows at every waterline (a
 * repeated waterline gives a run of rows at one height blending the two table rows), each run and each interval
 * divided to at most the panel size, plus columns and rows where a step changes sign (so that no step panel folds).
 * Upright, every row lies on a table waterline or between two, every column on a station or between two: the
 * mesh's corners lie on the hull's bilinear surface and its panels span it exactly. Trimmed, the rows above the
 * highest table waterline below the inclined waterline follow it as fractions of the remaining height.
 * Internal to meshFromHull.
 */
import { VesselHydroError } from '../../errors.js';
import { bracketIndex } from '../../math/interpolate.js';
import type { Hull } from '../../ship/Hull.js';

/** What a column of panels is: `x` [m] and the blend t of station columns j and j + 1. */
export interface Column {
  x: number;
  j: number;
  t: number;
}

/** A row of side points: the blend w of table rows lo and hi at height z [m], or (band ≥ 0) that fraction of the band under the inclined waterline. */
interface Level {
  lo: number;
  hi: number;
  w: number;
  z: number;
  band: number;
}

/** The floating condition the mesh is made for. */
export interface Condition {
  hull: Hull;
  draft: number;
  trim: number;
  size: number;
  /** Panel count above which meshing is refused. */
  maxPanels: number;
}

/** The hull surface sampled at the mesh's columns and levels, and how a spec-frame point becomes a mesh corner. */
export interface SideGrid {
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

/** The error for a mesh of more than `maxPanels` panels. */
function tooMany(what: string, count: number, { maxPanels, size }: Condition): VesselHydroError {
  return new VesselHydroError('mesh.too-many-panels', `meshFromHull: panelSize ${size} m gives ${Number(count.toPrecision(4))} ${what}, more than maxPanels = ${maxPanels} allows; give a larger panelSize, or raise maxPanels if that memory and time are meant.`, { field: 'panelSize' });
}

/** Divisions of a length into pieces of at most `size` (at least one). */
function divisions(length: number, size: number): number {
  return Math.max(1, Math.ceil(length / size - 1e-9));
}

/** Largest |difference| [m] between table rows i − 1 and i (a repeated waterline) over the stations. */
function rowStep(hull: Hull, i: number): number {
  const nSt = hull.stationCount;
  let d = 0;
  for (let j = 0; j < nSt; j++) d = Math.max(d, Math.abs(hull.halfBreadth[i * nSt + j]! - hull.halfBreadth[(i - 1) * nSt + j]!));
  return d;
}

/** Largest |difference| [m] between station columns j and j + 1 (a repeated station) over the waterlines up to row `lastRow`. */
function stationStep(hull: Hull, j: number, lastRow: number): number {
  const nSt = hull.stationCount;
  let d = 0;
  for (let i = 0; i <= lastRow; i++) d = Math.max(d, Math.abs(hull.halfBreadth[i * nSt + j + 1]! - hull.halfBreadth[i * nSt + j]!));
  return d;
}

/** Pushes the fractions (0, 1) where the linear difference d0 → d1 changes sign. */
function pushCrossing(d0: number, d1: number, out: number[]): void {
  if (d0 * d1 < 0) out.push(d0 / (d0 - d1));
}

/** Sorted fractions in [0, 1) of `base` divisions and the extra ones, without repeats closer than 1e-9. */
function mergedFractions(base: number, extra: number[]): number[] {
  const all = extra.slice();
  for (let k = 0; k < base; k++) all.push(k / base);
  all.sort((a, b) => a - b);
  return all.filter((t, k) => k === 0 || t - all[k - 1]! > 1e-9);
}

/**
 * The axis values with every value closer than 1e-9 of the axis's extent to the one before replaced by it: rounding
 * residue of a repeated waterline or station (0.3 × Depth against a draft of 0.3 × Depth) is a step, not a sliver.
 */
function snapped(axis: Float64Array): Float64Array {
  const out = Float64Array.from(axis);
  const tol = 1e-9 * (axis[axis.length - 1]! - axis[0]!);
  for (let i = 1; i < out.length; i++) if (axis[i]! - out[i - 1]! <= tol) out[i] = out[i - 1]!;
  return out;
}

/** Pushes the fixed levels of table interval i − 1 → i (zs snapped) from fraction 0 (excluded) up to `top` of it, with the crossings of the station steps. */
function intervalLevels(condition: Condition, zs: Float64Array, xs: Float64Array, i: number, top: number, levels: Level[]): void {
  const { hull, size } = condition;
  const nSt = hull.stationCount;
  const hb = hull.halfBreadth;
  const z0 = zs[i - 1]!;
  const span = zs[i]! - z0;
  const n = divisions(top * span, size);
  if (levels.length + n > condition.maxPanels) throw tooMany('rows of panels', levels.length + n, condition);
  const crossings: number[] = [];
  for (let j = 0; j < nSt - 1; j++) if (xs[j + 1] === xs[j]) pushCrossing(hb[(i - 1) * nSt + j + 1]! - hb[(i - 1) * nSt + j]!, hb[i * nSt + j + 1]! - hb[i * nSt + j]!, crossings);
  const fractions = mergedFractions(n, crossings.filter((mu) => mu < top).map((mu) => mu / top));
  for (let k = 1; k < fractions.length; k++) levels.push({ lo: i - 1, hi: i, w: fractions[k]! * top, z: z0 + fractions[k]! * top * span, band: -1 });
  levels.push({ lo: i - 1, hi: i, w: top, z: top === 1 ? zs[i]! : z0 + top * span, band: -1 });
}

/**
 * Fixed levels from the lowest waterline up: every table row (both rows of a repeated waterline, with the step
 * between them divided), intervals divided to `size`, and the heights where a repeated station's step changes sign.
 * Up to `zTop` when `exact` (upright: the last level is the draft; a waterline within rounding of it is taken as
 * it, and a repeated waterline there keeps its lower row), else up to the highest table waterline below `zTop`.
 */
function fixedLevels(condition: Condition, zs: Float64Array, xs: Float64Array, zTop: number, exact: boolean): { levels: Level[]; lastRow: number } {
  const { hull, size } = condition;
  const tol = 1e-9 * (zs[zs.length - 1]! - zs[0]!);
  const levels: Level[] = [{ lo: 0, hi: 0, w: 0, z: zs[0]!, band: -1 }];
  let lastRow = 0;
  for (let i = 1; i < hull.waterlineCount && zs[i]! < zTop - tol; i++) {
    if (zs[i] === zs[i - 1]) {
      const n = divisions(rowStep(hull, i), size);
      if (levels.length + n > condition.maxPanels) throw tooMany('rows of panels', levels.length + n, condition);
      for (let q = 1; q <= n; q++) levels.push({ lo: i - 1, hi: i, w: q / n, z: zs[i]!, band: -1 });
    } else intervalLevels(condition, zs, xs, i, 1, levels);
    lastRow = i;
  }
  const i = lastRow + 1;
  if (exact && i < hull.waterlineCount && zs[i]! > zs[lastRow]!) {
    // Upright: the interval holding the draft, up to it (the whole interval when its top is the draft within rounding).
    const top = zs[i]! <= zTop + tol ? 1 : (zTop - zs[lastRow]!) / (zs[i]! - zs[lastRow]!);
    intervalLevels(condition, zs, xs, i, top, levels);
    if (top === 1) lastRow = i;
  }
  return { levels, lastRow };
}

/**
 * Columns: every station (a repeated station gives a run of columns at its x, blending the two station columns in
 * steps of at most `size`), between stations at most `size` apart and where the step of a repeated waterline (up to
 * row `lastRow`) changes sign. A repeated station at an end is skipped: the hull ends at its inner column.
 */
function meshColumns(condition: Condition, xs: Float64Array, zs: Float64Array, lastRow: number): Column[] {
  const { hull, size } = condition;
  const hb = hull.halfBreadth;
  const nSt = hull.stationCount;
  let first = 0;
  while (first < nSt - 1 && xs[first + 1] === xs[0]) first++;
  let last = nSt - 1;
  while (last > first && xs[last - 1] === xs[nSt - 1]) last--;
  if (last === first) return [{ x: xs[first]!, j: Math.min(first, nSt - 2), t: first === nSt - 1 ? 1 : 0 }];
  const columns: Column[] = [];
  for (let j = first; j < last; j++) {
    const dx = xs[j + 1]! - xs[j]!;
    let fractions: number[];
    if (dx > 0) {
      const crossings: number[] = [];
      for (let i = 1; i <= lastRow; i++) if (zs[i] === zs[i - 1]) pushCrossing(hb[i * nSt + j]! - hb[(i - 1) * nSt + j]!, hb[i * nSt + j + 1]! - hb[(i - 1) * nSt + j + 1]!, crossings);
      const n = divisions(dx, size);
      if (columns.length + n > condition.maxPanels) throw tooMany('columns of panels', columns.length + n, condition);
      fractions = mergedFractions(n, crossings);
    } else {
      const n = divisions(stationStep(hull, j, lastRow), size);
      if (columns.length + n > condition.maxPanels) throw tooMany('columns of panels', columns.length + n, condition);
      fractions = mergedFractions(n, []);
    }
    for (const t of fractions) columns.push({ x: dx > 0 ? xs[j]! + dx * t : xs[j]!, j, t });
  }
  columns.push({ x: xs[last]!, j: last - 1, t: 1 });
  return columns;
}

/** Half-breadth [m] of column `col` at table row i. */
function rowBreadth(hull: Hull, i: number, col: Column): number {
  const nSt = hull.stationCount;
  const b = hull.halfBreadth;
  return col.t > 0 ? (1 - col.t) * b[i * nSt + col.j]! + col.t * b[i * nSt + col.j + 1]! : b[i * nSt + col.j]!;
}

/** Half-breadth [m] of column `col` at height z (linear between waterlines; the right row of a repeated one; the end rows beyond the table). */
function breadthAt(hull: Hull, col: Column, z: number): number {
  const zs = hull.waterlineZ;
  const nWl = hull.waterlineCount;
  if (z <= zs[0]!) return rowBreadth(hull, 0, col);
  if (z >= zs[nWl - 1]!) return rowBreadth(hull, nWl - 1, col);
  const lo = bracketIndex(zs, z);
  const mu = (z - zs[lo]!) / (zs[lo + 1]! - zs[lo]!);
  return (1 - mu) * rowBreadth(hull, lo, col) + mu * rowBreadth(hull, lo + 1, col);
}

/** Height of the (trimmed) waterline [m above the baseline] at x [m from the aft end]. */
export function waterlineAt(draft: number, originX: number, tan: number, x: number): number {
  return draft + (x - originX) * tan;
}

/**
 * The side points (height, half-breadth) at every column and level, and the breadth-wise division count.
 * @throws VesselHydroError `mesh.too-many-panels` when the grid would give more than `maxPanels` panels
 */
export function sampleSides(condition: Condition, originX: number, lid: boolean): SideGrid {
  const { hull, draft, trim, size } = condition;
  const tan = Math.tan(trim);
  const x0 = hull.stationX[0]!;
  const x1 = hull.stationX[hull.stationCount - 1]!;
  const zwLow = Math.min(waterlineAt(draft, originX, tan, x0), waterlineAt(draft, originX, tan, x1));
  const zwHigh = Math.max(waterlineAt(draft, originX, tan, x0), waterlineAt(draft, originX, tan, x1));
  const upright = trim === 0;
  const xs = snapped(hull.stationX);
  const zs = snapped(hull.waterlineZ);
  const { levels, lastRow } = fixedLevels(condition, zs, xs, upright ? draft : zwLow, upright);
  const zFix = levels[levels.length - 1]!.z;
  if (!upright) {
    const n = divisions(zwHigh - zFix, size);
    if (levels.length + n > condition.maxPanels) throw tooMany('rows of panels', levels.length + n, condition);
    for (let k = 1; k <= n; k++) levels.push({ lo: 0, hi: 0, w: 0, z: Number.NaN, band: k / n });
  }
  const columns = meshColumns(condition, xs, zs, lastRow);
  const nc = columns.length;
  const nk = levels.length;
  // Estimated before sampling, with the widest breadth of the table below the waterline for the breadth divisions.
  const nmBound = divisions(2 * maxBreadth(hull, lastRow + 1), size);
  const estimate = 2 * (nc - 1) * (nk - 1) + (lid ? 2 : 1) * (nc - 1) * nmBound + 2 * (nk - 1) * nmBound;
  if (estimate > condition.maxPanels) throw tooMany('panels (estimated)', estimate, condition);
  // Breadths below 1e-8 of the hull's largest dimension are rounding residue (or a beam too small to mesh: the
  // two sides would merge into one panel): no hull there.
  const floor = 1e-8 * Math.max(hull.loa, hull.boa, hull.depth);
  const heights = new Float64Array(nc * nk);
  const breadths = new Float64Array(nc * nk);
  for (let c = 0; c < nc; c++) {
    const col = columns[c]!;
    const zw = waterlineAt(draft, originX, tan, col.x);
    for (let k = 0; k < nk; k++) {
      const level = levels[k]!;
      let z: number;
      let b: number;
      if (level.band >= 0) {
        z = zFix + level.band * (zw - zFix);
        b = breadthAt(hull, col, z);
      } else {
        z = level.z;
        b = level.w === 0 ? rowBreadth(hull, level.lo, col) : (1 - level.w) * rowBreadth(hull, level.lo, col) + level.w * rowBreadth(hull, level.hi, col);
      }
      heights[c * nk + k] = z;
      breadths[c * nk + k] = b > floor ? b : 0;
    }
  }
  // Breadth-wise divisions of the bottom and the end sections (one count for all, so their edges match).
  let widest = 0;
  for (let c = 0; c < nc; c++) widest = Math.max(widest, breadths[c * nk]!);
  for (const c of [0, nc - 1]) for (let k = 0; k < nk; k++) widest = Math.max(widest, breadths[c * nk + k]!);
  const nm = divisions(2 * widest, size);
  return { columns, nk, heights, breadths, nm, zBottom: hull.waterlineZ[0]!, originX, draft, cos: Math.cos(trim), sin: Math.sin(trim) };
}

/** Largest half-breadth [m] of the table in its first `rows` rows (and the next, which the draft may reach). */
function maxBreadth(hull: Hull, rows: number): number {
  const nSt = hull.stationCount;
  const end = Math.min(hull.waterlineCount, rows + 1) * nSt;
  let widest = 0;
  for (let k = 0; k < end; k++) widest = Math.max(widest, hull.halfBreadth[k]!);
  return widest;
}
