// Fleet of 1,000 closed-form vessels (issue 2): one frame of poses (target < 0.2 ms) and a full
// recompute of all responses after a wave change (target < 5 ms). Run: npx vitest bench --run bench/fleet.bench.ts
import { bench, describe } from 'vitest';
import { JensenFleet, RegularWave, type FleetVessel } from '../src/index.js';

const N = 1000;
const vessels: FleetVessel[] = [];
for (let i = 0; i < N; i++) {
  const s = 0.6 + (i % 17) / 20;
  vessels.push({
    x: (i % 40) * 150,
    y: Math.floor(i / 40) * 80,
    heading: (i * 0.37) % (2 * Math.PI),
    speed: (i % 9) * 0.8,
    hull: { length: 100 * s, beam: 17 * s, draft: 6 * s, blockCoefficient: 0.7, waterplaneCoefficient: 0.8, gmt: 1.4 * s },
  });
}
const waves = [8, 10, 12, 14].map((period) => new RegularWave({ amplitude: 1.5, period, heading: 2.5 }));
const fleet = new JensenFleet(vessels, waves[0]!);
let t = 0;
let w = 0;

describe(`JensenFleet, ${N} vessels`, () => {
  bench('advance(1/60): one frame of poses', () => {
    t += 1 / 60;
    fleet.advance(1 / 60);
  });
  bench('setWave: recompute all responses', () => {
    w = (w + 1) % waves.length;
    fleet.setWave(waves[w]!);
  });
});
