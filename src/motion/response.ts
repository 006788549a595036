/**
 * Responses of bodies in irregular seas: response spectra S_r(ω) = Σⱼ wⱼ |H(ω, β0 + θⱼ − ψ)|² S_ζ(ω)
 * (spreading quadrature wⱼ, θⱼ), their statistics (significant value 4√m0, RMS, zero-crossing period,
 * most probable maximum), and time histories by superposition of the sea's own components, so that the
 * motions drawn are those of the drawn ocean.
 *
 * Transfer functions are callbacks `(omega, heading, dof) => Complex` — complex amplitude per metre of
 * wave amplitude, e^{+iωt}, phase relative to the wave crest at the earth origin (CONVENTIONS.md) — so both
 * `RaoTable.interpolate` and the closed-form model plug in, e.g.
 * `(w, b, dof) => dof === 2 ? jensenMotions(hull, { omega: w, heading: b }).heave : ZERO`.
 */
import type { Complex } from '../math/complex.js';
import { discretiseSpreading, type DirectionalSpreading, type SpectralMoments, type WaveSpectrum } from '../environment/spectra.js';
import type { IrregularSea } from '../environment/irregular.js';
import { defaultEnvironment, type Environment } from '../environment/environment.js';
import { encounterFrequency, encounterFrequencyFromWaveNumber, waveNumber } from '../environment/waves.js';
import { jensenResponseInto, prepareJensenHull, type JensenHullParams, type JensenOptions } from './jensen.js';
import { VesselHydroError } from '../errors.js';
import { ClosedFormModel, placeMotionInto, resolvePlacements, type BodyPlacement } from './model.js';
import { dofLabel } from '../hydro/dofs.js';
import { rotatePhasors } from '../math/phasor.js';

/** Complex transfer function of DOF `dof` [m/m or rad/m] at ω [rad/s] and wave heading β [rad] relative to the body x axis. */
export type TransferFunction = (omega: number, heading: number, dof: number) => Complex;

/** Anything with RaoTable's `interpolateAllInto` (interleaved re, im of every DOF at ω [rad/s], β [rad]). */
export interface RaoTableLike {
  /** Total DOFs of the table (6 per body). */
  readonly dofCount: number;
  /** Writes ξ(ω, β) of every DOF as interleaved (re, im), length 2·dofCount, into `out` and returns it; ω [rad/s], β [rad]. */
  interpolateAllInto(omega: number, heading: number, out: Float64Array): Float64Array;
}

/**
 * A transfer function from an RAO table (`RaoTable`, imported or solved): the table is interpolated once
 * per (ω, β) for all DOFs and the DOFs are served from that cache, so a 6N-DOF query costs one interpolation.
 */
export function transferFromRaoTable(table: RaoTableLike): TransferFunction {
  const buffer = new Float64Array(2 * table.dofCount);
  let lastOmega = NaN;
  let lastHeading = NaN;
  return (omega, heading, dof) => {
    if (omega !== lastOmega || heading !== lastHeading) {
      table.interpolateAllInto(omega, heading, buffer);
      lastOmega = omega;
      lastHeading = heading;
    }
    return { re: buffer[2 * dof]!, im: buffer[2 * dof + 1]! };
  };
}

/**
 * A 6-DOF transfer function from the closed-form model of Jensen et al. (2004) (`jensenMotions`): heave
 * (DOF 2), roll (3) and pitch (4) at the wave frequency ω and heading β relative to the ship; surge, sway and
 * yaw are zero. The hull is prepared once; one model evaluation serves the three DOFs of an (ω, β).
 */
export function transferFromJensen(hullParams: Readonly<JensenHullParams>, options: JensenOptions = {}): TransferFunction {
  const hull = prepareJensenHull(hullParams, options);
  const buffer = new Float64Array(6);
  let lastOmega = NaN;
  let lastHeading = NaN;
  return (omega, heading, dof) => {
    if (dof < 2 || dof > 4) return { re: 0, im: 0 };
    if (omega !== lastOmega || heading !== lastHeading) {
      jensenResponseInto(hull, omega, heading, buffer, 0);
      lastOmega = omega;
      lastHeading = heading;
    }
    // buffer: heave, pitch, roll (re, im each)
    const at = dof === 2 ? 0 : dof === 4 ? 2 : 4;
    return { re: buffer[at]!, im: buffer[at + 1]! };
  };
}

/** Thrown for an invalid response query (bad channel, DOF count, duration); the message says what to fix. Code `response.invalid`. */
export class ResponseError extends VesselHydroError {
  /** Creates the error with its message (name `ResponseError`) and, where there is one, the offending option. */
  constructor(message: string, field?: string) {
    super('response.invalid', message, field === undefined ? {} : { field });
    this.name = 'ResponseError';
  }
}

/**
 * A response quantity that is a linear combination of the DOFs, optionally differentiated in time:
 * r = (iω)^derivative Σ_d weights[d] ξ_d. Covers a DOF, the motion / velocity / acceleration of a point in
 * any direction, and the elongation (times a stiffness: tension) of a line between two bodies.
 */
export interface LinearChannel {
  /** Label for tables and plots, e.g. `'roll'`, `'crane tip vertical acceleration'`. */
  name: string;
  /** One real weight per DOF (length = dofCount). */
  weights: ArrayLike<number>;
  /** 0 displacement (default), 1 velocity, 2 acceleration. */
  derivative?: 0 | 1 | 2;
}

/** A response quantity with its own complex transfer function (ω [rad/s], heading β relative to the body [rad]). */
export interface CustomChannel {
  /** Label for tables and plots. */
  name: string;
  /** Complex transfer function per metre of wave amplitude; time derivatives are the caller's business. */
  transfer: (omega: number, heading: number) => Complex;
}

