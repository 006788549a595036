/**
 * The labelled transfer grid: the period (or ω) × heading × DOF axes that hydrodynamic coefficients and RAOs are
 * tabulated on, with lookup by index and by value and the one interpolation rule of the library. `HydroDatabase` and
 * `RaoTable` are grids with values; the Cummins excitation and the mean drift interpolate on a grid of their own.
 *
 * Interpolation rule ({@link TransferGrid.interpolateInto}), on each stored real number (so on Re and Im):
 * - ω inside the tabulated range: linear in ω between the two neighbouring periods;
 * - ω outside it: the end value is held (constant extrapolation), reported once per grid and side through
 *   `onWarning` (`<code>.period-extrapolated`). A quantity known to vanish at ω = 0 (`zeroFrequency: 'zero'`, the
 *   mean drift) instead falls linearly from the longest tabulated period to 0 at ω = 0, without a warning; ω ≤ 0 is
 *   that limit (0 for such a quantity, the held longest-period value otherwise);
 * - heading: periodic in 2π, linear between the two neighbouring grid headings on the circle, across 0/2π too; a
 *   heading in a gap much wider than the grid's own spacing (a sector table) is reported once
 *   (`<code>.heading-gap`), a single-heading grid uses its only heading for every direction (reported once), and a
 *   heading beyond ±4π is reported once as probably in degrees (`<code>.heading-looks-like-degrees`).
 */
import { VesselHydroError } from '../errors.js';
import { wrapAngle } from '../math/angle.js';
import { bracketIndex } from '../math/interpolate.js';
import { ignoreWarnings, type WarningHandler } from '../warnings.js';
import { dofIndex, type DofName } from './dofs.js';

const TWO_PI = 2 * Math.PI;

/**
 * Complex transfer functions on a period × heading grid, per metre of wave amplitude: exciting forces [N/m, N·m/m]
 * or motion RAOs [m/m, rad/m], whatever file or solver they came from.
 */
export interface TransferData {
  /** Wave periods [s], ascending. */
  periods: Float64Array;
  /** Wave propagation directions β [rad], ascending as found (not necessarily a regular grid). */
  headings: Float64Array;
  /** 6N. */
  dofCount: number;
  /** Interleaved (re, im) at index 2·((iPeriod·nHeadings + iHeading)·dofCount + dof). Missing rows are zero. */
  values: Float64Array;
}

/** Options of the lookups by value (`periodIndex`, `omegaIndex`, `headingIndex`). */
export interface AxisLookupOptions {
  /**
   * Largest accepted difference between the requested and the grid value: relative for periods and frequencies
   * (default 1e-6, so values printed with six digits match), absolute in rad for headings (default 1e-6 rad).
   */
  tolerance?: number;
}

/** Options of a {@link TransferGrid}: who owns it (for messages), what it holds, and where warnings go. */
export interface TransferGridOptions {
  /** Name in messages, e.g. `RaoTable`, `HydroDatabase`, `CumminsModel`; default `TransferGrid`. */
  owner?: string;
  /** Prefix of the warning codes, e.g. `rao` for `rao.period-extrapolated`; default `grid`. */
  code?: string;
  /** What the values are, in warning messages (`RAO`, `excitation`, `mean drift`); default `value`. */
  quantity?: string;
  /** Limit at ω = 0: `hold` (default) keeps the longest-period value, `zero` falls linearly to 0 (mean drift). */
  zeroFrequency?: 'hold' | 'zero';
  /** Receives the extrapolation and heading warnings of {@link TransferGrid.interpolateInto}, each once per grid. */
  onWarning?: WarningHandler;
}

/** Signed difference a − b of two headings [rad], reduced to (−π, π]. */
function headingDifference(a: number, b: number): number {
  let d = (a - b) % TWO_PI;
  if (d > Math.PI) d -= TWO_PI;
  else if (d <= -Math.PI) d += TWO_PI;
  return d;
}

const degrees = (radians: number): string => ((radians * 180) / Math.PI).toFixed(1);

/**
 * Index of `value` in `axis`: relative tolerance for `kind` `relative`, absolute on the circle (mod 2π) for
 * `heading`. The closest grid value within tolerance wins.
 * @throws VesselHydroError `hydro.value-not-found` (field `field`) naming the nearest grid values, in `unit`
 */
