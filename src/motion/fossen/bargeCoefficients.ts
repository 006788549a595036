/**
 * Coefficients of the 6-DOF equations of motion of a rectangular barge (a box L × B × T floating on an even
 * keel) from its main dimensions, for {@link FossenModel}: rigid-body mass, hydrostatic restoring about the
 * floating condition, added-mass estimates and user damping. All matrices are 6×6 about the body origin on
 * the calm waterplane at midships on the centreline (CONVENTIONS.md "Frames"), x forward, y to port, z up.
 *
 * The added-mass estimates are strip theory with a three-dimensional correction. Against Capytaine for three
 * boxes (L/B 5–5.7, B/T 2.9–5.6; `tests/motion/bargeCoefficients.test.ts`) heave is within 2 %, sway 4 %,
 * pitch 7 %, roll 2 % for B/(2T) ≥ 2 but 23 % high at B/(2T) ≈ 1.5, yaw 13–15 % and surge 20–32 % high.
 * Imported BEM coefficients (`.1`, `.hst`) are the accurate alternative (seed paper Sect. 5.4).
 */
import type { Environment } from '../../environment/environment.js';
import { defaultEnvironment } from '../../environment/environment.js';
import type { WarningHandler } from '../../warnings.js';
import { ignoreWarnings } from '../../warnings.js';
import type { Ship } from '../../ship/Ship.js';
import type { ShipState } from '../../ship/ShipState.js';
import { midshipBodyOrigin } from '../../ship/frames.js';
import { rigidBodyMassMatrix } from '../../hydro/massMatrix.js';
import { VesselHydroError } from '../../errors.js';
import type { ReadonlyMatrix } from '../../math/matrix.js';

/** Main particulars of a box-shaped barge. */
export interface BargeParticulars {
  /** Length L [m]. */
  length: number;
  /** Beam B [m]. */
  beam: number;
  /** Draft T [m]. Give `draft` or `mass` (or both, when they agree within 0.1 %). */
  draft?: number;
  /** Mass from the weights [kg]; the draft then follows from m = ρ L B T. */
  mass?: number;
  /** Height of the centre of gravity above the keel KG [m]. */
  kg: number;
  /**
   * Radii of gyration about the centre of gravity [kxx, kyy, kzz] [m]; default the typical ship values
   * 0.35 B, 0.25 L, 0.25 L (ITTC Recommended Procedure 7.5-02-07-02.1, seakeeping tests).
   */
  radiiOfGyration?: ArrayLike<number>;
  /**
   * Damping as fractions of critical, per DOF (surge … yaw): B_ii = 2 ζ_i √((M + A)_ii C_ii). Only DOFs with
   * restoring (heave, roll, pitch) accept a non-zero ratio; default all zero.
   */
  dampingRatios?: ArrayLike<number>;
  /** Further linear damping added to the ratio-based one [N·s/m, N·s, N·m·s/rad]; default zero. */
  damping?: ReadonlyMatrix;
  /** Water density and gravity; default sea water, g = 9.81 m/s². */
  environment?: Environment;
  /** Receives `barge.unstable` (GM ≤ 0). */
  onWarning?: WarningHandler;
}

/** Hydrostatics of the box at its floating condition (SI; heights above the keel). */
export interface BargeHydrostatics {
  /** Draft T [m]. */
  draft: number;
  /** Displaced volume ∇ = L B T [m³]. */
  volume: number;
  /** Displacement = mass m = ρ∇ [kg]. */
  displacement: number;
  /** Waterplane area A_wp = L B [m²]. */
  waterplaneArea: number;
  /** Centre of buoyancy above the keel KB = T/2 [m]. */
  kb: number;
  /** Transverse metacentric radius BM_T = I_T/∇ = B²/(12 T) [m]. */
  bmt: number;
  /** Longitudinal metacentric radius BM_L = L²/(12 T) [m]. */
  bml: number;
  /** Centre of gravity above the keel KG [m]. */
  kg: number;
  /** Transverse metacentric height GM_T = KB + BM_T − KG [m]. */
  gmt: number;
  /** Longitudinal metacentric height GM_L = KB + BM_L − KG [m]. */
  gml: number;
  /** Centre of gravity above the waterplane (body origin) z_G = KG − T [m]. */
  zg: number;
}

