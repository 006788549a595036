/**
 * Sea-state estimation from measured ship motions — "the ship as a wave buoy" (Iseki & Ohtsu 2000, J. Mar. Sci.
 * Technol. 5; Nielsen 2006, Mar. Struct. 19): the cross-spectra of a window of measured responses (Welch) are
 * compared with the cross-spectra the RAOs give for a directional wave spectrum, in encounter frequency
 * (src/twin/estimate/crossSpectrumModel.ts). Two estimates:
 * - parametric: JONSWAP(Hs, Tp, γ) × cos^{2s}(β − β₀) fitted by Levenberg–Marquardt least squares on the normalised
 *   cross-spectra (Hs² solved in closed form at every step: variable projection), from a grid of starting headings and
 *   periods, with standard errors from the Jacobian and the sampling covariance of the Welch estimate;
 * - non-parametric (Bayesian): cell energies of S(ω, β) on a frequency × direction grid from the same linear
 *   equations with a smoothness prior in direction and frequency, its weight chosen by minimising Akaike's Bayesian
 *   information criterion (ABIC), non-negativity enforced, and the posterior covariance for the uncertainty.
 * Both use the imaginary parts of the heave–roll–pitch cross-spectra, which is what tells waves from port and from
 * starboard, from ahead and from astern (heave alone cannot: its estimate is flagged `headingAmbiguous`).
 */
import type { ChannelRecord } from '../channel.js';
import type { Environment } from '../environment/environment.js';
import { jonswapNormalisation } from '../environment/spectra.js';
import type { RaoTable } from '../hydro/raoTable.js';
import type { DofName } from '../hydro/dofs.js';
import { CrossSpectrumModel } from './estimate/crossSpectrumModel.js';
import { wrapAngle } from '../math/angle.js';
import type { CrossSpectra } from '../math/welch.js';
import { TwinError } from './errors.js';
import { welchCrossSpectra } from './spectral.js';
import { directionalEstimate } from './estimate/directional.js';
import { checkRecord, checkSettings, type CheckedRecord, type EstimateSettings } from './estimate/input.js';
import { commonScale, reportDropped, screenChannels, type DroppedChannel } from './estimate/channelScreen.js';
import { ignoreWarnings, type WarningHandler } from '../warnings.js';
import { NormalisedSpectra } from './estimate/normalisedSpectra.js';
import { ShapeFit } from './estimate/shapeFit.js';
import { searchShape } from './estimate/shapeSearch.js';
import { standardErrors } from './estimate/standardErrors.js';

export type { DroppedChannel } from './estimate/channelScreen.js';

/**
 * A window of measured motions, the one record type: sample times [s] (strictly ascending, evenly spaced) and any
 * of the six DOFs of one body (surge, sway, heave [m]; roll, pitch, yaw [rad]; body axes).
 */
export type MotionRecord = ChannelRecord<DofName>;

/** Options of {@link estimateSeaState}. */
export interface SeaStateEstimateOptions {
  /** Forward speed U [m/s] along the body x axis (default 0, at most ±50 m/s); the RAOs must be those at this speed. */
  speed?: number;
  /** Body of the transfer table whose DOFs were measured (default 0). */
  body?: number;
  /** g and depth of the dispersion relation for ω_e = ω − kU cos β (default deep water). */
  environment?: Environment;
  /** Shortest record accepted [s] (default 300). */
  minimumDuration?: number;
  /** Welch segment length in samples (default: the largest power of two ≤ N/4). */
  segmentLength?: number;
  /** Wave-frequency band of the estimate [rad/s] (default [0.2, 2.5]). */
  omegaRange?: readonly [number, number];
  /** Highest encounter frequency used in the fit [rad/s] (default 3.5, or the Nyquist frequency if lower). */
  encounterMax?: number;
  /** Bounds of the fitted peak period [s] (default [3, 25]). */
  tpRange?: readonly [number, number];
  /** Bounds of the fitted JONSWAP γ (default [1, 7]). */
  gammaRange?: readonly [number, number];
  /** Bounds of the fitted cos^{2s} exponent s (full-angle form; default [0.5, 40]). */
  spreadingRange?: readonly [number, number];
  /**
   * Log-normal prior on γ: ln γ ~ N(ln mean, sigmaLn²) (default mean 3.3, the JONSWAP mean, sigmaLn 0.3); `null` for
   * none (plain least squares). Without it γ and Hs trade off when the hull responds to only part of the spectrum.
   */
  gammaPrior?: { mean: number; sigmaLn: number } | null;
  /** Also compute the non-parametric Bayesian directional estimate (default true). */
  directional?: boolean;
  /** Receives `twin.channel-dropped` for each channel left out of the estimate (see {@link SeaStateDiagnostics.dropped}); default none. */
  onWarning?: WarningHandler;
}