/** What a response statistic is computed for. */
export type ResponseChannel = LinearChannel | CustomChannel;

/** Channel for one DOF (0-based; body n owns 6n … 6n + 5: surge, sway, heave, roll, pitch, yaw). */
export function dofChannel(dof: number, dofCount: number, name?: string): LinearChannel {
  if (!Number.isInteger(dof) || dof < 0 || dof >= dofCount) throw new ResponseError(`dofChannel: dof must be an integer in 0 … ${dofCount - 1}, got ${dof}.`);
  const weights = new Float64Array(dofCount);
  weights[dof] = 1;
  return { name: name ?? dofLabel(dof, dofCount), weights };
}

/** One channel per DOF, 0 … dofCount − 1 (`dofChannel` names: surge … yaw, `body n …` for several bodies). */
export function dofChannels(dofCount: number): LinearChannel[] {
  if (!Number.isInteger(dofCount) || dofCount < 1) throw new ResponseError(`dofChannels: dofCount must be a positive integer (6 per body), got ${dofCount}.`);
  return Array.from({ length: dofCount }, (_, d) => dofChannel(d, dofCount));
}

/** A point of a body: body index and position relative to that body's origin [m] in the transfer function's axes. */
export interface BodyPoint {
  /** Body index n (DOFs 6n … 6n + 5); default 0. */
  body?: number;
  /** [x, y, z] relative to the body origin [m]. */
  point: readonly [number, number, number];
}

function unitDirection(where: string, direction: 'x' | 'y' | 'z' | readonly [number, number, number]): [number, number, number] {
  if (direction === 'x') return [1, 0, 0];
  if (direction === 'y') return [0, 1, 0];
  if (direction === 'z') return [0, 0, 1];
  if (!Array.isArray(direction) || direction.length !== 3) throw new ResponseError(`${where}: direction must be 'x', 'y', 'z' or a 3-vector, got ${String(direction)}.`);
  const norm = Math.hypot(direction[0], direction[1], direction[2]);
  if (!(norm > 0) || !Number.isFinite(norm)) throw new ResponseError(`${where}: direction vector must be non-zero and finite, got [${direction.join(', ')}].`);
  return [direction[0] / norm, direction[1] / norm, direction[2] / norm];
}

/**
 * Adds e · (ξ_t + θ × r) of body `body` into `weights` times `scale`: the small-angle displacement of a
 * point r of a rigid body along the unit vector e (Fossen 2011, eq. 2.32 linearised).
 */
function addPointWeights(where: string, weights: Float64Array, at: BodyPoint, e: readonly [number, number, number], scale: number): void {
  const body = at.body ?? 0;
  const base = 6 * body;
  if (!Number.isInteger(body) || body < 0 || base + 6 > weights.length) {
    throw new ResponseError(`${where}: body ${body} has no DOFs ${base} … ${base + 5} in a ${weights.length}-DOF model.`);
  }
  const [x, y, z] = at.point;
  if (![x, y, z].every(Number.isFinite)) throw new ResponseError(`${where}: point must be three finite coordinates in m, got [${at.point.join(', ')}].`);
  // θ × r = (θy z − θz y, θz x − θx z, θx y − θy x)
  weights[base + 0] += scale * e[0];
  weights[base + 1] += scale * e[1];
  weights[base + 2] += scale * e[2];
  weights[base + 3] += scale * (-e[1] * z + e[2] * y);
  weights[base + 4] += scale * (e[0] * z - e[2] * x);
  weights[base + 5] += scale * (-e[0] * y + e[1] * x);
}

/** Options of `pointMotionChannel`. */
export interface PointMotionOptions extends BodyPoint {
  /** Total DOFs of the transfer function (6 × bodies). */
  dofCount: number;
  /** Direction of the motion: an axis or a vector (normalised); default `'z'` (vertical). */
  direction?: 'x' | 'y' | 'z' | readonly [number, number, number];
  /** 0 displacement [m] (default), 1 velocity [m/s], 2 acceleration [m/s²]. */
  derivative?: 0 | 1 | 2;
  /** Channel name; default `point (x, y, z) <direction> <motion|velocity|acceleration>`. */
  name?: string;
}

/**
 * Motion of a point of a body along a direction (crane tip, gangway end, fairlead): e · (ξ_t + θ × r).
 * Vertical motion is heave + y·roll − x·pitch.
 */
export function pointMotionChannel(options: PointMotionOptions): LinearChannel {
  const { dofCount, direction = 'z', derivative = 0 } = options;
  const e = unitDirection('pointMotionChannel', direction);
  const weights = new Float64Array(dofCount);
  addPointWeights('pointMotionChannel', weights, options, e, 1);
  const kind = derivative === 0 ? 'motion' : derivative === 1 ? 'velocity' : 'acceleration';
  return { name: options.name ?? `point (${options.point.join(', ')}) ${typeof direction === 'string' ? direction : 'axial'} ${kind}`, weights, derivative };
}

/** Options of `relativeMotionChannel`. */
export interface RelativeMotionOptions {
  /** Total DOFs of the transfer function (6 × bodies). */
  dofCount: number;
  /** End A (body and point relative to its origin). */
  a: BodyPoint;
  /** End B. */
  b: BodyPoint;
  /** Unit vector of the line from A to B at rest (normalised here). */
  direction: 'x' | 'y' | 'z' | readonly [number, number, number];
  /** Factor on the elongation: 1 gives elongation [m]; a hawser's axial stiffness [N/m] gives its dynamic tension [N]. */
  scale?: number;
  /** Channel name; default `relative motion`. */
  name?: string;
}

