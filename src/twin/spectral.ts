/**
 * The twin's spectral analysis of measured records: Welch's cross-spectral density matrix (src/math/welch.ts)
 * behind the checks a measured record needs, each refusal a `TwinError` (`twin.invalid-input`) naming the field.
 */
import { defaultSegmentLength, welchCrossSpectralDensity, type CrossSpectra, type WelchOptions } from '../math/welch.js';
import { TwinError } from './errors.js';

/** Throws `twin.invalid-input` for no channels, unequal lengths or a non-finite sample. */
function checkChannels(channels: readonly ArrayLike<number>[]): void {
  const C = channels.length;
  if (C === 0) throw new TwinError('invalid-input', 'welchCrossSpectra: no channels given; pass at least one time series.', 'channels');
  const N = channels[0]!.length;
  for (let c = 0; c < C; c++) {
    if (channels[c]!.length !== N) throw new TwinError('invalid-input', `welchCrossSpectra: channel ${c} has ${channels[c]!.length} samples but channel 0 has ${N}; give every channel the same samples.`, `channels[${c}]`);
    for (let n = 0; n < N; n++) if (!Number.isFinite(channels[c]![n]!)) throw new TwinError('invalid-input', `welchCrossSpectra: channel ${c} sample ${n} is ${channels[c]![n]}; remove or repair non-finite samples before the analysis.`, `channels[${c}]`);
  }
}

/**
 * Welch's averaged, windowed periodogram estimate of the cross-spectral density matrix of several equally sampled
 * channels (Welch 1967; `welchCrossSpectralDensity` of src/math/welch.ts) after checking the record and the options:
 * one-sided densities per rad/s, ∫ Φᵢᵢ dω the variance of channel i, Φᵢⱼ ∝ Hᵢ Hⱼ* (e^{+iωt}).
 * @param channels C series of equal length N (units of each channel)
 * @param sampleInterval Δt [s], > 0
 * @param options segment length (default the largest power of two ≤ N/4, at least 16 and at most N), overlap (0.5),
 *   window (`'hann'`), detrending (`'linear'`)
 * @throws TwinError `twin.invalid-input` for no channels, unequal lengths, a non-finite sample, a segment longer than the record or a bad option
 */
export function welchCrossSpectra(channels: readonly ArrayLike<number>[], sampleInterval: number, options: WelchOptions = {}): CrossSpectra {
  checkChannels(channels);
  const N = channels[0]!.length;
  if (!(sampleInterval > 0) || !Number.isFinite(sampleInterval)) throw new TwinError('invalid-input', `welchCrossSpectra: sampleInterval must be a positive time step in s, got ${sampleInterval}.`, 'sampleInterval');
  const L = options.segmentLength ?? defaultSegmentLength(N);
  if (!Number.isInteger(L) || L < 2 || L > N) throw new TwinError('invalid-input', `welchCrossSpectra: segmentLength must be an integer in 2 … ${N} (the record length), got ${L}.`, 'segmentLength');
  const overlap = options.overlap ?? 0.5;
  if (!(overlap >= 0 && overlap < 1)) throw new TwinError('invalid-input', `welchCrossSpectra: overlap must be a fraction in [0, 1), got ${overlap}.`, 'overlap');
  const kind = options.window ?? 'hann';
  if (kind !== 'hann' && kind !== 'rectangular') throw new TwinError('invalid-input', `welchCrossSpectra: window must be 'hann' or 'rectangular', got '${String(kind)}'.`, 'window');
  return welchCrossSpectralDensity(channels, sampleInterval, { ...options, segmentLength: L });
}
