/**
 * Point-to-point links between bodies: hawsers (axial springs, linear or with a load–elongation table, optionally tension-only and pretensioned)
 * and fenders (compression-only springs), and the coupled 6N×6N linearised stiffness of a hawser that the
 * frequency-domain solver takes as Cᴱ (seed paper Sect. 3.4.3: "the displacement of the attaching point from one
 * vessel is the same as the negative displacement of the attaching point of the other", a 12×12 matrix for two
 * bodies).
 *
 * A link pulls its two points together with tension T(ℓ) along n = (p_B − p_A)/ℓ: the force on B is −T n and on
 * A is +T n. Linearised about a state, S = ∂(T n)/∂p_B = T'(ℓ) n nᵀ + (T/ℓ)(I − n nᵀ), and each body gets
 * K_XY = σ_XY [I; [a_X]×] S [I | A_Y] + δ_XY [0 0; 0 [F_X]× A_X] (σ = +1 for X = Y, −1 otherwise; a the lever
 * arm, A = ∂a/∂θ the lever Jacobian, which is −[a]× at zero rotation).
 */
import { MooringError } from './errors.js';
import { formatNumber as fmt } from './format.js';
import { addPointStiffness, leverJacobian, rotatePoint, rotationZyx } from './pose.js';
import { zeroMatrix } from '../math/matrix.js';
import { checkedLaw, checkedLinkValue, type LoadDeflectionTable, type LoadElongationTable, type PiecewiseLinearLaw } from './linkTables.js';

/** Input of {@link hawserStiffness}: earth-frame points and body origins at the reference pose [m]. */
export interface HawserStiffnessOptions {
  /** Attachment point on body A, earth frame [m]. */
  pointA: readonly number[];
  /** Attachment point on body B, earth frame [m]. */
  pointB: readonly number[];
  /** Origin (reference point of the DOFs) of body A, earth frame [m]. */
  originA: readonly number[];
  /** Origin of body B, earth frame [m]. */
  originB: readonly number[];
  /** Axial stiffness of the hawser [N/m]; with `loadElongation` it may be omitted (the table's slope is used). */
  stiffness?: number;
  /**
   * Nonlinear load–elongation table of the hawser; when given, the axial stiffness is the table's slope at the
   * elongation that carries `pretension` (the same linearisation as {@link Hawser.stiffness} at that pose).
   */
  loadElongation?: LoadElongationTable;
  /** Body index of A (DOFs 6·bodyA … 6·bodyA + 5); −1 for an earth-fixed point. Default 0. */
  bodyA?: number;
  /** Body index of B; −1 for an earth-fixed point. Default 1. */
  bodyB?: number;
  /** Number of bodies N of the 6N×6N matrix. Default 2. */
  bodyCount?: number;
  /** Tension at the reference pose [N] (adds the geometric stiffness T/ℓ across the hawser). Default 0 (API.md). */
  pretension?: number;
}

/**
 * 6N×6N linearised stiffness (force = −K·q) of a linear hawser between a point of body A and a point of body B
 * (API.md). Without pretension only the axial stiffness acts: K = k cᵀc with c = nᵀ[−I, [a_A]×, I, −[a_B]×]
 * placed at the two bodies' DOFs; symmetric, and zero for rigid motions of the pair.
 */
