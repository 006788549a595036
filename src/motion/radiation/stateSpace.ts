/**
 * The fitted radiation memory as a linear system: A∞ plus a sum of pole–residue entries (entrywise fit, entry.ts) and
 * positive-real sections with positive semidefinite weights (matrix fit, section.ts), K̂(s) = Σ entries + Σ P_k h_k(s).
 * Its realisation is the state-space model the {@link CumminsModel} integrates; fits of separate bodies combine into one
 * system with {@link RadiationStateSpace.blockDiagonal}.
 */
import { VesselHydroError } from '../../errors.js';
import type { Complex } from '../../math/complex.js';
import { smallestEigenvalue } from '../../math/eigen.js';
import { entryKernel, entryTransfer, type RadiationFitEntry } from './entry.js';
import { PASSIVITY_GRID } from './passivity.js';
import { sectionKernel, sectionTransfer, sectionWeight, type RadiationFitSection } from './section.js';

/** What a fit did to the table and how close it came, for reports. */
export interface RadiationFitDiagnostics {
  /** `'entrywise'` or `'matrix'` (see `RadiationFitOptions.form`). */
  readonly form: 'entrywise' | 'matrix';
  /**
   * Largest root-mean-square error over the table of B̂_ij relative to √(max B_ii · max B_jj), over all entries (the
   * matrix measure: couplings judged against the damping of the DOFs they couple).
   */
  readonly dampingError: number;
  /** The same for Â_ij relative to √(max |A_ii| · max |A_jj|). */
  readonly addedMassError: number;
  /** Largest root-mean-square error of a diagonal B̂_ii relative to max B_ii. */
  readonly diagonalDampingError: number;
  /** Largest root-mean-square error of a diagonal Â_ii relative to max |A_ii|. */
  readonly diagonalAddedMassError: number;
  /**
   * Most negative eigenvalue of the (symmetrised) table damping relative to the largest diagonal damping, 0 when the
   * table is positive semidefinite everywhere; the matrix fit projects the table onto the positive semidefinite cone
   * at {@link projectedFrequencies} first (no passive model can follow negative damping).
   */
  readonly dampingProjection: number;
  /** Table frequencies [rad/s] where the damping was projected (matrix fit). */
  readonly projectedFrequencies: readonly number[];
  /** Where A∞ comes from: the database, Ogilvie's relation, or the database value corrected jointly with the fit. */
  readonly addedMassInfinity: 'database' | 'ogilvie' | 'database + fit' | 'ogilvie + fit';
  /** Largest |ΔA∞_ii| / A∞_ii of the joint estimate (0 when A∞ is used as given). */
  readonly addedMassInfinityCorrection: number;
}

/**
 * The fitted radiation memory of a database: A∞ and one rational approximation per significant entry; its
 * realisation is the state-space model the {@link CumminsModel} integrates. Build with {@link fitRadiationStateSpace};
 * combine the fits of separate bodies with {@link RadiationStateSpace.blockDiagonal}.
 */
export class RadiationStateSpace {
  /** 6N. */
  readonly dofCount: number;
  /** A∞ row-major n×n [kg, kg·m, kg·m²]. */
  readonly addedMassInfinity: Float64Array;
  /** Where A∞ comes from. */
  readonly addedMassInfinitySource: 'database' | 'ogilvie';
  /** The fitted entries (entries not listed are zero: their table values are below 10⁻³ of the diagonal ones). */
  readonly entries: readonly RadiationFitEntry[];
  /** The tolerance the fit reached on every entry. */
  readonly tolerance: number;
  /** Frequencies of the table the fit was made on [rad/s], ascending. */
  readonly omega: Float64Array;
  /** Sections of the matrix fit (empty for the entrywise fit); K̂ is the sum of the entries and the sections. */
  readonly sections: readonly RadiationFitSection[];
  /** The form, the errors reached and what was done to the table (see {@link RadiationFitDiagnostics}). */
  readonly diagnostics: RadiationFitDiagnostics;
  private readonly lookup: Map<number, RadiationFitEntry>;
  private readonly scratch = new Float64Array(2);

  /** @internal Use {@link fitRadiationStateSpace} or {@link RadiationStateSpace.blockDiagonal}. */
  constructor(dofCount: number, addedMassInfinity: Float64Array, source: 'database' | 'ogilvie', entries: RadiationFitEntry[], tolerance: number, omega: Float64Array, sections: RadiationFitSection[] = [], diagnostics?: RadiationFitDiagnostics) {
    this.dofCount = dofCount;
    this.addedMassInfinity = addedMassInfinity;
    this.addedMassInfinitySource = source;
    this.entries = entries;
    this.tolerance = tolerance;
    this.omega = omega;
    this.sections = sections;
    this.lookup = new Map(entries.map((e) => [e.row * dofCount + e.col, e]));
    this.diagnostics = diagnostics ?? { form: sections.length > 0 ? 'matrix' : 'entrywise', dampingError: 0, addedMassError: 0, diagonalDampingError: 0, diagonalAddedMassError: 0, dampingProjection: 0, projectedFrequencies: [], addedMassInfinity: source, addedMassInfinityCorrection: 0 };
  }

