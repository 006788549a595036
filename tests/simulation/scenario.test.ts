import { describe, it, expect } from 'vitest';
import { Scenario } from '../../src/simulation/scenario.js';
import { ClosedFormModel, placeMotionInto, resolvePlacements, type MotionModel } from '../../src/motion/model.js';
import { StillModel } from '../../src/motion/still.js';

/** Regular heave and roll: heave = A cos(ωt), roll = B sin(ωt). */
class Harmonic extends ClosedFormModel {
  readonly pose: Float64Array;
  constructor(readonly bodyCount: number, private readonly omega: number, private readonly amp: number, private readonly rollAmp: number) {
    super('Harmonic');
    this.pose = new Float64Array(6 * bodyCount);
    this.reset();
  }
  poseAt(t: number, out: Float64Array): Float64Array {
    for (let i = 0; i < this.bodyCount; i++) {
      out.fill(0, 6 * i, 6 * i + 6);
      out[6 * i + 2] = this.amp * Math.cos(this.omega * t);
      out[6 * i + 3] = this.rollAmp * Math.sin(this.omega * t);
    }
    return out;
  }
}
const harmonic = (bodyCount: number, omega: number, amp: number, rollAmp: number): Harmonic => new Harmonic(bodyCount, omega, amp, rollAmp);

/** Undamped heave oscillator advanced by its exact solution (a rotation in phase space), so any dt is exact. */
function exactOscillator(omega: number, z0: number): MotionModel {
  const pose = new Float64Array(6);
  let w = 0;
  let time = 0;
  return {
    bodyCount: 1,
    pose,
    get time() {
      return time;
    },
    reset(startTime = 0) {
      pose.fill(0);
      pose[2] = z0;
      w = 0;
      time = startTime;
    },
    advance(dt) {
      const z = pose[2]!;
      const c = Math.cos(omega * dt), s = Math.sin(omega * dt);
      pose[2] = z * c + (w / omega) * s;
      w = -z * omega * s + w * c;
      time += dt;
    },
  };
}

