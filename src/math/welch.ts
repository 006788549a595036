/**
 * Welch's averaged, windowed periodogram estimate of the cross-spectral density matrix of several equally sampled
 * channels (Welch 1967, IEEE Trans. Audio Electroacoust. 15), with its detrending and windows. Densities are
 * one-sided and per rad/s, like the wave spectra of src/environment/spectra.ts: variance = ∫₀^{ω_Nyquist} S(ω) dω.
 * Cross-spectra follow the library's e^{+iωt} convention: for xᵢ(t) = Re{Hᵢ A e^{iωt}} the cross-spectrum Φᵢⱼ is
 * proportional to Hᵢ Hⱼ* (so Im Φᵢⱼ > 0 when channel i leads j). The input is not checked here: see
 * `welchCrossSpectra` (src/twin/spectral.ts) for the checked form.
 */
import { fft } from './fft.js';

/** How a segment is detrended before windowing: nothing, its mean removed, or its least-squares line removed. */
export type DetrendKind = 'none' | 'mean' | 'linear';

/** A copy of `x` with its mean (`'mean'`) or least-squares straight line in the sample index (`'linear'`) removed (units of x). */
export function detrend(x: ArrayLike<number>, kind: DetrendKind = 'linear'): Float64Array {
  const n = x.length;
  const out = Float64Array.from(x);
  if (kind === 'none' || n === 0) return out;
  let mean = 0;
  for (let i = 0; i < n; i++) mean += out[i]!;
  mean /= n;
  if (kind === 'mean' || n < 2) {
    for (let i = 0; i < n; i++) out[i] = out[i]! - mean;
    return out;
  }
  const c = (n - 1) / 2;
  let sxy = 0;
  let sxx = 0;
  for (let i = 0; i < n; i++) {
    sxy += (i - c) * (out[i]! - mean);
    sxx += (i - c) * (i - c);
  }
  const slope = sxy / sxx;
  for (let i = 0; i < n; i++) out[i] = out[i]! - mean - slope * (i - c);
  return out;
}

/** A spectral window: `'hann'` (periodic, w = ½(1 − cos 2πn/N)) or `'rectangular'`. */
export type WindowKind = 'hann' | 'rectangular';

/** Window weights of length n [-]. */
export function spectralWindow(kind: WindowKind, n: number): Float64Array {
  const w = new Float64Array(n);
  for (let i = 0; i < n; i++) w[i] = kind === 'hann' ? 0.5 * (1 - Math.cos((2 * Math.PI * i) / n)) : 1;
  return w;
}

/** Options of a Welch estimate. */
export interface WelchOptions {
  /** Samples per segment (default `defaultSegmentLength`). */
  segmentLength?: number;
  /** Overlap of consecutive segments as a fraction of the segment, in [0, 1) (default 0.5). */
  overlap?: number;
  /** Window (default `'hann'`). */
  window?: WindowKind;
  /** Detrending of each segment (default `'linear'`). */
  detrend?: DetrendKind;
}

/** A cross-spectral density matrix Φᵢⱼ(ω) of C channels at F frequencies. */
export interface CrossSpectra {
  /** Frequencies ω_k = 2πk/(L Δt) [rad/s], k = 0 … L/2, ascending. */
  omega: Float64Array;
  /** Number of channels C. */
  channelCount: number;
  /** Re Φᵢⱼ(ω_k) at index (k·C + i)·C + j [unit_i·unit_j·s/rad], one-sided. */
  re: Float64Array;
  /** Im Φᵢⱼ(ω_k), same layout; Φⱼᵢ = Φᵢⱼ*. */
  im: Float64Array;
  /** Number of segments averaged. */
  segments: number;
  /** Samples per segment L. */
  segmentLength: number;
  /** Equivalent degrees of freedom ν of each auto-spectral estimate (Welch 1967 for the window and overlap): var Ŝ ≈ 2S²/ν. */
  degreesOfFreedom: number;
  /** Frequency resolution 2π/(L Δt) [rad/s]. */
  resolution: number;
}

/** The default segment length of N samples: the largest power of two ≤ N/4, at least 16 and at most N. */
export function defaultSegmentLength(n: number): number {
  let L = 16;
  while (L * 2 <= n / 4) L *= 2;
  return Math.min(L, n);
}

/** Adds Xᵢ(k) Xⱼ*(k) of one segment's transforms (`xr`, `xi` per channel) into the upper triangle of `re`, `im` at k = 0 … F − 1. */
function addSegmentProducts(xr: readonly Float64Array[], xi: readonly Float64Array[], F: number, re: Float64Array, im: Float64Array): void {
  const C = xr.length;
  for (let k = 0; k < F; k++) {
    for (let i = 0; i < C; i++) {
      const ar = xr[i]![k]!;
      const ai = xi[i]![k]!;
      for (let j = i; j < C; j++) {
        const br = xr[j]![k]!;
        const bi = xi[j]![k]!;
        const at = (k * C + i) * C + j;
        re[at] = re[at]! + ar * br + ai * bi;
        im[at] = im[at]! + ai * br - ar * bi;
      }
    }
  }
}

