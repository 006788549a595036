/**
 * Second-order wave drift from a database's mean drift coefficients D(ω, β) (WAMIT `.8`/`.9`, or the panel-method
 * solver): mean drift in an irregular sea, slow drift by Newman's approximation, and the frequency-domain
 * statistics that check them.
 *
 * - Mean drift of a sea spectrum S(ω) with spreading G(θ): F̄ = 2 ∫∫ S(ω) G(β − β₀) D(ω, β) dβ dω (the drift
 *   of a regular wave of amplitude A is A² D). For the components of an `IrregularSea` (amplitudes Aᵢ) it is
 *   Σ Aᵢ² D(ωᵢ, βᵢ), the same integral discretised.
 * - Slow drift (Newman 1974): the difference-frequency force F(t) = Σᵢ Σⱼ AᵢAⱼ Tᵢⱼ cos(ψᵢ − ψⱼ), ψᵢ = ωᵢ t + φᵢ,
 *   with the off-diagonal quadratic transfer function taken from the diagonal, Tᵢⱼ = ½(Dᵢ + Dⱼ). Then
 *   F(t) = Re[(Σ Aᵢ Dᵢ e^{iψᵢ})(Σ Aⱼ e^{−iψⱼ})], evaluated in O(N) per call; its mean is Σ Aᵢ² Dᵢ.
 *   The phases are those of the incident wave at the earth origin (the database's phase reference), the same
 *   seeded phases as the drawn ocean and the first-order loads.
 * - Spectrum of that force (one-sided): S_F(μ) = 8 ∫ S(ω) S(ω + μ) T(ω, ω + μ)² dω (Pinkster 1980; Faltinsen 1990,
 *   Sea Loads on Ships and Offshore Structures, ch. 5), and a slowly varying response x of a DOF with mass m,
 *   damping b and stiffness k has σ_x² = ∫ S_F(μ) / ((k − m μ²)² + (b μ)²) dμ.
 *
 * D between grid points: the grid's one rule (src/hydro/grid.ts): linear in ω and in β, headings periodic in 2π
 * (a direction in a wide gap of a partial grid is interpolated across it, with a `drift.heading-gap` warning), the
 * last value held above the highest tabulated ω (`drift.period-extrapolated`); below the lowest it falls linearly
 * to 0 at ω = 0 (drift vanishes in long waves). Loads are those of the mean position (the body's yaw does not turn
 * the coefficients).
 */
import { VesselHydroError } from '../errors.js';
import type { WarningHandler } from '../warnings.js';
import type { HydroDatabase, MeanDriftData } from './database.js';
import { TransferGrid } from './grid.js';
import { waveRamp } from '../environment/ramp.js';
import { phasorsInto, rotatePhasors } from '../math/phasor.js';
import type { IrregularSea } from '../environment/irregular.js';
import type { DirectionalSpreading, WaveSpectrum } from '../environment/spectra.js';

/** Calls of {@link DriftLoads} phases by rotation before the next exact evaluation. */
const MAX_ROTATIONS = 64;
/** Relative time round-off within which a call counts as the next rotated time (8 ε). */
const TIME_SLACK = 8 * Number.EPSILON;

/** Typed error of the drift loads (`drift.*` codes). */
export class DriftError extends VesselHydroError {
  /** Error name, `DriftError`. */
  override readonly name = 'DriftError';
}

/** The drift data of `database`, or DriftError `drift.no-coefficients`. */
function driftData(database: HydroDatabase): MeanDriftData {
  const drift = database.meanDriftData;
  if (drift === null) throw new DriftError('drift.no-coefficients', 'the database has no mean drift coefficients; read a WAMIT .8 or .9 file with readWamit, or solve with meanDrift: true.', { field: 'database' });
  return drift;
}

/** The interpolation grid of a database's drift coefficients (vanishing at ω = 0), warnings to `onWarning`. */
function driftGrid(database: HydroDatabase, owner: string, onWarning: WarningHandler | undefined): TransferGrid {
  return new TransferGrid(database, { owner, code: 'drift', quantity: 'mean drift', zeroFrequency: 'zero', ...(onWarning && { onWarning }) });
}

