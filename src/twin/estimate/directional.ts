/**
 * The non-parametric (Bayesian) directional estimate (Iseki & Ohtsu 2000 in the linear form of Nielsen 2006):
 * unknowns xᶜ = energy of cell c of S(ω, β) / (Hs²/16) on FREQUENCY_CELLS × DIRECTION_CELLS cells over
 * [0.6 ωp, 2.2 ωp] ∩ band; equations the weighted cross-spectra rows of the fit; prior ‖D x‖² with D the second
 * differences along direction (circular) and frequency; u² by minimum ABIC = N ln S(u) + ln det(AᵀA + u²R) − n ln u²
 * − ln det R (R = DᵀD + εI); non-negativity by projected Gauss–Seidel; posterior covariance σ̂²(AᵀA + u²R)⁻¹ on the
 * free cells, σ̂² = S(u)/N.
 */
import { choleskyFactor, choleskySolve } from '../../math/cholesky.js';
import type { DirectionalEstimate } from '../estimate.js';
import type { ResponseModel } from '../responseModel.js';
import type { NormalisedSpectra } from './normalisedSpectra.js';
import { wrapAngle } from './shapeFit.js';

const TWO_PI = 2 * Math.PI;
/** Coarse cells of the Bayesian estimate. */
const FREQUENCY_CELLS = 20;
const DIRECTION_CELLS = 24;
const CELLS = FREQUENCY_CELLS * DIRECTION_CELLS;

/** The cell grid: lowest frequency and cell width [rad/s], energy scale Hs²/16 [m²]. */
interface CellGrid {
  lo: number;
  width: number;
  scale: number;
}

/** The normal equations of the cells: AᵀA (n×n) and Aᵀb, with bᵀb. */
interface NormalEquations {
  AtA: Float64Array;
  Atb: Float64Array;
  dataNorm: number;
}

/** The column of cell c of A: the weighted rows of unit energy in the cell, and its first and last nonzero row. */
interface Column {
  values: Float64Array;
  first: number;
  last: number;
}

/** The columns of A, one per cell (f·DIRECTION_CELLS + d), each the model of the cell's energy spread evenly over its fine cells. */
function cellColumns(model: ResponseModel, spectra: NormalisedSpectra, grid: CellGrid): Column[] {
  const Q = model.components;
  const K = model.omega.length;
  const M = model.beta.length;
  const dirPer = M / DIRECTION_CELLS;
  const { firstBin, lastBin, rowWeight, rows } = spectra;
  const cellOf = (k: number): number => Math.floor((model.omega[k]! - grid.lo) / grid.width);
  const counts = new Int32Array(FREQUENCY_CELLS);
  for (let k = 0; k < K; k++) {
    const f = cellOf(k);
    if (f >= 0 && f < FREQUENCY_CELLS) counts[f]++;
  }
  const energy = new Float64Array(K * M);
  const raw = new Float64Array(model.binCount * Q);
  const columns: Column[] = [];
  for (let f = 0; f < FREQUENCY_CELLS; f++) {
    for (let d = 0; d < DIRECTION_CELLS; d++) {
      energy.fill(0);
      for (let k = 0; k < K; k++) {
        if (cellOf(k) !== f) continue;
        // direction cell d covers the fine directions centred on it: offsets −1, 0, +1 for 3 per cell
        for (let j = 0; j < dirPer; j++) energy[k * M + ((d * dirPer + j - Math.floor(dirPer / 2) + M) % M)] = grid.scale / (Math.max(1, counts[f]!) * dirPer);
      }
      model.evaluate(energy, raw);
      const values = new Float64Array(rows);
      let a = -1;
      let b = -1;
      for (let bin = firstBin; bin <= lastBin; bin++) {
        for (let q = 0; q < Q; q++) {
          const r = (bin - firstBin) * Q + q;
          const v = rowWeight[r]! * raw[bin * Q + q]!;
          values[r] = v;
          if (v !== 0) {
            if (a < 0) a = r;
            b = r;
          }
        }
      }
      columns.push({ values, first: a < 0 ? 0 : a, last: a < 0 ? -1 : b });
    }
  }
  return columns;
}

/** AᵀA and Aᵀb over the nonzero row ranges of the columns, and bᵀb. */
function normalEquations(columns: readonly Column[], data: Float64Array): NormalEquations {
  const n = CELLS;
  const AtA = new Float64Array(n * n);
  const Atb = new Float64Array(n);
  for (let i = 0; i < n; i++) {
    const ci = columns[i]!;
    for (let r = ci.first; r <= ci.last; r++) Atb[i] += ci.values[r]! * data[r]!;
    for (let j = 0; j <= i; j++) {
      const cj = columns[j]!;
      const hi = Math.min(ci.last, cj.last);
      let s = 0;
      for (let r = Math.max(ci.first, cj.first); r <= hi; r++) s += ci.values[r]! * cj.values[r]!;
      AtA[i * n + j] = s;
      AtA[j * n + i] = s;
    }
  }
  let dataNorm = 0;
  for (let r = 0; r < data.length; r++) dataNorm += data[r]! ** 2;
  return { AtA, Atb, dataNorm };
}

