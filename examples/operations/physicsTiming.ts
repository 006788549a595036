/**
 * The physics time of the operations page per frame (the scenario's `physicsMs` of each frame's update) over the
 * last {@link TIMING_FRAMES} frames, and what a frame at 60 frames per second costs in real time.
 */

/** Wall time of the physics per frame [ms], over the last {@link TIMING_FRAMES} frames. */
export interface PhysicsTiming {
  /** The last frame's. */
  last: number;
  /** Mean over the frames of the window. */
  mean: number;
  /** Largest frame of the window. */
  max: number;
  /** Frames in the window (up to {@link TIMING_FRAMES}). */
  frames: number;
  /**
   * Physics time per simulated second of the window divided by 60 [ms]: what a frame at 60 frames per second costs
   * in real time, whatever the frame rate and speed of this browser (a slow renderer runs more steps per frame).
   */
  per60HzFrame: number;
}

/** Frames the physics timing averages over (about two seconds at 60 frames per second). */
export const TIMING_FRAMES = 120;

/** A sliding window of frames' physics time and simulated time. */
export class PhysicsTimer {
  private readonly window = new Float64Array(TIMING_FRAMES);
  private readonly simulated = new Float64Array(TIMING_FRAMES);
  private frameCount = 0;
  private readonly timing: PhysicsTiming = { last: 0, mean: 0, max: 0, frames: 0, per60HzFrame: 0 };

  /** Adds one frame: its physics time [ms] and the simulated time it advanced [s]; returns the timing. */
  frame(ms: number, simulatedSeconds: number): PhysicsTiming {
    const t = this.timing;
    this.window[this.frameCount % TIMING_FRAMES] = ms;
    this.simulated[this.frameCount % TIMING_FRAMES] = simulatedSeconds;
    this.frameCount++;
    const n = Math.min(this.frameCount, TIMING_FRAMES);
    let sum = 0;
    let max = 0;
    let simulated = 0;
    for (let i = 0; i < n; i++) {
      sum += this.window[i]!;
      simulated += this.simulated[i]!;
      if (this.window[i]! > max) max = this.window[i]!;
    }
    t.last = ms;
    t.mean = sum / n;
    t.max = max;
    t.frames = n;
    t.per60HzFrame = simulated > 0 ? sum / simulated / 60 : 0;
    return t;
  }

  /** Forgets every frame. */
  clear(): void {
    this.frameCount = 0;
    Object.assign(this.timing, { last: 0, mean: 0, max: 0, frames: 0, per60HzFrame: 0 });
  }

  /** A copy of the timing so far. */
  get physics(): PhysicsTiming {
    return { ...this.timing };
  }
}
