/**
 * The checks of {@link estimateSeaState}'s input: the record (times, channels, samples, duration) against the
 * transfer table, and the options resolved to their defaults. Every refusal is a `TwinError` naming the field.
 */
import { defaultEnvironment, type Environment } from '../../environment/environment.js';
import type { RaoTable } from '../../hydro/raoTable.js';
import { DOF_NAMES, type DofName } from '../../hydro/dofs.js';
import { TwinError } from '../errors.js';
import type { MotionRecord, SeaStateEstimateOptions } from '../estimate.js';
import type { ShapeBounds } from './shapeFit.js';

const WHERE = 'estimateSeaState';

/** The checked record: channel names in DOF order, their series, the mean time step Δt [s] and the DOF indices in the table. */
export interface CheckedRecord {
  names: DofName[];
  series: ArrayLike<number>[];
  dt: number;
  dofs: number[];
}

/** The options of the estimate with their defaults applied and checked (angles rad, frequencies rad/s, periods s). */
export interface EstimateSettings extends ShapeBounds {
  speed: number;
  environment: Environment;
  /** Wave-frequency band [rad/s], its upper end cut at the table's highest frequency. */
  omegaMin: number;
  omegaMax: number;
}

/** Largest |speed| {@link estimateSeaState} accepts [m/s] (the encounter-frequency map of the fit grows with it). */
export const MAX_SPEED = 50;

/** A bounds option [lo, hi] with finite lo < hi (lo > `floor`, or ≥ 1 for γ), or its default. */
function checkedRange(range: readonly [number, number] | undefined, fallback: readonly [number, number], floor: number, field: string, unit: string): readonly [number, number] {
  if (range === undefined) return fallback;
  const [lo, hi] = Array.isArray(range) ? range : [NaN, NaN];
  const low = floor === 1 ? lo! >= 1 : lo! > floor;
  if (!(low && hi! > lo! && Number.isFinite(hi!))) throw new TwinError('invalid-option', `${WHERE}: ${field} must be [min, max] with ${floor === 1 ? '1 ≤' : `${floor} <`} min < max, finite${unit === '-' ? '' : ` (${unit})`}, got ${JSON.stringify(range)}.`, field);
  return [lo!, hi!];
}

/** Checks the sample times: finite, ascending, evenly spaced, long enough; returns the mean step Δt [s]. */
function checkTimes(time: ArrayLike<number>, options: SeaStateEstimateOptions): number {
  const n = time.length;
  for (let i = 0; i < n; i++) if (!Number.isFinite(time[i]!)) throw new TwinError('invalid-time', `${WHERE}: time[${i}] is ${time[i]}; sample times must be finite numbers in s.`, `time[${i}]`);
  for (let i = 1; i < n; i++) if (!(time[i]! > time[i - 1]!)) throw new TwinError('unsorted-time', `${WHERE}: time[${i}] = ${time[i]} s is not after time[${i - 1}] = ${time[i - 1]} s; sort the samples and remove duplicates.`, `time[${i}]`);
  const dt = n > 1 ? (time[n - 1]! - time[0]!) / (n - 1) : NaN;
  for (let i = 1; i < n; i++) {
    const step = time[i]! - time[i - 1]!;
    if (Math.abs(step - dt) > 0.01 * dt) throw new TwinError('uneven-time', `${WHERE}: the time step between samples ${i - 1} and ${i} is ${step} s but the mean step is ${dt.toPrecision(6)} s; the spectral analysis needs evenly spaced samples (resample or split the record at the gap).`, `time[${i}]`);
  }
  const minimum = options.minimumDuration ?? 300;
  if (!(minimum >= 0) || !Number.isFinite(minimum)) throw new TwinError('invalid-option', `${WHERE}: minimumDuration must be a finite number of seconds ≥ 0, got ${minimum}.`, 'minimumDuration');
  const span = n > 1 ? time[n - 1]! - time[0]! : 0;
  if (!(span >= minimum) || n < 64) throw new TwinError('window-too-short', `${WHERE}: the record spans ${span} s (${n} samples); at least ${minimum} s and 64 samples are needed for a spectral estimate (options.minimumDuration).`, 'time');
  return dt;
}

/** Throws `twin.missing-dof` for a channel whose response is zero throughout the table. */
function checkResponses(transfer: RaoTable, names: readonly DofName[], dofs: readonly number[], body: number): void {
  dofs.forEach((dof, c) => {
    let largest = 0;
    for (let p = 0; p < transfer.periods.length; p++) for (let h = 0; h < transfer.headings.length; h++) {
      const v = transfer.value(p, h, dof);
      largest = Math.max(largest, Math.hypot(v.re, v.im));
    }
    if (!(largest > 0)) throw new TwinError('missing-dof', `${WHERE}: the transfer table has no ${names[c]} response (all zero) for body ${body}; drop the ${names[c]} channel or use RAOs that include it.`, `channels.${names[c]}`);
  });
}

/**
 * Checks a record of measured motions against the transfer table.
 * @throws TwinError `twin.invalid-record`, `twin.no-channels`, `twin.unknown-channel`, `twin.invalid-time`,
 *   `twin.unsorted-time`, `twin.uneven-time`, `twin.window-too-short`, `twin.invalid-sample`, `twin.invalid-option`, `twin.missing-dof`
 */
