/**
 * Line and hawser states of the offloading case at one instant, for the scene and the tension plots: each
 * mooring line solved quasi-statically for the FPSO's current pose (the library's `MooringLine`), each hawser
 * and fender as a linear spring between its attachment points on the two moving hulls. Preallocated: `update`
 * allocates nothing, so it can run every frame.
 */
import { MooringLine, rotationMatrixZyx, type MooringLineSpec } from 'vessel-hydro';
import { COUPLINGS, type CouplingSpring } from './design.js';

/** Minimum breaking load of the polyester line [N] (for the tension colours): ≈ 308 MN/m² · D², D = 0.2 m. */
export const LINE_BREAKING_LOAD = 308.2e6 * 0.2 ** 2;
/** Hawser breaking load [N] (tension colours). */
export const HAWSER_BREAKING_LOAD = 3.0e6;

/** A profile point in a line's vertical plane (horizontal distance from the anchor, height above it) [m]. */
interface ProfilePoint {
  x: number;
  z: number;
}

/** Mutable state of one mooring line (what `SceneSync` draws). */
export interface LineDrawState {
  anchor: Float64Array;
  fairlead: Float64Array;
  profile: ProfilePoint[];
  tensionRatio: number;
  broken: boolean;
}

/** Mutable state of one hawser or fender. */
export interface SpringDrawState {
  a: Float64Array;
  b: Float64Array;
  tensionRatio: number;
  broken: boolean;
}

/** Points per drawn catenary. */
export const LINE_POINTS = 48;

/**
 * Quasi-static states of the FPSO's mooring lines and of the hawsers/fenders, from body poses.
 * Body poses are earth-frame (x, y, z, roll, pitch, yaw), 6 per body, as `Scenario.poses`.
 */
export class OffloadingState {
  readonly lines: MooringLine[];
  readonly lineStates: LineDrawState[];
  /** Fairlead tension of each line [N] at the last update. */
  readonly lineTensions: Float64Array;
  readonly springs: readonly CouplingSpring[];
  readonly springStates: SpringDrawState[];
  /** Hawser tension or fender compression [N] at the last update (≥ 0; 0 = slack hawser / fender out of contact). */
  readonly springForces: Float64Array;
  /** Set when a pose could not be solved (fairlead out of reach); the states keep their previous values. */
  lastError = '';
  private readonly scratch = new Float64Array(3 * LINE_POINTS);
  private readonly rotationA = new Float64Array(9);
  private readonly rotationB = new Float64Array(9);
  private readonly restLengths: Float64Array;
  private readonly leversA: Float64Array[];
  private readonly leversB: Float64Array[];

  /**
   * @param lines mooring lines of the FPSO (fairleads in its body frame), or none
   * @param springs hawsers and fenders, or none (no Suezmax, or hawsers off)
   * @param origins earth-frame rest origins of FPSO and Suezmax [m]
   */
  constructor(lines: readonly MooringLineSpec[], springs: readonly CouplingSpring[] = COUPLINGS, origins: readonly (readonly number[])[] = [[0, 0, 0], [0, -56, 0]]) {
    this.lines = lines.map((spec, i) => new MooringLine(spec, { name: `line ${i + 1}` }));
    this.lineStates = this.lines.map((line) => ({
      anchor: Float64Array.from(line.anchor),
      fairlead: new Float64Array(3),
      profile: Array.from({ length: LINE_POINTS }, () => ({ x: 0, z: 0 })),
      tensionRatio: 0,
      broken: false,
    }));
    this.lineTensions = new Float64Array(lines.length);
    this.springs = springs;
    this.springStates = springs.map(() => ({ a: new Float64Array(3), b: new Float64Array(3), tensionRatio: 0, broken: false }));
    this.springForces = new Float64Array(springs.length);
    this.restLengths = Float64Array.from(springs, (s) => Math.hypot(s.pointSuezmax[0] - s.pointFpso[0], s.pointSuezmax[1] - s.pointFpso[1], s.pointSuezmax[2] - s.pointFpso[2]));
    const oA = origins[0] ?? [0, 0, 0];
    const oB = origins[1] ?? [0, -56, 0];
    this.leversA = springs.map((s) => Float64Array.from([s.pointFpso[0] - oA[0]!, s.pointFpso[1] - oA[1]!, s.pointFpso[2] - oA[2]!]));
    this.leversB = springs.map((s) => Float64Array.from([s.pointSuezmax[0] - oB[0]!, s.pointSuezmax[1] - oB[1]!, s.pointSuezmax[2] - oB[2]!]));
  }

