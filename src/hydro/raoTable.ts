/**
 * Motion RAO tables: complex responses per metre of wave amplitude on a period × heading grid for 6N DOFs, their
 * interpolation (lead convention of CONVENTIONS.md: x(t) = A·Re{ξ e^{iωt}} = A|ξ| cos(ωt + arg ξ), phase relative to
 * the wave crest at the earth origin). Time histories in a regular wave are the motion model
 * `RegularWaveResponse` (src/motion/rao/regularWaveResponse.ts).
 */
import type { Complex } from '../math/complex.js';
import type { WarningHandler } from '../warnings.js';
import { waveNumber } from '../environment/waves.js';
import { defaultEnvironment } from '../environment/environment.js';
import { VesselHydroError } from '../errors.js';
import { TransferGrid, type AxisLookupOptions, type TransferData } from './grid.js';
import { resolveDof, type DofKey } from './dofs.js';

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
 * phases relative to the incident wave at the earth origin. Interpolation follows the grid's one rule
 * (src/hydro/grid.ts): linear in ω and in heading (with wrap-around at 0/2π) on (Re, Im), constant outside the
 * period range.
 *
 * Axes (STYLE.md rule 9): values are period (`periods` [s], `omegas` [rad/s]) × heading (`headings` [rad]) × DOF
 * (`dofIndex('heave', body)`); look up by index (`value(i, h, dof)`) or by value and name
 * (`valueAt(T, β, 'heave')`, `periodIndex(T)`, `headingIndex(β)`).
 */
export class RaoTable extends TransferGrid {
  /** Body origins in the earth frame [m] (one `[x, y, z]` per body). */
  readonly bodyOrigins: readonly (readonly [number, number, number])[];
  private readonly values: Float64Array;
  private readonly scratch: Float64Array;

  /** Copies the table (periods [s] and headings [rad] strictly ascending, 6N DOFs); throws VesselHydroError (`rao.invalid-data`) for a DOF count that is not a multiple of 6, wrong sizes or unsorted axes. */
  constructor(data: TransferData, options: RaoTableOptions = {}) {
    const { periods, headings, dofCount: n } = data;
    if (!(n > 0 && n % 6 === 0)) throw new VesselHydroError('rao.invalid-data', `RaoTable: dofCount must be a positive multiple of 6, got ${n}.`, { field: 'dofCount' });
    if (periods.length === 0 || headings.length === 0) throw new VesselHydroError('rao.invalid-data', 'RaoTable: needs at least one period and one heading.', { field: 'periods' });
    if (data.values.length !== periods.length * headings.length * n * 2) throw new VesselHydroError('rao.invalid-data', `RaoTable: values must hold ${periods.length}×${headings.length}×${n} complex numbers.`, { field: 'values' });
    for (let i = 1; i < periods.length; i++) if (!(periods[i]! > periods[i - 1]!)) throw new VesselHydroError('rao.invalid-data', 'RaoTable: periods must be strictly ascending.', { field: 'periods' });
    for (let i = 1; i < headings.length; i++) if (!(headings[i]! > headings[i - 1]!)) throw new VesselHydroError('rao.invalid-data', 'RaoTable: headings must be strictly ascending.', { field: 'headings' });
    const bodies = n / 6;
    const origins = options.bodyOrigins ?? [];
    if (origins.length !== 0 && origins.length !== bodies) throw new VesselHydroError('rao.invalid-option', `RaoTable: bodyOrigins has ${origins.length} entries for ${bodies} bodies.`, { field: 'bodyOrigins' });
    super({ periods: Float64Array.from(periods), headings: Float64Array.from(headings), dofCount: n }, { owner: 'RaoTable', code: 'rao', quantity: 'RAO', ...(options.onWarning && { onWarning: options.onWarning }) });
    this.bodyOrigins = Array.from({ length: bodies }, (_, b) => {
      const o = origins[b] ?? [0, 0, 0];
      return [o[0] ?? 0, o[1] ?? 0, o[2] ?? 0] as [number, number, number];
    });
    this.values = Float64Array.from(data.values);
    if (options.phaseReference === 'body-origin') this.referToEarthOrigin(options.g ?? defaultEnvironment.g, options.depth ?? defaultEnvironment.depth);
    this.scratch = new Float64Array(2 * n);
  }

  /** The axes of the values, in index order: period × heading × DOF. */
  get axes(): readonly ['period', 'heading', 'dof'] {
    return ['period', 'heading', 'dof'];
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
   * ξ(ω, β) of every DOF written into `out` as interleaved (re, im), length 2·dofCount, by the grid's rule
   * (src/hydro/grid.ts; warnings once per table through `onWarning`). Allocates nothing.
   * @returns out
   * @throws VesselHydroError `rao.invalid-argument` for ω ≤ 0 or a non-finite heading
   */
  interpolateAllInto(omega: number, heading: number, out: Float64Array): Float64Array {
    if (!(omega > 0) || !Number.isFinite(heading)) throw new VesselHydroError('rao.invalid-argument', `RaoTable: omega must be positive [rad/s] and heading finite [rad], got ${omega}, ${heading}.`, { field: omega > 0 ? 'heading' : 'omega' });
    return this.interpolateInto(this.values, omega, heading, out);
  }

  /**
   * Interleaved (re, im) values, index 2·((iPeriod·nHeadings + iHeading)·dofCount + dof) (no copy).
   * @internal
   */
  interleaved(): Float64Array {
    return this.values;
  }

  private offset(iPeriod: number, iHeading: number, dof: number): number {
    const base = this.gridOffset(iPeriod, iHeading, 2 * this.dofCount);
    if (!(Number.isInteger(dof) && dof >= 0 && dof < this.dofCount)) throw new VesselHydroError('hydro.index-out-of-range', `RaoTable: dof ${dof} outside 0..${this.dofCount - 1}.`, { field: 'dof' });
    return base + 2 * dof;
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
export function raoTableFromWamit4(parsed: TransferData, options?: RaoTableOptions): RaoTable {
  return new RaoTable(parsed, options);
}