export function hawserStiffness(options: Readonly<HawserStiffnessOptions>): number[][] {
  const bodyA = options.bodyA ?? 0;
  const bodyB = options.bodyB ?? 1;
  const bodyCount = options.bodyCount ?? 2;
  const pretension = checkedLinkValue(options.pretension ?? 0, 'load', 'pretension', 'hawserStiffness');
  let k = options.stiffness ?? NaN;
  if (options.loadElongation !== undefined) {
    const law = hawserLaw(options.loadElongation, 'hawserStiffness');
    law.value(law.inverse(pretension, 'pretension', 'hawserStiffness pretension'));
    k = law.slope;
  }
  if (!Number.isInteger(bodyCount) || bodyCount < 1) {
    throw new MooringError('mooring.invalid-input', `hawserStiffness bodyCount must be a whole number ≥ 1, got ${fmt(bodyCount)}.`, { field: 'bodyCount' });
  }
  for (const [name, body] of [['bodyA', bodyA], ['bodyB', bodyB]] as const) {
    if (!Number.isInteger(body) || body < -1 || body >= bodyCount) {
      throw new MooringError('mooring.invalid-input', `hawserStiffness ${name} must be a body index 0 … ${bodyCount - 1} (or −1 for an earth-fixed point), got ${fmt(body)}.`, { field: name });
    }
  }
  if (bodyA === bodyB) {
    throw new MooringError('mooring.invalid-input', `hawserStiffness bodyA and bodyB are both ${bodyA}: a hawser connects two different bodies.`, { field: 'bodyB' });
  }
  checkedLinkValue(k, 'stiffness', 'stiffness', 'hawserStiffness');
  const pA = vector3(options.pointA, 'pointA');
  const pB = vector3(options.pointB, 'pointB');
  const leverA = sub3(pA, vector3(options.originA, 'originA'));
  const leverB = sub3(pB, vector3(options.originB, 'originB'));
  const out = zeroMatrix(6 * bodyCount);
  addLinkStiffness(bodyA, bodyB, pA, pB, leverA, leverB, crossJacobian(leverA), crossJacobian(leverB), pretension, k, 'pointB', out);
  return out;
}

/** Tension law of a link: 'tension' only pulls, 'compression' only pushes, 'linear' does both. */
export type SpringLinkMode = 'tension' | 'compression' | 'linear';

/** Common options of {@link Hawser} and {@link Fender}. Points in their body's frame (earth frame for body −1). */
export interface SpringLinkOptions {
  /** Body index of end A (−1: earth-fixed). Default 0. */
  bodyA?: number;
  /** Body index of end B (−1: earth-fixed). Default 1. */
  bodyB?: number;
  /** Attachment point of end A in body A's frame [m]. */
  pointA: readonly number[];
  /** Attachment point of end B in body B's frame [m]. */
  pointB: readonly number[];
  /** Axial stiffness [N/m] of the linear law; may be omitted when a table gives the law. */
  stiffness?: number;
  /**
   * Unstretched (hawser) or contact (fender) length [m]. Default: the distance at `referencePoses`, minus the
   * elongation that carries `pretension` for a hawser (`pretension / stiffness` for the linear law).
   */
  freeLength?: number;
  /** Poses (6 per body, absolute: x, y, z, roll, pitch, yaw) at which `freeLength` is measured. Default zeros. */
  referencePoses?: ArrayLike<number>;
}

/**
 * A point-to-point spring between two bodies (or a body and the earth); poses are absolute (6 per body: x, y, z,
 * roll, pitch, yaw, exact zyx angles as in `pose.ts`), loads are earth-axis forces and moments about each body origin.
 */
abstract class Link {
  /** Body index of end A (−1: earth-fixed). */
  readonly bodyA: number;
  /** Body index of end B (−1: earth-fixed). */
  readonly bodyB: number;
  /** Attachment point of end A in body A's frame [m]. */
  readonly pointA: Float64Array;
  /** Attachment point of end B in body B's frame [m]. */
  readonly pointB: Float64Array;
  /** Axial stiffness [N/m] of the linear law; with a table, the slope of its first segment. */
  readonly axialStiffness: number;
  /** Unstretched / contact length [m]. */
  readonly freeLength: number;
  /** Tension of the last `update` [N] (negative: compression). */
  tension = 0;
  /** Slope dT/dℓ of the law at the last `update` [N/m] (0 when slack or out of contact). */
  slope = 0;
  /** Distance between the two points at the last `update` [m]. */
  distance = 0;
  /** Earth-frame position of end A at the last `update` [m]. */
  readonly positionA = new Float64Array(3);
  /** Earth-frame position of end B at the last `update` [m]. */
  readonly positionB = new Float64Array(3);
  /** Force on body B at its point (earth axes) at the last `update` [N]; body A gets the opposite. */
  readonly forceOnB = new Float64Array(3);
  protected abstract readonly mode: SpringLinkMode;
  /** The nonlinear law (tension against stretch for a hawser, reaction against deflection for a fender), or null for the linear law. */
  private readonly table: PiecewiseLinearLaw | null;
  private readonly leverA = new Float64Array(3);
  private readonly leverB = new Float64Array(3);
  private readonly rotation = new Float64Array(9);
  private readonly pose = new Float64Array(6);
  private readonly jacobianScratch = new Float64Array(9);
  /** Each body's rotation matrix (9 per body) for the evaluation under way ({@link updateRotated}), else null. */
  private givenRotations: Float64Array | null = null;

