/**
 * Standard errors of the parametric estimate: the sandwich covariance of the least-squares estimator in
 * (Hs, ln Tp, ln γ, β₀, ln s), cov = A⁻¹ Jᵀ Σ J A⁻¹ with A = JᵀJ + prior, J the Jacobian of the weighted residual
 * rows at the fit and Σ the covariance of the weighted measured rows (the sandwich form of least squares with
 * correlated errors: Seber & Wild 1989, Nonlinear Regression, ch. 2), Σ from the fitted cross-spectra by the sampling theory of the Welch
 * estimate (see {@link welchRowCovariance}) rather than from the residuals.
 */
import { realLuFactor, realLuSolve, SingularMatrixError } from '../../math/lu.js';
import { spectralWindow } from '../../math/welch.js';
import type { SeaStateUncertainty } from '../estimate.js';
import type { Shape, ShapeFit } from './shapeFit.js';

/** Parameters of the covariance: Hs, ln Tp, ln γ, β₀, ln s. */
const P = 5;
/** Forward-difference step of the shape parameters [rad or -]. */
const STEP = 1e-3;
/** Bin lags of the Welch estimate's correlation kept (beyond them it is below 10⁻³ for a Hann window at 50 %). */
const MAX_LAG = 6;

/** Jacobian of the weighted residual rows at the fit (Hs² = `hs2`, residual in `fit.residual`) in (Hs, ln Tp, ln γ, β₀, ln s), row-major rows × P. */
function jacobian(fit: ShapeFit, x: Shape, hs2: number): Float64Array {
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
  return Jf;
}

/**
 * Bin-lag correlation c(m) = (1/K²) Σ_{s,s'} |ρ(s' − s, m)|², m = 0 … MAX_LAG, of a Welch average of K segments of
 * the window `w` stepping `step` samples: cov(Φ̂(ω_k), Φ̂(ω_{k+m})) = c(m) · (the covariance of one periodogram),
 * with ρ(j, m) = Σₙ wₙ wₙ₊ⱼₛₜₑₚ e^{−2πimn/L} / Σ wₙ² the correlation of the Fourier coefficients of segments j
 * steps apart at bins m apart, for a spectrum smooth over a few bins (Percival & Walden 1993, Spectral Analysis for
 * Physical Applications, ch. 6 on WOSA; c(0) = 2/ν is Welch's equivalent degrees of freedom, as in src/math/welch.ts).
 * For one Hann segment Σₘ |ρ(0, m)|² = L Σw⁴/(Σw²)² = 35/18 bins (by Parseval), not the 1.5-bin noise bandwidth.
 */
function welchBinCorrelation(w: Float64Array, step: number, segments: number): Float64Array {
  const L = w.length;
  let s2 = 0;
  for (let n = 0; n < L; n++) s2 += w[n]! * w[n]!;
  const c = new Float64Array(MAX_LAG + 1);
  for (let m = 0; m <= MAX_LAG; m++) {
    let sum = 0;
    for (let j = 0; j < segments && j * step < L; j++) {
      let re = 0;
      let im = 0;
      for (let n = 0; n + j * step < L; n++) {
        const v = w[n]! * w[n + j * step]!;
        re += v * Math.cos((2 * Math.PI * m * n) / L);
        im -= v * Math.sin((2 * Math.PI * m * n) / L);
      }
      sum += (j === 0 ? segments : 2 * (segments - j)) * ((re * re + im * im) / (s2 * s2));
    }
    c[m] = sum / (segments * segments);
  }
  return c;
}

/** The fitted cross-spectral matrix Φᵢⱼ (re, im at i·C + j) of each bin of the fit from its unweighted model rows. */
function modelMatrices(fit: ShapeFit, model: Float64Array): { re: Float64Array; im: Float64Array } {
  const { components: Q, channelCount: C, rows } = fit.spectra;
  const bins = rows / Q;
  const re = new Float64Array(bins * C * C);
  const im = new Float64Array(bins * C * C);
  for (let b = 0; b < bins; b++) {
    fit.model.pairs.forEach(([i, j, part], q) => {
      const v = model[b * Q + q]!;
      if (part === 'im') {
        im[(b * C + i) * C + j] = v;
        im[(b * C + j) * C + i] = -v;
      } else {
        re[(b * C + i) * C + j] = v;
        re[(b * C + j) * C + i] = v;
      }
    });
  }
  return { re, im };
}

/**
 * Covariance of the real components of one cross-periodogram of circular complex Gaussian Fourier coefficients
 * (Isserlis): for a = XᵢXⱼ*, b = XₖXₗ*, E[a b̄] − E a E b̄ = ΦᵢₖΦₗⱼ and E[a b] − E a E b = ΦᵢₗΦₖⱼ, whence the covariance
 * of Re/Im a with Re/Im b (Bendat & Piersol 2010, Random Data, ch. 9). Φ is the mean of bins `b1` and `b2` (into
 * the scratch `mean`).
 */
