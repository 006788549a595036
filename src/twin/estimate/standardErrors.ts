/**
 * Standard errors of the parametric estimate: the Jacobian of the residual in (Hs, ln Tp, ln γ, β₀, ln s) at the
 * fit, cov = σ̂²(JᵀJ + prior)⁻¹, with σ̂² the residual variance per independent datum.
 */
import { realLuFactor, realLuSolve, SingularMatrixError } from '../../math/linear.js';
import type { SeaStateUncertainty } from '../estimate.js';
import type { Shape, ShapeFit } from './shapeFit.js';

/** Parameters of the covariance: Hs, ln Tp, ln γ, β₀, ln s. */
const P = 5;
/** Forward-difference step of the shape parameters [-, rad]. */
const STEP = 1e-3;

/** JᵀJ of the residual rows at the fit (Hs² = `hs2`, residual in `fit.residual`) in (Hs, ln Tp, ln γ, β₀, ln s). */
function normalMatrix(fit: ShapeFit, x: Shape, hs2: number): Float64Array {
  const { rows, data } = fit.spectra;
  const hs = Math.sqrt(hs2);
  const Jf = new Float64Array(rows * P);
  const base = Float64Array.from(fit.residual);
  for (let r = 0; r < rows; r++) Jf[r * P] = 2 * hs * fit.unit[r]!;
  for (let p = 0; p < 4; p++) {
    const xp = [...x] as Shape;
    xp[p] += STEP;
    fit.respond(xp);
    for (let r = 0; r < rows; r++) Jf[r * P + p + 1] = (hs2 * fit.unit[r]! - data[r]! - base[r]!) / STEP;
  }
  const JtJ = new Float64Array(P * P);
  for (let r = 0; r < rows; r++) for (let a = 0; a < P; a++) for (let b = 0; b < P; b++) JtJ[a * P + b] += Jf[r * P + a]! * Jf[r * P + b]!;
  return JtJ;
}

/**
 * One standard deviation of Hs [m], Tp [s], γ, β₀ [rad] and s at the fit `x` with Hs² = `hs2` and residual cost
 * `cost` (the fit's `unit` and `residual` must be those of `x`; `unit` is overwritten). NaN when JᵀJ is singular.
 */
export function standardErrors(fit: ShapeFit, x: Shape, hs2: number, cost: number): SeaStateUncertainty {
  const JtJ = normalMatrix(fit, x, hs2);
  const rows = fit.spectra.rows;
  const Q = fit.model.components;
  // Residual variance per independent datum: the Q components of one bin fluctuate together (one wave system gives
  // coherent responses, so the periodogram's χ² factor is common to them) and neighbouring bins overlap by the Hann
  // window's equivalent noise bandwidth of 1.5 bins, so N/(1.5 Q) of the N residuals are independent.
  const sigma2 = (cost / Math.max(1, rows - P)) * 1.5 * Q;
  // The prior on ln γ enters as it did in the fit (weight relative to the residuals).
  if (fit.bounds.gammaPrior) JtJ[2 * P + 2] += fit.priorWeight2;
  const variances = new Float64Array(P).fill(NaN);
  const pivots = new Int32Array(P);
  try {
    realLuFactor(JtJ, P, pivots);
    const column = new Float64Array(P);
    for (let p = 0; p < P; p++) {
      column.fill(0);
      column[p] = 1;
      realLuSolve(JtJ, P, pivots, column, column);
      variances[p] = Math.max(0, column[p]!) * sigma2;
    }
  } catch (error) {
    if (!(error instanceof SingularMatrixError)) throw error;
  }
  const tp = Math.exp(x[0]);
  const gamma = Math.exp(x[1]);
  const spreading = Math.exp(x[3]);
  return {
    hs: Math.sqrt(variances[0]!),
    tp: tp * Math.sqrt(variances[1]!),
    gamma: gamma * Math.sqrt(variances[2]!),
    heading: Math.sqrt(variances[3]!),
    spreading: spreading * Math.sqrt(variances[4]!),
  };
}
