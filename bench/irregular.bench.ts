/**
 * Irregular-sea hot paths (issue 6 targets): ocean grid 128 × 128 with 200 components < 8 ms per frame;
 * 12-DOF poses with 200 components < 20 µs per instant; a 20 × 20 × 12 operability table < 2 s.
 * Run: npx vitest bench --run bench/irregular.bench.ts
 */
import { readFileSync } from 'node:fs';
import { bench, describe } from 'vitest';
import {
  IrregularResponse,
  cos2sSpreading,
  dofChannel,
  irregularSea,
  jonswapSpectrum,
  operabilityTable,
  parseWamit4,
  pointMotionChannel,
  raoTableFromWamit4,
  transferFromRaoTable,
} from '../src/index.js';

const spectrum = jonswapSpectrum({ hs: 3, tp: 10, gamma: 3.3 });
const sea = irregularSea(spectrum, { count: 200, seed: 1, heading: Math.PI, spreading: cos2sSpreading(2) });

const grid = sea.createGridEvaluator({ x0: -320, y0: -320, dx: 5, dy: 5, nx: 128, ny: 128 });
const heights = new Float32Array(128 * 128);
let tGrid = 0;

const sideBySide = readFileSync(new URL('../data/side-by-side/side-by-side.4', import.meta.url), 'utf8');
const table12 = raoTableFromWamit4(parseWamit4(sideBySide, { fileName: 'side-by-side.4' }));
const transfer12 = transferFromRaoTable(table12);
const response12 = new IrregularResponse(sea, transfer12, { dofCount: 12 });
const poses = new Float64Array(12);
let tPose = 0;

const fpso = readFileSync(new URL('../data/fpso/fpso.4', import.meta.url), 'utf8');
const table6 = raoTableFromWamit4(parseWamit4(fpso, { fileName: 'fpso.4' }));
const transfer6 = transferFromRaoTable(table6);
const hsAxis = Array.from({ length: 20 }, (_, i) => 0.25 * (i + 1));
const tpAxis = Array.from({ length: 20 }, (_, i) => 4 + i);
const headingAxis = Array.from({ length: 12 }, (_, i) => (i * 30 * Math.PI) / 180);
const channels = [dofChannel(3, 6), dofChannel(4, 6), pointMotionChannel({ dofCount: 6, point: [150, 0, 30], derivative: 2, name: 'crane tip acc' })];
const criteria = [
  { name: 'roll', channel: 'roll', statistic: 'significantAmplitude' as const, limit: (2 * Math.PI) / 180 },
  { name: 'pitch', channel: 'pitch', statistic: 'significantAmplitude' as const, limit: (1 * Math.PI) / 180 },
  { name: 'crane', channel: 'crane tip acc', statistic: 'mostProbableMaximum' as const, limit: 1.5 },
];

describe('irregular sea', () => {
  bench('ocean grid 128×128, 200 components, one frame (target < 8 ms)', () => {
    tGrid += 1 / 60;
    grid.evaluate(tGrid, heights);
  });

  bench('12-DOF poses (side-by-side RAO table), 200 components, fixed-step clock (target < 20 µs)', () => {
    tPose += 0.05;
    response12.poseAt(tPose, poses);
  });

  bench('12-DOF poses at irregular instants (exact trigonometry every call)', () => {
    tPose += 0.05 + 1e-3 * Math.random();
    response12.poseAt(tPose, poses);
  });

  bench(
    'operability 20 Hs × 20 Tp × 12 headings, FPSO RAOs, 3 criteria (target < 2 s)',
    () => {
      operabilityTable({ transfer: transfer6, channels, criteria, hs: hsAxis, tp: tpAxis, headings: headingAxis });
    },
    { iterations: 5, time: 0 },
  );

  bench(
    'operability 20 × 20 × 12 with cos^2s spreading (15 directions)',
    () => {
      operabilityTable({ transfer: transfer6, channels, criteria, hs: hsAxis, tp: tpAxis, headings: headingAxis, spreading: cos2sSpreading(2) });
    },
    { iterations: 3, time: 0 },
  );
});
