// Closed-form response of one hull (issue 2). Run: npx vitest bench --run bench/jensen.bench.ts
import { bench, describe } from 'vitest';
import { jensenMotions, prepareJensenHull, type JensenHullParams } from '../src/index.js';
import { jensenResponseInto } from '../src/motion/jensen/motions.js';

const params: JensenHullParams = { length: 120, beam: 19.2, draft: 6, blockCoefficient: 0.68, waterplaneCoefficient: 0.8, gmt: 1.6, speed: 6 };
const hull = prepareJensenHull(params);
const out = new Float64Array(6);
let i = 0;

describe('Jensen closed-form motions', () => {
  bench('jensenResponseInto (prepared hull, no allocation)', () => {
    i = (i + 1) % 360;
    jensenResponseInto(hull, 0.3 + (i % 40) * 0.02, (i * Math.PI) / 180, out, 0);
  });
  bench('jensenMotions (validates, prepares, returns objects)', () => {
    i = (i + 1) % 360;
    jensenMotions(params, { omega: 0.3 + (i % 40) * 0.02, heading: (i * Math.PI) / 180 });
  });
});
