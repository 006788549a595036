/**
 * Catenary solver throughput (issue 4 acceptance: ≥ 500,000 warm-started solves/s, ≥ 100,000 cold solves/s).
 * Each bench iteration is one solve; ops/s = solves per second.
 */
import { bench, describe } from 'vitest';
import { CatenarySolution, solveCatenary } from '../src/mooring/catenary/solution.js';
import type { CatenaryInput } from '../src/mooring/catenary/input.js';

// A chain line of an FPSO in 250 m of water, touching down; the fairlead moves with a 12 s, 3 m surge and a
// 1 m heave sampled at 60 frames per second (the per-frame use of the 3-D lines).
const base: CatenaryInput = { horizontalSpan: 880, verticalSpan: 240, length: 1000, ea: 1.2e9, weight: 1100, seabedFriction: 0.5 };
const frames = 720;
const motion: CatenaryInput[] = Array.from({ length: frames }, (_, i) => {
  const t = i / 60;
  return { ...base, horizontalSpan: base.horizontalSpan + 3 * Math.sin((2 * Math.PI * t) / 12), verticalSpan: base.verticalSpan + Math.sin((2 * Math.PI * t) / 9) };
});

// Cold solves: a spread of configurations over all profiles that need Newton iterations.
const cold: CatenaryInput[] = [];
for (let i = 0; i < 64; i++) {
  const length = 600 + 10 * i;
  cold.push({ horizontalSpan: 0.6 * length + 4 * i, verticalSpan: 200 + i, length, ea: i % 4 === 0 ? Infinity : 1e8 * (1 + i), weight: 500 + 20 * i, seabedFriction: i % 3 === 0 ? 0.8 : 0 });
  cold.push({ horizontalSpan: 0.9 * length, verticalSpan: 0.43 * length, length, ea: 5e8, weight: 300 + 10 * i });
}

const solver = new CatenarySolution();
solver.solve(motion[0]!);
let frame = 0;
let next = 0;
let sink = 0;

describe('catenary', () => {
  bench('warm-started solve, per-frame fairlead motion (CatenarySolution.solve(input, true))', () => {
    frame = (frame + 1) % frames;
    sink += solver.solve(motion[frame]!, true).fairleadHorizontal;
  });

  bench('cold solve (solveCatenary, new solution object)', () => {
    next = (next + 1) % cold.length;
    sink += solveCatenary(cold[next]!).fairleadHorizontal;
  });

  bench('cold solve in place (CatenarySolution.solve(input))', () => {
    next = (next + 1) % cold.length;
    sink += solver.solve(cold[next]!).fairleadHorizontal;
  });
});

export { sink };
