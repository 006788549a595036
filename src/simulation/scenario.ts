import type { WarningHandler } from '../warnings.js';
import { VesselHydroError } from '../errors.js';
import type { Channel } from '../channel.js';
import type { MotionModel } from '../motion/model.js';
import { SimulationClock, type SimulationClockOptions } from './clock.js';
import { ProcessRecorder } from './process.js';
import type { Sink, SinkOptions } from './sink.js';
import { DOF_NAMES, DOF_UNITS } from '../hydro/dofs.js';

/**
 * A body (ship, barge) of a scenario: only its name. Where it sits is the model's business (its placement
 * option; see `BodyPlacement` in motion/model.ts): the scenario reads earth-frame poses.
 */
export interface ScenarioBody {
  /** Name shown in plots, CSV headers and `window.vesselHydro.bodies()`. */
  name: string;
}

/** The channels a scenario samples, and how often its own recorder (the process) keeps them. */
export interface ScenarioRecordOptions {
  /** Simulated seconds between samples of the process; default 1/20 s (rounded to whole clock steps). */
  interval?: number;
  /** Samples the process keeps (ring buffer); default 2000. */
  capacity?: number;
  /**
   * Sample the 6 pose values of every body (channels `<name>.surge` … `<name>.yaw`: the earth-frame x, y, z [m],
   * roll, pitch, yaw [rad] of its origin, placement included — the surge … yaw motions of a body placed at the
   * earth origin at heading 0); default true.
   */
  motions?: boolean;
  /** Further channels, e.g. line tensions, filled by {@link sample}. */
  extraChannels?: readonly Channel[];
  /** Writes the extra channels' values into `out` (length = extraChannels.length) at each sample time; should not allocate. */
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
  /** The sampled channels and the process recorder's interval and capacity. */
  record?: ScenarioRecordOptions;
  /** Further receivers of the samples (streaming statistics, …), each at its interval (default every step). */
  sinks?: readonly (Sink | SinkOptions)[];
  /**
   * Simulation time to start at [s] (default 0), e.g. to carry the time over when a case is rebuilt.
   * `reset()` still returns to 0.
   */
  startTime?: number;
  /**
   * When the model throws or its pose stops being finite: false (default) lets the error propagate; true stops
   * the scenario instead — it keeps the last good poses and time, {@link Scenario.failure} holds the message, and
   * it takes no more steps until {@link Scenario.reset} or {@link Scenario.setModel} (a live page).
   */
  stopOnError?: boolean;
  /** Receives clock warnings. */
  onWarning?: WarningHandler;
  /** Called by {@link Scenario.reset} after the clock and the model were reset (e.g. to repair broken lines). */
  onReset?: (scenario: Scenario) => void;
}

/** A sink, the clock steps between its samples and the steps to go. */
interface SinkEntry {
  sink: Sink;
  steps: number;
  due: number;
}

/**
 * A case under chosen parameters (seed paper Sect. 4): its bodies, one motion model, one clock and the
 * recorded process. Pages and tests drive it the same way — `update(wallSeconds)` once per frame, or
 * `advance(simSeconds)` headless in scripts and studies — and read `poses` (earth frame). The clock is the one
 * owner of time: at each fixed step it calls `model.advance(fixedStep)`, the scenario copies `model.pose` and
 * feeds the samples of its {@link channels} to the sinks that are due (the process recorder, streaming
 * statistics, …). Runs in Node; allocates nothing per update once built.
 */
export class Scenario {
  /** The simulation clock. */
  readonly clock: SimulationClock;
  /** The recorded process (history of states): the scenario's own sink. */
  readonly process: ProcessRecorder;
  /** The bodies, in model order. */
  readonly bodyList: readonly ScenarioBody[];
  /** The sampled channels, in the order of the values every sink receives. */
  readonly channels: readonly Channel[];
  /**
   * Earth-frame poses, 6N: x, y, z [m] of each body origin and roll, pitch, yaw [rad] (placement included; z-y-x
   * Euler angles, yaw applied last): a copy of the model's `pose` after the last good step.
   */
  readonly poses: Float64Array;
  private _model: MotionModel;
  private _failure = '';
  private _physicsMs = 0;
  private readonly stopOnError: boolean;
  private readonly onReset: ((scenario: Scenario) => void) | undefined;
  private readonly recordMotions: boolean;
  private readonly sampleValues: Float64Array;
  private readonly extra: Float64Array;
  private readonly sampleExtra: ((scenario: Scenario, out: Float64Array) => void) | undefined;
  private readonly sinks: SinkEntry[] = [];

