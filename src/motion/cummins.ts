/**
 * Time-domain motions of N bodies with radiation memory: the Cummins (1962) equation
 *
 *   (M + A∞) ẍ + ∫₀^t K(t − τ) ẋ(τ) dτ + (C + Cᴱ) x = F_exc(t) + F_loads(t, x, ẋ) − Bᴱ ẋ − b_q |ẋ| ẋ
 *
 * in the 6N DOFs of a {@link HydroDatabase} (linear, about each body origin, in the database's axes). The memory is
 * either the fitted state-space model of `fitRadiationStateSpace` (default: a few states per kernel entry, integrated
 * with the motions) or the direct convolution of the stored velocity history with the sampled kernels of
 * `radiationKernels`, truncated after `kernelDuration`. Wave excitation is first order at the mean position: for a
 * regular wave F = Re{A e^{iφ} X(ω, β) e^{iωt}}, for an irregular sea the same sum over the sea's own seeded components
 * (one direction each, so directional spreading is that of the drawn ocean), with X interpolated by the grid rule of
 * src/hydro/grid.ts (linear in ω and heading on (Re, Im), held beyond the tabulated periods) and phases relative to the wave at the earth origin (e^{+iωt}, CONVENTIONS.md). The excitation
 * is ramped up by ½(1 − cos(π t/T_ramp)) over `rampDuration` from sea time t = 0 (`waveRamp`, the ramp of the drift loads). `loads` add any force in the earth frame (moorings,
 * hawsers, fenders, drift). Integration: classical Runge–Kutta of order 4 with a fixed step; the pose at a time between
 * steps is a cubic Hermite interpolation. See docs/TIME_DOMAIN.md.
 */
import { VesselHydroError } from '../errors.js';
import type { ReadonlyMatrix } from '../math/matrix.js';
import { realLuFactor, realLuSolve } from '../math/linear.js';
import { phasorsInto, rotatePhasors } from '../math/phasor.js';
import type { HydroDatabase } from '../hydro/database.js';
import { dofName } from '../hydro/dofs.js';
import { TransferGrid } from '../hydro/grid.js';
import { waveRamp } from '../environment/ramp.js';
import type { WarningHandler } from '../warnings.js';
import { RegularWave } from '../environment/waves.js';
import { IrregularSea } from '../environment/irregular.js';
import type { BodyPlacement, MotionModel } from './model.js';
import { fitRadiationStateSpace, type RadiationFitOptions, type RadiationStateSpace } from './radiationFit.js';
import { radiationKernels, type RadiationKernels } from './radiationMemory.js';

/**
 * A load on the bodies: adds into `out` (6N) earth-axis forces [N] and moments about each body origin [N·m] for time
 * `t` [s], the earth-frame `pose` (6N, as {@link MotionModel.pose}) and earth-frame `velocity` (6N: rates of the pose,
 * m/s and rad/s). The shape of `MooringSystem.addForces`, extended to N bodies. Must not allocate.
 */
export type CumminsLoad = (t: number, pose: Float64Array, velocity: Float64Array, out: Float64Array) => void;

/** Options of {@link CumminsModel} (API.md). */
export interface CumminsModelOptions {
  /** Hydrodynamic coefficients of the N bodies (6N DOFs). */
  database: HydroDatabase;
  /** Rigid-body mass matrix M (6N×6N) about the body origins [kg, kg·m, kg·m²]. */
  mass: ReadonlyMatrix;
  /** External stiffness Cᴱ (6N×6N) [N/m, N/rad, N·m/m, N·m/rad], e.g. linearised moorings and hawsers; default zero. */
  externalStiffness?: ReadonlyMatrix;
  /** External linear damping Bᴱ (6N×6N) [N·s/m, N·m·s/rad …]; default zero. */
  externalDamping?: ReadonlyMatrix;
  /** Quadratic viscous damping b_q per DOF (6N) [N·s²/m², N·m·s²/rad²]: F = −b_q |ẋ| ẋ; default none. */
  quadraticDamping?: readonly number[];
  /** Radiation memory: `'state-space'` (default) or `'convolution'`. */
  memory?: 'state-space' | 'convolution';
  /** Waves: a regular wave or an irregular sea (the same object the ocean is drawn from); default calm water. */
  waves?: RegularWave | IrregularSea;
  /** Loads added at every evaluation (moorings, hawsers, fenders, drift). */
  loads?: readonly CumminsLoad[];
  /**
   * Ramp-up time of the wave excitation [s]: r(t) of `waveRamp`, from sea time t = 0 as the drift loads and
   * `regularWaveForces` ramp (not from the time of a `reset`); default 0 (no ramp).
   */
  rampDuration?: number;
  /** Fixed integration step [s]; default 0.05. */
  timeStep?: number;
  /** Options of the state-space fit (tolerance, order, A∞ source, non-passive entries). */
  fit?: RadiationFitOptions;
  /** A fitted radiation model of this database to reuse (e.g. across the runs of an operability study). */
  radiation?: RadiationStateSpace;
  /** Length of the convolution [s] (memory `'convolution'`); default 120 s. */
  kernelDuration?: number;
  /** Where the database frame sits in the earth frame (x, y, z and heading of its origin); default the earth origin. */
  placement?: BodyPlacement;
  /** Initial earth-frame pose and velocity (6N each); default at rest at the placement. */
  initialState?: { pose: ArrayLike<number>; velocity?: ArrayLike<number> };
  /** A state beyond these is a diverged run: translations [m] (default 10 000) and roll/pitch [rad] (default π/2). */
  divergenceLimits?: { translation?: number; rotation?: number };
  /** Receives `cummins.period-extrapolated` and `cummins.heading-gap` (once per model) for wave components off the database's grid. */
  onWarning?: WarningHandler;
}

