// Imported hydrodynamics: parsing + coupled solve of the 12-DOF side-by-side case (target < 50 ms, i.e. > 20 ops/s)
// and the poses of 12 DOF at one instant (target < 2 µs, i.e. > 500 000 ops/s).
import { readFileSync } from 'node:fs';
import { bench, describe } from 'vitest';
import { blockDiagonal, parseWamit4, RaoTable, readWamit, RegularWaveResponse, solveRaos } from '../src/index.js';

const text = (ext: string): string => readFileSync(new URL(`../data/side-by-side/side-by-side.${ext}`, import.meta.url), 'utf8');
const files = { '1': text('1'), '3': text('3'), hst: text('hst') };
const json = JSON.parse(text('json')) as { bodies: { mass_matrix: number[][]; origin: number[] }[] };
const mass = blockDiagonal(json.bodies.map((b) => b.mass_matrix));
const db = readWamit(files);

describe('side-by-side (12 DOF, 27 periods × 3 headings)', () => {
  bench('parse .1 + .3 + .hst and solve all periods × headings', () => {
    solveRaos(readWamit(files), { mass });
  });
  bench('solve only (database already parsed)', () => {
    solveRaos(db, { mass });
  });
});

describe('poses of 12 DOF at one instant', () => {
  const table = new RaoTable(parseWamit4(text('4')), { bodyOrigins: json.bodies.map((b) => b.origin) });
  const wave = { amplitude: 1.5, omega: (2 * Math.PI) / 11.3, heading: (165 * Math.PI) / 180 };
  const out = new Float64Array(12);
  const response = new RegularWaveResponse(table, wave);
  let t = 0;
  bench('RegularWaveResponse.setWave + poseAt (interpolate ω and heading, then evaluate)', () => {
    t += 0.016;
    response.setWave(wave);
    response.poseAt(t, out);
  });
  bench('RegularWaveResponse.poseAt (table interpolated once per wave)', () => {
    t += 0.016;
    response.poseAt(t, out);
  });
});
