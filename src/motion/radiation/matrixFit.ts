/**
 * Matrix fit of the radiation memory, passive by construction. The whole 6N×6N transfer matrix
 *
 *   K(iω) = B(ω) + iω (A(ω) − A∞)
 *
 * is approximated by K̂(s) = Σ_k P_k h_k(s) + s ΔA∞ over a fixed dictionary of damper–spring–mass sections
 * h_k(s) = s / (s² + 2ζ_k ω_k s + ω_k²) (natural frequencies spaced geometrically from half the lowest to three times the
 * highest table frequency, a few damping ratios), each positive real (Re h_k(iω) = 2ζ_k ω_k ω² / |D_k(iω)|² ≥ 0), with
 * real symmetric positive semidefinite weight matrices P_k. For any velocity history the power the bodies give the fluid
 * is then Σ_k ẋᵀ P_k Re h_k ẋ ≥ 0 at every frequency: the coupled model cannot create energy, whatever the couplings.
 * ΔA∞ (optional) is the joint estimate of a correction of A∞ (a direct term, energy neutral).
 *
 * The weights are found by weighted least squares over the table (damping errors relative to √(max B_ii max B_jj),
 * added-mass errors relative to √(max |A_ii| max |A_jj|)) with the constraint P_k ⪰ 0, by the alternating direction
 * method of multipliers (Boyd et al. 2011, "Distributed optimization and statistical learning via the alternating
 * direction method of multipliers", Found. Trends Mach. Learn. 3(1), Sect. 5: a least-squares step per matrix entry and
 * a projection of each P_k onto the positive semidefinite cone by its eigendecomposition, Higham 1988; the solver is
 * math/psdLeastSquares.ts). Sections whose weight stays negligible are dropped and the rest refitted. The table is first symmetrised, and where its damping
 * matrix has negative eigenvalues (BEM noise) it is projected onto the positive semidefinite cone: no passive model can
 * follow the negative part, and the diagnostics say where it was done.
 * @internal
 */
import { symmetricEigen } from '../../math/eigen.js';
import { projectPsd, psdScratch, type PsdScratch } from '../../math/psdProjection.js';
import { psdLeastSquares } from '../../math/psdLeastSquares.js';
import { dofScales, type RadiationSamples } from './samples.js';
import { sectionTransfer, type RadiationFitSection } from './section.js';

/** Largest and smallest damping ratio ζ of the dictionary sections, and their count per natural frequency. */
const DAMPING_RATIOS = [0.05, 0.15, 0.4, 0.8];
/** Weight of a coupling entry's error beside a diagonal one (1: the Frobenius norm of the scaled matrix error). */
const COUPLING_WEIGHT = 1;
/** Most iterations of the alternating-direction method per refit. */
const MAX_ITERATIONS = 400;
/** Ratio of neighbouring natural frequencies of the dictionary. */
const FREQUENCY_RATIO = 1.2;

/** The result of {@link fitRadiationMatrix}. */
export interface MatrixFitResult {
  sections: RadiationFitSection[];
  /** A∞ correction ΔA∞ row-major n×n (zero unless estimated). */
  addedMassCorrection: Float64Array;
  /** Largest negative eigenvalue of the symmetrised table damping, relative to the largest diagonal damping (0 when none). */
  dampingProjection: number;
  /** The table frequencies [rad/s] where the damping was projected. */
  projectedFrequencies: number[];
  /** Iterations of the alternating-direction method in the last refit. */
  iterations: number;
}

/** Natural frequencies and damping ratios of the candidate sections. */
interface Dictionary {
  frequency: number[];
  ratio: number[];
}

/** The fixed dictionary: ω₀ from half the lowest to three times the highest table frequency in steps of {@link FREQUENCY_RATIO}, each with every ratio of {@link DAMPING_RATIOS}. */
function dictionary(omega: Float64Array): Dictionary {
  const low = 0.5 * omega[0]!;
  const high = 3 * omega[omega.length - 1]!;
  const out: Dictionary = { frequency: [], ratio: [] };
  for (let w = low; w <= high * 1.0001; w *= FREQUENCY_RATIO) {
    for (const z of DAMPING_RATIOS) {
      out.frequency.push(w);
      out.ratio.push(z);
    }
  }
  return out;
}

