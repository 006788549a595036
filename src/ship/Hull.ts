import { cloneSpecJson, type HullAttributesSpec, type HullSpec, type HalfBreadthsSpec } from './spec.js';
import { validateHullSpec } from './specValidation.js';
import { addSimpsonStrip, clippedBreakPoints, waterplaneFromSums, type WaterplaneSums } from './waterplaneStrips.js';

/** Bounds of a partial waterplane (a deck plate) [m, spec frame]; missing sides are unbounded. */
export interface WaterplaneBounds {
  /** Aft bound [m from the aft end]. */
  minX?: number;
  /** Forward bound [m from the aft end]. */
  maxX?: number;
  /** Starboard bound [m from the centreline, port +]. */
  minY?: number;
  /** Port bound [m from the centreline, port +]. */
  maxY?: number;
}

/** Area properties of a (possibly bounded) waterplane at one height [m, m², m⁴; spec frame]. */
export interface WaterplaneProperties {
  /** Height above the baseline [m]. */
  z: number;
  /** Area [m²]. */
  area: number;
  /** Centroid [m]: x from the aft end (LCF when unbounded), y from the centreline. */
  xc: number;
  /** Transverse centroid [m from the centreline, port +]. */
  yc: number;
  /** Second moment about the longitudinal axis through the centroid [m⁴] (gives BMt). */
  ixx: number;
  /** Second moment about the transverse axis through the centroid [m⁴] (gives BMl). */
  iyy: number;
  /** Extent of the area [m]; NaN when the area is empty. */
  minX: number;
  /** Forward end of the area [m from the aft end]; NaN when the area is empty. */
  maxX: number;
  /** Largest half-breadth inside the bounds [m]. */
  maxHalfBreadth: number;
}

/** Area properties of a transverse section at one station [m, m²]. */
export interface SectionProperties {
  /** Station position [m from the aft end]. */
  x: number;
  /** Area of both sides below `zMax` [m²]. */
  area: number;
  /** Centroid height above the baseline [m]. */
  zc: number;
  /** Largest half-breadth of the section below `zMax` [m]. */
  maxHalfBreadth: number;
}

/** Default prismatic length ratio when a hull specification gives none (Vessel.js examples use 0.6). */
export const DEFAULT_PRISMATIC_LENGTH_RATIO = 0.6;

// Gauss–Legendre 3-point rule on [0, 1] (exact to degree 5), used for the wetted-surface integrand.
const GAUSS_U = [0.5 - Math.sqrt(15) / 10, 0.5, 0.5 + Math.sqrt(15) / 10];
const GAUSS_W = [5 / 18, 8 / 18, 5 / 18];

/**
 * A hull defined by its table of offsets (Vessel.js `structure.hull`).
 *
 * Geometry model: the half-breadth is interpolated bilinearly between waterlines and stations — the same surface
 * Vessel.js integrates with its bilinear patches — so volumes, centroids and waterplane moments are integrated
 * exactly for that surface (closed-form cell integrals and Simpson's rule, which is exact for these polynomials).
 *
 * `null` entries ("no hull") are resolved once, per station column: nulls below the lowest number of a column are 0
 * (the hull has not reached that station yet: bulb, transom, rising keel), nulls above its highest number repeat that
 * number (vertical side above the last offset, as Vessel.js extends a column upwards), nulls between two numbers are
 * interpolated linearly in height. Above the table's highest waterline the top row continues vertically.
 */