function fail(field: string, message: string): never {
  throw new VesselHydroError('cummins.invalid-option', `CumminsModel: ${message}`, { field });
}

function readSquare(matrix: ReadonlyMatrix | undefined, n: number, field: string): Float64Array {
  const out = new Float64Array(n * n);
  if (matrix === undefined) return out;
  if (!Array.isArray(matrix) || matrix.length !== n) fail(field, `${field} must be a ${n}×${n} matrix (6 rows per body), got ${Array.isArray(matrix) ? `${matrix.length} rows` : typeof matrix}.`);
  for (let i = 0; i < n; i++) {
    const row = matrix[i];
    if (!row || row.length !== n) fail(`${field}[${i}]`, `${field}[${i}] must have ${n} entries, got ${row ? row.length : 'none'}.`);
    for (let j = 0; j < n; j++) {
      const value = row[j];
      if (typeof value !== 'number' || !Number.isFinite(value)) fail(`${field}[${i}][${j}]`, `${field}[${i}][${j}] must be a finite number in SI units, got ${String(value)}.`);
      out[i * n + j] = value;
    }
  }
  return out;
}

/**
 * N floating bodies in the time domain with radiation memory (module comment; docs/TIME_DOMAIN.md), implementing the
 * library's motion contract. `pose` is the earth-frame pose of each body origin (placement included), `velocity` its
 * rates. With no waves and an initial velocity it is a free decay from rest (memory starts empty).
 */
export class CumminsModel implements MotionModel {
  /** Number of bodies N. */
  readonly bodyCount: number;
  /** 6N. */
  readonly dofCount: number;
  /** Fixed integration step [s]. */
  readonly timeStep: number;
  /** The memory in use. */
  readonly memory: 'state-space' | 'convolution';
  /** The fitted radiation model (state-space memory), or null. */
  readonly radiation: RadiationStateSpace | null;
  /** The sampled kernels (convolution memory), or null. */
  readonly kernels: RadiationKernels | null;
  /** Earth-frame pose of every body origin at {@link time} (6N; m, rad). Updated in place. */
  readonly pose: Float64Array;
  /** Earth-frame velocity of every body origin at {@link time} (6N; m/s, rad/s). Updated in place. */
  readonly velocity: Float64Array;

  private readonly n: number;
  private readonly massInverse: Float64Array;
  private readonly stiffness: Float64Array;
  private readonly damping: Float64Array;
  private readonly quadratic: Float64Array | null;
  private readonly loads: readonly CumminsLoad[];
  private readonly rampDuration: number;
  private readonly names: string[];
  private readonly translationLimit: number;
  private readonly rotationLimit: number;
  // Placement of the database frame and body origins.
  private readonly originX: number;
  private readonly originY: number;
  private readonly originZ: number;
  private readonly heading: number;
  private readonly cosHeading: number;
  private readonly sinHeading: number;
  private readonly bodyOffsets: Float64Array;
  // State-space realisation: per state, its input DOF, output DOF, and coefficients.
  private readonly stateCount: number;
  private readonly modeKind: Uint8Array; // 0 real (one state), 1 pair (two states, on the first)
  private readonly modeInput: Int32Array;
  private readonly modeOutput: Int32Array;
  private readonly modePole: Float64Array; // re, im
  private readonly modeResidue: Float64Array; // re, im
  private readonly modeState: Int32Array;
  // Matrix-fit sections: per direction u (n values), weight λ, 2ζω₀, ω₀², first of its two states.
  private readonly directionVector: Float64Array;
  private readonly directionWeight: Float64Array;
  private readonly directionDamping: Float64Array;
  private readonly directionStiffness: Float64Array;
  private readonly directionState: Int32Array;
  // Convolution: kernel weights per kept entry and velocity history ring.
  private readonly convEntries: Int32Array;
  private readonly convKernel: Float64Array; // [entry * length + k]
  private readonly convLength: number;
  private readonly history: Float64Array; // ring of velocities, length convLength × n
  private historyHead = 0;
  private historyCount = 0;
  private readonly memoryPast0: Float64Array;
  private readonly memoryPast1: Float64Array;
  // Excitation.
  private readonly waveCount: number;
  private readonly waveOmega: Float64Array;
  private readonly waveRe: Float64Array; // [dof * count + i]
  private readonly waveIm: Float64Array;
  private readonly rampedCos: Float64Array; // ramp · cos ωᵢt of the excitation being summed
  private readonly rampedSin: Float64Array;
  private readonly phasorCos: Float64Array;
  private readonly phasorSin: Float64Array;
  private readonly halfCos: Float64Array;
  private readonly halfSin: Float64Array;
  private phasorIndex = NaN;
  private phasorRotations = 0;
  private readonly excitationCache: Float64Array[]; // three slots
  private readonly excitationIndex: Float64Array;
  // Integration state y = [x (n), v (n), z (stateCount)] at the grid time.
  private readonly y: Float64Array;
  private readonly yStart: Float64Array;
  private readonly k1: Float64Array;
  private readonly k2: Float64Array;
  private readonly k3: Float64Array;
  private readonly k4: Float64Array;
  private readonly stage: Float64Array;
  private readonly yNext: Float64Array;
  private readonly fNext: Float64Array;
  private readonly force: Float64Array;
  private readonly loadOut: Float64Array;
  private readonly loadPose: Float64Array;
  private readonly loadVelocity: Float64Array;
  private readonly xScratch: Float64Array;
  private readonly vScratch: Float64Array;
  private readonly initialX: Float64Array;
  private readonly initialV: Float64Array;
  private startTime = 0;
  private gridSteps = 0;
  private modelTime = 0;
  // Grid step whose trial step (advance to a time between grid points) left its end state in yNext, or −1: the next
  // step() from that grid point takes it instead of integrating the same step again.
  private trialGrid = -1;
  // Grid step whose k1 = f(y) is already known (f(yNext) of the trial step that ended there), or −1.
  private slopeGrid = -1;