/**
 * Elongation of a line between two body points along its direction, e · (u_B − u_A), times `scale`:
 * with `scale` = axial stiffness it is the linearised dynamic tension of a hawser (to add to its pretension).
 */
export function relativeMotionChannel(options: RelativeMotionOptions): LinearChannel {
  const e = unitDirection('relativeMotionChannel', options.direction);
  const scale = options.scale ?? 1;
  if (!Number.isFinite(scale)) throw new ResponseError(`relativeMotionChannel: scale must be finite, got ${scale}.`);
  const weights = new Float64Array(options.dofCount);
  addPointWeights('relativeMotionChannel (end b)', weights, options.b, e, scale);
  addPointWeights('relativeMotionChannel (end a)', weights, options.a, e, -scale);
  return { name: options.name ?? 'relative motion', weights };
}

// ---------------------------------------------------------------------------------------------------------
// Channel evaluation

/** Evaluates channels from a transfer function with one scratch buffer of DOF values (no allocation per channel). */
class ChannelEvaluator {
  readonly dofRe: Float64Array;
  readonly dofIm: Float64Array;
  private needsDofs: boolean;

  constructor(
    readonly transfer: TransferFunction | undefined,
    readonly channels: readonly ResponseChannel[],
    readonly dofCount: number,
    where: string,
  ) {
    this.dofRe = new Float64Array(dofCount);
    this.dofIm = new Float64Array(dofCount);
    this.needsDofs = false;
    channels.forEach((channel, c) => {
      if ('weights' in channel) {
        if (channel.weights.length !== dofCount) {
          throw new ResponseError(`${where}: channel ${c} ('${channel.name}') has ${channel.weights.length} weights for a ${dofCount}-DOF transfer function; build it with dofCount: ${dofCount}.`);
        }
        const d = channel.derivative ?? 0;
        if (d !== 0 && d !== 1 && d !== 2) throw new ResponseError(`${where}: channel ${c} ('${channel.name}') derivative must be 0, 1 or 2, got ${String(d)}.`);
        this.needsDofs = true;
      } else if (typeof channel.transfer !== 'function') {
        throw new ResponseError(`${where}: channel ${c} ('${(channel as { name?: string }).name}') needs weights or a transfer function.`);
      }
    });
    if (this.needsDofs && !transfer) throw new ResponseError(`${where}: weighted channels need a transfer function (omega, heading, dof) => Complex.`);
  }

  /** Fills the DOF buffer at (ω, β) if any channel needs it. */
  load(omega: number, heading: number): void {
    if (!this.needsDofs) return;
    for (let d = 0; d < this.dofCount; d++) {
      const h = this.transfer!(omega, heading, d);
      this.dofRe[d] = h.re;
      this.dofIm[d] = h.im;
    }
  }

  /**
   * Complex value of channel c at (ω, β) after `load(ω, β)`; writes into out[0], out[1]. Time derivatives
   * use `omegaTime`, the frequency the response oscillates at (the encounter frequency under way).
   */
  value(c: number, omega: number, heading: number, out: Float64Array, omegaTime = omega): void {
    const channel = this.channels[c]!;
    if ('weights' in channel) {
      let re = 0;
      let im = 0;
      const w = channel.weights;
      for (let d = 0; d < this.dofCount; d++) {
        const wd = w[d]!;
        if (wd !== 0) {
          re += wd * this.dofRe[d]!;
          im += wd * this.dofIm[d]!;
        }
      }
      const n = channel.derivative ?? 0;
      if (n === 1) {
        // iω·(re + i im)
        const r = -omegaTime * im;
        im = omegaTime * re;
        re = r;
      } else if (n === 2) {
        re *= -omegaTime * omegaTime;
        im *= -omegaTime * omegaTime;
      }
      out[0] = re;
      out[1] = im;
    } else {
      const h = channel.transfer(omega, heading);
      out[0] = h.re;
      out[1] = h.im;
    }
  }
}

// ---------------------------------------------------------------------------------------------------------
// Spectral statistics

/** A short-term sea state for spectral analysis. */
export interface SeaState {
  /** Wave spectrum S_ζ(ω). */
  spectrum: WaveSpectrum;
  /** Main wave direction β0 [rad], earth frame (direction travelled to; 0 = along +x). */
  heading: number;
  /** Directional spreading about β0; omitted = long-crested. */
  spreading?: DirectionalSpreading;
}

/** Options of the spectral response functions. */
export interface SpectralResponseOptions {
  /** Total DOFs of the transfer function (default 6). */
  dofCount?: number;
  /** Body heading ψ [rad] in the earth frame: the transfer function sees β − ψ (default 0). */
  bodyHeading?: number;
  /** Directions of the spreading quadrature (default 15; ignored for long-crested seas). */
  directions?: number;
  /**
   * Forward speed U [m/s] along the body x axis (default 0). Moments, periods and time derivatives are then
   * in the encounter frequency ω_e = ω − k U cos β (see `encounterFrequency`); the transfer function is still
   * called with the wave frequency ω, as `jensenMotions` expects.
   */
  speed?: number;
  /** g and depth of the dispersion relation used for ω_e (default deep water). */
  environment?: Environment;
  /** Frequencies [rad/s] at which to evaluate (ascending); default 400 log-spaced over the spectrum's band. */
  omega?: ArrayLike<number>;
  /** Duration [s] for the most probable maximum; default 10 800 (3 h). */
  durationS?: number;
}

