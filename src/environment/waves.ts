/**
 * Linear (Airy) regular waves: the dispersion relation, its derived lengths and speeds, and the regular
 * wave entity whose `elevation(x, y, t)` every model and the drawn ocean surface share (CONVENTIONS.md, "Waves").
 */
import { VesselHydroError } from '../errors.js';
import type { Complex } from '../math/complex.js';
import { defaultEnvironment, type Environment } from './environment.js';

/** Thrown for a wave parameter that cannot describe a physical linear wave; `field` names the parameter. */
export class WaveParameterError extends VesselHydroError {
  /** The offending parameter, e.g. `omega` or `depth`. */
  declare readonly field: string;
  /** Creates the error (code `waves.invalid-parameter`) for parameter `field` with its message. */
  constructor(field: string, message: string) {
    super('waves.invalid-parameter', message, { field });
    this.name = 'WaveParameterError';
  }
}

function checkOmega(where: string, omega: number): void {
  if (!(omega >= 0) || !Number.isFinite(omega)) {
    throw new WaveParameterError('omega', `${where}: omega must be a finite circular frequency ≥ 0 in rad/s (2π/period), got ${omega}`);
  }
}

function checkDepthAndG(where: string, depth: number, g: number): void {
  if (!(depth > 0)) {
    throw new WaveParameterError('depth', `${where}: depth must be a positive water depth in m (Infinity for deep water), got ${depth}`);
  }
  if (!(g > 0) || !Number.isFinite(g)) {
    throw new WaveParameterError('g', `${where}: g must be a positive acceleration of gravity in m/s², got ${g}`);
  }
}

/**
 * Wave number k [rad/m] of a linear gravity wave of circular frequency `omega` [rad/s] in water of depth
 * `depth` [m], the root of the dispersion relation ω² = g k tanh(k h) (e.g. Faltinsen 1990, Sea Loads on
 * Ships and Offshore Structures, Table 2.1). Deep water (`depth = Infinity`, or k h so large that
 * tanh(k h) = 1 in double precision) gives k = ω²/g exactly. Finite depth: Newton's method on
 * y tanh y = ω² h / g (y = k h) from Eckart's (1952) estimate, converged to 1e-15 relative.
 *
 * @param omega circular wave frequency [rad/s], ≥ 0 (0 gives k = 0)
 * @param depth water depth h [m], > 0; `Infinity` for deep water
 * @param g acceleration of gravity [m/s²]
 * @throws WaveParameterError for a negative or non-finite ω, a non-positive depth or g
 */
export function waveNumber(omega: number, depth = Infinity, g = 9.81): number {
  checkOmega('waveNumber', omega);
  checkDepthAndG('waveNumber', depth, g);
  const kDeep = (omega * omega) / g;
  if (depth === Infinity || omega === 0) return kDeep;
  const K = kDeep * depth; // y tanh y = K
  // tanh(y) = 1 to double precision for y > 19.1; y = K then solves y tanh y = K exactly.
  if (K > 20) return kDeep;
  let y = K / Math.sqrt(Math.tanh(K)); // Eckart (1952), within ~5 % everywhere
  for (let iteration = 0; iteration < 60; iteration++) {
    const t = Math.tanh(y);
    const f = y * t - K;
    const df = t + y * (1 - t * t);
    const step = f / df;
    y -= step;
    if (Math.abs(step) <= 1e-15 * y) break;
  }
  return y / depth;
}

/**
 * Circular frequency ω [rad/s] of a linear wave of wave number `k` [rad/m], ω = √(g k tanh(k h)), the
 * inverse of {@link waveNumber}.
 */
export function dispersionOmega(k: number, depth = Infinity, g = 9.81): number {
  if (!(k >= 0) || !Number.isFinite(k)) {
    throw new WaveParameterError('k', `dispersionOmega: k must be a finite wave number ≥ 0 in rad/m (2π/wavelength), got ${k}`);
  }
  checkDepthAndG('dispersionOmega', depth, g);
  return Math.sqrt(g * k * (depth === Infinity ? 1 : Math.tanh(k * depth)));
}

/** Wavelength λ = 2π/k [m] of a wave of circular frequency `omega` [rad/s] (Infinity for ω = 0). */
export function wavelength(omega: number, depth = Infinity, g = 9.81): number {
  return (2 * Math.PI) / waveNumber(omega, depth, g);
}