export class Hull {
  /** The specification's attributes (LOA, BOA, Depth, APP, …) as given. */
  readonly attributes: HullAttributesSpec;
  /** The raw table of offsets as given (fractions, with nulls) — for mesh builders that want the original. */
  readonly halfBreadths: HalfBreadthsSpec;
  /** Station positions [m from the aft end], length `stationCount`. */
  readonly stationX: Float64Array;
  /** Waterline heights [m above the baseline], length `waterlineCount`. */
  readonly waterlineZ: Float64Array;
  /** Resolved half-breadths [m], row-major: `halfBreadth[iWaterline * stationCount + iStation]`; never null. */
  readonly halfBreadth: Float64Array;
  /**
   * Half-breadths [m] of the raw table with every null read as 0 ("no hull there"), row-major like `halfBreadth`.
   * Used for the structure's sections (bulkheads), where a null above a column's last offset means the hull has
   * ended (Vessel.js `getStation` reads nulls so).
   */
  readonly halfBreadthNullAsZero: Float64Array;
  /** Number of stations and waterlines. */
  readonly stationCount: number;
  /** Number of waterlines (rows of the offsets table). */
  readonly waterlineCount: number;
  /** Length overall, breadth overall, depth [m]. */
  readonly loa: number;
  /** Breadth overall BOA [m] (`attributes.BOA`; half-breadth fraction 1 = BOA/2). */
  readonly boa: number;
  /** Depth [m] (`attributes.Depth`; waterline fraction 1 = Depth above the baseline). */
  readonly depth: number;

  /** Cumulative properties of the hull below each waterline: volume [m³], moments ∫x dV, ∫z dV [m⁴], side surface [m²]. */
  private readonly cumVolume: Float64Array;
  private readonly cumMomentX: Float64Array;
  private readonly cumMomentZ: Float64Array;
  private readonly cumSide: Float64Array;
  /** Cumulative section area [m²] below each waterline at each station, row-major like `halfBreadth`. */
  private readonly cumSection: Float64Array;
  /** Scratch: half-breadths at one height, one per station; slice integrals; break points; interval search. */
  private readonly scratchRow: Float64Array;
  private readonly scratchCell = { v: 0, mx: 0, mz: 0, side: 0 };
  private readonly cuts = new Float64Array(6);
  /** Scratch: the running waterplane integrals. */
  private readonly waterplaneSums: WaterplaneSums = { area: 0, sx: 0, sy: 0, sxx: 0, syy: 0, xMin: 0, xMax: 0, bMax: 0 };
  private ivIndex = 0;
  private ivMu = 0;
  private readonly spec: HullSpec;

  /**
   * Validates and copies the hull specification and resolves its offsets table.
   * @param spec `structure.hull` of a ship specification; validated here (throws `SpecError` on bad input).
   */
  constructor(spec: HullSpec) {
    validateHullSpec(spec);
    this.spec = cloneSpecJson(spec);
    this.attributes = this.spec.attributes;
    this.halfBreadths = this.spec.halfBreadths;
    const { LOA, BOA, Depth } = this.attributes;
    this.loa = LOA;
    this.boa = BOA;
    this.depth = Depth;
    const sts = this.halfBreadths.stations;
    const wls = this.halfBreadths.waterlines;
    const nSt = sts.length;
    const nWl = wls.length;
    this.stationCount = nSt;
    this.waterlineCount = nWl;
    this.stationX = Float64Array.from(sts, (s) => s * LOA);
    this.waterlineZ = Float64Array.from(wls, (w) => w * Depth);
    this.halfBreadth = resolveTable(this.halfBreadths.table, this.waterlineZ, nSt, 0.5 * BOA);
    this.halfBreadthNullAsZero = Float64Array.from(this.halfBreadths.table.flat(), (v) => (v ?? 0) * 0.5 * BOA);
    this.scratchRow = new Float64Array(nSt);

    this.cumVolume = new Float64Array(nWl);
    this.cumMomentX = new Float64Array(nWl);
    this.cumMomentZ = new Float64Array(nWl);
    this.cumSide = new Float64Array(nWl);
    this.cumSection = new Float64Array(nWl * nSt);
    const cell = { v: 0, mx: 0, mz: 0, side: 0 };
    for (let i = 1; i < nWl; i++) {
      this.sliceIntegrals(i - 1, this.waterlineZ[i]!, this.halfBreadth.subarray(i * nSt, (i + 1) * nSt), cell);
      this.cumVolume[i] = this.cumVolume[i - 1]! + cell.v;
      this.cumMomentX[i] = this.cumMomentX[i - 1]! + cell.mx;
      this.cumMomentZ[i] = this.cumMomentZ[i - 1]! + cell.mz;
      this.cumSide[i] = this.cumSide[i - 1]! + cell.side;
      const dz = this.waterlineZ[i]! - this.waterlineZ[i - 1]!;
      if (dz === 0) {
        // Repeated waterline: a horizontal step face between the two rows, wetted on both sides of the hull.
        let step = 0;
        for (let j = 0; j < nSt - 1; j++) {
          const d0 = Math.abs(this.halfBreadth[i * nSt + j]! - this.halfBreadth[(i - 1) * nSt + j]!);
          const d1 = Math.abs(this.halfBreadth[i * nSt + j + 1]! - this.halfBreadth[(i - 1) * nSt + j + 1]!);
          step += 0.5 * (d0 + d1) * (this.stationX[j + 1]! - this.stationX[j]!);
        }
        this.cumSide[i] = this.cumSide[i]! + 2 * step;
      }
      for (let j = 0; j < nSt; j++) {
        this.cumSection[i * nSt + j] =
          this.cumSection[(i - 1) * nSt + j]! + dz * (this.halfBreadth[(i - 1) * nSt + j]! + this.halfBreadth[i * nSt + j]!);
      }
    }
  }