  /** Builds the model: checks the options, fits (or takes) the radiation memory, prepares the excitation; see {@link CumminsModelOptions}. */
  constructor(options: CumminsModelOptions) {
    const db = options.database;
    if (!db || typeof db.dampingRowMajor !== 'function') fail('database', 'database must be a HydroDatabase (readWamit, readNemoh or solveBem).');
    const n = db.dofCount;
    this.n = n;
    this.dofCount = n;
    this.bodyCount = n / 6;
    const { timeStep = 0.05, rampDuration = 0, memory = 'state-space', kernelDuration = 120 } = options;
    if (!(timeStep > 0) || !Number.isFinite(timeStep)) fail('timeStep', `timeStep must be a positive number of seconds, got ${timeStep}.`);
    if (!(rampDuration >= 0) || !Number.isFinite(rampDuration)) fail('rampDuration', `rampDuration must be a finite number of seconds ≥ 0, got ${rampDuration}.`);
    if (memory !== 'state-space' && memory !== 'convolution') fail('memory', `memory must be 'state-space' or 'convolution', got '${String(memory)}'.`);
    this.timeStep = timeStep;
    this.rampDuration = rampDuration;
    this.memory = memory;
    this.loads = options.loads ?? [];
    for (let k = 0; k < this.loads.length; k++) if (typeof this.loads[k] !== 'function') fail(`loads[${k}]`, `loads[${k}] must be a function (t, pose, velocity, out) => void.`);
    this.names = db.bodies.map((body) => body.name);
    this.translationLimit = options.divergenceLimits?.translation ?? 1e4;
    this.rotationLimit = options.divergenceLimits?.rotation ?? Math.PI / 2;

    const mass = readSquare(options.mass, n, 'mass');
    if (options.mass === undefined) fail('mass', `mass must be given: the ${n}×${n} rigid-body mass matrix about the body origins.`);
    this.stiffness = readSquare(options.externalStiffness, n, 'externalStiffness');
    const restoring = db.restoringRowMajor();
    for (let k = 0; k < n * n; k++) this.stiffness[k] = this.stiffness[k]! + restoring[k]!;
    this.damping = readSquare(options.externalDamping, n, 'externalDamping');
    if (options.quadraticDamping !== undefined) {
      const q = options.quadraticDamping;
      if (!Array.isArray(q) || q.length !== n) fail('quadraticDamping', `quadraticDamping must hold ${n} values (one per DOF), got ${Array.isArray(q) ? q.length : typeof q}.`);
      for (let d = 0; d < n; d++) if (!(q[d]! >= 0) || !Number.isFinite(q[d]!)) fail(`quadraticDamping[${d}]`, `quadraticDamping[${d}] must be a finite number ≥ 0, got ${q[d]}.`);
      this.quadratic = Float64Array.from(q);
    } else this.quadratic = null;

    // Radiation memory.
    let infinity: Float64Array;
    if (memory === 'state-space') {
      const radiation = options.radiation ?? fitRadiationStateSpace(db, options.fit);
      if (radiation.dofCount !== n) fail('radiation', `radiation has ${radiation.dofCount} DOFs but the database ${n}.`);
      this.radiation = radiation;
      this.kernels = null;
      infinity = radiation.addedMassInfinity;
      const largest = radiation.maxPoleMagnitude;
      if (largest * timeStep > 2) fail('timeStep', `timeStep ${timeStep} s is too long for the fastest radiation pole (|p| = ${largest.toFixed(3)} 1/s); use at most ${(2 / largest).toFixed(3)} s.`);
    } else {
      this.radiation = null;
      const kernels = radiationKernels(db, { timeStep, duration: kernelDuration, ...(options.fit?.addedMassInfinity ? { addedMassInfinity: options.fit.addedMassInfinity } : {}) });
      this.kernels = kernels;
      infinity = kernels.addedMassInfinity;
    }
    const total = new Float64Array(n * n);
    for (let k = 0; k < n * n; k++) total[k] = mass[k]! + infinity[k]!;
    for (let d = 0; d < n; d++) if (!(total[d * n + d]! > 0)) fail(`mass[${d}][${d}]`, `M + A∞ has no positive inertia in ${this.dofLabel(d)} (${total[d * n + d]}); every DOF needs mass or inertia.`);
    this.massInverse = new Float64Array(n * n);
    const pivots = new Int32Array(n);
    try {
      realLuFactor(total, n, pivots);
    } catch (error) {
      throw new VesselHydroError('cummins.invalid-option', 'CumminsModel: M + A∞ is singular; check the mass matrix (every DOF needs inertia).', { field: 'mass', cause: error });
    }
    const unit = new Float64Array(n);
    const column = new Float64Array(n);
    for (let j = 0; j < n; j++) {
      unit.fill(0);
      unit[j] = 1;
      realLuSolve(total, n, pivots, unit, column);
      for (let i = 0; i < n; i++) this.massInverse[i * n + j] = column[i]!;
    }

    // State-space realisation.
    const entries = this.radiation?.entries ?? [];
    let modes = 0;
    let states = 0;
    for (const e of entries) {
      modes += e.realPoles.length + e.pairPoles.length / 2;
      states += e.order;
    }
    const sections = this.radiation?.sections ?? [];
    let directions = 0;
    for (const section of sections) directions += section.values.length;
    this.directionVector = new Float64Array(directions * n);
    this.directionWeight = new Float64Array(directions);
    this.directionDamping = new Float64Array(directions);
    this.directionStiffness = new Float64Array(directions);
    this.directionState = new Int32Array(directions);
    {
      let r = 0;
      for (const section of sections) {
        for (let k = 0; k < section.values.length; k++, r++) {
          this.directionVector.set(section.vectors.subarray(k * n, (k + 1) * n), r * n);
          this.directionWeight[r] = section.values[k]!;
          this.directionDamping[r] = 2 * section.dampingRatio * section.naturalFrequency;
          this.directionStiffness[r] = section.naturalFrequency * section.naturalFrequency;
          this.directionState[r] = states + 2 * r;
        }
      }
    }
    states += 2 * directions;
    this.stateCount = states;
    this.modeKind = new Uint8Array(modes);
    this.modeInput = new Int32Array(modes);
    this.modeOutput = new Int32Array(modes);
    this.modePole = new Float64Array(2 * modes);
    this.modeResidue = new Float64Array(2 * modes);
    this.modeState = new Int32Array(modes);
    let m = 0;
    let s = 0;
    for (const e of entries) {
      for (let k = 0; k < e.realPoles.length; k++, m++) {
        this.modeKind[m] = 0;
        this.modeInput[m] = e.col;
        this.modeOutput[m] = e.row;
        this.modePole[2 * m] = e.realPoles[k]!;
        this.modeResidue[2 * m] = e.realResidues[k]!;
        this.modeState[m] = s;
        s += 1;
      }
      for (let k = 0; k < e.pairPoles.length; k += 2, m++) {
        this.modeKind[m] = 1;
        this.modeInput[m] = e.col;
        this.modeOutput[m] = e.row;
        this.modePole[2 * m] = e.pairPoles[k]!;
        this.modePole[2 * m + 1] = e.pairPoles[k + 1]!;
        this.modeResidue[2 * m] = e.pairResidues[k]!;
        this.modeResidue[2 * m + 1] = e.pairResidues[k + 1]!;
        this.modeState[m] = s;
        s += 2;
      }
    }

    // Convolution: trapezoidal weights h·K_k (half at both ends), entries with a non-zero kernel.
    if (this.kernels) {
      const kernels = this.kernels;
      const length = kernels.times.length;
      // Entries whose kernel stays below 10⁻⁶ of the geometric mean of their diagonal kernels are left out (round-off of symmetry).
      const largest = new Float64Array(n * n);
      for (let k = 0; k < length; k++) for (let e = 0; e < n * n; e++) largest[e] = Math.max(largest[e]!, Math.abs(kernels.values[k * n * n + e]!));
      const kept: number[] = [];
      for (let e = 0; e < n * n; e++) {
        const i = (e / n) | 0;
        const j = e - i * n;
        if (largest[e]! > 1e-6 * Math.sqrt(largest[i * n + i]! * largest[j * n + j]!)) kept.push(e);
      }
      this.convEntries = Int32Array.from(kept);
      this.convLength = length;
      this.convKernel = new Float64Array(kept.length * length);
      for (let q = 0; q < kept.length; q++) {
        for (let k = 0; k < length; k++) {
          const weight = k === 0 || k === length - 1 ? 0.5 : 1;
          this.convKernel[q * length + k] = weight * timeStep * kernels.values[k * n * n + kept[q]!]!;
        }
      }
      this.history = new Float64Array(length * n);
    } else {
      this.convEntries = new Int32Array(0);
      this.convLength = 0;
      this.convKernel = new Float64Array(0);
      this.history = new Float64Array(0);
    }
    this.memoryPast0 = new Float64Array(n);
    this.memoryPast1 = new Float64Array(n);

    // Placement.
    const placement = options.placement ?? {};
    this.originX = placement.x ?? 0;
    this.originY = placement.y ?? 0;
    this.originZ = placement.z ?? 0;
    this.heading = placement.heading ?? 0;
    for (const [key, value] of Object.entries({ x: this.originX, y: this.originY, z: this.originZ, heading: this.heading })) if (!Number.isFinite(value)) fail(`placement.${key}`, `placement.${key} must be finite, got ${value}.`);
    this.cosHeading = Math.cos(this.heading);
    this.sinHeading = Math.sin(this.heading);
    // Each body's origin in the database frame (where its DOFs are taken about): the database's bodies.
    this.bodyOffsets = Float64Array.from(db.bodies.flatMap((body) => body.origin));

    // Excitation: one complex coefficient per component and DOF.
    const waves = options.waves;
    const components: { omega: number; amplitude: number; direction: number; phase: number; k: number }[] = [];
    if (waves instanceof RegularWave) components.push({ omega: waves.omega, amplitude: waves.amplitude, direction: waves.heading, phase: waves.phase, k: waves.k });
    else if (waves instanceof IrregularSea) {
      for (let i = 0; i < waves.count; i++) components.push({ omega: waves.omega[i]!, amplitude: waves.amplitude[i]!, direction: waves.direction[i]!, phase: waves.phase[i]!, k: waves.waveNumber[i]! });
    } else if (waves !== undefined) fail('waves', 'waves must be a RegularWave or an IrregularSea.');
    const count = components.length;
    this.waveCount = count;
    this.waveOmega = new Float64Array(count);
    this.waveRe = new Float64Array(n * count);
    this.waveIm = new Float64Array(n * count);
    const x = new Float64Array(2 * n);
    // X(ω, β) by the grid's one rule (src/hydro/grid.ts): linear in ω and heading, held beyond the periods (warned once).
    const grid = new TransferGrid(db, { owner: 'CumminsModel', code: 'cummins', quantity: 'excitation', ...(options.onWarning && { onWarning: options.onWarning }) });
    const excitation = db.excitationInterleaved();
    for (let i = 0; i < count; i++) {
      const c = components[i]!;
      this.waveOmega[i] = c.omega;
      // Wave at the database origin, e^{i(φ − k(x0 cos β + y0 sin β))}, heading relative to the database axes.
      const phase = c.phase - c.k * (this.originX * Math.cos(c.direction) + this.originY * Math.sin(c.direction));
      const ar = c.amplitude * Math.cos(phase);
      const ai = c.amplitude * Math.sin(phase);
      grid.interpolateInto(excitation, c.omega, c.direction - this.heading, x);
      for (let d = 0; d < n; d++) {
        this.waveRe[d * count + i] = ar * x[2 * d]! - ai * x[2 * d + 1]!;
        this.waveIm[d * count + i] = ar * x[2 * d + 1]! + ai * x[2 * d]!;
      }
    }
    this.rampedCos = new Float64Array(count);
    this.rampedSin = new Float64Array(count);
    this.phasorCos = new Float64Array(count);
    this.phasorSin = new Float64Array(count);
    this.halfCos = new Float64Array(count);
    this.halfSin = new Float64Array(count);
    phasorsInto(this.waveOmega, 0.5 * timeStep, null, this.halfCos, this.halfSin);
    this.excitationCache = [new Float64Array(n), new Float64Array(n), new Float64Array(n)];
    this.excitationIndex = new Float64Array([NaN, NaN, NaN]);

    const size = 2 * n + states;
    this.y = new Float64Array(size);
    this.yStart = new Float64Array(size);
    this.k1 = new Float64Array(size);
    this.k2 = new Float64Array(size);
    this.k3 = new Float64Array(size);
    this.k4 = new Float64Array(size);
    this.stage = new Float64Array(size);
    this.yNext = new Float64Array(size);
    this.fNext = new Float64Array(size);
    this.force = new Float64Array(n);
    this.loadOut = new Float64Array(n);
    this.loadPose = new Float64Array(n);
    this.loadVelocity = new Float64Array(n);
    this.xScratch = new Float64Array(n);
    this.vScratch = new Float64Array(n);
    this.pose = new Float64Array(n);
    this.velocity = new Float64Array(n);
    this.initialX = new Float64Array(n);
    this.initialV = new Float64Array(n);
    if (options.initialState) this.readState(options.initialState, 'initialState');
    this.restart(0);
  }

