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
  /** Simulated time each frame advanced, mean over the window [s] (the page's speed × the frame's duration). */
  simulatedPerFrame: number;
}

/**
 * The page's line on the physics cost: what is measured (wall time of the model's steps only, not the drawing)
 * and the two ways of counting it, per 1/60 s of simulated time (the real-time budget) and per drawn frame (which
 * grows with the speed and with a slow renderer's longer frames).
 */
export function describePhysicsTiming(t: PhysicsTiming, budgetMs: number): string {
  return `Physics (the model's steps, without drawing): ${t.per60HzFrame.toFixed(2)} ms of computing per 1/60 s simulated — real time at 60 frames per second needs under ${budgetMs} ms. In this browser each drawn frame advanced ${t.simulatedPerFrame.toFixed(2)} s of simulated time and took ${t.mean.toFixed(2)} ms of physics (largest ${t.max.toFixed(1)} ms, last ${t.frames} frames).`;
}

/** Frames the physics timing averages over (about two seconds at 60 frames per second). */
export const TIMING_FRAMES = 120;

/** A sliding window of frames' physics time and simulated time. */
export class PhysicsTimer {
  private readonly window = new Float64Array(TIMING_FRAMES);
  private readonly simulated = new Float64Array(TIMING_FRAMES);
  private frameCount = 0;
  private readonly timing: PhysicsTiming = { last: 0, mean: 0, max: 0, frames: 0, per60HzFrame: 0, simulatedPerFrame: 0 };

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
    t.simulatedPerFrame = simulated / n;
    return t;
  }

  /** Forgets every frame. */
  clear(): void {
    this.frameCount = 0;
    Object.assign(this.timing, { last: 0, mean: 0, max: 0, frames: 0, per60HzFrame: 0, simulatedPerFrame: 0 });
  }

  /** A copy of the timing so far. */
  get physics(): PhysicsTiming {
    return { ...this.timing };
  }
}