  /**
   * Solves every line for the FPSO pose `poses[fpso*6 ..]` and every spring between the FPSO and the Suezmax
   * pose `poses[suezmax*6 ..]` (`suezmax` < 0: no springs). Allocates nothing.
   */
  update(poses: ArrayLike<number>, fpso = 0, suezmax = 1): void {
    const o = 6 * fpso;
    this.lastError = '';
    for (let i = 0; i < this.lines.length; i++) {
      const line = this.lines[i]!;
      try {
        line.update(poseView(poses, o, this.poseA));
      } catch (error) {
        this.lastError = error instanceof Error ? error.message : String(error);
        continue;
      }
      const state = this.lineStates[i]!;
      state.fairlead.set(line.fairleadPosition);
      line.pointsInto(LINE_POINTS, this.scratch);
      const ax = line.anchor[0]!;
      const ay = line.anchor[1]!;
      const az = line.anchor[2]!;
      const ux = line.direction[0]!;
      const uy = line.direction[1]!;
      for (let k = 0; k < LINE_POINTS; k++) {
        const p = state.profile[k]!;
        p.x = (this.scratch[3 * k]! - ax) * ux + (this.scratch[3 * k + 1]! - ay) * uy;
        p.z = this.scratch[3 * k + 2]! - az;
      }
      const tension = line.fairleadTension;
      this.lineTensions[i] = tension;
      state.tensionRatio = tension / LINE_BREAKING_LOAD;
    }
    if (suezmax < 0) return;
    const ra = rotationMatrixZyx(poses[o + 3] ?? 0, poses[o + 4] ?? 0, poses[o + 5] ?? 0, this.rotationA);
    const sb = 6 * suezmax;
    const rb = rotationMatrixZyx(poses[sb + 3] ?? 0, poses[sb + 4] ?? 0, poses[sb + 5] ?? 0, this.rotationB);
    for (let i = 0; i < this.springs.length; i++) {
      const s = this.springStates[i]!;
      placePoint(poses, o, ra, this.leversA[i]!, s.a);
      placePoint(poses, 6 * suezmax, rb, this.leversB[i]!, s.b);
      const length = Math.hypot(s.b[0]! - s.a[0]!, s.b[1]! - s.a[1]!, s.b[2]! - s.a[2]!);
      const spring = this.springs[i]!;
      const stretch = length - this.restLengths[i]!;
      // Hawsers pull (tension grows when stretched); fenders push (compression grows when the gap closes).
      const force = spring.kind === 'hawser' ? spring.preload + spring.stiffness * stretch : spring.preload - spring.stiffness * stretch;
      this.springForces[i] = Math.max(0, force);
      s.tensionRatio = this.springForces[i]! / HAWSER_BREAKING_LOAD;
    }
  }

  private readonly poseA = new Float64Array(6);
}

function poseView(poses: ArrayLike<number>, offset: number, out: Float64Array): Float64Array {
  for (let k = 0; k < 6; k++) out[k] = poses[offset + k] ?? 0;
  return out;
}

/** Earth position of a body point: r + R·lever. */
function placePoint(poses: ArrayLike<number>, offset: number, r: Float64Array, lever: Float64Array, out: Float64Array): void {
  for (let k = 0; k < 3; k++) out[k] = (poses[offset + k] ?? 0) + r[3 * k]! * lever[0]! + r[3 * k + 1]! * lever[1]! + r[3 * k + 2]! * lever[2]!;
}
