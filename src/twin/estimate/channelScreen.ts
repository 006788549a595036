/**
 * Which measured channels {@link estimateSeaState} can use (issue 24): a channel that is constant (a dead sensor, all
 * zero or stuck at one value), stuck at its median for more than half of the record, holds a gross spike, lies more
 * than 30 orders of magnitude below the largest channel, or (after the spectral analysis) has no variance in the
 * band of the fit is left out with a `twin.channel-dropped` warning naming it and why; the estimate uses the others,
 * and with none left it is `twin.no-usable-channel`. Also the common power-of-two scale the analysis runs at, so that
 * amplitudes of 1e±150 neither overflow nor underflow the cross-spectra (every result is scaled back exactly).
 */
import type { DofName } from '../../hydro/dofs.js';
import type { WarningHandler } from '../../warnings.js';
import { TwinError } from '../errors.js';

/** A channel left out of the estimate and why. */
export interface DroppedChannel {
  /** The channel. */
  channel: DofName;
  /** `constant` (all samples equal to round-off), `stuck` (more than half at one value), `spike` (a sample beyond 100 robust σ), `scale` (30 orders of magnitude below the largest channel), `flat` (no variance in the band of the fit). */
  reason: 'constant' | 'stuck' | 'spike' | 'scale' | 'flat';
  /** What was found, as the warning says it. */
  message: string;
}

/** A sample further from the median than this many robust standard deviations (1.4826 × the median absolute deviation) is a spike. */
export const SPIKE_LIMIT = 100;
/** A channel whose RMS is below this fraction of the largest channel's is unusable at any common scale. */
const SCALE_LIMIT = 1e-30;

/** Largest |x| and RMS of x about its mean, without overflow (normalised by the largest |x| first). */
function spread(x: ArrayLike<number>): { largest: number; rms: number; range: number } {
  let largest = 0;
  let lo = Infinity;
  let hi = -Infinity;
  for (let i = 0; i < x.length; i++) {
    largest = Math.max(largest, Math.abs(x[i]!));
    lo = Math.min(lo, x[i]!);
    hi = Math.max(hi, x[i]!);
  }
  if (!(largest > 0)) return { largest: 0, rms: 0, range: 0 };
  let mean = 0;
  for (let i = 0; i < x.length; i++) mean += x[i]! / largest;
  mean /= x.length;
  let sum = 0;
  for (let i = 0; i < x.length; i++) sum += (x[i]! / largest - mean) ** 2;
  // hi − lo may overflow for values of opposite sign near the largest double: halve first.
  return { largest, rms: largest * Math.sqrt(sum / x.length), range: 2 * (hi / 2 - lo / 2) };
}

/** Median of a sorted array. */
function median(sorted: Float64Array): number {
  const n = sorted.length;
  return n % 2 === 1 ? sorted[(n - 1) / 2]! : sorted[n / 2 - 1]! / 2 + sorted[n / 2]! / 2;
}

/** Why channel `x` cannot be used on its own (constant, stuck, spike), or null. */
function defect(name: DofName, x: ArrayLike<number>, time: ArrayLike<number>): DroppedChannel | null {
  const { largest, range } = spread(x);
  if (!(range > 1e-12 * largest)) return { channel: name, reason: 'constant', message: `channel ${name} is constant (${largest === 0 ? 'all zero' : `every sample ${x[0]}`}): a dead sensor` };
  const sorted = Float64Array.from(x).sort();
  const centre = median(sorted);
  const deviation = Float64Array.from(x, (v) => Math.abs(v / 2 - centre / 2)).sort();
  const sigma = 2 * 1.4826 * median(deviation);
  if (!(sigma > 0)) return { channel: name, reason: 'stuck', message: `channel ${name} holds the value ${centre} for more than half of the record: a stuck sensor` };
  let worst = 0;
  for (let i = 1; i < x.length; i++) if (Math.abs(x[i]! / 2 - centre / 2) > Math.abs(x[worst]! / 2 - centre / 2)) worst = i;
  const size = (2 * Math.abs(x[worst]! / 2 - centre / 2)) / sigma;
  if (size > SPIKE_LIMIT) return { channel: name, reason: 'spike', message: `channel ${name} sample ${worst} (t = ${time[worst]} s) is ${x[worst]}, ${size.toExponential(2)} robust standard deviations from the median ${centre.toPrecision(4)} (more than ${SPIKE_LIMIT}): a spike; repair or cut it out` };
  return null;
}

/** Reports `dropped` channels (warnings) and throws `twin.no-usable-channel` when no channel is left. */
export function reportDropped(dropped: readonly DroppedChannel[], remaining: number, onWarning: WarningHandler): void {
  if (remaining === 0) {
    const first = dropped[0]!;
    throw new TwinError('no-usable-channel', `estimateSeaState: no channel can be used: ${dropped.map((d) => d.message).join('; ')}. Check the sensors or give other channels.`, `channels.${first.channel}`);
  }
  for (const d of dropped) onWarning({ code: 'twin.channel-dropped', message: `estimateSeaState: ${d.message}; the estimate uses the other channels.` });
}

/**
 * The channels that can be used: those without a {@link defect} and not {@link SCALE_LIMIT} below the largest; the
 * others are `dropped` (reported by {@link reportDropped}).
 */
export function screenChannels(names: readonly DofName[], series: readonly ArrayLike<number>[], time: ArrayLike<number>): { keep: number[]; dropped: DroppedChannel[] } {
  const dropped: DroppedChannel[] = [];
  const candidates: number[] = [];
  names.forEach((name, c) => {
    const found = defect(name, series[c]!, time);
    if (found) dropped.push(found);
    else candidates.push(c);
  });
  const rms = series.map((x) => spread(x).rms);
  const top = Math.max(0, ...candidates.map((c) => rms[c]!));
  const keep = candidates.filter((c) => {
    if (rms[c]! >= SCALE_LIMIT * top) return true;
    dropped.push({ channel: names[c]!, reason: 'scale', message: `channel ${names[c]} varies by ${rms[c]!.toExponential(2)} RMS, more than 30 orders of magnitude below the largest channel (${top.toExponential(2)}): check its units` });
    return false;
  });
  return { keep, dropped };
}

/** A power of two 2^k that brings the largest RMS of `series` near 1 (exact to apply and to undo). */
export function commonScale(series: readonly ArrayLike<number>[]): number {
  const top = Math.max(...series.map((x) => spread(x).rms));
  const exponent = Math.max(-1000, Math.min(1000, -Math.round(Math.log2(top))));
  return 2 ** exponent;
}