  /**
   * Builds the case at `startTime` (default: the clock's time, 0 for a new clock) from its bodies, model and clock,
   * resets the model to that time and gives every sink the initial state; throws VesselHydroError
   * `scenario.invalid` for no body or no channel, `scenario.invalid-model` for a model whose body count differs.
   */
  constructor(options: ScenarioOptions) {
    const { bodies, model } = options;
    if (bodies.length === 0) throw new VesselHydroError('scenario.invalid', 'Scenario: give at least one body', { field: 'bodies' });
    checkModel(model, bodies.length);
    this._model = model;
    this.onReset = options.onReset;
    this.stopOnError = options.stopOnError ?? false;
    this.bodyList = bodies.map((b) => ({ name: b.name }));
    this.clock = options.clock instanceof SimulationClock
      ? options.clock
      : new SimulationClock({ ...options.clock, ...(options.onWarning ? { onWarning: options.onWarning } : {}) });
    this.poses = new Float64Array(6 * bodies.length);
    const rec = options.record ?? {};
    this.recordMotions = rec.motions ?? true;
    this.channels = scenarioChannels(this.bodyList, rec);
    this.sampleValues = new Float64Array(this.channels.length);
    this.extra = this.sampleValues.subarray(this.recordMotions ? this.poses.length : 0);
    this.sampleExtra = rec.sample;
    this.process = new ProcessRecorder({ channels: this.channels, capacity: rec.capacity ?? 2000 });
    this.addSink({ sink: this.process, interval: rec.interval ?? 1 / 20 });
    for (const sink of options.sinks ?? []) this.addSink(sink);
    if (options.startTime !== undefined) this.clock.reset(options.startTime);
    model.reset(this.clock.time);
    this.poses.set(model.pose);
    this.recordInitial();
  }

  /** The motion model. */
  get model(): MotionModel {
    return this._model;
  }

  /** Simulation time [s]: that of the last completed step. */
  get time(): number {
    return this.clock.time;
  }

  /** Fixed steps taken since the start or the last reset. */
  get steps(): number {
    return this.clock.steps;
  }

  /** Number of bodies. */
  get bodyCount(): number {
    return this.bodyList.length;
  }

  /** With `stopOnError`: the message of the error that stopped the scenario, or '' while it runs. */
  get failure(): string {
    return this._failure;
  }

  /** Wall-clock time the last {@link update} or {@link advance} spent stepping (model and sinks) [ms]. */
  get physicsMs(): number {
    return this._physicsMs;
  }

  /**
   * Adds a sink fed from the next step on, every `interval` simulated seconds (rounded to whole clock steps;
   * default every step); throws VesselHydroError `scenario.invalid` for an interval that is not positive.
   */
  addSink(sink: Sink | SinkOptions): void {
    const options: SinkOptions = 'sink' in sink ? sink : { sink };
    const interval = options.interval ?? this.clock.fixedStep;
    if (!(interval > 0)) throw new VesselHydroError('scenario.invalid', `Scenario: a sink's interval must be positive [s], got ${interval}`, { field: 'interval' });
    const steps = Math.max(1, Math.round(interval / this.clock.fixedStep));
    this.sinks.push({ sink: options.sink, steps, due: steps });
  }

  /** Stops feeding `sink` (no-op if it is not fed). */
  removeSink(sink: Sink): void {
    const i = this.sinks.findIndex((e) => e.sink === sink);
    if (i >= 0) this.sinks.splice(i, 1);
  }

