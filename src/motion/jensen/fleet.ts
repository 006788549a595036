/**
 * Many vessels in one regular wave, each with its own closed-form (Jensen et al. 2004) response (seed paper
 * Sect. 5.3). No interaction between vessels (no shadowing). Poses of all vessels are written every frame
 * into one preallocated Float64Array; changing the wave recomputes every vessel's amplitudes.
 */
import { defaultEnvironment } from '../../environment/environment.js';
import { encounterFrequencyFromWaveNumber, type RegularWave } from '../../environment/waves.js';
import { ignoreWarnings } from '../../warnings.js';
import { VesselHydroError } from '../../errors.js';
import { ClosedFormModel } from '../model.js';
import { JensenInputError, prepareJensenHull, type JensenHull, type JensenHullParams, type JensenOptions } from './hull.js';
import { jensenDepthWarning, jensenResponseInto } from './motions.js';
import { jensenPoseInto } from './vessel.js';

/** One vessel of a fleet: earth-frame position of its body origin at t = 0 [m], heading ψ [rad], speed [m/s], hull. */
export interface FleetVessel {
  /** Earth x of the body origin at t = 0 [m]. */
  x: number;
  /** Earth y of the body origin at t = 0 [m]. */
  y: number;
  /** Heading ψ of the body x axis, counterclockwise from earth x [rad]; the pose's yaw. */
  heading: number;
  /** Forward speed [m/s]; default `hull.speed`, else 0. Overrides `hull.speed`. */
  speed?: number;
  /** Main particulars for the closed-form model. */
  hull: JensenHullParams;
}

/** Options of {@link JensenFleet}. */
export interface JensenFleetOptions extends JensenOptions {
  /** Whether vessels advance along their headings at their speeds (default true). Their motions are the same either way. */
  translate?: boolean;
}

/** Number of pose values per vessel: x, y, z, roll, pitch, yaw (earth frame). */
export const FLEET_POSE_STRIDE = 6;

/**
 * A fleet of N vessels in one regular wave, a {@link MotionModel} of N bodies (closed form: `poseAt(t)`). `pose`
 * holds 6 values per vessel (x, y, z, roll, pitch, yaw; m and rad, earth frame, placement included; vessel i at
 * 6i); `advance` and `reset` rewrite it without allocating. Each vessel's placement is its `x`, `y`, `heading`.
 * N is fixed: build a new fleet to add or remove vessels.
 */
export class JensenFleet extends ClosedFormModel {
  /** Number of vessels N. */
  readonly count: number;
  /** Number of bodies N (= {@link count}). */
  readonly bodyCount: number;
  /** Earth-frame poses at {@link time}, 6 per vessel: x, y, z (heave), roll, pitch, yaw. Updated in place. */
  readonly pose: Float64Array;
  /** Complex amplitudes per metre of wave amplitude, 6 per vessel: heave, pitch, roll as (re, im). */
  readonly amplitudes: Float64Array;
  /** Encounter frequency ω_e [rad/s] of each vessel. */
  readonly encounterFrequencies: Float64Array;
  private readonly spatialPhases: Float64Array;
  private readonly x0: Float64Array;
  private readonly y0: Float64Array;
  private readonly cosPsi: Float64Array;
  private readonly sinPsi: Float64Array;
  private readonly psi: Float64Array;
  private readonly speeds: Float64Array;
  private readonly hulls: JensenHull[];
  private readonly translate: boolean;
  private readonly options: JensenOptions;
  private currentWave: RegularWave;

  /**
   * Prepares every hull and computes the fleet's amplitudes in `wave`.
   * @param vessels the vessels (copied; later changes go through {@link JensenFleet.setVessel})
   * @param wave the regular wave
   * @param options `onWarning` (clamps, reported once per vessel hull), `environment` (ρ, g), `translate`
   * @throws JensenInputError naming the vessel index and the field that is wrong
   */
  constructor(vessels: readonly FleetVessel[], wave: RegularWave, options: JensenFleetOptions = {}) {
    super('JensenFleet');
    const n = vessels.length;
    this.count = n;
    this.bodyCount = n;
    this.pose = new Float64Array(FLEET_POSE_STRIDE * n);
    this.amplitudes = new Float64Array(6 * n);
    this.encounterFrequencies = new Float64Array(n);
    this.spatialPhases = new Float64Array(n);
    this.x0 = new Float64Array(n);
    this.y0 = new Float64Array(n);
    this.cosPsi = new Float64Array(n);
    this.sinPsi = new Float64Array(n);
    this.psi = new Float64Array(n);
    this.speeds = new Float64Array(n);
    this.hulls = new Array<JensenHull>(n);
    this.translate = options.translate ?? true;
    this.options = { onWarning: options.onWarning, environment: options.environment ?? defaultEnvironment };
    this.currentWave = wave;
    for (let i = 0; i < n; i++) this.place(i, vessels[i] as FleetVessel);
    this.setWave(wave);
    this.reset();
  }

  /** The current wave. */
  get wave(): RegularWave {
    return this.currentWave;
  }

