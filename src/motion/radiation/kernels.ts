/**
 * Radiation memory of a {@link HydroDatabase} for the Cummins equation (Cummins 1962; Ogilvie 1964):
 *
 *   K_ij(t) = (2/π) ∫₀^∞ B_ij(ω) cos ωt dω,       A_ij(ω) = A∞_ij − (1/ω) ∫₀^∞ K_ij(t) sin ωt dt,
 *   B_ij(ω) = ∫₀^∞ K_ij(t) cos ωt dt.
 *
 * The damping is known only on the table's frequencies ω₁ < … < ω_n. Between them it is linear in ω; below ω₁ it
 * falls as B(ω₁)(ω/ω₁)² to B(0) = 0 (radiation damping vanishes at zero frequency faster than ω, or the zero-frequency
 * added mass A(0) = A∞ + (2/π)∫B/ω² dω would not be finite); above ω_n it follows the tail
 * B(ω) = B(ω_n) (ω_n/ω)⁴ up to {@link RadiationKernelOptions.tailExtent}·ω_n and is zero beyond (the remainder of
 * the ω⁻⁴ tail is below 1/(3·10³) of B(ω_n)·ω_n there). Every integral of a piecewise-linear function times a
 * cosine or sine is evaluated exactly (Filon's idea with linear pieces), so no frequency or time step aliases.
 *
 * A∞ comes from the database (the WAMIT PER = 0 row) when it has one, or else from Ogilvie's relation as the
 * least-squares constant over the table, A∞ = mean_k [A(ω_k) + (1/ω_k) ∫ K(t) sin ω_k t dt].
 */
import { VesselHydroError } from '../../errors.js';
import type { HydroDatabase } from '../../hydro/database.js';
import { linearFourierIntegrals } from '../../math/fourierIntegrals.js';
import { radiationSamples, type RadiationSamples } from './samples.js';

/** Options of {@link radiationKernels}. */
export interface RadiationKernelOptions {
  /** Sampling step of the kernels [s]; default 0.05. */
  timeStep?: number;
  /** Length of the kernels [s]: K(t) is computed on 0 … duration and taken as zero after; default 120 s. */
  duration?: number;
  /** Upper end of the ω⁻⁴ damping tail as a multiple of the highest table frequency; default 10. */
  tailExtent?: number;
  /** Where A∞ comes from: `'database'` (default when it has one), or `'ogilvie'` (least squares, see the module comment). */
  addedMassInfinity?: 'database' | 'ogilvie';
}

/**
 * Largest number of kernel values (samples × 6N × 6N) a {@link radiationKernels} call stores: 2·10⁷ doubles, 160 MB —
 * a 120 s kernel of a 12-DOF pair at a 1 ms step. Beyond it the arrays would not fit (a bare RangeError) or take
 * minutes to fill.
 * @internal
 */
export const KERNEL_VALUE_LIMIT = 2e7;

/**
 * The number of kernel samples of `duration` [s] at `timeStep` [s] for `dofCount` DOFs, checked against
 * {@link KERNEL_VALUE_LIMIT}; `fields` name the two options in the error.
 * @throws VesselHydroError `cummins.invalid-option` (field: the duration's) when the kernels would exceed the limit
 * @internal
 */
export function kernelSampleCount(duration: number, timeStep: number, dofCount: number, owner: string, fields: { duration: string; timeStep: string }): number {
  const samples = Math.round(duration / timeStep) + 1;
  const values = samples * dofCount * dofCount;
  if (!(values <= KERNEL_VALUE_LIMIT)) {
    throw new VesselHydroError('cummins.invalid-option', `${owner}: ${fields.duration} ${duration} s at ${fields.timeStep} ${timeStep} s needs ${samples.toExponential(2)} kernel samples × ${dofCount * dofCount} entries = ${values.toExponential(2)} values (${((8 * values) / 1e6).toExponential(2)} MB), above the bound of ${KERNEL_VALUE_LIMIT.toExponential(0)} values (160 MB); shorten ${fields.duration} (the radiation memory of a hull dies out within minutes), lengthen ${fields.timeStep}, or use the state-space memory.`, { field: fields.duration });
  }
  return samples;
}

/** The frequency axis of the kernel integral: 0, the table, and the geometric ω⁻⁴ tail. */
interface DampingAxis {
  omega: Float64Array;
  /** Index in `omega` of the table's highest frequency (the table's frequency k is at k + LOW_POINTS). */
  tailStart: number;
}

