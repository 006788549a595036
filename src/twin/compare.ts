/**
 * The twin's comparison of measured and modelled channels and its threshold alarms. Statistics are those of the
 * irregular-sea module (src/motion/rao/spectralStatistics.ts): spectral moments m_n = ∫ ωⁿ S(ω) dω of each channel's Welch
 * spectrum (`momentsOfTable`) turned into RMS, zero-crossing period and most probable maximum by
 * `statisticsFromMoments` — the same numbers `responseStatistics` gives for a modelled sea state.
 */
import type { ChannelRecord } from '../channel.js';
import { momentsOfTable, statisticsFromMoments, type ResponseStatistics } from '../motion/rao/spectralStatistics.js';
import { TwinError } from './errors.js';
import { welchCrossSpectra } from './spectral.js';

function sampleInterval(where: string, time: ArrayLike<number>): number {
  const n = time.length;
  if (n < 16) throw new TwinError('window-too-short', `${where}: the record has ${n} samples; at least 16 are needed.`, 'time');
  for (let i = 0; i < n; i++) if (!Number.isFinite(time[i]!)) throw new TwinError('invalid-time', `${where}: time[${i}] is ${time[i]}; sample times must be finite numbers in s.`, `time[${i}]`);
  const dt = (time[n - 1]! - time[0]!) / (n - 1);
  for (let i = 1; i < n; i++) {
    const step = time[i]! - time[i - 1]!;
    if (!(step > 0)) throw new TwinError('unsorted-time', `${where}: time[${i}] = ${time[i]} s is not after time[${i - 1}] = ${time[i - 1]} s; sort the samples and remove duplicates.`, `time[${i}]`);
    if (Math.abs(step - dt) > 0.01 * dt) throw new TwinError('uneven-time', `${where}: the time step between samples ${i - 1} and ${i} is ${step} s but the mean step is ${dt.toPrecision(6)} s; statistics need evenly spaced samples.`, `time[${i}]`);
  }
  return dt;
}

function checkSeries(where: string, name: string, x: ArrayLike<number> | undefined, n: number): ArrayLike<number> {
  if (!x) throw new TwinError('no-channels', `${where}: channel '${name}' is missing.`, name);
  if (x.length !== n) throw new TwinError('invalid-record', `${where}: channel '${name}' has ${x.length} samples but time has ${n}.`, name);
  for (let i = 0; i < n; i++) if (!Number.isFinite(x[i]!)) throw new TwinError('invalid-sample', `${where}: channel '${name}' sample ${i} is ${x[i]}; repair or cut out non-finite samples first.`, `${name}[${i}]`);
  return x;
}

/**
 * Short-term statistics of a measured channel [its unit]: m0, m1, m2, m4 of its Welch spectrum (mean removed,
 * `momentsOfTable`) through `statisticsFromMoments` (most probable maximum over `durationS`, default 3 h), plus the mean.
 * @throws TwinError for fewer than 16 samples, non-finite values, unsorted or uneven times
 */
export function spectralStatistics(time: ArrayLike<number>, values: ArrayLike<number>, durationS = 10800, name = ''): ResponseStatistics & { mean: number } {
  const dt = sampleInterval('spectralStatistics', time);
  const x = checkSeries('spectralStatistics', name || 'values', values, time.length);
  let mean = 0;
  for (let i = 0; i < x.length; i++) mean += x[i]!;
  mean /= x.length;
  const spectra = welchCrossSpectra([x], dt, { detrend: 'mean' });
  const moments = momentsOfTable(spectra.omega, spectra.re);
  return { ...statisticsFromMoments(moments, durationS, name), mean };
}

/** Options of {@link compareChannels}. */
export interface CompareOptions {
  /** Length of the sub-windows over which the ratio of standard deviations is followed [s] (default 300). */
  windowDuration?: number;
}