  /** Model time [s]. */
  get time(): number {
    return this.modelTime;
  }

  /**
   * Sets the earth-frame pose and velocity (6N each; velocity default zero) at the current time; the radiation memory
   * starts empty there, and this state becomes the one {@link reset} returns to.
   * @throws VesselHydroError `cummins.invalid-state` for a wrong length or a non-finite value
   */
  setState(state: { pose: ArrayLike<number>; velocity?: ArrayLike<number> }): void {
    this.readState(state, 'setState');
    this.restart(this.modelTime);
  }

  /** Back to the initial state at time `startTime` [s] (default 0), memory empty, ramp restarting. */
  reset(startTime = 0): void {
    if (!Number.isFinite(startTime)) throw new VesselHydroError('motion.invalid-time', `CumminsModel.reset: startTime must be a finite number of seconds, got ${startTime}`, { field: 'startTime' });
    this.restart(startTime);
  }

  /**
   * Advances the model by `dt` ≥ 0 seconds in fixed steps of {@link timeStep}; a time between steps is interpolated
   * (the next call continues from the last full step).
   * @throws VesselHydroError `cummins.diverged` naming the time and the DOF when the state becomes non-finite or exceeds
   *   the divergence limits (the model keeps the last good step); `motion.invalid-step` for a bad dt
   */
  advance(dt: number): void {
    if (!(dt >= 0) || !Number.isFinite(dt)) throw new VesselHydroError('motion.invalid-step', `CumminsModel.advance: dt must be a finite number of seconds ≥ 0, got ${dt}`, { field: 'dt' });
    if (dt === 0) return;
    const h = this.timeStep;
    const target = this.modelTime + dt;
    const eps = 1e-9 * h;
    try {
      while (this.gridTime() + h <= target + eps) this.step();
    } catch (error) {
      // Stop at the last good step (its state is valid), then report.
      this.modelTime = this.gridTime();
      this.output(this.y, null, 0);
      throw error;
    }
    this.modelTime = target;
    const t0 = this.gridTime();
    if (target - t0 <= eps) {
      this.output(this.y, null, 0);
      return;
    }
    // Between grid points: a trial step and a cubic Hermite interpolation of x (slopes v) and v (slopes a).
    this.trialStep();
    this.output(this.y, this.yNext, (target - t0) / h);
  }

