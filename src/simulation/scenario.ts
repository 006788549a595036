import type { WarningHandler } from '../warnings.js';
import { VesselHydroError } from '../errors.js';
import type { MotionModel } from '../motion/model.js';
import { SimulationClock, type SimulationClockOptions } from './clock.js';
import { ProcessRecorder, type ProcessChannel } from './process.js';
import { DOF_NAMES, DOF_UNITS } from '../hydro/dofs.js';

/**
 * A body (ship, barge) of a scenario: only its name. Where it sits is the model's business (its placement
 * option; see `BodyPlacement` in motion/model.ts): the scenario reads earth-frame poses.
 */
export interface ScenarioBody {
  /** Name shown in plots, CSV headers and `window.vesselHydro.bodies()`. */
  name: string;
}

/** What a scenario records into its process. */
export interface ScenarioRecordOptions {
  /** Simulated seconds between samples; default 1/20 s (rounded to whole clock steps). */
  interval?: number;
  /** Samples kept (ring buffer); default 2000. */
  capacity?: number;
  /**
   * Record the 6 pose values of every body (channels `<name>.surge` … `<name>.yaw`: the earth-frame x, y, z [m],
   * roll, pitch, yaw [rad] of its origin, placement included — the surge … yaw motions of a body placed at the
   * earth origin at heading 0); default true.
   */
  motions?: boolean;
  /** Further channels, e.g. line tensions, filled by {@link sample}. */
  extraChannels?: readonly ProcessChannel[];
  /** Writes the extra channels' values into `out` (length = extraChannels.length) at each sample time. */
  sample?: (scenario: Scenario, out: Float64Array) => void;
}

/** Options of a {@link Scenario}. */
export interface ScenarioOptions {
  /** The bodies of the case, in the model's body order. */
  bodies: readonly ScenarioBody[];
  /** The motion model (any {@link MotionModel}); it is reset to the scenario's start time. */
  model: MotionModel;
  /** A clock, or options for a new one. */
  clock?: SimulationClock | SimulationClockOptions;
  /** Recording options. */
  record?: ScenarioRecordOptions;
  /**
   * Simulation time to start at [s] (default 0), e.g. to carry the time over when a case is rebuilt.
   * `reset()` still returns to 0.
   */
  startTime?: number;
  /** Receives clock warnings. */
  onWarning?: WarningHandler;
  /** Called by {@link Scenario.reset} after the clock and the model were reset (e.g. to repair broken lines). */
  onReset?: (scenario: Scenario) => void;
}


/**
 * A case under chosen parameters (seed paper Sect. 4): its bodies, one motion model, one clock and the
 * recorded process. Pages and tests drive it the same way — `update(wallSeconds)` once per frame, or
 * `advance(simSeconds)` in scripts — and read `poses` (earth frame). The clock is the one owner of time: at
 * each fixed step it calls `model.advance(fixedStep)`, then the scenario copies `model.pose`. Runs in Node;
 * allocates nothing per update once built.
 */
export class Scenario {
  /** The simulation clock. */
  readonly clock: SimulationClock;
  /** The recorded process (history of states). */
  readonly process: ProcessRecorder;
  /** The bodies, in model order. */
  readonly bodyList: readonly ScenarioBody[];
  /**
   * Earth-frame poses, 6N: x, y, z [m] of each body origin and roll, pitch, yaw [rad] (placement included; z-y-x
   * Euler angles, yaw applied last): a copy of the model's `pose` at the clock time.
   */
  readonly poses: Float64Array;
  private _model: MotionModel;
  private readonly onReset: ((scenario: Scenario) => void) | undefined;
  private readonly recordMotions: boolean;
  private readonly extra: Float64Array;
  private readonly sampleValues: Float64Array;
  private readonly sampleExtra: ((scenario: Scenario, out: Float64Array) => void) | undefined;
  private readonly recordSteps: number;
  private stepsSinceRecord = 0;

  /**
   * Builds the case at `startTime` (default: the clock's time, 0 for a new clock) from its bodies, model and clock,
   * and resets the model to that time; throws VesselHydroError `scenario.invalid` for no body or
   * `scenario.invalid-model` for a model whose body count differs.
   */
  constructor(options: ScenarioOptions) {
    const { bodies, model } = options;
    if (bodies.length === 0) throw new VesselHydroError('scenario.invalid', 'Scenario: give at least one body', { field: 'bodies' });
    checkModel(model, bodies.length);
    this._model = model;
    this.onReset = options.onReset;
    this.bodyList = bodies.map((b) => ({ name: b.name }));
    this.clock = options.clock instanceof SimulationClock
      ? options.clock
      : new SimulationClock({ ...options.clock, ...(options.onWarning ? { onWarning: options.onWarning } : {}) });
    const n = bodies.length;
    this.poses = new Float64Array(6 * n);
    const rec = options.record ?? {};
    this.recordMotions = rec.motions ?? true;
    const channels: ProcessChannel[] = [];
    if (this.recordMotions) {
      for (const b of this.bodyList) for (let d = 0; d < 6; d++) channels.push({ name: `${b.name}.${DOF_NAMES[d]}`, unit: DOF_UNITS[d]! });
    }
    const extraChannels = rec.extraChannels ?? [];
    channels.push(...extraChannels);
    if (channels.length === 0) throw new VesselHydroError('scenario.invalid', 'Scenario: recording needs motions or extraChannels', { field: 'record' });
    if (extraChannels.length > 0 && !rec.sample) throw new VesselHydroError('scenario.invalid', 'Scenario: record.extraChannels needs record.sample to fill them', { field: 'record.sample' });
    this.process = new ProcessRecorder({ channels, capacity: rec.capacity ?? 2000 });
    this.extra = new Float64Array(extraChannels.length);
    this.sampleValues = new Float64Array(channels.length);
    this.sampleExtra = rec.sample;
    const interval = rec.interval ?? 1 / 20;
    if (!(interval > 0)) throw new VesselHydroError('scenario.invalid', `Scenario: record.interval must be positive [s], got ${interval}`, { field: 'record.interval' });
    this.recordSteps = Math.max(1, Math.round(interval / this.clock.fixedStep));
    if (options.startTime !== undefined) this.clock.reset(options.startTime);
    model.reset(this.clock.time);
    this.refresh();
    this.recordSample();
  }

