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
 * a projection of each P_k onto the positive semidefinite cone by its eigendecomposition, Higham 1988). Sections whose
 * weight stays negligible are dropped and the rest refitted. The table is first symmetrised, and where its damping
 * matrix has negative eigenvalues (BEM noise) it is projected onto the positive semidefinite cone: no passive model can
 * follow the negative part, and the diagnostics say where it was done.
 * @internal
 */
import { symmetricEigen } from '../math/eigen.js';
import type { RadiationSamples } from './radiationMemory.js';

/** Largest and smallest damping ratio ζ of the dictionary sections, and their count per natural frequency. */
const DAMPING_RATIOS = [0.05, 0.15, 0.4, 0.8];
/** Weight of a coupling entry's error beside a diagonal one (1: the Frobenius norm of the scaled matrix error). */
const COUPLING_WEIGHT = 1;
/** Most iterations of the alternating-direction method per refit. */
const MAX_ITERATIONS = 400;
/** Ratio of neighbouring natural frequencies of the dictionary. */
const FREQUENCY_RATIO = 1.2;

/**
 * One section of the matrix fit: P h(s) with h(s) = s/(s² + 2ζω₀ s + ω₀²) and P = Σ_r λ_r u_r u_rᵀ over its kept
 * eigen-directions (λ_r > 0), positive real and positive semidefinite, hence passive. Realised with two states per
 * direction.
 */
export interface RadiationFitSection {
  /** Natural frequency ω₀ of the section [rad/s]. */
  readonly naturalFrequency: number;
  /** Damping ratio ζ of the section (0 < ζ < 1). */
  readonly dampingRatio: number;
  /** Eigenvalues λ_r > 0 of P [kg/s², kg·m/s², kg·m²/s²; h(s) is in s]. */
  readonly values: Float64Array;
  /** Their unit eigenvectors u_r, one after the other (6N entries each). */
  readonly vectors: Float64Array;
}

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

/** Projects the symmetric n×n `m` (row-major, in place) onto the positive semidefinite cone; returns its smallest eigenvalue before. */
function projectPsd(m: Float64Array, n: number, work: Float64Array, values: Float64Array, vectors: Float64Array): number {
  if (isPositiveDefinite(m, n, work)) return 0;
  work.set(m);
  symmetricEigen(work, n, values, vectors);
  let least = Infinity;
  for (let k = 0; k < n; k++) least = Math.min(least, values[k]!);
  if (least >= 0) return least;
  m.fill(0);
  for (let k = 0; k < n; k++) {
    const lambda = values[k]!;
    if (!(lambda > 0)) continue;
    for (let i = 0; i < n; i++) {
      const vi = lambda * vectors[i * n + k]!;
      for (let j = 0; j < n; j++) m[i * n + j] = m[i * n + j]! + vi * vectors[j * n + k]!;
    }
  }
  return least;
}

/** Whether the symmetric n×n `m` is positive definite (a Cholesky factorisation into `work` succeeds). */
function isPositiveDefinite(m: Float64Array, n: number, work: Float64Array): boolean {
  work.set(m);
  for (let j = 0; j < n; j++) {
    let d = work[j * n + j]!;
    for (let p = 0; p < j; p++) d -= work[j * n + p]! * work[j * n + p]!;
    if (!(d > 0)) return false;
    const root = Math.sqrt(d);
    work[j * n + j] = root;
    for (let i = j + 1; i < n; i++) {
      let s = work[i * n + j]!;
      for (let p = 0; p < j; p++) s -= work[i * n + p]! * work[j * n + p]!;
      work[i * n + j] = s / root;
    }
  }
  return true;
}

/** h(iω) = iω / (ω₀² − ω² + 2iζω₀ω) into out[0], out[1]. */
export function sectionTransfer(naturalFrequency: number, dampingRatio: number, omega: number, out: Float64Array): Float64Array {
  const dr = naturalFrequency * naturalFrequency - omega * omega;
  const di = 2 * dampingRatio * naturalFrequency * omega;
  const d = dr * dr + di * di;
  out[0] = (omega * di) / d;
  out[1] = (omega * dr) / d;
  return out;
}

