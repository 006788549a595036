/**
 * 6-DOF time-domain equations of motion of one floating body in Fossen's vectorial form (Fossen 2011,
 * "Handbook of Marine Craft Hydrodynamics and Motion Control", Wiley; seed paper Sect. 3.3, Eq. 3):
 *
 *   η̇ = J_Θ(η) ν                                                     (Fossen 2011, eq. 2.40)
 *   (M_RB + M_A) ν̇ + (C_RB(ν) + C_A(ν)) ν + B ν + g(η) = τ            (eq. 6.48 with 3.46 and 6.43)
 *
 * η = [x, y, z, φ, θ, ψ] is the pose of the body origin in the earth frame (zyx Euler angles, z up,
 * CONVENTIONS.md "Frames"); ν = [u, v, w, p, q, r] are body-fixed linear and angular velocities. All matrices
 * are 6×6 about the body origin. The model has no clock of its own (the simulation clock owns time, pausing and
 * sub-step limits): `advance(dt)` integrates exactly `dt` seconds over an internal grid of fixed integration
 * steps, each by Dormand–Prince (`src/math/ode.ts`); the pose between grid points comes from the integrator's
 * dense output, so the state at a model time never depends on how the caller split the time into `advance` calls.
 */
import { DormandPrinceStepper } from '../../math/ode.js';
import { rotationMatrixZyx } from '../../math/rotation.js';
import { VesselHydroError } from '../../errors.js';
import type { LoadFunction, MotionModel } from '../model.js';
import type { ReadonlyMatrix } from '../../math/matrix.js';

/** Options of a {@link FossenModel}. */
export interface FossenModelOptions {
  /** Rigid-body mass matrix M_RB about the body origin [kg, kg·m, kg·m²] (Fossen 2011, eq. 3.44). */
  mass: ReadonlyMatrix;
  /** Added mass M_A [kg, kg·m, kg·m²] (a constant matrix: one frequency, or an estimate). */
  addedMass: ReadonlyMatrix;
  /** Linear damping B [N·s/m, N·s, N·m·s/rad]. */
  damping: ReadonlyMatrix;
  /**
   * Linear hydrostatic + gravitational restoring C about the floating condition [N/m, N/rad, N·m/rad]
   * (WAMIT `.hst` convention): g(η) = C η, applied in the body frame (small roll and pitch).
   */
  restoring: ReadonlyMatrix;
  /**
   * External generalized forces τ (mooring, waves, user), a {@link LoadFunction} in the body frame: body-frame forces
   * [N] and moments about the body origin [N·m] added into `out` (length 6, zeroed by the model before the call) for
   * the state the integrator is trying; `pose` is [x, y, z, φ, θ, ψ] (earth frame, m and rad), `velocity` is ν (body
   * frame, m/s and rad/s). Earth-frame loads: wrap them with `earthFrameForces`.
   */
  forces?: LoadFunction;
  /** Internal integration step [s] (numerics, not a clock); default 0.2. Each step is one Dormand–Prince interval (about 19 right-hand-side evaluations; the integrator's own error control keeps the accuracy). */
  fixedStep?: number;
  /**
   * The state the model starts in and {@link FossenModel.reset} returns to (pose in the earth frame, so it is also
   * the body's placement: e.g. `pose: [100, 0, 0, 0, 0, π/6]` for a body at x = 100 m, heading 30°); default rest at
   * the earth origin. {@link FossenModel.setState} replaces it.
   */
  initialState?: Omit<FossenState, 'time'>;
  /** Absolute error tolerance per Dormand–Prince step on the state (m, rad, m/s, rad/s); default 1e-7. */
  tolerance?: number;
  /**
   * Which Coriolis–centripetal terms to include: `'full'` (default) (C_RB + C_A)(ν) ν (Fossen 2011, eqs. 3.46
   * and 6.43); `'rigid-body'` only C_RB(ν) ν, the choice for constant coefficients taken at one wave period,
   * where C_A built from A(ω) adds a spurious mean Munk yaw moment that slowly turns a free-floating body in
   * oblique waves; `'none'` for the strictly linear seakeeping model. All are second order in ν.
   */
  coriolis?: CoriolisTerms;
  /**
   * Called after every fixed step with the step's end time [s] and state, outside the integrator (where a
   * discontinuity such as a breaking mooring line belongs). Must not keep the arrays.
   */
  afterStep?: (t: number, pose: Float64Array, velocity: Float64Array) => void;
}

