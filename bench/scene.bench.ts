// Per-frame cost of the scene layer: SceneSync moving 100 bodies, a 128 × 128 ocean redrawn from a regular
// wave, 12 catenary lines rewritten in place, and a scenario step of a closed-form model.
import { bench, describe } from 'vitest';
import { Group } from 'three';
import { SceneSync } from '../src/three/sync.js';
import { OceanSurface } from '../src/three/ocean.js';
import { CatenaryLineObject } from '../src/three/lines.js';
import { HullGeometry } from '../src/three/hull.js';
import { Scenario } from '../src/simulation/scenario.js';
import { ClosedFormModel } from '../src/motion/model.js';

const N = 100;
const sync = new SceneSync();
for (let i = 0; i < N; i++) sync.addBody(new Group());
const poses = new Float64Array(6 * N).map((_, i) => Math.sin(i));
const ocean = new OceanSurface((x, y, t) => 1.5 * Math.cos(0.8 * t - 0.065 * (0.7 * x + 0.71 * y)), { size: 400, segments: 128 });
const lines = Array.from({ length: 12 }, () => new CatenaryLineObject(48));
const points = new Float64Array(3 * 48).map((_, i) => i * 0.5);
class Bobbing extends ClosedFormModel {
  readonly bodyCount = N;
  readonly pose = new Float64Array(6 * N);
  constructor() {
    super('Bobbing');
  }
  poseAt(t: number, out: Float64Array): Float64Array {
    for (let i = 0; i < N; i++) out[6 * i + 2] = Math.cos(0.8 * t + i);
    return out;
  }
}
const model = new Bobbing();
const scenario = new Scenario({ bodies: Array.from({ length: N }, (_, i) => ({ name: `v${i}` })), model, clock: { fixedStep: 1 / 120 } });
let t = 0;
const wigley = {
  attributes: { LOA: 100, BOA: 10, Depth: 8 },
  halfBreadths: {
    waterlines: Array.from({ length: 11 }, (_, i) => i / 10),
    stations: Array.from({ length: 21 }, (_, j) => j / 20),
    table: Array.from({ length: 11 }, (_, i) => Array.from({ length: 21 }, (_, j) => (1 - (2 * j / 20 - 1) ** 2) * (1 - (1 - i / 10) ** 2))),
  },
};

describe('scene layer, per frame', () => {
  bench('SceneSync.update, 100 bodies', () => {
    sync.update({ time: (t += 1 / 60), poses });
  });
  bench('OceanSurface.update, 129 × 129 vertices', () => {
    ocean.update((t += 1 / 60));
  });
  bench('CatenaryLineObject.setPoints, 12 lines × 48 points', () => {
    for (const l of lines) l.setPoints(points);
  });
  bench('Scenario.update (1/60 s wall, 100 closed-form bodies)', () => {
    scenario.update(1 / 60);
  });
});

describe('scene layer, on rebuild', () => {
  bench('HullGeometry, 21 stations × 11 waterlines', () => {
    new HullGeometry(wigley, { draft: 5 }).dispose();
  });
});
