/**
 * The parametric model of the estimate and its Levenberg–Marquardt refinement: JONSWAP(Hs, Tp, γ) × cos^{2s}(β − β₀)
 * through the cross-spectrum model, in the weighted rows of {@link NormalisedSpectra}; Hs² is solved in closed form at
 * every evaluation (variable projection), so the iteration moves only the shape (ln Tp, ln γ, β₀, ln s).
 */
import { jonswapNormalisation } from '../../environment/spectra.js';
import { wrapSignedAngle } from '../../math/angle.js';
import { realLuFactor, realLuSolve, SingularMatrixError } from '../../math/lu.js';
import type { CrossSpectrumModel } from './crossSpectrumModel.js';
import type { NormalisedSpectra } from './normalisedSpectra.js';

/** Parameters of the shape: ln Tp, ln γ, β₀, ln s. */
export type Shape = [number, number, number, number];

/** A refined shape, its cost (residual² + prior) and the iterations taken. */
export interface ShapeFitResult {
  x: Shape;
  cost: number;
  iterations: number;
}

/** Bounds of the shape: Tp [s], γ [-], s [-], and the log-normal prior on γ (null for none). */
export interface ShapeBounds {
  tpRange: readonly [number, number];
  gammaRange: readonly [number, number];
  spreadingRange: readonly [number, number];
  gammaPrior: { mean: number; sigmaLn: number } | null;
}

const TWO_PI = 2 * Math.PI;

/** Forward-difference step of the shape parameters in the Jacobian. */
const STEP = 1e-3;

/** The shape model on one set of weighted rows, with its scratch arrays (one per estimate). */
export class ShapeFit {
  /** Weighted model rows of Hs = 1 m for the last shape given to {@link respond}. */
  readonly unit: Float64Array;
  /** Residual rows hs²·unit − data of the last {@link project} into it. */
  readonly residual: Float64Array;
  /** Weight of the prior on ln γ relative to the residuals (set by {@link setPriorWeight}; 0 without a prior). */
  priorWeight2 = 0;
  private readonly priorMean: number;
  private readonly energy: Float64Array;
  private readonly frequencyEnergy: Float64Array;
  private readonly spread: Float64Array;
  private readonly raw: Float64Array;
  private readonly jacobian: Float64Array;
  private readonly shifted: Float64Array;
  private readonly normal = new Float64Array(16);
  private readonly gradient = new Float64Array(4);
  private readonly pivots = new Int32Array(4);

  constructor(
    readonly model: CrossSpectrumModel,
    readonly spectra: NormalisedSpectra,
    readonly bounds: ShapeBounds,
  ) {
    const K = model.omega.length;
    const M = model.beta.length;
    const rows = spectra.rows;
    this.priorMean = bounds.gammaPrior ? Math.log(bounds.gammaPrior.mean) : 0;
    this.energy = new Float64Array(K * M);
    this.frequencyEnergy = new Float64Array(K);
    this.spread = new Float64Array(M);
    this.raw = new Float64Array(model.binCount * model.components);
    this.unit = new Float64Array(rows);
    this.residual = new Float64Array(rows);
    this.jacobian = new Float64Array(rows * 4);
    this.shifted = new Float64Array(rows);
  }

  /** The shape with Tp, γ and s clamped to their bounds. */
  clamp(x: Shape): Shape {
    const { tpRange, gammaRange, spreadingRange } = this.bounds;
    return [
      Math.min(Math.log(tpRange[1]), Math.max(Math.log(tpRange[0]), x[0])),
      Math.min(Math.log(gammaRange[1]), Math.max(Math.log(gammaRange[0]), x[1])),
      x[2],
      Math.min(Math.log(spreadingRange[1]), Math.max(Math.log(spreadingRange[0]), x[3])),
    ];
  }