/**
 * Scales the summed products to one-sided densities, 2 Δt/(2π Σw² K) (1 instead of 2 at ω = 0 and the Nyquist
 * frequency), and fills the lower triangle with the conjugates.
 */
function scaleToDensity(re: Float64Array, im: Float64Array, C: number, L: number, sampleInterval: number, sw2: number, segments: number): void {
  const F = Math.floor(L / 2) + 1;
  for (let k = 0; k < F; k++) {
    const edge = k === 0 || (L % 2 === 0 && k === F - 1);
    const scale = ((edge ? 1 : 2) * sampleInterval) / (2 * Math.PI * sw2 * segments);
    for (let i = 0; i < C; i++) {
      for (let j = i; j < C; j++) {
        const at = (k * C + i) * C + j;
        re[at] = re[at]! * scale;
        im[at] = im[at]! * scale;
        const mirror = (k * C + j) * C + i;
        re[mirror] = re[at]!;
        im[mirror] = -im[at]!;
      }
    }
  }
}

/**
 * Welch's estimate of the cross-spectral density matrix: segments of L samples overlapping by `overlap`, each
 * detrended and windowed, Φᵢⱼ(ω_k) = 2 Δt/(2π Σw²) · mean over segments of Xᵢ(k) Xⱼ*(k), so that ∫ Φᵢᵢ dω is the
 * variance of channel i. Unchecked: C ≥ 1 channels of equal length N of finite samples, Δt > 0, 2 ≤ L ≤ N,
 * 0 ≤ overlap < 1.
 * @param channels C series of equal length N (units of each channel)
 * @param sampleInterval Δt [s]
 */
export function welchCrossSpectralDensity(channels: readonly ArrayLike<number>[], sampleInterval: number, options: Readonly<WelchOptions> = {}): CrossSpectra {
  const C = channels.length;
  const N = channels[0]!.length;
  const L = options.segmentLength ?? defaultSegmentLength(N);
  const step = Math.max(1, Math.round(L * (1 - (options.overlap ?? 0.5))));
  const segments = 1 + Math.floor((N - L) / step);
  const w = spectralWindow(options.window ?? 'hann', L);
  const trend = options.detrend ?? 'linear';
  let sw2 = 0;
  for (let i = 0; i < L; i++) sw2 += w[i]! * w[i]!;
  const F = Math.floor(L / 2) + 1;
  const re = new Float64Array(F * C * C);
  const im = new Float64Array(F * C * C);
  const xr: Float64Array[] = Array.from({ length: C }, () => new Float64Array(L));
  const xi: Float64Array[] = Array.from({ length: C }, () => new Float64Array(L));
  const piece = new Float64Array(L);
  for (let s = 0; s < segments; s++) {
    for (let c = 0; c < C; c++) {
      const src = channels[c]!;
      for (let i = 0; i < L; i++) piece[i] = src[s * step + i]!;
      const d = detrend(piece, trend);
      const r = xr[c]!;
      const q = xi[c]!;
      for (let i = 0; i < L; i++) {
        r[i] = d[i]! * w[i]!;
        q[i] = 0;
      }
      fft(r, q);
    }
    addSegmentProducts(xr, xi, F, re, im);
  }
  scaleToDensity(re, im, C, L, sampleInterval, sw2, segments);
  const resolution = (2 * Math.PI) / (L * sampleInterval);
  const omega = Float64Array.from({ length: F }, (_, k) => k * resolution);
  return { omega, channelCount: C, re, im, segments, segmentLength: L, degreesOfFreedom: welchDegreesOfFreedom(w, step, segments), resolution };
}

/**
 * Equivalent degrees of freedom of a Welch average (Welch 1967, eq. for overlapped segments):
 * ν = 2K / (1 + 2 Σ_{m=1}^{K−1} (1 − m/K) ρ(m)²), ρ(m) the window's overlap correlation at a shift of m steps.
 */
function welchDegreesOfFreedom(w: Float64Array, step: number, segments: number): number {
  const L = w.length;
  let s2 = 0;
  for (let i = 0; i < L; i++) s2 += w[i]! * w[i]!;
  let sum = 0;
  for (let m = 1; m < segments && m * step < L; m++) {
    let c = 0;
    for (let i = 0; i + m * step < L; i++) c += w[i]! * w[i + m * step]!;
    const rho = c / s2;
    sum += (1 - m / segments) * rho * rho;
  }
  return (2 * segments) / (1 + 2 * sum);
}