/** Coefficients ready for `new FossenModel({ ...coefficients })`. */
export interface BargeCoefficients {
  /** Rigid-body mass matrix M_RB about the body origin (Fossen 2011, eq. 3.44). */
  mass: number[][];
  /** Added-mass estimate M_A (diagonal; see `bargeAddedMass`). */
  addedMass: number[][];
  /** Damping B from `dampingRatios` and `damping`. */
  damping: number[][];
  /** Hydrostatic and gravitational restoring C (see `bargeRestoring`). */
  restoring: number[][];
  /** The floating condition behind them. */
  hydrostatics: BargeHydrostatics;
}

/** Invalid barge particulars (code `barge.invalid-input`): names the field and the fix. */
export class BargeError extends VesselHydroError {
  /** Error name, `BargeError`. */
  override readonly name = 'BargeError';
  /** The field at fault, e.g. `draft` or `radiiOfGyration[1]`. */
  declare readonly field: string;

  /** The message is prefixed with `bargeCoefficients: <field>:`. */
  constructor(field: string, message: string) {
    super('barge.invalid-input', `bargeCoefficients: ${field}: ${message}`, { field });
  }
}

/**
 * Box hydrostatics at an even keel: ∇ = LBT, KB = T/2, BM_T = B²/(12T), BM_L = L²/(12T) (second moments of
 * the rectangular waterplane over the volume), GM = KB + BM − KG (e.g. Biran & López-Pulido 2014,
 * "Ship Hydrostatics and Stability", ch. 2–3).
 */
export function bargeHydrostatics(
  particulars: Pick<BargeParticulars, 'length' | 'beam' | 'draft' | 'mass' | 'kg' | 'environment'>,
): BargeHydrostatics {
  const { length, beam, kg } = particulars;
  const env = particulars.environment ?? defaultEnvironment;
  positive(length, 'length');
  positive(beam, 'beam');
  if (!Number.isFinite(kg)) throw new BargeError('kg', `must be a finite height above the keel in m, got ${kg}`);
  let draft = particulars.draft;
  if (particulars.mass !== undefined) {
    positive(particulars.mass, 'mass');
    const fromMass = particulars.mass / (env.rho * length * beam);
    if (draft !== undefined && Math.abs(draft - fromMass) > 1e-3 * fromMass) {
      throw new BargeError(
        'draft',
        `${draft} m disagrees with mass ${particulars.mass} kg, which floats the box at ${fromMass.toFixed(4)} m ` +
          `(m = ρ L B T, ρ = ${env.rho} kg/m³); give only one of them`,
      );
    }
    draft = fromMass;
  }
  if (draft === undefined) throw new BargeError('draft', 'give the draft [m] or the mass [kg]');
  positive(draft, 'draft');
  const volume = length * beam * draft;
  const kb = draft / 2;
  const bmt = (beam * beam) / (12 * draft);
  const bml = (length * length) / (12 * draft);
  return {
    draft,
    volume,
    displacement: env.rho * volume,
    waterplaneArea: length * beam,
    kb,
    bmt,
    bml,
    kg,
    gmt: kb + bmt - kg,
    gml: kb + bml - kg,
    zg: kg - draft,
  };
}

/**
 * Restoring matrix of the box about the body origin: C33 = ρ g A_wp, C44 = ρ g ∇ GM_T, C55 = ρ g ∇ GM_L,
 * with no heave–pitch coupling because the centre of flotation is at midships (Fossen 2011, eqs. 4.22–4.24
 * and 7.250 with LCF = 0; WAMIT manual Sect. 3.1, the `.hst` matrix including the weight terms).
 */
