/**
 * Time-domain cost: one second of simulated time of the moored barge (8 catenary lines evaluated inside the
 * right-hand side, regular waves from the BEM .3 file, BEM coefficients at T = 10 s). Target: < 5 ms per
 * simulated second in Node, i.e. > 200 ops/s here.
 */
import { readFileSync } from 'node:fs';
import { bench, describe } from 'vitest';
import { readWamit } from '../src/io/wamit.js';
import { spreadMooring } from '../src/mooring/layouts.js';
import { MooringSystem } from '../src/mooring/system.js';
import { bargeCoefficients } from '../src/motion/fossen/bargeCoefficients.js';
import { FossenModel } from '../src/motion/fossen/model.js';
import { bemCoefficients, combineForces, earthFrameForces, regularWaveForcesFromDatabase } from '../src/motion/fossen/forces.js';

const lines = spreadMooring({
  lineCount: 8,
  fairleadRadius: 10,
  fairleadZ: -2,
  azimuthOffset: Math.PI / 8,
  anchorRadius: 400,
  depth: 60,
  length: 400,
  ea: 5.8e8,
  weight: 1076,
});
const dir = new URL('../data/barge/', import.meta.url);
const read = (name: string): string => readFileSync(new URL(name, dir), 'utf8');
const db = readWamit({ '1': read('barge.1'), '3': read('barge.3'), hst: read('barge.hst') }, { baseName: 'barge' });
const mass = (JSON.parse(read('barge.json')) as { bodies: { mass_matrix: number[][] }[] }).bodies[0]!.mass_matrix;

function bemModel(): FossenModel {
  const c = bemCoefficients(db, { mass, periodS: 10 });
  c.damping[3]![3]! += 2 * 0.05 * Math.sqrt(c.restoring[3]![3]! * (mass[3]![3]! + c.addedMass[3]![3]!));
  const waves = regularWaveForcesFromDatabase(db, { iPeriod: c.iPeriod, iHeading: 3, amplitude: 1, rampDuration: 30 });
  const system = new MooringSystem(lines);
  const model = new FossenModel({ ...c, coriolis: 'rigid-body', forces: combineForces(earthFrameForces(system.addLoads), waves) });
  model.setState({ pose: [0, 0, 0, 0, 0, 0] });
  model.advance(60);
  return model;
}

function geometryModel(): FossenModel {
  const c = bargeCoefficients({ length: 100, beam: 20, draft: 5, kg: 6, dampingRatios: [0, 0, 0.1, 0.1, 0.1, 0] });
  const system = new MooringSystem(lines);
  const model = new FossenModel({ ...c, forces: earthFrameForces(system.addLoads) });
  model.setState({ pose: [0.5, 0, 0.2, 0.05, 0.01, 0.02] });
  return model;
}

describe('FossenModel: 1 s of simulated time, moored barge with 8 lines', () => {
  const withWaves = bemModel();
  bench('BEM coefficients + regular waves + 8 catenary lines (advance(1))', () => {
    withWaves.advance(1);
  });
  const decay = geometryModel();
  bench('geometry coefficients, free decay + 8 catenary lines (advance(1))', () => {
    decay.advance(1);
  });
  const frames = bemModel();
  bench('same, driven frame by frame at 60 Hz (60 × advance(1/60))', () => {
    for (let k = 0; k < 60; k++) frames.advance(1 / 60);
  });
});
