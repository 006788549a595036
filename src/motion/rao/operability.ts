/**
 * Operability: for limiting criteria on response statistics (roll significant amplitude < 2°, hawser
 * tension below breaking load / safety factor, …), a go / no-go table over Hs × Tp × wave heading.
 *
 * The directional integrals of |ω_e|ⁿ|H|² are taken once per heading on one log-spaced frequency grid shared
 * by all sea states, so a cell costs only the moment sums m_n = Σ_k q_k S(ω_k; Hs, Tp) Gₙ,c(ω_k, β) with
 * Gₙ,c = Σⱼ wⱼ |ω_e|ⁿ |H_c(ω_k, β + θⱼ)|² (`transferMoments`, the spectral method of `responseStatistics`).
 * The result is plain data (typed arrays), so a Web Worker can post it to a page.
 */
import type { Environment } from '../../environment/environment.js';
import { jonswapSpectrum, type DirectionalSpreading, type WaveSpectrum } from '../../environment/spectra.js';
import { ResponseError, type ResponseChannel } from './channels.js';
import {
  logFrequencies,
  statisticsFromMoments,
  transferMomentOptions,
  transferMoments,
  trapezoidWeights,
  weightedMoments,
  type ResponseStatistics,
  type TransferMoments,
} from './spectralStatistics.js';
import type { TransferFunction } from './transferFunction.js';

/** Which statistic a limit applies to. */
export type LimitedStatistic = 'significant' | 'significantAmplitude' | 'rms' | 'mostProbableMaximum';

/** The sea state of one cell of the table. */
export interface OperabilityCell {
  /** Significant wave height [m]. */
  hs: number;
  /** Peak period [s]. */
  tp: number;
  /** Wave heading relative to the body [rad]. */
  heading: number;
}

/** A limit on one statistic of one channel: utilisation = statistic / limit. */
export interface StatisticLimit {
  /** Label, e.g. `'roll < 2° sig. amplitude'`. */
  name: string;
  /** Name of the channel (one of `channels`). */
  channel: string;
  /** Which statistic of the channel (see `ResponseStatistics`) is compared with `limit`. */
  statistic: LimitedStatistic;
  /** Limit in the channel's unit (rad for roll, m, m/s², N …), > 0. */
  limit: number;
}

/**
 * A criterion as a callback on the statistics of all channels (by channel name) of one cell; it returns
 * the utilisation: go if ≤ 1. E.g. a hawser: `(s) => (pretension + s.tension.mostProbableMaximum) / (mbl / 1.67)`.
 */
export interface CallbackCriterion {
  /** Label of the criterion, shown in `OperabilityTable.criteria`. */
  name: string;
  /** Utilisation [-] of the cell from the statistics of every channel by name: go if ≤ 1. */
  utilisation: (statistics: Readonly<Record<string, ResponseStatistics>>, cell: OperabilityCell) => number;
}

/** A limiting criterion. */
export type OperabilityCriterion = StatisticLimit | CallbackCriterion;

/** Input of `operabilityTable`. */
export interface OperabilityOptions {
  /** Transfer function of the body set (see `TransferFunction`); needed by weighted channels. */
  transfer?: TransferFunction;
  /** Total DOFs of the transfer function (default 6). */
  dofCount?: number;
  /** Response channels the criteria refer to (names must be unique). */
  channels: readonly ResponseChannel[];
  /** The limiting criteria; a cell is go when every utilisation is ≤ 1. */
  criteria: readonly OperabilityCriterion[];
  /** Significant wave heights [m]. */
  hs: ArrayLike<number>;
  /** Peak periods [s]. */
  tp: ArrayLike<number>;
  /** Wave headings relative to the body [rad] (0 following, π head seas). */
  headings: ArrayLike<number>;
  /** Spectrum of a cell; default JONSWAP with `gamma`. */
  spectrum?: (hs: number, tp: number) => WaveSpectrum;
  /** JONSWAP γ of the default spectrum (default 3.3; 1 = Pierson–Moskowitz). */
  gamma?: number;
  /** Directional spreading about each heading; omitted = long-crested. */
  spreading?: DirectionalSpreading;
  /** Directions of the spreading quadrature (default 15). */
  directions?: number;
  /** Forward speed [m/s] along the body x axis (default 0): statistics in the encounter frequency. */
  speed?: number;
  /** g and depth of the dispersion relation used for the encounter frequency (default deep water). */
  environment?: Environment;
  /** Frequencies of the shared log-spaced grid (default 400). */
  frequencyCount?: number;
  /** Duration [s] of the operation for most probable maxima (default 10 800 = 3 h). */
  durationS?: number;
  /** Called with the completed fraction 0 … 1 (e.g. to post progress from a Web Worker). */
  onProgress?: (fraction: number) => void;
}