/** DOF scales of the matrix fit: max B_dd (floored at 10⁻⁹ of the largest) and max |A_dd| per DOF, and D = diag(1/√max B_dd). */
interface MatrixScales {
  readonly damping: Float64Array;
  readonly addedMass: Float64Array;
  /** 1/√(max B_dd) per DOF: D B D weighs every DOF alike. */
  readonly scale: Float64Array;
}

function matrixScales(samples: RadiationSamples): MatrixScales {
  const n = samples.dofCount;
  const { damping, addedMass } = dofScales(samples);
  let largestDiagonal = 0;
  for (let d = 0; d < n; d++) largestDiagonal = Math.max(largestDiagonal, damping[d]!);
  for (let d = 0; d < n; d++) {
    if (!(damping[d]! > 1e-9 * largestDiagonal)) damping[d] = 1e-9 * largestDiagonal || 1;
    if (!(addedMass[d]! > 0)) addedMass[d] = 1;
  }
  return { damping, addedMass, scale: Float64Array.from(damping, (v) => 1 / Math.sqrt(v)) };
}

/** The table to fit: B symmetrised and projected onto the PSD cone, A − A∞ symmetrised, per frequency (row-major n×n). */
interface MatrixTable {
  readonly damping: Float64Array[];
  readonly added: Float64Array[];
  readonly dampingProjection: number;
  readonly projectedFrequencies: number[];
}

function matrixTable(samples: RadiationSamples, infinity: Float64Array, scale: Float64Array, scratch: PsdScratch): MatrixTable {
  const n = samples.dofCount;
  const damping: Float64Array[] = [];
  const added: Float64Array[] = [];
  let dampingProjection = 0;
  const projectedFrequencies: number[] = [];
  for (let m = 0; m < samples.omega.length; m++) {
    const b = new Float64Array(n * n);
    const a = new Float64Array(n * n);
    for (let i = 0; i < n; i++) {
      for (let j = 0; j < n; j++) {
        b[i * n + j] = 0.5 * (samples.damping[m]![i * n + j]! + samples.damping[m]![j * n + i]!);
        a[i * n + j] = 0.5 * (samples.addedMass[m]![i * n + j]! + samples.addedMass[m]![j * n + i]!) - 0.5 * (infinity[i * n + j]! + infinity[j * n + i]!);
      }
    }
    // Projected in the scaled metric D B D (D = diag(1/√max B_ii)), where every DOF counts alike.
    for (let i = 0; i < n; i++) for (let j = 0; j < n; j++) b[i * n + j] = b[i * n + j]! * scale[i]! * scale[j]!;
    const least = projectPsd(b, n, scratch);
    for (let i = 0; i < n; i++) for (let j = 0; j < n; j++) b[i * n + j] = b[i * n + j]! / (scale[i]! * scale[j]!);
    if (least < -1e-9) {
      dampingProjection = Math.min(dampingProjection, least);
      projectedFrequencies.push(samples.omega[m]!);
    }
    damping.push(b);
    added.push(a);
  }
  return { damping, added, dampingProjection, projectedFrequencies };
}

/** The basis at the table's frequencies: h_k of the active sections (columns normalised to a largest magnitude of one) and, when estimated, the direct term ω/ω_max. */
interface SectionBasis {
  readonly cols: number;
  /** Re and Im of column c at m·cols + c. */
  readonly re: Float64Array;
  readonly im: Float64Array;
  /** What each column was multiplied by. */
  readonly columnScale: Float64Array;
}

