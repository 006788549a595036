/**
 * What a response statistic or time history is computed for: a DOF, the motion, velocity or acceleration of a point
 * of a body along a direction, the elongation of a line between two bodies (linear combinations of the DOFs), or a
 * quantity with its own transfer function; and their evaluation from a transfer function at one (ω, β).
 */
import type { Complex } from '../../math/complex.js';
import { VesselHydroError } from '../../errors.js';
import { dofLabel } from '../../hydro/dofs.js';
import type { TransferFunction } from './transferFunction.js';

/** Thrown for an invalid response query (bad channel, DOF count, duration); the message says what to fix. Code `response.invalid`. */
export class ResponseError extends VesselHydroError {
  /** Creates the error with its message (name `ResponseError`) and, where there is one, the offending option. */
  constructor(message: string, field?: string) {
    super('response.invalid', message, field === undefined ? {} : { field });
    this.name = 'ResponseError';
  }
}

/**
 * A response quantity that is a linear combination of the DOFs, optionally differentiated in time:
 * r = (iω)^derivative Σ_d weights[d] ξ_d. Covers a DOF, the motion / velocity / acceleration of a point in
 * any direction, and the elongation (times a stiffness: tension) of a line between two bodies.
 */
export interface LinearChannel {
  /** Label for tables and plots, e.g. `'roll'`, `'crane tip vertical acceleration'`. */
  name: string;
  /** One real weight per DOF (length = dofCount). */
  weights: ArrayLike<number>;
  /** 0 displacement (default), 1 velocity, 2 acceleration. */
  derivative?: 0 | 1 | 2;
}

/** A response quantity with its own complex transfer function (ω [rad/s], heading β relative to the body [rad]). */
export interface CustomChannel {
  /** Label for tables and plots. */
  name: string;
  /** Complex transfer function per metre of wave amplitude; time derivatives are the caller's business. */
  transfer: (omega: number, heading: number) => Complex;
}

/** What a response statistic is computed for. */
export type ResponseChannel = LinearChannel | CustomChannel;

/** Channel for one DOF (0-based; body n owns 6n … 6n + 5: surge, sway, heave, roll, pitch, yaw). */
export function dofChannel(dof: number, dofCount: number, name?: string): LinearChannel {
  if (!Number.isInteger(dof) || dof < 0 || dof >= dofCount) throw new ResponseError(`dofChannel: dof must be an integer in 0 … ${dofCount - 1}, got ${dof}.`);
  const weights = new Float64Array(dofCount);
  weights[dof] = 1;
  return { name: name ?? dofLabel(dof, dofCount), weights };
}

/** One channel per DOF, 0 … dofCount − 1 (`dofChannel` names: surge … yaw, `body n …` for several bodies). */
export function dofChannels(dofCount: number): LinearChannel[] {
  if (!Number.isInteger(dofCount) || dofCount < 1) throw new ResponseError(`dofChannels: dofCount must be a positive integer (6 per body), got ${dofCount}.`);
  return Array.from({ length: dofCount }, (_, d) => dofChannel(d, dofCount));
}

/** A point of a body: body index and position relative to that body's origin [m] in the transfer function's axes. */
export interface BodyPoint {
  /** Body index n (DOFs 6n … 6n + 5); default 0. */
  body?: number;
  /** [x, y, z] relative to the body origin [m]. */
  point: readonly [number, number, number];
}

function unitDirection(where: string, direction: 'x' | 'y' | 'z' | readonly [number, number, number]): [number, number, number] {
  if (direction === 'x') return [1, 0, 0];
  if (direction === 'y') return [0, 1, 0];
  if (direction === 'z') return [0, 0, 1];
  if (!Array.isArray(direction) || direction.length !== 3) throw new ResponseError(`${where}: direction must be 'x', 'y', 'z' or a 3-vector, got ${String(direction)}.`);
  const norm = Math.hypot(direction[0], direction[1], direction[2]);
  if (!(norm > 0) || !Number.isFinite(norm)) throw new ResponseError(`${where}: direction vector must be non-zero and finite, got [${direction.join(', ')}].`);
  return [direction[0] / norm, direction[1] / norm, direction[2] / norm];
}

/**
 * Adds e · (ξ_t + θ × r) of body `body` into `weights` times `scale`: the small-angle displacement of a
 * point r of a rigid body along the unit vector e (Fossen 2011, eq. 2.32 linearised).
 */
function addPointWeights(where: string, weights: Float64Array, at: BodyPoint, e: readonly [number, number, number], scale: number): void {
  const body = at.body ?? 0;
  const base = 6 * body;
  if (!Number.isInteger(body) || body < 0 || base + 6 > weights.length) {
    throw new ResponseError(`${where}: body ${body} has no DOFs ${base} … ${base + 5} in a ${weights.length}-DOF model.`);
  }
  const [x, y, z] = at.point;
  if (![x, y, z].every(Number.isFinite)) throw new ResponseError(`${where}: point must be three finite coordinates in m, got [${at.point.join(', ')}].`);
  // θ × r = (θy z − θz y, θz x − θx z, θx y − θy x)
  weights[base + 0] += scale * e[0];
  weights[base + 1] += scale * e[1];
  weights[base + 2] += scale * e[2];
  weights[base + 3] += scale * (-e[1] * z + e[2] * y);
  weights[base + 4] += scale * (e[0] * z - e[2] * x);
  weights[base + 5] += scale * (-e[0] * y + e[1] * x);
}

