/**
 * The hull of the closed-form model of Jensen, Mansour & Olsen (2004), "Estimation of ship motions using closed-form
 * expressions", Ocean Engineering 31, 61–85: its main particulars, their validation and every wave-independent
 * quantity of the model, prepared once (formulas: `motions.ts`; the vessel over time: `vessel.ts`).
 */
import { defaultEnvironment, type Environment } from '../../environment/environment.js';
import { ignoreWarnings, type WarningHandler } from '../../warnings.js';
import { VesselHydroError } from '../../errors.js';

/**
 * Main particulars of the hull, as in the floating condition (see {@link jensenParamsFromFloatingCondition}).
 * Scaling a ship changes these, and therefore its response.
 */
export interface JensenHullParams {
  /** Waterline length L [m]. */
  length: number;
  /** Waterline breadth B [m]. */
  beam: number;
  /** Mean draft T [m]. */
  draft: number;
  /** Block coefficient C_b = ∇/(L B T) [-]. */
  blockCoefficient: number;
  /** Waterplane area coefficient C_wp = A_wp/(L B) [-]. */
  waterplaneCoefficient: number;
  /** Transverse metacentric height GM_t [m], > 0. */
  gmt: number;
  /** Forward speed U [m/s]; default 0. */
  speed?: number;
  /**
   * Length ratio δ [-] of the full-breadth prism in the two-prism roll model (Jensen et al. 2004, Sect. 4);
   * the rest of the length has breadth γB with γ = (C_wp − δ)/(1 − δ). Default 0.6 (the value in the Vessel.js
   * specification files).
   */
  prismaticLengthRatio?: number;
  /** Additional (viscous) roll damping as a percentage of critical roll damping [%]; default 20. */
  criticalDampingPercent?: number;
  /** Roll radius of gyration including added inertia [m]; default 0.40 B. Ignored when `naturalRollPeriod` is given. */
  rollRadiusOfGyration?: number;
  /** Natural roll period T_N [s]; default 2π r/√(g GM_t) with r = `rollRadiusOfGyration`. */
  naturalRollPeriod?: number;
}

/** Options of {@link jensenMotions} and of the classes built on it. */
export interface JensenOptions {
  /**
   * Receives clamp and validity warnings: `jensen.bt-clamped`, `jensen.breadth-ratio-clamped`, `jensen.finite-depth`,
   * and from `jensenMotions` `jensen.heading-looks-like-degrees`, `jensen.omega-looks-like-period`.
   */
  onWarning?: WarningHandler;
  /** Density and gravity (default sea water, 9.81 m/s²). The model itself is deep-water. */
  environment?: Environment;
}

/** Thrown for hull parameters the model cannot use; `field` is the parameter's path, e.g. `hullParams.gmt`. */
export class JensenInputError extends VesselHydroError {
  /** Path of the offending parameter, e.g. `hullParams.gmt`, `wave.omega`, `vessels[3].hull.draft`. */
  declare readonly field: string;
  /** Creates the error (code `jensen.invalid-input`) for parameter path `field` with its message. */
  constructor(field: string, message: string) {
    super('jensen.invalid-input', message, { field });
    this.name = 'JensenInputError';
  }
}

/** Range of B/T over which Jensen et al. (2004) fitted the sectional roll damping. */
const BT_MIN = 1;
const BT_MAX = 6;
/** Smallest breadth ratio γ of the narrow prism accepted before clamping. */
const GAMMA_MIN = 1 / 6;
const DEFAULT_PRISMATIC_LENGTH_RATIO = 0.6;
const DEFAULT_CRITICAL_DAMPING_PERCENT = 20;
const DEFAULT_RELATIVE_ROLL_GYRATION = 0.4;
const COEFFICIENT_SLACK = 1e-9;

/**
 * A hull prepared once for repeated evaluation: validated parameters and every wave-independent
 * quantity of the model. Build with {@link prepareJensenHull}; evaluate with `jensenResponseInto`.
 */
