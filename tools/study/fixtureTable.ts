// The results table of tests/fixtures/study/ (written by tools/study/write_tables.mjs, read by tools/study/read_table.py
// and by tests/simulation/study/tableInterop.test.ts): a 2 hulls × 2 Hs × 2 Tp × 1 heading grid whose names hold a
// comma and quotes and whose values hold the numbers a round trip loses first (NaN, ±∞, −0, subnormals, 0.1 + 0.2).
import type { StudyTable } from '../../src/simulation/study/table.js';

/** The values of the fixture's `barge.heave max [m]` column, one per cell. */
export const FIXTURE_HEAVE = [0.1 + 0.2, Number.NaN, Infinity, -Infinity, -0, 5e-324, 1.7976931348623157e308, 1 / 3];

/** The fixture table (8 cells, with study metadata). */
export function fixtureTable(): StudyTable {
  const hulls = ['FPSO, "A"', 'barge'];
  const hs = [1.5, 2.5];
  const tp = [8, 10];
  const rows = hulls.length * hs.length * tp.length;
  const cell = new Float64Array(rows);
  const hull: string[] = [];
  const hsColumn = new Float64Array(rows);
  const tpColumn = new Float64Array(rows);
  const heading = new Float64Array(rows).fill(180);
  const seed = new Float64Array(rows);
  const tension = new Float64Array(rows);
  const go = new Float64Array(rows);
  for (let r = 0; r < rows; r++) {
    cell[r] = r;
    hull.push(hulls[Math.floor(r / 4)]!);
    hsColumn[r] = hs[Math.floor(r / 2) % 2]!;
    tpColumn[r] = tp[r % 2]!;
    seed[r] = (2654435761 * (r + 1)) % 4294967296;
    tension[r] = 1.2e6 + 12345.678 * r;
    go[r] = r === 3 || r === 6 ? 0 : 1; // no go at (FPSO, 2.5 m, 10 s) and (barge, 2.5 m, 8 s)
  }
  return {
    columns: [
      { name: 'cell', role: 'axis', type: 'number' },
      { name: 'hull', role: 'axis', type: 'name' },
      { name: 'hs [m]', role: 'axis', type: 'number' },
      { name: 'tp [s]', role: 'axis', type: 'number' },
      { name: 'heading [deg]', role: 'axis', type: 'number' },
      { name: 'seed', role: 'axis', type: 'number' },
      { name: 'barge.heave max [m]', role: 'value', type: 'number' },
      { name: 'line 1 tension max [N]', role: 'value', type: 'number' },
      { name: 'go', role: 'go', type: 'number' },
    ],
    data: [cell, hull, hsColumn, tpColumn, heading, seed, Float64Array.from(FIXTURE_HEAVE), tension, go],
    rows,
    metadata: {
      name: 'fixture',
      kind: 'time-domain',
      seed: 7,
      digest: '0123456789abcdef',
      axes: [
        { name: 'hull', column: 'hull', unit: '', values: hulls },
        { name: 'hs', column: 'hs [m]', unit: 'm', values: hs },
        { name: 'tp', column: 'tp [s]', unit: 's', values: tp },
        { name: 'heading', column: 'heading [deg]', unit: 'deg', values: [180] },
      ],
    },
  };
}
