/**
 * The nonlinear couplings of a multibody time-domain run in one place: hawsers and fenders between any two bodies
 * (or a body and the earth) and each body's quasi-static catenary mooring, evaluated at the current 6N poses
 * inside the equations of motion. {@link CouplingLoads.addLoads} has the shape of a time-domain `loads` callback
 * (`CumminsModel`), adds earth-axis forces and moments about each body origin, and allocates nothing; the current
 * tensions, fender loads and broken-line flags stay readable for recording ({@link CouplingLoads.channels},
 * {@link CouplingLoads.sample}).
 */
import type { Channel } from '../channel.js';
import { MooringError } from './errors.js';
import { formatNumber as fmt } from './format.js';
import { Fender, Hawser } from './hawser.js';
import type { MooringLine } from './line.js';
import type { MooringSystem } from './system.js';
import { zeroMatrix } from '../math/matrix.js';
import { rotationZyx } from './pose.js';

/** A body's mooring in a {@link CouplingLoads}: which body it holds and its lines. */
export interface BodyMooring {
  /** Body index 0 … N − 1. */
  body: number;
  /** The body's catenary lines (fairleads in that body's frame, anchors in the earth frame). */
  system: MooringSystem;
}

/** Options of {@link couplingLoads} / {@link CouplingLoads}. */
export interface CouplingLoadsOptions {
  /** Number of bodies N (poses and loads are 6N long). */
  bodyCount: number;
  /** Hawsers and fenders between bodies or a body and the earth (body −1). Default none. */
  links?: readonly (Hawser | Fender)[];
  /** Catenary moorings: one {@link BodyMooring} per moored body, or a single system on body 0. Default none. */
  mooring?: readonly BodyMooring[] | MooringSystem;
  /**
   * Names of the links in the channel names, in the order of `links` (e.g. `fwd breast` → `hawser fwd breast
   * tension`); default each link's index among the hawsers or among the fenders.
   */
  linkNames?: readonly string[];
  /**
   * Which mooring-line channels {@link CouplingLoads.channels} has: `each` (default) — every line's tension and
   * broken flag — or `largest`, one channel `largest line tension` [N] (the largest fairlead tension of all lines).
   */
  lineChannels?: 'each' | 'largest';
}

/**
 * Hawser, fender and mooring loads at the current poses (see the module comment). Sign conventions of the
 * recorded values: hawser tension ≥ 0 (0 when slack), fender load ≤ 0 (the link tension: minus the compression
 * force; 0 out of contact), line tension ≥ 0 at the fairlead (0 once broken), broken flag 1 or 0.
 */
export class CouplingLoads {
  /** Number of bodies N. */
  readonly bodyCount: number;
  /** The hawsers, in the order given in `links`. */
  readonly hawsers: readonly Hawser[];
  /** The fenders, in the order given in `links`. */
  readonly fenders: readonly Fender[];
  /** The moorings, per body. */
  readonly moorings: readonly BodyMooring[];
  /** Every mooring line, body after body in the order of `moorings`. */
  readonly lines: readonly MooringLine[];
  /** Hawser tensions of the last evaluation [N] (≥ 0). */
  readonly hawserTensions: Float64Array;
  /** Fender loads of the last evaluation [N] (≤ 0: minus the compression force). */
  readonly fenderLoads: Float64Array;
  /** Gap between each fender's two points at the last evaluation, distance − contact length [m] (≤ 0 in contact). */
  readonly fenderGaps: Float64Array;
  /** Fairlead tensions of the mooring lines at the last evaluation [N] (0 once broken). */
  readonly lineTensions: Float64Array;
  /** 1 for each mooring line that has broken, else 0. */
  readonly lineBroken: Uint8Array;
  private readonly lineBody: Int32Array;
  private readonly hawserNames: readonly string[];
  private readonly fenderNames: readonly string[];
  private readonly lineChannels: 'each' | 'largest';
  private readonly bodyPose = new Float64Array(6);
  /** Each body's rotation matrix at the poses being evaluated (9 per body), computed once for all its links and lines. */
  private readonly rotations: Float64Array;
  private readonly rotation = new Float64Array(9);

