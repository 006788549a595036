/**
 * Is a body given by its wetted-surface mesh and its mass properties a sensible floating condition? The check
 * behind "no silent assumptions" for uploaded meshes: a `.gdf` carries no mass, so a page or script that assumes
 * one (m = ρ∇, G on the waterplane) can get a body that is statically unstable and RAOs that are not physical.
 *
 * It gives the hydrostatics of the mesh (∇, A_wp, centre of buoyancy B, BM), the metacentric heights
 * GM_T = z_B + BM_T − z_G and GM_L = z_B + BM_L − z_G (Journée & Massie 2001, Offshore Hydromechanics, §2.4:
 * KM = KB + BM, GM = KM − KG, here with z up from the waterplane), the restoring C33, C44, C55 about the rotation
 * centre (hydrostatics + weight, `restoringMatrix`, plus any external stiffness), and warnings with stable codes:
 *
 * - `floating.unstable-heave`, `floating.unstable-roll`, `floating.unstable-pitch`: C33, C44 or C55 ≤ 0 with the
 *   weight and external stiffness included — the body has no static equilibrium in that DOF and its RAOs are not
 *   physical (a positive external stiffness, e.g. a mooring, can make a body with GM < 0 stable; then no warning);
 * - `floating.mass-mismatch`: |m − ρ∇| > `massTolerance` · ρ∇ (default {@link FLOATING_MASS_TOLERANCE} = 2 %) —
 *   the body would not float at the mesh's draft; the message gives the linear heave to equilibrium (m − ρ∇) g / C33;
 * - `floating.not-level`: G is not above B, so weight and buoyancy make a heeling or trimming moment whose static
 *   angle (moment / C44 or C55) exceeds `angleToleranceDeg` (default {@link FLOATING_ANGLE_TOLERANCE_DEG} = 1°).
 */
import type { HydroWarning, WarningHandler } from '../warnings.js';
import type { Matrix, ReadonlyMatrix } from '../math/matrix.js';
import { VesselHydroError } from '../errors.js';
import { defaultEnvironment } from '../environment/environment.js';
import type { PanelMesh } from './mesh/panelMesh.js';
import { meshHydrostatics, weightRestoring, type MeshHydrostatics } from './mesh/hydrostatics.js';

/** Default relative tolerance on |m − ρ∇| / ρ∇ before `floating.mass-mismatch` (2 %). */
export const FLOATING_MASS_TOLERANCE = 0.02;
/** Default static heel or trim [deg] from a centre of gravity not above the centre of buoyancy before `floating.not-level`. */
export const FLOATING_ANGLE_TOLERANCE_DEG = 1;

/** The mass properties a floating-condition check needs (earth frame, metres, kg). */
export interface FloatingBodyProperties {
  /** Body mass m [kg]. */
  mass: number;
  /** Centre of gravity (x_G, y_G, z_G) [m], earth frame (z = 0 the calm waterplane). */
  centerOfGravity: readonly number[];
  /** Rotation centre the restoring refers to [m]; default (x_B, y_B, 0), above the centre of buoyancy on the waterplane. */
  rotationCenter?: readonly number[];
  /** External stiffness Cᴱ (6×6, e.g. a linearised mooring) about the rotation centre [N/m, N, N·m/rad]; default zero. */
  externalStiffness?: ReadonlyMatrix;
}

/** Options of {@link checkFloatingCondition}. */
export interface FloatingCheckOptions {
  /** Water density [kg/m³]; default 1025. */
  rho?: number;
  /** Gravity [m/s²]; default 9.81. */
  g?: number;
  /** Relative tolerance on |m − ρ∇| / ρ∇ [-]; default {@link FLOATING_MASS_TOLERANCE}. */
  massTolerance?: number;
  /** Static heel/trim [deg] above which `floating.not-level` is warned; default {@link FLOATING_ANGLE_TOLERANCE_DEG}. */
  angleToleranceDeg?: number;
  /** Also receives each warning of the result, as it is found. */
  onWarning?: WarningHandler;
}

