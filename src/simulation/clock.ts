import type { WarningHandler } from '../warnings.js';
import { ignoreWarnings } from '../warnings.js';
import { VesselHydroError } from '../errors.js';

/** Options of a {@link SimulationClock}. */
export interface SimulationClockOptions {
  /** Fixed physics step [s]; default 1/120 s. Simulation time always advances in whole steps. */
  fixedStep?: number;
  /** Most fixed steps taken for one {@link SimulationClock.tick}; the rest of the backlog is dropped. Default 30. */
  maxSubSteps?: number;
  /** Simulated seconds per wall-clock second; default 1. */
  timeScale?: number;
  /** Longest wall-clock interval one tick accepts [s] (a hidden tab or a breakpoint); default 0.25 s. */
  maxWallStep?: number;
  /** Start paused; default false. */
  paused?: boolean;
  /** Receives `clock.backlog-dropped` when a tick needed more than `maxSubSteps` steps. */
  onWarning?: WarningHandler;
}

/**
 * The one simulation clock of a scenario: play, pause, speed factor and reset, with a fixed-step
 * accumulator (the cannon-es `fixedStep` pattern). Simulation time comes from wall-clock intervals times the
 * speed factor, never from a frame count, so a page runs at the same simulated speed at 30 or 144 frames/s.
 */
export class SimulationClock {
  /** Fixed physics step [s]. */
  readonly fixedStep: number;
  /** Most fixed steps per tick. */
  readonly maxSubSteps: number;
  /** Longest accepted wall-clock interval per tick [s]. */
  readonly maxWallStep: number;
  private _time = 0;
  private _start = 0;
  private _steps = 0;
  private _accumulator = 0;
  private _timeScale: number;
  private _paused: boolean;
  private readonly onWarning: WarningHandler;

  /** A clock at t = 0 (defaults: 1/120 s fixed step, 30 sub-steps, time scale 1, 0.25 s wall-step cap); throws VesselHydroError `clock.invalid-option` for a non-positive step or cap or a non-integer sub-step limit. */
  constructor(options: SimulationClockOptions = {}) {
    const { fixedStep = 1 / 120, maxSubSteps = 30, timeScale = 1, maxWallStep = 0.25, paused = false } = options;
    if (!(fixedStep > 0) || !Number.isFinite(fixedStep)) {
      throw new VesselHydroError('clock.invalid-option', `SimulationClock: fixedStep must be a positive number of seconds, got ${fixedStep}`, { field: 'fixedStep' });
    }
    if (!Number.isInteger(maxSubSteps) || maxSubSteps < 1) {
      throw new VesselHydroError('clock.invalid-option', `SimulationClock: maxSubSteps must be a positive integer, got ${maxSubSteps}`, { field: 'maxSubSteps' });
    }
    if (!(maxWallStep > 0)) throw new VesselHydroError('clock.invalid-option', `SimulationClock: maxWallStep must be positive [s], got ${maxWallStep}`, { field: 'maxWallStep' });
    this.fixedStep = fixedStep;
    this.maxSubSteps = maxSubSteps;
    this.maxWallStep = maxWallStep;
    this._timeScale = checkScale(timeScale);
    this._paused = paused;
    this.onWarning = options.onWarning ?? ignoreWarnings;
  }

  /** Simulation time [s] = completed steps × fixedStep (plus the start time given to {@link reset}). */
  get time(): number {
    return this._time;
  }

  /** Number of fixed steps taken since the last reset. */
  get steps(): number {
    return this._steps;
  }

  /** True while paused. */
  get paused(): boolean {
    return this._paused;
  }

  /** Simulated seconds per wall-clock second. */
  get timeScale(): number {
    return this._timeScale;
  }

  /** Sets the speed factor (≥ 0; 0 freezes time like a pause). */
  setTimeScale(timeScale: number): void {
    this._timeScale = checkScale(timeScale);
  }

  /** Resumes. */
  play(): void {
    this._paused = false;
  }

  /** Pauses: ticks take no steps and the backlog is cleared. */
  pause(): void {
    this._paused = true;
    this._accumulator = 0;
  }

  /** Sets paused to `paused`. */
  setPaused(paused: boolean): void {
    if (paused) this.pause();
    else this.play();
  }

  /** Back to `startTime` [s] (default 0) with an empty accumulator; keeps paused state and speed. */
  reset(startTime = 0): void {
    if (!Number.isFinite(startTime)) throw new VesselHydroError('clock.invalid-option', `SimulationClock.reset: startTime must be finite [s], got ${startTime}`, { field: 'startTime' });
    this._start = startTime;
    this._time = startTime;
    this._steps = 0;
    this._accumulator = 0;
  }

  /**
   * Feeds `wallSeconds` of wall-clock time. Calls `step(fixedStep, timeAfterStep)` once per whole fixed
   * step now due and returns how many were taken. Time only advances here and in {@link advanceBy}; a `step` that
   * throws leaves the time at the last step it completed and the error propagates.
   */
  tick(wallSeconds: number, step?: (dt: number, time: number) => void): number {
    if (this._paused || !(wallSeconds > 0)) return 0;
    const wall = Math.min(wallSeconds, this.maxWallStep);
    this._accumulator += wall * this._timeScale;
    let taken = 0;
    // Round-off guard: a backlog within 1e-9 of a whole step counts as that step.
    while (this._accumulator >= this.fixedStep * (1 - 1e-9)) {
      if (taken === this.maxSubSteps) {
        this.onWarning({
          code: 'clock.backlog-dropped',
          message: `SimulationClock: more than ${this.maxSubSteps} steps of ${this.fixedStep} s were due in one tick; ` +
            `dropped ${this._accumulator.toFixed(4)} s of backlog (lower timeScale or raise maxSubSteps).`,
        });
        this._accumulator = 0;
        break;
      }
      this._accumulator -= this.fixedStep;
      this.stepOnce(step);
      taken++;
    }
    if (this._accumulator < 0) this._accumulator = 0;
    return taken;
  }

  /**
   * Advances simulation time by `simSeconds` in whole fixed steps regardless of pause and speed
   * (for tests, scripted runs and "step" buttons). Returns the number of steps taken.
   */
  advanceBy(simSeconds: number, step?: (dt: number, time: number) => void): number {
    const n = Math.round(simSeconds / this.fixedStep);
    for (let i = 0; i < n; i++) this.stepOnce(step);
    return n;
  }

  /** One fixed step: time advances, then `step` runs; a `step` that throws undoes the step (time stays at the last completed one). */
  private stepOnce(step: ((dt: number, time: number) => void) | undefined): void {
    this.setSteps(this._steps + 1);
    if (!step) return;
    try {
      step(this.fixedStep, this._time);
    } catch (error) {
      this.setSteps(this._steps - 1);
      throw error;
    }
  }

  private setSteps(steps: number): void {
    this._steps = steps;
    // Time from the step count, so it does not drift by summed round-off.
    this._time = this._start + steps * this.fixedStep;
  }
}

function checkScale(timeScale: number): number {
  if (!(timeScale >= 0) || !Number.isFinite(timeScale)) {
    throw new VesselHydroError('clock.invalid-option', `SimulationClock: timeScale must be a finite number ≥ 0, got ${timeScale}`, { field: 'timeScale' });
  }
  return timeScale;
}
