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
import type { Complex } from '../../math/complex.js';
import { defaultEnvironment, type Environment } from '../../environment/environment.js';
import { encounterFrequency } from '../../environment/waves.js';
import { ignoreWarnings, type WarningHandler } from '../../warnings.js';
import { JensenInputError, prepareJensenHull, type JensenHull, type JensenHullParams, type JensenOptions } from './hull.js';

/** The regular wave seen by the hull. */
export interface JensenWave {
  /** Circular wave frequency ω [rad/s] (absolute, not encounter), ≥ 0. */
  omega: number;
  /** Propagation direction β [rad] relative to the ship's x axis: 0 following, π/2 beam from starboard, π head seas. */
  heading: number;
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
 * See `jensenResponseInto` for the formulas.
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
