/**
 * CumminsModel stepping: advancing to times between grid points (a trial step and a Hermite interpolation each time)
 * must leave the grid states exactly as advancing in whole steps does — the trial step's end state and its slope
 * f(yNext) are taken over by the next real step instead of being integrated again — and the load callbacks must then
 * run four times per step (the three later Runge–Kutta stages and f(yNext)), not nine.
 */
import { describe, expect, it } from 'vitest';
import { CumminsModel, fitRadiationStateSpace, irregularSea, jonswapSpectrum, type LoadFunction } from '../../src/index.js';
import { cases } from './cumminsCases.js';

const STEP = 0.05;
const STEPS = 400;

/** A pure nonlinear load (cubic surge and sway springs, a velocity-dependent yaw moment), counting its calls. */
function countingLoad(): { load: LoadFunction; calls: () => number } {
  let calls = 0;
  return {
    load: (_t, pose, velocity, out) => {
      calls++;
      out[0] = out[0]! - 2e5 * pose[0]! - 4e4 * pose[0]! ** 3;
      out[1] = out[1]! - 3e5 * pose[1]! - 5e4 * pose[1]! ** 3;
      out[5] = out[5]! - 1e9 * velocity[5]! * Math.abs(velocity[5]!);
    },
    calls: () => calls,
  };
}

describe('CumminsModel trial steps', () => {
  for (const memory of ['state-space', 'convolution'] as const) {
    it(`${memory} memory: advancing in 0.4 h + 0.6 h pieces gives the grid states of whole steps bit for bit, with 4 load calls per step`, () => {
      const { db, mass, stiffness, damping } = cases().fpso;
      const radiation = memory === 'state-space' ? fitRadiationStateSpace(db) : undefined;
      const build = (load: LoadFunction): CumminsModel =>
        new CumminsModel({
          database: db,
          mass,
          externalStiffness: stiffness,
          externalDamping: damping,
          quadraticDamping: [0, 0, 0, 1e8, 0, 0],
          memory,
          ...(radiation ? { radiation } : {}),
          waves: irregularSea(jonswapSpectrum({ hs: 3, tp: 9, gamma: 3.3 }), { seed: 4, heading: 2.4, count: 60 }),
          rampDuration: 5,
          loads: [load],
          timeStep: STEP,
        });
      const wholeLoad = countingLoad();
      const whole = build(wholeLoad.load);
      const splitLoad = countingLoad();
      const split = build(splitLoad.load);
      let largest = 0;
      for (let k = 0; k < STEPS; k++) {
        whole.advance(STEP);
        split.advance(0.4 * STEP);
        // Between grid points: interpolated from the trial step, close to (not equal to) the grid states around it.
        expect(split.time).toBeCloseTo((k + 0.4) * STEP, 12);
        split.advance(0.6 * STEP);
        expect(Array.from(split.pose)).toEqual(Array.from(whole.pose));
        expect(Array.from(split.velocity)).toEqual(Array.from(whole.velocity));
        largest = Math.max(largest, Math.abs(whole.pose[0]!), Math.abs(whole.pose[2]!));
      }
      expect(largest).toBeGreaterThan(0.05); // the waves and loads moved it
      // Whole steps: four stages each. Split: the first trial evaluates k1 once; afterwards each step's k1 is the
      // previous trial's f(yNext), so three stages and f(yNext) per step.
      expect(wholeLoad.calls()).toBe(4 * STEPS);
      expect(splitLoad.calls()).toBe(4 * STEPS + 1);
    });
  }

  it('a trial step is not reused after setState: the run from the new state equals a fresh model', () => {
    const { db, mass, stiffness, damping } = cases().fpso;
    const radiation = fitRadiationStateSpace(db);
    const options = { database: db, mass, externalStiffness: stiffness, externalDamping: damping, radiation, timeStep: STEP };
    const state = { pose: [0.5, -0.3, 0.2, 0.01, 0.004, 0.02], velocity: [0.1, 0, 0, 0, 0, 0] };
    const used = new CumminsModel(options);
    used.setState({ pose: [0, 0, 0, 0, 0, 0], velocity: [0, 0.4, 0.3, 0, 0, 0] });
    used.advance(0.3 * STEP); // leaves a trial step from t = 0
    used.reset(0);
    used.setState(state);
    const fresh = new CumminsModel({ ...options, initialState: state });
    for (let k = 0; k < 50; k++) {
      used.advance(STEP);
      fresh.advance(STEP);
    }
    expect(Array.from(used.pose)).toEqual(Array.from(fresh.pose));
  });
});