/** Points of the quadratic damping ramp 0 ≤ ω < ω₁ below the table. */
const LOW_POINTS = 24;
function dampingAxis(tableOmega: Float64Array, tailExtent: number): DampingAxis {
  const count = tableOmega.length;
  const tailPoints = 160;
  const omega = new Float64Array(LOW_POINTS + count + tailPoints);
  for (let k = 0; k < LOW_POINTS; k++) omega[k] = (tableOmega[0]! * k) / LOW_POINTS;
  omega.set(tableOmega, LOW_POINTS);
  const top = tableOmega[count - 1]!;
  const ratio = Math.pow(tailExtent, 1 / tailPoints);
  for (let k = 1; k <= tailPoints; k++) omega[LOW_POINTS - 1 + count + k] = top * Math.pow(ratio, k);
  return { omega, tailStart: LOW_POINTS - 1 + count };
}

/** B_ij on the kernel's frequency axis (zero at ω = 0, the table, the ω⁻⁴ tail). */
function dampingOnAxis(samples: RadiationSamples, axis: DampingAxis, entry: number, out: Float64Array): Float64Array {
  const count = samples.omega.length;
  const first = samples.damping[0]![entry]!;
  for (let k = 0; k < LOW_POINTS; k++) out[k] = first * (axis.omega[k]! / samples.omega[0]!) ** 2;
  for (let k = 0; k < count; k++) out[k + LOW_POINTS] = samples.damping[k]![entry]!;
  const top = samples.omega[count - 1]!;
  const last = samples.damping[count - 1]![entry]!;
  for (let k = axis.tailStart + 1; k < axis.omega.length; k++) out[k] = last * Math.pow(top / axis.omega[k]!, 4);
  return out;
}

/**
 * Retardation kernels K_ij(t) of a database on t = 0, Δt, …, duration (see the module comment for the tail) and the
 * A∞ they go with. Build with {@link radiationKernels}.
 */
export class RadiationKernels {
  /** 6N. */
  readonly dofCount: number;
  /** Sampling step Δt [s]. */
  readonly timeStep: number;
  /** Sample times [s], 0 … duration. */
  readonly times: Float64Array;
  /** K_ij(t_k) [N/m per m/s per s, i.e. kg/s², kg·m/s², kg·m²/s²] at index (k·n + i)·n + j. */
  readonly values: Float64Array;
  /** A∞ row-major n×n [kg, kg·m, kg·m²]. */
  readonly addedMassInfinity: Float64Array;
  /** Where {@link addedMassInfinity} comes from. */
  readonly addedMassInfinitySource: 'database' | 'ogilvie';
  private readonly cosTable: Float64Array;
  private readonly sinTable: Float64Array;
  private readonly scratch = new Float64Array(2);
  private readonly column: Float64Array;

  /** @internal Use {@link radiationKernels}. */
  constructor(dofCount: number, timeStep: number, values: Float64Array, addedMassInfinity: Float64Array, source: 'database' | 'ogilvie') {
    this.dofCount = dofCount;
    this.timeStep = timeStep;
    this.values = values;
    const count = values.length / (dofCount * dofCount);
    this.times = Float64Array.from({ length: count }, (_, k) => k * timeStep);
    this.addedMassInfinity = addedMassInfinity;
    this.addedMassInfinitySource = source;
    this.cosTable = new Float64Array(count);
    this.sinTable = new Float64Array(count);
    this.column = new Float64Array(count);
  }

  /** K_ij(t_k) for all samples, a new array [kg/s² …]. */
  kernel(i: number, j: number): Float64Array {
    const n = this.dofCount;
    const out = new Float64Array(this.times.length);
    for (let k = 0; k < out.length; k++) out[k] = this.values[(k * n + i) * n + j]!;
    return out;
  }

  /** B_ij(ω) recovered from the kernel, ∫₀^duration K_ij(t) cos ωt dt [kg/s …], ω [rad/s]. */
  dampingFromKernel(omega: number, i: number, j: number): number {
    return this.transforms(omega, i, j)[0]!;
  }

  /** A_ij(ω) from A∞ and the kernel, A∞_ij − (1/ω) ∫₀^duration K_ij(t) sin ωt dt [kg …], ω > 0 [rad/s]. */
  addedMassFromKernel(omega: number, i: number, j: number): number {
    return this.addedMassInfinity[i * this.dofCount + j]! - this.transforms(omega, i, j)[1]! / omega;
  }

  private transforms(omega: number, i: number, j: number): Float64Array {
    const n = this.dofCount;
    const count = this.times.length;
    for (let k = 0; k < count; k++) {
      this.cosTable[k] = Math.cos(omega * this.times[k]!);
      this.sinTable[k] = Math.sin(omega * this.times[k]!);
      this.column[k] = this.values[(k * n + i) * n + j]!;
    }
    return linearFourierIntegrals(this.times, this.column, this.cosTable, this.sinTable, omega, count, this.scratch);
  }
}