/** Discrepancy of one channel between measurement and model. */
export interface ChannelComparison {
  /** Channel name. */
  name: string;
  /** RMS of measured − modelled [unit of the channel]. */
  rmsDifference: number;
  /** Standard deviation of the measured channel (√m0) [unit]. */
  measuredStd: number;
  /** Standard deviation of the modelled channel [unit]. */
  modelledStd: number;
  /** measuredStd / modelledStd [-] (NaN if the model is still). */
  stdRatio: number;
  /** The ratio in consecutive sub-windows: start and end time [s], ratio [-]. */
  windows: { start: number; end: number; stdRatio: number }[];
  /** Least-squares slope of the sub-window ratios against time [1/h] (0 with fewer than two windows). */
  ratioDrift: number;
}

function std(x: ArrayLike<number>, from: number, to: number): number {
  let mean = 0;
  for (let i = from; i < to; i++) mean += x[i]!;
  mean /= to - from;
  let v = 0;
  for (let i = from; i < to; i++) v += (x[i]! - mean) ** 2;
  return Math.sqrt(v / (to - from));
}

/**
 * Compares measured and modelled channels sampled at the same times: RMS of the difference, ratio of the standard
 * deviations over the whole record and in sub-windows of `windowDuration`, and the drift of that ratio [1/h] —
 * a model whose sea state has gone stale shows a ratio moving away from 1.
 * @param measured the measured record (times and channels); @param modelled the same channel names → model samples at those times
 * @throws TwinError for a channel missing from `modelled`, unequal lengths, non-finite samples, bad times
 */
export function compareChannels(measured: Readonly<ChannelRecord>, modelled: Readonly<ChannelRecord['channels']>, options: CompareOptions = {}): ChannelComparison[] {
  const where = 'compareChannels';
  const time = measured.time;
  const dt = sampleInterval(where, time);
  const n = time.length;
  const windowDuration = options.windowDuration ?? 300;
  if (!(windowDuration > 0)) throw new TwinError('invalid-option', `${where}: windowDuration must be a positive time in s, got ${windowDuration}.`, 'windowDuration');
  const per = Math.max(2, Math.min(n, Math.round(windowDuration / dt)));
  const names = Object.keys(measured.channels).filter((name) => measured.channels[name] !== undefined);
  if (names.length === 0) throw new TwinError('no-channels', `${where}: no measured channels given.`, 'measured');
  return names.map((name) => {
    const a = checkSeries(where, name, measured.channels[name], n);
    const b = checkSeries(where, name, modelled[name], n);
    let sq = 0;
    for (let i = 0; i < n; i++) sq += (a[i]! - b[i]!) ** 2;
    const sa = std(a, 0, n);
    const sb = std(b, 0, n);
    const windows: ChannelComparison['windows'] = [];
    for (let start = 0; start + per <= n; start += per) {
      const ma = std(a, start, start + per);
      const mb = std(b, start, start + per);
      windows.push({ start: time[start]!, end: time[start + per - 1]!, stdRatio: mb > 0 ? ma / mb : NaN });
    }
    let drift = 0;
    const good = windows.filter((w) => Number.isFinite(w.stdRatio));
    if (good.length >= 2) {
      const tm = good.reduce((s, w) => s + 0.5 * (w.start + w.end), 0) / good.length;
      const rm = good.reduce((s, w) => s + w.stdRatio, 0) / good.length;
      let sxy = 0;
      let sxx = 0;
      for (const w of good) {
        const t = 0.5 * (w.start + w.end) - tm;
        sxy += t * (w.stdRatio - rm);
        sxx += t * t;
      }
      drift = sxx > 0 ? (sxy / sxx) * 3600 : 0;
    }
    return { name, rmsDifference: Math.sqrt(sq / n), measuredStd: sa, modelledStd: sb, stdRatio: sb > 0 ? sa / sb : NaN, windows, ratioDrift: drift };
  });
}

