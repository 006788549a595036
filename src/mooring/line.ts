/**
 * A mooring line in 3-D: an earth-fixed anchor on the seabed and a fairlead on a body, solved as a
 * quasi-static elastic catenary in the vertical plane through both ends (seed paper Sect. 3.3.2 / 3.4.3).
 */
import type { WarningHandler } from '../warnings.js';
import { CatenarySolution } from './catenary/solution.js';
import type { CatenaryInput } from './catenary/input.js';
import { MooringError } from './errors.js';
import { formatNumber as fmt } from './format.js';
import { addPointStiffness, leverJacobian, rotatePoint, rotationZyx } from './pose.js';
import { zeroMatrix } from '../math/matrix.js';

/**
 * A catenary mooring line (API.md). `anchor` is in the earth frame (z = 0 at the calm free surface, the anchor on
 * the seabed, so `anchor[2] = −depth`); `fairlead` in the body frame (origin on the calm waterplane). Lengths in
 * m, `ea` in N (`Infinity`: inextensible), `weight` in water in N/m, `seabedFriction` a Coulomb coefficient.
 */
export interface MooringLineSpec {
  /** Anchor position in the earth frame [m] (on the seabed: z = −depth). */
  anchor: readonly [number, number, number] | readonly number[];
  /** Fairlead position in the body frame [m] (x to the bow, y to port, z up from the calm waterplane). */
  fairlead: readonly [number, number, number] | readonly number[];
  /** Unstretched line length [m]. */
  length: number;
  /** Axial stiffness EA [N]; `Infinity` for an inextensible line. */
  ea: number;
  /** Weight in water per unit length w [N/m]. */
  weight: number;
  /** Coulomb friction coefficient on the part resting on the seabed [-]; default 0. */
  seabedFriction?: number;
}

/** Options of a {@link MooringLine} beyond its {@link MooringLineSpec}. */
export interface MooringLineOptions {
  /** Name used in error and warning messages. Default `line <index>` or `line`. */
  name?: string;
  /** Minimum breaking load [N]; when the larger end tension exceeds it the line breaks and carries no load. */
  breakingLoad?: number;
  /** Receives `mooring.line-broken` when the line breaks. */
  onWarning?: WarningHandler;
}

/**
 * One mooring line attached to a body. `update(pose)` solves the line for a 6-DOF body pose (warm-started from
 * the previous solve, no allocation); then `force`, `moment`, tensions and `lengthOnSeabed` describe it.
 */
export class MooringLine {
  /** Name used in messages. */
  readonly name: string;
  /** Anchor position, earth frame [m]. */
  readonly anchor: Float64Array;
  /** Fairlead position, body frame [m]. */
  readonly fairlead: Float64Array;
  /** Minimum breaking load [N] (Infinity when not given). */
  readonly breakingLoad: number;
  /** True once the tension has exceeded `breakingLoad`; a broken line carries no load until `repair()`. */
  broken = false;
  /** Catenary solution of the last `update` (in the line's vertical plane). */
  readonly catenary = new CatenarySolution();
  /** Fairlead position in the earth frame at the last `update` [m]. */
  readonly fairleadPosition = new Float64Array(3);
  /** Force of the line on the body at the fairlead, earth axes [N]. */
  readonly force = new Float64Array(3);
  /** Moment of that force about the body origin, earth axes [N·m]. */
  readonly moment = new Float64Array(3);
  /** Unit horizontal vector from the anchor towards the fairlead at the last `update`. */
  readonly direction = new Float64Array(3);

  private readonly input: CatenaryInput;
  private readonly onWarning: WarningHandler | undefined;
  private readonly rotation = new Float64Array(9);
  private readonly lever = new Float64Array(3);
  private solved = false;

  /** A line from its spec (copied); throws MooringError for an anchor or fairlead that is not 3 finite numbers or a breaking load ≤ 0. */
  constructor(spec: Readonly<MooringLineSpec>, options: MooringLineOptions = {}) {
    this.name = options.name ?? 'line';
    this.anchor = point3(spec.anchor, `${this.name}.anchor`);
    this.fairlead = point3(spec.fairlead, `${this.name}.fairlead`);
    this.breakingLoad = options.breakingLoad ?? Infinity;
    if (!(this.breakingLoad > 0)) {
      throw new MooringError('mooring.invalid-input', `${this.name}: breakingLoad must be > 0 N, got ${fmt(this.breakingLoad)}.`, { field: `${this.name}.breakingLoad` });
    }
    this.onWarning = options.onWarning;
    this.input = {
      horizontalSpan: 0,
      verticalSpan: 0,
      length: spec.length,
      ea: spec.ea,
      weight: spec.weight,
      seabedFriction: spec.seabedFriction ?? 0,
    };
  }

