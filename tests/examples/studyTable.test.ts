// The operations page's go / no-go table of a merged study file (examples/operations/studyTable.ts): the axes and
// their defaults, the reduction of the other axes to their worst case or to one chosen value, the limit criterion
// and the missing cells, each checked against a brute-force count over the rows of the table.
import { describe, expect, it } from 'vitest';
import { readStudyTable, writeStudyCsv, type StudyTable } from '../../src/index.js';
import { defaultAxes, goNoGoTable, limitColumns, missingCells, rowsGo, studyAxes, type GoCriterion } from '../../examples/operations/studyTable.js';

const HS = [1, 2, 3];
const TP = [8, 10];
const HEADINGS = [150, 180];
const REPLICATIONS = [1, 2];

/** heading, hs, tp, replication grid (heading slowest), with a tension that grows with Hs and Tp, and rows `drop` left out. */
function studyTable(drop: ReadonlySet<number> = new Set(), withGo = true): StudyTable {
  const rows: number[][] = [];
  let cell = 0;
  for (const heading of HEADINGS) for (const hs of HS) for (const tp of TP) for (const rep of REPLICATIONS) {
    const tension = 1e5 * hs * (1 + 0.1 * tp) + (heading === 150 ? 3e4 : 0) + 1e3 * rep;
    if (!drop.has(cell)) rows.push([cell, heading, hs, tp, rep, 1000 + cell, tension, tension < 3.8e5 ? 1 : 0]);
    cell++;
  }
  const col = (k: number) => Float64Array.from(rows, (r) => r[k]!);
  const columns: StudyTable['columns'] = [
    { name: 'cell', role: 'axis', type: 'number' },
    { name: 'heading [deg]', role: 'axis', type: 'number' },
    { name: 'hs [m]', role: 'axis', type: 'number' },
    { name: 'tp [s]', role: 'axis', type: 'number' },
    { name: 'replication', role: 'axis', type: 'number' },
    { name: 'seed', role: 'axis', type: 'number' },
    { name: 'hawser max [N]', role: 'value', type: 'number' },
    { name: 'go', role: 'go', type: 'number' },
  ];
  const count = withGo ? columns.length : columns.length - 1;
  return {
    columns: columns.slice(0, count),
    data: columns.slice(0, count).map((_, k) => col(k)),
    rows: rows.length,
    metadata: {
      name: 'ops',
      kind: 'time-domain',
      seed: 1,
      digest: 'ab',
      axes: [
        { name: 'heading', column: 'heading [deg]', unit: 'deg', values: HEADINGS },
        { name: 'hs', column: 'hs [m]', unit: 'm', values: HS },
        { name: 'tp', column: 'tp [s]', unit: 's', values: TP },
        { name: 'replication', column: 'replication', unit: '', values: REPLICATIONS },
      ],
    },
  };
}

/** Brute force: the state of (hs, tp) over the rows, heading held at `heading` or every heading, all replications. */
function expected(table: StudyTable, hs: number, tp: number, isGo: (r: number) => boolean, heading?: number): string {
  const value = (name: string, r: number) => (table.data[table.columns.findIndex((c) => c.name === name)] as Float64Array)[r]!;
  const headings = heading === undefined ? HEADINGS : [heading];
  const present = new Set<string>();
  let noGo = false;
  for (let r = 0; r < table.rows; r++) {
    if (value('hs [m]', r) !== hs || value('tp [s]', r) !== tp || !headings.includes(value('heading [deg]', r))) continue;
    present.add(`${value('heading [deg]', r)}/${value('replication', r)}`);
    if (!isGo(r)) noGo = true;
  }
  return noGo ? 'no-go' : present.size < headings.length * REPLICATIONS.length ? 'missing' : 'go';
}