export function checkRecord(record: MotionRecord, transfer: RaoTable, options: SeaStateEstimateOptions): CheckedRecord {
  if (!record || typeof record !== 'object' || !record.time || typeof record.time.length !== 'number') throw new TwinError('invalid-record', `${WHERE}: record.time must be an array of sample times in s.`, 'time');
  const time = record.time;
  const n = time.length;
  if (!record.channels || typeof record.channels !== 'object') throw new TwinError('no-channels', `${WHERE}: record.channels must hold at least one of ${DOF_NAMES.join(', ')}.`, 'channels');
  const unknown = Object.keys(record.channels).filter((k) => !(DOF_NAMES as readonly string[]).includes(k) && (record.channels as Record<string, unknown>)[k] !== undefined);
  if (unknown.length > 0) throw new TwinError('unknown-channel', `${WHERE}: unknown channel '${unknown[0]}'; the channels are ${DOF_NAMES.join(', ')} (m, rad).`, `channels.${unknown[0]}`);
  const names = DOF_NAMES.filter((d) => record.channels[d] !== undefined);
  if (names.length === 0) throw new TwinError('no-channels', `${WHERE}: the record has no channels; give at least one of ${DOF_NAMES.join(', ')} (m, rad).`, 'channels');
  const dt = checkTimes(time, options);
  const series = names.map((name) => {
    const x = record.channels[name]!;
    if (x.length !== n) throw new TwinError('invalid-record', `${WHERE}: channel ${name} has ${x.length} samples but time has ${n}.`, `channels.${name}`);
    for (let i = 0; i < n; i++) if (!Number.isFinite(x[i]!)) throw new TwinError('invalid-sample', `${WHERE}: channel ${name} sample ${i} (t = ${time[i]} s) is ${x[i]}; repair or cut out non-finite samples before estimating.`, `channels.${name}[${i}]`);
    return x;
  });
  const body = options.body ?? 0;
  if (!Number.isInteger(body) || body < 0 || body >= transfer.bodyCount) throw new TwinError('invalid-option', `${WHERE}: body ${body} is not in the transfer table, which has ${transfer.bodyCount} bod${transfer.bodyCount === 1 ? 'y' : 'ies'}.`, 'body');
  const dofs = names.map((name) => transfer.dofIndex(name, body));
  checkResponses(transfer, names, dofs, body);
  return { names, series, dt, dofs };
}

/**
 * The options with their defaults; waves shorter than the table's shortest period are taken to cause no response
 * (the band is cut there, not extrapolated).
 * @throws TwinError `twin.invalid-option` for a speed that is not finite or beyond ±{@link MAX_SPEED} m/s, a band outside
 *   (0, the table's highest frequency), a bad encounterMax, γ prior or bounds range
 */
export function checkSettings(transfer: RaoTable, options: SeaStateEstimateOptions): EstimateSettings {
  const speed = options.speed ?? 0;
  if (!Number.isFinite(speed)) throw new TwinError('invalid-option', `${WHERE}: speed must be finite in m/s, got ${speed}.`, 'speed');
  if (Math.abs(speed) > MAX_SPEED) throw new TwinError('invalid-option', `${WHERE}: speed ${speed} m/s is beyond ±${MAX_SPEED} m/s (97 knots, faster than any ship whose motions RAOs describe); give the speed in m/s.`, 'speed');
  const encounterMax = options.encounterMax ?? 3.5;
  if (!(encounterMax > 0) || !Number.isFinite(encounterMax)) throw new TwinError('invalid-option', `${WHERE}: encounterMax must be a positive frequency in rad/s, got ${encounterMax}.`, 'encounterMax');
  const prior = options.gammaPrior;
  if (prior && !(prior.mean >= 1 && Number.isFinite(prior.mean) && prior.sigmaLn > 0 && Number.isFinite(prior.sigmaLn))) throw new TwinError('invalid-option', `${WHERE}: gammaPrior must be { mean ≥ 1, sigmaLn > 0 } (finite) or null, got { mean: ${prior.mean}, sigmaLn: ${prior.sigmaLn} }.`, 'gammaPrior');
  const [omegaMin, omegaWanted] = options.omegaRange ?? [0.2, 2.5];
  const omegaTop = (2 * Math.PI) / transfer.periods[0]!;
  const omegaMax = Math.min(omegaWanted, omegaTop);
  if (!(omegaMin > 0 && omegaWanted > omegaMin && omegaMax > omegaMin)) throw new TwinError('invalid-option', `${WHERE}: omegaRange must be [min, max] with 0 < min < max in rad/s and min below the table's highest frequency ${omegaTop.toFixed(3)} rad/s, got [${omegaMin}, ${omegaWanted}].`, 'omegaRange');
  return {
    speed,
    environment: options.environment ?? defaultEnvironment,
    omegaMin,
    omegaMax,
    tpRange: checkedRange(options.tpRange, [3, 25], 0, 'tpRange', 's'),
    gammaRange: checkedRange(options.gammaRange, [1, 7], 1, 'gammaRange', '-'),
    spreadingRange: checkedRange(options.spreadingRange, [0.5, 40], 0, 'spreadingRange', '-'),
    gammaPrior: options.gammaPrior === undefined ? { mean: 3.3, sigmaLn: 0.3 } : options.gammaPrior,
  };
}