  /** Lowest waterline of the table [m above the baseline]; nothing is submerged below it. */
  get bottomZ(): number {
    return this.waterlineZ[0]!;
  }

  /** Highest waterline of the table [m above the baseline]; above it the top row continues vertically. */
  get topZ(): number {
    return this.waterlineZ[this.waterlineCount - 1]!;
  }

  /** Prismatic length ratio for closed-form motion models; `attributes.prismaticLengthRatio`, default 0.6. */
  get prismaticLengthRatio(): number {
    return this.attributes.prismaticLengthRatio ?? DEFAULT_PRISMATIC_LENGTH_RATIO;
  }

  /** Whether the hull has a bulb / a transom (`attributes.bulb`, `attributes.transom`; default false). */
  get hasBulb(): boolean {
    return this.attributes.bulb === true;
  }

  /** Whether the hull has a transom (`attributes.transom === true`). */
  get hasTransom(): boolean {
    return this.attributes.transom === true;
  }

  /** The hull specification, as given (deep copy). */
  toSpec(): HullSpec {
    return cloneSpecJson(this.spec);
  }

  /**
   * Sets `ivIndex`, `ivMu` to the waterline interval holding z and the fraction inside it:
   * z = z_i + mu (z_{i+1} − z_i). Below the table: (0, 0); above: (n − 2, 1) — callers extend the top row.
   */
  private interval(z: number): void {
    const zs = this.waterlineZ;
    const n = this.waterlineCount;
    if (z <= zs[0]!) {
      this.ivIndex = 0;
      this.ivMu = 0;
      return;
    }
    if (z >= zs[n - 1]!) {
      this.ivIndex = n - 2;
      this.ivMu = 1;
      return;
    }
    let lo = 0;
    let hi = n - 1;
    while (hi - lo > 1) {
      const mid = (lo + hi) >> 1;
      if (zs[mid]! <= z) lo = mid;
      else hi = mid;
    }
    this.ivIndex = lo;
    this.ivMu = (z - zs[lo]!) / (zs[lo + 1]! - zs[lo]!);
  }

  /**
   * Half-breadths [m] at height z [m] at every station, written into `out` (length `stationCount`); returns `out`.
   * Zero below the lowest waterline; the top row above the highest.
   */
  waterline(z: number, out: Float64Array = new Float64Array(this.stationCount)): Float64Array {
    const nSt = this.stationCount;
    const hb = this.halfBreadth;
    if (z < this.bottomZ) {
      out.fill(0);
      return out;
    }
    this.interval(z);
    const i = this.ivIndex;
    const mu = this.ivMu;
    for (let j = 0; j < nSt; j++) out[j] = (1 - mu) * hb[i * nSt + j]! + mu * hb[(i + 1) * nSt + j]!;
    return out;
  }