  /** The motion model. */
  get model(): MotionModel {
    return this._model;
  }

  /** Simulation time [s]. */
  get time(): number {
    return this.clock.time;
  }

  /** Number of bodies. */
  get bodyCount(): number {
    return this.bodyList.length;
  }

  /**
   * Switches the motion model (same number of bodies) without touching the scene; time goes on: the new model is
   * `reset(clock.time)`, so it takes over at the current time from its initial state.
   */
  setModel(model: MotionModel): void {
    checkModel(model, this.bodyList.length);
    model.reset(this.clock.time);
    this._model = model;
    this.refresh();
  }

  /** Feeds one frame's wall-clock interval [s]; steps the model for every fixed step due. Returns steps taken. */
  update(wallSeconds: number): number {
    const n = this.clock.tick(wallSeconds, this.onStep);
    if (n > 0) this.refresh();
    return n;
  }

  /** Advances by `simSeconds` of simulation time whether paused or not (scripts, tests). Returns steps taken. */
  advance(simSeconds: number): number {
    const n = this.clock.advanceBy(simSeconds, this.onStep);
    this.refresh();
    return n;
  }

  /** Back to time 0: resets the clock, the model (`model.reset(0)`), calls `onReset` and clears the process; records the initial state. */
  reset(): void {
    this.clock.reset(0);
    this._model.reset(0);
    this.refresh();
    this.onReset?.(this);
    this.process.clear();
    this.stepsSinceRecord = 0;
    this.recordSample();
  }

  /** Earth-frame pose of body `i` copied into `out` (length 6) and returned. */
  pose(i: number, out: number[] | Float64Array = new Array<number>(6)): number[] | Float64Array {
    for (let d = 0; d < 6; d++) out[d] = this.poses[6 * i + d]!;
    return out;
  }

  /** Every body's name and earth-frame pose (allocates: for the page hook and scripts, not per frame). */
  bodies(): { name: string; pose: number[] }[] {
    return this.bodyList.map((b, i) => ({ name: b.name, pose: Array.from(this.poses.subarray(6 * i, 6 * i + 6)) }));
  }

  /** The recorded process as CSV (see `ProcessRecorder.toCSV`). */
  toCSV(): string {
    return this.process.toCSV();
  }

  private readonly onStep = (dt: number): void => {
    this._model.advance(dt);
    this.stepsSinceRecord++;
    if (this.stepsSinceRecord >= this.recordSteps) {
      this.stepsSinceRecord = 0;
      this.refresh();
      this.recordSample();
    }
  };

  /** Copies the model's earth-frame pose. */
  private refresh(): void {
    this.poses.set(this._model.pose);
  }

  private recordSample(): void {
    let k = 0;
    if (this.recordMotions) {
      for (let i = 0; i < this.poses.length; i++) this.sampleValues[k++] = this.poses[i]!;
    }
    if (this.sampleExtra) {
      this.sampleExtra(this, this.extra);
      for (let i = 0; i < this.extra.length; i++) this.sampleValues[k++] = this.extra[i]!;
    }
    this.process.record(this.clock.time, this.sampleValues);
  }
}

function checkModel(model: MotionModel, bodyCount: number): void {
  if (model === null || typeof model !== 'object' || typeof model.advance !== 'function' || typeof model.reset !== 'function' || !(model.pose instanceof Float64Array)) {
    throw new VesselHydroError('scenario.invalid-model', 'Scenario: model must implement MotionModel { bodyCount, time, pose: Float64Array, advance(dt), reset(startTime?) }', { field: 'model' });
  }
  if (model.bodyCount !== bodyCount) {
    throw new VesselHydroError('scenario.invalid-model', `Scenario: the model moves ${model.bodyCount} bodies but the case has ${bodyCount}; give one body per model body`, { field: 'model.bodyCount' });
  }
  if (model.pose.length !== 6 * bodyCount) {
    throw new VesselHydroError('scenario.invalid-model', `Scenario: model.pose has ${model.pose.length} entries for ${bodyCount} bodies; it needs 6 per body`, { field: 'model.pose' });
  }
}
