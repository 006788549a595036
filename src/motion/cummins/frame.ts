/**
 * Where a Cummins model's DOFs live: the database frame placed in the earth frame (origin x, y, z and heading) and
 * each body's origin in it (`HydroDatabase.bodies`). Converts DOF motions (database axes, about each body origin) to
 * earth-frame poses and back, and earth-axis loads to database axes. Allocates nothing per call.
 */
import type { HydroBody } from '../../hydro/database.js';
import type { BodyPlacement } from '../model.js';
import { fail } from './options.js';

/** The placement of a database frame and its bodies in the earth frame. */
export class DatabaseFrame {
  /** Earth-frame position of the database origin [m]. */
  readonly originX: number;
  readonly originY: number;
  readonly originZ: number;
  /** Heading of the database x axis in the earth frame [rad]. */
  readonly heading: number;
  private readonly cosHeading: number;
  private readonly sinHeading: number;
  /** Each body's origin in the database frame [m], x, y, z per body. */
  private readonly bodyOffsets: Float64Array;
  private readonly bodyCount: number;

  /** The frame of `placement` (default the earth origin) with the bodies' origins of the database. */
  constructor(placement: BodyPlacement | undefined, bodies: readonly HydroBody[]) {
    this.originX = placement?.x ?? 0;
    this.originY = placement?.y ?? 0;
    this.originZ = placement?.z ?? 0;
    this.heading = placement?.heading ?? 0;
    for (const [key, value] of Object.entries({ x: this.originX, y: this.originY, z: this.originZ, heading: this.heading })) if (!Number.isFinite(value)) fail(`placement.${key}`, `placement.${key} must be finite, got ${value}.`);
    this.cosHeading = Math.cos(this.heading);
    this.sinHeading = Math.sin(this.heading);
    this.bodyOffsets = Float64Array.from(bodies.flatMap((body) => body.origin));
    this.bodyCount = bodies.length;
  }

  /** DOF motions `x` and rates `v` (database axes) → earth-frame poses and rates of the body origins. */
  toEarth(x: Float64Array, v: Float64Array, pose: Float64Array, velocity: Float64Array): void {
    const c = this.cosHeading;
    const s = this.sinHeading;
    for (let b = 0; b < this.bodyCount; b++) {
      const o = 6 * b;
      const px = this.bodyOffsets[3 * b]! + x[o]!;
      const py = this.bodyOffsets[3 * b + 1]! + x[o + 1]!;
      pose[o] = this.originX + c * px - s * py;
      pose[o + 1] = this.originY + s * px + c * py;
      pose[o + 2] = this.originZ + this.bodyOffsets[3 * b + 2]! + x[o + 2]!;
      pose[o + 3] = x[o + 3]!;
      pose[o + 4] = x[o + 4]!;
      pose[o + 5] = this.heading + x[o + 5]!;
      velocity[o] = c * v[o]! - s * v[o + 1]!;
      velocity[o + 1] = s * v[o]! + c * v[o + 1]!;
      for (let k = 2; k < 6; k++) velocity[o + k] = v[o + k]!;
    }
  }

  /** Earth-frame poses and rates (velocity null: at rest) → DOF motions `x` and rates `v` (database axes). */
  fromEarth(pose: ArrayLike<number>, velocity: ArrayLike<number> | null, x: Float64Array, v: Float64Array): void {
    const c = this.cosHeading;
    const s = this.sinHeading;
    for (let b = 0; b < this.bodyCount; b++) {
      const o = 6 * b;
      const ex = pose[o]! - this.originX;
      const ey = pose[o + 1]! - this.originY;
      x[o] = c * ex + s * ey - this.bodyOffsets[3 * b]!;
      x[o + 1] = -s * ex + c * ey - this.bodyOffsets[3 * b + 1]!;
      x[o + 2] = pose[o + 2]! - this.originZ - this.bodyOffsets[3 * b + 2]!;
      x[o + 3] = pose[o + 3]!;
      x[o + 4] = pose[o + 4]!;
      x[o + 5] = pose[o + 5]! - this.heading;
      const vx = velocity ? velocity[o]! : 0;
      const vy = velocity ? velocity[o + 1]! : 0;
      v[o] = c * vx + s * vy;
      v[o + 1] = -s * vx + c * vy;
      for (let k = 2; k < 6; k++) v[o + k] = velocity ? velocity[o + k]! : 0;
    }
  }

  /** Adds earth-axis loads `loads` (forces, moments about the body origins) to `out` in database axes. */
  addLoadsInto(loads: Float64Array, out: Float64Array): void {
    const c = this.cosHeading;
    const s = this.sinHeading;
    for (let b = 0; b < this.bodyCount; b++) {
      const o = 6 * b;
      out[o] = out[o]! + c * loads[o]! + s * loads[o + 1]!;
      out[o + 1] = out[o + 1]! - s * loads[o]! + c * loads[o + 1]!;
      out[o + 2] = out[o + 2]! + loads[o + 2]!;
      out[o + 3] = out[o + 3]! + c * loads[o + 3]! + s * loads[o + 4]!;
      out[o + 4] = out[o + 4]! - s * loads[o + 3]! + c * loads[o + 4]!;
      out[o + 5] = out[o + 5]! + loads[o + 5]!;
    }
  }
}
