/**
 * Building blocks that connect a {@link FossenModel} to the rest of the library: coefficients taken from
 * imported BEM data at one period (seed paper Sect. 5.4, "more accurate added mass, damping and restoring
 * matrices"), regular-wave excitation from the `.3` exciting forces, and mooring loads from a
 * `MooringSystem`, evaluated inside the right-hand side.
 *
 * Mooring loads are exact force vectors in earth axes (moments about the body origin); {@link earthFrameForces}
 * rotates their sum into the body frame, τ = [Rᵀ F; Rᵀ M] with R from Fossen 2011, eq. 2.18. First-order wave
 * loads are linear-theory loads in the seakeeping frame, which coincides with the body frame to first order
 * (Fossen 2011, Sect. 5.2); they are added unrotated, like the linear restoring C η they balance.
 */
import type { Complex } from '../../math/complex.js';
import { VesselHydroError } from '../../errors.js';
import type { ReadonlyMatrix } from '../../math/matrix.js';
import type { HydroDatabase } from '../../hydro/database.js';
import type { WarningHandler } from '../../warnings.js';
import { ignoreWarnings } from '../../warnings.js';
import type { CoriolisTerms } from './model.js';
import type { LoadFunction } from '../model.js';
import { rotationMatrixZyx } from '../../math/rotation.js';
import { waveRamp } from '../../environment/ramp.js';

/**
 * One body-frame {@link LoadFunction} (for `FossenModel`'s `forces`) from several earth-frame ones — forces [N] and
 * moments about the body origin [N·m] in earth axes, such as `MooringSystem.addLoads`: their sum, rotated into the
 * body frame with Rᵀ(Θ) for forces and moments alike (Fossen 2011, eq. 2.18). Allocates nothing per call.
 */
export function earthFrameForces(...loads: LoadFunction[]): LoadFunction {
  const earth = new Float64Array(6);
  const rot = new Float64Array(9);
  return (t, pose, velocity, out) => {
    earth.fill(0);
    for (const load of loads) load(t, pose, velocity, earth);
    const R = rotationMatrixZyx(pose[3]!, pose[4]!, pose[5]!, rot);
    for (let k = 0; k < 2; k++) {
      const o = 3 * k;
      const x = earth[o]!, y = earth[o + 1]!, z = earth[o + 2]!;
      out[o] = out[o]! + R[0]! * x + R[3]! * y + R[6]! * z;
      out[o + 1] = out[o + 1]! + R[1]! * x + R[4]! * y + R[7]! * z;
      out[o + 2] = out[o + 2]! + R[2]! * x + R[5]! * y + R[8]! * z;
    }
  };
}

/** Sum of several {@link LoadFunction}s of one frame (each adds into `out`). Allocates nothing per call. */
export function combineForces(...forces: LoadFunction[]): LoadFunction {
  return (t, pose, velocity, out) => {
    for (const force of forces) force(t, pose, velocity, out);
  };
}

/** Options of {@link regularWaveForces}. */
export interface RegularWaveForceOptions {
  /**
   * Exciting force per metre of wave amplitude X(ω, β) for the 6 DOFs [N/m, N·m/m], e^{+iωt}, relative to
   * the wave crest at the earth origin (CONVENTIONS.md), e.g. `db.excitation(iPeriod, iHeading)`.
   */
  excitation: ArrayLike<Complex>;
  /** Circular frequency ω [rad/s]. */
  omega: number;
  /** Wave amplitude A [m]. */
  amplitude: number;
  /** Phase φ0 of the wave at the earth origin [rad]: ζ(0, 0, t) = A cos(ωt + φ0). Default 0. */
  phase?: number;
  /**
   * Duration [s] of a smooth start, ½(1 − cos(π t / T_ramp)) from t = 0, that avoids the start-up transient
   * of a sudden wave; default 0 (full amplitude at once).
   */
  rampDuration?: number;
}

/**
 * Linear regular-wave exciting loads τ(t) = Re{X(ω, β) A e^{i(ωt + φ0)}} about the body origin (WAMIT manual,
 * Sect. 4.3, with CONVENTIONS.md's e^{+iωt}): first order, at the mean position and the heading β relative to
 * the body, added in the body frame (see the module comment). A body-frame {@link LoadFunction}.
 */
export function regularWaveForces(options: RegularWaveForceOptions): LoadFunction {
  const { excitation, omega, amplitude, phase = 0, rampDuration = 0 } = options;
  if (excitation.length !== 6) {
    throw new VesselHydroError('fossen.invalid-forces', `regularWaveForces: excitation needs 6 complex values (one body), got ${excitation.length}`, { field: 'excitation' });
  }
  if (!(omega > 0) || !Number.isFinite(omega)) throw new VesselHydroError('fossen.invalid-forces', `regularWaveForces: omega must be > 0 rad/s, got ${omega}`, { field: 'omega' });
  if (!(amplitude >= 0) || !Number.isFinite(amplitude)) {
    throw new VesselHydroError('fossen.invalid-forces', `regularWaveForces: amplitude must be a finite wave amplitude ≥ 0 m, got ${amplitude}`, { field: 'amplitude' });
  }
  if (!(rampDuration >= 0) || !Number.isFinite(rampDuration)) {
    throw new VesselHydroError('fossen.invalid-forces', `regularWaveForces: rampDuration must be ≥ 0 s, got ${rampDuration}`, { field: 'rampDuration' });
  }
  const re = new Float64Array(6);
  const im = new Float64Array(6);
  for (let i = 0; i < 6; i++) {
    const x = excitation[i]!;
    if (!Number.isFinite(x.re) || !Number.isFinite(x.im)) {
      throw new VesselHydroError('fossen.invalid-forces', `regularWaveForces: excitation[${i}] is not a finite complex number`, { field: `excitation[${i}]` });
    }
    re[i] = x.re * amplitude;
    im[i] = x.im * amplitude;
  }
  return (t, _pose, _velocity, out) => {
    const ramp = waveRamp(t, rampDuration);
    const c = Math.cos(omega * t + phase) * ramp;
    const s = Math.sin(omega * t + phase) * ramp;
    // Re{(a + ib)(cos + i sin)} = a cos − b sin
    for (let i = 0; i < 6; i++) out[i] = out[i]! + re[i]! * c - im[i]! * s;
  };
}