  /** Half-breadth [m] at (x, z) [m, spec frame]; 0 outside the stations or below the table. */
  halfBreadthAt(x: number, z: number): number {
    const xs = this.stationX;
    const nSt = this.stationCount;
    if (x < xs[0]! || x > xs[nSt - 1]! || z < this.bottomZ) return 0;
    const row = this.waterline(z, this.scratchRow);
    let j = 0;
    while (j < nSt - 2 && xs[j + 1]! < x) j++;
    const span = xs[j + 1]! - xs[j]!;
    const t = span > 0 ? (x - xs[j]!) / span : 1; // repeated station (vertical step): the later column
    return (1 - t) * row[j]! + t * row[j + 1]!;
  }

  /**
   * Integrals over the slice of hull between waterline `i` and height `zTop` (inside interval i) whose top
   * half-breadths are `top`: volume of both sides, ∫x dV, ∫z dV, side surface of both sides.
   * Bilinear cell integrals: ∫∫b = ΔxΔz·mean(b), ∫∫u·b = ΔxΔz(b00 + 2b10 + b01 + 2b11)/12 (u along x), likewise in z.
   */
  private sliceIntegrals(i: number, zTop: number, top: ArrayLike<number>, out: { v: number; mx: number; mz: number; side: number }): void {
    const nSt = this.stationCount;
    const xs = this.stationX;
    const hb = this.halfBreadth;
    const z0 = this.waterlineZ[i]!;
    const dz = zTop - z0;
    let v = 0;
    let mx = 0;
    let mz = 0;
    let side = 0;
    if (dz > 0) {
      for (let j = 0; j < nSt - 1; j++) {
        const x0 = xs[j]!;
        const dx = xs[j + 1]! - x0;
        if (dx === 0) continue; // repeated station: a vertical step has no volume
        const b00 = hb[i * nSt + j]!;
        const b10 = hb[i * nSt + j + 1]!;
        const b01 = top[j]!;
        const b11 = top[j + 1]!;
        const sum = b00 + b10 + b01 + b11;
        if (sum === 0) continue;
        const area = dx * dz;
        const mean = 0.25 * sum;
        v += area * mean;
        mx += area * (x0 * mean + (dx * (b00 + 2 * b10 + b01 + 2 * b11)) / 12);
        mz += area * (z0 * mean + (dz * (b00 + b10 + 2 * b01 + 2 * b11)) / 12);
        // Side surface of y = b(x, z): ∫∫ sqrt(1 + b_x² + b_z²) dx dz, 3×3 Gauss points.
        let s = 0;
        for (let p = 0; p < 3; p++) {
          const u = GAUSS_U[p]!;
          for (let q = 0; q < 3; q++) {
            const w = GAUSS_U[q]!;
            const bx = ((b10 - b00) * (1 - w) + (b11 - b01) * w) / dx;
            const bz = ((b01 - b00) * (1 - u) + (b11 - b10) * u) / dz;
            s += GAUSS_W[p]! * GAUSS_W[q]! * Math.sqrt(1 + bx * bx + bz * bz);
          }
        }
        side += s * area;
      }
    }
    out.v = 2 * v;
    out.mx = 2 * mx;
    out.mz = 2 * mz;
    out.side = 2 * side;
  }