  /** Unstretched length [m]. */
  get length(): number {
    return this.input.length;
  }

  /** Tension at the fairlead [N] (0 when broken). */
  get fairleadTension(): number {
    return this.broken ? 0 : this.catenary.fairleadTension;
  }

  /** Tension at the anchor [N] (0 when broken). */
  get anchorTension(): number {
    return this.broken ? 0 : this.catenary.anchorTension;
  }

  /** Unstretched length resting on the seabed [m]. */
  get lengthOnSeabed(): number {
    return this.catenary.lengthOnSeabed;
  }

  /** Breaking load over the larger end tension (Infinity for a slack or unrated line). */
  get safetyFactor(): number {
    const tension = Math.max(this.catenary.fairleadTension, this.catenary.anchorTension);
    return tension > 0 ? this.breakingLoad / tension : Infinity;
  }

  /** Makes a broken line carry load again (e.g. to restart a scenario). */
  repair(): void {
    this.broken = false;
  }

  /**
   * Solves the line for a body pose (x, y, z, roll, pitch, yaw; exact zyx angles, see `pose.ts`) and updates
   * `force`, `moment`, tensions and the breaking state. Allocates nothing. Returns `this`.
   * @throws MooringError when the pose puts the fairlead below the seabed or out of reach of the line.
   */
  update(pose: ArrayLike<number>): this {
    return this.solveAt(pose, rotationZyx(pose, this.rotation));
  }

  /**
   * {@link update} (with `out`: {@link addLoads} at offset `offset`) taking the body's rotation matrix from
   * `rotations[9·body …]` (row-major, `rotationZyx` of `pose`) instead of computing it: the same numbers, for a caller
   * that evaluates many lines at one pose (`CouplingLoads`).
   * @internal
   */
  evaluateRotated(pose: ArrayLike<number>, rotations: Float64Array, body: number, out: Float64Array | number[] | null, offset: number): void {
    const rotation = this.rotation;
    for (let i = 0; i < 9; i++) rotation[i] = rotations[9 * body + i]!;
    this.solveAt(pose, rotation);
    if (out !== null) this.addTo(out, offset);
  }

  private solveAt(pose: ArrayLike<number>, rotation: Float64Array): this {
    const a = this.anchor;
    const lever = rotatePoint(rotation, this.fairlead, this.lever);
    const p = this.fairleadPosition;
    p[0] = (pose[0] ?? 0) + lever[0]!;
    p[1] = (pose[1] ?? 0) + lever[1]!;
    p[2] = (pose[2] ?? 0) + lever[2]!;
    const dx = p[0] - a[0]!;
    const dy = p[1] - a[1]!;
    const horizontal = Math.sqrt(dx * dx + dy * dy);
    const d = this.direction;
    if (horizontal > 0) {
      d[0] = dx / horizontal;
      d[1] = dy / horizontal;
    } else {
      d[0] = 1;
      d[1] = 0;
    }
    d[2] = 0;
    this.input.horizontalSpan = horizontal;
    this.input.verticalSpan = p[2] - a[2]!;
    try {
      this.catenary.solve(this.input, this.solved);
    } catch (error) {
      if (error instanceof MooringError) throw new MooringError(error.code, `${this.name}: ${error.message}`, { field: error.field, cause: error });
      throw error;
    }
    this.solved = true;
    const sol = this.catenary;
    if (!this.broken && Math.max(sol.fairleadTension, sol.anchorTension) > this.breakingLoad) {
      this.broken = true;
      this.onWarning?.({
        code: 'mooring.line-broken',
        message:
          `${this.name} broke: tension ${fmt(Math.max(sol.fairleadTension, sol.anchorTension))} N exceeds its breaking load ` +
          `${fmt(this.breakingLoad)} N; it carries no load from now on (call repair() to restore it).`,
      });
    }
    const f = this.force;
    if (this.broken) {
      f[0] = f[1] = f[2] = 0;
    } else {
      f[0] = -sol.fairleadHorizontal * d[0];
      f[1] = -sol.fairleadHorizontal * d[1];
      f[2] = -sol.fairleadVertical;
    }
    const m = this.moment;
    m[0] = lever[1]! * f[2] - lever[2]! * f[1];
    m[1] = lever[2]! * f[0] - lever[0]! * f[2];
    m[2] = lever[0]! * f[1] - lever[1]! * f[0];
    return this;
  }