export interface JensenHull {
  /** A copy of the parameters the hull was prepared from. */
  readonly params: Readonly<JensenHullParams>;
  /** L, B, T [m], C_b [-], speed U [m/s], Froude number U/√(gL). */
  readonly length: number;
  /** Waterline breadth B [m]. */
  readonly beam: number;
  /** Mean draft T [m]. */
  readonly draft: number;
  /** Block coefficient C_b [-] (clamped to ≤ 1). */
  readonly blockCoefficient: number;
  /** Forward speed U [m/s]. */
  readonly speed: number;
  /** Froude number Fn = U/√(gL) [-]. */
  readonly froudeNumber: number;
  /** Breadth of the equivalent box C_b·B [m] used for heave and pitch (Jensen et al. 2004, Sect. 2). */
  readonly boxBreadth: number;
  /** Two-prism roll model: δ, γ, sectional areas A0, A1 [m²], breadths B0 = B, B1 = γB [m]. */
  readonly prismaticLengthRatio: number;
  /** Breadth ratio γ = (C_wp − δ)/(1 − δ) [-] of the narrow prism (clamped to [1/6, 1]). */
  readonly breadthRatio: number;
  /** Sectional area A0 of the full-breadth prism [m²]. */
  readonly area0: number;
  /** Sectional area A1 = γ A0 of the narrow prism [m²]. */
  readonly area1: number;
  /** B/T used in the damping fits for each prism (after clamping to [1, 6]). */
  readonly fitBreadthDraftRatio0: number;
  /** B1/T = γB/T [-] of the narrow prism used in its damping fit (clamped to [1, 6]). */
  readonly fitBreadthDraftRatio1: number;
  /** Roll restoring C44 = ρ g ∇ GM_t [N·m/rad], natural roll frequency ω_N [rad/s], additional damping [N·m·s/rad]. */
  readonly rollRestoring: number;
  /** Natural roll frequency ω_N = 2π/T_N [rad/s]. */
  readonly naturalRollFrequency: number;
  /** Additional (viscous) roll damping, the given percentage of critical C44 T_N/π [N·m·s/rad]. */
  readonly additionalRollDamping: number;
  /** Water density [kg/m³] and gravity [m/s²] the hull was prepared with. */
  readonly rho: number;
  /** Gravity [m/s²]. */
  readonly g: number;
  /** ln(ρ A_i B_i² √(2g/B_i) a_i) of each prism's damping fit (a_i from B_i/T), ln of N·s per unit length. */
  readonly lnPrefactor0: number;
  /** The same logarithm for the narrow prism (A1, B1 = γB). */
  readonly lnPrefactor1: number;
  /** Exponents b_i and d_i of each prism's damping fit a exp(b ω̂^−1.3) ω̂^d [-]. */
  readonly fitB0: number;
  /** Exponent d0 of the full-breadth prism fit [-]. */
  readonly fitD0: number;
  /** Exponent b1 of the narrow prism fit [-]. */
  readonly fitB1: number;
  /** Exponent d1 of the narrow prism fit [-]. */
  readonly fitD1: number;
  /** √(B_i/2g) [s]: ω̂_i = ω_e · omegaScale_i. */
  readonly omegaScale0: number;
  /** √(B1/2g) of the narrow prism [s]. */
  readonly omegaScale1: number;
}

function requirePositive(field: string, value: unknown, what: string): number {
  if (typeof value !== 'number' || !(value > 0) || !Number.isFinite(value)) {
    throw new JensenInputError(field, `jensenMotions: ${field} must be ${what}, got ${String(value)}`);
  }
  return value;
}

/**
 * Sectional roll-damping fit coefficients a, b, d of Jensen et al. (2004) for breadth/draft ratio `bt` in [1, 6]:
 * b̂44 = a exp(b ω̂^−1.3) ω̂^d. The two branches (B/T below and above 3) are the paper's; they do not meet at 3.
 */
