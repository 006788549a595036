import { BufferGeometry, Float32BufferAttribute } from 'three';
import { VesselHydroError } from '../errors.js';

/**
 * The half-breadth table of a Vessel.js hull (`structure.hull.halfBreadths`): waterline heights as fractions
 * of `Depth`, station positions as fractions of `LOA` (0 = aft end), and `table[iWaterline][iStation]` the
 * half-breadth as a fraction of `BOA / 2`; `null` where the section has no hull at that height.
 */
export interface HalfBreadthTable {
  /** Waterline heights above the baseline as fractions of Depth, ascending. */
  waterlines: readonly number[];
  /** Station positions from the aft end as fractions of LOA, ascending. */
  stations: readonly number[];
  /** `table[iWaterline][iStation]`: half-breadth / (BOA / 2), or null = no hull. */
  table: readonly (readonly (number | null)[])[];
}

/** Colours of a hull above and below the waterline (Vessel.js `structure.hull.style`). */
export interface HullStyle {
  /** Colour above the waterline (CSS colour). */
  upperColor?: string;
  /** Colour below the waterline (CSS colour). */
  lowerColor?: string;
  /** Opacity 0..1. */
  opacity?: number;
}

/** The part of a Vessel.js hull a mesh needs (`structure.hull` of a ship spec). */
export interface HullShape {
  /** Main dimensions [m]. */
  attributes: { LOA: number; BOA: number; Depth: number };
  /** Offsets table. */
  halfBreadths: HalfBreadthTable;
  /** Optional colours. */
  style?: HullStyle;
}

/** Options of {@link HullGeometry}. */
export interface HullGeometryOptions {
  /**
   * Draft above the baseline [m] where the surface is split into an underwater part (geometry group 0) and
   * an above-water part (group 1), with a row of vertices exactly on the waterline. Omit for no split
   * (everything in group 1).
   */
  draft?: number;
}

interface Section {
  x: number;
  zLo: number;
  zHi: number;
  /** Waterline heights [m] of the section's non-null entries, ascending. */
  z: number[];
  /** Half-breadths [m] at those heights. */
  y: number[];
}

/** The error for a bad hull table entry: code `three.invalid-hull`, `field` the JSON path of the entry. */
function invalidHull(field: string, what: string): VesselHydroError {
  return new VesselHydroError('three.invalid-hull', `HullGeometry: ${field} ${what}`, { field });
}

/** Reads the table into per-station sections in metres; skips stations with no hull; validates shape. */
function sections(hull: HullShape): Section[] {
  const { LOA, BOA, Depth } = hull.attributes;
  const { waterlines, stations, table } = hull.halfBreadths;
  const where = 'structure.hull';
  for (const [name, v] of [['LOA', LOA], ['BOA', BOA], ['Depth', Depth]] as const) {
    if (!(v > 0) || !Number.isFinite(v)) throw invalidHull(`${where}.attributes.${name}`, `must be a positive length in m, got ${v}`);
  }
  if (table.length !== waterlines.length) {
    throw invalidHull(`${where}.halfBreadths.table`, `has ${table.length} rows but there are ${waterlines.length} waterlines; give one row per waterline`);
  }
  for (let i = 1; i < waterlines.length; i++) {
    if (!(waterlines[i]! >= waterlines[i - 1]!)) throw invalidHull(`${where}.halfBreadths.waterlines[${i}]`, 'must not be below the previous waterline (sort them ascending; a repeated value is a step)');
  }
  for (let j = 1; j < stations.length; j++) {
    if (!(stations[j]! >= stations[j - 1]!)) throw invalidHull(`${where}.halfBreadths.stations[${j}]`, 'must not be aft of the previous station (sort them ascending; a repeated value is a step)');
  }
  const out: Section[] = [];
  for (let j = 0; j < stations.length; j++) {
    const z: number[] = [];
    const y: number[] = [];
    for (let i = 0; i < waterlines.length; i++) {
      const row = table[i]!;
      if (row.length !== stations.length) {
        throw invalidHull(`${where}.halfBreadths.table[${i}]`, `has ${row.length} entries but there are ${stations.length} stations`);
      }
      const v = row[j];
      if (v === null || v === undefined) continue;
      if (!(v >= 0) || !Number.isFinite(v)) throw invalidHull(`${where}.halfBreadths.table[${i}][${j}]`, `must be a half-breadth fraction ≥ 0 or null, got ${v}`);
      z.push(waterlines[i]! * Depth);
      y.push((v * BOA) / 2);
    }
    if (z.length === 0) continue;
    out.push({ x: stations[j]! * LOA, zLo: z[0]!, zHi: z[z.length - 1]!, z, y });
  }
  if (out.length < 2) throw invalidHull(`${where}.halfBreadths`, 'needs at least two stations with hull (non-null entries)');
  return out;
}