export function bargeRestoring(hydrostatics: BargeHydrostatics, environment: Environment = defaultEnvironment): number[][] {
  const rg = environment.rho * environment.g;
  const c = zeros6();
  c[2]![2] = rg * hydrostatics.waterplaneArea;
  c[3]![3] = rg * hydrostatics.volume * hydrostatics.gmt;
  c[4]![4] = rg * hydrostatics.volume * hydrostatics.gml;
  return c;
}

/**
 * Two-dimensional added-mass coefficient C_A of a rectangle of half-width a (across the motion) and
 * half-height b (along it) in unbounded fluid, a2D = C_A ρ π a² per unit length; DNV-RP-H103 (2011)
 * Table A-1 ("Rectangle"), interpolated in log(a/b).
 */
export function rectangleAddedMassCoefficient(halfAcross: number, halfAlong: number): number {
  return interpolateLog(RECTANGLE_CA, halfAcross / halfAlong);
}

/**
 * Two-dimensional added moment of inertia of a rectangle with half-sides a ≥ b rotating about its centre,
 * β ρ π a⁴ per unit length; DNV-RP-H103 (2011) Table A-1 ("Rectangle", moment of inertia), interpolated
 * in log(a/b). Returns β.
 */
export function rectangleRotationCoefficient(halfSideA: number, halfSideB: number): number {
  const ratio = Math.max(halfSideA, halfSideB) / Math.min(halfSideA, halfSideB);
  return interpolateLog(RECTANGLE_BETA, ratio);
}

/**
 * Added-mass coefficients of a prolate spheroid with semi-axes a > b (aspect ratio a/b ≤ 1.001 gives the sphere) (Lamb 1932, "Hydrodynamics", §373;
 * Newman 1977, "Marine Hydrodynamics", Sect. 4.15): longitudinal k1 = α0/(2 − α0), transverse
 * k2 = β0/(2 − β0) (both relative to ρ∇) and rotational
 * k' = e⁴(β0 − α0) / ((2 − e²)(2e² − (2 − e²)(β0 − α0))) relative to the displaced fluid's own moment of
 * inertia ρ∇(a² + b²)/5; e the eccentricity. Used as 3-D corrections to strip theory.
 */
export function prolateSpheroidCoefficients(aspectRatio: number): { k1: number; k2: number; kRotation: number } {
  if (!(aspectRatio > 1.001)) return { k1: 0.5, k2: 0.5, kRotation: 0 };
  const e2 = 1 - 1 / (aspectRatio * aspectRatio);
  const e = Math.sqrt(e2);
  const log = Math.log((1 + e) / (1 - e));
  const alpha0 = ((2 * (1 - e2)) / (e2 * e)) * (0.5 * log - e);
  const beta0 = 1 / e2 - ((1 - e2) / (2 * e2 * e)) * log;
  const d = beta0 - alpha0;
  return {
    k1: alpha0 / (2 - alpha0),
    k2: beta0 / (2 - beta0),
    kRotation: (e2 * e2 * d) / ((2 - e2) * (2 * e2 - (2 - e2) * d)),
  };
}

/**
 * Diagonal added-mass estimate of a box barge [kg, kg·m²] about the waterplane origin. Each DOF takes the
 * frequency limit where its free-surface condition turns the floating box into half of a rigid "double
 * body" L × B × 2T in unbounded fluid:
 * - heave, roll, pitch (ω → ∞, φ = 0 on the surface; the natural periods are short):
 *   A33 = ½ C_A(B/2 across, T along) ρ π (B/2)² L · k2(L/B);
 *   A44 = ½ β(B/2, T) ρ π max(B/2, T)⁴ L (roll about the long axis: strip theory without end correction);
 *   A55 = ½ C_A ρ π (B/2)² L³/12 · k'(L/B)(1 + (B/L)²);
 * - surge, sway, yaw (ω → 0, rigid-wall surface; mooring periods are long):
 *   A11 = ½ C_A(T across, L/2 along) ρ π T² B · k2(B/(2T));
 *   A22 = ½ C_A(T across, B/2 along) ρ π T² L · k2(L/(2T));
 *   A66 = ½ C_A(T, B/2) ρ π T² L³/12 · k'(L/(2T))(1 + (2T/L)²).
 * C_A and β from {@link rectangleAddedMassCoefficient} / {@link rectangleRotationCoefficient} (strip
 * theory: the 2-D value per metre integrated along the length), k2 and k' from
 * {@link prolateSpheroidCoefficients} (the ratio of the 3-D to the strip-theory added mass of a spheroid
 * of the same aspect ratio, Lewis's J-factor idea).
 */