/** Statistics of a zero-mean Gaussian response from its spectral moments. */
export interface ResponseStatistics extends SpectralMoments {
  /** Channel name. */
  name: string;
  /** Standard deviation √m0. */
  rms: number;
  /** Significant value (double amplitude, like Hs) 4√m0. */
  significant: number;
  /** Significant single amplitude 2√m0 (the mean of the highest third of the amplitudes, narrow band). */
  significantAmplitude: number;
  /** Mean period T1 = 2π m0/m1 [s]. */
  meanPeriod: number;
  /** Mean zero-up-crossing period Tz = 2π √(m0/m2) [s]. */
  zeroCrossingPeriod: number;
  /** Spectral bandwidth ε = √(1 − m2²/(m0 m4)) (0 narrow … 1 broad). */
  bandwidth: number;
  /** Duration [s] used for `mostProbableMaximum`. */
  durationS: number;
  /** Most probable largest amplitude in `durationS`: √m0 · √(2 ln(durationS/Tz)). */
  mostProbableMaximum: number;
}

/**
 * Most probable maximum amplitude of a narrow-banded Gaussian process in a duration: with Rayleigh
 * distributed amplitudes and n = D/Tz cycles, the mode of the largest is √m0·√(2 ln n) (Ochi 1998,
 * "Ocean Waves", eq. 8.27; DNV-RP-C205 (2021) eq. 3.5.10.2). Returns 0 when fewer than one cycle fits.
 */
export function mostProbableMaximum(m0: number, m2: number, durationS: number): number {
  if (!(durationS > 0)) throw new ResponseError(`mostProbableMaximum: durationS must be a positive duration in s, got ${durationS}.`);
  if (!(m0 > 0) || !(m2 > 0)) return 0;
  const tz = 2 * Math.PI * Math.sqrt(m0 / m2);
  const cycles = durationS / tz;
  return cycles > 1 ? Math.sqrt(m0) * Math.sqrt(2 * Math.log(cycles)) : 0;
}

/** Statistics from spectral moments (see `ResponseStatistics`); durationS defaults to 3 h. */
export function statisticsFromMoments(moments: SpectralMoments, durationS = 10800, name = ''): ResponseStatistics {
  const { m0, m1, m2, m4 } = moments;
  const rms = Math.sqrt(Math.max(0, m0));
  const ratio = m0 > 0 && m4 > 0 ? (m2 * m2) / (m0 * m4) : 1;
  return {
    name,
    m0,
    m1,
    m2,
    m4,
    rms,
    significant: 4 * rms,
    significantAmplitude: 2 * rms,
    meanPeriod: m1 > 0 ? (2 * Math.PI * m0) / m1 : NaN,
    zeroCrossingPeriod: m2 > 0 ? 2 * Math.PI * Math.sqrt(m0 / m2) : NaN,
    bandwidth: Math.sqrt(Math.max(0, 1 - ratio)),
    durationS,
    mostProbableMaximum: mostProbableMaximum(m0, m2, durationS),
  };
}

/** `count` frequencies log-spaced over [a, b] [rad/s]. */
export function logFrequencies(a: number, b: number, count: number): Float64Array {
  if (!(a > 0) || !(b > a) || !Number.isInteger(count) || count < 2) {
    throw new ResponseError(`logFrequencies: need 0 < a < b in rad/s and an integer count ≥ 2, got ${a}, ${b}, ${count}.`);
  }
  const out = new Float64Array(count);
  const r = Math.log(b / a) / (count - 1);
  for (let i = 0; i < count; i++) out[i] = a * Math.exp(r * i);
  return out;
}

/** Directions [rad] relative to the main direction and weights: one (0, 1) for long-crested seas. */
export function spreadingQuadrature(spreading: DirectionalSpreading | undefined, directions = 15): { angles: Float64Array; weights: Float64Array } {
  if (!spreading) return { angles: new Float64Array([0]), weights: new Float64Array([1]) };
  return discretiseSpreading(spreading, directions);
}

/** A response spectrum: S_r at each ω. */
export interface ResponseSpectrum {
  /** Channel name. */
  name: string;
  /** ω [rad/s]. */
  omega: Float64Array;
  /** S_r(ω) [unit²·s/rad]. */
  density: Float64Array;
}

function checkSeaState(where: string, sea: SeaState): void {
  if (!sea || typeof sea.spectrum?.density !== 'function') throw new ResponseError(`${where}: seaState.spectrum must be a WaveSpectrum (e.g. jonswapSpectrum({ hs, tp, gamma })).`);
  if (!Number.isFinite(sea.heading)) throw new ResponseError(`${where}: seaState.heading must be a finite wave direction in rad, got ${sea.heading}.`);
}

/** Options of `transferSquared` and `transferMoments`. */
export interface TransferSquaredOptions {
  /** Total DOFs of the transfer function (default 6). */
  dofCount?: number;
  /** Directional spreading about the heading; omitted = long-crested. */
  spreading?: DirectionalSpreading;
  /** Directions of the spreading quadrature (default 15). */
  directions?: number;
  /** Forward speed U [m/s] along the body x axis (default 0): weights in the encounter frequency. */
  speed?: number;
  /** g and depth of the dispersion relation used for ω_e (default deep water). */
  environment?: Environment;
}

/** Directional weights of one channel on a frequency grid (see `transferMoments`). */
export interface TransferMoments {
  /** G₀(ω_k) = Σⱼ wⱼ |H(ω_k, β + θⱼ)|². */
  g0: Float64Array;
  /** Gₙ(ω_k) = Σⱼ wⱼ |ω_e(ω_k, β + θⱼ)|ⁿ |H|² for n = 1, 2, 4 (ω_e = ω at zero speed). */
  g1: Float64Array;
  /** G₂(ω_k), n = 2 [|H|²·(rad/s)²]. */
  g2: Float64Array;
  /** G₄(ω_k), n = 4 [|H|²·(rad/s)⁴]. */
  g4: Float64Array;
}