  protected constructor(options: Readonly<SpringLinkOptions>, kind: string, givenPretension: number, table: PiecewiseLinearLaw | null) {
    this.bodyA = options.bodyA ?? 0;
    this.bodyB = options.bodyB ?? 1;
    if (this.bodyA === this.bodyB || !Number.isInteger(this.bodyA) || !Number.isInteger(this.bodyB) || this.bodyA < -1 || this.bodyB < -1) {
      throw new MooringError(
        'mooring.invalid-input',
        `${kind} bodyA (${fmt(this.bodyA)}) and bodyB (${fmt(this.bodyB)}) must be two different body indices ≥ 0, or −1 for the earth.`,
        { field: 'bodyB' },
      );
    }
    this.pointA = vector3(options.pointA, 'pointA');
    this.pointB = vector3(options.pointB, 'pointB');
    const pretension = checkedLinkValue(givenPretension, 'load', 'pretension', kind);
    this.table = table;
    this.axialStiffness = table !== null && options.stiffness === undefined ? (table.y[1]! - table.y[0]!) / (table.x[1]! - table.x[0]!) : (options.stiffness ?? NaN);
    if (table !== null && options.stiffness !== undefined) {
      throw new MooringError('mooring.invalid-input', `${kind}: give either stiffness (linear law) or a table, not both.`, { field: 'stiffness' });
    }
    checkedLinkValue(this.axialStiffness, 'stiffness', 'stiffness', kind);
    if (options.freeLength !== undefined) {
      this.freeLength = checkedLinkValue(options.freeLength, 'length', 'freeLength', kind);
    } else {
      const poses = options.referencePoses ?? new Float64Array(6 * (Math.max(this.bodyA, this.bodyB) + 1));
      for (let i = 0; i < poses.length; i++) {
        if (!Number.isFinite(poses[i]!)) throw new MooringError('mooring.invalid-input', `${kind} referencePoses[${i}] is ${String(poses[i])}; reference poses must be finite (m, rad).`, { field: `referencePoses[${i}]` });
      }
      this.place(poses);
      const slack = pretension > 0 ? (table !== null ? table.inverse(pretension, 'pretension', `${kind} pretension`) : pretension / this.axialStiffness) : 0;
      if (slack >= this.distance) {
        throw new MooringError(
          'mooring.impossible',
          `${kind} pretension ${fmt(pretension)} N needs a stretch of ${fmt(slack)} m, more than its length ${fmt(this.distance)} m; lower the pretension or raise the stiffness.`,
          { field: 'pretension' },
        );
      }
      this.freeLength = this.distance - slack;
    }
  }

  /** Tension law T(ℓ) [N] and its slope, written into `tension` and `slope` and returned as dT/dℓ. */
  private law(length: number): number {
    const stretch = length - this.freeLength;
    // At exactly the free length the link counts as engaged, so its linearisation there is k (as hawserStiffness).
    const active = this.mode === 'linear' || (this.mode === 'tension' ? stretch >= 0 : stretch <= 0);
    const table = this.table;
    if (!active) {
      this.tension = 0;
      this.slope = 0;
    } else if (table === null) {
      this.tension = this.axialStiffness * stretch;
      this.slope = this.axialStiffness;
    } else if (this.mode === 'compression') {
      // Fender: reaction R(δ) of the deflection δ = ℓ₀ − ℓ ≥ 0; T = −R, dT/dℓ = R'(δ).
      this.tension = -table.value(-stretch);
      this.slope = table.slope;
    } else {
      this.tension = table.value(stretch);
      this.slope = table.slope;
    }
    return this.slope;
  }

  private place(poses: ArrayLike<number>): void {
    this.position(poses, this.bodyA, this.pointA, this.leverA, this.positionA);
    this.position(poses, this.bodyB, this.pointB, this.leverB, this.positionB);
    const dx = this.positionB[0]! - this.positionA[0]!;
    const dy = this.positionB[1]! - this.positionA[1]!;
    const dz = this.positionB[2]! - this.positionA[2]!;
    this.distance = Math.sqrt(dx * dx + dy * dy + dz * dz);
  }