/**
 * D(ω, β) of every DOF of a database by linear interpolation (see the module comment; no warnings: use
 * {@link DriftLoads} or the spectrum functions with `onWarning` to be told of extrapolation), into `out` (6N).
 * @throws DriftError `drift.no-coefficients` for a database without mean drift
 */
export function meanDriftCoefficients(database: HydroDatabase, omega: number, heading: number, out: Float64Array = new Float64Array(database.dofCount)): Float64Array {
  return driftGrid(database, 'meanDriftCoefficients', undefined).interpolateInto(driftData(database).values, omega, heading, out);
}

/** Options of {@link DriftLoads}. */
export interface DriftLoadsOptions {
  /** Database with mean drift coefficients (6N DOFs). */
  database: HydroDatabase;
  /** The sea: its seeded components (the same as the drawn ocean and the first-order loads). */
  sea: IrregularSea;
  /** `'newman'` (default): mean plus slowly varying drift by Newman's approximation; `'mean'`: the constant mean only. */
  model?: 'newman' | 'mean';
  /** Ramp-up [s]: the loads grow as r(t)² with the wave ramp r of `waveRamp` (from sea time 0); default 0 (none). */
  rampDuration?: number;
  /** Receives `drift.period-extrapolated` and `drift.heading-gap` (once each) for components off the database's grid. */
  onWarning?: WarningHandler;
}

/**
 * Second-order drift loads of an irregular sea as a time-domain `loads(t, pose, velocity, out)` callback: adds the
 * mean drift Σ Aᵢ² Dᵢ, or with `model: 'newman'` the slowly varying Newman force whose mean that is, into `out`
 * (6N: forces [N], moments about each body origin [N·m]; directions as the database's DOFs). Allocates nothing per call.
 */
export class DriftLoads {
  /** Number of DOFs 6N. */
  readonly dofCount: number;
  /** The mean drift of the sea Σ Aᵢ² D(ωᵢ, βᵢ) per DOF [N, N·m]. */
  readonly mean: Float64Array;
  /** The drift loads of the last `loads` call [N, N·m] (6N). */
  readonly current: Float64Array;
  private readonly model: 'newman' | 'mean';
  private readonly rampDuration: number;
  private readonly count: number;
  private readonly omega: Float64Array;
  private readonly phase: Float64Array;
  private readonly amplitude: Float64Array;
  /** Aᵢ D_k(ωᵢ, βᵢ), row-major per active DOF. */
  private readonly weighted: Float64Array;
  private readonly active: Int32Array;
  // cos ψᵢ and sin ψᵢ, ψᵢ = ωᵢ t + φᵢ, at phaseTime: exact at anchorTime, then rotated by the learnt time step
  // (stepDelta, rotations cos ωᵢδ and sin ωᵢδ) for up to MAX_ROTATIONS calls at anchorTime + kδ.
  private readonly cos: Float64Array;
  private readonly sin: Float64Array;
  private readonly stepCos: Float64Array;
  private readonly stepSin: Float64Array;
  private phaseTime = NaN;
  private anchorTime = NaN;
  private rotations = 0;
  private stepDelta = 0;
  private candidateDelta = NaN;

