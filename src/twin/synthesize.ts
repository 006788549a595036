/**
 * Synthetic measurement records: the six rigid-body motions (and the encountered wave elevation) of a vessel in a
 * known directional JONSWAP sea, through its RAOs, at a forward speed, with seeded Gaussian sensor noise — the
 * "synthetic truth" the sea-state estimator is tested on and the bundled recording of the twin page.
 * The sea is the library's seeded `irregularSea` and the motions are `IrregularResponse` time histories (each
 * component felt at its encounter frequency ω − kU cos β), so a record is exactly what the irregular-sea pages draw.
 */
import type { ChannelRecord } from '../channel.js';
import { irregularSea, type IrregularSea } from '../environment/irregular.js';
import { cos2sSpreading, jonswapSpectrum, type DirectionalSpreading } from '../environment/spectra.js';
import { SeededRandom } from '../environment/random.js';
import { defaultEnvironment, type Environment } from '../environment/environment.js';
import { IrregularResponse } from '../motion/rao/irregularResponse.js';
import { transferFromRaoTable } from '../motion/rao/transferFunction.js';
import type { RaoTable } from '../hydro/raoTable.js';
import { DOF_NAMES, type DofName } from '../hydro/dofs.js';
import { TwinError } from './errors.js';

/** The sea, the ship's speed, the sampling and the sensors of {@link synthesizeMeasurements}. */
export interface MeasurementSynthesisOptions {
  /** Significant wave height Hs [m], > 0. */
  hs: number;
  /** Peak period Tp [s], > 0. */
  tp: number;
  /** JONSWAP peak enhancement γ [-] (default 3.3). */
  gamma?: number;
  /** Mean wave propagation direction β₀ [rad] relative to the ship's x axis (CONVENTIONS.md: 0 following, π head seas). */
  heading: number;
  /** Directional spreading: a cos^{2s} exponent s (full-angle form, `cos2sSpreading(s)`), a spreading function, or omitted for a long-crested sea. */
  spreading?: number | DirectionalSpreading;
  /** Forward speed U [m/s] along the ship's x axis (default 0). */
  speed?: number;
  /** Record length [s] (default 1200, a 20-minute window). */
  duration?: number;
  /** Sample interval Δt [s] (default 0.5). */
  sampleInterval?: number;
  /** Start time of the first sample [s] (default 0). */
  startTime?: number;
  /** Sensor noise: white Gaussian noise of this fraction of each channel's standard deviation (default 0.05). */
  noise?: number;
  /** Seed of the sea (phases, frequencies, directions); the noise uses seed + 7919 (default 1). */
  seed?: number;
  /**
   * Number of wave components (default 1500), in bins of equal width over the spectrum's band (`binning: 'uniform'`,
   * jittered): the tails, which a large hull mostly responds to, are then as finely resolved as the peak.
   */
  components?: number;
  /** Body whose DOFs are recorded (default 0). */
  body?: number;
  /** g and depth of the dispersion relation (default deep water). */
  environment?: Environment;
}

/** A synthesised record (the one record type, times evenly spaced), plus the truth it was made from. */
export interface SynthesizedMeasurements extends ChannelRecord<DofName | 'waveElevation', number[]> {
  /** Surge, sway, heave [m]; roll, pitch, yaw [rad] of the body (body axes, about its origin); encountered wave elevation at the body origin [m]. */
  channels: Record<DofName | 'waveElevation', number[]>;
  /** What the record was made from. */
  truth: {
    /** Hs [m]. */ hs: number;
    /** Tp [s]. */ tp: number;
    /** γ [-]. */ gamma: number;
    /** β₀ [rad]. */ heading: number;
    /** cos^{2s} exponent, or null for a long-crested sea. */ spreading: number | null;
    /** U [m/s]. */ speed: number;
    /** Seed of the sea. */ seed: number;
    /** Standard deviation of the noise added to each channel [m or rad]. */ noiseStd: Record<DofName | 'waveElevation', number>;
    /** The synthesised sea (components, for the model's own response). */ sea: IrregularSea;
  };
}

