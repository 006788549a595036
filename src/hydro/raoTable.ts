/**
 * Motion RAO tables: complex responses per metre of wave amplitude on a period × heading grid for 6N DOFs, their
 * interpolation (lead convention of CONVENTIONS.md: x(t) = A·Re{ξ e^{iωt}} = A|ξ| cos(ωt + arg ξ), phase relative to
 * the wave crest at the earth origin). Time histories in a regular wave are the motion model
 * `RegularWaveResponse` (src/motion/regularWaveResponse.ts).
 */
import type { Complex } from '../math/complex.js';
import { ignoreWarnings, type WarningHandler } from '../warnings.js';
import type { WamitTransferData } from './database.js';
import { waveNumber } from '../environment/waves.js';
import { defaultEnvironment } from '../environment/environment.js';
import { VesselHydroError } from '../errors.js';
import { bracketIndex } from '../math/interpolate.js';
import { axisIndex, type AxisLookupOptions } from './axes.js';
import { dofIndex, resolveDof, type DofKey, type DofName } from './dofs.js';

/** Grid data a table is built from; the shape of `parseWamit4`'s result and of the plain RAO table reader. */
export type RaoData = WamitTransferData;

/** Options of {@link RaoTable}. */
export interface RaoTableOptions {
  /**
   * Origin of each body in the earth frame at rest [m], `[x, y, z]` per body (default: all at the earth origin).
   * The motion models place the bodies there by default; with `phaseReference: 'body-origin'` they also convert the phases.
   */
  bodyOrigins?: readonly (readonly number[])[];
  /**
   * What the phases of `data` are relative to: `earth-origin` (default; WAMIT, Capytaine, and the files in data/)
   * or `body-origin` (each body's motions relative to the wave crest at its own origin, as some codes write for
   * separate runs). `body-origin` phases are converted once on construction: ξ_earth = ξ_body·e^{−ik(x_b cos β + y_b sin β)}.
   */
  phaseReference?: 'earth-origin' | 'body-origin';
  /** Gravity [m/s²] for the wave number of the `body-origin` conversion; default `defaultEnvironment.g` (9.81). */
  g?: number;
  /** Water depth [m] for the wave number of the `body-origin` conversion; default Infinity (deep water). */
  depth?: number;
  /**
   * Receives `rao.period-extrapolated` (once per table and side), `rao.heading-gap` and
   * `rao.heading-looks-like-degrees` (once per table each).
   */
  onWarning?: WarningHandler;
}

const TWO_PI = 2 * Math.PI;

/**
 * Complex motion RAOs ξ [m/m for translations, rad/m for rotations] over periods × headings × 6N DOFs, e^{+iωt},
 * phases relative to the incident wave at the earth origin. Interpolation is linear in ω and in heading
 * (with wrap-around at 0/2π) on (Re, Im), constant outside the period range.
 *
 * Axes (STYLE.md rule 9): values are period (`periods` [s], `omegas` [rad/s]) × heading (`headings` [rad]) × DOF
 * (`dofIndex('heave', body)`); look up by index (`value(i, h, dof)`) or by value and name
 * (`valueAt(T, β, 'heave')`, `periodIndex(T)`, `headingIndex(β)`).
 */
export class RaoTable {
  /** Wave periods [s], ascending. */
  readonly periods: Float64Array;
  /** Wave propagation directions β [rad], ascending. */
  readonly headings: Float64Array;
  /** 6N. */
  readonly dofCount: number;
  /** Body origins in the earth frame [m] (one `[x, y, z]` per body). */
  readonly bodyOrigins: readonly (readonly [number, number, number])[];
  private readonly values: Float64Array;
  /** Frequencies ω ascending and, for each, its period index. */
  private readonly omegaAscending: Float64Array;
  private readonly periodOfOmega: Int32Array;
  /** Headings reduced to [0, 2π), deduplicated, ascending, and for each the heading index. */
  private readonly wrappedHeadings: Float64Array;
  private readonly headingOfWrapped: Int32Array;
  private readonly onWarning: WarningHandler;
  private warnedLow = false;
  private warnedHigh = false;
  private warnedGap = false;
  private warnedDegrees = false;
  private readonly largestHeadingGapOk: number;
  private readonly scratch: Float64Array;