/** Coriolis–centripetal terms of a {@link FossenModel}: see {@link FossenModelOptions.coriolis}. */
export type CoriolisTerms = 'full' | 'rigid-body' | 'none';

/** Invalid model input (code `fossen.invalid-option`): says which option and which entry, and how to fix it. */
export class FossenModelError extends VesselHydroError {
  /** Error name, `FossenModelError`. */
  override readonly name = 'FossenModelError';
  /** The option at fault, e.g. `addedMass[2][3]` or `setState.pose`. */
  declare readonly field: string;

  /** The message is prefixed with `FossenModel: <field>:`. */
  constructor(field: string, message: string) {
    super('fossen.invalid-option', `FossenModel: ${field}: ${message}`, { field });
  }
}

/** Initial or new state of a {@link FossenModel}. */
export interface FossenState {
  /** [x, y, z, φ, θ, ψ] in the earth frame [m, rad]. */
  pose: ArrayLike<number>;
  /** ν = [u, v, w, p, q, r] in the body frame [m/s, rad/s]; default zero. */
  velocity?: ArrayLike<number>;
  /** Model time of this state [s]; default: keep the current time. */
  time?: number;
}


/**
 * Writes T_Θ(Θ), mapping body angular velocity [p, q, r] to Euler angle rates, row-major into `out`
 * (length 9) (Fossen 2011, eq. 2.29). Singular at pitch = ±90°. Returns `out`.
 */
export function eulerRateMatrixZyx(roll: number, pitch: number, out: Float64Array): Float64Array {
  const cf = Math.cos(roll), sf = Math.sin(roll);
  const ct = Math.cos(pitch), tt = Math.tan(pitch);
  out[0] = 1;
  out[1] = sf * tt;
  out[2] = cf * tt;
  out[3] = 0;
  out[4] = cf;
  out[5] = -sf;
  out[6] = 0;
  out[7] = sf / ct;
  out[8] = cf / ct;
  return out;
}

/**
 * Time-domain 6-DOF model of one floating body (Fossen 2011), integrated with Dormand–Prince over fixed
 * internal steps. See the module comment for the equations. A {@link MotionModel} of one body: `pose` is the
 * earth-frame pose of the body origin (its placement is the initial pose).
 */
export class FossenModel implements MotionModel {
  /** Number of bodies: 1. */
  readonly bodyCount = 1;
  /** Internal integration step [s]. */
  readonly fixedStep: number;
  /** The integrator (exposes `evaluations` for benchmarks). */
  readonly integrator: DormandPrinceStepper;
  private readonly massInverse = new Float64Array(36);
  /** Symmetric part of M_RB + M_A (or of M_RB alone), used by the Coriolis terms (Fossen 2011, Theorem 3.2). */
  private readonly massSym = new Float64Array(36);
  private readonly dampingMatrix = new Float64Array(36);
  private readonly restoringMatrix = new Float64Array(36);
  private readonly forces: LoadFunction | undefined;
  private readonly afterStep: FossenModelOptions['afterStep'];
  private readonly coriolis: boolean;
  private readonly initialPose = new Float64Array(6);
  private readonly initialVelocity = new Float64Array(6);
  // Scratch for the right-hand side: allocated once.
  private readonly rot = new Float64Array(9);
  private readonly eul = new Float64Array(9);
  private readonly tau = new Float64Array(6);
  private readonly rhsVec = new Float64Array(6);
  private readonly scratchPose = new Float64Array(6);
  private readonly scratchVel = new Float64Array(6);
  // Integrated state at the grid time, and the state at the model time.
  private readonly yGrid = new Float64Array(12);
  private readonly yClock = new Float64Array(12);
  private readonly poseView: Float64Array;
  private readonly velocityView: Float64Array;
  private readonly gridPose: Float64Array;
  private readonly gridVelocity: Float64Array;
  private gridStart = 0;
  private gridSteps = 0;
  private modelTime = 0;
  private hasInterval = false;