/**
 * The directional integrals behind every spectral statistic: for each channel and frequency ω_k,
 * Gₙ(ω_k) = Σⱼ wⱼ |ω_e|ⁿ |H_c(ω_k, β + θⱼ)|² with (θⱼ, wⱼ) from `discretiseSpreading`, β the main wave
 * heading relative to the body [rad], so that m_n = ∫ Gₙ(ω) S_ζ(ω) dω. The base transfer function is called
 * once per (ω, direction, DOF), whatever the number of channels.
 */
export function transferMoments(
  transfer: TransferFunction | undefined,
  channels: readonly ResponseChannel[],
  omega: ArrayLike<number>,
  heading: number,
  options: TransferSquaredOptions = {},
): TransferMoments[] {
  const evaluator = new ChannelEvaluator(transfer, channels, options.dofCount ?? 6, 'transferMoments');
  const quad = spreadingQuadrature(options.spreading, options.directions);
  const speed = options.speed ?? 0;
  if (!Number.isFinite(speed)) throw new ResponseError(`transferMoments: speed must be finite in m/s, got ${speed}.`);
  const environment = options.environment ?? defaultEnvironment;
  const n = omega.length;
  const result = channels.map(() => ({ g0: new Float64Array(n), g1: new Float64Array(n), g2: new Float64Array(n), g4: new Float64Array(n) }));
  const h = new Float64Array(2);
  for (let k = 0; k < n; k++) {
    const w = omega[k]!;
    for (let j = 0; j < quad.angles.length; j++) {
      const beta = heading + quad.angles[j]!;
      const we = encounterFrequency(w, beta, speed, environment);
      const a = Math.abs(we);
      evaluator.load(w, beta);
      for (let c = 0; c < channels.length; c++) {
        evaluator.value(c, w, beta, h, we);
        const v = quad.weights[j]! * (h[0]! * h[0]! + h[1]! * h[1]!);
        const r = result[c]!;
        r.g0[k] += v;
        r.g1[k] += v * a;
        r.g2[k] += v * a * a;
        r.g4[k] += v * a * a * a * a;
      }
    }
  }
  return result;
}

/**
 * Directionally averaged squared transfer function of each channel, G_c(ω_k) = Σⱼ wⱼ |H_c(ω_k, β + θⱼ)|²
 * (the G₀ of `transferMoments`); β is the main wave heading relative to the body [rad].
 */
export function transferSquared(
  transfer: TransferFunction | undefined,
  channels: readonly ResponseChannel[],
  omega: ArrayLike<number>,
  heading: number,
  options: TransferSquaredOptions = {},
): Float64Array[] {
  return transferMoments(transfer, channels, omega, heading, options).map((m) => m.g0);
}

/** Trapezoidal weights q_k of ∫ f dω ≈ Σ q_k f(ω_k) on an ascending, possibly non-uniform grid. */
export function trapezoidWeights(omega: ArrayLike<number>): Float64Array {
  const q = new Float64Array(omega.length);
  for (let k = 1; k < omega.length; k++) {
    const h = 0.5 * (omega[k]! - omega[k - 1]!);
    q[k - 1] += h;
    q[k] += h;
  }
  return q;
}

function weightOptions(seaState: SeaState, options: SpectralResponseOptions): TransferSquaredOptions {
  return {
    dofCount: options.dofCount ?? 6,
    ...(seaState.spreading ? { spreading: seaState.spreading } : {}),
    ...(options.directions !== undefined ? { directions: options.directions } : {}),
    ...(options.speed !== undefined ? { speed: options.speed } : {}),
    ...(options.environment ? { environment: options.environment } : {}),
  };
}

/**
 * Response spectra S_r(ω) = S_ζ(ω) Σⱼ wⱼ |H_r(ω, β0 + θⱼ − ψ)|² of each channel (linear spectral analysis,
 * e.g. DNV-RP-C205 (2021) Sect. 7.4 / Faltinsen 1990 ch. 2, with directional spreading), per unit wave
 * frequency ω (so ∫ S_r dω = m0 also under way; the periods of a body under way come from `responseStatistics`).
 */
export function responseSpectra(
  transfer: TransferFunction | undefined,
  seaState: SeaState,
  channels: readonly ResponseChannel[],
  options: SpectralResponseOptions = {},
): ResponseSpectrum[] {
  checkSeaState('responseSpectra', seaState);
  const psi = options.bodyHeading ?? 0;
  const omega = options.omega ? Float64Array.from(options.omega) : logFrequencies(seaState.spectrum.omegaMin, seaState.spectrum.omegaMax, 400);
  const squared = transferSquared(transfer, channels, omega, seaState.heading - psi, weightOptions(seaState, options));
  return channels.map((channel, c) => {
    const density = squared[c]!;
    for (let k = 0; k < omega.length; k++) density[k] = density[k]! * seaState.spectrum.density(omega[k]!);
    return { name: channel.name, omega, density };
  });
}