  /** Copies the table (periods [s] and headings [rad] strictly ascending, 6N DOFs); throws VesselHydroError (`rao.invalid-data`) for a DOF count that is not a multiple of 6, wrong sizes or unsorted axes. */
  constructor(data: RaoData, options: RaoTableOptions = {}) {
    const { periods, headings, dofCount: n } = data;
    if (!(n > 0 && n % 6 === 0)) throw new VesselHydroError('rao.invalid-data', `RaoTable: dofCount must be a positive multiple of 6, got ${n}.`, { field: 'dofCount' });
    if (periods.length === 0 || headings.length === 0) throw new VesselHydroError('rao.invalid-data', 'RaoTable: needs at least one period and one heading.', { field: 'periods' });
    if (data.values.length !== periods.length * headings.length * n * 2) throw new VesselHydroError('rao.invalid-data', `RaoTable: values must hold ${periods.length}×${headings.length}×${n} complex numbers.`, { field: 'values' });
    for (let i = 1; i < periods.length; i++) if (!(periods[i]! > periods[i - 1]!)) throw new VesselHydroError('rao.invalid-data', 'RaoTable: periods must be strictly ascending.', { field: 'periods' });
    for (let i = 1; i < headings.length; i++) if (!(headings[i]! > headings[i - 1]!)) throw new VesselHydroError('rao.invalid-data', 'RaoTable: headings must be strictly ascending.', { field: 'headings' });
    const bodies = n / 6;
    const origins = options.bodyOrigins ?? [];
    if (origins.length !== 0 && origins.length !== bodies) throw new VesselHydroError('rao.invalid-option', `RaoTable: bodyOrigins has ${origins.length} entries for ${bodies} bodies.`, { field: 'bodyOrigins' });
    this.bodyOrigins = Array.from({ length: bodies }, (_, b) => {
      const o = origins[b] ?? [0, 0, 0];
      return [o[0] ?? 0, o[1] ?? 0, o[2] ?? 0] as [number, number, number];
    });
    this.periods = Float64Array.from(periods);
    this.headings = Float64Array.from(headings);
    this.dofCount = n;
    this.values = Float64Array.from(data.values);
    this.onWarning = options.onWarning ?? ignoreWarnings;
    if (options.phaseReference === 'body-origin') this.referToEarthOrigin(options.g ?? defaultEnvironment.g, options.depth ?? defaultEnvironment.depth);

    const nP = periods.length;
    this.omegaAscending = new Float64Array(nP);
    this.periodOfOmega = new Int32Array(nP);
    for (let k = 0; k < nP; k++) {
      this.omegaAscending[k] = TWO_PI / periods[nP - 1 - k]!;
      this.periodOfOmega[k] = nP - 1 - k;
    }
    const wrapped: { h: number; index: number }[] = [];
    headings.forEach((h, index) => {
      const w = ((h % TWO_PI) + TWO_PI) % TWO_PI;
      if (!wrapped.some((e) => Math.abs(e.h - w) < 1e-9 || Math.abs(Math.abs(e.h - w) - TWO_PI) < 1e-9)) wrapped.push({ h: w, index });
    });
    wrapped.sort((a, b) => a.h - b.h);
    this.wrappedHeadings = Float64Array.from(wrapped, (e) => e.h);
    this.headingOfWrapped = Int32Array.from(wrapped, (e) => e.index);
    let largestInterior = 0;
    for (let k = 1; k < wrapped.length; k++) largestInterior = Math.max(largestInterior, wrapped[k]!.h - wrapped[k - 1]!.h);
    // Bridging a gap much wider than the table's own spacing (a sector table such as 150–210°) is a guess.
    this.largestHeadingGapOk = Math.max(largestInterior * 1.5, Math.PI / 2);
    this.scratch = new Float64Array(2 * n);
  }

