/**
 * Closed-form heave, pitch and roll of a monohull in regular waves after Jensen, Mansour & Olsen (2004),
 * "Estimation of ship motions using closed-form expressions", Ocean Engineering 31, 61–85 (seed paper
 * Sect. 3.2 and 4.4), rewritten as complex transfer functions with phase.
 *
 * Frames and signs (CONVENTIONS.md): body x to the bow, y to port, z up, origin on the calm waterplane at
 * the middle of the waterline length; heave up; roll positive port side up; pitch positive bow down (both
 * right-handed); e^{+iωt}; a complex amplitude's phase is a lead relative to the wave crest at the body
 * origin. The wave heading β is the propagation direction relative to the ship's x axis: 0 following seas,
 * 90° waves travelling from starboard to port, 180° head seas.
 */
import type { Complex } from '../math/complex.js';
import { defaultEnvironment, type Environment } from '../environment/environment.js';
import { encounterFrequency, encounterFrequencyFromWaveNumber, type RegularWave } from '../environment/waves.js';
import { ignoreWarnings, type WarningHandler } from '../warnings.js';
import { VesselHydroError } from '../errors.js';
import { ClosedFormModel } from './model.js';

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

/** The regular wave seen by the hull. */
export interface JensenWave {
  /** Circular wave frequency ω [rad/s] (absolute, not encounter), ≥ 0. */
  omega: number;
  /** Propagation direction β [rad] relative to the ship's x axis: 0 following, π/2 beam from starboard, π head seas. */
  heading: number;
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

/** Complex amplitudes per metre of wave amplitude at the body origin: heave [m/m], pitch and roll [rad/m]. */
export interface JensenMotions {
  /** Heave (up) per metre of wave amplitude [m/m]. */
  heave: Complex;
  /** Pitch (bow down positive) per metre of wave amplitude [rad/m]. */
  pitch: Complex;
  /** Roll (port side up positive) per metre of wave amplitude [rad/m]. */
  roll: Complex;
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
 * quantity of the model. Build with {@link prepareJensenHull}; evaluate with {@link jensenResponseInto}.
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
  const env = options.environment ?? defaultEnvironment;
  const { rho, g } = env;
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