export function bargeAddedMass(
  dimensions: { length: number; beam: number; draft: number },
  environment: Environment = defaultEnvironment,
): number[][] {
  const { length: L, beam: B, draft: T } = dimensions;
  const rho = environment.rho;
  const halfB = B / 2;
  const a = zeros6();
  const heaveStrip = 0.5 * rectangleAddedMassCoefficient(halfB, T) * rho * Math.PI * halfB * halfB;
  const swayStrip = 0.5 * rectangleAddedMassCoefficient(T, halfB) * rho * Math.PI * T * T;
  const surgeStrip = 0.5 * rectangleAddedMassCoefficient(T, L / 2) * rho * Math.PI * T * T;
  const spheroid = (long: number, short: number) => prolateSpheroidCoefficients(long / short);
  a[0]![0] = surgeStrip * B * spheroid(B, 2 * T).k2;
  a[1]![1] = swayStrip * L * spheroid(L, 2 * T).k2;
  a[2]![2] = heaveStrip * L * spheroid(L, B).k2;
  a[3]![3] = 0.5 * rectangleRotationCoefficient(halfB, T) * rho * Math.PI * Math.max(halfB, T) ** 4 * L;
  a[4]![4] = ((heaveStrip * L ** 3) / 12) * spheroid(L, B).kRotation * (1 + (B / L) ** 2);
  a[5]![5] = ((swayStrip * L ** 3) / 12) * spheroid(L, 2 * T).kRotation * (1 + ((2 * T) / L) ** 2);
  return a;
}

/**
 * All coefficients of a box barge for {@link FossenModel} (see the module comment): mass from the weights
 * (or ρLBT), centre of gravity at midships on the centreline KG above the keel, inertia from radii of
 * gyration, restoring from the floating condition (GM, not BM), added mass estimated, damping from the user.
 */
export function bargeCoefficients(particulars: BargeParticulars): BargeCoefficients {
  const env = particulars.environment ?? defaultEnvironment;
  const onWarning = particulars.onWarning ?? ignoreWarnings;
  const hydrostatics = bargeHydrostatics(particulars);
  const { length, beam } = particulars;
  const radii = particulars.radiiOfGyration ?? [0.35 * beam, 0.25 * length, 0.25 * length];
  if (radii.length !== 3) {
    throw new BargeError('radiiOfGyration', `needs 3 radii [kxx, kyy, kzz] in m, got ${radii.length} entries`);
  }
  for (let i = 0; i < 3; i++) positive(radii[i]!, `radiiOfGyration[${i}]`);
  if (hydrostatics.gmt <= 0 || hydrostatics.gml <= 0) {
    onWarning({
      code: 'barge.unstable',
      message:
        `GM_T = ${hydrostatics.gmt.toFixed(3)} m, GM_L = ${hydrostatics.gml.toFixed(3)} m: the barge is not ` +
        'stable upright and will capsize in the time domain; lower KG or widen the beam',
    });
  }
  // Fossen 2011, eq. 3.44 with the parallel-axis theorem (eq. 3.37), CG at midships on the centreline.
  const mass = rigidBodyMassMatrix({
    mass: hydrostatics.displacement,
    cog: [0, 0, hydrostatics.zg],
    radiiOfGyration: [radii[0]!, radii[1]!, radii[2]!],
  });
  const addedMass = bargeAddedMass({ length, beam, draft: hydrostatics.draft }, env);
  const restoring = bargeRestoring(hydrostatics, env);
  const damping = dampingFrom(particulars, mass, addedMass, restoring);
  return { mass, addedMass, damping, restoring, hydrostatics };
}

