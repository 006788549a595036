/**
 * The wave excitation of CumminsModel. One ramp, one origin: in a CumminsModel with drift loads, reset to t0 ≠ 0, the wave excitation and the drift
 * ramp with the same factor r(t0) of sea time (drift as r²). Until the ramp had one origin, the excitation ramped
 * from the reset time (r = 0 at t0) while the drift ramped from t = 0.
 */
import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { readWamit } from '../../src/io/wamit.js';
import { DriftLoads } from '../../src/hydro/drift.js';
import { irregularSea } from '../../src/environment/irregular.js';
import { jonswapSpectrum } from '../../src/environment/spectra.js';
import { waveRamp } from '../../src/environment/ramp.js';
import { CumminsModel } from '../../src/motion/cummins/model.js';
import type { CumminsModelOptions } from '../../src/motion/cummins/options.js';
import { fitRadiationStateSpace } from '../../src/motion/radiation/fit.js';
import type { HydroWarning } from '../../src/warnings.js';

const data = (ext: string): string => readFileSync(new URL(`../../data/barge/barge.${ext}`, import.meta.url), 'utf8');
const db = readWamit({ '1': data('1'), '3': data('3'), hst: data('hst'), '8': data('8') }, { baseName: 'barge' });
const mass = (JSON.parse(data('json')) as { bodies: { mass_matrix: number[][] }[] }).bodies[0]!.mass_matrix;
const radiation = fitRadiationStateSpace(db, { tolerance: 0.15 });
const RAMP = 30;
const STEP = 0.002;

describe('CumminsModel wave ramp after reset(t0 ≠ 0)', () => {
  it('excitation and drift ramp with the same factor r(t0) of sea time (drift as r²)', () => {
    const sea = irregularSea(jonswapSpectrum({ hs: 3, tp: 8 }), { count: 60, seed: 5, heading: Math.PI / 6 });
    const drift = new DriftLoads({ database: db, sea, model: 'mean', rampDuration: RAMP });
    let driftFactor = NaN;
    const spy = (t: number, pose: Float64Array, velocity: Float64Array, out: Float64Array): void => {
      drift.addLoads(t, pose, velocity, out);
      if (Number.isNaN(driftFactor)) driftFactor = drift.current[0]! / drift.mean[0]!;
    };
    const base: CumminsModelOptions = { database: db, mass, radiation, timeStep: STEP };
    const oneStep = (options: Partial<CumminsModelOptions>, t0: number): Float64Array => {
      const model = new CumminsModel({ ...base, ...options });
      model.reset(t0);
      model.advance(STEP);
      return Float64Array.from(model.pose);
    };
    for (const t0 of [10, 20]) {
      driftFactor = NaN;
      // The model is linear and starts at rest: the step's response to the ramped excitation is the full model's
      // minus that of the drift alone, and its ratio to the unramped response is the excitation's ramp factor.
      const all = oneStep({ waves: sea, rampDuration: RAMP, loads: [spy] }, t0);
      const recorded = driftFactor;
      const driftOnly = oneStep({ loads: [drift.addLoads] }, t0);
      const unramped = oneStep({ waves: sea }, t0);
      let dof = 0;
      for (let d = 1; d < 6; d++) if (Math.abs(unramped[d]!) > Math.abs(unramped[dof]!)) dof = d;
      const excitationFactor = (all[dof]! - driftOnly[dof]!) / unramped[dof]!;
      expect(recorded).toBeCloseTo(waveRamp(t0, RAMP) ** 2, 12);
      expect(Math.abs(excitationFactor / Math.sqrt(recorded) - 1), `t0 = ${t0} s`).toBeLessThan(1e-3);
    }
  });

});

describe('CumminsModel excitation off the database grid', () => {
  it('warns once per model, at construction, when sea components lie beyond the database periods (excitation held there)', () => {
    const sea = irregularSea(jonswapSpectrum({ hs: 3, tp: 8 }), { count: 60, seed: 5, heading: Math.PI / 6 });
    const shortest = db.periods[0]!;
    expect(Array.from(sea.omega).some((w) => (2 * Math.PI) / w < shortest)).toBe(true);
    for (let k = 0; k < 2; k++) {
      const warnings: HydroWarning[] = [];
      const model = new CumminsModel({ database: db, mass, radiation, waves: sea, onWarning: (w) => warnings.push(w) });
      model.advance(5);
      // (the barge's damping is also negative at a few periods: cummins.negative-damping, checked elsewhere)
      const extrapolated = warnings.filter((w) => w.code !== 'cummins.negative-damping');
      expect(extrapolated.map((w) => w.code)).toEqual(['cummins.period-extrapolated']);
      expect(extrapolated[0]!.message).toMatch(/^CumminsModel: wave period [0-9.]+ s is shorter than the table's shortest period 3 s; the excitation at that period is used \(constant extrapolation\)/);
    }
  });
});