  private gridTime(): number {
    return this.startTime + this.gridSteps * this.timeStep;
  }

  private dofLabel(d: number): string {
    return `${this.names[Math.floor(d / 6)]!} ${dofName(d)}`;
  }

  private readState(state: { pose: ArrayLike<number>; velocity?: ArrayLike<number> }, where: string): void {
    const n = this.n;
    const { pose, velocity } = state;
    for (const [name, values] of [['pose', pose], ['velocity', velocity]] as const) {
      if (values === undefined && name === 'velocity') continue;
      if (!values || values.length !== n) throw new VesselHydroError('cummins.invalid-state', `CumminsModel.${where}: ${name} must hold ${n} values (6 per body, earth frame), got ${values ? values.length : 'none'}.`, { field: `${where}.${name}` });
      for (let d = 0; d < n; d++) if (!Number.isFinite(values[d]!)) throw new VesselHydroError('cummins.invalid-state', `CumminsModel.${where}: ${name}[${d}] must be finite, got ${values[d]}.`, { field: `${where}.${name}[${d}]` });
    }
    const c = this.cosHeading;
    const s = this.sinHeading;
    for (let b = 0; b < this.bodyCount; b++) {
      const o = 6 * b;
      const ex = pose[o]! - this.originX;
      const ey = pose[o + 1]! - this.originY;
      this.initialX[o] = c * ex + s * ey - this.bodyOffsets[3 * b]!;
      this.initialX[o + 1] = -s * ex + c * ey - this.bodyOffsets[3 * b + 1]!;
      this.initialX[o + 2] = pose[o + 2]! - this.originZ - this.bodyOffsets[3 * b + 2]!;
      this.initialX[o + 3] = pose[o + 3]!;
      this.initialX[o + 4] = pose[o + 4]!;
      this.initialX[o + 5] = pose[o + 5]! - this.heading;
      const v = velocity ?? null;
      const vx = v ? v[o]! : 0;
      const vy = v ? v[o + 1]! : 0;
      this.initialV[o] = c * vx + s * vy;
      this.initialV[o + 1] = -s * vx + c * vy;
      for (let k = 2; k < 6; k++) this.initialV[o + k] = v ? v[o + k]! : 0;
    }
  }

