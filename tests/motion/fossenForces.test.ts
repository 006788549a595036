import { describe, expect, it } from 'vitest';
import { combineForces, earthFrameForces, regularWaveForces } from '../../src/motion/fossen/forces.js';
import type { LoadFunction } from '../../src/motion/model.js';

const constantLoad = (load: number[]): LoadFunction => (_t, _pose, _velocity, out) => {
  for (let i = 0; i < 6; i++) out[i] = out[i]! + load[i]!;
};

function evaluate(force: ReturnType<typeof earthFrameForces>, pose: number[], t = 0): number[] {
  const out = new Float64Array(6);
  out[0] = 1; // adds into out: the existing content must stay
  force(t, Float64Array.from(pose), new Float64Array(6), out);
  out[0] -= 1;
  return Array.from(out);
}

describe('earthFrameForces: earth-axis loads into the body frame (Rᵀ, Fossen 2011 eq. 2.18)', () => {
  it('yaw 90°: an earth x force is a body −y force; the yaw moment is unchanged', () => {
    const f = evaluate(earthFrameForces(constantLoad([1000, 0, 0, 0, 0, 5000])), [3, 4, 0, 0, 0, Math.PI / 2]);
    const expected = [0, -1000, 0, 0, 0, 5000];
    f.forEach((v, i) => expect(v).toBeCloseTo(expected[i]!, 9));
  });

  it('roll 90°: an earth vertical force is a body +y force (and sums several loads)', () => {
    const f = evaluate(earthFrameForces(constantLoad([0, 0, 200, 0, 0, 0]), constantLoad([0, 0, 50, 10, 0, 0])), [0, 0, 0, Math.PI / 2, 0, 0]);
    const expected = [0, 250, 0, 10, 0, 0];
    f.forEach((v, i) => expect(v).toBeCloseTo(expected[i]!, 9));
  });

  it('keeps the force magnitude for any attitude (a rotation)', () => {
    const load = [120, -340, 560, 7e3, -8e3, 9e3];
    const f = evaluate(earthFrameForces(constantLoad(load)), [0, 0, 0, 0.3, -0.2, 2.5]);
    expect(Math.hypot(f[0]!, f[1]!, f[2]!)).toBeCloseTo(Math.hypot(120, -340, 560), 9);
    expect(Math.hypot(f[3]!, f[4]!, f[5]!)).toBeCloseTo(Math.hypot(7e3, -8e3, 9e3), 6);
  });
});

describe('regularWaveForces: Re{X A e^{i(ωt + φ0)}}', () => {
  const excitation = [
    { re: 1e5, im: -2e5 }, { re: 0, im: 0 }, { re: 3e6, im: 4e6 },
    { re: 0, im: 1e4 }, { re: -5e7, im: 0 }, { re: 0, im: 0 },
  ];
  it('equals |X| A cos(ωt + φ0 + arg X) at several times', () => {
    const omega = 0.7, amplitude = 1.5, phase = 0.4;
    const force = regularWaveForces({ excitation, omega, amplitude, phase });
    for (const t of [0, 1.3, 7.9, 100]) {
      const out = new Float64Array(6);
      force(t, new Float64Array(6), new Float64Array(6), out);
      excitation.forEach((x, i) => {
        const expected = Math.hypot(x.re, x.im) * amplitude * Math.cos(omega * t + phase + Math.atan2(x.im, x.re));
        expect(out[i]).toBeCloseTo(expected, 3);
      });
    }
  });

  it('ramps in smoothly: zero at t = 0, half at half the ramp, full after it', () => {
    const force = regularWaveForces({ excitation, omega: 2 * Math.PI, amplitude: 1, rampDuration: 10 });
    const at = (t: number): number => {
      const out = new Float64Array(6);
      force(t, new Float64Array(6), new Float64Array(6), out);
      return out[2]!;
    };
    expect(at(0)).toBe(0);
    expect(at(5)).toBeCloseTo(0.5 * 3e6, 3); // cos(2π·5) = 1, sin = 0
    expect(at(12)).toBeCloseTo(3e6, 3);
  });

  it('combineForces adds body-frame forces', () => {
    const a = regularWaveForces({ excitation, omega: 1, amplitude: 1 });
    const both = combineForces(a, a);
    const one = new Float64Array(6), two = new Float64Array(6);
    a(0.3, new Float64Array(6), new Float64Array(6), one);
    both(0.3, new Float64Array(6), new Float64Array(6), two);
    for (let i = 0; i < 6; i++) expect(two[i]).toBeCloseTo(2 * one[i]!, 6);
  });

  it('rejects a wrong excitation vector and a negative amplitude', () => {
    expect(() => regularWaveForces({ excitation: excitation.slice(0, 3), omega: 1, amplitude: 1 })).toThrow(
      'regularWaveForces: excitation needs 6 complex values (one body), got 3',
    );
    expect(() => regularWaveForces({ excitation, omega: 1, amplitude: -1 })).toThrow(
      'regularWaveForces: amplitude must be a finite wave amplitude ≥ 0 m, got -1',
    );
  });
});