function rollDampingFit(bt: number): [number, number, number] {
  if (bt >= 3) return [0.256 * bt - 0.286, -0.11 * bt - 2.55, 0.033 * bt - 1.419];
  return [-3.94 * bt + 13.69, -2.12 * bt - 1.89, 1.16 * bt - 7.97];
}

function clampBreadthDraftRatio(which: string, bt: number, onWarning: WarningHandler): number {
  if (bt >= BT_MIN && bt <= BT_MAX) return bt;
  const clamped = Math.min(BT_MAX, Math.max(BT_MIN, bt));
  onWarning({
    code: 'jensen.bt-clamped',
    message:
      `jensenMotions: breadth/draft ratio ${bt.toFixed(3)} of the ${which} is outside the range [${BT_MIN}, ${BT_MAX}] ` +
      `of the roll-damping fits of Jensen et al. (2004); the fit is evaluated at B/T = ${clamped} instead, so the roll ` +
      `damping (and roll amplitude) is extrapolated. Heave and pitch are unaffected.`,
  });
  return clamped;
}

/**
 * Validates hull parameters and precomputes everything that does not depend on the wave. Clamps (B/T outside
 * the roll-damping fits, a narrow prism thinner than B/6) are reported once through `onWarning`.
 *
 * @throws JensenInputError naming the parameter that is missing, non-finite or non-physical
 */
export function prepareJensenHull(hullParams: Readonly<JensenHullParams>, options: JensenOptions = {}): JensenHull {
  const onWarning = options.onWarning ?? ignoreWarnings;
  const { rho, g } = options.environment ?? defaultEnvironment;
  const { L, B, T, cb, cwp, gmt, speed, delta, dampingPercent, naturalPeriod } = checkedParticulars(hullParams, g);
  const gamma = narrowPrismBreadthRatio(cwp, delta, onWarning);
  const area0 = (cb * B * T) / (delta + gamma * (1 - delta));
  const area1 = gamma * area0;
  const B1 = gamma * B;
  const bt0 = clampBreadthDraftRatio('full-breadth prism (B/T)', B / T, onWarning);
  const bt1 = clampBreadthDraftRatio('narrow prism (γB/T)', B1 / T, onWarning);
  const [a0, b0, d0] = rollDampingFit(bt0);
  const [a1, b1, d1] = rollDampingFit(bt1);
  // Sectional damping b44 = ρ A B² √(2g/B) · a exp(b ω̂^−1.3) ω̂^d with ω̂ = ω √(B/2g): the fit is
  // non-dimensional, so Froude-scaled hulls get Froude-scaled damping.
  const lnPrefactor0 = Math.log(rho * area0 * B * B * Math.sqrt((2 * g) / B) * a0);
  const lnPrefactor1 = Math.log(rho * area1 * B1 * B1 * Math.sqrt((2 * g) / B1) * a1);

  const volume = cb * L * B * T;
  const rollRestoring = rho * g * volume * gmt;
  const naturalRollFrequency = (2 * Math.PI) / naturalPeriod;
  // Critical damping 2√(C44 I44) = C44 T_N/π.
  const additionalRollDamping = (dampingPercent / 100) * ((rollRestoring * naturalPeriod) / Math.PI);

  return {
    params: { ...hullParams },
    length: L,
    beam: B,
    draft: T,
    blockCoefficient: cb,
    speed,
    froudeNumber: speed / Math.sqrt(g * L),
    boxBreadth: cb * B,
    prismaticLengthRatio: delta,
    breadthRatio: gamma,
    area0,
    area1,
    fitBreadthDraftRatio0: bt0,
    fitBreadthDraftRatio1: bt1,
    rollRestoring,
    naturalRollFrequency,
    additionalRollDamping,
    rho,
    g,
    lnPrefactor0,
    lnPrefactor1,
    fitB0: b0,
    fitD0: d0,
    fitB1: b1,
    fitD1: d1,
    omegaScale0: Math.sqrt(B / (2 * g)),
    omegaScale1: Math.sqrt(B1 / (2 * g)),
  };
}

