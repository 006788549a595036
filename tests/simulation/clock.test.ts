import { describe, it, expect } from 'vitest';
import { SimulationClock } from '../../src/simulation/clock.js';
import type { HydroWarning } from '../../src/warnings.js';

describe('SimulationClock', () => {
  it('simulation time depends on wall time, not on the frame rate', () => {
    for (const fps of [24, 30, 60, 144, 240]) {
      const clock = new SimulationClock({ fixedStep: 1 / 120 });
      for (let f = 0; f < fps * 3; f++) clock.tick(1 / fps);
      // 3 s of wall time at any frame rate gives 3 s of simulation time within one fixed step.
      expect(Math.abs(clock.time - 3)).toBeLessThanOrEqual(1 / 120 + 1e-12);
    }
  });

  it('time is steps × fixedStep, without summed round-off', () => {
    const clock = new SimulationClock({ fixedStep: 0.1 });
    for (let i = 0; i < 1000; i++) clock.tick(0.1);
    expect(clock.steps).toBe(1000);
    expect(clock.time).toBe(1000 * 0.1);
  });

  it('speed factor scales simulated time and 0 freezes it', () => {
    const clock = new SimulationClock({ fixedStep: 0.01, timeScale: 2.5 });
    for (let i = 0; i < 100; i++) clock.tick(0.02);
    expect(clock.time).toBeCloseTo(5, 9);
    clock.setTimeScale(0);
    clock.tick(0.1);
    expect(clock.time).toBeCloseTo(5, 9);
    expect(() => clock.setTimeScale(-1)).toThrow(/timeScale must be a finite number ≥ 0, got -1/);
  });

  it('pause takes no steps, play resumes, reset returns to the start time', () => {
    const clock = new SimulationClock({ fixedStep: 0.05 });
    const dts: number[] = [];
    clock.tick(0.1, (dt) => dts.push(dt));
    expect(dts).toEqual([0.05, 0.05]);
    clock.pause();
    expect(clock.tick(0.2)).toBe(0);
    expect(clock.time).toBeCloseTo(0.1, 12);
    clock.play();
    clock.tick(0.05);
    expect(clock.time).toBeCloseTo(0.15, 12);
    clock.reset(2);
    expect(clock.time).toBe(2);
    clock.tick(0.05);
    expect(clock.time).toBeCloseTo(2.05, 12);
  });

  it('caps long wall intervals and warns when the backlog is dropped', () => {
    const warnings: HydroWarning[] = [];
    const clock = new SimulationClock({ fixedStep: 0.01, maxSubSteps: 5, onWarning: (w) => warnings.push(w) });
    expect(clock.tick(0.2)).toBe(5);
    expect(clock.time).toBeCloseTo(0.05, 12);
    expect(warnings.map((w) => w.code)).toEqual(['clock.backlog-dropped']);
    const capped = new SimulationClock({ fixedStep: 0.01, maxWallStep: 0.1, maxSubSteps: 100 });
    capped.tick(10); // a hidden tab: only 0.1 s counts
    expect(capped.time).toBeCloseTo(0.1, 12);
  });

  it('advanceBy steps a fixed simulated interval even when paused', () => {
    const clock = new SimulationClock({ fixedStep: 0.02, paused: true });
    expect(clock.advanceBy(1)).toBe(50);
    expect(clock.time).toBeCloseTo(1, 12);
  });

  it('undoes a step whose callback throws: time stays at the last completed step', () => {
    const clock = new SimulationClock({ fixedStep: 0.5 });
    const fail = (_dt: number, time: number): void => {
      if (time > 1.2) throw new Error('model failed');
    };
    expect(() => clock.advanceBy(3, fail)).toThrow('model failed');
    expect(clock.time).toBe(1);
    expect(clock.steps).toBe(2);
  });

  it('rejects invalid options with the value and the fix', () => {
    expect(() => new SimulationClock({ fixedStep: 0 })).toThrow('SimulationClock: fixedStep must be a positive number of seconds, got 0');
    expect(() => new SimulationClock({ maxSubSteps: 1.5 })).toThrow('maxSubSteps must be a positive integer, got 1.5');
  });
});
