/**
 * State-space approximation of the radiation memory by frequency-domain identification (Perez & Fossen 2008,
 * "Time- vs. frequency-domain identification of parametric radiation force models for marine structures at
 * zero speed", MIC 29(1); Perez & Fossen 2009, "A Matlab toolbox for parametric identification of radiation-force
 * models of ships and offshore structures", MIC 30(1)). Each entry of
 *
 *   K_ij(iω) = B_ij(ω) + iω (A_ij(ω) − A∞_ij)          (the Fourier transform of the retardation kernel)
 *
 * is fitted on the table's frequencies by a strictly proper rational function in pole–residue form,
 * K̂(s) = Σ_m r_m / (s − p_m), real poles and complex-conjugate pairs: relative degree 1 (K(t) is finite at t = 0),
 * a zero at s = 0 (K̂(0) = 0, imposed as a heavily weighted equation), poles placed by vector fitting
 * (Gustavsen & Semlyen 1999, IEEE Trans. Power Delivery 14(3): iterated linear least squares with a weight
 * function whose zeros become the next poles) and forced stable by reflecting any pole of the right half-plane.
 * The residues are then found by weighted linear least squares with the poles fixed. Passivity of the diagonal
 * entries, Re K̂_ii(iω) ≥ 0 at every frequency (no energy created by the fluid), is checked on a dense grid from 0
 * to 20 times the highest table frequency and enforced by adding equations Re K̂_ii(iω_g) = 0⁺ at the violating
 * frequencies (Gustavsen & Semlyen 2001 perturbation of residues, linearised). A diagonal entry is also fitted in a
 * form that is passive by construction, a sum of damper–spring–mass sections Σ c_m s/(s² − 2 Re(p_m) s + |p_m|²) with
 * c_m ≥ 0 (non-negative least squares over the same poles), and the passive fit with the smaller error is kept.
 * Negative diagonal damping in the table, a BEM artefact near irregular frequencies, is fitted as zero.
 *
 * Errors, per entry, are root-mean-square deviations over the table's frequencies, of B̂ relative to s_B =
 * max(max_ω |B_ij|, 0.01 √(max B_ii · max B_jj)) and of Â = A∞ + Im K̂/ω relative to s_A = max(max_ω |A_ij|,
 * 0.01 √(max |A_ii| · max |A_jj|)): the second terms keep a coupling entry that is nearly zero from being judged against
 * its own round-off. The largest deviations are kept too (`dampingMaxError`, `addedMassMaxError`); single noisy table
 * points (irregular frequencies) dominate them. The order (number of states) grows in steps of two from 2 until both
 * errors are below the tolerance with a passive fit. Every entry is fitted on its own (BEM tables are not exactly
 * symmetric near irregular frequencies, and the frequency-domain solve uses them as they are). Passivity of the whole
 * matrix does not follow from that of its diagonal: the matrix fit of radiationMatrixFit.ts (`form: 'matrix'`, the
 * default for several bodies) is passive by construction.
 */
import { VesselHydroError } from '../errors.js';
import type { Complex } from '../math/complex.js';
import { smallestEigenvalue } from '../math/eigen.js';
import { leastSquares, nonNegativeLeastSquares } from '../math/leastSquares.js';
import type { HydroDatabase } from '../hydro/database.js';
import { dofLabel } from '../hydro/dofs.js';
import { radiationKernels, radiationSamples, type RadiationSamples } from './radiationMemory.js';
import { fitRadiationMatrix, sectionTransfer, type RadiationFitSection } from './radiationMatrixFit.js';

export type { RadiationFitSection } from './radiationMatrixFit.js';

/** An entry whose table values all stay within this fraction of its scales is left out (zero). */
const NEGLIGIBLE = 1e-3;

/** Options of {@link fitRadiationStateSpace}. */
export interface RadiationFitOptions {
  /** Largest error of B̂ and Â per entry, relative (see the module comment); default 0.02 (2 %). */
  tolerance?: number;
  /** Largest number of states per entry; default 24. */
  maxOrder?: number;
  /** Where A∞ comes from: `'database'` (default when it has one) or `'ogilvie'` (see `radiationKernels`). */
  addedMassInfinity?: 'database' | 'ogilvie';
  /**
   * Accept a diagonal entry whose best fit is not passive instead of throwing (default false). For tables with a
   * resonance resolved by one or two frequencies (the piston mode in the gap between two hulls) no passive fit of
   * the tolerance may exist; the entry's `passive` flag then says so, and a run may gain energy at that frequency.
   */
  allowNonPassive?: boolean;
  /**
   * When no passive fit of a diagonal entry reaches the tolerance, keep the best passive one instead of throwing
   * (default false); its errors are in the entry (`dampingError`, `addedMassError`). Safer than `allowNonPassive`: the
   * run cannot gain energy, the entry is only less accurate.
   */
  passiveFallback?: boolean;
  /**
   * The form of the fit: `'entrywise'` (one rational function per entry, passivity per diagonal entry), `'matrix'`
   * (the whole matrix as a sum of positive-real sections with positive semidefinite weights, passive by construction
   * for any coupling; see radiationMatrixFit.ts), or `'auto'` (default): the matrix fit for several bodies, and for one
   * body the entrywise fit unless it fails or its matrix is not passive.
   */
  form?: 'auto' | 'entrywise' | 'matrix';
  /**
   * Matrix fit only: estimate a correction of A∞ jointly with the memory (a direct term; Ogilvie's relation in the
   * least-squares sense), for a database whose A∞ does not go with its damping; default false (A∞ as given).
   */
  estimateAddedMassInfinity?: boolean;
  /** Matrix fit only: sections at the poles vector fitting finds for the diagonal entries (default), all entries, or a fixed dictionary. */
  poles?: 'diagonal' | 'all' | 'dictionary';
}