  /** Builds the model from its 6×6 matrices [SI] and forces (defaults: 0.2 s integration step, tolerance 1e-7, full Coriolis terms, at rest at the origin at t = 0); throws FossenModelError naming the option at fault. */
  constructor(options: FossenModelOptions) {
    const { fixedStep = 0.2, tolerance = 1e-7, coriolis = 'full' } = options;
    if (!(fixedStep > 0) || !Number.isFinite(fixedStep)) {
      throw new FossenModelError('fixedStep', `must be a positive number of seconds, got ${fixedStep}`);
    }
    this.fixedStep = fixedStep;
    if (coriolis !== 'full' && coriolis !== 'rigid-body' && coriolis !== 'none') {
      throw new FossenModelError('coriolis', `must be 'full', 'rigid-body' or 'none', got ${String(coriolis)}`);
    }
    this.coriolis = coriolis !== 'none';
    this.forces = options.forces;
    this.afterStep = options.afterStep;

    const mass = readMatrix6(options.mass, 'mass');
    const added = readMatrix6(options.addedMass, 'addedMass');
    readMatrix6(options.damping, 'damping', this.dampingMatrix);
    readMatrix6(options.restoring, 'restoring', this.restoringMatrix);
    const total = new Float64Array(36);
    for (let k = 0; k < 36; k++) total[k] = mass[k]! + added[k]!;
    const inCoriolis = coriolis === 'full' ? total : mass;
    for (let i = 0; i < 6; i++) {
      for (let j = 0; j < 6; j++) this.massSym[6 * i + j] = 0.5 * (inCoriolis[6 * i + j]! + inCoriolis[6 * j + i]!);
    }
    if (!invert6(total, this.massInverse)) {
      throw new FossenModelError(
        'mass + addedMass',
        'M_RB + M_A is singular; every DOF needs positive inertia (check zero rows, e.g. a missing yaw inertia)',
      );
    }
    for (let i = 0; i < 6; i++) {
      if (!(total[7 * i]! > 0)) {
        throw new FossenModelError(
          `mass + addedMass [${i}][${i}]`,
          `diagonal inertia must be positive, got ${total[7 * i]}; a body needs mass and moments of inertia in every DOF`,
        );
      }
    }

    this.poseView = this.yClock.subarray(0, 6);
    this.velocityView = this.yClock.subarray(6, 12);
    this.gridPose = this.yGrid.subarray(0, 6);
    this.gridVelocity = this.yGrid.subarray(6, 12);
    this.integrator = new DormandPrinceStepper(12, (t, y, dydt) => this.rightHandSide(t, y, dydt), { tolerance });
    if (options.initialState !== undefined) {
      const initial = options.initialState;
      checkVector6(initial.pose, 'initialState.pose');
      if (initial.velocity !== undefined) checkVector6(initial.velocity, 'initialState.velocity');
      this.initialPose.set(initial.pose);
      if (initial.velocity !== undefined) this.initialVelocity.set(initial.velocity);
    }
    this.reset();
  }

  /** Model time [s]. */
  get time(): number {
    return this.modelTime;
  }

  /** Pose at the model time: [x, y, z, φ, θ, ψ] of the body origin, earth frame [m, rad]. A live view: copy it to keep it. */
  get pose(): Float64Array {
    return this.poseView;
  }

  /** Body-frame velocity ν at the model time [m/s, rad/s]. A live view: copy it to keep it. */
  get velocity(): Float64Array {
    return this.velocityView;
  }

  /**
   * Sets pose and velocity (and optionally the model time); the integration grid restarts there, and this pose and
   * velocity become the state {@link reset} returns to. Throws {@link FossenModelError} for wrong lengths or
   * non-finite values.
   */
  setState(state: FossenState): void {
    const pose = state.pose;
    const velocity = state.velocity ?? ZERO6;
    checkVector6(pose, 'setState.pose');
    checkVector6(velocity, 'setState.velocity');
    if (state.time !== undefined && !Number.isFinite(state.time)) {
      throw new FossenModelError('setState.time', `must be a finite number of seconds, got ${state.time}`);
    }
    for (let i = 0; i < 6; i++) {
      this.initialPose[i] = pose[i]!;
      this.initialVelocity[i] = velocity[i]!;
    }
    this.restart(state.time ?? this.modelTime);
  }

  /** Back to the initial state (see {@link FossenModelOptions.initialState} and {@link setState}) at time `startTime` [s] (default 0). */
  reset(startTime = 0): void {
    if (!Number.isFinite(startTime)) {
      throw new FossenModelError('reset(startTime)', `must be a finite number of seconds, got ${startTime}`);
    }
    this.restart(startTime);
  }

  private restart(time: number): void {
    for (let i = 0; i < 6; i++) {
      this.yGrid[i] = this.initialPose[i]!;
      this.yGrid[6 + i] = this.initialVelocity[i]!;
    }
    this.yClock.set(this.yGrid);
    this.modelTime = time;
    this.gridStart = time;
    this.gridSteps = 0;
    this.hasInterval = false;
    this.integrator.clear();
  }

