/**
 * Coupled multibody frequency-domain solver (seed paper Eq. 5; CONVENTIONS.md):
 *   [ −ω² (M + A(ω)) + iω (B(ω) + Bᴱ) + (C + Cᴱ) ] ξ = X(ω, β)
 * for every period and heading of a {@link HydroDatabase}, with a preallocated complex LU of size 6N. Bᴱ and Cᴱ are
 * the user's (viscous roll damping, moorings, hawsers), so changing a mooring gives new RAOs without a BEM rerun.
 */
import type { Matrix, ReadonlyMatrix } from '../math/matrix.js';
import { VesselHydroError } from '../errors.js';
import { complexLuFactor, complexLuSolve } from '../math/lu.js';
import type { HydroDatabase } from './database.js';
import type { WarningHandler } from '../warnings.js';
import { RaoTable } from './raoTable.js';

/** Matrices the user adds to the BEM coefficients, 6N×6N in the DOF order of CONVENTIONS.md. */
export interface SolveRaosOptions {
  /** Rigid-body mass matrix M [kg, kg·m, kg·m²] about each body origin (see `rigidBodyMassMatrix`, `blockDiagonal`). */
  mass: ReadonlyMatrix;
  /** External linear damping Bᴱ [N·s/m, N·m·s/rad …] (e.g. {@link criticalDampingMatrix}); default zero. */
  externalDamping?: ReadonlyMatrix;
  /** External stiffness Cᴱ [N/m, N·m/rad …] (moorings, hawsers, fenders); default zero. */
  externalStiffness?: ReadonlyMatrix;
  /** Warning handler for the resulting table (period extrapolation, heading gaps). */
  onWarning?: WarningHandler;
}

function checkedFlat(matrix: ReadonlyMatrix | undefined, n: number, name: string): Float64Array {
  const flat = new Float64Array(n * n);
  if (matrix === undefined) return flat;
  if (matrix.length !== n || matrix.some((row) => row.length !== n)) {
    const shape = `${matrix.length}×${matrix[0]?.length ?? 0}`;
    throw new VesselHydroError('hydro.invalid-matrix', `solveRaos: ${name} is ${shape} but the hydrodynamic data has ${n} DOFs; give a ${n}×${n} matrix (blockDiagonal() assembles one from 6×6 blocks).`, { field: name });
  }
  for (let i = 0; i < n; i++) {
    for (let j = 0; j < n; j++) {
      const value = matrix[i]![j]!;
      if (!Number.isFinite(value)) throw new VesselHydroError('hydro.invalid-matrix', `solveRaos: ${name}[${i}][${j}] is ${value}; every entry must be a finite number.`, { field: `${name}[${i}][${j}]` });
      flat[i * n + j] = value;
    }
  }
  return flat;
}

/**
 * Solves the coupled equation of motion (seed paper Eq. 5) for every period × heading of `db` and returns the
 * motion RAOs per metre of wave amplitude [m/m, rad/m], e^{+iωt}, phases relative to the wave at the earth origin,
 * with the body origins of `db.bodies`.
 * One complex LU factorisation per period serves all headings; the loop allocates nothing.
 * @throws VesselHydroError (`hydro.invalid-matrix`) when a matrix has the wrong shape or a non-finite entry; SingularMatrixError when the
 *   impedance matrix is singular (a DOF without mass, stiffness and damping)
 */
