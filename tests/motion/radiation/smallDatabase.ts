/**
 * A small one-body database whose radiation memory is known exactly, for the robustness and regression tests of the
 * Cummins model and its radiation fits: K(s) = c s / (s² + 2ζω₀ s + ω₀²) (one positive-real section, c ∝ the DOF's
 * added mass) on every diagonal DOF, on `periods` periods from 2 to 40 s (default 16), A(ω) = A∞ + Im K(iω)/ω,
 * diagonal restoring and mass, and a unit excitation in heave at every period; every value a plain number the tests
 * can mutate (copies, row-major).
 */
import { HydroDatabase } from '../../../src/index.js';

/** What {@link smallDatabase} returns: the arrays it was built from (to mutate) and the mass matrix of the body. */
export interface SmallDatabase {
  periods: Float64Array;
  addedMass: Float64Array[];
  damping: Float64Array[];
  excitation: Float64Array;
  restoring: Float64Array;
  infinity: Float64Array;
  mass: number[][];
}

/** Added mass at infinite frequency [kg, kg·m²] and rigid-body mass of the six DOFs. */
const INFINITY = [2e6, 4e6, 5e6, 2e8, 3e9, 3e9];
const MASS = [1e7, 1e7, 1e7, 5e8, 8e9, 8e9];
/** Natural frequencies of the restoring [rad/s]: surge and sway on soft springs. */
const NATURAL = [0.1, 0.1, 0.6, 0.4, 0.5, 0.1];

/** The arrays of the database (see the module comment). */
export function smallDatabaseData(periodCount = 16): SmallDatabase {
  const periods = Float64Array.from({ length: periodCount }, (_, k) => 2 + (38 * k) / (periodCount - 1));
  const addedMass: Float64Array[] = [];
  const damping: Float64Array[] = [];
  for (const period of periods) {
    const w = (2 * Math.PI) / period;
    const a = new Float64Array(36);
    const b = new Float64Array(36);
    for (let d = 0; d < 6; d++) {
      const c = 0.8 * INFINITY[d]!;
      const w0 = 0.9;
      const z = 0.35;
      const dr = w0 * w0 - w * w;
      const di = 2 * z * w0 * w;
      const den = dr * dr + di * di;
      b[7 * d] = (c * w * di) / den;
      a[7 * d] = INFINITY[d]! + (c * dr) / den;
    }
    addedMass.push(a);
    damping.push(b);
  }
  const restoring = new Float64Array(36);
  const infinity = new Float64Array(36);
  const mass = Array.from({ length: 6 }, () => new Array<number>(6).fill(0));
  for (let d = 0; d < 6; d++) {
    infinity[7 * d] = INFINITY[d]!;
    mass[d]![d] = MASS[d]!;
    restoring[7 * d] = (MASS[d]! + INFINITY[d]!) * NATURAL[d]! ** 2;
  }
  const excitation = new Float64Array(periodCount * 12);
  for (let p = 0; p < periodCount; p++) excitation[p * 12 + 4] = 1e5; // heave, real part
  return { periods, addedMass, damping, excitation, restoring, infinity, mass };
}

/** The {@link HydroDatabase} of `data` (default {@link smallDatabaseData}); `withInfinity` false leaves A∞ out (Ogilvie's relation then). */
export function smallDatabase(data: SmallDatabase = smallDatabaseData(), withInfinity = true): HydroDatabase {
  return new HydroDatabase({
    periods: data.periods,
    headings: new Float64Array([0]),
    dofCount: 6,
    addedMass: data.addedMass,
    damping: data.damping,
    excitation: data.excitation,
    restoring: data.restoring,
    ...(withInfinity && { addedMassInfiniteFrequency: data.infinity }),
  });
}