  /**
   * Advances the model time by exactly `dt` [s] (≥ 0): integrates as many internal steps as needed and
   * interpolates the state at the new time inside the last step. When the forces or the integrator throw (e.g.
   * `OdeError`, a `MooringError` for an unreachable fairlead), the model stops at the last completed step and the
   * error propagates.
   */
  advance(dt: number): void {
    if (!(dt >= 0) || !Number.isFinite(dt)) {
      throw new FossenModelError('advance(dt)', `dt must be a finite number of seconds ≥ 0, got ${dt}`);
    }
    if (dt === 0) return;
    const h = this.fixedStep;
    const eps = 1e-9 * h;
    const target = this.modelTime + dt;
    let taken = 0;
    while (this.gridTime() < target - eps) {
      const t0 = this.gridTime();
      const t1 = this.gridStart + (this.gridSteps + 1) * h;
      try {
        this.integrator.integrate(t0, t1, this.yGrid);
      } catch (error) {
        // Stop at the last completed step (the state there is valid), then report.
        if (taken > 0) {
          this.modelTime = t0;
          this.yClock.set(this.yGrid);
        }
        throw error;
      }
      this.gridSteps++;
      this.hasInterval = true;
      taken++;
      this.afterStep?.(t1, this.gridPose, this.gridVelocity);
    }
    this.modelTime = target;
    if (Math.abs(this.gridTime() - target) <= eps || !this.hasInterval) {
      this.yClock.set(this.yGrid);
    } else {
      this.integrator.interpolate(target, this.yClock);
    }
  }

  /**
   * Writes the state derivative [η̇, ν̇] for time `t` [s] and state `y` = [η, ν] into `dydt` (length 12):
   * the model's right-hand side, exposed for tests and linearisation.
   */
  rightHandSide(t: number, y: ArrayLike<number>, dydt: Float64Array): void {
    const pose = this.scratchPose;
    const nu = this.scratchVel;
    for (let i = 0; i < 6; i++) {
      pose[i] = y[i]!;
      nu[i] = y[6 + i]!;
    }
    const R = rotationMatrixZyx(pose[3]!, pose[4]!, pose[5]!, this.rot);
    const T = eulerRateMatrixZyx(pose[3]!, pose[4]!, this.eul);
    const u = nu[0]!, v = nu[1]!, w = nu[2]!, p = nu[3]!, q = nu[4]!, r = nu[5]!;
    // Kinematics η̇ = J_Θ(η) ν (Fossen 2011, eq. 2.40).
    dydt[0] = R[0]! * u + R[1]! * v + R[2]! * w;
    dydt[1] = R[3]! * u + R[4]! * v + R[5]! * w;
    dydt[2] = R[6]! * u + R[7]! * v + R[8]! * w;
    dydt[3] = T[0]! * p + T[1]! * q + T[2]! * r;
    dydt[4] = T[4]! * q + T[5]! * r;
    dydt[5] = T[7]! * q + T[8]! * r;

    const tau = this.tau;
    tau.fill(0);
    if (this.forces !== undefined) this.forces(t, pose, nu, tau);

    const rhs = this.rhsVec;
    const B = this.dampingMatrix;
    const C = this.restoringMatrix;
    // Restoring g(η) = C η, the small-angle hydrostatics of a surface vessel (Fossen 2011, eqs. 4.22–4.24),
    // applied as body-frame loads like the linear wave loads it balances. Rotating C η (or the first-order
    // wave loads) by Rᵀ would add products such as θ·C33·z, second-order terms of the size of first-order
    // surge loads that linear theory does not contain and that drive a spurious mean drift.
    for (let i = 0; i < 6; i++) {
      let s = tau[i]!;
      for (let j = 0; j < 6; j++) s -= B[6 * i + j]! * nu[j]! + C[6 * i + j]! * pose[j]!;
      rhs[i] = s;
    }

    if (this.coriolis) {
      // (C_RB + C_A)(ν) ν = C(M, ν) ν with Theorem 3.2 applied to the symmetric M = M_RB + M_A
      // (Fossen 2011, eqs. 3.46 and 6.43): a = M11 ν1 + M12 ν2, b = M21 ν1 + M22 ν2,
      // C ν = [ν2 × a; ν1 × a + ν2 × b].
      const M = this.massSym;
      let a0 = 0, a1 = 0, a2 = 0, b0 = 0, b1 = 0, b2 = 0;
      for (let j = 0; j < 6; j++) {
        const nj = nu[j]!;
        a0 += M[j]! * nj;
        a1 += M[6 + j]! * nj;
        a2 += M[12 + j]! * nj;
        b0 += M[18 + j]! * nj;
        b1 += M[24 + j]! * nj;
        b2 += M[30 + j]! * nj;
      }
      rhs[0] -= q * a2 - r * a1;
      rhs[1] -= r * a0 - p * a2;
      rhs[2] -= p * a1 - q * a0;
      rhs[3] -= v * a2 - w * a1 + (q * b2 - r * b1);
      rhs[4] -= w * a0 - u * a2 + (r * b0 - p * b2);
      rhs[5] -= u * a1 - v * a0 + (p * b1 - q * b0);
    }

    const Minv = this.massInverse;
    for (let i = 0; i < 6; i++) {
      let s = 0;
      for (let j = 0; j < 6; j++) s += Minv[6 * i + j]! * rhs[j]!;
      dydt[6 + i] = s;
    }
  }

