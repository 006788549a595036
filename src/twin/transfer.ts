/**
 * Transfer functions for the twin as `RaoTable`s, whichever motion model supplies them:
 * - the closed-form model of Jensen et al. (2004): {@link raoTableFromJensen} samples `jensenMotions` on a grid;
 * - a BEM database: `solveRaos(db, { mass })` (src/hydro/frequency.ts) already returns a RaoTable;
 * - a WAMIT `.4` file: `raoTableFromWamit4(parseWamit4(text))`; a plain RAO table file:
 *   `new RaoTable(parseRaoTable(text))` (src/io/raoTable.ts).
 */
import { RaoTable } from '../hydro/raoTable.js';
import { prepareJensenHull, type JensenHullParams, type JensenOptions } from '../motion/jensen/hull.js';
import { jensenResponseInto } from '../motion/jensen/motions.js';
import { TwinError } from './errors.js';

/** Grid of {@link raoTableFromJensen}. */
export interface JensenTableOptions extends JensenOptions {
  /** Wave periods [s], strictly ascending (default 80 periods log-spaced from 2 s to 40 s). */
  periods?: readonly number[];
  /** Wave headings β [rad], strictly ascending in [0, 2π) (default every 5°, 0 … 355°). */
  headings?: readonly number[];
}

/**
 * A one-body RaoTable (6 DOFs, ξ per metre of wave amplitude, e^{+iωt}, earth-origin phases) of the closed-form
 * model of Jensen et al. (2004) (`jensenMotions`): heave [m/m], roll and pitch [rad/m] on the period × heading grid,
 * surge, sway and yaw zero. `hullParams.speed` [m/s] is part of the model (the RAOs are those at that speed, as a
 * function of the wave frequency ω); the table is interpolated linearly between grid points like any BEM table.
 * @throws TwinError `twin.invalid-input` for an empty or unsorted grid; JensenInputError for bad hull parameters
 */
export function raoTableFromJensen(hullParams: Readonly<JensenHullParams>, options: JensenTableOptions = {}): RaoTable {
  const periods = options.periods ?? Array.from({ length: 80 }, (_, i) => 2 * Math.pow(20, i / 79));
  const headings = options.headings ?? Array.from({ length: 72 }, (_, i) => (i * Math.PI) / 36);
  if (periods.length === 0 || headings.length === 0) throw new TwinError('invalid-input', 'raoTableFromJensen: periods and headings must not be empty.', periods.length === 0 ? 'periods' : 'headings');
  const hull = prepareJensenHull(hullParams, options);
  const nP = periods.length;
  const nH = headings.length;
  const values = new Float64Array(nP * nH * 12);
  const buffer = new Float64Array(6);
  for (let p = 0; p < nP; p++) {
    const omega = (2 * Math.PI) / periods[p]!;
    for (let h = 0; h < nH; h++) {
      jensenResponseInto(hull, omega, headings[h]!, buffer, 0);
      const at = (p * nH + h) * 12;
      // buffer: heave, pitch, roll (re, im each); table DOFs: surge, sway, heave, roll, pitch, yaw.
      values[at + 4] = buffer[0]!;
      values[at + 5] = buffer[1]!;
      values[at + 6] = buffer[4]!;
      values[at + 7] = buffer[5]!;
      values[at + 8] = buffer[2]!;
      values[at + 9] = buffer[3]!;
    }
  }
  return new RaoTable({ periods: Float64Array.from(periods), headings: Float64Array.from(headings), dofCount: 6, values });
}