/** Cholesky factor (lower, row-major, in place) of the symmetric positive definite k×k `g`. */
function cholesky(g: Float64Array, k: number): void {
  for (let j = 0; j < k; j++) {
    let d = g[j * k + j]!;
    for (let p = 0; p < j; p++) d -= g[j * k + p]! * g[j * k + p]!;
    const root = Math.sqrt(Math.max(d, 1e-300));
    g[j * k + j] = root;
    for (let i = j + 1; i < k; i++) {
      let s = g[i * k + j]!;
      for (let p = 0; p < j; p++) s -= g[i * k + p]! * g[j * k + p]!;
      g[i * k + j] = s / root;
    }
    for (let p = j + 1; p < k; p++) g[j * k + p] = 0;
  }
}

function choleskySolve(l: Float64Array, k: number, b: Float64Array, out: Float64Array): void {
  for (let i = 0; i < k; i++) {
    let s = b[i]!;
    for (let p = 0; p < i; p++) s -= l[i * k + p]! * out[p]!;
    out[i] = s / l[i * k + i]!;
  }
  for (let i = k - 1; i >= 0; i--) {
    let s = out[i]!;
    for (let p = i + 1; p < k; p++) s -= l[p * k + i]! * out[p]!;
    out[i] = s / l[i * k + i]!;
  }
}

interface Dictionary {
  frequency: number[];
  ratio: number[];
}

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

/**
 * The matrix fit (module comment) of the radiation samples with A∞ `infinity`; `estimateInfinity` adds the joint ΔA∞.
 * @internal
 */