  /** Cell energies of the shape with Hs = 1 m into `energy` [m²] (the normalised spreading times the JONSWAP cell energies). */
  private shapeEnergy(x: Shape): void {
    const { model, spread, frequencyEnergy: sk, energy } = this;
    const K = model.omega.length;
    const M = model.beta.length;
    const tp = Math.exp(x[0]);
    const gamma = Math.exp(x[1]);
    const s = Math.exp(x[3]);
    const wp = TWO_PI / tp;
    const norm = jonswapNormalisation(gamma);
    let total = 0;
    for (let m = 0; m < M; m++) {
      const d = wrapSignedAngle(model.beta[m]! - x[2]);
      const c = Math.cos(d);
      spread[m] = Math.abs(d) < Math.PI / 2 ? Math.pow(c, 2 * s) : 0;
      total += spread[m]!;
    }
    let largest = 0;
    for (let k = 0; k < K; k++) {
      const w = model.omega[k]!;
      const sigma = w <= wp ? 0.07 : 0.09;
      const r = wp / w;
      sk[k] = norm * (5 / 16) * wp ** 4 * w ** -5 * Math.exp(-1.25 * r ** 4) * Math.pow(gamma, Math.exp(-0.5 * ((w - wp) / (sigma * wp)) ** 2)) * model.dOmega;
      largest = Math.max(largest, sk[k]!);
    }
    // Cells below 1e-7 of the peak energy are left out (their response is far below the Welch estimate's noise).
    for (let k = 0; k < K; k++) {
      const v = sk[k]! < 1e-7 * largest ? 0 : sk[k]! / total;
      for (let m = 0; m < M; m++) energy[k * M + m] = v * spread[m]!;
    }
  }

  /** The weighted model response of Hs = 1 m for shape `x` (not clamped here) into {@link unit}. */
  respond(x: Shape): void {
    const { model, raw, unit } = this;
    const { firstBin, lastBin, rowWeight } = this.spectra;
    const Q = model.components;
    this.shapeEnergy(x);
    model.evaluate(this.energy, raw);
    for (let b = firstBin; b <= lastBin; b++) for (let q = 0; q < Q; q++) unit[(b - firstBin) * Q + q] = rowWeight[(b - firstBin) * Q + q]! * raw[b * Q + q]!;
  }

  /** The best Hs² for the current {@link unit} and its cost; writes the residual rows into `residual` when given. Returns [hs² [m²], cost]. */
  project(residual?: Float64Array): [number, number] {
    const { unit } = this;
    const { data, rows } = this.spectra;
    let num = 0;
    let den = 0;
    for (let r = 0; r < rows; r++) {
      num += unit[r]! * data[r]!;
      den += unit[r]! ** 2;
    }
    const hs2 = den > 0 ? Math.max(0, num / den) : 0;
    let cost = 0;
    for (let r = 0; r < rows; r++) {
      const e = hs2 * unit[r]! - data[r]!;
      if (residual) residual[r] = e;
      cost += e * e;
    }
    return [hs2, cost];
  }

  /**
   * Sets the prior's weight from a residual cost: σ̂² of an independent datum, with N/(1.5 Q) of the N rows taken
   * as independent (the Q components of a bin fluctuate together and neighbouring Welch bins overlap by 1.5 bins of
   * the Hann window). A tuned weight of the fit, not a variance: the standard errors take the sampling covariance
   * of the Welch estimate instead (standardErrors.ts). No-op without a prior.
   */
  setPriorWeight(residualCost: number): void {
    const prior = this.bounds.gammaPrior;
    if (prior) this.priorWeight2 = (1.5 * this.model.components * residualCost) / this.spectra.rows / (prior.sigmaLn * prior.sigmaLn);
  }

  /** The prior's cost of shape `x`. */
  priorCost(x: Shape): number {
    return this.priorWeight2 * (x[1] - this.priorMean) ** 2;
  }

  /** Residual cost plus prior cost of the clamped `x`. */
  cost(x: Shape): number {
    const c = this.clamp(x);
    this.respond(c);
    return this.project()[1] + this.priorCost(c);
  }