  /**
   * Volume [m³], its centroid (x, z) [m] and the side surface [m²] of the hull below height z
   * (both sides; the flat bottom and the end caps are not included in `side`).
   * @internal used by `hullHydrostatics`.
   */
  submergedBelow(z: number, out: { volume: number; xc: number; zc: number; side: number }): typeof out {
    if (z <= this.bottomZ) {
      out.volume = 0;
      out.xc = NaN;
      out.zc = NaN;
      out.side = 0;
      return out;
    }
    const n = this.waterlineCount;
    let v: number;
    let mx: number;
    let mz: number;
    let side: number;
    if (z >= this.topZ) {
      // Above the table: the top row continues vertically (a prism of the top waterplane).
      const wp = this.waterplane(this.topZ);
      const h = z - this.topZ;
      v = this.cumVolume[n - 1]! + wp.area * h;
      mx = this.cumMomentX[n - 1]! + wp.area * h * wp.xc;
      mz = this.cumMomentZ[n - 1]! + wp.area * h * (this.topZ + 0.5 * h);
      side = this.cumSide[n - 1]! + h * this.perimeter(this.waterline(this.topZ, this.scratchRow));
    } else {
      const row = this.waterline(z, this.scratchRow); // sets ivIndex
      const i = this.ivIndex;
      const cell = this.scratchCell;
      this.sliceIntegrals(i, z, row, cell);
      v = this.cumVolume[i]! + cell.v;
      mx = this.cumMomentX[i]! + cell.mx;
      mz = this.cumMomentZ[i]! + cell.mz;
      side = this.cumSide[i]! + cell.side;
    }
    out.volume = v;
    out.xc = v > 0 ? mx / v : NaN;
    out.zc = v > 0 ? mz / v : NaN;
    out.side = side;
    return out;
  }

  /** Length of both side curves of a waterline (piecewise linear half-breadths) where the hull is present [m]. */
  private perimeter(row: ArrayLike<number>): number {
    const xs = this.stationX;
    let p = 0;
    for (let j = 0; j < this.stationCount - 1; j++) {
      if (row[j]! === 0 && row[j + 1]! === 0) continue;
      p += Math.hypot(xs[j + 1]! - xs[j]!, row[j + 1]! - row[j]!);
    }
    return 2 * p;
  }

  /**
   * Waterplane properties at height z [m], optionally clipped to a rectangle (deck plates).
   * The half-breadth is linear between stations; segments are split where it crosses a y bound, so every
   * integrand is a polynomial of degree ≤ 3 and Simpson's rule is exact.
   */
  waterplane(z: number, bounds: WaterplaneBounds = {}): WaterplaneProperties {
    const row = this.waterline(z, this.scratchRow);
    const xs = this.stationX;
    const minX = bounds.minX ?? -Infinity;
    const maxX = bounds.maxX ?? Infinity;
    const minY = bounds.minY ?? -Infinity;
    const maxY = bounds.maxY ?? Infinity;
    const sums = this.waterplaneSums;
    sums.area = 0;
    sums.sx = 0;
    sums.sy = 0;
    sums.sxx = 0;
    sums.syy = 0;
    sums.xMin = Infinity;
    sums.xMax = -Infinity;
    sums.bMax = 0;
    const cuts = this.cuts;
    for (let j = 0; j < this.stationCount - 1; j++) {
      const xa = Math.max(xs[j]!, minX);
      const xb = Math.min(xs[j + 1]!, maxX);
      if (!(xb > xa)) continue;
      const x0 = xs[j]!;
      const b0 = row[j]!;
      const slope = (row[j + 1]! - b0) / (xs[j + 1]! - x0);
      const nCuts = clippedBreakPoints(xa, xb, x0, b0, slope, minY, maxY, cuts);
      for (let k = 0; k < nCuts - 1; k++) addSimpsonStrip(cuts[k]!, cuts[k + 1]!, x0, b0, slope, minY, maxY, sums);
    }
    return waterplaneFromSums(z, sums);
  }