/** Standard errors of the parametric estimate (one standard deviation over records of a Gaussian sea, src/twin/estimate/standardErrors.ts). */
export interface SeaStateUncertainty {
  /** σ(Hs) [m]. */ hs: number;
  /** σ(Tp) [s]. */ tp: number;
  /** σ(γ) [-]. */ gamma: number;
  /** σ(β₀) [rad]. */ heading: number;
  /** σ(s) [-]. */ spreading: number;
}

/** The non-parametric (Bayesian) directional estimate. */
export interface DirectionalEstimate {
  /** Frequency cell centres ω [rad/s]. */
  omega: Float64Array;
  /** Direction cell centres β [rad], 0 … 2π. */
  headings: Float64Array;
  /** S(ω, β) [m²·s/rad²] at index k·headings.length + m. */
  density: Float64Array;
  /** Frequency spectrum S(ω) = ∫ S(ω, β) dβ [m²·s/rad] at `omega`. */
  frequencyDensity: Float64Array;
  /** Hs = 4√m0 [m]. */
  hs: number;
  /** Peak period of S(ω) [s] (parabolic refinement of the peak cell). */
  tp: number;
  /** Mean propagation direction atan2(∫∫ S sin β, ∫∫ S cos β) [rad] in [0, 2π). */
  heading: number;
  /** Posterior standard deviations of hs [m] and heading [rad]. */
  uncertainty: { hs: number; heading: number };
  /** Weight u² of the smoothness prior chosen by minimum ABIC, and that ABIC. */
  hyperparameter: number;
  /** Minimum ABIC. */
  abic: number;
}

/** What {@link estimateSeaState} returns. */
export interface SeaStateEstimate {
  /** Significant wave height Hs [m] (parametric fit). */
  hs: number;
  /** Peak period Tp [s]. */
  tp: number;
  /** Mean propagation direction β₀ [rad] in [0, 2π), relative to the body x axis (CONVENTIONS.md: 0 following, π head seas). */
  heading: number;
  /** JONSWAP peak enhancement γ [-]. */
  gamma: number;
  /** cos^{2s} spreading exponent s (full-angle form, `cos2sSpreading(s)`). */
  spreading: number;
  /** Standard errors. */
  uncertainty: SeaStateUncertainty;
  /** The fitted frequency spectrum: JONSWAP(Hs, Tp, γ) at `omega` [rad/s], density [m²·s/rad]. */
  spectrum: { omega: Float64Array; density: Float64Array };
  /** The non-parametric estimate (null with `directional: false`). */
  directional: DirectionalEstimate | null;
  /** Diagnostics of the analysis and the fit. */
  diagnostics: SeaStateDiagnostics;
}