  /** Forward-difference Jacobian of the residual at `x` (backward at an upper bound) into `jacobian`; the residual at `x` into {@link residual}. */
  private differentiate(x: Shape): void {
    const { jacobian: J, residual, shifted } = this;
    const rows = this.spectra.rows;
    this.respond(x);
    this.project(residual);
    for (let p = 0; p < 4; p++) {
      const xp = [...x] as Shape;
      xp[p] += STEP;
      const clamped = this.clamp(xp);
      const h = clamped[p] - x[p];
      if (h === 0) xp[p] = x[p] - STEP;
      this.respond(this.clamp(xp));
      this.project(shifted);
      const hh = h === 0 ? -STEP : h;
      for (let r = 0; r < rows; r++) J[r * 4 + p] = (shifted[r]! - residual[r]!) / hh;
    }
  }

  /** Gauss–Newton normal equations JᵀJ (+ prior) and gradient Jᵀr (+ prior) at `x`; a fixed heading gets a unit row. */
  private normalEquations(x: Shape, fixedHeading: boolean): void {
    const { jacobian: J, residual, normal: A, gradient: g } = this;
    const rows = this.spectra.rows;
    A.fill(0);
    g.fill(0);
    for (let r = 0; r < rows; r++) {
      for (let a = 0; a < 4; a++) {
        const ja = J[r * 4 + a]!;
        g[a] += ja * residual[r]!;
        for (let b = 0; b <= a; b++) A[a * 4 + b] += ja * J[r * 4 + b]!;
      }
    }
    for (let a = 0; a < 4; a++) for (let b = 0; b < a; b++) A[b * 4 + a] = A[a * 4 + b]!;
    A[1 * 4 + 1] += this.priorWeight2;
    g[1] += this.priorWeight2 * (x[1] - this.priorMean);
    if (fixedHeading) {
      for (let a = 0; a < 4; a++) A[a * 4 + 2] = A[2 * 4 + a] = 0;
      A[2 * 4 + 2] = 1;
      g[2] = 0;
    }
  }

  /** The clamped Levenberg–Marquardt trial point x + δ, (A + λ diag A + 10⁻¹² I) δ = −g; null when that system is singular (non-finite data). */
  private dampedStep(x: Shape, lambda: number): Shape | null {
    const A = this.normal;
    const B = Float64Array.from(A);
    for (let a = 0; a < 4; a++) B[a * 5] = A[a * 5]! * (1 + lambda) + 1e-12;
    const step = this.gradient.map((v) => -v);
    try {
      realLuFactor(B, 4, this.pivots);
    } catch (error) {
      if (error instanceof SingularMatrixError) return null;
      throw error;
    }
    realLuSolve(B, 4, this.pivots, step, step);
    return this.clamp([x[0] + step[0]!, x[1] + step[1]!, x[2] + step[2]!, x[3] + step[3]!]);
  }

  /**
   * Levenberg–Marquardt from `x0` (Marquardt 1963): at most `maxIterations` accepted steps, stopping when no damping
   * of 8 tries lowers the cost or the relative gain falls below 10⁻⁶; `fixedHeading` holds β₀.
   */
  refine(x0: Shape, maxIterations: number, fixedHeading = false): ShapeFitResult {
    let x = this.clamp(x0);
    let cost = this.cost(x);
    let lambda = 1e-2;
    let iterations = 0;
    for (; iterations < maxIterations; iterations++) {
      this.differentiate(x);
      this.normalEquations(x, fixedHeading);
      let improved = false;
      for (let attempt = 0; attempt < 8; attempt++) {
        const trial = this.dampedStep(x, lambda);
        const c = trial === null ? NaN : this.cost(trial);
        if (trial !== null && c < cost) {
          const gain = (cost - c) / cost;
          x = trial;
          cost = c;
          lambda = Math.max(1e-7, lambda / 3);
          improved = true;
          if (gain < 1e-6) iterations = maxIterations;
          break;
        }
        lambda *= 4;
      }
      if (!improved) break;
    }
    return { x, cost, iterations };
  }
}