/** The validated particulars of a hull, defaults filled in (see {@link JensenHullParams}; SI). */
interface CheckedParticulars {
  L: number;
  B: number;
  T: number;
  cb: number;
  cwp: number;
  gmt: number;
  speed: number;
  delta: number;
  dampingPercent: number;
  naturalPeriod: number;
}

/** Checks every hull parameter (throws JensenInputError naming it) and fills in the defaults; g [m/s²] for the roll period. */
function checkedParticulars(hullParams: Readonly<JensenHullParams>, g: number): CheckedParticulars {
  if (hullParams === null || typeof hullParams !== 'object') {
    throw new JensenInputError('hullParams', 'jensenMotions: hullParams must be an object { length, beam, draft, blockCoefficient, waterplaneCoefficient, gmt }');
  }
  const L = requirePositive('hullParams.length', hullParams.length, 'a positive waterline length in m');
  const B = requirePositive('hullParams.beam', hullParams.beam, 'a positive waterline breadth in m');
  const T = requirePositive('hullParams.draft', hullParams.draft, 'a positive draft in m');
  const cbGiven = requirePositive('hullParams.blockCoefficient', hullParams.blockCoefficient, 'a block coefficient in (0, 1]');
  const cwpGiven = requirePositive('hullParams.waterplaneCoefficient', hullParams.waterplaneCoefficient, 'a waterplane coefficient in (0, 1]');
  const cb = Math.min(cbGiven, 1);
  const cwp = Math.min(cwpGiven, 1);
  // Hydrostatics of a box give coefficients of 1 + a few ulp: accept those as 1.
  if (cbGiven > 1 + COEFFICIENT_SLACK) throw new JensenInputError('hullParams.blockCoefficient', `jensenMotions: hullParams.blockCoefficient must be a block coefficient in (0, 1], got ${cbGiven}`);
  if (cwpGiven > 1 + COEFFICIENT_SLACK) throw new JensenInputError('hullParams.waterplaneCoefficient', `jensenMotions: hullParams.waterplaneCoefficient must be a waterplane coefficient in (0, 1], got ${cwpGiven}`);
  const gmt = requirePositive('hullParams.gmt', hullParams.gmt, 'a positive transverse metacentric height in m (GMt ≤ 0 is an unstable ship with no roll period)');
  const speed = hullParams.speed ?? 0;
  if (typeof speed !== 'number' || !Number.isFinite(speed)) {
    throw new JensenInputError('hullParams.speed', `jensenMotions: hullParams.speed must be a finite forward speed in m/s, got ${String(speed)}`);
  }
  const delta = hullParams.prismaticLengthRatio ?? DEFAULT_PRISMATIC_LENGTH_RATIO;
  if (typeof delta !== 'number' || !(delta > 0 && delta < 1)) {
    throw new JensenInputError('hullParams.prismaticLengthRatio', `jensenMotions: hullParams.prismaticLengthRatio must be a length ratio in (0, 1), got ${String(delta)}`);
  }
  const dampingPercent = hullParams.criticalDampingPercent ?? DEFAULT_CRITICAL_DAMPING_PERCENT;
  if (typeof dampingPercent !== 'number' || !(dampingPercent >= 0) || !Number.isFinite(dampingPercent)) {
    throw new JensenInputError('hullParams.criticalDampingPercent', `jensenMotions: hullParams.criticalDampingPercent must be a percentage ≥ 0 of critical roll damping, got ${String(dampingPercent)}`);
  }
  let naturalPeriod: number;
  if (hullParams.naturalRollPeriod !== undefined) {
    naturalPeriod = requirePositive('hullParams.naturalRollPeriod', hullParams.naturalRollPeriod, 'a positive natural roll period in s');
  } else {
    const radius = hullParams.rollRadiusOfGyration === undefined
      ? DEFAULT_RELATIVE_ROLL_GYRATION * B
      : requirePositive('hullParams.rollRadiusOfGyration', hullParams.rollRadiusOfGyration, 'a positive roll radius of gyration in m');
    naturalPeriod = (2 * Math.PI * radius) / Math.sqrt(g * gmt);
  }
  return { L, B, T, cb, cwp, gmt, speed, delta, dampingPercent, naturalPeriod };
}