/** Diagnostics of {@link estimateSeaState}. */
export interface SeaStateDiagnostics {
  /** Channels used, in order. */
  channels: DofName[];
  /** Channels of the record left out of the estimate (a dead, stuck or spiking sensor, no variance in the band), and why. */
  dropped: DroppedChannel[];
  /** Measured cross-spectra (Welch) of the channels. */
  measured: CrossSpectra;
  /**
   * Model cross-spectra at the fit [unit_i·unit_j·s/rad] at index (b − bins[0])·Q + q for the Welch bins b of `bins`
   * and the Q real components q of `components` (the measured ones are `measured.re/im` at (b·C + i)·C + j).
   */
  modelled: Float64Array;
  /** The real components fitted at each bin: channels i, j (indices into `channels`) and the part of Φᵢⱼ. */
  components: { i: number; j: number; part: 'auto' | 're' | 'im' }[];
  /** Welch bins used in the fit [first, last]. */
  bins: [number, number];
  /** Levenberg–Marquardt iterations of the best start. */
  iterations: number;
  /** Normalised residual RMS / normalised data RMS of the fit (0 = perfect). */
  relativeResidual: number;
  /** True when a mirrored heading (−β₀, π − β₀, π + β₀, those more than 20° from β₀) fits almost as well (cost within 5 %): heave-only data. */
  headingAmbiguous: boolean;
  /** The best fit started from each mirrored heading, with its cost relative to the estimate (≥ 1). */
  alternatives: { heading: number; costRatio: number }[];
}

const TWO_PI = 2 * Math.PI;
/** Overlap of the Welch segments (fraction of a segment). */
const OVERLAP = 0.5;
/** Fewest Welch bins the fit needs between the first bin and the highest encounter frequency. */
const MIN_BINS = 8;

/** The cross-spectrum model of the record's Welch analysis and the bins of the fit: 1 … min(encounterMax, Nyquist). */
function crossSpectrumModelOf(transfer: RaoTable, dofs: readonly number[], measured: CrossSpectra, dt: number, settings: EstimateSettings, options: SeaStateEstimateOptions): { model: CrossSpectrumModel; firstBin: number; lastBin: number } {
  const eMax = Math.min(options.encounterMax ?? 3.5, Math.PI / dt);
  const lastBin = Math.min(measured.omega.length - 1, Math.floor(eMax / measured.resolution));
  const { speed, environment, omegaMin, omegaMax } = settings;
  const model = new CrossSpectrumModel({
    transfer,
    dofs,
    speed,
    environment,
    omegaMin,
    omegaMax,
    frequencyCells: Math.ceil((omegaMax - omegaMin) / 0.015),
    directionCells: 72,
    resolution: measured.resolution,
    binCount: lastBin + 1,
    segmentLength: measured.segmentLength,
    sampleInterval: dt,
    window: 'hann',
  });
  return { model, firstBin: 1, lastBin };
}

/** JONSWAP(Hs² = `hs2` [m²], Tp [s], γ) density [m²·s/rad] at `omega` [rad/s] (Hasselmann et al. 1973). */
function fittedSpectrum(omega: Float64Array, hs2: number, tp: number, gamma: number): Float64Array {
  const wp = TWO_PI / tp;
  const norm = jonswapNormalisation(gamma);
  return Float64Array.from(omega, (w) => norm * (5 / 16) * hs2 * wp ** 4 * w ** -5 * Math.exp(-1.25 * (wp / w) ** 4) * Math.pow(gamma, Math.exp(-0.5 * ((w - wp) / ((w <= wp ? 0.07 : 0.09) * wp)) ** 2)));
}

/** The Welch analysis of the (scaled) channels, its cross-spectrum model and the weighted rows of the fit. */
interface Analysis {
  measured: CrossSpectra;
  model: CrossSpectrumModel;
  spectra: NormalisedSpectra;
  firstBin: number;
  lastBin: number;
}

/**
 * The analysis of `series` (DOF indices `dofs` in the table); throws `twin.window-too-short` when the Welch
 * resolution leaves fewer than {@link MIN_BINS} bins below the highest encounter frequency of the fit.
 */