/** Options of {@link bemCoefficients}. */
export interface BemCoefficientOptions {
  /** Rigid-body mass matrix M_RB of the body about its origin, 6×6 (e.g. `rigidBodyMassMatrix`). */
  mass: ReadonlyMatrix;
  /** Wave period [s] whose A(ω) and B(ω) to take; the nearest period of the data is used. */
  periodS: number;
  /** Body index n for multibody data (DOFs 6n .. 6n+5); default 0. Coupling to other bodies is dropped. */
  body?: number;
  /** Added to the radiation damping, e.g. viscous roll damping [SI]; 6×6, default zero. */
  externalDamping?: ReadonlyMatrix;
  /** Receives `fossen.period-nearest` when `periodS` is not one of the data's periods. */
  onWarning?: WarningHandler;
}

/** Coefficients from BEM data, ready for `new FossenModel({ ...c, forces })`, plus the period used. */
export interface BemCoefficients {
  /** M_RB [kg, kg·m, kg·m²] (a copy of the option). */
  mass: number[][];
  /** A(ω) of the body at the chosen period [kg, kg·m, kg·m²]. */
  addedMass: number[][];
  /** B(ω) + Bᴱ [N·s/m, N·s, N·m·s/rad]. */
  damping: number[][];
  /** C from `.hst` [N/m, N/rad, N·m/rad]. */
  restoring: number[][];
  /** Index into `db.periods` that was used. */
  iPeriod: number;
  /** The period used [s]. */
  periodS: number;
  /** ω = 2π / period [rad/s]. */
  omega: number;
  /**
   * `'rigid-body'`: with added mass at one wave frequency, C_A(ν) would add a spurious mean (Munk) yaw moment
   * (see `FossenModelOptions.coriolis`); spreading these coefficients into a model picks this choice.
   */
  coriolis: CoriolisTerms;
}

/**
 * Time-domain coefficients from imported hydrodynamics at one period (constant-coefficient model, exact for
 * a regular wave of that period): M_A = A(ω), B = B(ω) + Bᴱ, C from `.hst` (hydrostatics and weight), the
 * 6×6 block of body `body`.
 */
export function bemCoefficients(db: HydroDatabase, options: BemCoefficientOptions): BemCoefficients {
  const { mass, periodS, body = 0 } = options;
  const onWarning = options.onWarning ?? ignoreWarnings;
  if (!Number.isInteger(body) || body < 0 || 6 * body + 6 > db.dofCount) {
    throw new VesselHydroError('fossen.invalid-option', `bemCoefficients: body ${body} does not exist; the data has ${db.dofCount / 6} bodies`, { field: 'body' });
  }
  if (!(periodS > 0) || !Number.isFinite(periodS)) throw new VesselHydroError('fossen.invalid-option', `bemCoefficients: periodS must be > 0 s, got ${periodS}`, { field: 'periodS' });
  const iPeriod = nearestIndex(db.periods, periodS);
  const used = db.periods[iPeriod]!;
  if (Math.abs(used - periodS) > 1e-9 * periodS) {
    onWarning({
      code: 'fossen.period-nearest',
      message: `period ${periodS} s is not in the data; using the nearest, ${used} s (interpolate the data for other periods)`,
    });
  }
  const block = (m: ReadonlyMatrix): number[][] =>
    Array.from({ length: 6 }, (_, i) => Array.from({ length: 6 }, (_, j) => m[6 * body + i]![6 * body + j]!));
  const damping = block(db.damping(iPeriod));
  if (options.externalDamping !== undefined) {
    const extra = options.externalDamping;
    for (let i = 0; i < 6; i++) for (let j = 0; j < 6; j++) damping[i]![j]! += extra[i]![j]!;
  }
  return {
    mass: Array.from({ length: 6 }, (_, i) => Array.from(mass[i]!)),
    addedMass: block(db.addedMass(iPeriod)),
    damping,
    restoring: block(db.restoring),
    iPeriod,
    periodS: used,
    omega: (2 * Math.PI) / used,
    coriolis: 'rigid-body',
  };
}

/**
 * Regular-wave loads on body `body` from the exciting forces of `db` at one period and heading index:
 * {@link regularWaveForces} with X = `db.excitation(iPeriod, iHeading)` of that body.
 */
export function regularWaveForcesFromDatabase(
  db: HydroDatabase,
  options: { iPeriod: number; iHeading: number; amplitude: number; phase?: number; rampDuration?: number; body?: number },
): LoadFunction {
  const body = options.body ?? 0;
  const all = db.excitation(options.iPeriod, options.iHeading);
  return regularWaveForces({
    excitation: all.slice(6 * body, 6 * body + 6),
    omega: db.omegas[options.iPeriod]!,
    amplitude: options.amplitude,
    ...(options.phase !== undefined ? { phase: options.phase } : {}),
    ...(options.rampDuration !== undefined ? { rampDuration: options.rampDuration } : {}),
  });
}

function nearestIndex(values: ArrayLike<number>, target: number): number {
  let best = 0;
  for (let i = 1; i < values.length; i++) {
    if (Math.abs(values[i]! - target) < Math.abs(values[best]! - target)) best = i;
  }
  return best;
}
