/**
 * The one motion contract (ARCHITECTURE.md, STYLE.md rule 8). Every motion model of the library implements
 * {@link MotionModel} itself: closed-form Jensen vessels and fleets, RAO responses in regular waves, irregular
 * responses, the Fossen and (later) Cummins time-domain models, and the still model. A scenario, a page or a
 * user's script drives any of them the same way and can swap one for another without touching the scene.
 *
 * One pose convention: `pose` holds, for each body n, the earth-frame pose of the body origin at model time,
 * placement included — x, y, z [m], roll, pitch, yaw [rad] (z-y-x Euler angles, yaw applied last;
 * CONVENTIONS.md "Frames"). Body n owns entries 6n … 6n+5.
 *
 * One place for the placement: the model. Where a body sits at rest ({@link BodyPlacement}: earth x, y, z of its
 * origin and its heading) is an option of the model that moves it (`placement`/`placements` of the closed-form
 * and RAO models, the initial pose of an ODE model); the scenario and the scene only read earth-frame poses.
 *
 * One owner of time: the simulation clock (`SimulationClock`) decides when and by how much a model advances; a model
 * never keeps a wall clock, a pause flag or a sub-step limit of its own. `advance(dt)` integrates or evaluates over
 * exactly `dt` seconds of simulation time (an ODE model may take internal integration steps).
 */
import { VesselHydroError } from '../errors.js';

/** The contract every motion model implements. */
export interface MotionModel {
  /** Number of bodies N. */
  readonly bodyCount: number;
  /** Model time [s]: the time `pose` refers to. Starts at the time given to {@link reset} (0 by default). */
  readonly time: number;
  /**
   * Earth-frame pose of every body origin at {@link time}, placement included (6N values, m and rad). The same array
   * is updated in place by {@link advance} and {@link reset}; copy it to keep a value.
   */
  readonly pose: Float64Array;
  /** Advances model time by `dt` ≥ 0 seconds of simulation time and updates {@link pose}. */
  advance(dt: number): void;
  /** Back to the initial state at time `startTime` [s] (default 0) and updates {@link pose}. */
  reset(startTime?: number): void;
}

/**
 * The one load callback of the time-domain models: adds forces [N] and moments [N·m] for the state at time `t` [s]
 * into `out` (6 per body, not zeroed by the callback: it accumulates). `pose` holds the earth-frame pose of every body
 * origin (x, y, z [m], roll, pitch, yaw [rad]); `velocity` the velocities as the model keeps them (body-frame ν for
 * `FossenModel`, earth-frame rates for `CumminsModel`). The frame of the loads — body axes, or earth axes with
 * moments about each body origin — is stated by the option that takes the callback (`FossenModel`'s `forces`: body
 * frame; `earthFrameForces` turns earth-frame ones into it). Called inside the right-hand side at every
 * integrator stage, so it must not allocate or keep the arrays.
 */
export type LoadFunction = (t: number, pose: Float64Array, velocity: Float64Array, out: Float64Array) => void;

/**
 * A model whose pose is a closed-form function of time (Jensen, RAO and irregular responses, the still model):
 * besides the contract it answers "pose at time t" for any t without changing its state.
 */
export interface PoseAtTime {
  /** Writes the earth-frame pose of every body origin at time `t` [s] (6N values) into `out` and returns it; allocates nothing. */
  poseAt(t: number, out: Float64Array): Float64Array;
}

/** Type guard: does `model` answer {@link PoseAtTime.poseAt} (a closed-form model)? */
export function hasPoseAt(model: MotionModel): model is MotionModel & PoseAtTime {
  return typeof (model as Partial<PoseAtTime>).poseAt === 'function';
}

/** Where a body sits at rest in the earth frame: its origin x, y, z [m] and heading [rad]. */
export interface BodyPlacement {
  /** Earth x of the body origin [m]; default 0. */
  x?: number;
  /** Earth y of the body origin [m]; default 0. */
  y?: number;
  /** Earth z of the body origin [m]; default 0 (on the calm free surface). */
  z?: number;
  /** Heading: angle from the earth x axis to the body x axis, counterclockwise [rad]; default 0. It is the pose's yaw at rest. */
  heading?: number;
}

/** Entries per body in a resolved placement array: x, y, z [m], heading [rad], cos(heading), sin(heading). */
const PLACEMENT_STRIDE = 6;

/**
 * Placements as a flat array, 6 per body (x, y, z [m], heading [rad] and its cosine and sine), defaults filled in; `placements` may be
 * omitted (all bodies at the earth origin, heading 0) or hold one entry per body.
 * @throws VesselHydroError `motion.invalid-placement` for a wrong count or a non-finite value
 */