/**
 * Half-breadth [m] of a section at height `zq`, clamped to the section's vertical extent; linear between
 * waterlines. Where the table repeats a waterline (a step), `upper` picks the value above the step.
 */
function halfBreadthAt(s: Section, zq: number, upper = false): number {
  if (zq < s.zLo) return s.y[0]!;
  if (zq > s.zHi) return s.y[s.y.length - 1]!;
  let first = -1;
  let last = -1;
  for (let k = 0; k < s.z.length; k++) {
    if (s.z[k] === zq) {
      if (first < 0) first = k;
      last = k;
    }
  }
  if (first >= 0) return s.y[upper ? last : first]!;
  let k = 1;
  while (s.z[k]! < zq) k++;
  const f = (zq - s.z[k - 1]!) / (s.z[k]! - s.z[k - 1]!);
  return s.y[k - 1]! + f * (s.y[k]! - s.y[k - 1]!);
}

/** A horizontal cut of the mesh: height [m] and, at a step (repeated waterline), which side of it. */
interface Level {
  z: number;
  upper: boolean;
}

/**
 * A closed triangle mesh of a hull from its half-breadth table, in the spec frame (x from the aft end, y to
 * port, z up from the baseline) [m]. Sections are cut at every waterline (and at `draft`) and joined station
 * to station; the ends, the bottom and the deck are closed, so the surface bounds a volume (outward normals).
 * Smooth normals are computed. Group 0 is below `draft`, group 1 above.
 */
export class HullGeometry extends BufferGeometry {
  /**
   * The mesh of `hull` (validated: a `VesselHydroError` `three.invalid-hull` names the bad table entry). Without
   * a hull an empty geometry (what three.js's `clone()` starts from).
   */
  constructor(hull?: HullShape, options: HullGeometryOptions = {}) {
    super();
    if (hull === undefined) return;
    this.build(hull, options);
  }