/** Moments m0, m1, m2, m4 of a tabulated spectrum (trapezoidal rule on its own, possibly non-uniform, grid). */
export function momentsOfTable(omega: ArrayLike<number>, density: ArrayLike<number>): SpectralMoments {
  let m0 = 0;
  let m1 = 0;
  let m2 = 0;
  let m4 = 0;
  for (let k = 1; k < omega.length; k++) {
    const w0 = omega[k - 1]!;
    const w1 = omega[k]!;
    const h = 0.5 * (w1 - w0);
    const s0 = density[k - 1]!;
    const s1 = density[k]!;
    m0 += h * (s0 + s1);
    m1 += h * (s0 * w0 + s1 * w1);
    m2 += h * (s0 * w0 * w0 + s1 * w1 * w1);
    m4 += h * (s0 * w0 ** 4 + s1 * w1 ** 4);
  }
  return { m0, m1, m2, m4 };
}

/**
 * Short-term statistics of each channel in a sea state: m_n = ∫ Gₙ(ω) S_ζ(ω) dω (`transferMoments`,
 * trapezoidal rule on the frequency grid; moments in the encounter frequency under way) turned into
 * significant value, RMS, periods and most probable maximum.
 */
export function responseStatistics(
  transfer: TransferFunction | undefined,
  seaState: SeaState,
  channels: readonly ResponseChannel[],
  options: SpectralResponseOptions = {},
): ResponseStatistics[] {
  checkSeaState('responseStatistics', seaState);
  const durationS = options.durationS ?? 10800;
  const psi = options.bodyHeading ?? 0;
  const omega = options.omega ? Float64Array.from(options.omega) : logFrequencies(seaState.spectrum.omegaMin, seaState.spectrum.omegaMax, 400);
  const q = trapezoidWeights(omega);
  for (let k = 0; k < omega.length; k++) q[k] = q[k]! * seaState.spectrum.density(omega[k]!);
  return transferMoments(transfer, channels, omega, seaState.heading - psi, weightOptions(seaState, options)).map((g, c) => {
    let m0 = 0;
    let m1 = 0;
    let m2 = 0;
    let m4 = 0;
    for (let k = 0; k < omega.length; k++) {
      m0 += q[k]! * g.g0[k]!;
      m1 += q[k]! * g.g1[k]!;
      m2 += q[k]! * g.g2[k]!;
      m4 += q[k]! * g.g4[k]!;
    }
    return statisticsFromMoments({ m0, m1, m2, m4 }, durationS, channels[c]!.name);
  });
}

/** Options of the per-sea (discrete component) functions. */
export interface SeaResponseOptions {
  /** Total DOFs of the transfer function (default 6). */
  dofCount?: number;
  /** Body heading ψ [rad] in the earth frame (default 0). */
  bodyHeading?: number;
  /** Earth-frame point [m] that the transfer function's phases refer to (default the earth origin). */
  origin?: { x: number; y: number };
  /** Duration [s] for the most probable maximum (default 3 h). */
  durationS?: number;
  /** Forward speed [m/s] along the body x axis (default 0): moments in the encounter frequency. */
  speed?: number;
}

/**
 * Statistics of each channel for the discrete components of a synthesised sea:
 * m_n = Σᵢ |ω_e,ᵢ|ⁿ Aᵢ²/2 |H(ωᵢ, βᵢ − ψ)|² (ω_e = ω at zero speed). These are exactly the statistics a long
 * time history of `IrregularResponse` with the same options tends to.
 */
export function seaResponseStatistics(
  transfer: TransferFunction | undefined,
  sea: IrregularSea,
  channels: readonly ResponseChannel[],
  options: SeaResponseOptions = {},
): ResponseStatistics[] {
  const dofCount = options.dofCount ?? 6;
  const psi = options.bodyHeading ?? 0;
  const evaluator = new ChannelEvaluator(transfer, channels, dofCount, 'seaResponseStatistics');
  const speed = options.speed ?? 0;
  const moments = channels.map(() => ({ m0: 0, m1: 0, m2: 0, m4: 0 }));
  const h = new Float64Array(2);
  for (let i = 0; i < sea.count; i++) {
    const w = sea.omega[i]!;
    const beta = sea.direction[i]! - psi;
    const we = encounterFrequencyFromWaveNumber(w, sea.waveNumber[i]!, beta, speed);
    const a = Math.abs(we);
    const e = 0.5 * sea.amplitude[i]! * sea.amplitude[i]!;
    evaluator.load(w, beta);
    for (let c = 0; c < channels.length; c++) {
      evaluator.value(c, w, beta, h, we);
      const v = e * (h[0]! * h[0]! + h[1]! * h[1]!);
      const m = moments[c]!;
      m.m0 += v;
      m.m1 += v * a;
      m.m2 += v * a * a;
      m.m4 += v * a * a * a * a;
    }
  }
  return moments.map((m, c) => statisticsFromMoments(m, options.durationS ?? 10800, channels[c]!.name));
}

// ---------------------------------------------------------------------------------------------------------
// Time histories

/** Options of `IrregularResponse`. */
export interface IrregularResponseOptions {
  /** Total DOFs of the transfer function (default 6). */
  dofCount?: number;
  /** Body heading ψ [rad] in the earth frame: component i is seen at βᵢ − ψ (default 0). */
  bodyHeading?: number;
  /**
   * Earth-frame point [m] that the transfer function's phases refer to (default the earth origin, as for
   * a multibody WAMIT run in global coordinates; for a single vessel's RAOs give its position).
   */
  origin?: { x: number; y: number };
  /** Extra channels (point motions, tensions) evaluated by `evaluateChannels`. */
  channels?: readonly ResponseChannel[];
  /**
   * Where each body sits at rest in the earth frame (one entry per body): `pose` and `poseAt` place the DOF motions
   * there (rotated by the heading). Default: every body at `origin` with heading `bodyHeading`.
   */
  placements?: readonly Readonly<BodyPlacement>[];
  /**
   * Forward speed U [m/s] along the body x axis (default 0): the phase reference point moves with the body,
   * origin + U t (cos ψ, sin ψ), so each component is felt at its encounter frequency ω − k U cos(β − ψ).
   */
  speed?: number;
}

