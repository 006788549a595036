/**
 * Spectral statistics of bodies in irregular seas: response spectra S_r(ω) = Σⱼ wⱼ |H(ω, β0 + θⱼ − ψ)|² S_ζ(ω)
 * (spreading quadrature wⱼ, θⱼ) and their statistics (significant value 4√m0, RMS, zero-crossing period, most probable
 * maximum), from a sea state's spectrum or from the discrete components of a synthesised sea. Transfer functions: see
 * `transferFunction.ts`; channels: `channels.ts`.
 */
import { discretiseSpreading, type DirectionalSpreading, type SpectralMoments, type WaveSpectrum } from '../../environment/spectra.js';
import type { IrregularSea } from '../../environment/irregular.js';
import { defaultEnvironment, type Environment } from '../../environment/environment.js';
import { encounterFrequency, encounterFrequencyFromWaveNumber } from '../../environment/waves.js';
import { ChannelEvaluator, ResponseError, type ResponseChannel } from './channels.js';
import type { TransferFunction } from './transferFunction.js';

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

/** Checks the sea state and returns the frequencies [rad/s] to evaluate at: `options.omega`, or 400 log-spaced over the spectrum's band. */
function frequencyGrid(where: string, sea: SeaState, options: SpectralResponseOptions): Float64Array {
  if (!sea || typeof sea.spectrum?.density !== 'function') throw new ResponseError(`${where}: seaState.spectrum must be a WaveSpectrum (e.g. jonswapSpectrum({ hs, tp, gamma })).`);
  if (!Number.isFinite(sea.heading)) throw new ResponseError(`${where}: seaState.heading must be a finite wave direction in rad, got ${sea.heading}.`);
  return options.omega ? Float64Array.from(options.omega) : logFrequencies(sea.spectrum.omegaMin, sea.spectrum.omegaMax, 400);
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
        evaluator.valueInto(c, w, beta, we, h);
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

/**
 * The options of `transferMoments` from a caller's options (DOF count, quadrature directions, speed, environment) and
 * the sea's spreading; absent values stay absent so that the defaults of `transferMoments` apply.
 */
export function transferMomentOptions(
  options: Pick<SpectralResponseOptions, 'dofCount' | 'directions' | 'speed' | 'environment'>,
  spreading: DirectionalSpreading | undefined,
): TransferSquaredOptions {
  return {
    dofCount: options.dofCount ?? 6,
    ...(spreading ? { spreading } : {}),
    ...(options.directions !== undefined ? { directions: options.directions } : {}),
    ...(options.speed !== undefined ? { speed: options.speed } : {}),
    ...(options.environment ? { environment: options.environment } : {}),
  };
}

/**
 * Spectral moments m_n = Σ_k w_k Gₙ[base + k] of directional integrals `g` (as `transferMoments` gives them, possibly
 * several laid end to end) with weights w_k = q_k S_ζ(ω_k) (trapezoidal weight times wave spectrum) on the same grid.
 */
export function weightedMoments(weights: ArrayLike<number>, g: Readonly<TransferMoments>, base = 0): SpectralMoments {
  const { g0, g1, g2, g4 } = g;
  let m0 = 0;
  let m1 = 0;
  let m2 = 0;
  let m4 = 0;
  for (let k = 0; k < weights.length; k++) {
    const w = weights[k]!;
    m0 += w * g0[base + k]!;
    m1 += w * g1[base + k]!;
    m2 += w * g2[base + k]!;
    m4 += w * g4[base + k]!;
  }
  return { m0, m1, m2, m4 };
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
  const omega = frequencyGrid('responseSpectra', seaState, options);
  const psi = options.bodyHeading ?? 0;
  const squared = transferSquared(transfer, channels, omega, seaState.heading - psi, transferMomentOptions(options, seaState.spreading));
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
  const omega = frequencyGrid('responseStatistics', seaState, options);
  const durationS = options.durationS ?? 10800;
  const psi = options.bodyHeading ?? 0;
  const q = trapezoidWeights(omega);
  for (let k = 0; k < omega.length; k++) q[k] = q[k]! * seaState.spectrum.density(omega[k]!);
  return transferMoments(transfer, channels, omega, seaState.heading - psi, transferMomentOptions(options, seaState.spreading)).map((g, c) =>
    statisticsFromMoments(weightedMoments(q, g), durationS, channels[c]!.name),
  );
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
      evaluator.valueInto(c, w, beta, we, h);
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