/** What a fit did to the table and how close it came, for reports. */
export interface RadiationFitDiagnostics {
  /** `'entrywise'` or `'matrix'` (see {@link RadiationFitOptions.form}). */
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

/** One fitted entry K̂_ij(s) = Σ r/(s − p) over real poles and complex pairs (each pair counted once, its conjugate implied). */
export interface RadiationFitEntry {
  /** Row i: the DOF that feels the force. */
  readonly row: number;
  /** Column j: the DOF whose velocity drives it. */
  readonly col: number;
  /** Number of states (real poles + 2 × pairs). */
  readonly order: number;
  /** Real poles [1/s], negative. */
  readonly realPoles: Float64Array;
  /** Their residues [kg/s²…]. */
  readonly realResidues: Float64Array;
  /** Complex poles with positive imaginary part, interleaved (re, im) [1/s]; the conjugates are implied. */
  readonly pairPoles: Float64Array;
  /** Their residues, interleaved (re, im) [kg/s²…]; the conjugate pole has the conjugate residue. */
  readonly pairResidues: Float64Array;
  /**
   * Correction d [kg, kg·m, kg·m²] of A∞_ij found with the fit (the direct term d·s of K̂; Perez & Fossen 2009 estimate
   * A∞ with the fit when the database value does not go with the tabulated damping); zero when A∞ is taken as given.
   * It is included in {@link RadiationStateSpace.addedMassInfinity}.
   */
  readonly addedMassCorrection: number;
  /** Whether Re K̂(iω) ≥ 0 held on the check grid (always true for off-diagonal entries, which need not be passive alone). */
  readonly passive: boolean;
  /** Root-mean-square error of B̂ over the table, relative to s_B (module comment): the measure the order is chosen by. */
  readonly dampingError: number;
  /** Root-mean-square error of Â over the table, relative to s_A. */
  readonly addedMassError: number;
  /** Largest error of B̂ over the table, relative to s_B (for information: single noisy table points dominate it). */
  readonly dampingMaxError: number;
  /** Largest error of Â over the table, relative to s_A. */
  readonly addedMassMaxError: number;
}

/** An entry before its errors are known. */
type FitEntryCore = Omit<RadiationFitEntry, 'passive' | 'dampingError' | 'addedMassError' | 'dampingMaxError' | 'addedMassMaxError'>;

/**
 * The fitted radiation memory of a database: A∞ and one rational approximation per significant entry; its
 * realisation is the state-space model the {@link CumminsModel} integrates. Build with {@link fitRadiationStateSpace}.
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

  /** @internal Use {@link fitRadiationStateSpace}. */
  constructor(dofCount: number, addedMassInfinity: Float64Array, source: 'database' | 'ogilvie', entries: RadiationFitEntry[], tolerance: number, omega: Float64Array, sections: RadiationFitSection[] = []) {
    this.dofCount = dofCount;
    this.addedMassInfinity = addedMassInfinity;
    this.addedMassInfinitySource = source;
    this.entries = entries;
    this.tolerance = tolerance;
    this.omega = omega;
    this.sections = sections;
    this.lookup = new Map(entries.map((e) => [e.row * dofCount + e.col, e]));
    this.diagnostics = { form: sections.length > 0 ? 'matrix' : 'entrywise', dampingError: 0, addedMassError: 0, diagonalDampingError: 0, diagonalAddedMassError: 0, dampingProjection: 0, projectedFrequencies: [], addedMassInfinity: source, addedMassInfinityCorrection: 0 };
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
    const n = this.dofCount;
    for (const s of this.sections) {
      let weight = 0;
      for (let r = 0; r < s.values.length; r++) weight += s.values[r]! * s.vectors[r * n + i]! * s.vectors[r * n + j]!;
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

  /** Fitted retardation kernel K̂_ij(t) = Σ r e^{pt} [kg/s² …] at t ≥ 0 [s]. */
  kernel(t: number, i: number, j: number): number {
    const e = this.entry(i, j);
    let value = 0;
    const n = this.dofCount;
    for (const s of this.sections) {
      let weight = 0;
      for (let r = 0; r < s.values.length; r++) weight += s.values[r]! * s.vectors[r * n + i]! * s.vectors[r * n + j]!;
      // h(t) = e^{−ζω₀t} (cos ω_d t − ζω₀/ω_d sin ω_d t), ω_d = ω₀√(1 − ζ²)
      const decay = s.dampingRatio * s.naturalFrequency;
      const wd = s.naturalFrequency * Math.sqrt(1 - s.dampingRatio * s.dampingRatio);
      value += weight * Math.exp(-decay * t) * (Math.cos(wd * t) - (decay / wd) * Math.sin(wd * t));
    }
    if (!e) return value;
    for (let k = 0; k < e.realPoles.length; k++) value += e.realResidues[k]! * Math.exp(e.realPoles[k]! * t);
    for (let k = 0; k < e.pairPoles.length; k += 2) {
      const decay = Math.exp(e.pairPoles[k]! * t);
      const wt = e.pairPoles[k + 1]! * t;
      value += 2 * decay * (e.pairResidues[k]! * Math.cos(wt) - e.pairResidues[k + 1]! * Math.sin(wt));
    }
    return value;
  }
}

function entryTransfer(e: RadiationFitEntry, omega: number): Complex {
  let re = 0;
  let im = 0;
  for (let k = 0; k < e.realPoles.length; k++) {
    // r / (iω − a)
    const a = e.realPoles[k]!;
    const d = a * a + omega * omega;
    re += (-a * e.realResidues[k]!) / d;
    im += (-omega * e.realResidues[k]!) / d;
  }
  for (let k = 0; k < e.pairPoles.length; k += 2) {
    const pr = e.pairPoles[k]!;
    const pi = e.pairPoles[k + 1]!;
    const rr = e.pairResidues[k]!;
    const ri = e.pairResidues[k + 1]!;
    for (const sign of [1, -1]) {
      // (rr + i·sign·ri) / (iω − (pr + i·sign·pi))
      const dr = -pr;
      const di = omega - sign * pi;
      const d = dr * dr + di * di;
      const nr = rr;
      const ni = sign * ri;
      re += (nr * dr + ni * di) / d;
      im += (ni * dr - nr * di) / d;
    }
  }
  return { re, im };
}

/** K̂ without the direct term, plus the direct term: what the table's K = B + iω(A − A∞) is compared with. */
function entryTransferWithDirect(e: FitEntryCore, omega: number): Complex {
  const value = entryTransfer(e as RadiationFitEntry, omega);
  return { re: value.re, im: value.im + omega * e.addedMassCorrection };
}

// ---------------------------------------------------------------------------------------------------------
// Vector fitting in the normalised frequency ω' = ω/ω_max, values normalised by s_B.

/** A pole set: real poles and complex pairs (Im > 0). */
interface Poles {
  real: number[];
  pairs: { re: number; im: number }[];
  /** With a direct term d·s (a correction of A∞ by d) as the last basis function. */
  direct?: boolean;
}

function basisSize(poles: Poles): number {
  return poles.real.length + 2 * poles.pairs.length + (poles.direct ? 1 : 0);
}

/** φ_m(iw) of the real basis into (re, im) arrays: 1/(s − a); 1/(s − p) + 1/(s − p̄); i/(s − p) − i/(s − p̄). */
function basis(poles: Poles, w: number, re: Float64Array, im: Float64Array): void {
  let m = 0;
  for (const a of poles.real) {
    const d = a * a + w * w;
    re[m] = -a / d;
    im[m] = -w / d;
    m++;
  }
  for (const p of poles.pairs) {
    // 1/(iw − p) = (−pr − i(w − pi)) / (pr² + (w − pi)²)
    const d1 = p.re * p.re + (w - p.im) * (w - p.im);
    const d2 = p.re * p.re + (w + p.im) * (w + p.im);
    const ar = -p.re / d1;
    const ai = -(w - p.im) / d1;
    const br = -p.re / d2;
    const bi = -(w + p.im) / d2;
    re[m] = ar + br;
    im[m] = ai + bi;
    // i·a − i·b = (−ai + bi) + i(ar − br)
    re[m + 1] = -ai + bi;
    im[m + 1] = ar - br;
    m += 2;
  }
  if (poles.direct) {
    re[m] = 0;
    im[m] = w;
  }
}

/** Zeros of σ(s) = 1 + Σ ρ_j/(s − q_j) (all poles q_j, conjugates included) by Aberth–Ehrlich iteration on D(s)σ(s). */
function sigmaZeros(q: Complex[], rho: Complex[]): Complex[] {
  const n = q.length;
  const z: Complex[] = q.map((p, k) => {
    const size = Math.hypot(p.re, p.im) || 1;
    const angle = 0.7 + 2.3 * k;
    return { re: p.re + 0.05 * size * Math.cos(angle), im: p.im + 0.05 * size * Math.sin(angle) };
  });
  for (let iteration = 0; iteration < 300; iteration++) {
    let moved = 0;
    for (let k = 0; k < n; k++) {
      const zk = z[k]!;
      // g = Σ 1/(z − q) + σ'/σ
      let gr = 0, gi = 0, sr = 1, si = 0, dr = 0, di = 0;
      for (let j = 0; j < n; j++) {
        const xr = zk.re - q[j]!.re;
        const xi = zk.im - q[j]!.im;
        const d = xr * xr + xi * xi;
        const ir = xr / d;
        const ii = -xi / d; // 1/(z − q)
        gr += ir;
        gi += ii;
        // ρ/(z − q) and −ρ/(z − q)²
        const tr = rho[j]!.re * ir - rho[j]!.im * ii;
        const ti = rho[j]!.re * ii + rho[j]!.im * ir;
        sr += tr;
        si += ti;
        dr -= tr * ir - ti * ii;
        di -= tr * ii + ti * ir;
      }
      const sd = sr * sr + si * si;
      gr += (dr * sr + di * si) / sd;
      gi += (di * sr - dr * si) / sd;
      // Aberth correction: subtract Σ_{j≠k} 1/(z_k − z_j)
      for (let j = 0; j < n; j++) {
        if (j === k) continue;
        const xr = zk.re - z[j]!.re;
        const xi = zk.im - z[j]!.im;
        const d = xr * xr + xi * xi;
        if (d === 0) continue;
        gr -= xr / d;
        gi -= -xi / d;
      }
      const gd = gr * gr + gi * gi;
      if (!(gd > 0) || !Number.isFinite(gd)) continue;
      const stepRe = gr / gd;
      const stepIm = -gi / gd;
      zk.re -= stepRe;
      zk.im -= stepIm;
      moved = Math.max(moved, Math.hypot(stepRe, stepIm) / (Math.hypot(zk.re, zk.im) || 1));
    }
    if (moved < 1e-13) break;
  }
  return z;
}

/** Stable poles from zeros: reflect the right half-plane, split into real poles and pairs. */
function polesFromZeros(zeros: Complex[]): Poles {
  const out: Poles = { real: [], pairs: [] };
  for (const z of zeros) {
    const size = Math.hypot(z.re, z.im);
    const re = -Math.max(Math.abs(z.re), 1e-6 * size);
    if (Math.abs(z.im) <= 1e-7 * size) out.real.push(re);
    else if (z.im > 0) out.pairs.push({ re, im: z.im });
  }
  return out;
}

/** Data of one entry in normalised units, with the row weights of the real and imaginary equations. */
interface FitData {
  w: Float64Array;
  fre: Float64Array;
  fim: Float64Array;
  weightRe: Float64Array;
  weightIm: Float64Array;
}

/** One vector-fitting pass: new poles from the current ones. */
function relocate(data: FitData, poles: Poles): Poles {
  const size = basisSize({ ...poles, direct: false });
  const numerator = basisSize(poles);
  const rows = 2 * data.w.length;
  const cols = numerator + size;
  const a = new Float64Array(rows * cols);
  const b = new Float64Array(rows);
  const re = new Float64Array(numerator);
  const im = new Float64Array(numerator);
  for (let k = 0; k < data.w.length; k++) {
    basis(poles, data.w[k]!, re, im);
    const fr = data.fre[k]!;
    const fi = data.fim[k]!;
    const wr = data.weightRe[k]!;
    const wi = data.weightIm[k]!;
    for (let m = 0; m < numerator; m++) {
      a[(2 * k) * cols + m] = wr * re[m]!;
      a[(2 * k + 1) * cols + m] = wi * im[m]!;
    }
    for (let m = 0; m < size; m++) {
      // c·φ − f·c̃·φ = f
      a[(2 * k) * cols + numerator + m] = -wr * (fr * re[m]! - fi * im[m]!);
      a[(2 * k + 1) * cols + numerator + m] = -wi * (fr * im[m]! + fi * re[m]!);
    }
    b[2 * k] = wr * fr;
    b[2 * k + 1] = wi * fi;
  }
  const x = leastSquares(a, b, rows, cols, new Float64Array(cols));
  // σ residues per complex pole.
  const q: Complex[] = [];
  const rho: Complex[] = [];
  let m = numerator;
  for (const p of poles.real) {
    q.push({ re: p, im: 0 });
    rho.push({ re: x[m]!, im: 0 });
    m++;
  }
  for (const p of poles.pairs) {
    q.push({ re: p.re, im: p.im }, { re: p.re, im: -p.im });
    rho.push({ re: x[m]!, im: x[m + 1]! }, { re: x[m]!, im: -x[m + 1]! });
    m += 2;
  }
  return { ...polesFromZeros(sigmaZeros(q, rho)), direct: poles.direct ?? false };
}

/** Negative Re K̂_ii down to this fraction of s_B counts as round-off, not as a passivity violation. */
const PASSIVITY_SLACK = 1e-5;

/** Normalised grid on which passivity of a diagonal entry is checked: 0 … 20 (times the highest table frequency). */
const PASSIVITY_GRID = ((): Float64Array => {
  const out = new Float64Array(401);
  for (let k = 1; k < out.length; k++) out[k] = 0.005 * Math.pow(4000, (k - 1) / (out.length - 2));
  return out;
})();

/**
 * Residues with the poles fixed: weighted least squares, K̂(0) = 0, and (diagonal entries) passivity equations.
 * The row weights are then updated by Lawson's rule (w ← w·|error|, renormalised; Lawson 1961, see Rice & Usow 1968,
 * Math. Comp. 22), which drives the least-squares solution towards the smallest largest error, the measure of
 * the fit; the best of the rounds is kept.
 */
function residues(data: FitData, poles: Poles, passive: boolean): { x: Float64Array; passive: boolean; error: number } {
  const size = basisSize(poles);
  const count = data.w.length;
  const re = new Float64Array(size);
  const im = new Float64Array(size);
  const basisRe = new Float64Array(count * size);
  const basisIm = new Float64Array(count * size);
  for (let k = 0; k < count; k++) {
    basis(poles, data.w[k]!, re, im);
    basisRe.set(re, k * size);
    basisIm.set(im, k * size);
  }
  const zeroRe = new Float64Array(size);
  basis(poles, 0, zeroRe, im);
  // The dense grid plus, around each lightly damped pair, its resonance ω = Im p and the half-power points Im p ± |Re p|,
  // where a narrow negative lobe of Re K̂ would hide between grid points.
  const grid = Array.from(PASSIVITY_GRID);
  for (const p of poles.pairs) grid.push(p.im, Math.max(0, p.im - Math.abs(p.re)), p.im + Math.abs(p.re), Math.max(0, p.im - 0.3 * Math.abs(p.re)), p.im + 0.3 * Math.abs(p.re));
  const gridRe = new Float64Array(grid.length * size);
  for (let g = 0; g < grid.length; g++) {
    basis(poles, grid[g]!, re, im);
    gridRe.set(re, g * size);
  }
  const lawsonRe = new Float64Array(count).fill(1);
  const lawsonIm = new Float64Array(count).fill(1);
  const extra: number[] = []; // grid indices of passivity rows
  let best: { x: Float64Array; passive: boolean; error: number } | null = null;
  for (let round = 0; round < 30; round++) {
    let largestWeight = 0;
    for (let k = 0; k < count; k++) largestWeight = Math.max(largestWeight, data.weightRe[k]! * lawsonRe[k]!, data.weightIm[k]! * lawsonIm[k]!);
    const rows = 2 * count + 1 + extra.length;
    const a = new Float64Array(rows * size);
    const b = new Float64Array(rows);
    for (let k = 0; k < count; k++) {
      const wr = data.weightRe[k]! * lawsonRe[k]!;
      const wi = data.weightIm[k]! * lawsonIm[k]!;
      for (let m = 0; m < size; m++) {
        a[(2 * k) * size + m] = wr * basisRe[k * size + m]!;
        a[(2 * k + 1) * size + m] = wi * basisIm[k * size + m]!;
      }
      b[2 * k] = wr * data.fre[k]!;
      b[2 * k + 1] = wi * data.fim[k]!;
    }
    let row = 2 * count;
    for (let m = 0; m < size; m++) a[row * size + m] = 1e4 * largestWeight * zeroRe[m]!;
    row++;
    for (const g of extra) {
      for (let m = 0; m < size; m++) a[row * size + m] = 10 * largestWeight * gridRe[g * size + m]!;
      b[row] = 10 * largestWeight * 1e-3;
      row++;
    }
    const x = leastSquares(a, b, rows, size, new Float64Array(size));
    let isPassive = true;
    if (passive) {
      for (let g = 0; g < grid.length; g++) {
        let value = 0;
        for (let m = 0; m < size; m++) value += x[m]! * gridRe[g * size + m]!;
        if (value < -PASSIVITY_SLACK) {
          isPassive = false;
          if (!extra.includes(g)) extra.push(g);
        }
      }
    }
    // Errors in the measure of the fit (weights of the data rows without Lawson's factors).
    let error = 0;
    let sumRe = 0;
    let sumIm = 0;
    const errRe = new Float64Array(count);
    const errIm = new Float64Array(count);
    for (let k = 0; k < count; k++) {
      let vr = 0;
      let vi = 0;
      for (let m = 0; m < size; m++) {
        vr += x[m]! * basisRe[k * size + m]!;
        vi += x[m]! * basisIm[k * size + m]!;
      }
      errRe[k] = Math.abs(vr - data.fre[k]!) * data.weightRe[k]!;
      errIm[k] = Math.abs(vi - data.fim[k]!) * data.weightIm[k]!;
      error = Math.max(error, errRe[k]!, errIm[k]!);
      sumRe += lawsonRe[k]! * errRe[k]!;
      sumIm += lawsonIm[k]! * errIm[k]!;
    }
    if (isPassive && (!best || !best.passive || error < best.error)) best = { x, passive: true, error };
    else if (!best) best = { x, passive: false, error };
    if (!isPassive) continue;
    for (let k = 0; k < count; k++) {
      lawsonRe[k] = Math.max(1e-3, (count * lawsonRe[k]! * errRe[k]!) / (sumRe || 1));
      lawsonIm[k] = Math.max(1e-3, (count * lawsonIm[k]! * errIm[k]!) / (sumIm || 1));
    }
  }
  return best!;
}

/**
 * Diagonal entries, passive by construction: K̂(s) = Σ_m c_m s / (s² − 2 Re(p_m) s + |p_m|²) with c_m ≥ 0 over the
 * complex pairs p_m of the vector-fitting poles. Each term is a damper–spring–mass section, positive real
 * (Re = c ω²(−2 Re p) / |D(iω)|² ≥ 0), zero at s = 0 and strictly proper, so their sum is too; the c_m are found by
 * non-negative least squares (Lawson & Hanson). In the pair basis of {@link basis} the term is the residue
 * c/2 − i c Re(p)/(2 Im p) at p.
 */
function oscillatorResidues(data: FitData, poles: Poles): { poles: Poles; x: Float64Array } {
  const pairs = poles.pairs;
  const m = pairs.length;
  const count = data.w.length;
  const rows = 2 * count;
  const a = new Float64Array(rows * m);
  const b = new Float64Array(rows);
  for (let k = 0; k < count; k++) {
    const w = data.w[k]!;
    for (let q = 0; q < m; q++) {
      // s / (s² + b1 s + b0) at s = iw: iw / (b0 − w² + i b1 w)
      const b1 = -2 * pairs[q]!.re;
      const b0 = pairs[q]!.re * pairs[q]!.re + pairs[q]!.im * pairs[q]!.im;
      const dr = b0 - w * w;
      const di = b1 * w;
      const d = dr * dr + di * di;
      a[(2 * k) * m + q] = data.weightRe[k]! * ((w * di) / d);
      a[(2 * k + 1) * m + q] = data.weightIm[k]! * ((w * dr) / d);
    }
    b[2 * k] = data.weightRe[k]! * data.fre[k]!;
    b[2 * k + 1] = data.weightIm[k]! * data.fim[k]!;
  }
  const c = nonNegativeLeastSquares(a, b, rows, m);
  const x = new Float64Array(2 * m);
  for (let q = 0; q < m; q++) {
    x[2 * q] = 0.5 * c[q]!;
    x[2 * q + 1] = (-0.5 * c[q]! * pairs[q]!.re) / pairs[q]!.im;
  }
  return { poles: { real: [], pairs }, x };
}

/** The pole–residue entry in physical units from normalised poles and real coefficients. */
function physicalEntry(row: number, col: number, poles: Poles, x: Float64Array, omegaScale: number, valueScale: number): FitEntryCore {
  const realPoles = Float64Array.from(poles.real, (p) => p * omegaScale);
  const realResidues = new Float64Array(poles.real.length);
  for (let k = 0; k < poles.real.length; k++) realResidues[k] = x[k]! * omegaScale * valueScale;
  const pairPoles = new Float64Array(2 * poles.pairs.length);
  const pairResidues = new Float64Array(2 * poles.pairs.length);
  let m = poles.real.length;
  for (let k = 0; k < poles.pairs.length; k++) {
    pairPoles[2 * k] = poles.pairs[k]!.re * omegaScale;
    pairPoles[2 * k + 1] = poles.pairs[k]!.im * omegaScale;
    // c'φ' + c''φ'' = (c' + i c'')/(s − p) + conj: residue c' + i c''
    pairResidues[2 * k] = x[m]! * omegaScale * valueScale;
    pairResidues[2 * k + 1] = x[m + 1]! * omegaScale * valueScale;
    m += 2;
  }
  const addedMassCorrection = poles.direct ? (x[m]! * valueScale) / omegaScale : 0;
  return { row, col, order: poles.real.length + 2 * poles.pairs.length, realPoles, realResidues, pairPoles, pairResidues, addedMassCorrection };
}

interface Scales {
  damping: Float64Array;
  addedMass: Float64Array;
}

function entryScales(samples: RadiationSamples): Scales {
  const n = samples.dofCount;
  const maxB = new Float64Array(n * n);
  const maxA = new Float64Array(n * n);
  for (let k = 0; k < samples.omega.length; k++) {
    for (let e = 0; e < n * n; e++) {
      maxB[e] = Math.max(maxB[e]!, Math.abs(samples.damping[k]![e]!));
      maxA[e] = Math.max(maxA[e]!, Math.abs(samples.addedMass[k]![e]!));
    }
  }
  const damping = new Float64Array(n * n);
  const addedMass = new Float64Array(n * n);
  for (let i = 0; i < n; i++) {
    for (let j = 0; j < n; j++) {
      damping[i * n + j] = Math.max(maxB[i * n + j]!, 0.01 * Math.sqrt(maxB[i * n + i]! * maxB[j * n + j]!));
      addedMass[i * n + j] = Math.max(maxA[i * n + j]!, 0.01 * Math.sqrt(maxA[i * n + i]! * maxA[j * n + j]!));
    }
  }
  return { damping, addedMass };
}

/** Errors of a fitted entry against the table entry e, relative to its scales: root mean square and largest over the table. */
function entryErrors(entry: FitEntryCore, samples: RadiationSamples, infinity: Float64Array, scales: Scales, e: number): { damping: number; addedMass: number; dampingMax: number; addedMassMax: number } {
  let dampingMax = 0;
  let addedMassMax = 0;
  let dampingSquares = 0;
  let addedMassSquares = 0;
  const count = samples.omega.length;
  for (let k = 0; k < count; k++) {
    const w = samples.omega[k]!;
    const value = entryTransferWithDirect(entry, w);
    // A passive fit cannot follow negative diagonal damping (a BEM artefact): it is judged against zero there.
    const target = e % (samples.dofCount + 1) === 0 ? Math.max(0, samples.damping[k]![e]!) : samples.damping[k]![e]!;
    const db = Math.abs(value.re - target) / scales.damping[e]!;
    const da = Math.abs(infinity[e]! + value.im / w - samples.addedMass[k]![e]!) / scales.addedMass[e]!;
    dampingMax = Math.max(dampingMax, db);
    addedMassMax = Math.max(addedMassMax, da);
    dampingSquares += db * db;
    addedMassSquares += da * da;
  }
  return { damping: Math.sqrt(dampingSquares / count), addedMass: Math.sqrt(addedMassSquares / count), dampingMax, addedMassMax };
}

/** The entrywise fit: one stable rational approximation per significant entry, of the lowest even order within `tolerance`. */
function fitEntrywise(db: HydroDatabase, options: RadiationFitOptions): RadiationStateSpace {
  const { tolerance = 0.02, maxOrder = 24, allowNonPassive = false, passiveFallback = false } = options;
  if (!(tolerance > 0) || !Number.isFinite(tolerance)) throw new VesselHydroError('cummins.invalid-option', `fitRadiationStateSpace: tolerance must be a positive fraction (0.02 = 2 %), got ${tolerance}.`, { field: 'tolerance' });
  if (!Number.isInteger(maxOrder) || maxOrder < 2) throw new VesselHydroError('cummins.invalid-option', `fitRadiationStateSpace: maxOrder must be an integer ≥ 2, got ${maxOrder}.`, { field: 'maxOrder' });
  const samples = radiationSamples(db);
  const n = samples.dofCount;
  const source = options.addedMassInfinity ?? (db.addedMassInfiniteFrequencyFlat ? 'database' : 'ogilvie');
  const infinity = source === 'database' && db.addedMassInfiniteFrequencyFlat
    ? Float64Array.from(db.addedMassInfiniteFrequencyFlat)
    : radiationKernels(db, { addedMassInfinity: source }).addedMassInfinity;
  const scales = entryScales(samples);
  const count = samples.omega.length;
  const omegaScale = samples.omega[count - 1]!;
  const entries: RadiationFitEntry[] = [];
  for (let i = 0; i < n; i++) {
    for (let j = 0; j < n; j++) {
      const eij = i * n + j;
      const sB = scales.damping[eij]!;
      const sA = scales.addedMass[eij]!;
      const data: FitData = { w: new Float64Array(count), fre: new Float64Array(count), fim: new Float64Array(count), weightRe: new Float64Array(count), weightIm: new Float64Array(count) };
      let largest = 0;
      for (let k = 0; k < count; k++) {
        const w = samples.omega[k]!;
        let b = samples.damping[k]![eij]!;
        if (i === j) b = Math.max(0, b);
        const a = samples.addedMass[k]![eij]! - infinity[eij]!;
        data.w[k] = w / omegaScale;
        data.fre[k] = b / sB;
        data.fim[k] = (w * a) / sB;
        data.weightRe[k] = 1;
        data.weightIm[k] = sB / (w * sA);
        largest = Math.max(largest, Math.abs(b) / sB, Math.abs(a) / sA);
      }
      // A negligible entry (all of it within a tenth of the tolerance) stays zero.
      if (largest <= NEGLIGIBLE) continue;
      let bestPassive: { entry: FitEntryCore; damping: number; addedMass: number; dampingMax: number; addedMassMax: number; passive: boolean } | null = null;
      let best: { entry: FitEntryCore; damping: number; addedMass: number; dampingMax: number; addedMassMax: number; passive: boolean } | null = null;
      // Vector fitting needs at least as many real equations (2 per frequency) as unknowns (2 per state).
      const highest = Math.min(maxOrder, 2 * Math.floor((count - 2) / 2));
      for (let order = 2; order <= highest; order += 2) {
        let poles: Poles = { real: [], pairs: [], direct: false };
        const lowest = data.w[0]!;
        for (let m = 0; m < order / 2; m++) {
          const im = order === 2 ? 0.5 * (lowest + 1) : lowest + ((1.2 - lowest) * m) / (order / 2 - 1);
          poles.pairs.push({ re: -0.1 * im, im });
        }
        for (let iteration = 0; iteration < 12; iteration++) {
          const next = relocate(data, poles);
          if (basisSize(next) === 0) break;
          poles = next;
        }
        // Diagonal entries: the general fit with passivity enforced, and the oscillator form (passive by construction);
        // the passive one with the smaller error is kept. Off-diagonal entries need not be passive on their own.
        const candidates: { poles: Poles; x: Float64Array; passive: boolean }[] = [];
        const general = residues(data, poles, i === j);
        candidates.push({ poles, x: general.x, passive: general.passive });
        if (i === j) {
          const oscillators = oscillatorResidues(data, poles);
          candidates.push({ poles: oscillators.poles, x: oscillators.x, passive: true });
        }
        let chosen: { entry: FitEntryCore; damping: number; addedMass: number; dampingMax: number; addedMassMax: number; passive: boolean } | null = null;
        for (const candidate of candidates) {
          const entry = physicalEntry(i, j, candidate.poles, candidate.x, omegaScale, sB);
          const errors = entryErrors(entry, samples, infinity, scales, eij);
          const better = !chosen || (candidate.passive && !chosen.passive) || (candidate.passive === chosen.passive && Math.max(errors.damping, errors.addedMass) < Math.max(chosen.damping, chosen.addedMass));
          if (better) chosen = { entry, ...errors, passive: candidate.passive };
        }
        const fit = { passive: chosen!.passive };
        const { entry, damping, addedMass, dampingMax, addedMassMax } = chosen!;
        if (fit.passive && (!bestPassive || Math.max(damping, addedMass) < Math.max(bestPassive.damping, bestPassive.addedMass))) bestPassive = { entry, damping, addedMass, dampingMax, addedMassMax, passive: true };
        const usable = fit.passive || allowNonPassive;
        const bestUsable = best !== null && (best.passive || allowNonPassive);
        if (!best || (usable && (!bestUsable || Math.max(damping, addedMass) < Math.max(best.damping, best.addedMass)))) best = { entry, damping, addedMass, dampingMax, addedMassMax, passive: fit.passive };
        if (usable && damping <= tolerance && addedMass <= tolerance) break;
      }
      if (best && passiveFallback && i === j && !(best.passive && best.damping <= tolerance && best.addedMass <= tolerance) && bestPassive) best = bestPassive;
      const fallback = passiveFallback && i === j && best !== null && best.passive;
      if (!fallback && (!best || (!best.passive && !allowNonPassive) || best.damping > tolerance || best.addedMass > tolerance)) {
        const what = i === j ? dofLabel(i, n) : `${dofLabel(i, n)} – ${dofLabel(j, n)}`;
        const reached = best ? `B within ${(100 * best.damping).toFixed(2)} %, A within ${(100 * best.addedMass).toFixed(2)} %${best.passive ? '' : ', not passive'}` : 'no fit';
        throw new VesselHydroError('cummins.fit-error', `fitRadiationStateSpace: the radiation memory of ${what} cannot be fitted within ${(100 * tolerance).toFixed(2)} % with up to ${maxOrder} states (best: ${reached}); raise maxOrder or tolerance, keep the best passive fit (passiveFallback), or check the table for spikes (irregular frequencies, gap resonances).`, { field: `database.damping[${i}][${j}]` });
      }
      if (!best) continue; // unreachable: the check above throws when no fit exists
      entries.push({ ...best.entry, passive: best.passive, dampingError: best.damping, addedMassError: best.addedMass, dampingMaxError: best.dampingMax, addedMassMaxError: best.addedMassMax });
    }
  }
  return new RadiationStateSpace(n, infinity, source, entries, tolerance, Float64Array.from(samples.omega));
}

/**
 * Fits the radiation memory of `db`: entrywise (module comment) or as a whole matrix, passive by construction
 * (radiationMatrixFit.ts), as chosen by {@link RadiationFitOptions.form}; {@link RadiationStateSpace.diagnostics} tells
 * which, the errors reached, and whether the table's damping had to be projected.
 * @throws VesselHydroError `cummins.fit-error` naming the entry, the order tried and the errors reached when the fit
 *   cannot meet the tolerance (entrywise: no order up to `maxOrder`; matrix: the damping or added-mass error of the
 *   diagonal); the errors of `radiationSamples` for a database without the needed periods; `cummins.invalid-option`
 *   for a bad tolerance, order or form
 */
export function fitRadiationStateSpace(db: HydroDatabase, options: RadiationFitOptions = {}): RadiationStateSpace {
  const form = options.form ?? 'auto';
  if (form !== 'auto' && form !== 'entrywise' && form !== 'matrix') throw new VesselHydroError('cummins.invalid-option', `fitRadiationStateSpace: form must be 'auto', 'entrywise' or 'matrix', got '${String(form)}'.`, { field: 'form' });
  let entrywiseError: VesselHydroError | null = null;
  if (form === 'entrywise' || (form === 'auto' && db.dofCount <= 6)) {
    try {
      const fit = fitEntrywise(db, options);
      if (form === 'entrywise' || fit.matrixPassivity().margin >= -MATRIX_PASSIVITY_SLACK) return withDiagnostics(fit, radiationSamples(db), null);
    } catch (error) {
      if (form === 'entrywise' || !(error instanceof VesselHydroError) || error.code !== 'cummins.fit-error') throw error;
      entrywiseError = error;
    }
  }
  try {
    return fitMatrix(db, options);
  } catch (error) {
    // When neither form reaches the tolerance, the entrywise error (which names the entry) is the more useful one.
    if (entrywiseError && error instanceof VesselHydroError && error.code === 'cummins.fit-error') throw entrywiseError;
    throw error;
  }
}

/** An entrywise fit whose whole matrix has a Hermitian part above −this × the largest damping counts as passive (round-off). */
const MATRIX_PASSIVITY_SLACK = 1e-3;

function fitMatrix(db: HydroDatabase, options: RadiationFitOptions): RadiationStateSpace {
  const { tolerance = 0.02 } = options;
  if (!(tolerance > 0) || !Number.isFinite(tolerance)) throw new VesselHydroError('cummins.invalid-option', `fitRadiationStateSpace: tolerance must be a positive fraction (0.02 = 2 %), got ${tolerance}.`, { field: 'tolerance' });
  const samples = radiationSamples(db);
  const n = samples.dofCount;
  const source = options.addedMassInfinity ?? (db.addedMassInfiniteFrequencyFlat ? 'database' : 'ogilvie');
  const infinity = source === 'database' && db.addedMassInfiniteFrequencyFlat
    ? Float64Array.from(db.addedMassInfiniteFrequencyFlat)
    : radiationKernels(db, { addedMassInfinity: source }).addedMassInfinity;
  const estimate = options.estimateAddedMassInfinity ?? false;
  // Poles: those vector fitting finds for the diagonal entries (complex pairs as sections of their ω₀ and ζ).
  const poles: { frequency: number; ratio: number }[] = [];
  if (options.poles !== 'dictionary') {
    let entrywise: RadiationStateSpace | null = null;
    try {
      entrywise = fitEntrywise(db, { ...options, passiveFallback: true, allowNonPassive: true, tolerance: Math.min(tolerance, 0.02) });
    } catch (error) {
      if (!(error instanceof VesselHydroError) || error.code !== 'cummins.fit-error') throw error;
    }
    for (const e of entrywise?.entries ?? []) {
      if (e.row !== e.col && options.poles !== 'all') continue;
      for (let k = 0; k < e.pairPoles.length; k += 2) {
        const size = Math.hypot(e.pairPoles[k]!, e.pairPoles[k + 1]!);
        const ratio = -e.pairPoles[k]! / size;
        if (ratio > 0 && ratio < 0.99 && !poles.some((p) => Math.abs(p.frequency / size - 1) < 0.01 && Math.abs(p.ratio - ratio) < 0.01)) poles.push({ frequency: size, ratio });
      }
    }
  }
  const result = fitRadiationMatrix(samples, infinity, estimate, poles);
  const corrected = Float64Array.from(infinity, (v, k) => v + result.addedMassCorrection[k]!);
  let correction = 0;
  for (let d = 0; d < n; d++) correction = Math.max(correction, Math.abs(result.addedMassCorrection[d * n + d]!) / Math.abs(infinity[d * n + d]! || 1));
  const fit = new RadiationStateSpace(n, corrected, source, [], tolerance, Float64Array.from(samples.omega), result.sections);
  withDiagnostics(fit, samples, { projection: result.dampingProjection, frequencies: result.projectedFrequencies, estimated: estimate, correction });
  const d = fit.diagnostics;
  if (d.diagonalDampingError > tolerance || d.diagonalAddedMassError > tolerance) {
    throw new VesselHydroError('cummins.fit-error', `fitRadiationStateSpace: the matrix fit of the radiation memory reaches B within ${(100 * d.diagonalDampingError).toFixed(2)} % and A within ${(100 * d.diagonalAddedMassError).toFixed(2)} % (RMS over the table, worst diagonal entry), not ${(100 * tolerance).toFixed(2)} %; raise the tolerance or check the table for spikes (irregular frequencies, gap resonances).`, { field: 'database.damping' });
  }
  return fit;
}

/** Fills the fit's diagnostics: errors in the matrix measure against the table as it is (diagonal damping below zero judged as zero). */
function withDiagnostics(fit: RadiationStateSpace, samples: RadiationSamples, matrix: { projection: number; frequencies: number[]; estimated: boolean; correction: number } | null): RadiationStateSpace {
  const n = samples.dofCount;
  const count = samples.omega.length;
  const sB = new Float64Array(n);
  const sA = new Float64Array(n);
  for (let k = 0; k < count; k++) {
    for (let d = 0; d < n; d++) {
      sB[d] = Math.max(sB[d]!, samples.damping[k]![d * n + d]!);
      sA[d] = Math.max(sA[d]!, Math.abs(samples.addedMass[k]![d * n + d]!));
    }
  }
  let dampingError = 0;
  let addedMassError = 0;
  let diagonalDampingError = 0;
  let diagonalAddedMassError = 0;
  for (let i = 0; i < n; i++) {
    for (let j = 0; j < n; j++) {
      const scaleB = Math.sqrt(sB[i]! * sB[j]!);
      const scaleA = Math.sqrt(sA[i]! * sA[j]!);
      if (!(scaleB > 0) || !(scaleA > 0)) continue;
      let b2 = 0;
      let a2 = 0;
      for (let k = 0; k < count; k++) {
        const w = samples.omega[k]!;
        const value = fit.transfer(w, i, j);
        const table = samples.damping[k]![i * n + j]!;
        const target = i === j ? Math.max(0, table) : table;
        b2 += ((value.re - target) / scaleB) ** 2;
        a2 += ((fit.addedMassInfinity[i * n + j]! + value.im / w - samples.addedMass[k]![i * n + j]!) / scaleA) ** 2;
      }
      const eb = Math.sqrt(b2 / count);
      const ea = Math.sqrt(a2 / count);
      dampingError = Math.max(dampingError, eb);
      addedMassError = Math.max(addedMassError, ea);
      if (i === j) {
        diagonalDampingError = Math.max(diagonalDampingError, eb);
        diagonalAddedMassError = Math.max(diagonalAddedMassError, ea);
      }
    }
  }
  const source = fit.addedMassInfinitySource;
  (fit as { diagnostics: RadiationFitDiagnostics }).diagnostics = {
    form: matrix ? 'matrix' : 'entrywise',
    dampingError,
    addedMassError,
    diagonalDampingError,
    diagonalAddedMassError,
    dampingProjection: matrix?.projection ?? 0,
    projectedFrequencies: matrix?.frequencies ?? [],
    addedMassInfinity: matrix?.estimated ? `${source} + fit` : source,
    addedMassInfinityCorrection: matrix?.correction ?? 0,
  };
  return fit;
}