/**
 * Phase speed (celerity) c = ω/k [m/s] of a wave of circular frequency `omega` [rad/s]; deep water g/ω.
 * For ω → 0 it tends to √(g h) in finite depth and to Infinity in deep water.
 */
export function waveCelerity(omega: number, depth = Infinity, g = 9.81): number {
  const k = waveNumber(omega, depth, g);
  if (k === 0) return depth === Infinity ? Infinity : Math.sqrt(g * depth);
  return omega / k;
}

/**
 * Group velocity c_g = dω/dk = (c/2)(1 + 2kh / sinh 2kh) [m/s] of a wave of circular frequency `omega`
 * [rad/s]; deep water c/2 (Faltinsen 1990, Ch. 2).
 */
export function waveGroupVelocity(omega: number, depth = Infinity, g = 9.81): number {
  const k = waveNumber(omega, depth, g);
  if (k === 0) return depth === Infinity ? Infinity : Math.sqrt(g * depth);
  const c = omega / k;
  if (depth === Infinity) return c / 2;
  const twoKh = 2 * k * depth;
  return twoKh > 700 ? c / 2 : (c / 2) * (1 + twoKh / Math.sinh(twoKh));
}

/** Parameters of a {@link RegularWave}. Give exactly one of `omega` and `period`. */
export interface RegularWaveOptions {
  /** Wave amplitude A [m] (half the crest-to-trough height), ≥ 0. */
  amplitude: number;
  /** Circular frequency ω [rad/s], > 0. */
  omega?: number;
  /** Period T = 2π/ω [s], > 0. */
  period?: number;
  /** Propagation direction β [rad] in the earth frame, counterclockwise from x (CONVENTIONS.md); default 0. */
  heading?: number;
  /** Phase φ0 [rad] of the crest at the earth origin at t = 0; default 0. */
  phase?: number;
  /** Gravity and depth for the dispersion relation; default {@link defaultEnvironment} (deep water). */
  environment?: Environment;
}

/**
 * A regular (monochromatic, linear) wave, ζ(x, y, t) = A cos(ωt − k (x cos β + y sin β) + φ0), with k from
 * the dispersion relation in the given environment (CONVENTIONS.md, "Waves"). Immutable: build a new one to
 * change it. The drawn ocean surface and every motion model evaluate exactly this function.
 */
export class RegularWave {
  /** Amplitude A [m]. */
  readonly amplitude: number;
  /** Circular frequency ω [rad/s]. */
  readonly omega: number;
  /** Propagation direction β [rad], earth frame. */
  readonly heading: number;
  /** Phase φ0 [rad] at the earth origin and t = 0. */
  readonly phase: number;
  /** Wave number k [rad/m]. */
  readonly k: number;
  /** Water depth [m] used for k (Infinity = deep water). */
  readonly depth: number;
  /** Gravity [m/s²] used for k. */
  readonly g: number;
  /** The environment the wave was built in (depth and g of the dispersion relation). */
  readonly environment: Environment;
  /** cos β, sin β (cached: `elevation` is called per vertex per frame). */
  private readonly kx: number;
  private readonly ky: number;

  /** Builds the wave from its amplitude [m], exactly one of omega [rad/s] or period [s], heading β [rad] and phase φ0 [rad]; throws WaveParameterError for an invalid value. */
  constructor(options: RegularWaveOptions) {
    const { amplitude, omega, period, heading = 0, phase = 0, environment = defaultEnvironment } = options;
    if (!(amplitude >= 0) || !Number.isFinite(amplitude)) {
      throw new WaveParameterError('amplitude', `RegularWave: amplitude must be a finite wave amplitude ≥ 0 in m, got ${amplitude}`);
    }
    if ((omega === undefined) === (period === undefined)) {
      throw new WaveParameterError('omega', 'RegularWave: give exactly one of omega [rad/s] and period [s]');
    }
    let w: number;
    if (period !== undefined) {
      if (!(period > 0) || !Number.isFinite(period)) {
        throw new WaveParameterError('period', `RegularWave: period must be a positive finite period in s, got ${period}`);
      }
      w = (2 * Math.PI) / period;
    } else {
      w = omega as number;
      if (!(w > 0) || !Number.isFinite(w)) {
        throw new WaveParameterError('omega', `RegularWave: omega must be a positive finite circular frequency in rad/s, got ${w}`);
      }
    }
    if (!Number.isFinite(heading)) throw new WaveParameterError('heading', `RegularWave: heading must be a finite angle in rad, got ${heading}`);
    if (!Number.isFinite(phase)) throw new WaveParameterError('phase', `RegularWave: phase must be a finite angle in rad, got ${phase}`);
    this.amplitude = amplitude;
    this.omega = w;
    this.heading = heading;
    this.phase = phase;
    this.environment = environment;
    this.depth = environment.depth;
    this.g = environment.g;
    this.k = waveNumber(w, environment.depth, environment.g);
    this.kx = this.k * Math.cos(heading);
    this.ky = this.k * Math.sin(heading);
  }