/** What {@link checkFloatingCondition} finds. */
export interface FloatingCheck {
  /** Hydrostatics of the mesh about the rotation centre (∇ [m³], A_wp [m²], B [m], BM_T, BM_L [m], …). */
  hydrostatics: MeshHydrostatics;
  /** Displaced mass ρ∇ [kg]. */
  displacedMass: number;
  /** m / ρ∇ [-]. */
  massRatio: number;
  /** Transverse metacentric height GM_T = z_B + BM_T − z_G [m]. */
  gmt: number;
  /** Longitudinal metacentric height GM_L = z_B + BM_L − z_G [m]. */
  gml: number;
  /** Restoring (6×6) about the rotation centre: hydrostatics + weight + external stiffness [N/m, N, N·m/rad]. */
  restoring: Matrix;
  /** Heave restoring C33 of {@link restoring} [N/m]. */
  c33: number;
  /** Roll restoring C44 of {@link restoring} [N·m/rad]. */
  c44: number;
  /** Pitch restoring C55 of {@link restoring} [N·m/rad]. */
  c55: number;
  /** Linear heave [m] (z up) to the draft where weight and buoyancy balance, (ρ∇ − m) g / C33; NaN when C33 ≤ 0. */
  equilibriumHeave: number;
  /** Static heel [deg]: the heeling moment of weight and buoyancy over C44; NaN when C44 ≤ 0. */
  staticHeelDeg: number;
  /** Static trim [deg]: the trimming moment of weight and buoyancy over C55; NaN when C55 ≤ 0. */
  staticTrimDeg: number;
  /** Warnings (codes `floating.*`, see the module notes); empty for a sensible floating condition. */
  warnings: HydroWarning[];
}

function finiteOr(value: number | undefined, fallback: number, field: string, atLeast: number): number {
  if (value === undefined) return fallback;
  if (!Number.isFinite(value) || !(value > atLeast)) throw new VesselHydroError('hydro.invalid-option', `checkFloatingCondition: ${field} must be a finite number > ${atLeast}, got ${value}.`, { field });
  return value;
}

/** `x` with 3 significant digits (exponent form from 10⁶ and below 10⁻³), `unit` after it. */
function fmt(x: number, unit: string): string {
  const a = Math.abs(x);
  return `${a !== 0 && (a >= 1e6 || a < 1e-3) ? x.toExponential(2) : String(Number(x.toPrecision(3)))} ${unit}`;
}

function checkedStiffness(matrix: ReadonlyMatrix | undefined): ReadonlyMatrix | undefined {
  if (matrix === undefined) return undefined;
  if (matrix.length !== 6 || matrix.some((row) => row.length !== 6 || !row.every(Number.isFinite))) {
    throw new VesselHydroError('hydro.invalid-matrix', 'checkFloatingCondition: externalStiffness must be a 6×6 matrix of finite numbers [N/m, N, N·m/rad].', { field: 'externalStiffness' });
  }
  return matrix;
}

/**
 * Checks the floating condition of the body whose wetted surface is `mesh` (earth frame, z = 0 the free surface,
 * normals out of the body) with mass properties `body`: hydrostatics, GM_T and GM_L, C33/C44/C55 and warnings
 * (`floating.unstable-heave|roll|pitch`, `floating.mass-mismatch`, `floating.not-level`; see the module notes).
 * @throws VesselHydroError `hydro.invalid-option` for a non-positive mass, bad point or tolerance,
 *   `hydro.invalid-matrix` for a bad external stiffness, and `meshHydrostatics`' errors for a mesh without volume
 */
export function checkFloatingCondition(mesh: PanelMesh, body: Readonly<FloatingBodyProperties>, options: FloatingCheckOptions = {}): FloatingCheck {
  const rho = finiteOr(options.rho, defaultEnvironment.rho, 'rho', 0);
  const g = finiteOr(options.g, defaultEnvironment.g, 'g', 0);
  const massTolerance = finiteOr(options.massTolerance, FLOATING_MASS_TOLERANCE, 'massTolerance', 0);
  const angleTolerance = finiteOr(options.angleToleranceDeg, FLOATING_ANGLE_TOLERANCE_DEG, 'angleToleranceDeg', 0);
  const mass = finiteOr(body.mass, 0, 'mass', 0);
  const external = checkedStiffness(body.externalStiffness);
  const buoyancy = meshHydrostatics(mesh, { rho, g });
  const [xb, yb, zb] = buoyancy.centerOfBuoyancy;
  const rotationCenter = body.rotationCenter ?? [xb, yb, 0];
  const hydro = meshHydrostatics(mesh, { rho, g, rotationCenter });
  const cg = body.centerOfGravity;
  const restoring = hydro.restoring;
  const weight = weightRestoring(mass, cg, hydro.rotationCenter, { g });
  for (let i = 0; i < 6; i++) for (let j = 0; j < 6; j++) restoring[i]![j]! += weight[i]![j]! + (external?.[i]?.[j] ?? 0);
  const [xg, yg, zg] = [cg[0]!, cg[1]!, cg[2]!];
  const displacedMass = rho * hydro.volume;
  const c33 = restoring[2]![2]!, c44 = restoring[3]![3]!, c55 = restoring[4]![4]!;
  // Moments of buoyancy (up at B) and weight (down at G) about the rotation centre's axes: M_x = Σ y F_z, M_y = −Σ x F_z.
  const [xr, yr] = hydro.rotationCenter;
  const heelMoment = g * (displacedMass * (yb - yr) - mass * (yg - yr));
  const trimMoment = -g * (displacedMass * (xb - xr) - mass * (xg - xr));
  const deg = 180 / Math.PI;
  const result: FloatingCheck = {
    hydrostatics: hydro,
    displacedMass,
    massRatio: mass / displacedMass,
    gmt: zb + hydro.bmt - zg,
    gml: zb + hydro.bml - zg,
    restoring,
    c33,
    c44,
    c55,
    equilibriumHeave: c33 > 0 ? ((displacedMass - mass) * g) / c33 : Number.NaN,
    staticHeelDeg: c44 > 0 ? (heelMoment / c44) * deg : Number.NaN,
    staticTrimDeg: c55 > 0 ? (trimMoment / c55) * deg : Number.NaN,
    warnings: [],
  };
  const warn = (warning: HydroWarning): void => {
    result.warnings.push(warning);
    options.onWarning?.(warning);
  };
  addStabilityWarnings(result, external !== undefined && external.some((row) => row.some((v) => v !== 0)), warn);
  addBalanceWarnings(result, mass, massTolerance, angleTolerance, warn);
  return result;
}

