/**
 * The regular wave of the BEM pages in GUI units, and its conversion to the library's `RaoWave` for the motion
 * model `RegularWaveResponse` (which moves every body of an RAO table: x(t) = A |ξ| cos(ωt + arg ξ), phase
 * relative to the wave crest at the earth origin, CONVENTIONS.md).
 */
import type { RaoWave } from '../../src/index.js';

/** A regular wave in GUI units. */
export interface RegularWaveParams {
  /** Wave amplitude A [m]. */
  waveAmplitude: number;
  /** Wave period T [s]. */
  wavePeriod: number;
  /** Propagation direction β [deg] (0 = following seas, 180 = head seas). */
  waveHeadingDeg: number;
}

/** The wave of the GUI as a `RaoWave` (amplitude [m], ω = 2π/T [rad/s], heading [rad]); throws RangeError for T ≤ 0. */
export function raoWave(wave: RegularWaveParams): RaoWave {
  if (!(wave.wavePeriod > 0)) throw new RangeError(`wave period must be positive [s], got ${wave.wavePeriod}`);
  return { amplitude: wave.waveAmplitude, omega: (2 * Math.PI) / wave.wavePeriod, heading: (wave.waveHeadingDeg * Math.PI) / 180 };
}

/**
 * Deep-water elevation of a regular wave at earth point (x, y) [m] and time t [s]:
 * ζ = A cos(ωt − k(x cos β + y sin β)), k = ω²/g (CONVENTIONS.md, "Waves").
 */
export function regularWaveElevation(wave: RegularWaveParams, g = 9.81): (x: number, y: number, t: number) => number {
  const omega = (2 * Math.PI) / wave.wavePeriod;
  const k = (omega * omega) / g;
  const beta = (wave.waveHeadingDeg * Math.PI) / 180;
  const kx = k * Math.cos(beta);
  const ky = k * Math.sin(beta);
  const a = wave.waveAmplitude;
  return (x, y, t) => a * Math.cos(omega * t - kx * x - ky * y);
}