/** A go / no-go table; cell (iHs, iTp, iHeading) is at index (iHs·nTp + iTp)·nHeading + iHeading. */
export interface OperabilityTable {
  /** Significant wave heights of the table [m]. */
  hs: Float64Array;
  /** Peak periods of the table [s]. */
  tp: Float64Array;
  /** Wave headings of the table, relative to the body [rad]. */
  headings: Float64Array;
  /** Criterion names, in the order of `governing`. */
  criteria: string[];
  /** 1 go, 0 no-go. */
  go: Uint8Array;
  /** Largest utilisation over the criteria (go ⇔ ≤ 1). */
  utilisation: Float64Array;
  /** Index of the criterion with the largest utilisation. */
  governing: Int16Array;
}

/** Index of cell (iHs, iTp, iHeading) in the arrays of an `OperabilityTable`. */
export function operabilityIndex(table: OperabilityTable, iHs: number, iTp: number, iHeading: number): number {
  return (iHs * table.tp.length + iTp) * table.headings.length + iHeading;
}

function positiveList(where: string, name: string, values: ArrayLike<number>): Float64Array {
  if (!values || values.length < 1) throw new ResponseError(`${where}: ${name} must list at least one value.`);
  const out = Float64Array.from(values);
  out.forEach((v, i) => {
    if (!(v > 0) || !Number.isFinite(v)) throw new ResponseError(`${where}: ${name}[${i}] = ${v} must be positive and finite.`);
  });
  return out;
}

function checkCriteria(where: string, criteria: readonly OperabilityCriterion[], channels: readonly ResponseChannel[]): void {
  const names = new Set<string>();
  channels.forEach((c) => {
    if (names.has(c.name)) throw new ResponseError(`${where}: channel name '${c.name}' is used twice; criteria refer to channels by name, so make them unique.`);
    names.add(c.name);
  });
  if (criteria.length < 1) throw new ResponseError(`${where}: give at least one criterion.`);
  criteria.forEach((criterion, i) => {
    if ('utilisation' in criterion) {
      if (typeof criterion.utilisation !== 'function') throw new ResponseError(`${where}: criteria[${i}] ('${criterion.name}') utilisation must be a function.`);
      return;
    }
    if (!names.has(criterion.channel)) {
      throw new ResponseError(`${where}: criteria[${i}] ('${criterion.name}') refers to channel '${criterion.channel}', which is not among the channels (${[...names].join(', ')}).`);
    }
    if (!['significant', 'significantAmplitude', 'rms', 'mostProbableMaximum'].includes(criterion.statistic)) {
      throw new ResponseError(`${where}: criteria[${i}] ('${criterion.name}') statistic must be significant, significantAmplitude, rms or mostProbableMaximum, got '${String(criterion.statistic)}'.`);
    }
    if (!(criterion.limit > 0) || !Number.isFinite(criterion.limit)) {
      throw new ResponseError(`${where}: criteria[${i}] ('${criterion.name}') limit must be positive and finite, got ${criterion.limit}.`);
    }
  });
}

/**
 * Computes the go / no-go table over hs × tp × headings. Each cell's statistics equal those of
 * `responseStatistics` for that sea state on the same frequency grid.
 * @throws ResponseError for empty or non-positive axes, unknown channel names, bad limits.
 */
export function operabilityTable(options: OperabilityOptions): OperabilityTable {
  const where = 'operabilityTable';
  const hs = positiveList(where, 'hs', options.hs);
  const tp = positiveList(where, 'tp', options.tp);
  if (!options.headings || options.headings.length < 1) throw new ResponseError(`${where}: headings must list at least one wave heading in rad.`);
  const headings = Float64Array.from(options.headings);
  const { channels, criteria } = options;
  checkCriteria(where, criteria, channels);
  const durationS = options.durationS ?? 10800;
  const gamma = options.gamma ?? 3.3;
  const spectrumOf = options.spectrum ?? ((h: number, t: number) => jonswapSpectrum({ hs: h, tp: t, gamma }));
  const progress = options.onProgress;
  const totalSteps = headings.length + tp.length;
  let step = 0;

  const omega = sharedFrequencyGrid(hs[0]!, tp, spectrumOf, options.frequencyCount ?? 400);
  const nk = omega.length;
  const q = trapezoidWeights(omega);
  const integrals = headingIntegrals(options, omega, headings, () => progress?.(++step / totalSteps));

  const nc = channels.length;
  const nh = headings.length;
  const ncells = hs.length * tp.length * nh;
  const go = new Uint8Array(ncells);
  const utilisation = new Float64Array(ncells);
  const governing = new Int16Array(ncells);
  const stats: Record<string, ResponseStatistics> = {};
  const density = new Float64Array(nk);
  const cell: OperabilityCell = { hs: 0, tp: 0, heading: 0 };
  const worst = { utilisation: 0, criterion: 0 };
  for (let j = 0; j < tp.length; j++) {
    for (let i = 0; i < hs.length; i++) {
      const spectrum = spectrumOf(hs[i]!, tp[j]!);
      for (let k = 0; k < nk; k++) density[k] = q[k]! * spectrum.density(omega[k]!);
      for (let h = 0; h < nh; h++) {
        for (let c = 0; c < nc; c++) {
          stats[channels[c]!.name] = statisticsFromMoments(weightedMoments(density, integrals, (h * nc + c) * nk), durationS, channels[c]!.name);
        }
        cell.hs = hs[i]!;
        cell.tp = tp[j]!;
        cell.heading = headings[h]!;
        governingCriterion(where, criteria, stats, cell, worst);
        const index = (i * tp.length + j) * nh + h;
        utilisation[index] = worst.utilisation;
        governing[index] = worst.criterion;
        go[index] = worst.utilisation <= 1 ? 1 : 0;
      }
    }
    progress?.(++step / totalSteps);
  }
  return { hs, tp, headings, criteria: criteria.map((c) => c.name), go, utilisation, governing };
}

