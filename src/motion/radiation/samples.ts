/**
 * The radiation table of a {@link HydroDatabase} as the kernels and the fits read it: damping and added mass on an
 * ascending frequency axis, checked for the band a kernel needs, and the per-DOF scales the fits measure errors by.
 */
import { VesselHydroError } from '../../errors.js';
import type { HydroDatabase } from '../../hydro/database.js';
import { dofLabel } from '../../hydro/dofs.js';

/**
 * The radiation damping and added mass of a database on an ascending frequency axis, ready for kernels and fits:
 * `omega` [rad/s] ascending (the table's frequencies), `damping` and `addedMass` per frequency as row-major n×n.
 * @internal
 */
export interface RadiationSamples {
  readonly dofCount: number;
  readonly omega: Float64Array;
  readonly damping: Float64Array[];
  readonly addedMass: Float64Array[];
}

/** Fewest table frequencies a kernel is computed from. */
const MIN_FREQUENCIES = 8;

/**
 * The database's damping and added mass in ascending frequency, checked for what a kernel needs: at least
 * {@link MIN_FREQUENCIES} periods, finite added mass and damping (A∞ and A(0) too), no DOF whose damping is negative
 * throughout, and a band that holds the damping peak of every DOF that has damping (a peak at the band's end means
 * the low or the high frequencies are missing).
 * @throws VesselHydroError `cummins.too-few-periods`, `cummins.invalid-database`, `cummins.negative-damping`,
 *   `cummins.missing-low-frequencies`, `cummins.missing-high-frequencies`
 * @internal
 */
export function radiationSamples(db: HydroDatabase): RadiationSamples {
  const n = db.dofCount;
  const count = db.periods.length;
  if (count < MIN_FREQUENCIES) {
    throw new VesselHydroError('cummins.too-few-periods', `CumminsModel: the hydrodynamic database has ${count} wave periods; the radiation kernel needs at least ${MIN_FREQUENCIES}, from well below to well above the damping peak of every DOF.`, { field: 'database.periods' });
  }
  const omega = new Float64Array(count);
  const damping: Float64Array[] = [];
  const addedMass: Float64Array[] = [];
  for (let k = 0; k < count; k++) {
    const ip = count - 1 - k; // periods ascend, frequencies descend
    omega[k] = db.omegas[ip]!;
    damping.push(db.dampingRowMajor(ip));
    addedMass.push(db.addedMassRowMajor(ip));
    checkFinite(db, damping[k]!, ip, 'damping');
    checkFinite(db, addedMass[k]!, ip, 'addedMass');
  }
  for (const [flat, name] of [[db.addedMassInfiniteFrequencyFlat, 'addedMassInfiniteFrequency'], [db.addedMassZeroFrequencyFlat, 'addedMassZeroFrequency']] as const) if (flat) checkFinite(db, flat, -1, name);
  for (let d = 0; d < n; d++) {
    checkDampingSign(db, damping, d);
    checkDampingPeak(db, damping, d);
  }
  return { dofCount: n, omega, damping, addedMass };
}

/**
 * Throws `cummins.invalid-database` for the first non-finite entry of the n×n matrix `values` (row-major) of period
 * index `ip` (−1 for a matrix without a period, A∞ or A(0)), naming the period and the DOF pair: the kernels and
 * fits would otherwise drop the entry or turn the whole model into NaN.
 */
function checkFinite(db: HydroDatabase, values: Float64Array, ip: number, name: string): void {
  const n = db.dofCount;
  for (let e = 0; e < n * n; e++) {
    if (Number.isFinite(values[e]!)) continue;
    const i = Math.floor(e / n);
    const j = e - i * n;
    const where = ip >= 0 ? ` at period ${db.periods[ip]!.toPrecision(6)} s (period index ${ip})` : '';
    throw new VesselHydroError('cummins.invalid-database', `CumminsModel: ${name} ${dofLabel(i, n)} – ${dofLabel(j, n)}${where} is ${values[e]}; every added-mass and damping entry must be a finite number (check the file or the solver run the database came from).`, { field: ip >= 0 ? `database.${name}[${ip}][${i}][${j}]` : `database.${name}[${i}][${j}]` });
  }
}