function axisIndex(axis: ArrayLike<number>, value: number, kind: 'relative' | 'heading', what: { owner: string; field: string; unit: string; scale?: number }, options: AxisLookupOptions = {}): number {
  const tolerance = options.tolerance ?? 1e-6;
  if (!Number.isFinite(value)) throw new VesselHydroError('hydro.value-not-found', `${what.owner}: ${what.field} must be a finite number, got ${value}.`, { field: what.field });
  const distance = (v: number): number => (kind === 'heading' ? Math.abs(headingDifference(v, value)) : Math.abs(v - value));
  let best = -1;
  let bestDistance = Infinity;
  for (let i = 0; i < axis.length; i++) {
    const d = distance(axis[i]!);
    if (d < bestDistance) {
      bestDistance = d;
      best = i;
    }
  }
  const allowed = kind === 'heading' ? tolerance : tolerance * Math.abs(value);
  if (best >= 0 && bestDistance <= allowed) return best;
  const scale = what.scale ?? 1;
  const nearest = Array.from(axis, (v, i) => ({ v, i, d: distance(v) }))
    .sort((a, b) => a.d - b.d)
    .slice(0, 2)
    .sort((a, b) => a.i - b.i)
    .map((e) => `${Number((e.v * scale).toPrecision(6))} ${what.unit} (index ${e.i})`);
  throw new VesselHydroError('hydro.value-not-found', `${what.owner}: ${what.field} ${Number((value * scale).toPrecision(6))} ${what.unit} is not on the grid; the nearest are ${nearest.join(' and ')}. Interpolate, or pick a grid value.`, { field: what.field });
}

/**
 * Period × heading × DOF axes of tabulated transfer functions (STYLE.md rule 9): `periods` [s] ascending (`omegas`
 * [rad/s] in the same order, so descending), `headings` β [rad], 6N DOFs (`dofIndex('heave', body)`); lookup by value
 * (`periodIndex(T)`, `omegaIndex(ω)`, `headingIndex(β)`) and the library's one interpolation rule
 * ({@link interpolateInto}, module comment). Keeps the arrays it is given (not copied).
 */
export class TransferGrid {
  /** Wave periods [s], ascending. */
  readonly periods: Float64Array;
  /** Circular frequencies ω = 2π/T [rad/s], in the order of {@link periods} (so descending). */
  readonly omegas: Float64Array;
  /** Wave propagation directions β [rad], ascending. */
  readonly headings: Float64Array;
  /** 6N. */
  readonly dofCount: number;
  /** Name in messages. */
  protected readonly owner: string;
  private readonly code: string;
  private readonly quantity: string;
  private readonly vanishesAtZero: boolean;
  private readonly onWarning: WarningHandler;
  /** Frequencies ω ascending and, for each, its period index. */
  private readonly omegaAscending: Float64Array;
  private readonly periodOfOmega: Int32Array;
  /** Headings reduced to [0, 2π), deduplicated, ascending, and for each the heading index. */
  private readonly wrappedHeadings: Float64Array;
  private readonly headingOfWrapped: Int32Array;
  private readonly largestHeadingGapOk: number;
  private warnedLow = false;
  private warnedHigh = false;
  private warnedGap = false;
  private warnedDegrees = false;

  /** A grid on `axes` (kept, not copied; periods ascending); see {@link TransferGridOptions}. */
  constructor(axes: { periods: Float64Array; headings: Float64Array; dofCount: number }, options: TransferGridOptions = {}) {
    this.periods = axes.periods;
    this.headings = axes.headings;
    this.dofCount = axes.dofCount;
    this.omegas = Float64Array.from(axes.periods, (period) => TWO_PI / period);
    this.owner = options.owner ?? 'TransferGrid';
    this.code = options.code ?? 'grid';
    this.quantity = options.quantity ?? 'value';
    this.vanishesAtZero = options.zeroFrequency === 'zero';
    this.onWarning = options.onWarning ?? ignoreWarnings;
    const nP = axes.periods.length;
    this.omegaAscending = Float64Array.from({ length: nP }, (_, k) => this.omegas[nP - 1 - k]!);
    this.periodOfOmega = Int32Array.from({ length: nP }, (_, k) => nP - 1 - k);
    const wrapped: { h: number; index: number }[] = [];
    axes.headings.forEach((heading, index) => {
      const h = wrapAngle(heading);
      if (!wrapped.some((e) => Math.abs(headingDifference(e.h, h)) < 1e-9)) wrapped.push({ h, index });
    });
    wrapped.sort((a, b) => a.h - b.h);
    this.wrappedHeadings = Float64Array.from(wrapped, (e) => e.h);
    this.headingOfWrapped = Int32Array.from(wrapped, (e) => e.index);
    let largestInterior = 0;
    for (let k = 1; k < wrapped.length; k++) largestInterior = Math.max(largestInterior, wrapped[k]!.h - wrapped[k - 1]!.h);
    // Bridging a gap much wider than the grid's own spacing (a sector table such as 150–210°) is a guess.
    this.largestHeadingGapOk = Math.max(largestInterior * 1.5, Math.PI / 2);
  }

