/**
 * The regular wave of the BEM pages in GUI units, and its conversion to the library's `RaoWave` for the motion
 * model `RegularWaveResponse` (which moves every body of an RAO table: x(t) = A |ξ| cos(ωt + arg ξ), phase
 * relative to the wave crest at the earth origin, CONVENTIONS.md).
 */
import { defaultEnvironment, RegularWave, VesselHydroError, type Environment, type RaoWave } from 'vessel-hydro';

/** A regular wave in GUI units. */
export interface RegularWaveParams {
  /** Wave amplitude A [m]. */
  waveAmplitude: number;
  /** Wave period T [s]. */
  wavePeriod: number;
  /** Propagation direction β [deg] (0 = following seas, 180 = head seas). */
  waveHeadingDeg: number;
}

/** The wave of the GUI as a `RaoWave` (amplitude [m], ω = 2π/T [rad/s], heading [rad]); throws a `page.invalid-wave` VesselHydroError for T ≤ 0. */
export function raoWave(wave: RegularWaveParams): RaoWave {
  if (!(wave.wavePeriod > 0)) throw new VesselHydroError('page.invalid-wave', `wave period must be positive [s], got ${wave.wavePeriod}`, { field: 'wavePeriod' });
  return { amplitude: wave.waveAmplitude, omega: (2 * Math.PI) / wave.wavePeriod, heading: (wave.waveHeadingDeg * Math.PI) / 180 };
}

/**
 * The library's `RegularWave` for the GUI parameters (heading in degrees), with g and depth from `environment`
 * (default the library's default: deep water, g = 9.81 m/s²): ζ = A cos(ωt − k(x cos β + y sin β)), the wave the
 * drawn ocean and the motions share (CONVENTIONS.md, "Waves").
 */
export function regularWaveFromParams(wave: RegularWaveParams, environment: Environment = defaultEnvironment): RegularWave {
  return new RegularWave({ amplitude: wave.waveAmplitude, period: wave.wavePeriod, heading: (wave.waveHeadingDeg * Math.PI) / 180, environment });
}