/**
 * Throws `cummins.negative-damping` when the diagonal damping of DOF `d` is mostly negative: below zero at more than
 * half of the periods where it is not zero, and more negative than it is ever positive. The fluid would then feed
 * energy into the motion over the band, a sign error of the table (e.g. the e^{−iωt} convention of another program
 * read as WAMIT's), not the isolated negative values a BEM solver gives near irregular frequencies (the state-space
 * fit takes those as zero, see fit.ts; `CumminsModel` warns about them).
 */
function checkDampingSign(db: HydroDatabase, damping: Float64Array[], d: number): void {
  const n = db.dofCount;
  let positive = 0;
  let negative = 0;
  let below = 0;
  let nonzero = 0;
  for (const matrix of damping) {
    const value = matrix[d * n + d]!;
    positive = Math.max(positive, value);
    negative = Math.max(negative, -value);
    if (value < 0) below++;
    if (value !== 0) nonzero++;
  }
  if (2 * below > nonzero && negative > positive) {
    throw new VesselHydroError('cummins.negative-damping', `CumminsModel: the radiation damping of ${dofLabel(d, n)} is negative at ${below} of the database's ${damping.length} periods (down to ${(-negative).toExponential(3)}, at most ${positive.toExponential(3)} above zero); radiation damping is not negative over the band: check the sign convention of the file (WAMIT e^{+iωt}, CONVENTIONS.md).`, { field: `database.damping[${d}][${d}]` });
  }
}

/** Throws when the diagonal damping of DOF `d` peaks at either end of the table (the band misses its peak). */
function checkDampingPeak(db: HydroDatabase, damping: Float64Array[], d: number): void {
  const n = db.dofCount;
  const count = damping.length;
  let peak = 0;
  let at = 0;
  for (let k = 0; k < count; k++) {
    const value = damping[k]![d * n + d]!;
    if (value > peak) {
      peak = value;
      at = k;
    }
  }
  if (!(peak > 0)) return;
  const name = dofLabel(d, n);
  if (at === 0) {
    throw new VesselHydroError('cummins.missing-low-frequencies', `CumminsModel: the radiation damping of ${name} is largest at the longest period of the database (${db.periods[count - 1]!.toFixed(2)} s), so its peak and its fall towards zero frequency are missing; add longer periods to the BEM run.`, { field: 'database.periods' });
  }
  if (at === count - 1) {
    throw new VesselHydroError('cummins.missing-high-frequencies', `CumminsModel: the radiation damping of ${name} is largest at the shortest period of the database (${db.periods[0]!.toFixed(2)} s), so its peak and its high-frequency tail are missing; add shorter periods to the BEM run.`, { field: 'database.periods' });
  }
}

/** Per-DOF scales of a table: the largest diagonal damping max_ω B_dd and added mass max_ω |A_dd| of each DOF d. */
export interface DofScales {
  /** max_ω B_dd per DOF [kg/s, kg·m²/s] (0 when the damping never rises above zero). */
  readonly damping: Float64Array;
  /** max_ω |A_dd| per DOF [kg, kg·m²]. */
  readonly addedMass: Float64Array;
}

/** The {@link DofScales} of `samples` (new arrays). */
export function dofScales(samples: RadiationSamples): DofScales {
  const n = samples.dofCount;
  const damping = new Float64Array(n);
  const addedMass = new Float64Array(n);
  for (let k = 0; k < samples.omega.length; k++) {
    for (let d = 0; d < n; d++) {
      damping[d] = Math.max(damping[d]!, samples.damping[k]![d * n + d]!);
      addedMass[d] = Math.max(addedMass[d]!, Math.abs(samples.addedMass[k]![d * n + d]!));
    }
  }
  return { damping, addedMass };
}