  /** Number of bodies N (dofCount / 6). */
  get bodyCount(): number {
    return this.dofCount / 6;
  }

  /**
   * Index of wave period `period` [s] in {@link periods} (relative tolerance, default 1e-6).
   * @throws VesselHydroError `hydro.value-not-found` naming the nearest periods
   */
  periodIndex(period: number, options?: AxisLookupOptions): number {
    return axisIndex(this.periods, period, 'relative', { owner: `${this.owner}.periodIndex`, field: 'period', unit: 's' }, options);
  }

  /**
   * Index of circular frequency `omega` [rad/s] on the period axis (relative tolerance, default 1e-6).
   * @throws VesselHydroError `hydro.value-not-found` naming the nearest frequencies
   */
  omegaIndex(omega: number, options?: AxisLookupOptions): number {
    return axisIndex(this.omegas, omega, 'relative', { owner: `${this.owner}.omegaIndex`, field: 'omega', unit: 'rad/s' }, options);
  }

  /**
   * Index of heading `heading` [rad] (propagation direction β, compared modulo 2π) in {@link headings}
   * (absolute tolerance, default 1e-6 rad).
   * @throws VesselHydroError `hydro.value-not-found` naming the nearest headings (in degrees)
   */
  headingIndex(heading: number, options?: AxisLookupOptions): number {
    return axisIndex(this.headings, heading, 'heading', { owner: `${this.owner}.headingIndex`, field: 'heading', unit: '°', scale: 180 / Math.PI }, options);
  }

  /** 0-based index of DOF `name` of body `body` (0-based) in the grid's 6N DOFs; throws for a body ≥ N. */
  dofIndex(name: DofName, body = 0): number {
    return dofIndex(name, body, this.bodyCount);
  }

  /**
   * Index in a grid-ordered array of `width` numbers per grid point of the first number at (iPeriod, iHeading):
   * (iPeriod·nHeadings + iHeading)·width.
   * @throws VesselHydroError `hydro.index-out-of-range` for an index off the grid
   */
  gridOffset(iPeriod: number, iHeading: number, width: number): number {
    if (!(Number.isInteger(iPeriod) && iPeriod >= 0 && iPeriod < this.periods.length)) throw new VesselHydroError('hydro.index-out-of-range', `${this.owner}: period index ${iPeriod} outside 0..${this.periods.length - 1}.`, { field: 'iPeriod' });
    if (!(Number.isInteger(iHeading) && iHeading >= 0 && iHeading < this.headings.length)) throw new VesselHydroError('hydro.index-out-of-range', `${this.owner}: heading index ${iHeading} outside 0..${this.headings.length - 1}.`, { field: 'iHeading' });
    return (iPeriod * this.headings.length + iHeading) * width;
  }