/** Options of `pointMotionChannel`. */
export interface PointMotionOptions extends BodyPoint {
  /** Total DOFs of the transfer function (6 × bodies). */
  dofCount: number;
  /** Direction of the motion: an axis or a vector (normalised); default `'z'` (vertical). */
  direction?: 'x' | 'y' | 'z' | readonly [number, number, number];
  /** 0 displacement [m] (default), 1 velocity [m/s], 2 acceleration [m/s²]. */
  derivative?: 0 | 1 | 2;
  /** Channel name; default `point (x, y, z) <direction> <motion|velocity|acceleration>`. */
  name?: string;
}

/**
 * Motion of a point of a body along a direction (crane tip, gangway end, fairlead): e · (ξ_t + θ × r).
 * Vertical motion is heave + y·roll − x·pitch.
 */
export function pointMotionChannel(options: PointMotionOptions): LinearChannel {
  const { dofCount, direction = 'z', derivative = 0 } = options;
  const e = unitDirection('pointMotionChannel', direction);
  const weights = new Float64Array(dofCount);
  addPointWeights('pointMotionChannel', weights, options, e, 1);
  const kind = derivative === 0 ? 'motion' : derivative === 1 ? 'velocity' : 'acceleration';
  return { name: options.name ?? `point (${options.point.join(', ')}) ${typeof direction === 'string' ? direction : 'axial'} ${kind}`, weights, derivative };
}

/** Options of `relativeMotionChannel`. */
export interface RelativeMotionOptions {
  /** Total DOFs of the transfer function (6 × bodies). */
  dofCount: number;
  /** End A (body and point relative to its origin). */
  a: BodyPoint;
  /** End B. */
  b: BodyPoint;
  /** Unit vector of the line from A to B at rest (normalised here). */
  direction: 'x' | 'y' | 'z' | readonly [number, number, number];
  /** Factor on the elongation: 1 gives elongation [m]; a hawser's axial stiffness [N/m] gives its dynamic tension [N]. */
  scale?: number;
  /** Channel name; default `relative motion`. */
  name?: string;
}

/**
 * Elongation of a line between two body points along its direction, e · (u_B − u_A), times `scale`:
 * with `scale` = axial stiffness it is the linearised dynamic tension of a hawser (to add to its pretension).
 */
export function relativeMotionChannel(options: RelativeMotionOptions): LinearChannel {
  const e = unitDirection('relativeMotionChannel', options.direction);
  const scale = options.scale ?? 1;
  if (!Number.isFinite(scale)) throw new ResponseError(`relativeMotionChannel: scale must be finite, got ${scale}.`);
  const weights = new Float64Array(options.dofCount);
  addPointWeights('relativeMotionChannel (end b)', weights, options.b, e, scale);
  addPointWeights('relativeMotionChannel (end a)', weights, options.a, e, -scale);
  return { name: options.name ?? 'relative motion', weights };
}

/** Evaluates channels from a transfer function with one scratch buffer of DOF values (no allocation per channel); shared by the spectral statistics and `IrregularResponse`, not public. */
export class ChannelEvaluator {
  readonly dofRe: Float64Array;
  readonly dofIm: Float64Array;
  private needsDofs: boolean;

  constructor(
    readonly transfer: TransferFunction | undefined,
    readonly channels: readonly ResponseChannel[],
    readonly dofCount: number,
    where: string,
  ) {
    this.dofRe = new Float64Array(dofCount);
    this.dofIm = new Float64Array(dofCount);
    this.needsDofs = false;
    channels.forEach((channel, c) => {
      if ('weights' in channel) {
        if (channel.weights.length !== dofCount) {
          throw new ResponseError(`${where}: channel ${c} ('${channel.name}') has ${channel.weights.length} weights for a ${dofCount}-DOF transfer function; build it with dofCount: ${dofCount}.`);
        }
        const d = channel.derivative ?? 0;
        if (d !== 0 && d !== 1 && d !== 2) throw new ResponseError(`${where}: channel ${c} ('${channel.name}') derivative must be 0, 1 or 2, got ${String(d)}.`);
        this.needsDofs = true;
      } else if (typeof channel.transfer !== 'function') {
        throw new ResponseError(`${where}: channel ${c} ('${(channel as { name?: string }).name}') needs weights or a transfer function.`);
      }
    });
    if (this.needsDofs && !transfer) throw new ResponseError(`${where}: weighted channels need a transfer function (omega, heading, dof) => Complex.`);
  }

  /** Fills the DOF buffer at (ω, β) if any channel needs it. */
  load(omega: number, heading: number): void {
    if (!this.needsDofs) return;
    for (let d = 0; d < this.dofCount; d++) {
      const h = this.transfer!(omega, heading, d);
      this.dofRe[d] = h.re;
      this.dofIm[d] = h.im;
    }
  }

  /**
   * Complex value of channel c at (ω, β) after `load(ω, β)`; writes into out[0], out[1] and returns `out`. Time
   * derivatives use `omegaTime`, the frequency the response oscillates at (the encounter frequency under way; ω at rest).
   */
  valueInto(c: number, omega: number, heading: number, omegaTime: number, out: Float64Array): Float64Array {
    const channel = this.channels[c]!;
    if ('weights' in channel) {
      let re = 0;
      let im = 0;
      const w = channel.weights;
      for (let d = 0; d < this.dofCount; d++) {
        const wd = w[d]!;
        if (wd !== 0) {
          re += wd * this.dofRe[d]!;
          im += wd * this.dofIm[d]!;
        }
      }
      const n = channel.derivative ?? 0;
      if (n === 1) {
        // iω·(re + i im)
        const r = -omegaTime * im;
        im = omegaTime * re;
        re = r;
      } else if (n === 2) {
        re *= -omegaTime * omegaTime;
        im *= -omegaTime * omegaTime;
      }
      out[0] = re;
      out[1] = im;
    } else {
      const h = channel.transfer(omega, heading);
      out[0] = h.re;
      out[1] = h.im;
    }
    return out;
  }
}