/** Options of {@link shipCoefficients}. */
export interface ShipCoefficientOptions {
  /** Load state; default the ship's design state. */
  state?: ShipState;
  /** Water density and gravity; default sea water. */
  environment?: Environment;
  /** Fractions of critical damping per DOF, as in {@link BargeParticulars.dampingRatios}. */
  dampingRatios?: ArrayLike<number>;
  /** Further linear damping [SI], as in {@link BargeParticulars.damping}. */
  damping?: ReadonlyMatrix;
  /** Receives `barge.unstable`. */
  onWarning?: WarningHandler;
}

/** {@link BargeCoefficients} of a ship plus the body origin used (spec frame). */
export interface ShipCoefficients extends BargeCoefficients {
  /** Body origin: midships of the length overall, centreline, waterplane (`midshipBodyOrigin`). */
  origin: { originX: number; originY: number; draft: number };
}

/**
 * Time-domain coefficients of a barge-shaped Vessel.js ship (seed paper Sect. 4.5): mass, centre of gravity and
 * inertia from the ship's weights (`ship.massProperties`), restoring from the hull's own hydrostatics at its
 * equilibrium draft (`ship.floatingCondition`: A_wp, ∇, GM_T, GM_L, LCF), added mass estimated for the
 * equivalent box LWL × BWL × T (`bargeAddedMass`). About the midship origin on the waterplane; with the
 * centre of flotation x_f from it, C33 = ρgA_wp, C35 = C53 = −ρgA_wp x_f, C44 = ρg∇GM_T,
 * C55 = ρg∇GM_L + ρgA_wp x_f² (Fossen 2011, eq. 7.250: the restoring at the CF moved to the origin). Trim and
 * heel of the floating condition are neglected (coefficients of the upright ship at its mean draft).
 */
export function shipCoefficients(ship: Ship, options: ShipCoefficientOptions = {}): ShipCoefficients {
  const env = options.environment ?? defaultEnvironment;
  const fc = ship.floatingCondition(options.state, env);
  const mp = ship.massProperties(options.state);
  const origin = midshipBodyOrigin(ship.structure.hull, fc.draft);
  const cog: [number, number, number] = [mp.cg.x - origin.originX, mp.cg.y, mp.cg.z - fc.draft];
  const mass = rigidBodyMassMatrix({
    mass: mp.mass,
    cog,
    inertia: [
      [mp.inertia.ixx, 0, 0],
      [0, mp.inertia.iyy, 0],
      [0, 0, mp.inertia.izz],
    ],
  });
  const rg = env.rho * env.g;
  const xf = fc.lcf - origin.originX;
  const restoring = zeros6();
  restoring[2]![2] = rg * fc.waterplaneArea;
  restoring[2]![4] = restoring[4]![2] = -rg * fc.waterplaneArea * xf;
  restoring[3]![3] = rg * fc.volume * fc.gmt;
  restoring[4]![4] = rg * fc.volume * fc.gml + rg * fc.waterplaneArea * xf * xf;
  if (fc.gmt <= 0 || fc.gml <= 0) {
    (options.onWarning ?? ignoreWarnings)({
      code: 'barge.unstable',
      message: `GM_T = ${fc.gmt.toFixed(3)} m, GM_L = ${fc.gml.toFixed(3)} m: the ship is not stable upright; lower the centre of gravity`,
    });
  }
  const addedMass = bargeAddedMass({ length: fc.lwl, beam: fc.bwl, draft: fc.draft }, env);
  const damping = dampingFrom(options, mass, addedMass, restoring);
  const hydrostatics: BargeHydrostatics = {
    draft: fc.draft,
    volume: fc.volume,
    displacement: fc.displacement,
    waterplaneArea: fc.waterplaneArea,
    kb: fc.kb,
    bmt: fc.bmt,
    bml: fc.bml,
    kg: fc.kg,
    gmt: fc.gmt,
    gml: fc.gml,
    zg: cog[2],
  };
  return { mass, addedMass, damping, restoring, hydrostatics, origin: { originX: origin.originX, originY: origin.originY ?? 0, draft: fc.draft } };
}