  /**
   * Values at frequency `omega` [rad/s] and heading `heading` [rad] by the rule of the module comment, from `values`
   * laid out grid point after grid point (period-major, then heading) with `width` = values.length / (nPeriods ·
   * nHeadings) numbers each (e.g. interleaved (re, im) of 6N DOFs), into `out` (length ≥ width). Allocates nothing.
   * @returns out
   * @throws VesselHydroError `grid.invalid-argument` for a non-finite ω or heading
   */
  interpolateInto(values: ArrayLike<number>, omega: number, heading: number, out: Float64Array): Float64Array {
    if (!Number.isFinite(omega) || !Number.isFinite(heading)) throw new VesselHydroError('grid.invalid-argument', `${this.owner}: omega [rad/s] and heading [rad] must be finite, got ${omega}, ${heading}.`, { field: Number.isFinite(omega) ? 'heading' : 'omega' });
    const nH = this.headings.length;
    const width = (values.length / (this.periods.length * nH)) | 0; // an integer, so the indices below stay small integers
    // Frequency bracket: periods p0, p1 with weights.
    const ws = this.omegaAscending;
    const nW = ws.length;
    let w0 = 0;
    let w1 = 0;
    let tw = 0;
    let scale = 1;
    if (omega <= ws[0]!) {
      if (this.vanishesAtZero) scale = omega > 0 ? omega / ws[0]! : 0;
      else if (!this.warnedLow && omega < ws[0]! * (1 - 1e-12)) this.warnPeriod(omega, 'long');
    } else if (omega >= ws[nW - 1]!) {
      w0 = w1 = nW - 1;
      if (!this.warnedHigh && omega > ws[nW - 1]! * (1 + 1e-12)) this.warnPeriod(omega, 'short');
    } else {
      w0 = bracketIndex(ws, omega);
      w1 = w0 + 1;
      tw = (omega - ws[w0]!) / (ws[w1]! - ws[w0]!);
    }
    // Heading bracket on the circle: wrapped headings h0, h1 with fraction th.
    const hs = this.wrappedHeadings;
    const nHw = hs.length;
    const h = wrapAngle(heading);
    if (!this.warnedDegrees && Math.abs(heading) > 2 * TWO_PI) this.warnDegrees(heading);
    let h0 = 0;
    let h1 = 0;
    let th = 0;
    if (nHw > 1) {
      let gap: number;
      if (h < hs[0]! || h >= hs[nHw - 1]!) {
        h0 = nHw - 1;
        gap = hs[0]! + TWO_PI - hs[nHw - 1]!;
        th = (h >= hs[nHw - 1]! ? h - hs[nHw - 1]! : h + TWO_PI - hs[nHw - 1]!) / gap;
      } else {
        h0 = bracketIndex(hs, h);
        h1 = h0 + 1;
        gap = hs[h1]! - hs[h0]!;
        th = (h - hs[h0]!) / gap;
      }
      if (!this.warnedGap && gap > this.largestHeadingGapOk && th > 1e-12 && th < 1 - 1e-12) this.warnGap(heading, gap);
    } else if (!this.warnedGap) {
      const d = Math.abs(h - hs[0]!);
      if (Math.min(d, TWO_PI - d) > 1e-9) this.warnSingleHeading(heading);
    }
    if (scale === 0) return out.fill(0, 0, width); // ω ≤ 0 of a quantity that vanishes there: exactly 0
    const p0 = this.periodOfOmega[w0]!;
    const p1 = this.periodOfOmega[w1]!;
    const i0 = this.headingOfWrapped[h0]!;
    const i1 = this.headingOfWrapped[h1]!;
    const a00 = (p0 * nH + i0) * width;
    const a01 = (p0 * nH + i1) * width;
    const a10 = (p1 * nH + i0) * width;
    const a11 = (p1 * nH + i1) * width;
    const c00 = scale * (1 - tw) * (1 - th);
    const c01 = scale * (1 - tw) * th;
    const c10 = scale * tw * (1 - th);
    const c11 = scale * tw * th;
    for (let k = 0; k < width; k++) out[k] = c00 * values[a00 + k]! + c01 * values[a01 + k]! + c10 * values[a10 + k]! + c11 * values[a11 + k]!;
    return out;
  }

  private warnPeriod(omega: number, side: 'long' | 'short'): void {
    if (side === 'long' ? this.warnedLow : this.warnedHigh) return;
    if (side === 'long') this.warnedLow = true;
    else this.warnedHigh = true;
    const end = side === 'long' ? `longest period ${this.periods[this.periods.length - 1]} s` : `shortest period ${this.periods[0]} s`;
    const than = side === 'long' ? 'longer' : 'shorter';
    this.onWarning({ code: `${this.code}.period-extrapolated`, message: `${this.owner}: wave period ${(TWO_PI / omega).toFixed(3)} s is ${than} than the table's ${end}; the ${this.quantity} at that period is used (constant extrapolation). Extend the BEM run to ${than} periods.` });
  }

  private warnDegrees(heading: number): void {
    if (this.warnedDegrees) return;
    this.warnedDegrees = true;
    this.onWarning({ code: `${this.code}.heading-looks-like-degrees`, message: `${this.owner}: heading ${heading} is larger than 4π; headings are in rad — convert degrees with × π/180.` });
  }

  private warnGap(heading: number, gap: number): void {
    if (this.warnedGap) return;
    this.warnedGap = true;
    this.onWarning({ code: `${this.code}.heading-gap`, message: `${this.owner}: heading ${degrees(heading)}° lies in a ${((gap * 180) / Math.PI).toFixed(0)}° gap between the table's headings; the ${this.quantity} is interpolated across it and may be meaningless. Run the BEM code for that heading.` });
  }

  private warnSingleHeading(heading: number): void {
    if (this.warnedGap) return;
    this.warnedGap = true;
    // One heading only (WEC-Sim and HAMS examples often have one): its values are used for every heading.
    this.onWarning({ code: `${this.code}.heading-gap`, message: `${this.owner}: the table has a single heading ${degrees(this.wrappedHeadings[0]!)}°, so its ${this.quantity} is used for the requested ${degrees(heading)}°. Run the BEM code for that heading.` });
  }
}
