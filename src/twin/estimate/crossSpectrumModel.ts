/**
 * The linear model that links a directional wave spectrum to the cross-spectra of measured responses in encounter
 * frequency, as a Welch analysis of a record would see them (internal to the twin):
 *   Φᵢⱼ(ω_e) = ∫∫ Hᵢ(ω, β) Hⱼ*(ω, β) S(ω, β) δ(ω_e − |ω_e(ω, β)|) dω dβ   (conjugated where ω_e(ω, β) < 0),
 * ω_e(ω, β) = ω − k U cos β (`encounterFrequency`), convolved with the spectral window of the Welch analysis.
 * The (ω, β) plane is split into cells; each cell's energy is deposited along its ω_e image (sub-sampled so that the
 * many-to-one map of following seas and its turning point ω_e,max = g/(4U cos β) are integrated, not sampled), onto a
 * histogram four times finer than the Welch resolution, which is then convolved with the window's kernel
 * K(ν) = Δt |W(ν)|²/(2π Σw²) and read at the Welch frequencies.
 */
import { encounterFrequency } from '../../environment/waves.js';
import type { Environment } from '../../environment/environment.js';
import type { RaoTable } from '../../hydro/raoTable.js';
import { spectralWindow, type WindowKind } from '../../math/welch.js';

/** Histogram refinement relative to the Welch resolution. */
const REFINE = 4;
/** Kernel half-width in Welch bins. */
const KERNEL_BINS = 4;

/** What a {@link CrossSpectrumModel} is built from: the RAOs of the channels, the speed, the cell grid and the Welch analysis. */
export interface CrossSpectrumModelSetup {
  transfer: RaoTable;
  /** DOF index of each channel in the table. */
  dofs: readonly number[];
  speed: number;
  environment: Pick<Environment, 'g' | 'depth'>;
  /** Wave-frequency band [rad/s] and its cell count. */
  omegaMin: number;
  omegaMax: number;
  frequencyCells: number;
  /** Direction cells over [0, 2π). */
  directionCells: number;
  /** Welch analysis: resolution [rad/s], bins 0 … binCount − 1, segment length and window. */
  resolution: number;
  binCount: number;
  segmentLength: number;
  sampleInterval: number;
  window: WindowKind;
}

/**
 * The cross-spectra a directional wave spectrum gives at the Welch bins (see the module comment), from precomputed
 * transfer products and deposits. Real components per bin: Q = C² (C autos, then Re and Im of each pair i < j).
 */
export class CrossSpectrumModel {
  readonly channelCount: number;
  readonly components: number;
  readonly omega: Float64Array;
  readonly beta: Float64Array;
  readonly dOmega: number;
  readonly dBeta: number;
  readonly binCount: number;
  /** [cell·Q + q] transfer products of cell (k·M + m). */
  private readonly products: Float64Array;
  /** Which components are imaginary parts (their sign flips where ω_e < 0). */
  private readonly imaginary: Uint8Array;
  /** CSR deposits per cell: fine bin, weight (real parts) and weight × sign of ω_e (imaginary parts). */
  private readonly start: Int32Array;
  private readonly fine: Int32Array;
  private readonly weight: Float64Array;
  private readonly signedWeight: Float64Array;
  private readonly kernel: Float64Array;
  private readonly hist: Float64Array;
  private readonly fineCount: number;
  /** Pair (i, j) of each component q (i = j for autos). */
  readonly pairs: readonly [number, number, 'auto' | 're' | 'im'][];

  constructor(setup: CrossSpectrumModelSetup) {
    const C = setup.dofs.length;
    this.channelCount = C;
    const pairs: [number, number, 'auto' | 're' | 'im'][] = [];
    for (let i = 0; i < C; i++) pairs.push([i, i, 'auto']);
    for (let i = 0; i < C; i++) for (let j = i + 1; j < C; j++) pairs.push([i, j, 're'], [i, j, 'im']);
    this.pairs = pairs;
    const Q = pairs.length;
    this.components = Q;
    this.imaginary = Uint8Array.from(pairs, (p) => (p[2] === 'im' ? 1 : 0));
    const K = setup.frequencyCells;
    const M = setup.directionCells;
    this.dOmega = (setup.omegaMax - setup.omegaMin) / K;
    this.dBeta = (2 * Math.PI) / M;
    this.omega = Float64Array.from({ length: K }, (_, k) => setup.omegaMin + (k + 0.5) * this.dOmega);
    this.beta = Float64Array.from({ length: M }, (_, m) => m * this.dBeta);
    this.binCount = setup.binCount;
    const delta = setup.resolution / REFINE;
    this.fineCount = (setup.binCount - 1) * REFINE + 1 + REFINE * KERNEL_BINS + 2;
    this.hist = new Float64Array(this.fineCount * Q);
    this.products = new Float64Array(K * M * Q);
    const h = new Float64Array(2 * setup.transfer.dofCount);
    const start: number[] = [0];
    const fine: number[] = [];
    const weight: number[] = [];
    const sign: number[] = [];
    for (let k = 0; k < K; k++) {
      for (let m = 0; m < M; m++) {
        const cell = k * M + m;
        setup.transfer.interpolateAllInto(this.omega[k]!, this.beta[m]!, h);
        pairs.forEach(([i, j, part], q) => {
          const ar = h[2 * setup.dofs[i]!]!;
          const ai = h[2 * setup.dofs[i]! + 1]!;
          const br = h[2 * setup.dofs[j]!]!;
          const bi = h[2 * setup.dofs[j]! + 1]!;
          // Hᵢ Hⱼ* = (ar + i ai)(br − i bi)
          this.products[cell * Q + q] = part === 'im' ? ai * br - ar * bi : ar * br + ai * bi;
        });
        const footprint = this.footprint(k, m, setup, delta);
        for (const [f, [wt, ws]] of footprint) {
          fine.push(f);
          weight.push(wt);
          sign.push(ws);
        }
        start.push(fine.length);
      }
    }
    this.start = Int32Array.from(start);
    this.fine = Int32Array.from(fine);
    this.weight = Float64Array.from(weight);
    this.signedWeight = Float64Array.from(sign);
    this.kernel = windowKernel(spectralWindow(setup.window, setup.segmentLength), delta, setup.sampleInterval);
  }