  private restart(time: number): void {
    const n = this.n;
    this.y.fill(0);
    this.y.set(this.initialX, 0);
    this.y.set(this.initialV, n);
    this.startTime = time;
    this.modelTime = time;
    this.gridSteps = 0;
    this.history.fill(0);
    this.historyHead = 0;
    this.historyCount = 0;
    this.memoryPast0.fill(0);
    this.memoryPast1.fill(0);
    this.phasorIndex = NaN;
    this.excitationIndex.fill(NaN);
    this.trialGrid = -1;
    this.slopeGrid = -1;
    this.output(this.y, null, 0);
  }

  /** Writes pose and velocity (earth frame) from y, or from y and yNext interpolated at fraction θ of the step. */
  private output(y: Float64Array, next: Float64Array | null, theta: number): void {
    const n = this.n;
    const x = this.xScratch;
    const v = this.vScratch;
    if (next === null) {
      for (let d = 0; d < n; d++) {
        x[d] = y[d]!;
        v[d] = y[n + d]!;
      }
    } else {
      const h = this.timeStep;
      const t = theta;
      const h00 = 2 * t * t * t - 3 * t * t + 1;
      const h10 = t * t * t - 2 * t * t + t;
      const h01 = -2 * t * t * t + 3 * t * t;
      const h11 = t * t * t - t * t;
      // Slopes: k1 holds f(y) of the last trial step start, fNext f(yNext).
      for (let d = 0; d < n; d++) {
        x[d] = h00 * y[d]! + h10 * h * y[n + d]! + h01 * next[d]! + h11 * h * next[n + d]!;
        v[d] = h00 * y[n + d]! + h10 * h * this.k1[n + d]! + h01 * next[n + d]! + h11 * h * this.fNext[n + d]!;
      }
    }
    this.toEarth(x, v, this.pose, this.velocity);
  }