export function fitRadiationMatrix(samples: RadiationSamples, infinity: Float64Array, estimateInfinity: boolean, poles: { frequency: number; ratio: number }[] = []): MatrixFitResult {
  const n = samples.dofCount;
  const count = samples.omega.length;
  const top = samples.omega[count - 1]!;
  // Symmetrised table, damping projected onto the PSD cone.
  const work = new Float64Array(n * n);
  const values = new Float64Array(n);
  const vectors = new Float64Array(n * n);
  const damping: Float64Array[] = [];
  const added: Float64Array[] = [];
  let largestDiagonal = 0;
  for (let m = 0; m < count; m++) for (let d = 0; d < n; d++) largestDiagonal = Math.max(largestDiagonal, samples.damping[m]![d * n + d]!);
  // DOF scales: the largest diagonal damping and added mass of each DOF over the table.
  const sB = new Float64Array(n);
  const sA = new Float64Array(n);
  for (let m = 0; m < count; m++) {
    for (let d = 0; d < n; d++) {
      sB[d] = Math.max(sB[d]!, samples.damping[m]![d * n + d]!);
      sA[d] = Math.max(sA[d]!, Math.abs(samples.addedMass[m]![d * n + d]!));
    }
  }
  for (let d = 0; d < n; d++) {
    if (!(sB[d]! > 1e-9 * largestDiagonal)) sB[d] = 1e-9 * largestDiagonal || 1;
    if (!(sA[d]! > 0)) sA[d] = 1;
  }
  const scale = Float64Array.from(sB, (v) => 1 / Math.sqrt(v));
  let dampingProjection = 0;
  const projectedFrequencies: number[] = [];
  for (let m = 0; m < count; m++) {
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
    const least = projectPsd(b, n, work, values, vectors);
    for (let i = 0; i < n; i++) for (let j = 0; j < n; j++) b[i * n + j] = b[i * n + j]! / (scale[i]! * scale[j]!);
    if (least < -1e-9) {
      dampingProjection = Math.min(dampingProjection, least);
      projectedFrequencies.push(samples.omega[m]!);
    }
    damping.push(b);
    added.push(a);
  }
  // Entries (i ≤ j) with normalised data and weights.
  const pairs: [number, number][] = [];
  for (let i = 0; i < n; i++) for (let j = i; j < n; j++) pairs.push([i, j]);
  const dict = poles.length > 0 ? { frequency: poles.map((p) => p.frequency), ratio: poles.map((p) => p.ratio) } : dictionary(samples.omega);
  let active = dict.frequency.map((_, k) => k);
  const h = new Float64Array(2);
  let result: MatrixFitResult | null = null;
  for (let round = 0; round < 3; round++) {
    const K = active.length;
    const cols = K + (estimateInfinity ? 1 : 0);
    // Basis at the table's frequencies, columns normalised to a largest magnitude of one.
    const phiRe = new Float64Array(count * cols);
    const phiIm = new Float64Array(count * cols);
    const columnScale = new Float64Array(cols);
    for (let c = 0; c < K; c++) {
      const k = active[c]!;
      let largest = 0;
      for (let m = 0; m < count; m++) {
        sectionTransfer(dict.frequency[k]!, dict.ratio[k]!, samples.omega[m]!, h);
        phiRe[m * cols + c] = h[0]!;
        phiIm[m * cols + c] = h[1]!;
        largest = Math.max(largest, Math.hypot(h[0]!, h[1]!));
      }
      columnScale[c] = 1 / largest;
      for (let m = 0; m < count; m++) {
        phiRe[m * cols + c] = phiRe[m * cols + c]! / largest;
        phiIm[m * cols + c] = phiIm[m * cols + c]! / largest;
      }
    }
    if (estimateInfinity) {
      for (let m = 0; m < count; m++) phiIm[m * cols + K] = samples.omega[m]! / top;
      columnScale[K] = 1 / top;
    }
    // Per entry: normal matrix G + ρI (factored) and right-hand side.
    const factors: Float64Array[] = [];
    const rhs: Float64Array[] = [];
    let rho = 0;
    const grams: Float64Array[] = [];
    for (const [i, j] of pairs) {
      const mult = i === j ? 1 : 2 * COUPLING_WEIGHT;
      const g = new Float64Array(cols * cols);
      const r = new Float64Array(cols);
      const norm = scale[i]! * scale[j]!;
      const aWeightBase = Math.sqrt(sB[i]! * sB[j]!) / Math.sqrt(sA[i]! * sA[j]!);
      for (let m = 0; m < count; m++) {
        const w = samples.omega[m]!;
        const yRe = norm * damping[m]![i * n + j]!;
        const yIm = norm * w * added[m]![i * n + j]!;
        const wIm = (aWeightBase / w) ** 2;
        for (let p = 0; p < cols; p++) {
          const pr = phiRe[m * cols + p]!;
          const pi = phiIm[m * cols + p]!;
          r[p] = r[p]! + mult * (pr * yRe + wIm * pi * yIm);
          for (let q = 0; q <= p; q++) g[p * cols + q] = g[p * cols + q]! + mult * (pr * phiRe[m * cols + q]! + wIm * pi * phiIm[m * cols + q]!);
        }
      }
      for (let p = 0; p < cols; p++) for (let q = 0; q < p; q++) g[q * cols + p] = g[p * cols + q]!;
      if (i === j) for (let p = 0; p < cols; p++) rho += g[p * cols + p]!;
      grams.push(g);
      rhs.push(r);
    }
    rho /= n * cols;
    rho *= 0.1;
    const ridge = 1e-10 * rho;
    const factor = (): void => {
      factors.length = 0;
      // The augmented term ρ/2‖X − Z + U‖_F² counts an off-diagonal entry twice (the metric of the projection).
      for (let e = 0; e < grams.length; e++) {
        const f = Float64Array.from(grams[e]!);
        const r = pairs[e]![0] === pairs[e]![1] ? rho : 2 * rho;
        for (let p = 0; p < cols; p++) f[p * cols + p] = f[p * cols + p]! + r + ridge;
        cholesky(f, cols);
        factors.push(f);
      }
    };
    factor();
    // ADMM: x (per entry, all columns), z (PSD per section), u (scaled dual).
    const E = pairs.length;
    const x = new Float64Array(E * cols);
    const z = new Float64Array(E * cols);
    const u = new Float64Array(E * cols);
    const b = new Float64Array(cols);
    const out = new Float64Array(cols);
    const section = new Float64Array(n * n);
    let iterations = 0;
    for (let it = 0; it < MAX_ITERATIONS; it++) {
      iterations = it + 1;
      for (let e = 0; e < E; e++) {
        const r = pairs[e]![0] === pairs[e]![1] ? rho : 2 * rho;
        for (let p = 0; p < cols; p++) b[p] = rhs[e]![p]! + r * (z[e * cols + p]! - u[e * cols + p]!);
        choleskySolve(factors[e]!, cols, b, out);
        x.set(out, e * cols);
      }
      let primal = 0;
      let dual = 0;
      let size = 0;
      for (let c = 0; c < cols; c++) {
        const psd = c < K;
        for (let e = 0; e < E; e++) {
          const [i, j] = pairs[e]!;
          const v = x[e * cols + c]! + u[e * cols + c]!;
          section[i * n + j] = v;
          section[j * n + i] = v;
        }
        if (psd) projectPsd(section, n, work, values, vectors);
        for (let e = 0; e < E; e++) {
          const [i, j] = pairs[e]!;
          const zNew = section[i * n + j]!;
          const mult = i === j ? 1 : 2;
          const old = z[e * cols + c]!;
          z[e * cols + c] = zNew;
          const r = x[e * cols + c]! - zNew;
          u[e * cols + c] = u[e * cols + c]! + r;
          primal += mult * r * r;
          dual += mult * (zNew - old) * (zNew - old);
          size += mult * zNew * zNew;
        }
      }
      if (it > 20 && Math.sqrt(primal) < 1e-6 * Math.sqrt(size) && rho * Math.sqrt(dual) < 1e-6 * rho * Math.sqrt(size)) break;
      // Residual balancing (Boyd et al. 2011, Sect. 3.4.1): ρ up when the primal residual dominates, down when the dual does.
      if (it % 40 === 39) {
        const ratio = Math.sqrt(primal) / (Math.sqrt(dual) || 1e-300);
        const change = ratio > 10 ? 2 : ratio < 0.1 ? 0.5 : 1;
        if (change !== 1) {
          rho *= change;
          for (let k = 0; k < u.length; k++) u[k] = u[k]! / change;
          factor();
        }
      }
    }
    // Sections of z in physical units: P = diag(1/scale) Z diag(1/scale) · columnScale.
    const sections: RadiationFitSection[] = [];
    const magnitude: number[] = [];
    let largestMagnitude = 0;
    for (let c = 0; c < K; c++) {
      for (let e = 0; e < E; e++) {
        const [i, j] = pairs[e]!;
        section[i * n + j] = z[e * cols + c]!;
        section[j * n + i] = z[e * cols + c]!;
      }
      work.set(section);
      symmetricEigen(work, n, values, vectors);
      let largest = 0;
      for (let k = 0; k < n; k++) largest = Math.max(largest, values[k]!);
      magnitude.push(largest);
      largestMagnitude = Math.max(largestMagnitude, largest);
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
        vals[r] = values[k]! * norm * norm * columnScale[c]!;
      });
      sections.push({ naturalFrequency: dict.frequency[active[c]!]!, dampingRatio: dict.ratio[active[c]!]!, values: vals, vectors: vecs });
    }
    const addedMassCorrection = new Float64Array(n * n);
    if (estimateInfinity) {
      for (let e = 0; e < E; e++) {
        const [i, j] = pairs[e]!;
        const value = (z[e * cols + K]! * columnScale[K]!) / (scale[i]! * scale[j]!);
        addedMassCorrection[i * n + j] = value;
        addedMassCorrection[j * n + i] = value;
      }
    }
    const keptSections = sections.filter((s) => s.values.length > 0);
    result = { sections: keptSections, addedMassCorrection, dampingProjection, projectedFrequencies, iterations };
    // Drop sections below 10⁻⁶ of the largest and refit with the rest.
    const next = active.filter((_, c) => magnitude[c]! > 1e-6 * largestMagnitude);
    if (next.length === active.length) break;
    active = next;
  }
  return result!;
}