  /** Earth position of `point` of body `body` into `out` and its rotated lever arm into `lever`. */
  private position(poses: ArrayLike<number>, body: number, point: Float64Array, lever: Float64Array, out: Float64Array): void {
    if (body < 0) {
      out.set(point);
      lever.fill(0);
      return;
    }
    if (poses.length < 6 * body + 6) {
      throw new MooringError('mooring.buffer-too-small', `link needs the poses of body ${body} (${6 * body + 6} numbers), got ${poses.length}.`, { field: 'poses' });
    }
    for (let i = 0; i < 6; i++) this.pose[i] = poses[6 * body + i]!;
    const given = this.givenRotations;
    if (given === null) rotationZyx(this.pose, this.rotation);
    else for (let i = 0; i < 9; i++) this.rotation[i] = given[9 * body + i]!;
    rotatePoint(this.rotation, point, lever);
    for (let i = 0; i < 3; i++) out[i] = this.pose[i]! + lever[i]!;
  }

  /** Evaluates the link for the bodies' absolute poses (6 per body). Allocates nothing. Returns `this`. */
  update(poses: ArrayLike<number>): this {
    this.place(poses);
    this.law(this.distance);
    const d = this.distance;
    for (let i = 0; i < 3; i++) {
      const n = d > 0 ? (this.positionB[i]! - this.positionA[i]!) / d : 0;
      this.forceOnB[i] = -this.tension * n;
    }
    return this;
  }

  /** Evaluates the link and adds the forces and moments (earth axes, about each body origin) into `out` (6N). */
  addLoads(poses: ArrayLike<number>, out: Float64Array | number[]): void {
    this.update(poses);
    const f = this.forceOnB;
    addBodyLoad(this.bodyB, this.leverB, f, 1, out);
    addBodyLoad(this.bodyA, this.leverA, f, -1, out);
  }

  /**
   * {@link update} (with `out`: {@link addLoads}) taking each body's rotation matrix from `rotations` (row-major, 9 per
   * body: `rotationZyx` of its pose) instead of computing it: the same numbers, for a caller that evaluates many links
   * and lines at one set of poses (`CouplingLoads`).
   * @internal
   */
  evaluateRotated(poses: ArrayLike<number>, rotations: Float64Array, out: Float64Array | number[] | null): void {
    this.givenRotations = rotations;
    try {
      if (out === null) this.update(poses);
      else this.addLoads(poses, out);
    } finally {
      this.givenRotations = null;
    }
  }

  /**
   * Gradient ∂T/∂q of the tension with respect to the 6N pose components at `poses` [N/m, N/rad], written into
   * `out` (length ≥ 6N, zeroed here) and returned: the law's slope times ∂ℓ/∂q, with ∂ℓ/∂p_B = nᵀ and
   * ∂ℓ/∂θ_B = nᵀ A_B (A the lever Jacobian), minus the same for end A. Times the RAOs it gives the tension RAO of
   * the linearised link (the frequency-domain prediction of its dynamic tension). Zero when slack / out of contact.
   * Allocates nothing.
   */
  tensionGradient(poses: ArrayLike<number>, out: Float64Array | number[]): Float64Array | number[] {
    this.update(poses);
    const slope = this.slope;
    for (let k = 0; k < out.length; k++) out[k] = 0;
    const d = this.distance;
    if (!(d > 0) || slope === 0) return out;
    const n0 = (this.positionB[0]! - this.positionA[0]!) / d;
    const n1 = (this.positionB[1]! - this.positionA[1]!) / d;
    const n2 = (this.positionB[2]! - this.positionA[2]!) / d;
    const jacobian = this.jacobianScratch;
    for (let end = 0; end < 2; end++) {
      const body = end === 0 ? this.bodyB : this.bodyA;
      const point = end === 0 ? this.pointB : this.pointA;
      const sign = end === 0 ? 1 : -1;
      if (body < 0) continue;
      for (let i = 0; i < 6; i++) this.pose[i] = poses[6 * body + i]!;
      leverJacobian(this.pose, point, jacobian);
      const o = 6 * body;
      const s = sign * slope;
      out[o] = out[o]! + s * n0;
      out[o + 1] = out[o + 1]! + s * n1;
      out[o + 2] = out[o + 2]! + s * n2;
      for (let j = 0; j < 3; j++) out[o + 3 + j] = out[o + 3 + j]! + s * (n0 * jacobian[j]! + n1 * jacobian[3 + j]! + n2 * jacobian[6 + j]!);
    }
    return out;
  }