describe('the go / no-go table of a study file', () => {
  it('finds the axes (not cell and seed) in the metadata\'s order and defaults to Hs rows × Tp columns', () => {
    const axes = studyAxes(studyTable());
    expect(axes.map((a) => [a.column, a.label, a.unit, a.values])).toEqual([
      ['heading [deg]', 'heading', 'deg', HEADINGS],
      ['hs [m]', 'hs', 'm', HS],
      ['tp [s]', 'tp', 's', TP],
      ['replication', 'replication', '', REPLICATIONS],
    ]);
    expect(defaultAxes(axes)).toEqual({ rows: 'hs [m]', columns: 'tp [s]' });
    expect(defaultAxes(axes.filter((a) => a.label !== 'hs' && a.label !== 'tp'))).toEqual({ rows: 'heading [deg]', columns: 'replication' });
    expect(defaultAxes(axes.slice(0, 1))).toEqual({ rows: 'heading [deg]', columns: null });
  });

  it('a CSV without metadata gives the same axes, values sorted, units from the brackets', async () => {
    const table = studyTable();
    const csv = await readStudyTable(new TextEncoder().encode(writeStudyCsv(table)), 'ops.csv');
    expect(studyAxes(csv).map((a) => [a.column, a.label, a.unit, a.values])).toEqual(studyAxes(table).map((a) => [a.column, withoutUnit(a.column), a.unit, a.values]));
  });

  it('reduces heading and replication to their worst case: go only when all four covered cells are go', () => {
    const table = studyTable();
    const axes = studyAxes(table);
    const go = rowsGo(table, { kind: 'go' });
    const t = goNoGoTable(table, axes, { rows: 'hs [m]', columns: 'tp [s]', criterion: { kind: 'go' } });
    expect([t.rowValues, t.columnValues]).toEqual([HS, TP]);
    const states = t.cells.map((row) => row.map((c) => c.state));
    expect(states).toEqual(HS.map((hs) => TP.map((tp) => expected(table, hs, tp, (r) => go[r] === 1))));
    expect(states.flat()).toContain('go');
    expect(states.flat()).toContain('no-go');
    expect(t.cells.flat().every((c) => c.covered === 4 && c.present === 4 && Number.isNaN(c.worst))).toBe(true);
  });

  it('holds heading at a chosen value: only that heading\'s cells count', () => {
    const table = studyTable();
    const go = rowsGo(table, { kind: 'go' });
    for (const heading of HEADINGS) {
      const t = goNoGoTable(table, studyAxes(table), { rows: 'hs [m]', columns: 'tp [s]', fixed: { 'heading [deg]': heading }, criterion: { kind: 'go' } });
      expect(t.cells.map((row) => row.map((c) => c.state))).toEqual(HS.map((hs) => TP.map((tp) => expected(table, hs, tp, (r) => go[r] === 1, heading))));
      expect(t.cells[0]![0]!.covered).toBe(2);
    }
    // 180° is calmer than 150° here: holding it gives at least as many go cells as the worst case.
    const count = (fixed: Record<string, number>) => goNoGoTable(table, studyAxes(table), { rows: 'hs [m]', columns: 'tp [s]', fixed, criterion: { kind: 'go' } }).cells.flat().filter((c) => c.state === 'go').length;
    expect(count({ 'heading [deg]': 180 })).toBeGreaterThan(count({}));
  });

  it('without a go column: go = value ≤ limit, the worst (largest) value shown, NaN no go', () => {
    const table = studyTable(new Set(), false);
    expect(() => rowsGo(table, { kind: 'go' })).toThrow(/no go column/);
    expect(limitColumns(table)).toEqual(['hawser max [N]']);
    const values = table.data[6] as Float64Array;
    values[5] = NaN;
    const criterion: GoCriterion = { kind: 'limit', column: 'hawser max [N]', limit: 2.5e5 };
    const t = goNoGoTable(table, studyAxes(table), { rows: 'tp [s]', columns: 'hs [m]', criterion });
    expect(t.cells.map((row) => row.map((c) => c.state))).toEqual(TP.map((tp) => HS.map((hs) => expected(table, hs, tp, (r) => values[r]! <= 2.5e5))));
    TP.forEach((tp, i) => HS.forEach((hs, j) => {
      const covered = Array.from(values).filter((_, r) => (table.data[2] as Float64Array)[r] === hs && (table.data[3] as Float64Array)[r] === tp);
      const worst = covered.some(Number.isNaN) ? NaN : Math.max(...covered);
      expect(Object.is(t.cells[i]![j]!.worst, worst)).toBe(true);
    }));
    expect(Number.isNaN(t.cells[TP.indexOf(8)]![HS.indexOf(2)]!.worst)).toBe(true); // row 5: heading 150, hs 2, tp 8, replication 2
  });

  it('an incomplete file: the missing cells are counted and named, and a cell that lacks one is missing unless one is no go', () => {
    const drop = new Set([0, 19, 23]); // (heading, hs, tp, replication) = (150, 1, 8, 1), (180, 2, 10, 2), (180, 3, 10, 2)
    const table = studyTable(drop);
    const axes = studyAxes(table);
    expect(missingCells(table, axes)).toEqual({ total: 24, missing: 3, examples: ['heading 150 deg, hs 1 m, tp 8 s, replication 1', 'heading 180 deg, hs 2 m, tp 10 s, replication 2', 'heading 180 deg, hs 3 m, tp 10 s, replication 2'] });
    const go = rowsGo(table, { kind: 'go' });
    const t = goNoGoTable(table, axes, { rows: 'hs [m]', columns: 'tp [s]', criterion: { kind: 'go' } });
    expect(t.cells.map((row) => row.map((c) => c.state))).toEqual(HS.map((hs) => TP.map((tp) => expected(table, hs, tp, (r) => go[r] === 1))));
    expect(t.cells[0]![0]).toMatchObject({ state: 'missing', present: 3, covered: 4 }); // hs 1, tp 8: the rest is go
    expect(t.cells[2]![1]).toMatchObject({ state: 'no-go', present: 3 }); // hs 3, tp 10: no go whatever the missing one
  });

  it('one axis gives a single column; two equal axes are refused', () => {
    const table = studyTable();
    const axes = studyAxes(table);
    const t = goNoGoTable(table, axes, { rows: 'hs [m]', columns: null, criterion: { kind: 'go' } });
    expect(t.cells.map((row) => row.length)).toEqual([1, 1, 1]);
    expect(t.cells.map((row) => row[0]!.covered)).toEqual([8, 8, 8]);
    expect(() => goNoGoTable(table, axes, { rows: 'hs [m]', columns: 'hs [m]', criterion: { kind: 'go' } })).toThrow(/two different axes/);
  });
});

function withoutUnit(name: string): string {
  return name.replace(/\s*\[[^\]]*\]$/, '');
}
