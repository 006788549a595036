/**
 * The comparison of a solved RAO table with a reference one, shared by tests/motion/frequency.test.ts and the
 * validation page (tools/docs/validation.ts): largest relative |ξ| error and phase error [deg] over the entries
 * above 1 % of each DOF's maximum (smaller entries are numerical noise of the BEM run), with where they occur.
 */
import { cabs, carg } from '../../src/math/complex.js';
import type { RaoTable } from '../../src/hydro/raoTable.js';

const DEG = 180 / Math.PI;
const DOF_NAMES = ['surge', 'sway', 'heave', 'roll', 'pitch', 'yaw'];

/** The result of {@link compareRaos}. */
export interface RaoComparison {
  /** Largest relative amplitude error [-]. */
  amplitude: number;
  /** Largest phase error [deg]. */
  phaseDeg: number;
  /** Number of compared entries. */
  checked: number;
  /** Where the largest amplitude error is, e.g. `T = 12 s, β = 150°, roll`. */
  whereAmplitude: string;
  /** Where the largest phase error is. */
  wherePhase: string;
}

/** `heave`, or `heave 2` for the second body of a multibody table. */
export function dofLabel(dof: number, dofCount: number): string {
  const name = DOF_NAMES[dof % 6]!;
  return dofCount > 6 ? `${name} ${Math.floor(dof / 6) + 1}` : name;
}

/** Compares `solved` with `reference` (the same grid) over all headings, or those `headingFilter` accepts. */
export function compareRaos(solved: RaoTable, reference: RaoTable, headingFilter?: (heading: number) => boolean): RaoComparison {
  const result: RaoComparison = { amplitude: 0, phaseDeg: 0, checked: 0, whereAmplitude: '', wherePhase: '' };
  for (let dof = 0; dof < reference.dofCount; dof++) {
    let max = 0;
    for (let ip = 0; ip < reference.periods.length; ip++) for (let ih = 0; ih < reference.headings.length; ih++) max = Math.max(max, cabs(reference.value(ip, ih, dof)));
    for (let ip = 0; ip < reference.periods.length; ip++) {
      for (let ih = 0; ih < reference.headings.length; ih++) {
        if (headingFilter && !headingFilter(reference.headings[ih]!)) continue;
        const r = reference.value(ip, ih, dof);
        if (cabs(r) <= 0.01 * max) continue;
        const s = solved.value(ip, ih, dof);
        result.checked++;
        const where = `T = ${reference.periods[ip]} s, β = ${(reference.headings[ih]! * DEG).toFixed(0)}°, ${dofLabel(dof, reference.dofCount)}`;
        const a = Math.abs(cabs(s) - cabs(r)) / cabs(r);
        if (a > result.amplitude) {
          result.amplitude = a;
          result.whereAmplitude = where;
        }
        const d = (carg(s) - carg(r)) * DEG;
        const p = Math.abs(((d + 540) % 360) - 180);
        if (p > result.phaseDeg) {
          result.phaseDeg = p;
          result.wherePhase = where;
        }
      }
    }
  }
  return result;
}