/**
 * Time histories of all DOFs (and extra channels) of the bodies in an irregular sea, by superposition of
 * the sea's own components: ξ_d(t) = Σᵢ Re{Cᵢd e^{iω_e,ᵢ t}} with
 * Cᵢd = Aᵢ e^{i(φᵢ − kᵢ(x₀ cos βᵢ + y₀ sin βᵢ))} H_d(ωᵢ, βᵢ − ψ), the linear response to
 * ζ = Σ Aᵢ cos(ωᵢt − kᵢ·x + φᵢ) seen from the phase reference point (x₀, y₀) + U t (cos ψ, sin ψ), so that
 * ω_e,ᵢ = ωᵢ − kᵢ U cos(βᵢ − ψ) (= ωᵢ at rest). The coefficients are computed once; an instant costs 2N trigonometric
 * calls and 2N multiply–adds per output, and allocates nothing.
 * A {@link MotionModel} of dofCount / 6 bodies (closed form: `poseAt(t)`): `pose` is the earth-frame pose of each body
 * origin, the DOF motions placed at the body's placement (see {@link IrregularResponseOptions.placements}).
 */
export class IrregularResponse extends ClosedFormModel {
  /** The sea whose components drive the bodies (the same object the ocean is drawn from). */
  readonly sea: IrregularSea;
  /** Total DOFs, 6 per body. */
  readonly dofCount: number;
  /** Number of bodies N = dofCount / 6. */
  readonly bodyCount: number;
  /** Earth-frame pose of every body origin at {@link time} (6N values, m and rad). Updated in place. */
  readonly pose: Float64Array;
  /** Extra output channels, after the DOFs. */
  readonly channels: readonly ResponseChannel[];
  /** Coefficients, [output · N + i], outputs = DOFs then channels. */
  private readonly coefRe: Float64Array;
  private readonly coefIm: Float64Array;
  /** Frequency each component is felt at [rad/s]: ω, or the encounter frequency under way. */
  readonly timeOmega: Float64Array;
  private readonly cosBuf: Float64Array;
  private readonly sinBuf: Float64Array;
  private readonly one = new Float64Array(1);
  private readonly rotCos: Float64Array;
  private readonly rotSin: Float64Array;
  private lastT = NaN;
  private lastDelta = NaN;
  private rotations = 0;
  private readonly placements: Float64Array;
  private readonly motions: Float64Array;

  /** Computes the coefficients Cᵢd of every component and output once; throws ResponseError for a bad DOF count, transfer function or channel. */
  constructor(sea: IrregularSea, transfer: TransferFunction, options: IrregularResponseOptions = {}) {
    super('IrregularResponse');
    const dofCount = options.dofCount ?? 6;
    if (!Number.isInteger(dofCount) || dofCount < 1 || dofCount % 6 !== 0) throw new ResponseError(`IrregularResponse: dofCount must be a positive integer (6 per body), got ${dofCount}.`, 'dofCount');
    if (typeof transfer !== 'function') throw new ResponseError('IrregularResponse: transfer must be a function (omega, heading, dof) => Complex, e.g. (w, b, d) => raoTable.interpolate(w, b, d).');
    const psi = options.bodyHeading ?? 0;
    const x0 = options.origin?.x ?? 0;
    const y0 = options.origin?.y ?? 0;
    const speed = options.speed ?? 0;
    if (!Number.isFinite(speed)) throw new ResponseError(`IrregularResponse: speed must be finite in m/s, got ${speed}.`);
    this.sea = sea;
    this.dofCount = dofCount;
    this.bodyCount = dofCount / 6;
    this.pose = new Float64Array(dofCount);
    this.motions = new Float64Array(dofCount);
    this.placements = resolvePlacements(
      this.bodyCount,
      options.placements ?? Array.from({ length: this.bodyCount }, () => ({ x: x0, y: y0, heading: psi })),
      'IrregularResponse',
    );
    this.channels = options.channels ?? [];
    const n = sea.count;
    const outputs = dofCount + this.channels.length;
    this.coefRe = new Float64Array(outputs * n);
    this.coefIm = new Float64Array(outputs * n);
    this.cosBuf = new Float64Array(n);
    this.sinBuf = new Float64Array(n);
    this.timeOmega = new Float64Array(n);
    this.rotCos = new Float64Array(n);
    this.rotSin = new Float64Array(n);
    const evaluator = new ChannelEvaluator(transfer, this.channels, dofCount, 'IrregularResponse');
    const h = new Float64Array(2);
    for (let i = 0; i < n; i++) {
      const w = sea.omega[i]!;
      const beta = sea.direction[i]! - psi;
      const phase = sea.phase[i]! - (sea.kx[i]! * x0 + sea.ky[i]! * y0);
      const we = encounterFrequencyFromWaveNumber(w, sea.waveNumber[i]!, beta, speed);
      this.timeOmega[i] = we;
      const ar = sea.amplitude[i]! * Math.cos(phase);
      const ai = sea.amplitude[i]! * Math.sin(phase);
      for (let d = 0; d < dofCount; d++) {
        const hd = transfer(w, beta, d);
        if (!Number.isFinite(hd.re) || !Number.isFinite(hd.im)) {
          throw new ResponseError(`IrregularResponse: transfer(${w}, ${beta}, ${d}) returned a non-finite value; check the RAO table covers ω = ${w.toFixed(4)} rad/s.`);
        }
        this.coefRe[d * n + i] = ar * hd.re - ai * hd.im;
        this.coefIm[d * n + i] = ar * hd.im + ai * hd.re;
      }
      if (this.channels.length > 0) {
        evaluator.load(w, beta);
        for (let c = 0; c < this.channels.length; c++) {
          evaluator.value(c, w, beta, h, we);
          const o = (dofCount + c) * n + i;
          this.coefRe[o] = ar * h[0]! - ai * h[1]!;
          this.coefIm[o] = ar * h[1]! + ai * h[0]!;
        }
      }
    }
    this.reset();
  }