  /** Solves for `pose` and adds the force and moment on the body into `out[offset .. offset + 5]`. */
  addLoads(pose: ArrayLike<number>, out: Float64Array | number[], offset = 0): void {
    this.update(pose);
    this.addTo(out, offset);
  }

  private addTo(out: Float64Array | number[], offset: number): void {
    for (let i = 0; i < 3; i++) {
      out[offset + i] = out[offset + i]! + this.force[i]!;
      out[offset + 3 + i] = out[offset + 3 + i]! + this.moment[i]!;
    }
  }

  /**
   * Linearised 6×6 restoring matrix of this line about `pose` (force = −K·q): the catenary's 2×2 fairlead
   * stiffness turned into a 3×3 point stiffness (plus the H/x term of the line plane turning), carried to the
   * body origin through the lever arm, plus the geometric term of the rotating lever arm, added into the block of body
   * `body` of `out` (6N×6N; default a new 6×6 for body 0) and returned. Nothing is added when broken.
   */
  stiffness(pose: ArrayLike<number> = ZERO_POSE, body = 0, out: number[][] = zeroMatrix(6)): number[][] {
    this.update(pose);
    if (this.broken) return out;
    const t = new Float64Array(9);
    this.pointStiffness(t);
    const jacobian = leverJacobian(pose, this.fairlead, new Float64Array(9));
    addPointStiffness(body, body, t, this.lever, jacobian, this.force, out);
    return out;
  }

  /** 3×3 translational stiffness −∂F/∂p of the fairlead point (row-major, earth axes) at the last `update`. */
  pointStiffness(out: Float64Array): Float64Array {
    const sol = this.catenary;
    const [[kHx, kHz], [kVx, kVz]] = sol.stiffness;
    const ux = this.direction[0]!;
    const uy = this.direction[1]!;
    // H/x: stiffness of the line plane turning about the anchor; its limit at x → 0 is ∂H/∂x.
    const span = sol.horizontalSpan;
    const turn = span > 0 && sol.profileType !== 'vertical' ? sol.fairleadHorizontal / span : kHx;
    out[0] = kHx * ux * ux + turn * (1 - ux * ux);
    out[1] = (kHx - turn) * ux * uy;
    out[2] = kHz * ux;
    out[3] = out[1];
    out[4] = kHx * uy * uy + turn * (1 - uy * uy);
    out[5] = kHz * uy;
    out[6] = kVx * ux;
    out[7] = kVx * uy;
    out[8] = kVz;
    return out;
  }

  /**
   * Line shape in the earth frame for drawing: `n` points from the anchor to the fairlead at the last `update`,
   * interleaved `[x0, y0, z0, x1, …]` into `out` (length ≥ 3n). Returns `out`.
   */
  pointsInto(n: number, out: Float64Array | number[]): Float64Array | number[] {
    if (out.length < 3 * n) {
      throw new MooringError('mooring.buffer-too-small', `${this.name}: pointsInto needs ${3 * n} numbers for ${n} points, got ${out.length}.`, { field: 'out' });
    }
    const sol = this.catenary;
    const a = this.anchor;
    const d = this.direction;
    for (let i = 0; i < n; i++) {
      const s = n === 1 ? sol.length : (sol.length * i) / (n - 1);
      const x = sol.xAt(s);
      out[3 * i] = a[0]! + d[0]! * x;
      out[3 * i + 1] = a[1]! + d[1]! * x;
      out[3 * i + 2] = a[2]! + sol.zAt(s);
    }
    return out;
  }
}

const ZERO_POSE: readonly number[] = [0, 0, 0, 0, 0, 0];

function point3(value: ArrayLike<number> | undefined, field: string): Float64Array {
  if (!value || value.length !== 3 || !Array.from(value).every((v) => Number.isFinite(v))) {
    throw new MooringError('mooring.invalid-input', `${field} must be three finite coordinates [x, y, z] in m, got ${JSON.stringify(value)}.`, { field });
  }
  return Float64Array.from(value);
}