/**
 * Retardation kernels of every DOF pair of `db` (see the module comment: table damping, linear to zero below the
 * table, ω⁻⁴ tail above) and A∞ (database or Ogilvie).
 * @throws VesselHydroError `cummins.too-few-periods`, `cummins.invalid-database`, `cummins.negative-damping`,
 *   `cummins.missing-low-frequencies`, `cummins.missing-high-frequencies` (see `radiationSamples`),
 *   `cummins.invalid-option` for a bad step or duration, or kernels of more than 2·10⁷ values (160 MB)
 */
export function radiationKernels(db: HydroDatabase, options: RadiationKernelOptions = {}): RadiationKernels {
  const { timeStep = 0.05, duration = 120, tailExtent = 10 } = options;
  if (!(timeStep > 0) || !Number.isFinite(timeStep)) throw new VesselHydroError('cummins.invalid-option', `radiationKernels: timeStep must be a positive number of seconds, got ${timeStep}.`, { field: 'timeStep' });
  if (!(duration > timeStep) || !Number.isFinite(duration)) throw new VesselHydroError('cummins.invalid-option', `radiationKernels: duration must be a finite number of seconds longer than timeStep, got ${duration}.`, { field: 'duration' });
  if (!(tailExtent > 1) || !Number.isFinite(tailExtent)) throw new VesselHydroError('cummins.invalid-option', `radiationKernels: tailExtent must be a finite multiple > 1 of the highest frequency, got ${tailExtent}.`, { field: 'tailExtent' });
  const count = kernelSampleCount(duration, timeStep, db.dofCount, 'radiationKernels', { duration: 'duration', timeStep: 'timeStep' });
  const samples = radiationSamples(db);
  const n = samples.dofCount;
  const values = kernelValues(samples, dampingAxis(samples.omega, tailExtent), timeStep, count);
  const fromDatabase = db.addedMassInfiniteFrequencyFlat;
  const wanted = options.addedMassInfinity ?? (fromDatabase ? 'database' : 'ogilvie');
  if (wanted === 'database' && !fromDatabase) {
    throw new VesselHydroError('cummins.no-infinite-frequency-added-mass', 'radiationKernels: the database has no infinite-frequency added mass (WAMIT PER = 0 row); use addedMassInfinity: \'ogilvie\'.', { field: 'addedMassInfinity' });
  }
  const kernels = new RadiationKernels(n, timeStep, values, new Float64Array(n * n), wanted);
  if (wanted === 'database') kernels.addedMassInfinity.set(fromDatabase!);
  else ogilvieAddedMassInfinity(kernels, samples, kernels.addedMassInfinity);
  return kernels;
}

/** K_ij(t_k) = (2/π) ∫ B_ij(ω) cos ωt_k dω on `times` steps of Δt, at index (k·n + i)·n + j; entries with no damping stay zero. */
function kernelValues(samples: RadiationSamples, axis: DampingAxis, timeStep: number, times: number): Float64Array {
  const n = samples.dofCount;
  const points = axis.omega.length;
  const values = new Float64Array(times * n * n);
  const b = new Float64Array(points);
  const c = new Float64Array(points);
  const s = new Float64Array(points);
  const result = new Float64Array(2);
  const entries: number[] = [];
  const curves: Float64Array[] = [];
  for (let e = 0; e < n * n; e++) {
    dampingOnAxis(samples, axis, e, b);
    if (b.some((v) => v !== 0)) {
      entries.push(e);
      curves.push(Float64Array.from(b));
    }
  }
  for (let k = 0; k < times; k++) {
    const t = k * timeStep;
    for (let m = 0; m < points; m++) {
      c[m] = Math.cos(axis.omega[m]! * t);
      s[m] = Math.sin(axis.omega[m]! * t);
    }
    for (let q = 0; q < entries.length; q++) {
      linearFourierIntegrals(axis.omega, curves[q]!, c, s, t, points, result);
      values[k * n * n + entries[q]!] = (2 / Math.PI) * result[0]!;
    }
  }
  return values;
}

/**
 * A∞ by Ogilvie's relation as the least-squares constant over the table, A∞ = mean_k [A(ω_k) + (1/ω_k) ∫ K sin ω_k t dt],
 * written to `out` (row-major n×n, may be the kernels' own A∞, which must still be zero) and returned.
 */
function ogilvieAddedMassInfinity(kernels: RadiationKernels, samples: RadiationSamples, out: Float64Array): Float64Array {
  // With A∞ still zero, addedMassFromKernel gives −(1/ω)∫K sin ωt dt.
  const n = samples.dofCount;
  const count = samples.omega.length;
  for (let e = 0; e < n * n; e++) {
    const i = Math.floor(e / n);
    const j = e % n;
    let sum = 0;
    for (let k = 0; k < count; k++) sum += samples.addedMass[k]![e]! - kernels.addedMassFromKernel(samples.omega[k]!, i, j);
    out[e] = sum / count;
  }
  return out;
}