function sectionBasis(dict: Dictionary, active: readonly number[], omega: Float64Array, estimateInfinity: boolean): SectionBasis {
  const count = omega.length;
  const top = omega[count - 1]!;
  const K = active.length;
  const cols = K + (estimateInfinity ? 1 : 0);
  const re = new Float64Array(count * cols);
  const im = new Float64Array(count * cols);
  const columnScale = new Float64Array(cols);
  const h = new Float64Array(2);
  for (let c = 0; c < K; c++) {
    const k = active[c]!;
    let largest = 0;
    for (let m = 0; m < count; m++) {
      sectionTransfer(dict.frequency[k]!, dict.ratio[k]!, omega[m]!, h);
      re[m * cols + c] = h[0]!;
      im[m * cols + c] = h[1]!;
      largest = Math.max(largest, Math.hypot(h[0]!, h[1]!));
    }
    columnScale[c] = 1 / largest;
    for (let m = 0; m < count; m++) {
      re[m * cols + c] = re[m * cols + c]! / largest;
      im[m * cols + c] = im[m * cols + c]! / largest;
    }
  }
  if (estimateInfinity) {
    for (let m = 0; m < count; m++) im[m * cols + K] = omega[m]! / top;
    columnScale[K] = 1 / top;
  }
  return { cols, re, im, columnScale };
}

/**
 * Normal equations G_e, r_e of each entry (i ≤ j) of the weighted least-squares problem: damping in D B D, added mass
 * weighted by √(max B_ii max B_jj)/√(max |A_ii| max |A_jj|)/ω, couplings counted {@link COUPLING_WEIGHT} × 2.
 */
function normalEquations(samples: RadiationSamples, table: MatrixTable, scales: MatrixScales, basis: SectionBasis, pairs: readonly (readonly [number, number])[]): { grams: Float64Array[]; rhs: Float64Array[] } {
  const n = samples.dofCount;
  const { cols } = basis;
  const { damping: sB, addedMass: sA, scale } = scales;
  const grams: Float64Array[] = [];
  const rhs: Float64Array[] = [];
  for (const [i, j] of pairs) {
    const mult = i === j ? 1 : 2 * COUPLING_WEIGHT;
    const g = new Float64Array(cols * cols);
    const r = new Float64Array(cols);
    const norm = scale[i]! * scale[j]!;
    const aWeightBase = Math.sqrt(sB[i]! * sB[j]!) / Math.sqrt(sA[i]! * sA[j]!);
    for (let m = 0; m < samples.omega.length; m++) {
      const w = samples.omega[m]!;
      const yRe = norm * table.damping[m]![i * n + j]!;
      const yIm = norm * w * table.added[m]![i * n + j]!;
      const wIm = (aWeightBase / w) ** 2;
      for (let p = 0; p < cols; p++) {
        const pr = basis.re[m * cols + p]!;
        const pi = basis.im[m * cols + p]!;
        r[p] = r[p]! + mult * (pr * yRe + wIm * pi * yIm);
        for (let q = 0; q <= p; q++) g[p * cols + q] = g[p * cols + q]! + mult * (pr * basis.re[m * cols + q]! + wIm * pi * basis.im[m * cols + q]!);
      }
    }
    for (let p = 0; p < cols; p++) for (let q = 0; q < p; q++) g[q * cols + p] = g[p * cols + q]!;
    grams.push(g);
    rhs.push(r);
  }
  return { grams, rhs };
}

/**
 * Sections in physical units from the weights z of the first K columns: P = D⁻¹ Z D⁻¹ · columnScale, stored as its
 * eigenvalues above 10⁻⁷ (normalised units) and unit eigenvectors; also the largest eigenvalue of each Z.
 */
function sectionsOfWeights(z: Float64Array, pairs: readonly (readonly [number, number])[], basis: SectionBasis, K: number, scale: Float64Array, scratch: PsdScratch): { sections: { values: Float64Array; vectors: Float64Array }[]; magnitude: number[] } {
  const n = scale.length;
  const { cols } = basis;
  const { work, values, vectors } = scratch;
  const section = new Float64Array(n * n);
  const sections: { values: Float64Array; vectors: Float64Array }[] = [];
  const magnitude: number[] = [];
  for (let c = 0; c < K; c++) {
    for (let e = 0; e < pairs.length; e++) {
      const [i, j] = pairs[e]!;
      section[i * n + j] = z[e * cols + c]!;
      section[j * n + i] = z[e * cols + c]!;
    }
    work.set(section);
    symmetricEigen(work, n, values, vectors);
    let largest = 0;
    for (let k = 0; k < n; k++) largest = Math.max(largest, values[k]!);
    magnitude.push(largest);
    const kept: number[] = [];
    for (let k = 0; k < n; k++) if (values[k]! > 1e-7) kept.push(k);
    const vals = new Float64Array(kept.length);
    const vecs = new Float64Array(kept.length * n);
    kept.forEach((k, r) => {
      // λ v vᵀ in normalised units → physical: D⁻¹ v λ vᵀ D⁻¹ · columnScale; store unit vector and λ.
      let norm = 0;
      for (let d = 0; d < n; d++) norm += (vectors[d * n + k]! / scale[d]!) ** 2;
      norm = Math.sqrt(norm);
      for (let d = 0; d < n; d++) vecs[r * n + d] = vectors[d * n + k]! / scale[d]! / norm;
      vals[r] = values[k]! * norm * norm * basis.columnScale[c]!;
    });
    sections.push({ values: vals, vectors: vecs });
  }
  return { sections, magnitude };
}