function periodogramCovariance(fit: ShapeFit, spectra: { re: Float64Array; im: Float64Array }, b1: number, b2: number, mean: { re: Float64Array; im: Float64Array }, out: Float64Array): Float64Array {
  const C = fit.spectra.channelCount;
  const pairs = fit.model.pairs;
  const Q = pairs.length;
  const { re, im } = mean;
  for (let n = 0; n < C * C; n++) {
    re[n] = 0.5 * (spectra.re[b1 * C * C + n]! + spectra.re[b2 * C * C + n]!);
    im[n] = 0.5 * (spectra.im[b1 * C * C + n]! + spectra.im[b2 * C * C + n]!);
  }
  for (let q = 0; q < Q; q++) {
    const [i, j, pa] = pairs[q]!;
    for (let q2 = 0; q2 < Q; q2++) {
      const [k, l, pb] = pairs[q2]!;
      const ik = i * C + k;
      const lj = l * C + j;
      const il = i * C + l;
      const kj = k * C + j;
      const Ar = re[ik]! * re[lj]! - im[ik]! * im[lj]!;
      const Ai = re[ik]! * im[lj]! + im[ik]! * re[lj]!;
      const Br = re[il]! * re[kj]! - im[il]! * im[kj]!;
      const Bi = re[il]! * im[kj]! + im[il]! * re[kj]!;
      const aIm = pa === 'im';
      const bIm = pb === 'im';
      out[q * Q + q2] = !aIm && !bIm ? 0.5 * (Ar + Br) : aIm && bIm ? 0.5 * (Ar - Br) : aIm ? 0.5 * (Ai + Bi) : 0.5 * (Bi - Ai);
    }
  }
  return out;
}

/**
 * Jᵀ Σ J for the weighted rows: Σ between rows (b, q) and (b + m, q') is wᵦ_q wᵦ₊ₘ_q' · c(|m|) · the periodogram
 * covariance of components q, q' of the fitted Φ (`model`: unweighted model rows).
 */
function welchRowCovariance(fit: ShapeFit, Jf: Float64Array, model: Float64Array, correlation: Float64Array): Float64Array {
  const { components: Q, rows, rowWeight } = fit.spectra;
  const bins = rows / Q;
  const spectra = modelMatrices(fit, model);
  const u = Float64Array.from(Jf, (v, k) => v * rowWeight[Math.floor(k / P)]!);
  const g = new Float64Array(Q * Q);
  const C = fit.spectra.channelCount;
  const mean = { re: new Float64Array(C * C), im: new Float64Array(C * C) };
  const middle = new Float64Array(P * P);
  for (let b = 0; b < bins; b++) {
    for (let b2 = Math.max(0, b - MAX_LAG); b2 <= Math.min(bins - 1, b + MAX_LAG); b2++) {
      periodogramCovariance(fit, spectra, b, b2, mean, g);
      const c = correlation[Math.abs(b2 - b)]!;
      for (let q = 0; q < Q; q++) {
        for (let q2 = 0; q2 < Q; q2++) {
          const s = c * g[q * Q + q2]!;
          if (s === 0) continue;
          const r1 = (b * Q + q) * P;
          const r2 = (b2 * Q + q2) * P;
          for (let a = 0; a < P; a++) for (let d = 0; d < P; d++) middle[a * P + d] += u[r1 + a]! * s * u[r2 + d]!;
        }
      }
    }
  }
  return middle;
}

/** The diagonal of A⁻¹ M A⁻¹ (NaN when A is singular); A is overwritten by its LU factors. */
function sandwichDiagonal(A: Float64Array, M: Float64Array): Float64Array {
  const variances = new Float64Array(P).fill(NaN);
  const pivots = new Int32Array(P);
  const inverse = new Float64Array(P * P);
  try {
    realLuFactor(A, P, pivots);
  } catch (error) {
    if (error instanceof SingularMatrixError) return variances;
    throw error;
  }
  const column = new Float64Array(P);
  for (let p = 0; p < P; p++) {
    column.fill(0);
    column[p] = 1;
    realLuSolve(A, P, pivots, column, column);
    for (let a = 0; a < P; a++) inverse[a * P + p] = column[a]!;
  }
  for (let p = 0; p < P; p++) {
    let v = 0;
    for (let a = 0; a < P; a++) for (let d = 0; d < P; d++) v += inverse[p * P + a]! * M[a * P + d]! * inverse[d * P + p]!;
    variances[p] = Math.max(0, v);
  }
  return variances;
}

/**
 * One standard deviation of Hs [m], Tp [s], γ, β₀ [rad] and s at the fit `x` with Hs² = `hs2` (the fit's `unit` and
 * `residual` must be those of `x`; `unit` is overwritten), for a Welch analysis with a Hann window stepping `step`
 * samples. NaN when JᵀJ is singular.
 */
export function standardErrors(fit: ShapeFit, x: Shape, hs2: number, step: number): SeaStateUncertainty {
  const { rows, data, rowWeight, measured } = fit.spectra;
  const model = Float64Array.from(fit.residual, (e, r) => (e + data[r]!) / rowWeight[r]!);
  const Jf = jacobian(fit, x, hs2);
  const A = new Float64Array(P * P);
  for (let r = 0; r < rows; r++) for (let a = 0; a < P; a++) for (let b = 0; b < P; b++) A[a * P + b] += Jf[r * P + a]! * Jf[r * P + b]!;
  // The prior on ln γ enters A as it did in the fit; it adds no scatter over records (it is the same for each).
  if (fit.bounds.gammaPrior) A[2 * P + 2] += fit.priorWeight2;
  const correlation = welchBinCorrelation(spectralWindow('hann', measured.segmentLength), step, measured.segments);
  const variances = sandwichDiagonal(A, welchRowCovariance(fit, Jf, model, correlation));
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
