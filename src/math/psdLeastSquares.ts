/**
 * Least squares over symmetric matrices with positive semidefinite constraints, by the alternating direction method of
 * multipliers (Boyd et al. 2011, "Distributed optimization and statistical learning via the alternating direction
 * method of multipliers", Found. Trends Mach. Learn. 3(1), Sect. 5): a least-squares step per matrix entry (one
 * Cholesky factor each) and a projection of each constrained matrix onto the positive semidefinite cone by its
 * eigendecomposition (psdProjection.ts), with residual balancing of the penalty ρ (Sect. 3.4.1).
 *
 * The unknowns are `cols` symmetric n×n matrices X_c; entry e = (i, j), i ≤ j, of all of them together is the vector
 * x_e = (X_0[i,j], …, X_{cols−1}[i,j]). The objective is Σ_e ½ x_eᵀ G_e x_e − r_eᵀ x_e (G_e symmetric positive
 * semidefinite), the first `psdCount` matrices must be positive semidefinite, the rest are free. An off-diagonal
 * entry stands for two (X is symmetric), which the augmented term counts twice.
 */
import { choleskyFactor, choleskySolve } from './cholesky.js';
import { projectPsd, psdScratch, type PsdScratch } from './psdProjection.js';

/** The problem of {@link psdLeastSquares} (module comment). */
export interface PsdLeastSquaresProblem {
  /** Size n of each matrix. */
  readonly n: number;
  /** The entries (i, j), i ≤ j, in the order of `grams` and `rhs`. */
  readonly pairs: readonly (readonly [number, number])[];
  /** Number of matrices. */
  readonly cols: number;
  /** The first `psdCount` matrices are constrained positive semidefinite. */
  readonly psdCount: number;
  /** G_e, cols×cols row-major, per entry. */
  readonly grams: readonly Float64Array[];
  /** r_e, cols, per entry. */
  readonly rhs: readonly Float64Array[];
  /** Most iterations. */
  readonly maxIterations: number;
}

/** Relative primal and dual residual at which the iteration stops (after at least 20 iterations). */
const STOP = 1e-6;
/** Iterations between two adjustments of ρ. */
const BALANCE_EVERY = 40;

/** (G_e + ρ_e I + ridge I) factored per entry, ρ_e = ρ on the diagonal entries and 2ρ off it. */
function factorAll(problem: PsdLeastSquaresProblem, rho: number, ridge: number, out: Float64Array[]): Float64Array[] {
  const { cols, grams, pairs } = problem;
  out.length = 0;
  for (let e = 0; e < grams.length; e++) {
    const f = Float64Array.from(grams[e]!);
    const r = pairs[e]![0] === pairs[e]![1] ? rho : 2 * rho;
    for (let p = 0; p < cols; p++) f[p * cols + p] = f[p * cols + p]! + r + ridge;
    choleskyFactor(f, cols, { floor: 1e-300 });
    out.push(f);
  }
  return out;
}

/** The iterates: x (per entry, all matrices), z (the constrained copy), u (scaled dual), at e·cols + c. */
interface Iterates {
  readonly x: Float64Array;
  readonly z: Float64Array;
  readonly u: Float64Array;
}

/** The x step: x_e = (G_e + ρ_e I)⁻¹ (r_e + ρ_e (z_e − u_e)) for every entry. */
function updateX(problem: PsdLeastSquaresProblem, factors: readonly Float64Array[], rho: number, it: Iterates, b: Float64Array, out: Float64Array): void {
  const { cols, pairs, rhs } = problem;
  for (let e = 0; e < pairs.length; e++) {
    const r = pairs[e]![0] === pairs[e]![1] ? rho : 2 * rho;
    for (let p = 0; p < cols; p++) b[p] = rhs[e]![p]! + r * (it.z[e * cols + p]! - it.u[e * cols + p]!);
    choleskySolve(factors[e]!, cols, b, out);
    it.x.set(out, e * cols);
  }
}

/** The z step (projection of x + u) and the dual update; returns the squared primal and dual residuals and ‖z‖². */
function updateZ(problem: PsdLeastSquaresProblem, it: Iterates, section: Float64Array, scratch: PsdScratch): { primal: number; dual: number; size: number } {
  const { n, cols, pairs, psdCount } = problem;
  let primal = 0;
  let dual = 0;
  let size = 0;
  for (let c = 0; c < cols; c++) {
    for (let e = 0; e < pairs.length; e++) {
      const [i, j] = pairs[e]!;
      const v = it.x[e * cols + c]! + it.u[e * cols + c]!;
      section[i * n + j] = v;
      section[j * n + i] = v;
    }
    if (c < psdCount) projectPsd(section, n, scratch);
    for (let e = 0; e < pairs.length; e++) {
      const [i, j] = pairs[e]!;
      const zNew = section[i * n + j]!;
      const mult = i === j ? 1 : 2;
      const old = it.z[e * cols + c]!;
      it.z[e * cols + c] = zNew;
      const r = it.x[e * cols + c]! - zNew;
      it.u[e * cols + c] = it.u[e * cols + c]! + r;
      primal += mult * r * r;
      dual += mult * (zNew - old) * (zNew - old);
      size += mult * zNew * zNew;
    }
  }
  return { primal, dual, size };
}

/**
 * Solves the problem (module comment) from zero; ρ starts at a tenth of the mean diagonal of the diagonal entries'
 * Grams. Returns z (entry e of matrix c at e·cols + c; the first `psdCount` matrices positive semidefinite) and the
 * number of iterations taken.
 */
export function psdLeastSquares(problem: PsdLeastSquaresProblem): { z: Float64Array; iterations: number } {
  const { n, cols, pairs, grams } = problem;
  let rho = 0;
  for (let e = 0; e < pairs.length; e++) if (pairs[e]![0] === pairs[e]![1]) for (let p = 0; p < cols; p++) rho += grams[e]![p * cols + p]!;
  rho /= n * cols;
  rho *= 0.1;
  const ridge = 1e-10 * rho;
  const factors = factorAll(problem, rho, ridge, []);
  const size = pairs.length * cols;
  const it: Iterates = { x: new Float64Array(size), z: new Float64Array(size), u: new Float64Array(size) };
  const b = new Float64Array(cols);
  const out = new Float64Array(cols);
  const section = new Float64Array(n * n);
  const scratch = psdScratch(n);
  let iterations = 0;
  for (let k = 0; k < problem.maxIterations; k++) {
    iterations = k + 1;
    updateX(problem, factors, rho, it, b, out);
    const residuals = updateZ(problem, it, section, scratch);
    const scale = Math.sqrt(residuals.size);
    if (k > 20 && Math.sqrt(residuals.primal) < STOP * scale && rho * Math.sqrt(residuals.dual) < STOP * rho * scale) break;
    // Residual balancing: ρ up when the primal residual dominates, down when the dual does.
    if (k % BALANCE_EVERY === BALANCE_EVERY - 1) {
      const ratio = Math.sqrt(residuals.primal) / (Math.sqrt(residuals.dual) || 1e-300);
      const change = ratio > 10 ? 2 : ratio < 0.1 ? 0.5 : 1;
      if (change !== 1) {
        rho *= change;
        for (let q = 0; q < it.u.length; q++) it.u[q] = it.u[q]! / change;
        factorAll(problem, rho, ridge, factors);
      }
    }
  }
  return { z: it.z, iterations };
}