  /** DOF motions and rates (database axes) → earth-frame poses and rates of the body origins. */
  private toEarth(x: Float64Array, v: Float64Array, pose: Float64Array, velocity: Float64Array): void {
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

  /** Wave excitation (ramped) at half-step index `index` (time = grid start + index·h/2) into a cache slot. */
  private excitation(index: number): Float64Array {
    const slot = index % 3;
    const out = this.excitationCache[slot]!;
    if (this.excitationIndex[slot] === index) return out;
    this.excitationIndex[slot] = index;
    const n = this.n;
    const count = this.waveCount;
    const t = this.startTime + 0.5 * index * this.timeStep;
    if (count === 0) {
      out.fill(0);
      return out;
    }
    // e^{iω t} by rotation from the previous half step (re-anchored every 64 rotations), else exact.
    const pc = this.phasorCos;
    const ps = this.phasorSin;
    if (index === this.phasorIndex + 1 && this.phasorRotations < 64) {
      rotatePhasors(this.halfCos, this.halfSin, pc, ps);
      this.phasorRotations++;
    } else if (index !== this.phasorIndex) {
      phasorsInto(this.waveOmega, t, null, pc, ps);
      this.phasorRotations = 0;
    }
    this.phasorIndex = index;
    const ramp = waveRamp(t, this.rampDuration);
    // Coefficients are stored DOF-major ([d·count + i]): each DOF's sum runs over contiguous components in a local.
    const re = this.waveRe;
    const im = this.waveIm;
    const rc = this.rampedCos;
    const rs = this.rampedSin;
    for (let i = 0; i < count; i++) {
      rc[i] = ramp * pc[i]!;
      rs[i] = ramp * ps[i]!;
    }
    for (let d = 0; d < n; d++) {
      const base = d * count;
      let sum = 0;
      for (let i = 0; i < count; i++) sum = sum + re[base + i]! * rc[i]! - im[base + i]! * rs[i]!;
      out[d] = sum;
    }
    return out;
  }

  /**
   * Convolution memory, history part at the grid start (H0: velocities at t_n − k h, k ≥ 1) and one step later (H1:
   * t_n + h − k h, k ≥ 1, which uses v_n); a stage at θ uses (1 − θ)H0 + θH1 plus ½ h K(0) v_stage.
   */
  private convolutionHistory(): void {
    const n = this.n;
    const length = this.convLength;
    this.memoryPast0.set(this.memoryPast1);
    this.memoryPast1.fill(0);
    // Push v_n into the ring: position historyHead holds the newest.
    this.historyHead = (this.historyHead + 1) % length;
    for (let d = 0; d < n; d++) this.history[this.historyHead * n + d] = this.y[n + d]!;
    this.historyCount = Math.min(this.historyCount + 1, length);
    const entries = this.convEntries;
    const kernel = this.convKernel;
    const history = this.history;
    const head = this.historyHead;
    const available = Math.min(this.historyCount, length - 1);
    const past = this.memoryPast1;
    for (let q = 0; q < entries.length; q++) {
      const e = entries[q]!;
      const i = (e / n) | 0;
      const j = e - i * n;
      const base = q * length;
      let sum = 0;
      // H1 = Σ_{k≥1} w_k K_k v_{n+1−k}: k = 1 is v_n at the head, k runs back through the ring in two straight pieces.
      const first = Math.min(available, head + 1); // k = 1 … first: slots head … head − first + 1
      for (let k = 1; k <= first; k++) sum += kernel[base + k]! * history[(head - k + 1) * n + j]!;
      for (let k = first + 1; k <= available; k++) sum += kernel[base + k]! * history[(head - k + 1 + length) * n + j]!;
      past[i] = past[i]! + sum;
    }
  }

  /** dy/dt at grid fraction θ of the current step for state y, with excitation `excitation`. */
  private derivative(theta: number, y: Float64Array, excitation: Float64Array, out: Float64Array): void {
    const n = this.n;
    const force = this.force;
    // start + (steps + θ)·h: the end of a step (θ = 1) is bitwise the next step's start, so loads that cache on t hit.
    const t = this.startTime + (this.gridSteps + theta) * this.timeStep;
    for (let d = 0; d < n; d++) force[d] = excitation[d]!;
    if (this.loads.length > 0) {
      const xs = this.xScratch;
      const vs = this.vScratch;
      for (let d = 0; d < n; d++) {
        xs[d] = y[d]!;
        vs[d] = y[n + d]!;
      }
      this.toEarth(xs, vs, this.loadPose, this.loadVelocity);
      const loadOut = this.loadOut;
      loadOut.fill(0);
      for (const load of this.loads) load(t, this.loadPose, this.loadVelocity, loadOut);
      const c = this.cosHeading;
      const s = this.sinHeading;
      for (let b = 0; b < this.bodyCount; b++) {
        const o = 6 * b;
        force[o] = force[o]! + c * loadOut[o]! + s * loadOut[o + 1]!;
        force[o + 1] = force[o + 1]! - s * loadOut[o]! + c * loadOut[o + 1]!;
        force[o + 2] = force[o + 2]! + loadOut[o + 2]!;
        force[o + 3] = force[o + 3]! + c * loadOut[o + 3]! + s * loadOut[o + 4]!;
        force[o + 4] = force[o + 4]! - s * loadOut[o + 3]! + c * loadOut[o + 4]!;
        force[o + 5] = force[o + 5]! + loadOut[o + 5]!;
      }
    }
    const C = this.stiffness;
    const B = this.damping;
    for (let i = 0; i < n; i++) {
      let sum = force[i]!;
      const row = i * n;
      for (let j = 0; j < n; j++) sum -= C[row + j]! * y[j]! + B[row + j]! * y[n + j]!;
      force[i] = sum;
    }
    if (this.quadratic) for (let d = 0; d < n; d++) force[d] = force[d]! - this.quadratic[d]! * Math.abs(y[n + d]!) * y[n + d]!;
    // Radiation memory.
    const states = 2 * n;
    const modes = this.modeKind.length;
    const kind = this.modeKind;
    const stateOf = this.modeState;
    const inputOf = this.modeInput;
    const outputOf = this.modeOutput;
    const pole = this.modePole;
    const residue = this.modeResidue;
    for (let m = 0; m < modes; m++) {
      const sIndex = states + stateOf[m]!;
      const input = y[n + inputOf[m]!]!;
      const pr = pole[2 * m]!;
      const rr = residue[2 * m]!;
      const target = outputOf[m]!;
      if (kind[m] === 0) {
        const z = y[sIndex]!;
        out[sIndex] = pr * z + input;
        force[target] = force[target]! - rr * z;
      } else {
        const pi = pole[2 * m + 1]!;
        const ri = residue[2 * m + 1]!;
        const zr = y[sIndex]!;
        const zi = y[sIndex + 1]!;
        out[sIndex] = pr * zr - pi * zi + input;
        out[sIndex + 1] = pi * zr + pr * zi;
        force[target] = force[target]! - 2 * (rr * zr - ri * zi);
      }
    }
    // Sections of the matrix fit: u = vᵀẋ drives z̈ + 2ζω₀ż + ω₀²z = u; the force is λ v ż (h(s) = s/(s² + 2ζω₀s + ω₀²)).
    const directions = this.directionWeight.length;
    if (directions > 0) {
      const vector = this.directionVector;
      for (let r = 0; r < directions; r++) {
        const sIndex = states + this.directionState[r]!;
        const base = r * n;
        let input = 0;
        for (let j = 0; j < n; j++) input += vector[base + j]! * y[n + j]!;
        const z = y[sIndex]!;
        const rate = y[sIndex + 1]!;
        out[sIndex] = rate;
        out[sIndex + 1] = input - this.directionDamping[r]! * rate - this.directionStiffness[r]! * z;
        const scaled = this.directionWeight[r]! * rate;
        for (let i = 0; i < n; i++) force[i] = force[i]! - scaled * vector[base + i]!;
      }
    }
    if (this.convLength > 0) {
      const length = this.convLength;
      for (let d = 0; d < n; d++) force[d] = force[d]! - ((1 - theta) * this.memoryPast0[d]! + theta * this.memoryPast1[d]!);
      for (let q = 0; q < this.convEntries.length; q++) {
        const e = this.convEntries[q]!;
        const i = (e / n) | 0;
        force[i] = force[i]! - this.convKernel[q * length]! * y[n + e - i * n]!;
      }
    }
    const Minv = this.massInverse;
    for (let i = 0; i < n; i++) {
      out[i] = y[n + i]!;
      let sum = 0;
      const row = i * n;
      for (let j = 0; j < n; j++) sum += Minv[row + j]! * force[j]!;
      out[n + i] = sum;
    }
  }

  /** One RK4 step from y into `into` (k1 … k4 filled). */
  private rungeKutta(into: Float64Array): void {
    const y = this.y;
    const size = y.length;
    const h = this.timeStep;
    const base = 2 * this.gridSteps;
    const e0 = this.excitation(base);
    const eHalf = this.excitation(base + 1);
    const e1 = this.excitation(base + 2);
    const { k1, k2, k3, k4, stage } = this;
    if (this.slopeGrid === this.gridSteps) k1.set(this.fNext);
    else this.derivative(0, y, e0, k1);
    for (let k = 0; k < size; k++) stage[k] = y[k]! + 0.5 * h * k1[k]!;
    this.derivative(0.5, stage, eHalf, k2);
    for (let k = 0; k < size; k++) stage[k] = y[k]! + 0.5 * h * k2[k]!;
    this.derivative(0.5, stage, eHalf, k3);
    for (let k = 0; k < size; k++) stage[k] = y[k]! + h * k3[k]!;
    this.derivative(1, stage, e1, k4);
    const sixth = h / 6;
    for (let k = 0; k < size; k++) into[k] = y[k]! + sixth * (k1[k]! + 2 * k2[k]! + 2 * k3[k]! + k4[k]!);
  }

  private step(): void {
    if (this.convLength > 0) this.convolutionHistory();
    this.yStart.set(this.y);
    // A trial step from this grid point already integrated it (same state, excitation and memory): take its result,
    // and its f(yNext) is the next step's first slope.
    const fromTrial = this.trialGrid === this.gridSteps;
    if (!fromTrial) this.rungeKutta(this.yNext);
    this.trialGrid = -1;
    this.checkDivergence(this.yNext, this.gridTime() + this.timeStep);
    this.y.set(this.yNext);
    this.gridSteps++;
    this.slopeGrid = fromTrial ? this.gridSteps : -1;
  }

  /** The next step without committing it (for interpolation); fNext = f(yNext). */
  private trialStep(): void {
    // The history update belongs to the step: done for the trial, undone after it.
    if (this.convLength > 0) this.convolutionHistory();
    this.rungeKutta(this.yNext);
    this.trialGrid = this.gridSteps;
    const e1 = this.excitation(2 * this.gridSteps + 2);
    // f(yNext) with the memory of the end of the step (θ = 1).
    this.derivative(1, this.yNext, e1, this.fNext);
    // k1 = f(y) from rungeKutta is the other Hermite slope.
    if (this.convLength > 0) this.undoConvolutionHistory();
  }

  /** Reverts the last {@link convolutionHistory} push (after a trial step). */
  private undoConvolutionHistory(): void {
    const length = this.convLength;
    this.historyHead = (this.historyHead - 1 + length) % length;
    this.historyCount = Math.max(0, this.historyCount - 1);
    this.memoryPast1.set(this.memoryPast0);
    // memoryPast0 of the previous step is recomputed at the next real step from the ring, so it need not be restored exactly.
  }

  private checkDivergence(y: Float64Array, time: number): void {
    const n = this.n;
    for (let d = 0; d < n; d++) {
      const value = y[d]!;
      const rate = y[n + d]!;
      const dof = d % 6;
      const limit = dof < 3 ? this.translationLimit : dof < 5 ? this.rotationLimit : Infinity;
      if (!Number.isFinite(value) || !Number.isFinite(rate) || Math.abs(value) > limit) {
        const unit = dof < 3 ? 'm' : 'rad';
        throw new VesselHydroError('cummins.diverged', `CumminsModel: the run diverged at t = ${time.toFixed(2)} s in ${this.dofLabel(d)} (${Number.isFinite(value) ? `${value.toExponential(3)} ${unit}, limit ${limit} ${unit}` : `value ${value}`}); the model keeps the last good state at t = ${this.gridTime().toFixed(2)} s. Reduce timeStep, check the loads and stiffness, or add damping.`, { field: `state[${d}]` });
      }
    }
  }
}