  private place(index: number, vessel: FleetVessel): void {
    const where = `vessels[${index}]`;
    if (vessel === null || typeof vessel !== 'object') {
      throw new JensenInputError(where, `JensenFleet: ${where} must be an object { x, y, heading, speed?, hull }`);
    }
    for (const key of ['x', 'y', 'heading'] as const) {
      if (typeof vessel[key] !== 'number' || !Number.isFinite(vessel[key])) {
        throw new JensenInputError(`${where}.${key}`, `JensenFleet: ${where}.${key} must be a finite number (m for x, y; rad for heading), got ${String(vessel[key])}`);
      }
    }
    const speed = vessel.speed ?? vessel.hull?.speed ?? 0;
    const onWarning = this.options.onWarning ?? ignoreWarnings;
    let hull: JensenHull;
    try {
      hull = prepareJensenHull({ ...vessel.hull, speed }, {
        environment: this.options.environment,
        onWarning: (w) => onWarning({ code: w.code, message: `${where}: ${w.message}` }),
      });
    } catch (error) {
      if (error instanceof JensenInputError) {
        throw new JensenInputError(`${where}.${error.field.replace(/^hullParams\./, 'hull.')}`, `JensenFleet: ${where}: ${error.message}`);
      }
      throw error;
    }
    this.hulls[index] = hull;
    this.x0[index] = vessel.x;
    this.y0[index] = vessel.y;
    this.psi[index] = vessel.heading;
    this.cosPsi[index] = Math.cos(vessel.heading);
    this.sinPsi[index] = Math.sin(vessel.heading);
    this.speeds[index] = hull.speed;
  }

  private respond(index: number): void {
    const wave = this.currentWave;
    const beta = wave.heading - (this.psi[index] as number);
    const hull = this.hulls[index] as JensenHull;
    jensenResponseInto(hull, wave.omega, beta, this.amplitudes, 6 * index);
    this.encounterFrequencies[index] = encounterFrequencyFromWaveNumber(wave.omega, wave.k, beta, hull.speed);
    this.spatialPhases[index] =
      wave.phase - wave.k * ((this.x0[index] as number) * Math.cos(wave.heading) + (this.y0[index] as number) * Math.sin(wave.heading));
  }

  /** Replaces the wave and recomputes every vessel's amplitudes and encounter frequency. */
  setWave(wave: RegularWave): void {
    this.currentWave = wave;
    jensenDepthWarning(wave.omega, wave.environment, this.options.onWarning ?? ignoreWarnings);
    for (let i = 0; i < this.count; i++) this.respond(i);
    this.refreshPose();
  }

  /** Replaces vessel `index` (position, heading, speed, hull) and recomputes its response. */
  setVessel(index: number, vessel: FleetVessel): void {
    if (!Number.isInteger(index) || index < 0 || index >= this.count) {
      throw new VesselHydroError('jensen.index-out-of-range', `JensenFleet.setVessel: index must be an integer in [0, ${this.count - 1}], got ${index}`, { field: 'index' });
    }
    this.place(index, vessel);
    this.respond(index);
    this.refreshPose();
  }

  /**
   * Writes every vessel's earth-frame pose at time t [s] into `out` (length 6N) and returns it: x, y advance along
   * the heading at the vessel's speed (unless `translate: false`), z/roll/pitch = Re{ξ A e^{i(ω_e t + φ_s)}},
   * yaw = ψ. Allocates nothing.
   */
  poseAt(t: number, out: Float64Array): Float64Array {
    const poses = out;
    const amplitude = this.currentWave.amplitude;
    const translate = this.translate;
    for (let i = 0; i < this.count; i++) {
      const o = FLEET_POSE_STRIDE * i;
      const travelled = translate ? (this.speeds[i] as number) * t : 0;
      poses[o] = (this.x0[i] as number) + travelled * (this.cosPsi[i] as number);
      poses[o + 1] = (this.y0[i] as number) + travelled * (this.sinPsi[i] as number);
      poses[o + 5] = this.psi[i] as number;
      jensenPoseInto(this.amplitudes, 6 * i, amplitude, (this.encounterFrequencies[i] as number) * t + (this.spatialPhases[i] as number), poses, o);
    }
    return poses;
  }

  /** Vertical displacement [m] at time t [s] of body point (x, y) [m, body frame] of vessel `index`: heave + roll·y − pitch·x. */
  verticalDisplacementAt(index: number, x: number, y: number, t: number): number {
    const a = this.amplitudes;
    const o = 6 * index;
    const re = (a[o] as number) + (a[o + 4] as number) * y - (a[o + 2] as number) * x;
    const im = (a[o + 1] as number) + (a[o + 5] as number) * y - (a[o + 3] as number) * x;
    const p = (this.encounterFrequencies[index] as number) * t + (this.spatialPhases[index] as number);
    return this.currentWave.amplitude * (re * Math.cos(p) - im * Math.sin(p));
  }

  /** Vertical acceleration [m/s²] at time t [s] of body point (x, y) [m, body frame] of vessel `index`. */
  verticalAccelerationAt(index: number, x: number, y: number, t: number): number {
    const w = this.encounterFrequencies[index] as number;
    return -w * w * this.verticalDisplacementAt(index, x, y, t);
  }
}
