/**
 * A mooring system: several catenary lines on one body. Total force and moment for a pose with reusable
 * buffers (callable from an ODE right-hand side without allocating) and the linearised 6×6 restoring matrix
 * that the frequency-domain solver takes as Cᴱ (CONVENTIONS.md, seed paper Eq. 5).
 */
import type { WarningHandler } from '../warnings.js';
import { MooringError } from './errors.js';
import { MooringLine, type MooringLineSpec } from './line.js';
import { zeroMatrix } from '../math/matrix.js';

/** Options of a {@link MooringSystem}. */
export interface MooringSystemOptions {
  /** Breaking load of every line [N], or one per line. */
  breakingLoad?: number | readonly number[];
  /** Receives `mooring.line-broken` warnings. */
  onWarning?: WarningHandler;
  /** Names of the lines for messages (default `line 0`, `line 1`, …). */
  names?: readonly string[];
}

/**
 * Several mooring lines on one body. `loads(pose, out?)` fills `out` with the total force (earth axes) and moment about
 * the body origin; `addLoads` adds them into `out` and is an earth-frame `LoadFunction` of the time-domain models.
 */
export class MooringSystem {
  /** The lines, in the order given. */
  readonly lines: readonly MooringLine[];

  /** Uses the given `MooringLine`s as they are and builds the specs into lines named `line <index>` (or `options.names`). */
  constructor(lines: readonly (MooringLineSpec | MooringLine)[], options: MooringSystemOptions = {}) {
    this.lines = lines.map((line, i) => {
      if (line instanceof MooringLine) return line;
      const breakingLoad = Array.isArray(options.breakingLoad)
        ? (options.breakingLoad as readonly number[])[i]
        : (options.breakingLoad as number | undefined);
      return new MooringLine(line, {
        name: options.names?.[i] ?? `line ${i}`,
        ...(breakingLoad !== undefined ? { breakingLoad } : {}),
        ...(options.onWarning ? { onWarning: options.onWarning } : {}),
      });
    });
  }

  /**
   * Total load of the lines on the body for `pose` (x, y, z, roll, pitch, yaw): [Fx, Fy, Fz, Mx, My, Mz] in
   * N and N·m, earth axes, moments about the body origin. Writes into `out` (default: a new array) and returns it.
   */
  loads(pose: ArrayLike<number>, out: Float64Array | number[] = new Float64Array(6)): Float64Array | number[] {
    for (let i = 0; i < 6; i++) out[i] = 0;
    for (const line of this.lines) line.addLoads(pose, out);
    return out;
  }

  /**
   * Adds the mooring load for `pose` into `out` (length ≥ 6; earth axes, moments about the body origin): an earth-frame
   * `LoadFunction` (wrap it with `earthFrameForces` for `FossenModel`). Quasi-static, so `t` and `velocity` are not used.
   */
  readonly addLoads = (_t: number, pose: ArrayLike<number>, _velocity: ArrayLike<number>, out: Float64Array | number[]): void => {
    for (const line of this.lines) line.addLoads(pose, out);
  };

  /** Linearised 6×6 restoring matrix about `pose` (force = −K·q), summed over the lines. */
  stiffness(pose?: ArrayLike<number>): number[][] {
    const k = zeroMatrix(6);
    for (const line of this.lines) line.stiffness(pose, 0, k);
    return k;
  }

  /** Lines that have broken. */
  get brokenLines(): MooringLine[] {
    return this.lines.filter((line) => line.broken);
  }
}

/**
 * 6×6 linearised restoring matrix K (force = −K·q) of mooring lines on their body about `pose` (API.md; default
 * the reference pose, all zeros). Analytic: each line's 2×2 catenary stiffness, the H/x turning term of its
 * vertical plane, the lever arm to the body origin and the geometric term of the rotating lever arm.
 */
export function mooringStiffness(lines: readonly MooringLineSpec[], pose?: readonly number[]): number[][] {
  if (pose !== undefined && pose.length !== 6) {
    throw new MooringError('mooring.invalid-input', `mooringStiffness pose must have 6 components (x, y, z, roll, pitch, yaw), got ${pose.length}.`, { field: 'pose' });
  }
  return new MooringSystem(lines).stiffness(pose);
}