/** ΔA∞ (row-major n×n, symmetric) from the direct-term column K of z; zero unless estimated. */
function addedMassCorrectionOf(z: Float64Array, pairs: readonly (readonly [number, number])[], basis: SectionBasis, K: number, scale: Float64Array, estimated: boolean): Float64Array {
  const n = scale.length;
  const out = new Float64Array(n * n);
  if (!estimated) return out;
  for (let e = 0; e < pairs.length; e++) {
    const [i, j] = pairs[e]!;
    const value = (z[e * basis.cols + K]! * basis.columnScale[K]!) / (scale[i]! * scale[j]!);
    out[i * n + j] = value;
    out[j * n + i] = value;
  }
  return out;
}

/**
 * The matrix fit (module comment) of the radiation samples with A∞ `infinity`; `estimateInfinity` adds the joint ΔA∞.
 * Sections at `poles` when given, else at the fixed dictionary; up to three rounds, each dropping the sections whose
 * weight stays below 10⁻⁶ of the largest.
 * @internal
 */
export function fitRadiationMatrix(samples: RadiationSamples, infinity: Float64Array, estimateInfinity: boolean, poles: { frequency: number; ratio: number }[] = []): MatrixFitResult {
  const n = samples.dofCount;
  const scratch = psdScratch(n);
  const scales = matrixScales(samples);
  const table = matrixTable(samples, infinity, scales.scale, scratch);
  const pairs: [number, number][] = [];
  for (let i = 0; i < n; i++) for (let j = i; j < n; j++) pairs.push([i, j]);
  const dict = poles.length > 0 ? { frequency: poles.map((p) => p.frequency), ratio: poles.map((p) => p.ratio) } : dictionary(samples.omega);
  let active = dict.frequency.map((_, k) => k);
  let result: MatrixFitResult | null = null;
  for (let round = 0; round < 3; round++) {
    const K = active.length;
    const basis = sectionBasis(dict, active, samples.omega, estimateInfinity);
    const { grams, rhs } = normalEquations(samples, table, scales, basis, pairs);
    const { z, iterations } = psdLeastSquares({ n, pairs, cols: basis.cols, psdCount: K, grams, rhs, maxIterations: MAX_ITERATIONS });
    const { sections, magnitude } = sectionsOfWeights(z, pairs, basis, K, scales.scale, scratch);
    const fitted: RadiationFitSection[] = sections.map((s, c) => ({ naturalFrequency: dict.frequency[active[c]!]!, dampingRatio: dict.ratio[active[c]!]!, values: s.values, vectors: s.vectors }));
    const addedMassCorrection = addedMassCorrectionOf(z, pairs, basis, K, scales.scale, estimateInfinity);
    result = { sections: fitted.filter((s) => s.values.length > 0), addedMassCorrection, dampingProjection: table.dampingProjection, projectedFrequencies: table.projectedFrequencies, iterations };
    // Drop sections below 10⁻⁶ of the largest and refit with the rest.
    const largestMagnitude = Math.max(0, ...magnitude);
    const next = active.filter((_, c) => magnitude[c]! > 1e-6 * largestMagnitude);
    if (next.length === active.length) break;
    active = next;
  }
  return result!;
}