describe('Scenario', () => {
  it('evaluates a pose-at-time model at the clock time, independent of frame rate', () => {
    const omega = 2 * Math.PI / 7;
    for (const fps of [30, 75, 144]) {
      const sc = new Scenario({ bodies: [{ name: 'psv' }], model: harmonic(1, omega, 1.5, 0.1), clock: { fixedStep: 1 / 100 } });
      for (let f = 0; f < fps * 2; f++) sc.update(1 / fps);
      const t = sc.time;
      expect(Math.abs(t - 2)).toBeLessThanOrEqual(0.01 + 1e-12);
      expect(sc.poses[2]).toBeCloseTo(1.5 * Math.cos(omega * t), 12);
      expect(sc.poses[3]).toBeCloseTo(0.1 * Math.sin(omega * t), 12);
    }
  });

  it('advances an ODE model by the clock steps and resets it', () => {
    const omega = 1.1;
    const model = exactOscillator(omega, 0.8);
    const sc = new Scenario({ bodies: [{ name: 'barge' }], model, clock: { fixedStep: 0.01 } });
    sc.advance(3);
    expect(sc.time).toBeCloseTo(3, 12);
    expect(sc.poses[2]).toBeCloseTo(0.8 * Math.cos(omega * 3), 10);
    sc.reset();
    expect(sc.time).toBe(0);
    expect(sc.poses[2]).toBeCloseTo(0.8, 14);
    expect(sc.process.length).toBe(1);
  });

  it('records the process at the requested interval and exports it as CSV', () => {
    const omega = 0.9;
    const sc = new Scenario({
      bodies: [{ name: 'a' }, { name: 'b' }],
      model: harmonic(2, omega, 2, 0.05),
      clock: { fixedStep: 0.01 },
      record: { interval: 0.1, extraChannels: [{ name: 'tension', unit: 'N' }], sample: (s, out) => { out[0] = 1000 * s.time; } },
    });
    sc.advance(2);
    expect(sc.process.length).toBe(21); // t = 0, 0.1, …, 2.0
    const heaveB = sc.process.channelIndex('b.heave');
    const tension = sc.process.channelIndex('tension');
    for (let i = 0; i < sc.process.length; i++) {
      const t = sc.process.time(i);
      expect(t).toBeCloseTo(i * 0.1, 10);
      expect(sc.process.value(heaveB, i)).toBeCloseTo(2 * Math.cos(omega * t), 12);
      expect(sc.process.value(tension, i)).toBeCloseTo(1000 * t, 9);
    }
    const header = sc.toCSV().split('\n')[0];
    expect(header).toBe('time [s],a.surge [m],a.sway [m],a.heave [m],a.roll [rad],a.pitch [rad],a.yaw [rad],' +
      'b.surge [m],b.sway [m],b.heave [m],b.roll [rad],b.pitch [rad],b.yaw [rad],tension [N]');
  });

  it('starts at a given time and records its first sample there', () => {
    const sc = new Scenario({ bodies: [{ name: 'a' }], model: harmonic(1, 2, 1, 0), clock: { fixedStep: 0.01 }, startTime: 12.5 });
    expect(sc.time).toBe(12.5);
    expect(sc.process.time(0)).toBe(12.5);
    expect(sc.poses[2]).toBeCloseTo(Math.cos(25), 12);
    sc.advance(0.5);
    expect(sc.time).toBeCloseTo(13, 10);
  });

  it('placeMotionInto places motions in the earth frame: rotation by the heading, yaw offset', () => {
    const placements = resolvePlacements(1, [{ x: 10, y: -5, heading: Math.PI / 2 }], 'test');
    const out = new Float64Array(6);
    placeMotionInto(placements, 0, [1, 2, 0.3, 0.01, 0.02, 0.03], out);
    expect(out[0]).toBeCloseTo(10 - 2, 12); // surge along +y, sway along −x
    expect(out[1]).toBeCloseTo(-5 + 1, 12);
    expect(out[2]).toBe(0.3);
    expect(out[5]).toBeCloseTo(Math.PI / 2 + 0.03, 12);
    // The distance from the placement is invariant under the heading.
    for (const h of [0, 0.7, 2, -3]) {
      placeMotionInto(resolvePlacements(1, [{ x: 1, y: 2, heading: h }], 'test'), 0, [3, 4, 0, 0, 0, 0], out);
      expect(Math.hypot(out[0]! - 1, out[1]! - 2)).toBeCloseTo(5, 12);
    }
  });

  it('pauses with the clock and keeps a still model at its placement', () => {
    const sc = new Scenario({ bodies: [{ name: 'a' }], model: new StillModel(1, [{ x: 3, y: 4 }]) });
    sc.clock.pause();
    sc.update(1);
    expect(sc.time).toBe(0);
    expect(sc.bodies()).toEqual([{ name: 'a', pose: [3, 4, 0, 0, 0, 0] }]);
  });

  it('switches models and rejects a model with another body count', () => {
    const sc = new Scenario({ bodies: [{ name: 'a' }], model: new StillModel(1), clock: { fixedStep: 0.01 } });
    sc.advance(1);
    sc.setModel(harmonic(1, 1, 1, 0));
    expect(sc.model.time).toBe(sc.time); // the new model takes over at the current time
    expect(sc.poses[2]).toBeCloseTo(Math.cos(sc.time), 12);
    // An ODE model swapped in starts from its initial state at the current time.
    const ode = exactOscillator(1.1, 0.5);
    ode.advance(0.7);
    sc.setModel(ode);
    expect(ode.time).toBe(sc.time);
    expect(sc.poses[2]).toBe(0.5);
    expect(() => sc.setModel(new StillModel(2))).toThrow('Scenario: the model moves 2 bodies but the case has 1; give one body per model body');
  });

  it('reset resets the model to time 0 and then calls onReset', () => {
    const seen: number[] = [];
    const model = exactOscillator(1.1, 0.8);
    const sc = new Scenario({ bodies: [{ name: 'barge' }], model, clock: { fixedStep: 0.01 }, onReset: (s) => seen.push(s.model.time, s.poses[2]!) });
    sc.advance(1);
    sc.reset();
    expect(seen).toEqual([0, 0.8]);
  });
});