  /** Circular frequencies ω = 2π/T [rad/s], in the order of {@link periods} (so descending). */
  get omegas(): Float64Array {
    return Float64Array.from(this.periods, (period) => TWO_PI / period);
  }

  /** Number of bodies N (dofCount / 6). */
  get bodyCount(): number {
    return this.dofCount / 6;
  }

  /** The axes of the values, in index order: period × heading × DOF. */
  get axes(): readonly ['period', 'heading', 'dof'] {
    return ['period', 'heading', 'dof'];
  }

  /**
   * Index of wave period `period` [s] in {@link periods} (relative tolerance, default 1e-6).
   * @throws VesselHydroError `hydro.value-not-found` naming the nearest periods
   */
  periodIndex(period: number, options?: AxisLookupOptions): number {
    return axisIndex(this.periods, period, 'relative', { owner: 'RaoTable.periodIndex', field: 'period', unit: 's' }, options);
  }

  /**
   * Index of circular frequency `omega` [rad/s] on the period axis (relative tolerance, default 1e-6).
   * @throws VesselHydroError `hydro.value-not-found` naming the nearest frequencies
   */
  omegaIndex(omega: number, options?: AxisLookupOptions): number {
    return axisIndex(this.omegas, omega, 'relative', { owner: 'RaoTable.omegaIndex', field: 'omega', unit: 'rad/s' }, options);
  }

  /**
   * Index of heading `heading` [rad] (compared modulo 2π) in {@link headings} (absolute tolerance, default 1e-6 rad).
   * @throws VesselHydroError `hydro.value-not-found` naming the nearest headings (in degrees)
   */
  headingIndex(heading: number, options?: AxisLookupOptions): number {
    return axisIndex(this.headings, heading, 'heading', { owner: 'RaoTable.headingIndex', field: 'heading', unit: '°', scale: 180 / Math.PI }, options);
  }

  /** 0-based index of DOF `name` of body `body` (0-based) in this table's 6N DOFs; throws for a body ≥ N. */
  dofIndex(name: DofName, body = 0): number {
    return dofIndex(name, body, this.bodyCount);
  }

  /**
   * ξ at the grid period `period` [s] and heading `heading` [rad] for `dof` (index, name of body 0, or
   * `{ name, body }`), as a new Complex [m/m or rad/m]; no interpolation (see {@link interpolate}).
   * @throws VesselHydroError when the period or heading is not on the grid or the DOF is unknown
   */
  valueAt(period: number, heading: number, dof: DofKey, options?: { period?: AxisLookupOptions; heading?: AxisLookupOptions }): Complex {
    return this.value(this.periodIndex(period, options?.period), this.headingIndex(heading, options?.heading), resolveDof(dof, this.dofCount, 'RaoTable.valueAt'));
  }

  /** ξ at grid point (iPeriod, iHeading) for `dof` (0-based), as a new Complex [m/m or rad/m]. */
  value(iPeriod: number, iHeading: number, dof: number): Complex {
    const at = this.offset(iPeriod, iHeading, dof);
    return { re: this.values[at]!, im: this.values[at + 1]! };
  }

  /**
   * ξ(ω, β) for one DOF, linear in ω and in heading on (Re, Im) with wrap-around at 0/2π; constant outside the
   * period range (flagged once through `onWarning`). Returns a new Complex.
   */
  interpolate(omega: number, heading: number, dof: number): Complex {
    if (!(Number.isInteger(dof) && dof >= 0 && dof < this.dofCount)) throw new VesselHydroError('hydro.index-out-of-range', `RaoTable.interpolate: dof ${dof} outside 0..${this.dofCount - 1}.`, { field: 'dof' });
    this.interpolateAllInto(omega, heading, this.scratch);
    return { re: this.scratch[2 * dof]!, im: this.scratch[2 * dof + 1]! };
  }

