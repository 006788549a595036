/**
 * The one motion contract (ARCHITECTURE.md, STYLE.md rule 8). Every motion model of the library implements
 * {@link MotionModel} itself: closed-form Jensen vessels and fleets, RAO responses in regular waves, irregular
 * responses, the Fossen and (later) Cummins time-domain models. A scenario, a page or a user's script drives any of
 * them the same way and can swap one for another without touching the scene.
 *
 * One pose convention: `pose` holds, for each body n, the earth-frame pose of the body origin at model time,
 * placement included — x, y, z [m], roll, pitch, yaw [rad] (z-y-x Euler angles, yaw applied last;
 * CONVENTIONS.md "Frames"). Body n owns entries 6n … 6n+5.
 *
 * One owner of time: the simulation clock (`SimulationClock`) decides when and by how much a model advances; a model
 * never keeps a wall clock, a pause flag or a sub-step limit of its own. `advance(dt)` integrates or evaluates over
 * exactly `dt` seconds of simulation time (an ODE model may take internal steps).
 */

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
 * A model whose pose is a closed-form function of time (Jensen, RAO and irregular responses): besides the contract
 * it answers "pose at time t" for any t without changing its state.
 */
export interface PoseAtTime {
  /** Writes the earth-frame pose of every body origin at time `t` [s] (6N values) into `out` and returns it; allocates nothing. */
  poseAt(t: number, out: Float64Array): Float64Array;
}

/** Type guard: does `model` answer {@link PoseAtTime.poseAt} (a closed-form model)? */
export function hasPoseAt(model: MotionModel): model is MotionModel & PoseAtTime {
  return typeof (model as Partial<PoseAtTime>).poseAt === 'function';
}