// DNV-RP-H103 (2011) Table A-1, rectangle translating: a/b → C_A (a across the motion, b along it).
const RECTANGLE_CA: ReadonlyArray<readonly [number, number]> = Object.freeze([
  [0.1, 2.23],
  [0.2, 1.98],
  [0.5, 1.7],
  [1, 1.51],
  [2, 1.36],
  [5, 1.21],
  [10, 1.14],
  [Infinity, 1],
] as const);

// DNV-RP-H103 (2011) Table A-1, rectangle rotating: a/b (a ≥ b) → β.
const RECTANGLE_BETA: ReadonlyArray<readonly [number, number]> = Object.freeze([
  [1, 0.234],
  [2, 0.15],
  [5, 0.15],
  [Infinity, 0.125],
] as const);

/** Piecewise-linear in log(x) through a table; clamps at the ends; the last entry may be at Infinity. */
function interpolateLog(table: ReadonlyArray<readonly [number, number]>, x: number): number {
  if (x <= table[0]![0]) return table[0]![1];
  for (let k = 1; k < table.length; k++) {
    const [x1, y1] = table[k]!;
    const [x0, y0] = table[k - 1]!;
    if (x <= x1) {
      if (!Number.isFinite(x1)) {
        // Approach the limit like 1/x (the thin-plate limit is reached as b/a → 0).
        const t = 1 - x0 / x;
        return y0 + t * (y1 - y0);
      }
      const t = Math.log(x / x0) / Math.log(x1 / x0);
      return y0 + t * (y1 - y0);
    }
  }
  return table[table.length - 1]![1];
}

/** B from `dampingRatios` (B_ii = 2 ζ_i √(C_ii (M + A)_ii)) plus the absolute `damping`. */
function dampingFrom(
  particulars: Pick<BargeParticulars, 'dampingRatios' | 'damping'>,
  mass: number[][],
  addedMass: number[][],
  restoring: number[][],
): number[][] {
  const damping = zeros6();
  const ratios = particulars.dampingRatios;
  if (ratios !== undefined) {
    if (ratios.length !== 6) throw new BargeError('dampingRatios', `needs 6 fractions of critical, got ${ratios.length}`);
    for (let i = 0; i < 6; i++) {
      const zeta = ratios[i]!;
      if (!(zeta >= 0) || !Number.isFinite(zeta)) {
        throw new BargeError(`dampingRatios[${i}]`, `must be a fraction of critical ≥ 0, got ${zeta}`);
      }
      const c = restoring[i]![i]!;
      if (zeta > 0 && !(c > 0)) {
        throw new BargeError(
          `dampingRatios[${i}]`,
          'this DOF has no hydrostatic restoring, so critical damping is undefined; give its damping in `damping` [SI]',
        );
      }
      damping[i]![i] = 2 * zeta * Math.sqrt(c * (mass[i]![i]! + addedMass[i]![i]!));
    }
  }
  if (particulars.damping !== undefined) {
    const extra = particulars.damping;
    if (extra.length !== 6) throw new BargeError('damping', `must be 6 rows of 6 numbers, got ${extra.length} rows`);
    for (let i = 0; i < 6; i++) {
      const row = extra[i]!;
      if (row.length !== 6) throw new BargeError(`damping[${i}]`, `must have 6 numbers, got ${row.length}`);
      for (let j = 0; j < 6; j++) {
        const value = row[j]!;
        if (!Number.isFinite(value)) throw new BargeError(`damping[${i}][${j}]`, `must be finite, got ${value}`);
        damping[i]![j]! += value;
      }
    }
  }
  return damping;
}

function positive(value: number, field: string): void {
  if (!(value > 0) || !Number.isFinite(value)) {
    throw new BargeError(field, `must be a positive finite number (SI units), got ${value}`);
  }
}

function zeros6(): number[][] {
  return Array.from({ length: 6 }, () => [0, 0, 0, 0, 0, 0]);
}