  /** Collects the couplings; throws MooringError `mooring.invalid-input` for a link or mooring on a body ≥ `bodyCount` or link names that are not one per link. */
  constructor(options: Readonly<CouplingLoadsOptions>) {
    const { bodyCount } = options;
    if (!Number.isInteger(bodyCount) || bodyCount < 1) {
      throw new MooringError('mooring.invalid-input', `couplingLoads bodyCount must be a whole number ≥ 1, got ${fmt(bodyCount)}.`, { field: 'bodyCount' });
    }
    this.bodyCount = bodyCount;
    const links = options.links ?? [];
    links.forEach((link, i) => {
      for (const body of [link.bodyA, link.bodyB]) {
        if (body >= bodyCount) {
          throw new MooringError('mooring.invalid-input', `couplingLoads links[${i}] is attached to body ${body}, but there are only ${bodyCount} bodies (0 … ${bodyCount - 1}, −1 for the earth).`, { field: `links[${i}]` });
        }
      }
    });
    this.hawsers = links.filter((link): link is Hawser => link instanceof Hawser);
    this.fenders = links.filter((link): link is Fender => link instanceof Fender);
    const names = options.linkNames;
    if (names && names.length !== links.length) {
      throw new MooringError('mooring.invalid-input', `couplingLoads linkNames has ${names.length} names for ${links.length} links; give one name per link.`, { field: 'linkNames' });
    }
    const nameOf = (link: Hawser | Fender, kind: readonly (Hawser | Fender)[]): string => (names ? names[links.indexOf(link)]! : String(kind.indexOf(link)));
    this.hawserNames = this.hawsers.map((h) => nameOf(h, this.hawsers));
    this.fenderNames = this.fenders.map((f) => nameOf(f, this.fenders));
    this.lineChannels = options.lineChannels ?? 'each';
    const mooring = options.mooring ?? [];
    this.moorings = Array.isArray(mooring) ? [...(mooring as readonly BodyMooring[])] : [{ body: 0, system: mooring as MooringSystem }];
    this.moorings.forEach((m, i) => {
      if (!Number.isInteger(m.body) || m.body < 0 || m.body >= bodyCount) {
        throw new MooringError('mooring.invalid-input', `couplingLoads mooring[${i}].body must be a body index 0 … ${bodyCount - 1}, got ${fmt(m.body)}.`, { field: `mooring[${i}].body` });
      }
    });
    const lines: MooringLine[] = [];
    const lineBody: number[] = [];
    for (const m of this.moorings) {
      for (const line of m.system.lines) {
        lines.push(line);
        lineBody.push(m.body);
      }
    }
    this.lines = lines;
    this.lineBody = Int32Array.from(lineBody);
    this.hawserTensions = new Float64Array(this.hawsers.length);
    this.fenderLoads = new Float64Array(this.fenders.length);
    this.fenderGaps = new Float64Array(this.fenders.length);
    this.lineTensions = new Float64Array(lines.length);
    this.lineBroken = new Uint8Array(lines.length);
    this.rotations = new Float64Array(9 * bodyCount);
  }

  /**
   * Adds the coupling loads for the 6N earth-frame poses `pose` into `out` (6N): earth-axis forces [N] and moments
   * about each body origin [N·m]. The `loads(t, pose, velocity, out)` callback of a time-domain model (quasi-static:
   * `t` and `velocity` are not used). A line whose tension exceeds its breaking load breaks at that evaluation and
   * carries nothing afterwards. Allocates nothing.
   */
  readonly addLoads = (_t: number, pose: ArrayLike<number>, _velocity: ArrayLike<number>, out: Float64Array | number[]): void => {
    this.evaluate(pose, out);
  };

  /** Evaluates every coupling at `pose` (6N) and refreshes the recorded values, without adding loads anywhere. */
  update(pose: ArrayLike<number>): this {
    this.evaluate(pose, null);
    return this;
  }

  private evaluate(pose: ArrayLike<number>, out: Float64Array | number[] | null): void {
    const n = 6 * this.bodyCount;
    if (pose.length < n || (out !== null && out.length < n)) {
      throw new MooringError('mooring.buffer-too-small', `couplingLoads needs poses and loads of ${n} numbers (6 per body), got ${pose.length} and ${out === null ? '-' : out.length}.`, { field: pose.length < n ? 'pose' : 'out' });
    }
    const rotations = this.rotations;
    const rotation = this.rotation;
    const bodyPose = this.bodyPose;
    for (let b = 0; b < this.bodyCount; b++) {
      for (let k = 0; k < 6; k++) bodyPose[k] = pose[6 * b + k]!;
      rotationZyx(bodyPose, rotation);
      for (let k = 0; k < 9; k++) rotations[9 * b + k] = rotation[k]!;
    }
    for (let i = 0; i < this.hawsers.length; i++) {
      const hawser = this.hawsers[i]!;
      hawser.evaluateRotated(pose, rotations, out);
      this.hawserTensions[i] = hawser.tension;
    }
    for (let i = 0; i < this.fenders.length; i++) {
      const fender = this.fenders[i]!;
      fender.evaluateRotated(pose, rotations, out);
      this.fenderLoads[i] = fender.tension;
      this.fenderGaps[i] = fender.distance - fender.freeLength;
    }
    for (let i = 0; i < this.lines.length; i++) {
      const line = this.lines[i]!;
      const body = this.lineBody[i]!;
      for (let k = 0; k < 6; k++) bodyPose[k] = pose[6 * body + k]!;
      line.evaluateRotated(bodyPose, rotations, body, out, 6 * body);
      this.lineTensions[i] = line.fairleadTension;
      this.lineBroken[i] = line.broken ? 1 : 0;
    }
  }