/** The smoothness prior R = DᵀD + εI: second differences along direction (circular) and along frequency, ε = 10⁻². */
function smoothnessPrior(): Float64Array {
  const n = CELLS;
  const nD = DIRECTION_CELLS;
  const R = new Float64Array(n * n);
  const coefficients = [1, -2, 1];
  const addDifference = (a: number, b: number, c: number): void => {
    const idx = [a, b, c];
    for (let x = 0; x < 3; x++) for (let y = 0; y < 3; y++) R[idx[x]! * n + idx[y]!] += coefficients[x]! * coefficients[y]!;
  };
  for (let f = 0; f < FREQUENCY_CELLS; f++) for (let d = 0; d < nD; d++) addDifference(f * nD + ((d + nD - 1) % nD), f * nD + d, f * nD + ((d + 1) % nD));
  for (let f = 1; f < FREQUENCY_CELLS - 1; f++) for (let d = 0; d < nD; d++) addDifference((f - 1) * nD + d, f * nD + d, (f + 1) * nD + d);
  for (let i = 0; i < n; i++) R[i * n + i] += 1e-2;
  return R;
}

/** The prior weight of minimum ABIC over u² = 10⁻⁵ … 10⁻¹ · tr AᵀA / tr R: u², the ABIC, the factor of AᵀA + u²R (null if none factored) and S(u). */
function minimumAbic(eq: NormalEquations, R: Float64Array, rows: number): { u2: number; abic: number; factor: Float64Array | null; misfit: number } {
  const n = CELLS;
  const { AtA, Atb, dataNorm } = eq;
  const logDetR = choleskyFactor(Float64Array.from(R), n);
  let traceA = 0;
  let traceR = 0;
  for (let i = 0; i < n; i++) {
    traceA += AtA[i * n + i]!;
    traceR += R[i * n + i]!;
  }
  const best = { u2: NaN, abic: Infinity, factor: null as Float64Array | null, misfit: NaN };
  for (let e = -5; e <= -1; e += 1) {
    const u2 = Math.pow(10, e) * (traceA / traceR);
    const L = new Float64Array(n * n);
    for (let i = 0; i < n * n; i++) L[i] = AtA[i]! + u2 * R[i]!;
    const logDet = choleskyFactor(L, n);
    if (!Number.isFinite(logDet)) continue;
    const x = choleskySolve(L, n, Atb, new Float64Array(n));
    // S(u) = ‖Ax − b‖² + u² xᵀRx = bᵀb − xᵀAᵀb at the minimum.
    let xAtb = 0;
    for (let i = 0; i < n; i++) xAtb += x[i]! * Atb[i]!;
    const S = Math.max(1e-300, dataNorm - xAtb);
    const abic = rows * Math.log(S) + logDet - n * Math.log(u2) - logDetR;
    if (abic < best.abic) Object.assign(best, { u2, abic, factor: L, misfit: S });
  }
  return best;
}

/** Non-negative minimiser of ½xᵀHx − xᵀAᵀb by projected Gauss–Seidel from the clamped unconstrained one (factor of H, or zero). */
function nonNegativeSolution(H: Float64Array, Atb: Float64Array, factor: Float64Array | null): Float64Array {
  const n = CELLS;
  const x = factor ? choleskySolve(factor, n, Atb, new Float64Array(n)) : new Float64Array(n);
  for (let i = 0; i < n; i++) x[i] = Math.max(0, x[i]!);
  for (let sweep = 0; sweep < 120; sweep++) {
    let change = 0;
    for (let i = 0; i < n; i++) {
      let s = Atb[i]!;
      for (let j = 0; j < n; j++) if (j !== i) s -= H[i * n + j]! * x[j]!;
      const v = Math.max(0, s / H[i * n + i]!);
      change = Math.max(change, Math.abs(v - x[i]!));
      x[i] = v;
    }
    if (change < 1e-10) break;
  }
  return x;
}

/** Peak frequency of the cell spectrum [rad/s]: the largest cell, refined by a parabola through it and its neighbours. */
function peakFrequency(omega: Float64Array, density: Float64Array, width: number): number {
  const nF = density.length;
  let pk = 0;
  for (let f = 1; f < nF; f++) if (density[f]! > density[pk]!) pk = f;
  let wPeak = omega[pk]!;
  if (pk > 0 && pk < nF - 1) {
    const a = density[pk - 1]!;
    const b = density[pk]!;
    const c = density[pk + 1]!;
    const den = a - 2 * b + c;
    if (den < 0) wPeak += (0.5 * (a - c) / den) * width;
  }
  return wPeak;
}