export function resolvePlacements(bodyCount: number, placements: readonly Readonly<BodyPlacement>[] | undefined, where: string): Float64Array {
  const out = new Float64Array(PLACEMENT_STRIDE * bodyCount);
  for (let b = 0; b < bodyCount; b++) out[PLACEMENT_STRIDE * b + 4] = 1;
  if (placements === undefined) return out;
  if (!Array.isArray(placements) || placements.length !== bodyCount) {
    throw new VesselHydroError('motion.invalid-placement', `${where}: placements needs one entry per body (${bodyCount}), got ${Array.isArray(placements) ? placements.length : typeof placements}`, { field: 'placements' });
  }
  for (let b = 0; b < bodyCount; b++) {
    const p = placements[b] ?? {};
    const values = [p.x ?? 0, p.y ?? 0, p.z ?? 0, p.heading ?? 0];
    for (let k = 0; k < 4; k++) {
      if (typeof values[k] !== 'number' || !Number.isFinite(values[k])) {
        const key = ['x', 'y', 'z', 'heading'][k]!;
        throw new VesselHydroError('motion.invalid-placement', `${where}: placements[${b}].${key} must be a finite number (m, or rad for heading), got ${String(values[k])}`, { field: `placements[${b}].${key}` });
      }
      out[PLACEMENT_STRIDE * b + k] = values[k]!;
    }
    out[PLACEMENT_STRIDE * b + 4] = Math.cos(values[3]!);
    out[PLACEMENT_STRIDE * b + 5] = Math.sin(values[3]!);
  }
  return out;
}

/**
 * Earth-frame pose of body `body` from its motions about its placement (`placements` as from
 * {@link resolvePlacements}): position = placement + Rz(heading)·(surge, sway, heave), roll and pitch unchanged,
 * yaw = heading + yaw. Reads `motions[offset … offset+5]` and writes `out[offset … offset+5]` (may be the same
 * array). Allocates nothing.
 */
export function placeMotionInto(placements: Float64Array, body: number, motions: ArrayLike<number>, out: Float64Array, offset = 6 * body): void {
  const p = PLACEMENT_STRIDE * body;
  const heading = placements[p + 3]!;
  const c = placements[p + 4]!;
  const s = placements[p + 5]!;
  const surge = motions[offset]!;
  const sway = motions[offset + 1]!;
  out[offset] = placements[p]! + c * surge - s * sway;
  out[offset + 1] = placements[p + 1]! + s * surge + c * sway;
  out[offset + 2] = placements[p + 2]! + motions[offset + 2]!;
  out[offset + 3] = motions[offset + 3]!;
  out[offset + 4] = motions[offset + 4]!;
  out[offset + 5] = heading + motions[offset + 5]!;
}

/** Checks a time step `dt` [s] given to `advance`: finite and ≥ 0. */
export function checkStep(dt: number, where: string): void {
  if (!(dt >= 0) || !Number.isFinite(dt)) {
    throw new VesselHydroError('motion.invalid-step', `${where}: dt must be a finite number of seconds ≥ 0, got ${dt}`, { field: 'dt' });
  }
}

/** Checks a start time given to `reset`: finite. */
export function checkStartTime(startTime: number, where: string): void {
  if (!Number.isFinite(startTime)) {
    throw new VesselHydroError('motion.invalid-time', `${where}: startTime must be a finite number of seconds, got ${startTime}`, { field: 'startTime' });
  }
}

/**
 * Base of the closed-form models: keeps `time` and `pose` and implements {@link MotionModel.advance} and
 * {@link MotionModel.reset} by evaluating {@link PoseAtTime.poseAt} at the new time, so "pose at t" and "pose after
 * advancing to t" are the same numbers.
 */
export abstract class ClosedFormModel implements MotionModel, PoseAtTime {
  /** Number of bodies N. */
  abstract readonly bodyCount: number;
  /** Earth-frame pose of every body origin at {@link time} (6N values, m and rad), updated in place. */
  abstract readonly pose: Float64Array;
  private modelTime = 0;

  /** `modelName` prefixes error messages, e.g. `JensenVessel`. */
  protected constructor(private readonly modelName: string) {}

  /** Model time [s]. */
  get time(): number {
    return this.modelTime;
  }

  /** Writes the earth-frame pose of every body origin at time `t` [s] (6N values) into `out` and returns it. */
  abstract poseAt(t: number, out: Float64Array): Float64Array;

  /** Advances model time by `dt` ≥ 0 [s] and evaluates the pose there. */
  advance(dt: number): void {
    checkStep(dt, `${this.modelName}.advance`);
    if (dt === 0) return;
    this.modelTime += dt;
    this.poseAt(this.modelTime, this.pose);
  }

  /** Sets model time to `startTime` [s] (default 0) and evaluates the pose there. */
  reset(startTime = 0): void {
    checkStartTime(startTime, `${this.modelName}.reset`);
    this.modelTime = startTime;
    this.poseAt(this.modelTime, this.pose);
  }

  /** Re-evaluates the pose at the current time (after a wave, hull or placement change). */
  protected refreshPose(): void {
    this.poseAt(this.modelTime, this.pose);
  }
}