export function solveRaos(db: HydroDatabase, options: SolveRaosOptions): RaoTable {
  const n = db.dofCount;
  const mass = checkedFlat(options.mass, n, 'mass');
  const externalDamping = checkedFlat(options.externalDamping, n, 'externalDamping');
  const externalStiffness = checkedFlat(options.externalStiffness, n, 'externalStiffness');
  const restoring = db.restoringRowMajor();
  const nP = db.periods.length;
  const nH = db.headings.length;
  const excitation = db.excitationInterleaved();
  const values = new Float64Array(nP * nH * n * 2);
  const impedance = new Float64Array(2 * n * n);
  const pivots = new Int32Array(n);
  const rhs = new Float64Array(2 * n);
  const solution = new Float64Array(2 * n);
  // Largest term size of each DOF's row over all periods, and of the whole matrix, to spot a DOF that nothing
  // holds (no mass, added mass, damping or stiffness, e.g. yaw of a WEC-Sim body whose .frc gives zero inertia):
  // its RAO is round-off divided by round-off.
  const rowSize = new Float64Array(n);
  let matrixSize = 0;
  for (let ip = 0; ip < nP; ip++) {
    const omega = db.omegas[ip]!;
    const w2 = omega * omega;
    const added = db.addedMassRowMajor(ip);
    const damping = db.dampingRowMajor(ip);
    for (let k = 0; k < n * n; k++) {
      impedance[2 * k] = -w2 * (mass[k]! + added[k]!) + restoring[k]! + externalStiffness[k]!;
      impedance[2 * k + 1] = omega * (damping[k]! + externalDamping[k]!);
      const size = w2 * Math.abs(mass[k]! + added[k]!) + omega * Math.abs(damping[k]! + externalDamping[k]!) + Math.abs(restoring[k]! + externalStiffness[k]!);
      const row = (k / n) | 0;
      if (size > rowSize[row]!) rowSize[row] = size;
      if (size > matrixSize) matrixSize = size;
    }
    complexLuFactor(impedance, n, pivots);
    for (let ih = 0; ih < nH; ih++) {
      const base = db.excitationOffset(ip, ih);
      for (let k = 0; k < 2 * n; k++) rhs[k] = excitation[base + k]!;
      complexLuSolve(impedance, n, pivots, rhs, solution);
      values.set(solution, base);
    }
  }
  const loose: number[] = [];
  for (let dof = 0; dof < n; dof++) if (rowSize[dof]! <= UNRESTRAINED_RATIO * matrixSize) loose.push(dof);
  if (loose.length > 0) {
    options.onWarning?.({
      code: 'rao.dof-unrestrained',
      message: `solveRaos: DOF ${loose.join(', ')} (0-based) ha${loose.length > 1 ? 've' : 's'} no mass, added mass, damping or stiffness worth the name (below ${UNRESTRAINED_RATIO} of the largest term), so ${loose.length > 1 ? 'their' : 'its'} RAOs are round-off; give the rigid-body inertia (e.g. radii of gyration) or external stiffness for ${loose.length > 1 ? 'them' : 'it'}.`,
    });
  }
  return new RaoTable(
    { periods: db.periods, headings: db.headings, dofCount: n, values },
    { bodyOrigins: db.bodies.map((body) => body.origin), onWarning: options.onWarning },
  );
}

/** A DOF whose impedance row stays below this fraction of the matrix's largest term is reported as unrestrained. */
const UNRESTRAINED_RATIO = 1e-6;

/** Added mass A_dof,dof at ω [rad/s], linear in ω between the database's periods, constant outside. */
function addedMassDiagonalAt(db: HydroDatabase, dof: number, omega: number): number {
  const n = db.dofCount;
  const omegas = db.omegas; // descending, because periods ascend
  const last = omegas.length - 1;
  if (omega >= omegas[0]!) return db.addedMassRowMajor(0)[dof * n + dof]!;
  if (omega <= omegas[last]!) return db.addedMassRowMajor(last)[dof * n + dof]!;
  let i = 0;
  while (omegas[i + 1]! > omega) i++;
  const t = (omega - omegas[i]!) / (omegas[i + 1]! - omegas[i]!);
  return (1 - t) * db.addedMassRowMajor(i)[dof * n + dof]! + t * db.addedMassRowMajor(i + 1)[dof * n + dof]!;
}

/**
 * Undamped natural period [s] of one DOF, uncoupled: the longest-period root of ω²(M + A(ω))_ii = (C + Cᴱ)_ii,
 * with A interpolated linearly in ω between the tabulated periods and constant outside them. The root is
 * bracketed on the table and refined by bisection, so it is found also where A(ω) is steep or locally
 * negative (gap resonances between bodies). Returns `Infinity` for a DOF without restoring.
 * @throws VesselHydroError (`hydro.no-natural-period`) when no positive root exists (M + A never positive)
 */