  /** Period T = 2π/ω [s]. */
  get period(): number {
    return (2 * Math.PI) / this.omega;
  }

  /** Wavelength λ = 2π/k [m]. */
  get wavelength(): number {
    return (2 * Math.PI) / this.k;
  }

  /** Phase speed ω/k [m/s]. */
  get celerity(): number {
    return this.omega / this.k;
  }

  /** Total phase ωt − k (x cos β + y sin β) + φ0 [rad] at earth point (x, y) [m] and time t [s]. */
  phaseAt(x: number, y: number, t: number): number {
    return this.omega * t - (this.kx * x + this.ky * y) + this.phase;
  }

  /** Free-surface elevation ζ [m] at earth point (x, y) [m] and time t [s]. */
  elevation(x: number, y: number, t: number): number {
    return this.amplitude * Math.cos(this.omega * t - (this.kx * x + this.ky * y) + this.phase);
  }

  /** Vertical velocity of the free surface ∂ζ/∂t [m/s] at (x, y, t). */
  elevationRate(x: number, y: number, t: number): number {
    return -this.amplitude * this.omega * Math.sin(this.omega * t - (this.kx * x + this.ky * y) + this.phase);
  }

  /**
   * Complex elevation amplitude at (x, y), A e^{i(φ0 − k(x cos β + y sin β))}, so that
   * ζ(x, y, t) = Re{ · e^{iωt}} (e^{+iωt} convention, CONVENTIONS.md).
   */
  complexElevation(x: number, y: number): Complex {
    const p = this.phase - (this.kx * x + this.ky * y);
    return { re: this.amplitude * Math.cos(p), im: this.amplitude * Math.sin(p) };
  }

  /** A copy with some parameters changed (give at most one of period and omega; omega wins). */
  with(changes: Partial<RegularWaveOptions>): RegularWave {
    const next: RegularWaveOptions = {
      amplitude: changes.amplitude ?? this.amplitude,
      heading: changes.heading ?? this.heading,
      phase: changes.phase ?? this.phase,
      environment: changes.environment ?? this.environment,
    };
    if (changes.omega !== undefined) next.omega = changes.omega;
    else if (changes.period !== undefined) next.period = changes.period;
    else next.omega = this.omega;
    return new RegularWave(next);
  }
}

/**
 * Encounter frequency ω_e = ω − k U cos β [rad/s] of a wave of frequency ω [rad/s] and heading β [rad]
 * relative to a body moving at U [m/s] along its x axis, k from ω² = g k tanh(k h) (e.g. Faltinsen 1990,
 * eq. 3.2 with β measured from the direction of travel). Negative for waves overtaking the body faster than
 * their phase speed allows it to catch them. The one place the library computes ω_e (g and depth from the
 * `Environment`; Jensen's deep-water model passes `{ g, depth: Infinity }`).
 */
export function encounterFrequency(omega: number, heading: number, speed: number, environment: Pick<Environment, 'g' | 'depth'> = defaultEnvironment): number {
  if (speed === 0) return omega;
  return encounterFrequencyFromWaveNumber(omega, waveNumber(omega, environment.depth, environment.g), heading, speed);
}

/**
 * ω_e = ω − k U cos β [rad/s] for a wave whose wave number k [rad/m] is already known (a `RegularWave`'s `k`, an
 * irregular sea's `waveNumber[i]`): the formula of {@link encounterFrequency} without solving the dispersion
 * relation again, for loops over many components. Allocates nothing.
 */
export function encounterFrequencyFromWaveNumber(omega: number, k: number, heading: number, speed: number): number {
  return omega - k * speed * Math.cos(heading);
}