/** A threshold on one channel. */
export interface AlarmLimit {
  /** Channel name (e.g. `roll`, `hawser tension`). */
  channel: string;
  /** The limit [unit of the channel]: on |x| for `amplitude` (roll), on x itself for `upper` (a tension). */
  limit: number;
  /** `amplitude` (default): |x| ≤ limit, amplitudes about zero; `upper`: x ≤ limit, amplitudes about the record's mean. */
  kind?: 'amplitude' | 'upper';
  /** Fraction of the limit at which the predicted maximum raises a warning (default 0.8). */
  warningFraction?: number;
}

/** The state of one alarm. */
export interface AlarmState {
  /** Channel name. */
  channel: string;
  /** The limit [unit]. */
  limit: number;
  /** `alarm` if the record already crossed the limit or the most probable maximum over `durationS` does; `warning` above `warningFraction` of it; else `ok`. */
  level: 'ok' | 'warning' | 'alarm';
  /** Largest measured |x| (amplitude) or x (upper) in the record [unit]. */
  measuredMax: number;
  /** Predicted largest value over `durationS`: most probable maximum amplitude (plus the mean for `upper`) [unit]. */
  predictedMax: number;
  /** Probability that the limit is exceeded at least once in `durationS` (Rayleigh amplitudes, D/Tz cycles) [-]. */
  exceedanceProbability: number;
  /** Statistics of the channel (`spectralStatistics`). */
  statistics: ResponseStatistics & { mean: number };
}

/**
 * Threshold alarms from a window of measurements: for each limit, the channel's statistics (`spectralStatistics`, the
 * irregular-sea module's `statisticsFromMoments`), its most probable maximum over the next `durationS` seconds
 * (default 3 h) and the probability of exceeding the limit in that time, P = 1 − exp(−(D/Tz) e^{−a²/(2m0)}) with a the
 * limit above the mean level (0 for `amplitude`). By that definition P = 1 − 1/e when the limit equals the most
 * probable maximum.
 * @throws TwinError for a limit on a missing channel, a non-positive or non-finite limit, bad samples or times
 */
export function evaluateAlarms(record: Readonly<ChannelRecord>, limits: readonly AlarmLimit[], durationS = 10800): AlarmState[] {
  const where = 'evaluateAlarms';
  const { time, channels } = record;
  return limits.map((l) => {
    if (!channels[l.channel]) throw new TwinError('no-channels', `${where}: there is no channel '${l.channel}' for its limit; the channels are ${Object.keys(channels).filter((k) => channels[k] !== undefined).join(', ') || 'none'}.`, l.channel);
    if (!Number.isFinite(l.limit) || ((l.kind ?? 'amplitude') === 'amplitude' && !(l.limit > 0))) throw new TwinError('invalid-option', `${where}: the limit of '${l.channel}' must be a finite number (> 0 for an amplitude limit), got ${l.limit}.`, l.channel);
    const stats = spectralStatistics(time, channels[l.channel]!, durationS, l.channel);
    const x = channels[l.channel]!;
    const upper = l.kind === 'upper';
    let measuredMax = -Infinity;
    for (let i = 0; i < x.length; i++) measuredMax = Math.max(measuredMax, upper ? x[i]! : Math.abs(x[i]!));
    const base = upper ? stats.mean : 0;
    const predictedMax = base + stats.mostProbableMaximum;
    const a = l.limit - base;
    const cycles = stats.zeroCrossingPeriod > 0 ? durationS / stats.zeroCrossingPeriod : 0;
    const exceedanceProbability = a <= 0 ? 1 : stats.m0 > 0 ? 1 - Math.exp(-cycles * Math.exp(-(a * a) / (2 * stats.m0))) : 0;
    const fraction = l.warningFraction ?? 0.8;
    const level = measuredMax > l.limit || predictedMax > l.limit ? 'alarm' : predictedMax > fraction * l.limit ? 'warning' : 'ok';
    return { channel: l.channel, limit: l.limit, level, measuredMax, predictedMax, exceedanceProbability, statistics: stats };
  });
}