  /**
   * The fits of separate bodies as one system: fit k on the diagonal block of its DOFs (after the DOFs of the fits
   * before it, in the order given), every coupling between the blocks zero — each body's radiation memory on itself,
   * without the hydrodynamic interaction between the bodies. A∞ is block diagonal, entries and sections move to their
   * block, the tolerance is the largest of the fits', `omega` the union of their frequencies, and the diagnostics the
   * worst of theirs (largest errors and A∞ correction, most negative projection, all projected frequencies).
   * @param fits the bodies' fits (e.g. `fitRadiationStateSpace` of each body's own database), each 6 or 6N DOFs
   * @throws VesselHydroError `cummins.invalid-option` for an empty list or fits whose A∞ comes from different sources
   */
  static blockDiagonal(fits: readonly RadiationStateSpace[]): RadiationStateSpace {
    if (fits.length === 0) throw new VesselHydroError('cummins.invalid-option', 'RadiationStateSpace.blockDiagonal: give at least one fit.', { field: 'fits' });
    const source = fits[0]!.addedMassInfinitySource;
    fits.forEach((fit, k) => {
      if (fit.addedMassInfinitySource !== source) throw new VesselHydroError('cummins.invalid-option', `RadiationStateSpace.blockDiagonal: fit ${k} takes A∞ from '${fit.addedMassInfinitySource}', fit 0 from '${source}'; fit all bodies with the same addedMassInfinity option.`, { field: `fits[${k}].addedMassInfinitySource` });
    });
    const n = fits.reduce((sum, fit) => sum + fit.dofCount, 0);
    const infinity = new Float64Array(n * n);
    const entries: RadiationFitEntry[] = [];
    const sections: RadiationFitSection[] = [];
    let offset = 0;
    for (const fit of fits) {
      const m = fit.dofCount;
      for (let i = 0; i < m; i++) infinity.set(fit.addedMassInfinity.subarray(i * m, (i + 1) * m), (offset + i) * n + offset);
      for (const e of fit.entries) entries.push({ ...e, row: e.row + offset, col: e.col + offset });
      for (const section of fit.sections) sections.push(shiftedSection(section, m, offset, n));
      offset += m;
    }
    const tolerance = Math.max(...fits.map((fit) => fit.tolerance));
    const omega = Float64Array.from(sortedUnion(fits.map((fit) => fit.omega)));
    return new RadiationStateSpace(n, infinity, source, entries, tolerance, omega, sections, combinedDiagnostics(fits, sections.length > 0));
  }

  /** Total number of states of the realisation (the entries' orders plus two per direction of each section). */
  get stateCount(): number {
    let count = 0;
    for (const entry of this.entries) count += entry.order;
    for (const section of this.sections) count += 2 * section.values.length;
    return count;
  }

  /** Largest pole magnitude |p| [1/s]: an explicit integrator needs |p|·Δt well inside its stability region. */
  get maxPoleMagnitude(): number {
    let largest = 0;
    for (const e of this.entries) {
      for (const p of e.realPoles) largest = Math.max(largest, Math.abs(p));
      for (let k = 0; k < e.pairPoles.length; k += 2) largest = Math.max(largest, Math.hypot(e.pairPoles[k]!, e.pairPoles[k + 1]!));
    }
    // A section's poles −ζω₀ ± iω₀√(1 − ζ²) have magnitude ω₀.
    for (const s of this.sections) if (s.values.length > 0) largest = Math.max(largest, s.naturalFrequency);
    return largest;
  }

  /**
   * Passivity of the whole fitted matrix: the smallest eigenvalue of the symmetric part of Re K̂(iω) (the power the
   * bodies give the fluid per unit velocity amplitude squared) over 0 … 20 times the highest table frequency, relative
   * to the largest diagonal damping of the table, and the frequency [rad/s] where it occurs. A negative margin means a
   * motion at that frequency can take energy from the fluid: per-entry passivity of the diagonal does not imply it.
   */
  matrixPassivity(): { margin: number; omega: number } {
    const n = this.dofCount;
    const top = this.omega[this.omega.length - 1]!;
    let largest = 0;
    for (let d = 0; d < n; d++) for (const w of this.omega) largest = Math.max(largest, this.damping(w, d, d));
    const matrix = new Float64Array(n * n);
    const values = new Float64Array(n);
    const vectors = new Float64Array(n * n);
    let margin = Infinity;
    let at = 0;
    for (let g = 0; g < PASSIVITY_GRID.length; g++) {
      const w = PASSIVITY_GRID[g]! * top;
      if (w === 0) continue;
      matrix.fill(0);
      for (const e of this.entries) {
        const value = 0.5 * entryTransfer(e, w).re;
        matrix[e.row * n + e.col] = matrix[e.row * n + e.col]! + value;
        matrix[e.col * n + e.row] = matrix[e.col * n + e.row]! + value;
      }
      this.addSections(w, matrix, null);
      const least = smallestEigenvalue(matrix, n, values, vectors) / (largest || 1);
      if (least < margin) {
        margin = least;
        at = w;
      }
    }
    return { margin, omega: at };
  }