const REMEDY = 'enter the body\'s own mass, centre of gravity and radii of gyration, or an external (mooring) stiffness';

function addStabilityWarnings(r: FloatingCheck, withExternal: boolean, warn: (w: HydroWarning) => void): void {
  const included = withExternal ? 'hydrostatics + weight + external stiffness' : 'hydrostatics + weight';
  if (!(r.c33 > 0)) {
    warn({ code: 'floating.unstable-heave', message: `statically unstable in heave: C33 = ${fmt(r.c33, 'N/m')} ≤ 0 (${included}; no waterplane area: A_wp = ${fmt(r.hydrostatics.waterplaneArea, 'm²')}); the RAOs are not physical: ${REMEDY}.` });
  }
  if (!(r.c44 > 0)) {
    warn({ code: 'floating.unstable-roll', message: `statically unstable in roll: GM_T = ${fmt(r.gmt, 'm')}${r.gmt < 0 ? ' < 0' : ''}, C44 = ${fmt(r.c44, 'N·m/rad')} ≤ 0 (${included}); the RAOs are not physical: ${REMEDY}.` });
  }
  if (!(r.c55 > 0)) {
    warn({ code: 'floating.unstable-pitch', message: `statically unstable in pitch: GM_L = ${fmt(r.gml, 'm')}${r.gml < 0 ? ' < 0' : ''}, C55 = ${fmt(r.c55, 'N·m/rad')} ≤ 0 (${included}); the RAOs are not physical: ${REMEDY}.` });
  }
}

function addBalanceWarnings(r: FloatingCheck, mass: number, massTolerance: number, angleTolerance: number, warn: (w: HydroWarning) => void): void {
  if (Math.abs(r.massRatio - 1) > massTolerance) {
    const heave = Number.isFinite(r.equilibriumHeave) ? `; it would ${r.equilibriumHeave < 0 ? 'sink' : 'rise'} about ${fmt(Math.abs(r.equilibriumHeave), 'm')} to float freely` : '';
    warn({ code: 'floating.mass-mismatch', message: `mass ${fmt(mass / 1e3, 't')} is ${fmt(100 * (r.massRatio - 1), '%')} off the displaced mass ρ∇ = ${fmt(r.displacedMass / 1e3, 't')} (tolerance ${fmt(100 * massTolerance, '%')}): the body is not in equilibrium at the mesh's draft${heave}; the RAOs assume it is (unless an external force holds it, e.g. mooring pretension).` });
  }
  const heel = Math.abs(r.staticHeelDeg), trim = Math.abs(r.staticTrimDeg);
  if (heel > angleTolerance || trim > angleTolerance) {
    const what = [heel > angleTolerance ? `heel ${fmt(r.staticHeelDeg, '°')}` : '', trim > angleTolerance ? `trim ${fmt(r.staticTrimDeg, '°')}` : ''].filter(Boolean).join(' and ');
    warn({ code: 'floating.not-level', message: `the centre of gravity is not above the centre of buoyancy: weight and buoyancy give a static ${what} (tolerance ${fmt(angleTolerance, '°')}); the RAOs assume the body floats level at the mesh's waterline.` });
  }
}