function analyse(series: readonly ArrayLike<number>[], dofs: readonly number[], dt: number, transfer: RaoTable, settings: EstimateSettings, options: SeaStateEstimateOptions): Analysis {
  const measured = welchCrossSpectra(series, dt, { segmentLength: options.segmentLength, window: 'hann', overlap: OVERLAP, detrend: 'linear' });
  const { model, firstBin, lastBin } = crossSpectrumModelOf(transfer, dofs, measured, dt, settings, options);
  if (lastBin - firstBin + 1 < MIN_BINS) throw new TwinError('window-too-short', `estimateSeaState: the Welch resolution ${measured.resolution.toPrecision(3)} rad/s (segments of ${measured.segmentLength} samples × ${dt} s) leaves ${Math.max(0, lastBin - firstBin + 1)} frequency bins up to ${Math.min(options.encounterMax ?? 3.5, Math.PI / dt).toPrecision(3)} rad/s, fewer than ${MIN_BINS}; give a longer record or longer segments (the sample times are in s).`, 'time');
  return { measured, model, firstBin, lastBin, spectra: new NormalisedSpectra(measured, model.pairs, firstBin, lastBin) };
}

/** √(∫ Φₖₖ dω) over the bins of the fit [unit]: channel k's standard deviation in the band. */
function bandDeviation(analysis: Analysis, k: number): number {
  const { measured, firstBin, lastBin } = analysis;
  const C = measured.channelCount;
  let sum = 0;
  for (let b = firstBin; b <= lastBin; b++) sum += measured.re[(b * C + k) * C + k]! * measured.resolution;
  return Math.sqrt(sum);
}

/** max |x|. */
function largestMagnitude(x: ArrayLike<number>): number {
  let largest = 0;
  for (let i = 0; i < x.length; i++) largest = Math.max(largest, Math.abs(x[i]!));
  return largest;
}

/**
 * The usable channels of the record ({@link screenChannels}, then those with variance in the band of the fit), at the
 * common power-of-two scale, and their analysis; the dropped channels reported through `onWarning`.
 */
function usableAnalysis(checked: CheckedRecord, time: ArrayLike<number>, transfer: RaoTable, settings: EstimateSettings, options: SeaStateEstimateOptions): { names: DofName[]; analysis: Analysis; scale: number; dropped: DroppedChannel[] } {
  const onWarning = options.onWarning ?? ignoreWarnings;
  const { keep, dropped } = screenChannels(checked.names, checked.series, time);
  if (keep.length === 0) reportDropped(dropped, 0, onWarning);
  const scale = commonScale(keep.map((c) => checked.series[c]!));
  const scaled = keep.map((c) => Float64Array.from(checked.series[c]!, (v) => v * scale));
  let analysis = analyse(scaled, keep.map((c) => checked.dofs[c]!), checked.dt, transfer, settings, options);
  const flat = keep.filter((_, k) => !(bandDeviation(analysis, k) > 1e-10 * largestMagnitude(scaled[k]!)));
  for (const c of flat) dropped.push({ channel: checked.names[c]!, reason: 'flat', message: `channel ${checked.names[c]} does not vary in the wave band (its spectrum is zero, to round-off of its values, up to ${analysis.measured.omega[analysis.lastBin]!.toFixed(2)} rad/s encounter frequency)` });
  const used = keep.filter((c) => !flat.includes(c));
  reportDropped(dropped, used.length, onWarning);
  if (flat.length > 0) analysis = analyse(used.map((c) => scaled[keep.indexOf(c)]!), used.map((c) => checked.dofs[c]!), checked.dt, transfer, settings, options);
  return { names: used.map((c) => checked.names[c]!), analysis, scale, dropped };
}

/** Throws `twin.estimate-failed` when the fit did not give a finite, positive Hs and finite shape parameters. */
function checkResult(hs: number, x: readonly number[]): void {
  if (!(hs > 0) || !Number.isFinite(hs) || !x.every(Number.isFinite)) {
    throw new TwinError('estimate-failed', `estimateSeaState: the fit gave no finite sea state (Hs ${hs} m, ln Tp, ln γ, β₀, ln s = ${x.join(', ')}); the record's motions do not match the transfer table's responses — check the channels' units and the table.`, 'channels');
  }
}