/** One log-spaced grid of `count` frequencies [rad/s] covering the band of every Tp's spectrum (at the first Hs). */
function sharedFrequencyGrid(hs0: number, tp: Float64Array, spectrumOf: (hs: number, tp: number) => WaveSpectrum, count: number): Float64Array {
  let lo = Infinity;
  let hi = 0;
  for (let j = 0; j < tp.length; j++) {
    const s = spectrumOf(hs0, tp[j]!);
    lo = Math.min(lo, s.omegaMin);
    hi = Math.max(hi, s.omegaMax);
  }
  return logFrequencies(lo, hi, count);
}

/**
 * Directional integrals Gₙ[(h·nc + c)·nk + k] of |ω_e|ⁿ|H_c|² of every channel c at every heading h (n = 0, 1, 2, 4;
 * `transferMoments`), laid end to end; `onHeading` is called after each heading.
 */
function headingIntegrals(options: OperabilityOptions, omega: Float64Array, headings: Float64Array, onHeading: () => void): TransferMoments {
  const nc = options.channels.length;
  const nk = omega.length;
  const size = headings.length * nc * nk;
  const all = { g0: new Float64Array(size), g1: new Float64Array(size), g2: new Float64Array(size), g4: new Float64Array(size) };
  const transferOptions = transferMomentOptions(options, options.spreading);
  for (let h = 0; h < headings.length; h++) {
    const weights = transferMoments(options.transfer, options.channels, omega, headings[h]!, transferOptions);
    for (let c = 0; c < nc; c++) {
      const at = (h * nc + c) * nk;
      all.g0.set(weights[c]!.g0, at);
      all.g1.set(weights[c]!.g1, at);
      all.g2.set(weights[c]!.g2, at);
      all.g4.set(weights[c]!.g4, at);
    }
    onHeading();
  }
  return all;
}

/** The largest utilisation of the criteria in one cell and the index of the criterion that gives it, into `out`. */
function governingCriterion(
  where: string,
  criteria: readonly OperabilityCriterion[],
  stats: Readonly<Record<string, ResponseStatistics>>,
  cell: Readonly<OperabilityCell>,
  out: { utilisation: number; criterion: number },
): { utilisation: number; criterion: number } {
  out.utilisation = -Infinity;
  out.criterion = 0;
  for (let r = 0; r < criteria.length; r++) {
    const criterion = criteria[r]!;
    const u = 'utilisation' in criterion ? criterion.utilisation(stats, cell) : stats[criterion.channel]![criterion.statistic] / criterion.limit;
    if (Number.isNaN(u)) {
      throw new ResponseError(`${where}: criterion '${criterion.name}' gave NaN at Hs = ${cell.hs} m, Tp = ${cell.tp} s, heading = ${cell.heading} rad; it must return a utilisation (go if ≤ 1).`);
    }
    if (u > out.utilisation) {
      out.utilisation = u;
      out.criterion = r;
    }
  }
  return out;
}

/**
 * Fraction of time the operation is possible at each heading for a scatter diagram of sea-state
 * probabilities p[iHs·nTp + iTp] (need not be normalised): Σ p·go / Σ p.
 */
export function operabilityFraction(table: OperabilityTable, probability: ArrayLike<number>): Float64Array {
  const nHs = table.hs.length;
  const nTp = table.tp.length;
  const nh = table.headings.length;
  if (probability.length !== nHs * nTp) {
    throw new ResponseError(`operabilityFraction: probability has ${probability.length} entries, the table has ${nHs} Hs × ${nTp} Tp = ${nHs * nTp} sea states (index iHs·nTp + iTp).`);
  }
  const out = new Float64Array(nh);
  let total = 0;
  for (let s = 0; s < nHs * nTp; s++) {
    const p = probability[s]!;
    if (!(p >= 0) || !Number.isFinite(p)) throw new ResponseError(`operabilityFraction: probability[${s}] = ${p} must be ≥ 0.`);
    total += p;
    for (let h = 0; h < nh; h++) out[h] += p * table.go[s * nh + h]!;
  }
  if (!(total > 0)) throw new ResponseError('operabilityFraction: the probabilities sum to zero.');
  for (let h = 0; h < nh; h++) out[h] = out[h]! / total;
  return out;
}