  /** Tabulates D at the sea's components; throws DriftError for a database without drift. */
  constructor(options: Readonly<DriftLoadsOptions>) {
    const { database, sea } = options;
    this.model = options.model ?? 'newman';
    if (this.model !== 'newman' && this.model !== 'mean') throw new DriftError('drift.invalid-option', `DriftLoads model must be 'newman' or 'mean', got '${String(this.model)}'.`, { field: 'model' });
    this.rampDuration = options.rampDuration ?? 0;
    if (!(this.rampDuration >= 0) || !Number.isFinite(this.rampDuration)) throw new DriftError('drift.invalid-option', `DriftLoads rampDuration must be a finite duration ≥ 0 s, got ${this.rampDuration}.`, { field: 'rampDuration' });
    const n = database.dofCount;
    this.dofCount = n;
    this.count = sea.count;
    this.omega = sea.omega;
    this.phase = sea.phase;
    this.amplitude = sea.amplitude;
    this.mean = new Float64Array(n);
    this.current = new Float64Array(n);
    const d = new Float64Array(n);
    const all = new Float64Array(sea.count * n);
    const values = driftData(database).values;
    const grid = driftGrid(database, 'DriftLoads', options.onWarning);
    for (let i = 0; i < sea.count; i++) {
      grid.interpolateInto(values, sea.omega[i]!, sea.direction[i]!, d);
      const a = sea.amplitude[i]!;
      for (let k = 0; k < n; k++) {
        all[i * n + k] = a * d[k]!;
        this.mean[k] = this.mean[k]! + a * a * d[k]!;
      }
    }
    const active: number[] = [];
    for (let k = 0; k < n; k++) {
      let any = false;
      for (let i = 0; i < sea.count && !any; i++) any = all[i * n + k] !== 0;
      if (any) active.push(k);
    }
    this.active = Int32Array.from(active);
    this.weighted = new Float64Array(active.length * sea.count);
    active.forEach((k, j) => {
      for (let i = 0; i < sea.count; i++) this.weighted[j * sea.count + i] = all[i * n + k]!;
    });
    this.cos = new Float64Array(sea.count);
    this.sin = new Float64Array(sea.count);
    this.stepCos = new Float64Array(sea.count);
    this.stepSin = new Float64Array(sea.count);
  }

  /** Adds the drift loads at time `t` [s] into `out` (6N); `pose` and `velocity` are not used (mean position). */
  readonly addLoads = (t: number, _pose: ArrayLike<number>, _velocity: ArrayLike<number>, out: Float64Array | number[]): void => {
    this.evaluate(t);
    for (let j = 0; j < this.active.length; j++) {
      const k = this.active[j]!;
      out[k] = out[k]! + this.current[k]!;
    }
  };

  /** Drift loads at time `t` [s] into {@link current}; returns it. */
  evaluate(t: number): Float64Array {
    const ramp = waveRamp(t, this.rampDuration);
    const scale = ramp * ramp;
    if (this.model === 'mean') {
      for (let k = 0; k < this.dofCount; k++) this.current[k] = scale * this.mean[k]!;
      return this.current;
    }
    const m = this.count;
    this.phases(t);
    let qc = 0;
    let qs = 0;
    for (let i = 0; i < m; i++) {
      qc += this.amplitude[i]! * this.cos[i]!;
      qs += this.amplitude[i]! * this.sin[i]!;
    }
    for (let j = 0; j < this.active.length; j++) {
      let pc = 0;
      let ps = 0;
      const row = j * m;
      for (let i = 0; i < m; i++) {
        const w = this.weighted[row + i]!;
        pc += w * this.cos[i]!;
        ps += w * this.sin[i]!;
      }
      this.current[this.active[j]!] = scale * (pc * qc + ps * qs);
    }
    return this.current;
  }

  /**
   * cos ψᵢ(t) and sin ψᵢ(t) into {@link cos} and {@link sin}. A time-domain model asks at equally spaced times (the
   * Runge–Kutta half steps): once the same spacing δ has come twice in a row, a call at anchorTime + kδ rotates the
   * previous values by ωᵢδ (two products per component instead of a cosine and a sine) for up to MAX_ROTATIONS calls,
   * then re-anchors on the exact values. The rotated phases are those of anchorTime + kδ, used only when t is that time
   * to within TIME_SLACK relative round-off (phase error ≤ ωᵢ·8ε·|t|, the size of the round-off of ωᵢt itself).
   */
  private phases(t: number): void {
    if (t === this.phaseTime) return;
    const m = this.count;
    const cos = this.cos;
    const sin = this.sin;
    const delta = this.stepDelta;
    const slack = TIME_SLACK * Math.max(1, Math.abs(t));
    if (delta > 0 && this.rotations < MAX_ROTATIONS && Math.abs(t - (this.anchorTime + (this.rotations + 1) * delta)) <= slack) {
      rotatePhasors(this.stepCos, this.stepSin, cos, sin);
      this.rotations++;
    } else {
      const spacing = t - this.phaseTime;
      phasorsInto(this.omega, t, this.phase, cos, sin);
      this.anchorTime = t;
      this.rotations = 0;
      // A new spacing seen twice in a row becomes the rotation step (a spacing close to the current one is kept).
      if (spacing > 0 && Number.isFinite(spacing)) {
        if (Math.abs(spacing - this.candidateDelta) <= slack && !(Math.abs(spacing - delta) <= 1e-6 * spacing)) {
          this.stepDelta = spacing;
          phasorsInto(this.omega, spacing, null, this.stepCos, this.stepSin);
        }
        this.candidateDelta = spacing;
      }
    }
    this.phaseTime = t;
  }
}