  /**
   * ξ(ω, β) of every DOF written into `out` as interleaved (re, im), length 2·dofCount. Allocates nothing.
   * @returns out
   */
  interpolateAllInto(omega: number, heading: number, out: Float64Array): Float64Array {
    const n = this.dofCount;
    if (!(omega > 0) || !Number.isFinite(heading)) throw new VesselHydroError('rao.invalid-argument', `RaoTable: omega must be positive [rad/s] and heading finite [rad], got ${omega}, ${heading}.`, { field: omega > 0 ? 'heading' : 'omega' });
    // Frequency bracket.
    const ws = this.omegaAscending;
    const nW = ws.length;
    let w0 = 0;
    let w1 = 0;
    let tw = 0;
    if (omega <= ws[0]!) {
      if (omega < ws[0]! * (1 - 1e-12) && !this.warnedLow) {
        this.warnedLow = true;
        this.onWarning({ code: 'rao.period-extrapolated', message: `RaoTable: wave period ${(TWO_PI / omega).toFixed(3)} s is longer than the table's longest period ${this.periods[this.periods.length - 1]} s; the RAO at that period is used (constant extrapolation). Extend the BEM run to longer periods.` });
      }
    } else if (omega >= ws[nW - 1]!) {
      w0 = w1 = nW - 1;
      if (omega > ws[nW - 1]! * (1 + 1e-12) && !this.warnedHigh) {
        this.warnedHigh = true;
        this.onWarning({ code: 'rao.period-extrapolated', message: `RaoTable: wave period ${(TWO_PI / omega).toFixed(3)} s is shorter than the table's shortest period ${this.periods[0]} s; the RAO at that period is used (constant extrapolation). Extend the BEM run to shorter periods.` });
      }
    } else {
      w0 = bracketIndex(ws, omega);
      w1 = w0 + 1;
      tw = (omega - ws[w0]!) / (ws[w1]! - ws[w0]!);
    }
    if (Math.abs(heading) > 2 * TWO_PI && !this.warnedDegrees) {
      this.warnedDegrees = true;
      this.onWarning({ code: 'rao.heading-looks-like-degrees', message: `RaoTable: heading ${heading} is larger than 4π; headings are in rad — convert degrees with × π/180.` });
    }
    // Heading bracket on the circle.
    const hs = this.wrappedHeadings;
    const nHw = hs.length;
    const h = ((heading % TWO_PI) + TWO_PI) % TWO_PI;
    let h0 = 0;
    let h1 = 0;
    let th = 0;
    if (nHw > 1) {
      let gap: number;
      if (h < hs[0]! || h >= hs[nHw - 1]!) {
        h0 = nHw - 1;
        h1 = 0;
        gap = hs[0]! + TWO_PI - hs[nHw - 1]!;
        const from = h >= hs[nHw - 1]! ? h - hs[nHw - 1]! : h + TWO_PI - hs[nHw - 1]!;
        th = from / gap;
      } else {
        h0 = bracketIndex(hs, h);
        h1 = h0 + 1;
        gap = hs[h1]! - hs[h0]!;
        th = (h - hs[h0]!) / gap;
      }
      if (gap > this.largestHeadingGapOk && th > 1e-12 && th < 1 - 1e-12 && !this.warnedGap) {
        this.warnedGap = true;
        this.onWarning({ code: 'rao.heading-gap', message: `RaoTable: heading ${((heading * 180) / Math.PI).toFixed(1)}° lies in a ${((gap * 180) / Math.PI).toFixed(0)}° gap between the table's headings; the RAO is interpolated across it and may be meaningless. Run the BEM code for that heading.` });
      }
    } else if (!this.warnedGap) {
      // One heading only (WEC-Sim and HAMS examples often have one): its RAO is used for every heading.
      const d = Math.abs(h - hs[0]!);
      if (Math.min(d, TWO_PI - d) > 1e-9) {
        this.warnedGap = true;
        this.onWarning({ code: 'rao.heading-gap', message: `RaoTable: the table has a single heading ${((hs[0]! * 180) / Math.PI).toFixed(1)}°, so its RAO is used for the requested ${((heading * 180) / Math.PI).toFixed(1)}°. Run the BEM code for that heading.` });
      }
    }
    const p0 = this.periodOfOmega[w0]!;
    const p1 = this.periodOfOmega[w1]!;
    const i0 = this.headingOfWrapped[h0]!;
    const i1 = this.headingOfWrapped[h1]!;
    const nH = this.headings.length;
    const a00 = 2 * (p0 * nH + i0) * n;
    const a01 = 2 * (p0 * nH + i1) * n;
    const a10 = 2 * (p1 * nH + i0) * n;
    const a11 = 2 * (p1 * nH + i1) * n;
    const c00 = (1 - tw) * (1 - th);
    const c01 = (1 - tw) * th;
    const c10 = tw * (1 - th);
    const c11 = tw * th;
    const v = this.values;
    for (let k = 0; k < 2 * n; k++) out[k] = c00 * v[a00 + k]! + c01 * v[a01 + k]! + c10 * v[a10 + k]! + c11 * v[a11 + k]!;
    return out;
  }