/**
 * Posterior standard deviations of Hs [m] and of the mean direction [rad] (linearised) on the cells left free by the
 * non-negativity constraint: σ̂² H_FF⁻¹ with σ̂² = `sigma2`; NaN when nothing is free or H_FF is not positive definite.
 */
function posteriorUncertainty(H: Float64Array, x: Float64Array, headings: Float64Array, moments: { m0: number; sx: number; sy: number }, scale: number, sigma2: number): { hs: number; heading: number } {
  const n = CELLS;
  const { m0, sx, sy } = moments;
  const free: number[] = [];
  for (let i = 0; i < n; i++) if (x[i]! > 0) free.push(i);
  const nf = free.length;
  const HF = new Float64Array(nf * nf);
  for (let a = 0; a < nf; a++) for (let b = 0; b < nf; b++) HF[a * nf + b] = H[free[a]! * n + free[b]!]!;
  if (!(m0 > 0) || nf === 0 || !Number.isFinite(choleskyFactor(HF, nf))) return { hs: NaN, heading: NaN };
  const r2 = sx * sx + sy * sy;
  const ones = new Float64Array(nf).fill(scale);
  const gDir = Float64Array.from(free, (i) => (scale * (sx * Math.sin(headings[i % DIRECTION_CELLS]!) - sy * Math.cos(headings[i % DIRECTION_CELLS]!))) / r2);
  const vOnes = choleskySolve(HF, nf, ones, new Float64Array(nf));
  const vDir = choleskySolve(HF, nf, gDir, new Float64Array(nf));
  let varM0 = 0;
  let varDir = 0;
  for (let i = 0; i < nf; i++) {
    varM0 += ones[i]! * vOnes[i]!;
    varDir += gDir[i]! * vDir[i]!;
  }
  return { hs: (2 / Math.sqrt(m0)) * Math.sqrt(Math.max(0, varM0 * sigma2)), heading: Math.sqrt(Math.max(0, varDir * sigma2)) };
}

/**
 * The Bayesian directional estimate (see the module comment) from the weighted rows of the fit, scaled by the
 * parametric fit's Hs² [m²] and centred on its Tp [s] within the band `omegaMin` … `omegaMax` [rad/s].
 */
export function directionalEstimate(model: ResponseModel, spectra: NormalisedSpectra, hs2: number, tp: number, omegaMin: number, omegaMax: number): DirectionalEstimate {
  const n = CELLS;
  const nF = FREQUENCY_CELLS;
  const nD = DIRECTION_CELLS;
  const wp = TWO_PI / tp;
  const lo = Math.max(omegaMin, 0.6 * wp);
  const grid: CellGrid = { lo, width: (Math.min(omegaMax, 2.2 * wp) - lo) / nF, scale: hs2 / 16 };
  const { width, scale } = grid;
  const equations = normalEquations(cellColumns(model, spectra, grid), spectra.data);
  const R = smoothnessPrior();
  const prior = minimumAbic(equations, R, spectra.rows);
  const H = new Float64Array(n * n);
  for (let i = 0; i < n * n; i++) H[i] = equations.AtA[i]! + prior.u2 * R[i]!;
  const x = nonNegativeSolution(H, equations.Atb, prior.factor);
  const omega = Float64Array.from({ length: nF }, (_, f) => lo + (f + 0.5) * width);
  const headings = Float64Array.from({ length: nD }, (_, d) => (d * TWO_PI) / nD);
  const density = Float64Array.from(x, (v) => (v * scale) / (width * (TWO_PI / nD)));
  const frequencyDensity = new Float64Array(nF);
  const moments = { m0: 0, sx: 0, sy: 0 };
  for (let f = 0; f < nF; f++) {
    for (let d = 0; d < nD; d++) {
      const e = x[f * nD + d]! * scale;
      frequencyDensity[f] += e / width;
      moments.m0 += e;
      moments.sx += e * Math.cos(headings[d]!);
      moments.sy += e * Math.sin(headings[d]!);
    }
  }
  return {
    omega,
    headings,
    density,
    frequencyDensity,
    hs: 4 * Math.sqrt(moments.m0),
    tp: TWO_PI / peakFrequency(omega, frequencyDensity, width),
    heading: wrapAngle(Math.atan2(moments.sy, moments.sx)),
    uncertainty: posteriorUncertainty(H, x, headings, moments, scale, prior.misfit / spectra.rows),
    hyperparameter: prior.u2,
    abic: prior.abic,
  };
}
