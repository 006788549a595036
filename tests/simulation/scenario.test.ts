import { describe, it, expect } from 'vitest';
import { Scenario } from '../../src/simulation/scenario.js';
import { ClosedFormModel, placeMotionInto, resolvePlacements, type MotionModel } from '../../src/motion/model.js';
import { StillModel } from '../../src/motion/still.js';
import { StreamingStatistics } from '../../src/simulation/streamingStatistics.js';
import type { Sink } from '../../src/simulation/sink.js';
import { VesselHydroError } from '../../src/errors.js';
import { thrown } from '../helpers/thrown.js';

/** A one-body model whose heave grows tenfold each step (overflows to Infinity), or throws at a given time. */
class Runaway implements MotionModel {
  readonly bodyCount = 1;
  readonly pose = new Float64Array(6);
  time = 0;
  constructor(private readonly throwAt = Infinity) {}
  advance(dt: number): void {
    this.time += dt;
    if (this.time > this.throwAt) throw new VesselHydroError('motion.diverged', `diverged at t = ${this.time.toFixed(2)} s in DOF 2 (heave)`, { field: 'pose[2]' });
    this.pose[2] = this.pose[2] === 0 ? 1 : this.pose[2]! * 1e60;
  }
  reset(): void {
    this.time = 0;
    this.pose.fill(0);
  }
}

/** A sink that keeps what it was given. */
class Collect implements Sink {
  readonly samples: number[][] = [];
  clears = 0;
  record(time: number, values: ArrayLike<number>): void {
    this.samples.push([time, ...Array.from(values)]);
  }
  clear(): void {
    this.clears++;
    this.samples.length = 0;
  }
}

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

  it('feeds every sink its samples at its own interval, the initial state first, and clears them on reset', () => {
    const every = new Collect();
    const sparse = new Collect();
    const sc = new Scenario({ bodies: [{ name: 'a' }], model: harmonic(1, 1, 2, 0), clock: { fixedStep: 0.5 }, record: { interval: 1 }, sinks: [every, { sink: sparse, interval: 1.5 }] });
    sc.advance(3);
    expect(every.samples.map((s) => s[0])).toEqual([0, 0.5, 1, 1.5, 2, 2.5, 3]);
    expect(sparse.samples.map((s) => s[0])).toEqual([0, 1.5, 3]);
    expect(sparse.samples[1]![3]).toBeCloseTo(2 * Math.cos(1.5), 12); // a.heave
    expect(sc.process.length).toBe(4); // 0, 1, 2, 3 s
    expect(sc.channels.map((c) => c.name)).toEqual(['a.surge', 'a.sway', 'a.heave', 'a.roll', 'a.pitch', 'a.yaw']);
    sc.removeSink(every);
    sc.advance(1);
    expect(every.samples).toHaveLength(7);
    sc.reset();
    expect([every.clears, sparse.clears]).toEqual([0, 1]);
    expect(sparse.samples).toEqual([[0, 0, 0, 2, 0, 0, 0]]);
    expect(thrown(() => sc.addSink({ sink: every, interval: 0 })).field).toBe('interval');
  });

  it('feeds streaming statistics as a sink: the steps after `from` only', () => {
    const stats = new StreamingStatistics({ channelCount: 6, from: 1 });
    const sc = new Scenario({ bodies: [{ name: 'a' }], model: harmonic(1, 1, 2, 0), clock: { fixedStep: 0.25 }, sinks: [stats] });
    sc.advance(3);
    expect(stats.count).toBe(8);
    expect(stats.max(2)).toBeCloseTo(2 * Math.cos(1.25), 12);
  });

  it('throws at the first non-finite pose, naming the time and DOF, and keeps the time of the last good step', () => {
    const sc = new Scenario({ bodies: [{ name: 'a' }], model: new Runaway(), clock: { fixedStep: 0.5 } });
    const e = thrown(() => sc.advance(10));
    expect(e.message).toBe('Scenario: the model diverged at t = 3.50 s: pose[2] (body 0, heave) is not finite.');
    expect(e.code).toBe('scenario.diverged');
    expect(sc.time).toBe(3);
  });

  it('with stopOnError stops at a non-finite pose, keeps the last good state until reset', () => {
    const sc = new Scenario({ bodies: [{ name: 'a' }], model: new Runaway(), clock: { fixedStep: 0.5, maxWallStep: 1 }, stopOnError: true });
    for (let k = 0; k < 10; k++) sc.update(0.5);
    expect(sc.failure).toBe('Scenario: the model diverged at t = 3.50 s: pose[2] (body 0, heave) is not finite.');
    expect(sc.time).toBe(3);
    expect(sc.poses[2]! / 1e300).toBeCloseTo(1, 12);
    expect(sc.update(0.5)).toBe(0);
    expect(sc.advance(1)).toBe(0);
    expect(sc.time).toBe(3);
    sc.reset();
    expect(sc.failure).toBe('');
    expect(sc.time).toBe(0);
    expect(sc.update(0.5)).toBe(1);
  });

  it('with stopOnError keeps the model’s own error message and the state before it', () => {
    const stats = new StreamingStatistics(6);
    const sc = new Scenario({ bodies: [{ name: 'a' }], model: new Runaway(1.2), clock: { fixedStep: 0.5 }, sinks: [stats], stopOnError: true });
    expect(sc.advance(2)).toBe(2);
    expect(sc.failure).toBe('diverged at t = 1.50 s in DOF 2 (heave)');
    expect(sc.time).toBe(1);
    expect(stats.count).toBe(3); // the initial state and two good steps
    expect(sc.physicsMs).toBeGreaterThanOrEqual(0);
  });
});
