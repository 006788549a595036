/**
 * One vessel of the closed-form model (Jensen et al. 2004) in a regular wave over time: a {@link MotionModel} of one
 * body, with point motions and accelerations (formulas: `motions.ts`; the hull: `hull.ts`).
 */
import type { Complex } from '../../math/complex.js';
import { encounterFrequencyFromWaveNumber, type RegularWave } from '../../environment/waves.js';
import { ignoreWarnings } from '../../warnings.js';
import { ClosedFormModel } from '../model.js';
import { prepareJensenHull, type JensenHull, type JensenHullParams, type JensenOptions } from './hull.js';
import { jensenDepthWarning, jensenResponseInto, type JensenMotions } from './motions.js';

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
 * Writes heave, roll and pitch of a pose [x, y, z, roll, pitch, yaw] into `out` from `offset`, from complex amplitudes
 * per metre (`amplitudes` at `ampOffset`: heave, pitch, roll as re/im pairs), the wave amplitude [m] and the total
 * phase ω_e t + φ_s [rad] of the wave at the body origin (seed paper Eq. 1: η = Re{ξ A e^{i phase}}).
 * x, y and yaw are not touched. Returns `out`; allocates nothing.
 */
export function jensenPoseInto(
  amplitudes: Float64Array,
  ampOffset: number,
  waveAmplitude: number,
  phase: number,
  out: Float64Array,
  offset = 0,
): Float64Array {
  const c = waveAmplitude * Math.cos(phase);
  const s = waveAmplitude * Math.sin(phase);
  out[offset + 2] = (amplitudes[ampOffset] as number) * c - (amplitudes[ampOffset + 1] as number) * s;
  out[offset + 4] = (amplitudes[ampOffset + 2] as number) * c - (amplitudes[ampOffset + 3] as number) * s;
  out[offset + 3] = (amplitudes[ampOffset + 4] as number) * c - (amplitudes[ampOffset + 5] as number) * s;
  return out;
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
    jensenPoseInto(this.amplitudes, 0, this.currentWave.amplitude, this.phaseAt(t), out);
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