  /** Fills the position, index, group and normal buffers (the loft described above). */
  private build(hull: HullShape, options: HullGeometryOptions): void {
    const secs = sections(hull);
    const { Depth } = hull.attributes;
    // Cuts at every waterline (twice at a repeated one: below and above the step) and at the draft.
    const wl = hull.halfBreadths.waterlines.map((w) => w * Depth);
    const levels: Level[] = [];
    for (let i = 0; i < wl.length; i++) {
      const z = wl[i]!;
      if (i > 0 && z === wl[i - 1]) {
        if (!levels[levels.length - 1]!.upper) levels.push({ z, upper: true });
        continue;
      }
      levels.push({ z, upper: false });
    }
    const zMin = levels[0]!.z;
    const zMax = levels[levels.length - 1]!.z;
    const draft = options.draft;
    const split = draft !== undefined && draft > zMin && draft < zMax;
    let splitAt = -1;
    if (split) {
      splitAt = levels.findIndex((l) => l.z >= draft);
      if (levels[splitAt]!.z !== draft) levels.splice(splitAt, 0, { z: draft, upper: false });
    }
    const lower = split ? levels.slice(0, splitAt + 1) : [];
    const upper = split ? levels.slice(splitAt) : levels;

    const positions: number[] = [];
    const index: number[] = [];
    let groupStart = 0;
    const groups: { start: number; count: number; materialIndex: number }[] = [];

    /** Adds a (nu × nv) grid of vertices `at(u, v)` with quads between them; `flip` reverses the winding. */
    const grid = (nu: number, nv: number, at: (u: number, v: number) => [number, number, number], flip: boolean): void => {
      const base = positions.length / 3;
      for (let u = 0; u < nu; u++) for (let v = 0; v < nv; v++) positions.push(...at(u, v));
      for (let u = 0; u + 1 < nu; u++) {
        for (let v = 0; v + 1 < nv; v++) {
          const a = base + u * nv + v;
          const b = base + (u + 1) * nv + v;
          const c = base + (u + 1) * nv + v + 1;
          const d = base + u * nv + v + 1;
          if (flip) index.push(a, b, c, a, c, d);
          else index.push(a, c, b, a, d, c);
        }
      }
    };
    const pointAt = (s: Section, level: Level, side: 1 | -1): [number, number, number] => {
      // Below the section's bottom: its lowest point; above its top: its highest (after any step there).
      const y = level.z < s.zLo ? s.y[0]! : level.z > s.zHi ? s.y[s.y.length - 1]! : halfBreadthAt(s, level.z, level.upper);
      return [s.x, side * y, Math.min(Math.max(level.z, s.zLo), s.zHi)];
    };
    const first = secs[0]!;
    const last = secs[secs.length - 1]!;
    const sides = (lv: Level[]): void => {
      if (lv.length < 2) return;
      grid(secs.length, lv.length, (u, v) => pointAt(secs[u]!, lv[v]!, 1), false); // port side
      grid(secs.length, lv.length, (u, v) => pointAt(secs[u]!, lv[v]!, -1), true); // starboard side
      grid(2, lv.length, (u, v) => pointAt(first, lv[v]!, u === 0 ? -1 : 1), false); // aft end (transom)
      grid(2, lv.length, (u, v) => pointAt(last, lv[v]!, u === 0 ? -1 : 1), true); // forward end
    };
    const endGroup = (materialIndex: number): void => {
      groups.push({ start: groupStart, count: index.length - groupStart, materialIndex });
      groupStart = index.length;
    };
    sides(lower);
    // Bottom: across each section at its lowest point, joined station to station.
    grid(secs.length, 2, (u, v) => [secs[u]!.x, (v === 0 ? -1 : 1) * secs[u]!.y[0]!, secs[u]!.zLo], false);
    endGroup(0);
    sides(upper);
    // Deck: across each section at its highest point.
    grid(secs.length, 2, (u, v) => [secs[u]!.x, (v === 0 ? -1 : 1) * secs[u]!.y[secs[u]!.y.length - 1]!, secs[u]!.zHi], true);
    endGroup(1);

    this.setAttribute('position', new Float32BufferAttribute(positions, 3));
    this.setIndex(index);
    for (const g of groups) this.addGroup(g.start, g.count, g.materialIndex);
    this.computeVertexNormals();
    this.computeBoundingBox();
  }
}

/**
 * The waterline of a hull at `draft` above the baseline [m] as a closed loop of points (x, y, z) in the
 * spec frame [m]: port side aft to forward, then starboard forward to aft. Stations whose hull lies wholly
 * above or below the draft are left out. Returns a flat array of 3 numbers per point.
 */
export function waterlineLoop(hull: HullShape, draft: number): number[] {
  const secs = sections(hull).filter((s) => s.zLo <= draft && s.zHi >= draft);
  const loop: number[] = [];
  for (const s of secs) loop.push(s.x, halfBreadthAt(s, draft), draft);
  for (let i = secs.length - 1; i >= 0; i--) loop.push(secs[i]!.x, -halfBreadthAt(secs[i]!, draft), draft);
  return loop;
}