  /**
   * Interleaved (re, im) values, index 2·((iPeriod·nHeadings + iHeading)·dofCount + dof) (no copy).
   * @internal
   */
  interleaved(): Float64Array {
    return this.values;
  }

  private offset(iPeriod: number, iHeading: number, dof: number): number {
    if (!(Number.isInteger(iPeriod) && iPeriod >= 0 && iPeriod < this.periods.length)) throw new VesselHydroError('hydro.index-out-of-range', `RaoTable: period index ${iPeriod} outside 0..${this.periods.length - 1}.`, { field: 'iPeriod' });
    if (!(Number.isInteger(iHeading) && iHeading >= 0 && iHeading < this.headings.length)) throw new VesselHydroError('hydro.index-out-of-range', `RaoTable: heading index ${iHeading} outside 0..${this.headings.length - 1}.`, { field: 'iHeading' });
    if (!(Number.isInteger(dof) && dof >= 0 && dof < this.dofCount)) throw new VesselHydroError('hydro.index-out-of-range', `RaoTable: dof ${dof} outside 0..${this.dofCount - 1}.`, { field: 'dof' });
    return 2 * ((iPeriod * this.headings.length + iHeading) * this.dofCount + dof);
  }

  private referToEarthOrigin(g: number, depth: number): void {
    const n = this.dofCount;
    const nH = this.headings.length;
    for (let ip = 0; ip < this.periods.length; ip++) {
      const k = waveNumber(TWO_PI / this.periods[ip]!, depth, g);
      for (let ih = 0; ih < nH; ih++) {
        const beta = this.headings[ih]!;
        for (let b = 0; b < n / 6; b++) {
          const [x, y] = this.bodyOrigins[b]!;
          // Wave at the body origin lags the earth-origin wave by k(x cos β + y sin β).
          const lag = k * (x * Math.cos(beta) + y * Math.sin(beta));
          const cr = Math.cos(lag);
          const ci = -Math.sin(lag);
          for (let d = 0; d < 6; d++) {
            const at = 2 * ((ip * nH + ih) * n + 6 * b + d);
            const re = this.values[at]!;
            const im = this.values[at + 1]!;
            this.values[at] = re * cr - im * ci;
            this.values[at + 1] = re * ci + im * cr;
          }
        }
      }
    }
  }
}

/** Builds a {@link RaoTable} from a parsed WAMIT `.4` file (`parseWamit4`). */
export function raoTableFromWamit4(parsed: RaoData, options?: RaoTableOptions): RaoTable {
  return new RaoTable(parsed, options);
}
