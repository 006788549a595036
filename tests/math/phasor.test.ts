import { describe, expect, it } from 'vitest';
import { phasorsInto, rotatePhasors } from '../../src/math/phasor.js';

describe('phasors', () => {
  const omega = Float64Array.of(0.3, 0.7, 1.9);
  const phase = Float64Array.of(0.1, -2, 4);

  it('phasorsInto writes cos and sin of ωᵢt + φᵢ (φ = 0 without phases)', () => {
    const cos = new Float64Array(3);
    const sin = new Float64Array(3);
    phasorsInto(omega, 2.5, phase, cos, sin);
    for (let i = 0; i < 3; i++) {
      expect(cos[i]).toBe(Math.cos(omega[i]! * 2.5 + phase[i]!));
      expect(sin[i]).toBe(Math.sin(omega[i]! * 2.5 + phase[i]!));
    }
    phasorsInto(omega, 2.5, null, cos, sin);
    expect(cos[2]).toBe(Math.cos(1.9 * 2.5));
  });

  it('rotatePhasors advances by one step: 64 rotations by ωδ equal the exact phasors at t + 64δ to 1e-13', () => {
    const cos = new Float64Array(3);
    const sin = new Float64Array(3);
    const stepCos = new Float64Array(3);
    const stepSin = new Float64Array(3);
    const t0 = 10;
    const delta = 0.05;
    phasorsInto(omega, t0, phase, cos, sin);
    phasorsInto(omega, delta, null, stepCos, stepSin);
    for (let k = 0; k < 64; k++) rotatePhasors(stepCos, stepSin, cos, sin);
    const exactCos = new Float64Array(3);
    const exactSin = new Float64Array(3);
    phasorsInto(omega, t0 + 64 * delta, phase, exactCos, exactSin);
    for (let i = 0; i < 3; i++) {
      expect(Math.abs(cos[i]! - exactCos[i]!)).toBeLessThan(1e-13);
      expect(Math.abs(sin[i]! - exactSin[i]!)).toBeLessThan(1e-13);
    }
    // The step arrays are inputs only.
    expect(stepCos[0]).toBe(Math.cos(0.3 * delta));
  });
});