  /** The fitted entry (i, j), or undefined when it is zero. */
  entry(i: number, j: number): RadiationFitEntry | undefined {
    return this.lookup.get(i * this.dofCount + j);
  }

  /** K̂_ij(iω) [kg/s …] at ω [rad/s], a new Complex. */
  transfer(omega: number, i: number, j: number): Complex {
    const e = this.entry(i, j);
    const value = e ? entryTransfer(e, omega) : { re: 0, im: 0 };
    for (const s of this.sections) {
      const weight = sectionWeight(s, this.dofCount, i, j);
      if (weight === 0) continue;
      const h = sectionTransfer(s.naturalFrequency, s.dampingRatio, omega, this.scratch);
      value.re += weight * h[0]!;
      value.im += weight * h[1]!;
    }
    return value;
  }

  /** Adds the sections' Re K̂(iω) (and Im K̂ into `imag` unless null), row-major n×n, at ω [rad/s]. */
  private addSections(omega: number, real: Float64Array, imag: Float64Array | null): void {
    const n = this.dofCount;
    for (const s of this.sections) {
      const h = sectionTransfer(s.naturalFrequency, s.dampingRatio, omega, this.scratch);
      for (let r = 0; r < s.values.length; r++) {
        const lambda = s.values[r]!;
        for (let i = 0; i < n; i++) {
          const vi = lambda * s.vectors[r * n + i]!;
          if (vi === 0) continue;
          for (let j = 0; j < n; j++) {
            const w = vi * s.vectors[r * n + j]!;
            real[i * n + j] = real[i * n + j]! + w * h[0]!;
            if (imag) imag[i * n + j] = imag[i * n + j]! + w * h[1]!;
          }
        }
      }
    }
  }

  /** Fitted radiation damping B̂_ij(ω) = Re K̂_ij(iω) [kg/s, kg·m/s, kg·m²/s]. */
  damping(omega: number, i: number, j: number): number {
    return this.transfer(omega, i, j).re;
  }

  /** Fitted added mass Â_ij(ω) = A∞_ij + Im K̂_ij(iω)/ω [kg, kg·m, kg·m²], ω > 0 [rad/s]. */
  addedMass(omega: number, i: number, j: number): number {
    return this.addedMassInfinity[i * this.dofCount + j]! + this.transfer(omega, i, j).im / omega;
  }

  /** Fitted retardation kernel K̂_ij(t) = Σ r e^{pt} + Σ P_ij h(t) [kg/s² …] at t ≥ 0 [s]. */
  kernel(t: number, i: number, j: number): number {
    let value = 0;
    for (const s of this.sections) value += sectionKernel(s.naturalFrequency, s.dampingRatio, sectionWeight(s, this.dofCount, i, j), t);
    const e = this.entry(i, j);
    return e ? value + entryKernel(e, t) : value;
  }
}

/** `section` of an m-DOF fit moved to DOFs offset … offset + m − 1 of an n-DOF system (its eigenvectors padded with zeros). */
function shiftedSection(section: RadiationFitSection, m: number, offset: number, n: number): RadiationFitSection {
  const directions = section.values.length;
  const vectors = new Float64Array(directions * n);
  for (let r = 0; r < directions; r++) vectors.set(section.vectors.subarray(r * m, (r + 1) * m), r * n + offset);
  return { naturalFrequency: section.naturalFrequency, dampingRatio: section.dampingRatio, values: Float64Array.from(section.values), vectors };
}

/** The distinct values of several ascending arrays, ascending. */
function sortedUnion(arrays: readonly ArrayLike<number>[]): number[] {
  const all = arrays.flatMap((a) => Array.from(a)).sort((a, b) => a - b);
  return all.filter((v, k) => k === 0 || v !== all[k - 1]);
}

/** The diagnostics of a block-diagonal combination: the worst of the parts' (see {@link RadiationStateSpace.blockDiagonal}). */
function combinedDiagnostics(fits: readonly RadiationStateSpace[], hasSections: boolean): RadiationFitDiagnostics {
  const parts = fits.map((fit) => fit.diagnostics);
  const largest = (key: 'dampingError' | 'addedMassError' | 'diagonalDampingError' | 'diagonalAddedMassError' | 'addedMassInfinityCorrection'): number => Math.max(...parts.map((d) => d[key]));
  const source = fits[0]!.addedMassInfinitySource;
  return {
    form: hasSections ? 'matrix' : 'entrywise',
    dampingError: largest('dampingError'),
    addedMassError: largest('addedMassError'),
    diagonalDampingError: largest('diagonalDampingError'),
    diagonalAddedMassError: largest('diagonalAddedMassError'),
    dampingProjection: Math.min(...parts.map((d) => d.dampingProjection)),
    projectedFrequencies: sortedUnion(parts.map((d) => d.projectedFrequencies)),
    addedMassInfinity: parts.some((d) => d.addedMassInfinity.endsWith(' + fit')) ? `${source} + fit` : source,
    addedMassInfinityCorrection: largest('addedMassInfinityCorrection'),
  };
}