  /**
   * The footprint of cell (k, m) on the fine histogram: fine bin → [weight, weight × sign of ω_e], from sub-samples
   * of the cell's ω range mapped to |ω_e| (enough of them that the ω_e image is integrated, not sampled).
   */
  private footprint(k: number, m: number, setup: CrossSpectrumModelSetup, delta: number): Map<number, [number, number]> {
    const lo = this.omega[k]! - 0.5 * this.dOmega;
    const hi = lo + this.dOmega;
    const eLo = encounterFrequency(lo, this.beta[m]!, setup.speed, setup.environment);
    const eHi = encounterFrequency(hi, this.beta[m]!, setup.speed, setup.environment);
    const eMid = encounterFrequency(this.omega[k]!, this.beta[m]!, setup.speed, setup.environment);
    const span = Math.max(Math.abs(eHi - eLo), Math.abs(eMid - eLo), Math.abs(eHi - eMid));
    const sub = Math.max(2, Math.ceil((2 * span) / delta));
    const footprint = new Map<number, [number, number]>();
    for (let s = 0; s < sub; s++) {
      const w = lo + ((s + 0.5) / sub) * this.dOmega;
      const we = encounterFrequency(w, this.beta[m]!, setup.speed, setup.environment);
      const x = Math.abs(we) / delta;
      const f0 = Math.floor(x);
      const t = x - f0;
      if (f0 + 1 >= this.fineCount) continue;
      const sg = we < 0 ? -1 : 1;
      for (const [f, wt] of [[f0, (1 - t) / sub], [f0 + 1, t / sub]] as const) {
        const entry = footprint.get(f) ?? [0, 0];
        entry[0] += wt;
        entry[1] += sg * wt;
        footprint.set(f, entry);
      }
    }
    return footprint;
  }

  /**
   * Model cross-spectra [bin·Q + q] (one-sided, per rad/s) of cell energies `energy[k·M + m]` [m²] into `out`
   * (length binCount·Q). Cells with zero energy are skipped.
   */
  evaluate(energy: Float64Array, out: Float64Array): Float64Array {
    const Q = this.components;
    const hist = this.hist;
    hist.fill(0);
    const cells = energy.length;
    const { start, fine, weight, signedWeight, products, imaginary } = this;
    for (let cell = 0; cell < cells; cell++) {
      const e = energy[cell]!;
      if (e === 0) continue;
      const pBase = cell * Q;
      const end = start[cell + 1]!;
      for (let d = start[cell]!; d < end; d++) {
        const base = fine[d]! * Q;
        const wr = e * weight[d]!;
        const wi = e * signedWeight[d]!;
        for (let q = 0; q < Q; q++) hist[base + q] += (imaginary[q] === 1 ? wi : wr) * products[pBase + q]!;
      }
    }
    this.convolve(out);
    return out;
  }

  private convolve(out: Float64Array): void {
    const Q = this.components;
    const J = REFINE * KERNEL_BINS;
    const hist = this.hist;
    const kernel = this.kernel;
    out.fill(0);
    for (let b = 0; b < this.binCount; b++) {
      const centre = b * REFINE;
      const o = b * Q;
      for (let j = -J; j <= J; j++) {
        const kj = kernel[j + J]!;
        const f = centre - j;
        if (f >= 0 && f < this.fineCount) for (let q = 0; q < Q; q++) out[o + q] += kj * hist[f * Q + q]!;
        // one-sided spectrum: energy at −ω_f leaks into +ω_b too (conjugate for imaginary parts)
        const g = j - centre;
        if (g > 0 && g < this.fineCount) for (let q = 0; q < Q; q++) out[o + q] += kj * (this.imaginary[q] ? -hist[g * Q + q]! : hist[g * Q + q]!);
      }
    }
  }
}

/**
 * The window's spectral kernel K(jδ) = |W(jδ)|², j = −J … J (J = REFINE·KERNEL_BINS), normalised to Σ K δ = 1
 * [s/rad], for fine steps δ [rad/s] and the sample interval Δt [s].
 */
function windowKernel(win: Float64Array, delta: number, sampleInterval: number): Float64Array {
  const J = REFINE * KERNEL_BINS;
  const L = win.length;
  const kernel = new Float64Array(2 * J + 1);
  let total = 0;
  for (let j = -J; j <= J; j++) {
    const nu = j * delta * sampleInterval;
    let re = 0;
    let im = 0;
    for (let n = 0; n < L; n++) {
      re += win[n]! * Math.cos(nu * n);
      im -= win[n]! * Math.sin(nu * n);
    }
    kernel[j + J] = re * re + im * im;
    total += kernel[j + J]! * delta;
  }
  for (let j = 0; j <= 2 * J; j++) kernel[j] = kernel[j]! / total;
  return kernel;
}