/**
 * Estimates the sea state from a window of measured motions, the vessel's RAOs at its speed and the speed
 * (see the module comment and docs/TWIN.md): the parametric JONSWAP × cos^{2s} fit gives `hs`, `tp`, `heading`,
 * `gamma`, `spreading` and their standard errors; with `directional` (default) the Bayesian non-parametric
 * S(ω, β) too. Unusable channels (constant, stuck, a spike, no variance in the band) are left out with a
 * `twin.channel-dropped` warning and listed in `diagnostics.dropped`; the analysis runs at a power-of-two scale of the
 * record, so that results scale exactly with the amplitudes (1e±150 included).
 * @param record sample times [s] and the measured DOFs (m, rad) of body `options.body`
 * @param transfer RAO table (ξ per metre of wave amplitude, e^{+iωt}) at the record's forward speed: from
 *   `raoTableFromJensen`, `solveRaos`, `raoTableFromWamit4` or a plain RAO table file
 * @throws TwinError `twin.window-too-short`, `twin.invalid-sample`, `twin.invalid-time`, `twin.unsorted-time`,
 *   `twin.uneven-time`, `twin.no-channels`, `twin.unknown-channel`, `twin.missing-dof`, `twin.invalid-option`,
 *   `twin.no-usable-channel` (every channel dropped, each named), `twin.estimate-failed` (no finite fit)
 */
export function estimateSeaState(record: MotionRecord, transfer: RaoTable, options: SeaStateEstimateOptions = {}): SeaStateEstimate {
  const checked = checkRecord(record, transfer, options);
  const settings = checkSettings(transfer, options);
  const { names, analysis, scale, dropped } = usableAnalysis(checked, record.time, transfer, settings, options);
  const { measured, model, spectra, firstBin, lastBin } = analysis;
  const fit = new ShapeFit(model, spectra, settings);
  const { best, alternatives } = searchShape(fit);
  fit.respond(best.x);
  const [hs2, cost] = fit.project(fit.residual);
  checkResult(Math.sqrt(hs2), best.x);
  const unscale2 = 1 / (scale * scale);
  const modelled = Float64Array.from(fit.unit, (u, r) => ((hs2 * u) / spectra.rowWeight[r]!) * unscale2);
  const uncertainty = standardErrors(fit, best.x, hs2, Math.max(1, Math.round(measured.segmentLength * (1 - OVERLAP))));
  uncertainty.hs /= scale;
  const tp = Math.exp(best.x[0]);
  const gamma = Math.exp(best.x[1]);
  const omega = Float64Array.from(model.omega);
  const directional = options.directional === false ? null : unscaledDirectional(directionalEstimate(model, spectra, hs2, tp, settings.omegaMin, settings.omegaMax), scale);
  return {
    hs: Math.sqrt(hs2) / scale,
    tp,
    heading: wrapAngle(best.x[2]),
    gamma,
    spreading: Math.exp(best.x[3]),
    uncertainty,
    spectrum: { omega, density: fittedSpectrum(omega, hs2 * unscale2, tp, gamma) },
    directional,
    diagnostics: {
      channels: names,
      dropped,
      measured: { ...measured, re: measured.re.map((v) => v * unscale2), im: measured.im.map((v) => v * unscale2) },
      modelled,
      components: model.pairs.map(([i, j, part]) => ({ i, j, part })),
      bins: [firstBin, lastBin],
      iterations: best.iterations,
      relativeResidual: Math.sqrt(cost / spectra.dataNorm),
      headingAmbiguous: alternatives.some((a) => a.costRatio < 1.05),
      alternatives,
    },
  };
}

/** The directional estimate of the scaled record in the record's units (densities / scale², Hs and σ(Hs) / scale). */
function unscaledDirectional(d: DirectionalEstimate, scale: number): DirectionalEstimate {
  const s2 = scale * scale;
  return {
    ...d,
    density: d.density.map((v) => v / s2),
    frequencyDensity: d.frequencyDensity.map((v) => v / s2),
    hs: d.hs / scale,
    uncertainty: { hs: d.uncertainty.hs / scale, heading: d.uncertainty.heading },
  };
}