  /** Linearised 6N×6N stiffness (force = −K·q) about `poses` for `bodyCount` bodies. */
  stiffness(poses: ArrayLike<number>, bodyCount: number): number[][] {
    this.update(poses);
    const out = zeroMatrix(6 * bodyCount);
    const slope = this.law(this.distance);
    const pose = new Float64Array(6);
    const jacobian = (body: number, point: Float64Array): Float64Array => {
      if (body < 0) return new Float64Array(9);
      for (let i = 0; i < 6; i++) pose[i] = poses[6 * body + i]!;
      return leverJacobian(pose, point, new Float64Array(9));
    };
    addLinkStiffness(
      this.bodyA,
      this.bodyB,
      this.positionA,
      this.positionB,
      this.leverA,
      this.leverB,
      jacobian(this.bodyA, this.pointA),
      jacobian(this.bodyB, this.pointB),
      this.tension,
      slope,
      'points',
      out,
    );
    return out;
  }
}

/** Options of a {@link Hawser}. */
export interface HawserOptions extends SpringLinkOptions {
  /** Only pull (a rope goes slack in compression). Default true; a table law is always tension-only. */
  tensionOnly?: boolean;
  /**
   * Nonlinear load–elongation table (tension against stretch beyond the free length), e.g. from
   * `ropeLoadElongation(ROPE_CURVES.nylon, { breakingLoad, length })`; replaces `stiffness`.
   * @throws MooringError `mooring.invalid-table` (field e.g. `loadElongation.tension[3]`) for a table that does not
   *   start at (0, 0) or is not monotonic
   */
  loadElongation?: LoadElongationTable;
  /** Tension at `referencePoses` [N], used when `freeLength` is not given. Default 0. */
  pretension?: number;
}

/**
 * A hawser: an axial spring between a point of body A and a point of body B (or an earth-fixed bollard,
 * body −1), tension-only by default, optionally pretensioned; linear (`stiffness`) or nonlinear (`loadElongation`).
 */
export class Hawser extends Link {
  protected readonly mode: SpringLinkMode;

  /** A hawser between the two attachment points (pretension default 0 N; tension-only unless `tensionOnly: false`). */
  constructor(options: Readonly<HawserOptions>) {
    const table = options.loadElongation !== undefined ? hawserLaw(options.loadElongation, 'hawser') : null;
    if (table !== null && options.tensionOnly === false) {
      throw new MooringError('mooring.invalid-input', 'hawser: a load–elongation table describes a rope, which carries tension only; drop tensionOnly: false or give a linear stiffness.', { field: 'tensionOnly' });
    }
    super(options, 'hawser', options.pretension ?? 0, table);
    this.mode = options.tensionOnly === false ? 'linear' : 'tension';
  }
}

/** Options of a {@link Fender}: `freeLength` is the distance at which the fender starts to be compressed. */
export interface FenderOptions extends SpringLinkOptions {
  /**
   * Nonlinear load–deflection table (reaction against compression beyond first contact), e.g. from
   * `fenderLoadDeflection(PNEUMATIC_FENDER_CURVE, { diameter, ratedReaction })`; replaces `stiffness`.
   * @throws MooringError `mooring.invalid-table` (field e.g. `loadDeflection.load[2]`) for a table that does not
   *   start at (0, 0) or is not monotonic
   */
  loadDeflection?: LoadDeflectionTable;
}

/**
 * A fender: a compression-only spring between a point of body A and a point of body B (or a quay, body −1).
 * It pushes the points apart with k (ℓ₀ − ℓ), or the table's R(ℓ₀ − ℓ), when their distance ℓ is below the
 * contact length ℓ₀.
 */
export class Fender extends Link {
  protected readonly mode: SpringLinkMode = 'compression';