export function naturalPeriod(db: HydroDatabase, mass: ReadonlyMatrix, dof: number, externalStiffness?: ReadonlyMatrix): number {
  const n = db.dofCount;
  if (!(Number.isInteger(dof) && dof >= 0 && dof < n)) throw new VesselHydroError('hydro.index-out-of-range', `naturalPeriod: dof ${dof} outside 0..${n - 1}.`, { field: 'dof' });
  const stiffness = db.restoring[dof]![dof]! + (externalStiffness?.[dof]?.[dof] ?? 0);
  const inertia = mass[dof]?.[dof];
  if (inertia === undefined || !(inertia > 0)) throw new VesselHydroError('hydro.invalid-matrix', `naturalPeriod: mass[${dof}][${dof}] must be positive.`, { field: `mass[${dof}][${dof}]` });
  if (!(stiffness > 0)) return Infinity;
  const omegas = db.omegas; // descending
  const last = omegas.length - 1;
  const residual = (omega: number): number => stiffness - omega * omega * (inertia + addedMassDiagonalAt(db, dof, omega));
  // Below the table A is constant: a root there is explicit.
  const lowest = omegas[last]!;
  const inertiaLow = inertia + db.addedMassRowMajor(last)[dof * n + dof]!;
  if (inertiaLow > 0 && Math.sqrt(stiffness / inertiaLow) <= lowest) return (2 * Math.PI) / Math.sqrt(stiffness / inertiaLow);
  for (let k = last; k > 0; k--) {
    let lo = omegas[k]!;
    let hi = omegas[k - 1]!;
    if (!(residual(lo) > 0 && residual(hi) <= 0)) continue;
    for (let iteration = 0; iteration < 80 && hi - lo > 1e-13 * hi; iteration++) {
      const mid = 0.5 * (lo + hi);
      if (residual(mid) > 0) lo = mid;
      else hi = mid;
    }
    return (4 * Math.PI) / (lo + hi);
  }
  const inertiaHigh = inertia + db.addedMassRowMajor(0)[dof * n + dof]!;
  if (inertiaHigh > 0 && Math.sqrt(stiffness / inertiaHigh) >= omegas[0]!) return (2 * Math.PI) / Math.sqrt(stiffness / inertiaHigh);
  throw new VesselHydroError('hydro.no-natural-period', `naturalPeriod: DOF ${dof} has no natural frequency: ω²(M + A(ω)) never reaches C; check the mass and restoring of that DOF.`, { field: 'dof' });
}

/**
 * Diagonal external damping Bᴱ [N·s/m, N·m·s/rad] giving each DOF a fraction of its critical damping:
 * Bᴱ_ii = (percent_i / 100)·2√((M + A(ω_n))_ii (C + Cᴱ)_ii), with A at that DOF's own undamped natural frequency
 * ω_n ({@link naturalPeriod}) — e.g. `[0, 0, 0, 5, 0, 0]` adds 5 % of critical roll damping to a single body,
 * the usual linearised viscous roll damping (Journée & Massie 2001, Offshore Hydromechanics, ch. 6).
 * DOFs without restoring get no damping.
 */
export function criticalDampingMatrix(db: HydroDatabase, mass: ReadonlyMatrix, percentOfCritical: readonly number[], externalStiffness?: ReadonlyMatrix): Matrix {
  const n = db.dofCount;
  if (percentOfCritical.length !== n) throw new VesselHydroError('hydro.invalid-option', `criticalDampingMatrix: percentOfCritical has ${percentOfCritical.length} entries; give one per DOF (${n}).`, { field: 'percentOfCritical' });
  const out: Matrix = Array.from({ length: n }, () => new Array<number>(n).fill(0));
  for (let dof = 0; dof < n; dof++) {
    const percent = percentOfCritical[dof]!;
    if (!(percent >= 0) || !Number.isFinite(percent)) throw new VesselHydroError('hydro.invalid-option', `criticalDampingMatrix: percentOfCritical[${dof}] is ${percent}; give a non-negative percentage.`, { field: `percentOfCritical[${dof}]` });
    if (percent === 0) continue;
    const period = naturalPeriod(db, mass, dof, externalStiffness);
    if (!Number.isFinite(period)) continue;
    const stiffness = db.restoring[dof]![dof]! + (externalStiffness?.[dof]?.[dof] ?? 0);
    const inertia = mass[dof]![dof]! + addedMassDiagonalAt(db, dof, (2 * Math.PI) / period);
    out[dof]![dof] = (percent / 100) * 2 * Math.sqrt(inertia * stiffness);
  }
  return out;
}