  /**
   * e^{iω_e,ᵢ t} into (cosBuf, sinBuf). A fixed-step clock asks for t, t + δ, t + 2δ …: then the previous
   * phasors are rotated by cached e^{iω_e,ᵢ δ} (four multiplications instead of two trigonometric calls),
   * re-anchored on exact values every 64 steps so rounding cannot accumulate (drift < 1e-13 rad).
   */
  private phases(t: number): void {
    if (t === this.lastT) return;
    const { sea, cosBuf, sinBuf, rotCos, rotSin, timeOmega } = this;
    const n = sea.count;
    const delta = t - this.lastT;
    const sameStep = Math.abs(delta - this.lastDelta) <= 1e-12 * Math.abs(delta);
    if (sameStep && this.rotations < 64) {
      rotatePhasors(rotCos, rotSin, cosBuf, sinBuf);
      this.rotations++;
    } else {
      for (let i = 0; i < n; i++) {
        const arg = timeOmega[i]! * t;
        cosBuf[i] = Math.cos(arg);
        sinBuf[i] = Math.sin(arg);
      }
      if (!sameStep && Number.isFinite(delta)) {
        for (let i = 0; i < n; i++) {
          const arg = timeOmega[i]! * delta;
          rotCos[i] = Math.cos(arg);
          rotSin[i] = Math.sin(arg);
        }
        this.lastDelta = delta;
      }
      this.rotations = 0;
    }
    this.lastT = t;
  }

  private sum(first: number, count: number, derivative: number, out: Float64Array): void {
    const { sea, coefRe, coefIm, cosBuf, sinBuf, timeOmega } = this;
    const n = sea.count;
    for (let o = 0; o < count; o++) {
      const base = (first + o) * n;
      let value = 0;
      if (derivative === 0) {
        for (let i = 0; i < n; i++) value += coefRe[base + i]! * cosBuf[i]! - coefIm[base + i]! * sinBuf[i]!;
      } else if (derivative === 1) {
        // d/dt Re{C e^{iωt}} = Re{iω C e^{iωt}} = −ω (Cre sin + Cim cos)
        for (let i = 0; i < n; i++) value -= timeOmega[i]! * (coefRe[base + i]! * sinBuf[i]! + coefIm[base + i]! * cosBuf[i]!);
      } else {
        for (let i = 0; i < n; i++) {
          const w = timeOmega[i]!;
          value -= w * w * (coefRe[base + i]! * cosBuf[i]! - coefIm[base + i]! * sinBuf[i]!);
        }
      }
      out[o] = value;
    }
  }

  /**
   * Earth-frame pose of every body origin at time t [s] into `out` (length ≥ dofCount): the DOF motions (m, rad;
   * body axes, about each body origin) placed at each body's placement. Returns `out`; allocates nothing.
   */
  poseAt(t: number, out: Float64Array): Float64Array {
    if (out.length < this.dofCount) throw new ResponseError(`IrregularResponse.poseAt: out has ${out.length} entries, needs ${this.dofCount}.`, 'out');
    this.phases(t);
    this.sum(0, this.dofCount, 0, this.motions);
    for (let b = 0; b < this.bodyCount; b++) placeMotionInto(this.placements, b, this.motions, out);
    return out;
  }

  /**
   * Time derivatives of the DOF motions at time t [s] (body axes, about each body origin) into `out` (length ≥
   * dofCount): `derivative` 1 gives velocities [m/s, rad/s], 2 accelerations [m/s², rad/s²]. Returns `out`.
   */
  dofRatesAt(t: number, out: Float64Array, derivative: 1 | 2): Float64Array {
    if (out.length < this.dofCount) throw new ResponseError(`IrregularResponse.dofRatesAt: out has ${out.length} entries, needs ${this.dofCount}.`, 'out');
    this.phases(t);
    this.sum(0, this.dofCount, derivative, out);
    return out;
  }

  /** Values of the extra channels at time t [s] into out (length ≥ channels.length). Returns `out`. */
  evaluateChannels(t: number, out: Float64Array, derivative: 0 | 1 | 2 = 0): Float64Array {
    if (out.length < this.channels.length) throw new ResponseError(`IrregularResponse.evaluateChannels: out has ${out.length} entries, needs ${this.channels.length}.`);
    this.phases(t);
    this.sum(this.dofCount, this.channels.length, derivative, out);
    return out;
  }

  /**
   * A time history of one output (DOF index, or dofCount + channel index) at t0, t0 + dt, … into out.
   * Returns `out`.
   */
  record(output: number, t0: number, dt: number, out: Float64Array): Float64Array {
    const outputs = this.dofCount + this.channels.length;
    if (!Number.isInteger(output) || output < 0 || output >= outputs) throw new ResponseError(`IrregularResponse.record: output must be an integer in 0 … ${outputs - 1}, got ${output}.`);
    for (let j = 0; j < out.length; j++) {
      this.phases(t0 + j * dt);
      this.sum(output, 1, 0, this.one);
      out[j] = this.one[0]!;
    }
    return out;
  }
}