  /** A compression-only fender between the two attachment points. */
  constructor(options: Readonly<FenderOptions>) {
    const table = options.loadDeflection !== undefined
      ? checkedLaw(options.loadDeflection.deflection, options.loadDeflection.load, { table: 'loadDeflection', x: 'deflection', y: 'load', xUnit: 'm', yUnit: 'N' }, 'fender')
      : null;
    super(options, 'fender', 0, table);
  }

  /** Compression force pushing the two bodies apart [N] (≥ 0). */
  get compressionForce(): number {
    return -this.tension;
  }
}

function addBodyLoad(body: number, lever: Float64Array, force: Float64Array, sign: number, out: Float64Array | number[]): void {
  if (body < 0) return;
  const o = 6 * body;
  const fx = sign * force[0]!;
  const fy = sign * force[1]!;
  const fz = sign * force[2]!;
  out[o] = out[o]! + fx;
  out[o + 1] = out[o + 1]! + fy;
  out[o + 2] = out[o + 2]! + fz;
  out[o + 3] = out[o + 3]! + lever[1]! * fz - lever[2]! * fy;
  out[o + 4] = out[o + 4]! + lever[2]! * fx - lever[0]! * fz;
  out[o + 5] = out[o + 5]! + lever[0]! * fy - lever[1]! * fx;
}

/** The four body blocks of a two-point link (see the module comment). */
function addLinkStiffness(
  bodyA: number,
  bodyB: number,
  pA: ArrayLike<number>,
  pB: ArrayLike<number>,
  leverA: ArrayLike<number>,
  leverB: ArrayLike<number>,
  jacobianA: ArrayLike<number>,
  jacobianB: ArrayLike<number>,
  tension: number,
  slope: number,
  field: string,
  out: number[][],
): void {
  const d = [pB[0]! - pA[0]!, pB[1]! - pA[1]!, pB[2]! - pA[2]!];
  const length = Math.hypot(d[0]!, d[1]!, d[2]!);
  if (!(length > 0)) {
    throw new MooringError('mooring.impossible', 'hawser/fender points coincide, so the link has no direction; give two distinct attachment points.', { field });
  }
  const n = d.map((v) => v / length);
  const s = new Float64Array(9);
  const minus = new Float64Array(9);
  for (let i = 0; i < 3; i++) {
    for (let j = 0; j < 3; j++) {
      s[3 * i + j] = slope * n[i]! * n[j]! + (tension / length) * ((i === j ? 1 : 0) - n[i]! * n[j]!);
      minus[3 * i + j] = -s[3 * i + j]!;
    }
  }
  const forceB = n.map((v) => -tension * v);
  const forceA = n.map((v) => tension * v);
  addPointStiffness(bodyB, bodyB, s, leverB, jacobianB, forceB, out);
  addPointStiffness(bodyB, bodyA, minus, leverB, jacobianA, null, out);
  addPointStiffness(bodyA, bodyA, s, leverA, jacobianA, forceA, out);
  addPointStiffness(bodyA, bodyB, minus, leverA, jacobianB, null, out);
}

function hawserLaw(table: LoadElongationTable, owner: string): PiecewiseLinearLaw {
  return checkedLaw(table.elongation, table.tension, { table: 'loadElongation', x: 'elongation', y: 'tension', xUnit: 'm', yUnit: 'N' }, owner);
}

/** Lever Jacobian at zero rotation: ∂a/∂θ = −[a]× (row-major). */
function crossJacobian(a: ArrayLike<number>): Float64Array {
  const [x, y, z] = [a[0]!, a[1]!, a[2]!];
  return Float64Array.from([0, z, -y, -z, 0, x, y, -x, 0]);
}

function vector3(value: ArrayLike<number> | undefined, field: string): Float64Array {
  if (!value || value.length !== 3 || !Array.from(value).every((v) => Number.isFinite(v))) {
    throw new MooringError('mooring.invalid-input', `${field} must be three finite coordinates [x, y, z] in m, got ${JSON.stringify(value)}.`, { field });
  }
  return Float64Array.from(value);
}

function sub3(a: Float64Array, b: Float64Array): Float64Array {
  return Float64Array.from([a[0]! - b[0]!, a[1]! - b[1]!, a[2]! - b[2]!]);
}