  private gridTime(): number {
    return this.gridStart + this.gridSteps * this.fixedStep;
  }
}

const ZERO6: ReadonlyArray<number> = Object.freeze([0, 0, 0, 0, 0, 0]);

function checkVector6(values: ArrayLike<number>, field: string): void {
  if (values === null || typeof values !== 'object' || values.length !== 6) {
    throw new FossenModelError(field, `needs 6 numbers (surge, sway, heave, roll, pitch, yaw), got ${describe(values)}`);
  }
  for (let i = 0; i < 6; i++) {
    const value = values[i];
    if (typeof value !== 'number' || !Number.isFinite(value)) {
      throw new FossenModelError(`${field}[${i}]`, `must be a finite number, got ${String(value)}`);
    }
  }
}

function readMatrix6(matrix: ReadonlyMatrix, field: string, out = new Float64Array(36)): Float64Array {
  if (!Array.isArray(matrix) || matrix.length !== 6) {
    throw new FossenModelError(field, `must be a 6×6 matrix given as 6 rows of 6 numbers, got ${describe(matrix)}`);
  }
  for (let i = 0; i < 6; i++) {
    const row = matrix[i];
    if (row === null || typeof row !== 'object' || row.length !== 6) {
      throw new FossenModelError(`${field}[${i}]`, `row must have 6 numbers, got ${describe(row)}`);
    }
    for (let j = 0; j < 6; j++) {
      const value = row[j];
      if (typeof value !== 'number' || !Number.isFinite(value)) {
        throw new FossenModelError(`${field}[${i}][${j}]`, `must be a finite number in SI units, got ${String(value)}`);
      }
      out[6 * i + j] = value;
    }
  }
  return out;
}

function describe(value: unknown): string {
  if (value === null || value === undefined) return String(value);
  if (typeof value === 'object' && 'length' in value) return `${(value as ArrayLike<unknown>).length} entries`;
  return typeof value;
}

/** Gauss–Jordan inverse of a row-major 6×6 matrix with partial pivoting; false when singular. */
function invert6(matrix: Float64Array, out: Float64Array): boolean {
  const n = 6;
  const a = Float64Array.from(matrix);
  out.fill(0);
  for (let i = 0; i < n; i++) out[7 * i] = 1;
  let scale = 0;
  for (let k = 0; k < 36; k++) scale = Math.max(scale, Math.abs(a[k]!));
  if (!(scale > 0)) return false;
  for (let col = 0; col < n; col++) {
    let pivot = col;
    for (let row = col + 1; row < n; row++) {
      if (Math.abs(a[6 * row + col]!) > Math.abs(a[6 * pivot + col]!)) pivot = row;
    }
    if (!(Math.abs(a[6 * pivot + col]!) > 1e-14 * scale)) return false;
    if (pivot !== col) {
      for (let j = 0; j < n; j++) {
        const t1 = a[6 * col + j]!;
        a[6 * col + j] = a[6 * pivot + j]!;
        a[6 * pivot + j] = t1;
        const t2 = out[6 * col + j]!;
        out[6 * col + j] = out[6 * pivot + j]!;
        out[6 * pivot + j] = t2;
      }
    }
    const d = a[6 * col + col]!;
    for (let j = 0; j < n; j++) {
      a[6 * col + j] = a[6 * col + j]! / d;
      out[6 * col + j] = out[6 * col + j]! / d;
    }
    for (let row = 0; row < n; row++) {
      if (row === col) continue;
      const f = a[6 * row + col]!;
      if (f === 0) continue;
      for (let j = 0; j < n; j++) {
        a[6 * row + j] = a[6 * row + j]! - f * a[6 * col + j]!;
        out[6 * row + j] = out[6 * row + j]! - f * out[6 * col + j]!;
      }
    }
  }
  return true;
}