  // Two prisms (Jensen et al. 2004, Sect. 4): full breadth B over δL, breadth γB over (1 − δ)L, same draft,
  // areas in ratio γ, so that the waterplane is C_wp L B and the volume C_b L B T.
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
  gamma = Math.min(gamma, 1);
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

/** sin(u)/u, exact at 0. */
function sinc(u: number): number {
  const a = Math.abs(u);
  if (a < 1e-4) return 1 - (u * u) / 6;
  return Math.sin(u) / u;
}

/** (sin u − u cos u)/u², odd in u, ≈ u/3 near 0 (series below 0.05 avoids the cancellation). */
function pitchShape(u: number): number {
  if (Math.abs(u) < 0.05) {
    const u2 = u * u;
    return u * (1 / 3 - u2 * (1 / 30 - u2 * (1 / 840 - u2 / 45360)));
  }
  return (Math.sin(u) - u * Math.cos(u)) / (u * u);
}

/** Encounter frequency ω_e = ω − k U cos β = ω (1 − Fn √(kL) cos β) [rad/s] (deep water; negative when overtaking). */
export function jensenEncounterFrequency(omega: number, heading: number, speed: number, g = 9.81): number {
  return encounterFrequency(omega, heading, speed, { g, depth: Infinity });
}

/**
 * Evaluates the model for one wave and writes, from `offset`, the complex amplitudes per metre of wave
 * amplitude [heave.re, heave.im, pitch.re, pitch.im, roll.re, roll.im] into `out`. Allocates nothing.
 * Returns the encounter frequency ω_e [rad/s] at which the motions oscillate in the ship's frame.
 *
 * Heave and pitch (Jensen et al. 2004, Sect. 2–3): a box of length L, breadth C_b B and draft T with sectional
 * added mass equal to the displaced mass, sectional damping from the far-field wave-amplitude ratio
 * A = 2 sin(½ k B α²) e^{−k T α²}, and the Smith factor κ = e^{−kT} (the pressure decay at the keel under
 * the actual wave, as in the NetSSE coding of the paper; codings with e^{−k_e T} leave short beam-sea waves
 * with heave ½ instead of 0). With α = 1 − Fn √(kL) cos β, the
 * sectional transfer function is Q = [(1 − kT) + i A²/(k B α³)] / [(1 − 2kTα²) + i A²/(k B α²)], whose modulus
 * is the paper's f·η; integrating over the length with the wave's phase e^{−i k x cos β} gives
 * heave = κ Q · sin(u)/u and pitch = i κ Q (6/L)(sin u − u cos u)/u² with u = ½ k L cos β (signed, so pitch
 * changes sign between head and following seas; the paper's k_e = |k cos β| is the modulus). Both tend to
 * their analytic limits as cos β → 0 (no division by k_e).
 *
 * Roll (Sect. 4): two prisms, sectional damping from the paper's B/T fits, exciting moment from the Haskind
 * relation √(ρ g² b44/ω_e) per unit length, its phase taken as that of the wave slope −i sin β (the moment a
 * quasi-static hull would feel), the full-breadth prism aft of the narrow one, and
 * roll = M / [C44 (1 − ω_e²/ω_N²) + i ω_e B44].
 *
 * Overtaking waves (ω_e < 0): the section dynamics are evaluated at |ω_e| and conjugated, so that
 * Re{X e^{iω_e t}} is the physical response; ω_e = 0 gives zero roll.
 */
export function jensenResponseInto(hull: JensenHull, omega: number, heading: number, out: Float64Array, offset = 0): number {
  const { g, length: L, draft: T, boxBreadth: Bx } = hull;
  const k = (omega * omega) / g;
  const cosB = Math.cos(heading);
  const sinB = Math.sin(heading);
  const alpha = 1 - hull.froudeNumber * Math.sqrt(k * L) * cosB;
  const omegaE = alpha * omega;
  const a = Math.abs(alpha);
  const conjugate = alpha < 0 ? -1 : 1;

  // Section dynamics, written with sinc so that α → 0 and k → 0 stay finite:
  // A²/(kBα²) = kBα² sinc²(u) e^{−2kTα²}, A²/(kBα³) = kBα sinc²(u) e^{−2kTα²}, u = ½kBα².
  const a2 = a * a;
  const su = sinc(0.5 * k * Bx * a2);
  const damping = k * Bx * a * su * su * Math.exp(-2 * k * T * a2);
  const nRe = 1 - k * T;
  const nIm = damping;
  const dRe = 1 - 2 * k * T * a2;
  const dIm = damping * a;
  const den = dRe * dRe + dIm * dIm;
  const smith = Math.exp(-k * T);
  const qRe = (smith * (nRe * dRe + nIm * dIm)) / den;
  const qIm = (conjugate * smith * (nIm * dRe - nRe * dIm)) / den;

  const u = 0.5 * k * L * cosB;
  const heaveShape = sinc(u);
  const pitchFactor = (6 / L) * pitchShape(u);
  out[offset] = qRe * heaveShape;
  out[offset + 1] = qIm * heaveShape;
  out[offset + 2] = -qIm * pitchFactor; // i·Q·factor
  out[offset + 3] = qRe * pitchFactor;

  const w = Math.abs(omegaE);
  if (!(w > 1e-9) || sinB === 0) {
    out[offset + 4] = 0;
    out[offset + 5] = 0;
    return omegaE;
  }
  const delta = hull.prismaticLengthRatio;
  const w0 = w * hull.omegaScale0;
  const w1 = w * hull.omegaScale1;
  const lnB0 = hull.lnPrefactor0 + hull.fitB0 * Math.pow(w0, -1.3) + hull.fitD0 * Math.log(w0);
  const lnB1 = hull.lnPrefactor1 + hull.fitB1 * Math.pow(w1, -1.3) + hull.fitD1 * Math.log(w1);
  const b44 = L * (delta * Math.exp(lnB0) + (1 - delta) * Math.exp(lnB1)) + hull.additionalRollDamping;
  // Haskind: sectional moment amplitude √(ρ g² b44 / ω_e), computed in logs (b44 underflows at low ω_e).
  const lnHaskind = Math.log((hull.rho * g * g) / w);
  const m0 = Math.exp(0.5 * (lnHaskind + lnB0));
  const m1 = Math.exp(0.5 * (lnHaskind + lnB1));
  // Length integrals ∫ e^{−i k x cos β} dx over the aft prism [−L/2, −L/2 + δL] and the fore prism [−L/2 + δL, L/2].
  const kx = k * cosB;
  const len0 = delta * L;
  const len1 = (1 - delta) * L;
  const c0 = -0.5 * L + 0.5 * len0;
  const c1 = 0.5 * len0;
  const s0 = m0 * len0 * sinc(0.5 * kx * len0);
  const s1 = m1 * len1 * sinc(0.5 * kx * len1);
  const sRe = s0 * Math.cos(kx * c0) + s1 * Math.cos(kx * c1);
  const sIm = -(s0 * Math.sin(kx * c0) + s1 * Math.sin(kx * c1));
  // M = −i sin β · S
  const mRe = sinB * sIm;
  const mIm = -sinB * sRe;
  const ratio = w / hull.naturalRollFrequency;
  const rRe = hull.rollRestoring * (1 - ratio * ratio);
  const rIm = conjugate * w * b44;
  const rDen = rRe * rRe + rIm * rIm;
  out[offset + 4] = (mRe * rRe + mIm * rIm) / rDen;
  out[offset + 5] = (mIm * rRe - mRe * rIm) / rDen;
  return omegaE;
}

function checkWave(wave: Readonly<JensenWave>, onWarning: WarningHandler): void {
  if (wave === null || typeof wave !== 'object') {
    throw new JensenInputError('wave', 'jensenMotions: wave must be an object { omega [rad/s], heading [rad] }');
  }
  if (typeof wave.omega !== 'number' || !(wave.omega >= 0) || !Number.isFinite(wave.omega)) {
    throw new JensenInputError('wave.omega', `jensenMotions: wave.omega must be a finite circular frequency ≥ 0 in rad/s, got ${String(wave.omega)}`);
  }
  if (typeof wave.heading !== 'number' || !Number.isFinite(wave.heading)) {
    throw new JensenInputError('wave.heading', `jensenMotions: wave.heading must be a finite angle in rad (relative to the ship's x axis; 0 following, π head seas), got ${String(wave.heading)}`);
  }
  if (Math.abs(wave.heading) > 4 * Math.PI) {
    onWarning({
      code: 'jensen.heading-looks-like-degrees',
      message: `jensenMotions: wave.heading = ${wave.heading} rad looks like an angle in degrees; pass radians (headingDeg · π/180).`,
    });
  }
  if (wave.omega > 2 * Math.PI) {
    onWarning({
      code: 'jensen.omega-looks-like-period',
      message: `jensenMotions: wave.omega = ${wave.omega} rad/s is a wave shorter than 1 s; if this is a period in s, pass omega = 2π/period.`,
    });
  }
}

/** Warns once when the wave is long enough for finite depth to matter (k h < π) while the model is deep-water. */
export function jensenDepthWarning(omega: number, env: Environment, onWarning: WarningHandler): void {
  if (env.depth === Infinity || omega === 0) return;
  const kh = ((omega * omega) / env.g) * env.depth;
  if (kh < Math.PI) {
    onWarning({
      code: 'jensen.finite-depth',
      message:
        `jensenMotions: the closed-form model is deep-water, but this wave has k·h = ${kh.toFixed(3)} < π in depth ` +
        `${env.depth} m (wavelength above twice the depth); its motions are deep-water estimates.`,
    });
  }
}

/**
 * Closed-form heave, pitch and roll of a monohull in a regular wave (API.md): complex amplitudes per metre of
 * wave amplitude at the body origin (middle of the waterline length, on the waterplane), e^{+iωt} in the
 * ship's frame at the encounter frequency, phase = lead relative to the wave crest at the body origin.
 * See {@link jensenResponseInto} for the formulas.
 *
 * Known deficiencies, stated by Jensen et al. (2004) from comparisons with strip theory and model tests
 * (seed paper Sect. 3.2), and not corrected here:
 * - heave is too small for λ/L ≤ 1;
 * - pitch is too large around λ/L = 1 for Froude numbers above 0.2;
 * - roll is too large around the resonance frequency (use `criticalDampingPercent` to calibrate).
 * Further limits of the model: no coupling between heave and pitch, no sway/yaw, a box-shaped hull for heave
 * and pitch; deep water only; the Haskind roll moment vanishes for very long waves instead of tending to the
 * wave slope, so roll is underestimated far below resonance (the fits fall like e^{−c ω̂^−1.3}: for a hull whose
 * natural roll frequency has ω̂_N = ω_N √(B/2g) well below 0.5, e.g. a small GMt, the excitation at resonance
 * is almost nil and the roll peak moves to shorter periods); the roll moment's phase is the wave-slope
 * phase (the Haskind relation gives only its modulus); the paper's two B/T branches of the roll-damping fit do
 * not meet at B/T = 3, so roll jumps there; B/T outside [1, 6] is clamped with a `jensen.bt-clamped` warning.
 * This version differs from the Vessel.js `WaveMotion` code in that it returns phases (Vessel.js used
 * β = |β_wave − ψ|, k_e = |k cos β| and moduli only, so pitch had the same sign in head and following seas and
 * roll the same sign for waves from port and starboard, which its pages patched by hand), keeps finite limits in beam seas (Vessel.js chose
 * its beam-sea branch on the absolute wave heading being exactly 90° or 270°) and at zero encounter frequency,
 * and evaluates the damping fits at the non-dimensional ω̂ = ω_e √(B/2g) (Vessel.js used ω_e in rad/s, which
 * breaks Froude scaling and differs by the factor √(B/2g), ≈ 1 for B ≈ 20 m).
 * A `RegularWave` can be passed as `wave` only for a ship heading 0: its heading is earth-frame.
 * The body origin is mid-length; move results to another point with heave + roll·y − pitch·x.
 *
 * @param hullParams main particulars (SI)
 * @param wave circular frequency [rad/s] and heading relative to the ship [rad]
 * @param options `onWarning` for clamps, `environment` for ρ and g
 * @throws JensenInputError for missing, non-finite or non-physical parameters
 */
export function jensenMotions(
  hullParams: Readonly<JensenHullParams>,
  wave: Readonly<JensenWave>,
  options: JensenOptions = {},
): JensenMotions {
  const onWarning = options.onWarning ?? ignoreWarnings;
  checkWave(wave, onWarning);
  const hull = prepareJensenHull(hullParams, options);
  jensenDepthWarning(wave.omega, options.environment ?? defaultEnvironment, onWarning);
  const out = new Float64Array(6);
  jensenResponseInto(hull, wave.omega, wave.heading, out, 0);
  return {
    heave: { re: out[0] as number, im: out[1] as number },
    pitch: { re: out[2] as number, im: out[3] as number },
    roll: { re: out[4] as number, im: out[5] as number },
  };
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

/** Where a vessel is and how it sails: earth-frame position of its body origin at t = 0 [m], heading ψ [rad]. */
export interface JensenVesselPlacement {
  /** Earth x of the body origin at t = 0 [m]; default 0. */
  x?: number;
  /** Earth y of the body origin at t = 0 [m]; default 0. */
  y?: number;
  /** Heading ψ of the body x axis, counterclockwise from earth x [rad]; default 0. It is the pose's yaw. */
  heading?: number;
}

/** Options of {@link JensenVessel}. */
export interface JensenVesselOptions extends JensenOptions {
  /** Whether the body origin advances at the hull's speed along its heading (default true). The motions are the same either way. */
  translate?: boolean;
}

/**
 * Writes a pose [x, y, z, roll, pitch, yaw] into `out` from complex amplitudes per metre (`amplitudes` at
 * `ampOffset`: heave, pitch, roll as re/im pairs), the wave amplitude [m] and the total phase
 * ω_e t + φ_s [rad] of the wave at the body origin (seed paper Eq. 1: η = Re{ξ A e^{i phase}}).
 * x, y and yaw are not touched. Allocates nothing.
 */
export function jensenPoseInto(
  out: Float64Array,
  outOffset: number,
  amplitudes: Float64Array,
  ampOffset: number,
  waveAmplitude: number,
  phase: number,
): void {
  const c = waveAmplitude * Math.cos(phase);
  const s = waveAmplitude * Math.sin(phase);
  out[outOffset + 2] = (amplitudes[ampOffset] as number) * c - (amplitudes[ampOffset + 1] as number) * s;
  out[outOffset + 4] = (amplitudes[ampOffset + 2] as number) * c - (amplitudes[ampOffset + 3] as number) * s;
  out[outOffset + 3] = (amplitudes[ampOffset + 4] as number) * c - (amplitudes[ampOffset + 5] as number) * s;
}

/**
 * One vessel in a regular wave over time (the process of seed paper Sect. 4.4): its closed-form amplitudes,
 * recomputed whenever the wave or the hull changes, and its pose, point motions and accelerations at any time.
 * The wave at the moving body origin is A cos(ω_e t + φ_s), φ_s = φ0 − k (x0 cos β_w + y0 sin β_w), so every
 * motion η_i(t) = Re{ξ_i A e^{i(ω_e t + φ_s)}} (seed paper Eq. 1 with the spatial phase).
 * A {@link MotionModel} of one body (closed form: `poseAt(t)`); its placement (x, y, heading) is the constructor's
 * `placement`, and `pose` is the earth-frame pose of the body origin, placement included.
 */
export class JensenVessel extends ClosedFormModel {
  /** Number of bodies: 1. */
  readonly bodyCount = 1;
  /** Earth-frame pose at {@link time}: x, y, z (heave) [m], roll, pitch, yaw (= heading ψ) [rad]. Updated in place. */
  readonly pose = new Float64Array(6);
  private hull: JensenHull;
  private currentWave: RegularWave;
  private x0: number;
  private y0: number;
  private psi: number;
  private readonly translate: boolean;
  private readonly options: JensenOptions;
  /** Complex amplitudes per metre [heave.re, heave.im, pitch.re, pitch.im, roll.re, roll.im]. */
  readonly amplitudes = new Float64Array(6);
  private omegaE = 0;
  private spatialPhase = 0;

  /** Prepares the hull and computes its amplitudes in `wave` for a body placed at earth (x, y) [m] with heading ψ [rad]; throws JensenInputError for invalid hull parameters. */
  constructor(hullParams: Readonly<JensenHullParams>, wave: RegularWave, placement: Readonly<JensenVesselPlacement> = {}, options: JensenVesselOptions = {}) {
    super('JensenVessel');
    this.options = { onWarning: options.onWarning, environment: options.environment };
    this.translate = options.translate ?? true;
    this.hull = prepareJensenHull(hullParams, this.options);
    this.currentWave = wave;
    this.x0 = placement.x ?? 0;
    this.y0 = placement.y ?? 0;
    this.psi = placement.heading ?? 0;
    this.recompute();
    this.reset();
  }

  /** The current wave. */
  get wave(): RegularWave {
    return this.currentWave;
  }

  /** Wave heading relative to the ship β = β_wave − ψ [rad]. */
  get relativeHeading(): number {
    return this.currentWave.heading - this.psi;
  }

  /** Encounter frequency ω_e [rad/s]. */
  get encounterFrequency(): number {
    return this.omegaE;
  }

  /** The prepared hull (validated parameters and model constants). */
  get preparedHull(): JensenHull {
    return this.hull;
  }

  /** Complex amplitudes per metre of wave amplitude at the body origin (relative to the wave there). */
  get motions(): JensenMotions {
    const a = this.amplitudes;
    return {
      heave: { re: a[0] as number, im: a[1] as number },
      pitch: { re: a[2] as number, im: a[3] as number },
      roll: { re: a[4] as number, im: a[5] as number },
    };
  }

  /** Replaces the wave and recomputes the amplitudes. */
  setWave(wave: RegularWave): void {
    this.currentWave = wave;
    this.recompute();
  }

  /** Replaces the hull parameters (e.g. after scaling the ship) and recomputes the amplitudes. */
  setHull(hullParams: Readonly<JensenHullParams>): void {
    this.hull = prepareJensenHull(hullParams, this.options);
    this.recompute();
  }

  /** Moves or turns the vessel (position at t = 0, heading) and recomputes. */
  setPlacement(placement: Readonly<JensenVesselPlacement>): void {
    this.x0 = placement.x ?? this.x0;
    this.y0 = placement.y ?? this.y0;
    this.psi = placement.heading ?? this.psi;
    this.recompute();
  }

  private recompute(): void {
    const wave = this.currentWave;
    jensenDepthWarning(wave.omega, wave.environment, this.options.onWarning ?? ignoreWarnings);
    const beta = wave.heading - this.psi;
    jensenResponseInto(this.hull, wave.omega, beta, this.amplitudes, 0);
    // Encounter frequency of the actual surface at the moving origin (the wave's own k, finite depth included).
    this.omegaE = encounterFrequencyFromWaveNumber(wave.omega, wave.k, beta, this.hull.speed);
    this.spatialPhase = wave.phase - wave.k * (this.x0 * Math.cos(wave.heading) + this.y0 * Math.sin(wave.heading));
    this.refreshPose();
  }

  /** Total phase ω_e t + φ_s [rad] of the wave at the body origin at time t [s]. */
  phaseAt(t: number): number {
    return this.omegaE * t + this.spatialPhase;
  }

  /**
   * Pose at time t [s]: [x, y, z (heave), roll, pitch, yaw], earth frame, m and rad; the origin advances at the
   * hull speed along the heading unless `translate: false`. Writes into `out` and returns it; allocates nothing.
   */
  poseAt(t: number, out: Float64Array): Float64Array {
    const travelled = this.translate ? this.hull.speed * t : 0;
    out[0] = this.x0 + travelled * Math.cos(this.psi);
    out[1] = this.y0 + travelled * Math.sin(this.psi);
    out[5] = this.psi;
    jensenPoseInto(out, 0, this.amplitudes, 0, this.currentWave.amplitude, this.phaseAt(t));
    return out;
  }

  /**
   * Complex vertical displacement amplitude [m] of the body point (x, y) [m, body frame] relative to the wave at
   * the body origin, per metre of wave amplitude: heave + roll·y − pitch·x (small angles).
   */
  verticalTransferAt(x: number, y: number): Complex {
    const a = this.amplitudes;
    return {
      re: (a[0] as number) + (a[4] as number) * y - (a[2] as number) * x,
      im: (a[1] as number) + (a[5] as number) * y - (a[3] as number) * x,
    };
  }

  /** Vertical displacement [m] at time t [s] of the body point (x, y) [m, body frame]. */
  verticalDisplacementAt(x: number, y: number, t: number): number {
    const h = this.verticalTransferAt(x, y);
    const p = this.phaseAt(t);
    return this.currentWave.amplitude * (h.re * Math.cos(p) - h.im * Math.sin(p));
  }

  /** Vertical velocity [m/s] at time t [s] of the body point (x, y) [m, body frame]. */
  verticalVelocityAt(x: number, y: number, t: number): number {
    const h = this.verticalTransferAt(x, y);
    const p = this.phaseAt(t);
    return -this.omegaE * this.currentWave.amplitude * (h.re * Math.sin(p) + h.im * Math.cos(p));
  }

  /** Vertical acceleration [m/s²] at time t [s] of the body point (x, y) [m, body frame]: −ω_e² × displacement. */
  verticalAccelerationAt(x: number, y: number, t: number): number {
    return -this.omegaE * this.omegaE * this.verticalDisplacementAt(x, y, t);
  }

  /** Amplitude of the vertical acceleration [m/s²] of the body point (x, y) [m, body frame] in the current wave. */
  verticalAccelerationAmplitudeAt(x: number, y: number): number {
    const h = this.verticalTransferAt(x, y);
    return this.omegaE * this.omegaE * this.currentWave.amplitude * Math.hypot(h.re, h.im);
  }
}