  /** Makes every broken line carry load again (to restart a run). */
  repair(): void {
    for (const line of this.lines) line.repair();
    this.lineBroken.fill(0);
  }

  /**
   * The recorded quantities in the order {@link sample} writes them, with the signs of the class comment:
   * `hawser <name> tension` [N], `fender <name> load` [N] (≤ 0), `fender <name> gap` [m] (≤ 0 in contact), then
   * `<line name> tension` [N] and `<line name> broken` [-] of every line (or one `largest line tension` [N], see
   * `lineChannels`), each name prefixed by `prefix` (default none). Link names are `linkNames` or indices.
   */
  channels(prefix = ''): Channel[] {
    const out: Channel[] = [];
    for (const name of this.hawserNames) out.push({ name: `${prefix}hawser ${name} tension`, unit: 'N' });
    for (const name of this.fenderNames) out.push({ name: `${prefix}fender ${name} load`, unit: 'N' });
    for (const name of this.fenderNames) out.push({ name: `${prefix}fender ${name} gap`, unit: 'm' });
    if (this.lineChannels === 'largest') {
      if (this.lines.length > 0) out.push({ name: `${prefix}largest line tension`, unit: 'N' });
    } else {
      this.lines.forEach((line) => out.push({ name: `${prefix}${line.name} tension`, unit: 'N' }));
      this.lines.forEach((line) => out.push({ name: `${prefix}${line.name} broken`, unit: '-' }));
    }
    return out;
  }

  /** Number of {@link channels} (the values {@link sample} writes). */
  get channelCount(): number {
    const lines = this.lineChannels === 'largest' ? Math.min(1, this.lines.length) : 2 * this.lines.length;
    return this.hawsers.length + 2 * this.fenders.length + lines;
  }

  /**
   * Writes the values of {@link channels} from the last evaluation into `out` from `offset` (default 0; `out`
   * defaults to a new array of {@link channelCount}) and returns `out`. Allocates nothing when `out` is given.
   */
  sample(out: Float64Array | number[] = new Float64Array(this.channelCount), offset = 0): Float64Array | number[] {
    let k = offset;
    for (let i = 0; i < this.hawserTensions.length; i++) out[k++] = this.hawserTensions[i]!;
    for (let i = 0; i < this.fenderLoads.length; i++) out[k++] = this.fenderLoads[i]!;
    for (let i = 0; i < this.fenderGaps.length; i++) out[k++] = this.fenderGaps[i]!;
    if (this.lineChannels === 'largest') {
      if (this.lines.length === 0) return out;
      let most = 0;
      for (let i = 0; i < this.lineTensions.length; i++) most = Math.max(most, this.lineTensions[i]!);
      out[k] = most;
      return out;
    }
    for (let i = 0; i < this.lineTensions.length; i++) out[k++] = this.lineTensions[i]!;
    for (let i = 0; i < this.lineBroken.length; i++) out[k++] = this.lineBroken[i]!;
    return out;
  }

  /**
   * Gradients ∂T/∂q [N/m, N/rad] of every hawser tension and fender load (in the order of {@link hawserTensions}
   * then {@link fenderLoads}) at `pose`, one 6N row each: times the complex RAOs of the DOFs they give each link's
   * linear tension RAO (the frequency-domain counterpart of the recorded tension). Allocates.
   */
  tensionGradients(pose: ArrayLike<number>): Float64Array[] {
    return [...this.hawsers, ...this.fenders].map((link) => link.tensionGradient(pose, new Float64Array(6 * this.bodyCount)) as Float64Array);
  }

  /**
   * Linearised 6N×6N stiffness of every coupling about `pose` (force = −K·q): each link's coupled matrix (its
   * law's slope and the geometric T/ℓ term) plus each mooring's 6×6 block on its body — the Cᴱ a frequency-domain
   * solution takes for the same state. Allocates (not for the time loop).
   */
  stiffness(pose: ArrayLike<number>): number[][] {
    const n = 6 * this.bodyCount;
    const k = zeroMatrix(n);
    for (const link of [...this.hawsers, ...this.fenders]) {
      const part = link.stiffness(pose, this.bodyCount);
      for (let i = 0; i < n; i++) for (let j = 0; j < n; j++) k[i]![j]! += part[i]![j]!;
    }
    for (const m of this.moorings) {
      const part = m.system.stiffness(Array.from({ length: 6 }, (_, i) => pose[6 * m.body + i]!));
      const o = 6 * m.body;
      for (let i = 0; i < 6; i++) for (let j = 0; j < 6; j++) k[o + i]![o + j]! += part[i]![j]!;
    }
    return k;
  }
}

/** The {@link CouplingLoads} of `options` (hawsers, fenders and moorings of a multibody run). */
export function couplingLoads(options: Readonly<CouplingLoadsOptions>): CouplingLoads {
  return new CouplingLoads(options);
}