/**
 * Synthesises a measurement record of a vessel in a known sea: `irregularSea(jonswapSpectrum({ hs, tp, gamma }))`
 * with the spreading and seed, its `IrregularResponse` through `transfer` at `speed`, sampled every
 * `sampleInterval` for `duration`, each channel plus white Gaussian noise of `noise` × its standard deviation.
 * Wave components shorter than the table's shortest period get no response (the table is not extrapolated there).
 * @throws TwinError `twin.invalid-input` for a non-positive duration or sample interval, a body the table lacks, a negative noise fraction
 */
export function synthesizeMeasurements(transfer: RaoTable, options: MeasurementSynthesisOptions): SynthesizedMeasurements {
  const duration = options.duration ?? 1200;
  const dt = options.sampleInterval ?? 0.5;
  const speed = options.speed ?? 0;
  const noise = options.noise ?? 0.05;
  const seed = options.seed ?? 1;
  const body = options.body ?? 0;
  const gamma = options.gamma ?? 3.3;
  const t0 = options.startTime ?? 0;
  const environment = options.environment ?? defaultEnvironment;
  if (!(duration > 0) || !Number.isFinite(duration)) throw new TwinError('invalid-input', `synthesizeMeasurements: duration must be a positive time in s, got ${duration}.`, 'duration');
  if (!(dt > 0) || !Number.isFinite(dt)) throw new TwinError('invalid-input', `synthesizeMeasurements: sampleInterval must be a positive time in s, got ${dt}.`, 'sampleInterval');
  if (!(noise >= 0)) throw new TwinError('invalid-input', `synthesizeMeasurements: noise must be a fraction ≥ 0 of each channel's standard deviation, got ${noise}.`, 'noise');
  if (!Number.isInteger(body) || body < 0 || body >= transfer.bodyCount) throw new TwinError('invalid-input', `synthesizeMeasurements: body ${body} is not in the ${transfer.bodyCount}-body transfer table.`, 'body');
  if (!Number.isFinite(speed)) throw new TwinError('invalid-input', `synthesizeMeasurements: speed must be finite in m/s, got ${speed}.`, 'speed');
  const spreading = typeof options.spreading === 'number' ? cos2sSpreading(options.spreading) : options.spreading;
  const spectrum = jonswapSpectrum({ hs: options.hs, tp: options.tp, gamma }, { environment });
  const sea = irregularSea(spectrum, { count: options.components ?? 1500, binning: 'uniform', seed, heading: options.heading, spreading, environment });
  // No response to waves shorter than the table's shortest period (a BEM table ends where the body stops responding;
  // RaoTable's constant extrapolation would give them the response at that period).
  const tabulated = transferFromRaoTable(transfer);
  const omegaTop = (2 * Math.PI) / transfer.periods[0]!;
  const response = new IrregularResponse(sea, (w, b, d) => (w > omegaTop * (1 + 1e-9) ? { re: 0, im: 0 } : tabulated(w, b, d)), {
    dofCount: transfer.dofCount,
    speed,
    channels: [{ name: 'waveElevation', transfer: () => ({ re: 1, im: 0 }) }],
  });
  const n = Math.floor(duration / dt + 1e-9) + 1;
  const time = Array.from({ length: n }, (_, i) => t0 + i * dt);
  const random = new SeededRandom(seed + 7919);
  const series = (output: number): number[] => Array.from(response.record(output, t0, dt, new Float64Array(n)));
  const names = [...DOF_NAMES, 'waveElevation'] as const;
  const outputs = [...DOF_NAMES.map((_, d) => 6 * body + d), transfer.dofCount];
  const channels = {} as Record<DofName | 'waveElevation', number[]>;
  const noiseStd = {} as Record<DofName | 'waveElevation', number>;
  names.forEach((name, c) => {
    const x = series(outputs[c]!);
    let mean = 0;
    for (const v of x) mean += v;
    mean /= n;
    let variance = 0;
    for (const v of x) variance += (v - mean) ** 2;
    const std = noise * Math.sqrt(variance / n);
    noiseStd[name] = std;
    if (std > 0) for (let i = 0; i < n; i++) x[i] = x[i]! + std * random.normal();
    channels[name] = x;
  });
  return {
    time,
    channels,
    truth: { hs: options.hs, tp: options.tp, gamma, heading: options.heading, spreading: spreading ? spreading.s : null, speed, seed, noiseStd, sea },
  };
}
