/**
 * Cost of the nonlinear couplings and drift inside a time-domain right-hand side (issue 15): one evaluation of the
 * FPSO + Suezmax couplings (16 catenary lines, 4 nylon hawsers with a load–elongation table, 4 pneumatic fenders)
 * at a moving 12-DOF pose, and one evaluation of Newman's slow-drift force of a 200-component sea. A 3 h run at
 * Δt = 0.05 s with RK4 makes 864,000 such evaluations, so 200× faster than real time leaves about 60 µs per
 * evaluation for the whole right-hand side.
 */
import { readFileSync } from 'node:fs';
import { bench, describe } from 'vitest';
import { couplingLoads } from '../src/mooring/couplings.js';
import { Fender, Hawser } from '../src/mooring/hawser.js';
import { spreadMooring } from '../src/mooring/layouts.js';
import { MooringSystem } from '../src/mooring/system.js';
import { fenderLoadDeflection, PNEUMATIC_FENDER_CURVE, ROPE_CURVES, ropeLoadElongation } from '../src/mooring/linkTables.js';
import { readWamit } from '../src/io/wamit.js';
import { DriftLoads } from '../src/hydro/drift.js';
import { irregularSea } from '../src/environment/irregular.js';
import { jonswapSpectrum } from '../src/environment/spectra.js';

const placement = [0, 0, 0, 0, 0, 0, 0, -56, 0, 0, 0, 0];
const rope = ropeLoadElongation(ROPE_CURVES.nylon, { breakingLoad: 3e6, length: 40 });
const fender = fenderLoadDeflection(PNEUMATIC_FENDER_CURVE, { diameter: 3.3, ratedReaction: 2e6 });
const links = [
  ...[-90, -40, 40, 90].map((x) => new Hawser({ pointA: [x, -28, 10], pointB: [0.85 * x, 24, 8], loadElongation: rope, pretension: 1e5, referencePoses: placement })),
  ...[-60, -20, 20, 60].map((x) => new Fender({ pointA: [x, -27, 0], pointB: [x, 23, 0], loadDeflection: fender, freeLength: 4 })),
];
const spread = (count: number, radius: number) => spreadMooring({ lineCount: count, fairleadRadius: radius, fairleadZ: -8, anchorRadius: 900, depth: 250, length: 950, ea: 1.2e9, weight: 1100, azimuthOffset: Math.PI / count });
const couplings = couplingLoads({ bodyCount: 2, links, mooring: [{ body: 0, system: new MooringSystem(spread(12, 40)) }, { body: 1, system: new MooringSystem(spread(4, 35)) }] });
const pose = Float64Array.from(placement);
const velocity = new Float64Array(12);
const out = new Float64Array(12);
let step = 0;

const data = (ext: string): string => readFileSync(new URL(`../data/barge/barge.${ext}`, import.meta.url), 'utf8');
const db = readWamit({ '1': data('1'), '3': data('3'), '8': data('8') });
const drift = new DriftLoads({ database: db, sea: irregularSea(jonswapSpectrum({ hs: 3, tp: 10 }), { count: 200, seed: 1 }) });
const out6 = new Float64Array(6);

describe('issue 15 couplings and drift (per right-hand-side evaluation)', () => {
  bench('CouplingLoads.addLoads: 16 lines, 4 table hawsers, 4 table fenders, 12 DOF', () => {
    const t = 0.0125 * step++;
    pose[0] = 2 * Math.sin(0.05 * t);
    pose[6] = 1.5 * Math.sin(0.05 * t + 1);
    pose[7] = -56 + 0.5 * Math.sin(0.1 * t);
    pose[11] = 0.01 * Math.sin(0.07 * t);
    out.fill(0);
    couplings.addLoads(t, pose, velocity, out);
  });
  bench('DriftLoads.addLoads: Newman slow drift, 200 components', () => {
    out6.fill(0);
    drift.addLoads(0.0125 * step++, out6, out6, out6);
  });
});