/**
 * Breadth ratio γ of the narrow prism of the two-prism roll model (Jensen et al. 2004, Sect. 4): full breadth B over
 * δL, breadth γB over (1 − δ)L, same draft, areas in ratio γ, so that the waterplane is C_wp L B and the volume
 * C_b L B T. Clamped to [1/6, 1] (below 1/6 with a `jensen.breadth-ratio-clamped` warning).
 */
function narrowPrismBreadthRatio(cwp: number, delta: number, onWarning: WarningHandler): number {
  let gamma = (cwp - delta) / (1 - delta);
  if (gamma < GAMMA_MIN) {
    onWarning({
      code: 'jensen.breadth-ratio-clamped',
      message:
        `jensenMotions: prismaticLengthRatio δ = ${delta} with waterplaneCoefficient ${cwp} gives a narrow-prism breadth ratio ` +
        `γ = (Cwp − δ)/(1 − δ) = ${gamma.toFixed(3)} below ${GAMMA_MIN.toFixed(3)}; γ is clamped to ${GAMMA_MIN.toFixed(3)} ` +
        `(volume kept, waterplane area no longer matches). Choose δ < Cwp to avoid this.`,
    });
    gamma = GAMMA_MIN;
  }
  return Math.min(gamma, 1);
}

/**
 * The fields of `ship.floatingCondition()` that the closed-form model needs (structural type: any object with
 * these numbers will do): waterline length and breadth [m], draft [m], C_b, C_wp [-], GM_t [m].
 */
export interface JensenFloatingConditionLike {
  /** Waterline length [m]. */
  lwl: number;
  /** Waterline breadth [m]. */
  bwl: number;
  /** Mean draft [m]. */
  draft: number;
  /** Block coefficient C_b [-]. */
  cb: number;
  /** Waterplane area coefficient C_wp [-]. */
  cwp: number;
  /** Transverse metacentric height GM_t [m]. */
  gmt: number;
}

/**
 * Maps a floating condition to {@link JensenHullParams}: length = lwl, beam = bwl, draft, blockCoefficient = cb,
 * waterplaneCoefficient = cwp, gmt; `extras` adds speed, damping and roll-model options. Re-run after the ship
 * is scaled or reloaded so that its response follows.
 *
 * @throws JensenInputError naming the floating-condition field that is missing or not a finite number
 */
export function jensenParamsFromFloatingCondition(
  fc: Readonly<JensenFloatingConditionLike>,
  extras: Readonly<Omit<Partial<JensenHullParams>, 'length' | 'beam' | 'draft' | 'blockCoefficient' | 'waterplaneCoefficient' | 'gmt'>> = {},
): JensenHullParams {
  if (fc === null || typeof fc !== 'object') {
    throw new JensenInputError('floatingCondition', 'jensenParamsFromFloatingCondition: expected the object returned by ship.floatingCondition()');
  }
  for (const key of ['lwl', 'bwl', 'draft', 'cb', 'cwp', 'gmt'] as const) {
    const v = fc[key];
    if (typeof v !== 'number' || !Number.isFinite(v)) {
      throw new JensenInputError(
        `floatingCondition.${key}`,
        `jensenParamsFromFloatingCondition: floatingCondition.${key} must be a finite number, got ${String(v)}; pass the result of ship.floatingCondition()`,
      );
    }
  }
  return {
    ...extras,
    length: fc.lwl,
    beam: fc.bwl,
    draft: fc.draft,
    blockCoefficient: fc.cb,
    waterplaneCoefficient: fc.cwp,
    gmt: fc.gmt,
  };
}