/** Options of the frequency-domain drift statistics. */
export interface DriftSpectrumOptions {
  /** Database with mean drift coefficients. */
  database: HydroDatabase;
  /** Sea spectrum S(ω) [m²·s/rad]. */
  spectrum: WaveSpectrum;
  /** Main wave direction β₀ [rad] (direction travelled to). Default 0. */
  heading?: number;
  /** Directional spreading about `heading`; omitted = long-crested. */
  spreading?: DirectionalSpreading;
  /** Number of frequency points of the quadrature over the spectrum's band. Default 400. */
  points?: number;
  /** Number of direction points when spreading. Default 41. */
  directions?: number;
  /** Receives `drift.period-extrapolated` and `drift.heading-gap` (once each) for points off the database's grid. */
  onWarning?: WarningHandler;
}

/** D(ω) of DOF `dof` averaged over the spreading (or at the heading), on a frequency grid. */
function spreadCoefficients(options: Readonly<DriftSpectrumOptions>, omegas: Float64Array, dof: number | null): Float64Array[] {
  const { database } = options;
  const n = database.dofCount;
  const heading = options.heading ?? 0;
  const dirs: { angle: number; weight: number }[] = [];
  if (options.spreading) {
    const m = options.directions ?? 41;
    const hw = options.spreading.halfWidth;
    let total = 0;
    for (let j = 0; j < m; j++) {
      const angle = -hw + ((j + 0.5) * 2 * hw) / m;
      const weight = options.spreading.density(angle);
      total += weight;
      dirs.push({ angle, weight });
    }
    for (const d of dirs) d.weight /= total;
  } else {
    dirs.push({ angle: 0, weight: 1 });
  }
  const buffer = new Float64Array(n);
  const values = driftData(database).values;
  const grid = driftGrid(database, 'drift spectrum', options.onWarning);
  return Array.from(omegas, (omega) => {
    const out = new Float64Array(n);
    for (const d of dirs) {
      grid.interpolateInto(values, omega, heading + d.angle, buffer);
      for (let k = 0; k < n; k++) if (dof === null || k === dof) out[k] = out[k]! + d.weight * buffer[k]!;
    }
    return out;
  });
}

function frequencyGrid(spectrum: WaveSpectrum, points: number): { omegas: Float64Array; step: number } {
  const step = (spectrum.omegaMax - spectrum.omegaMin) / points;
  return { omegas: Float64Array.from({ length: points }, (_, i) => spectrum.omegaMin + (i + 0.5) * step), step };
}

/**
 * Mean drift of a sea state per DOF, F̄ = 2 ∫∫ S(ω) G(β − β₀) D(ω, β) dβ dω [N, N·m] (midpoint rule over the
 * spectrum's band; spreading by `directions` midpoints). The frequency-domain value of {@link DriftLoads.mean}.
 */
export function meanDriftLoad(options: Readonly<DriftSpectrumOptions>): Float64Array {
  const { omegas, step } = frequencyGrid(options.spectrum, options.points ?? 400);
  const d = spreadCoefficients(options, omegas, null);
  const out = new Float64Array(options.database.dofCount);
  omegas.forEach((omega, i) => {
    const s = options.spectrum.density(omega);
    for (let k = 0; k < out.length; k++) out[k] = out[k]! + 2 * s * d[i]![k]! * step;
  });
  return out;
}

