/**
 * The box barge of the time-domain pages (seed paper Sects. 5.4 and 5.5): the 100 × 20 × 5 m barge of the
 * project's BEM reference case (`data/barge/`, Capytaine), with time-domain coefficients either estimated from
 * its main particulars (`bargeCoefficients`) or imported from the `.1`/`.hst` files at one period.
 */
import bargeJson from '../../data/barge/barge.json?raw';
import barge1 from '../../data/barge/barge.1?raw';
import barge3 from '../../data/barge/barge.3?raw';
import bargeHst from '../../data/barge/barge.hst?raw';
import { bargeCoefficients, bemCoefficients, readWamit, type HydroDatabase } from 'vessel-hydro';

interface BargeBody {
  name: string;
  length: number;
  beam: number;
  draft: number;
  KG: number;
  mass: number;
  radii_of_gyration: [number, number, number];
  mass_matrix: number[][];
}

/** Main particulars of the barge [m, kg], from `data/barge/barge.json`. */
export const BARGE: Readonly<BargeBody> = (JSON.parse(bargeJson) as { bodies: BargeBody[] }).bodies[0]!;

/** Side height drawn for the barge [m] (the BEM case defines only the wetted box). */
export const BARGE_HEIGHT = 10;

/** Where the coefficients come from. */
export type CoefficientSource = 'estimated' | 'imported (.1/.hst)';

/** 6×6 coefficients for `new FossenModel({ ... })` and a note saying where they came from. */
export interface BargeModelCoefficients {
  mass: number[][];
  addedMass: number[][];
  damping: number[][];
  restoring: number[][];
  note: string;
}

let database: HydroDatabase | undefined;
function bargeDatabase(): HydroDatabase {
  database ??= readWamit({ '1': barge1, '3': barge3, hst: bargeHst }, { baseName: 'data/barge/barge' });
  return database;
}

/**
 * Coefficients of the barge with extra damping `dampingRatios` (fractions of critical for the 6 DOFs, only
 * heave, roll and pitch non-zero): B_ii += 2 ζ_i √((M + A)_ii C_ii). Imported data are taken at the period
 * nearest the heave natural period T = 2π √((M + A₃₃(T)) / C₃₃), the mode the decay shows first.
 */
export function bargeModelCoefficients(source: CoefficientSource, dampingRatios: readonly number[]): BargeModelCoefficients {
  if (source === 'estimated') {
    const c = bargeCoefficients({
      length: BARGE.length, beam: BARGE.beam, draft: BARGE.draft, kg: BARGE.KG,
      radiiOfGyration: BARGE.radii_of_gyration, dampingRatios,
    });
    return { ...c, note: 'Coefficients estimated from the main particulars (box-barge formulas).' };
  }
  const db = bargeDatabase();
  const m33 = BARGE.mass_matrix[2]![2]!;
  const c33 = db.restoring[2]![2]!;
  let best = 0;
  let bestMiss = Infinity;
  db.periods.forEach((p, i) => {
    const tn = 2 * Math.PI * Math.sqrt((m33 + db.addedMass(i)[2]![2]!) / c33);
    if (Math.abs(p - tn) < bestMiss) {
      bestMiss = Math.abs(p - tn);
      best = i;
    }
  });
  const c = bemCoefficients(db, { mass: BARGE.mass_matrix, periodS: db.periods[best]! });
  for (let i = 0; i < 6; i++) {
    const z = dampingRatios[i]!;
    if (z > 0) c.damping[i]![i]! += 2 * z * Math.sqrt(c.restoring[i]![i]! * (c.mass[i]![i]! + c.addedMass[i]![i]!));
  }
  return { ...c, note: `Coefficients imported from data/barge (.1/.hst) at T = ${c.periodS} s.` };
}