  /**
   * Switches the motion model (same number of bodies) without touching the scene; time goes on: the new model is
   * `reset(clock.time)`, so it takes over at the current time from its initial state. Clears a failure.
   */
  setModel(model: MotionModel): void {
    checkModel(model, this.bodyList.length);
    model.reset(this.clock.time);
    this._model = model;
    this._failure = '';
    this.poses.set(model.pose);
  }

  /** Feeds one frame's wall-clock interval [s]; steps the model for every fixed step due. Returns steps taken. */
  update(wallSeconds: number): number {
    if (this._failure) return (this._physicsMs = 0);
    return this.run(() => this.clock.tick(wallSeconds, this.onStep));
  }

  /** Advances by `simSeconds` of simulation time whether paused or not (scripts, studies, tests). Returns steps taken. */
  advance(simSeconds: number): number {
    if (this._failure) return (this._physicsMs = 0);
    return this.run(() => this.clock.advanceBy(simSeconds, this.onStep));
  }

  /** Back to time 0: resets the clock, the model (`model.reset(0)`), calls `onReset`, clears every sink and the failure; gives the sinks the initial state. */
  reset(): void {
    this.clock.reset(0);
    this._model.reset(0);
    this._failure = '';
    this.poses.set(this._model.pose);
    this.onReset?.(this);
    for (const e of this.sinks) {
      e.sink.clear();
      e.due = e.steps;
    }
    this.recordInitial();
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

  /** Runs `steps` (a clock call) timed, and with `stopOnError` turns its error into {@link failure}. */
  private run(steps: () => number): number {
    const started = performance.now();
    const before = this.clock.steps;
    try {
      return steps();
    } catch (error) {
      if (!this.stopOnError) throw error;
      this._failure = error instanceof Error ? error.message : String(error);
      return this.clock.steps - before;
    } finally {
      this._physicsMs = performance.now() - started;
    }
  }

  private readonly onStep = (dt: number, time: number): void => {
    const model = this._model;
    model.advance(dt);
    const pose = model.pose;
    for (let i = 0; i < pose.length; i++) {
      if (!Number.isFinite(pose[i]!)) {
        throw new VesselHydroError('scenario.diverged', `Scenario: the model diverged at t = ${time.toFixed(2)} s: pose[${i}] (body ${Math.floor(i / 6)}, ${DOF_NAMES[i % 6]}) is not finite.`, { field: `pose[${i}]` });
      }
    }
    this.poses.set(pose);
    let sampled = false;
    for (const e of this.sinks) {
      if (--e.due > 0) continue;
      e.due = e.steps;
      if (!sampled) this.sample();
      sampled = true;
      e.sink.record(time, this.sampleValues);
    }
  };

  /** Writes the channels' values at the current state into `sampleValues`. */
  private sample(): void {
    if (this.recordMotions) this.sampleValues.set(this.poses);
    this.sampleExtra?.(this, this.extra);
  }

  private recordInitial(): void {
    this.sample();
    for (const e of this.sinks) e.sink.record(this.clock.time, this.sampleValues);
  }
}

/** The channels of a scenario: each body's motions (if recorded), then the extra channels. */
function scenarioChannels(bodies: readonly ScenarioBody[], rec: ScenarioRecordOptions): Channel[] {
  const channels: Channel[] = [];
  if (rec.motions ?? true) {
    for (const b of bodies) for (let d = 0; d < 6; d++) channels.push({ name: `${b.name}.${DOF_NAMES[d]}`, unit: DOF_UNITS[d]! });
  }
  const extraChannels = rec.extraChannels ?? [];
  channels.push(...extraChannels.map((c) => ({ name: c.name, unit: c.unit })));
  if (channels.length === 0) throw new VesselHydroError('scenario.invalid', 'Scenario: recording needs motions or extraChannels', { field: 'record' });
  if (extraChannels.length > 0 && !rec.sample) throw new VesselHydroError('scenario.invalid', 'Scenario: record.extraChannels needs record.sample to fill them', { field: 'record.sample' });
  const interval = rec.interval ?? 1 / 20;
  if (!(interval > 0)) throw new VesselHydroError('scenario.invalid', `Scenario: record.interval must be positive [s], got ${interval}`, { field: 'record.interval' });
  return channels;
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