  /**
   * Section properties at x [m from the aft end] below zMax [m] (default: the table's top waterline): the
   * half-breadths are interpolated linearly between the neighbouring stations and integrated over height (exact,
   * trapezoidal in z). Outside the stations the section is empty.
   * @param nulls `'resolved'` (default) uses the hull surface (see the class notes); `'empty'` reads every null of
   *   the table as 0 — the bulkhead rule (Vessel.js `stationCalculation`).
   */
  section(x: number, zMax: number = this.topZ, nulls: 'resolved' | 'empty' = 'resolved'): SectionProperties {
    const xs = this.stationX;
    const nSt = this.stationCount;
    const nWl = this.waterlineCount;
    const zs = this.waterlineZ;
    const hb = nulls === 'empty' ? this.halfBreadthNullAsZero : this.halfBreadth;
    if (x < xs[0]! || x > xs[nSt - 1]! || zMax <= zs[0]!) return { x, area: 0, zc: NaN, maxHalfBreadth: 0 };
    let j = 0;
    while (j < nSt - 2 && xs[j + 1]! < x) j++;
    const span = xs[j + 1]! - xs[j]!;
    const t = span > 0 ? (x - xs[j]!) / span : 1; // repeated station (vertical step): the later column
    const at = (i: number): number => (1 - t) * hb[i * nSt + j]! + t * hb[i * nSt + j + 1]!;
    let area = 0;
    let mz = 0;
    let bMax = at(0);
    let zPrev = zs[0]!;
    let bPrev = bMax;
    for (let i = 1; i < nWl && zPrev < zMax; i++) {
      let zi = zs[i]!;
      let bi = at(i);
      if (zi > zMax) {
        bi = bPrev + ((bi - bPrev) * (zMax - zPrev)) / (zi - zPrev);
        zi = zMax;
      }
      const dz = zi - zPrev;
      area += dz * (bPrev + bi); // both sides: 2 × dz (bPrev + bi)/2
      mz += dz * (zPrev * (bPrev + bi) + (dz * (bPrev + 2 * bi)) / 3);
      bMax = Math.max(bMax, bi);
      zPrev = zi;
      bPrev = bi;
    }
    if (zMax > zPrev) {
      const dz = zMax - zPrev;
      area += 2 * dz * bPrev;
      mz += 2 * dz * bPrev * (zPrev + 0.5 * dz);
    }
    return { x, area, zc: area > 0 ? mz / area : NaN, maxHalfBreadth: bMax };
  }

  /** Section area [m²] of both sides at station index j below height z (exact for the bilinear surface). */
  sectionAreaAtStation(j: number, z: number): number {
    const nSt = this.stationCount;
    if (z <= this.bottomZ) return 0;
    const hb = this.halfBreadth;
    if (z >= this.topZ) {
      const n = this.waterlineCount;
      return this.cumSection[(n - 1) * nSt + j]! + 2 * (z - this.topZ) * hb[(n - 1) * nSt + j]!;
    }
    this.interval(z);
    const i = this.ivIndex;
    const mu = this.ivMu;
    const b0 = hb[i * nSt + j]!;
    const bz = (1 - mu) * b0 + mu * hb[(i + 1) * nSt + j]!;
    return this.cumSection[i * nSt + j]! + (z - this.waterlineZ[i]!) * (b0 + bz);
  }
}

/**
 * Resolves the nulls of a table of offsets column by column (see `Hull`) and scales fractions to metres.
 * @param halfBoa BOA/2 [m].
 */
function resolveTable(table: (number | null)[][], zs: Float64Array, nSt: number, halfBoa: number): Float64Array {
  const nWl = zs.length;
  const out = new Float64Array(nWl * nSt);
  for (let j = 0; j < nSt; j++) {
    let lo = -1;
    let hi = -1;
    for (let i = 0; i < nWl; i++) {
      if (table[i]![j] !== null) {
        if (lo < 0) lo = i;
        hi = i;
      }
    }
    if (lo < 0) continue; // no hull at this station at all
    let prev = lo;
    for (let i = 0; i < nWl; i++) {
      const v = table[i]![j];
      let value: number;
      if (i < lo) value = 0;
      else if (i > hi) value = table[hi]![j] as number;
      else if (v !== null && v !== undefined) {
        value = v;
        prev = i;
      } else {
        let next = i + 1;
        while (table[next]![j] === null) next++;
        const a = table[prev]![j] as number;
        const b = table[next]![j] as number;
        const span = zs[next]! - zs[prev]!;
        value = span > 0 ? a + ((b - a) * (zs[i]! - zs[prev]!)) / span : a;
      }
      out[i * nSt + j] = value * halfBoa;
    }
  }
  return out;
}
