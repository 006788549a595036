/**
 * The join of a radiation file (added mass and damping per period) and an exciting-force file of the same run on
 * their common periods, as WAMIT and Nemoh readers need it: files of one run may print periods with different
 * precision, so periods match within 1e-5 s.
 */
import type { TransferData } from '../hydro/grid.js';
import { SortedKeys } from './text.js';

/** The coefficients of the periods both files have, in the radiation file's order. */
export interface JoinedPeriods {
  /** Periods [s] of the radiation file that the force file also has. */
  periods: Float64Array;
  /** Periods [s] of the radiation file that the force file lacks (dropped). */
  missing: number[];
  /** Per kept period: added mass and damping, row-major. */
  addedMass: Float64Array[];
  damping: Float64Array[];
  /** Excitation of the kept periods, interleaved as {@link TransferData.values}. */
  excitation: Float64Array;
}

/** Joins `radiation` and `forces` on their common periods (within 1e-5 s). */
export function joinByPeriod(radiation: { periods: Float64Array; addedMass: Float64Array[]; damping: Float64Array[] }, forces: TransferData): JoinedPeriods {
  const keys = new SortedKeys(forces.periods);
  const kept: number[] = [];
  const from: number[] = [];
  const missing: number[] = [];
  radiation.periods.forEach((period, ip) => {
    const at = keys.indexOf(period, 1e-5);
    if (at >= 0) {
      kept.push(ip);
      from.push(at);
    } else missing.push(period);
  });
  const block = forces.headings.length * forces.dofCount * 2;
  const excitation = new Float64Array(kept.length * block);
  from.forEach((at, k) => excitation.set(forces.values.subarray(at * block, (at + 1) * block), k * block));
  return {
    periods: Float64Array.from(kept, (ip) => radiation.periods[ip]!),
    missing,
    addedMass: kept.map((ip) => radiation.addedMass[ip]!),
    damping: kept.map((ip) => radiation.damping[ip]!),
    excitation,
  };
}
