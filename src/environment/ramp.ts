/**
 * The smooth start of the waves: every wave load of the library (first-order excitation of `CumminsModel` and
 * `regularWaveForces`, second-order drift of `DriftLoads`) is scaled by the one ramp factor r(t) of the sea's time t,
 * so that after any `reset(t0)` the excitation and the drift (∝ r²) grow together.
 */

/**
 * Half-cosine ramp factor of the wave amplitude at sea time `t` [s], ramp length `duration` [s]:
 * r(t) = ½(1 − cos(π t / T)) for 0 < t < T, 0 for t ≤ 0, 1 for t ≥ T; `duration` 0 means no ramp (r = 1).
 * The origin is t = 0 of the sea's time (the time the wave phases refer to), whatever time a model starts at.
 */
export function waveRamp(t: number, duration: number): number {
  if (!(duration > 0) || t >= duration) return 1;
  if (t <= 0) return 0;
  return 0.5 * (1 - Math.cos((Math.PI * t) / duration));
}