/**
 * One-sided spectrum of Newman's slow-drift force of DOF `dof` at difference frequencies `mu` [rad/s]:
 * S_F(μ) = 8 ∫ S(ω) S(ω + μ) T(ω, ω + μ)² dω with T = ½(D(ω) + D(ω + μ)) [N²·s/rad] (spreading: D averaged over
 * the directions, as for a long-crested sea of that mean coefficient).
 */
export function newmanForceSpectrum(options: Readonly<DriftSpectrumOptions> & { dof: number }, mu: ArrayLike<number>): Float64Array {
  const points = options.points ?? 400;
  const { omegas, step } = frequencyGrid(options.spectrum, points);
  const spectrum = options.spectrum;
  const top = spectrum.omegaMax + Math.max(...Array.from(mu));
  const fine = Math.ceil((top - spectrum.omegaMin) / step) + 1;
  const grid = Float64Array.from({ length: fine }, (_, i) => spectrum.omegaMin + (i + 0.5) * step);
  const d = spreadCoefficients(options, grid, options.dof).map((v) => v[options.dof]!);
  const s = Array.from(grid, (w) => spectrum.density(w));
  const at = (omega: number, values: ArrayLike<number>) => {
    const x = (omega - grid[0]!) / step;
    const i = Math.max(0, Math.min(fine - 2, Math.floor(x)));
    const t = x - i;
    return (1 - t) * values[i]! + t * values[i + 1]!;
  };
  return Float64Array.from(mu, (m) => {
    let sum = 0;
    for (let i = 0; i < omegas.length; i++) {
      const w = omegas[i]!;
      const t = 0.5 * (d[i]! + at(w + m, d));
      sum += s[i]! * at(w + m, s) * t * t;
    }
    return 8 * sum * step;
  });
}

/** Options of {@link slowDriftStd}: the sea, the DOF and its low-frequency mechanical system. */
export interface SlowDriftStdOptions extends DriftSpectrumOptions {
  /** DOF index (0 = surge of body 0). */
  dof: number;
  /** Mass plus low-frequency added mass of the DOF [kg or kg·m²]. */
  mass: number;
  /** Restoring of the DOF, e.g. the mooring's [N/m or N·m/rad]. */
  stiffness: number;
  /** Linear damping of the DOF at low frequency [N·s/m or N·m·s/rad]. */
  damping: number;
  /** Number of difference-frequency points over 0 … 4 ω_n (ω_n = √(k/m)). Default 2000. */
  muPoints?: number;
}

/**
 * Frequency-domain standard deviation of the slowly varying response of one DOF [m or rad]:
 * σ² = ∫ S_F(μ) |H(μ)|² dμ with |H|² = 1/((k − m μ²)² + (b μ)²) and S_F of {@link newmanForceSpectrum}.
 */
export function slowDriftStd(options: Readonly<SlowDriftStdOptions>): number {
  const { mass, stiffness, damping } = options;
  if (!(mass > 0) || !(stiffness > 0) || !(damping >= 0)) throw new DriftError('drift.invalid-option', `slowDriftStd needs mass > 0, stiffness > 0 and damping ≥ 0, got ${mass}, ${stiffness}, ${damping}.`, { field: 'mass' });
  const wn = Math.sqrt(stiffness / mass);
  const count = options.muPoints ?? 2000;
  const top = 4 * wn;
  const dmu = top / count;
  const mu = Float64Array.from({ length: count }, (_, i) => (i + 0.5) * dmu);
  const sf = newmanForceSpectrum(options, mu);
  let variance = 0;
  for (let i = 0; i < count; i++) {
    const m = mu[i]!;
    const re = stiffness - mass * m * m;
    variance += (sf[i]! / (re * re + damping * damping * m * m)) * dmu;
  }
  return Math.sqrt(variance);
}
