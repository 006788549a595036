// The cell files of a study run (cli/studyStore.ts): a cell's values read back bit for bit (NaN, ±∞, −0, the
// smallest subnormal, names), its payload checked by size and digest; files that do not belong (another study's
// digest, another cell's, a missing or altered payload, missing columns) are refused with the reason; a folder of
// another study is refused; set-aside keeps the corrupt file.
import { afterAll, describe, expect, it } from 'vitest';
import { mkdtempSync, readdirSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { parseStudy, studyCell, VesselHydroError, type StudyColumn, type StudyKind } from '../../src/index.js';
import { CellStore, readStoredStudy } from '../../cli/studyStore.js';

const kind: StudyKind<null> = {
  name: 'k',
  axes: { x: { description: 'x', unit: 'm', type: 'number' } },
  check: () => undefined,
  columns: () => [],
  load: () => Promise.resolve(null),
  run: () => ({ values: {} }),
};
const study = parseStudy('kind: k\naxes: { x: [1, 2, 3] }\n', { fileName: 'a/s.yaml', kinds: { k: kind } });
const columns: StudyColumn[] = [
  { name: 'a [m]', role: 'value', type: 'number' },
  { name: 'b', role: 'value', type: 'name' },
  { name: 'go', role: 'go', type: 'number' },
];
const dirs: string[] = [];
function store(s = study): CellStore {
  const dir = mkdtempSync(join(tmpdir(), 'vh-store-'));
  dirs.push(dir);
  const st = new CellStore(dir, s, 3);
  st.open();
  return st;
}
afterAll(() => dirs.forEach((d) => rmSync(d, { recursive: true, force: true })));

describe('CellStore', () => {
  it('reads a cell back bit for bit, payload included', () => {
    const st = store();
    const cell = studyCell(study, 1);
    for (const a of [Number.NaN, Infinity, -Infinity, -0, 5e-324, 0.1 + 0.2, -1.7976931348623157e308]) {
      const payload = new Uint8Array([1, 2, 3, 250]);
      st.write({ cell, columns, output: { values: { 'a [m]': a, b: 'x, "y"', go: 1 }, payload }, elapsedMs: 3, shard: '0/1', host: 'h' });
      const back = st.read(1, cell);
      if ('problem' in back) throw new Error(back.problem);
      expect(Object.is(back.output.values['a [m]'], a)).toBe(true);
      expect(back.output.values['b']).toBe('x, "y"');
      expect([...back.output.payload!]).toEqual([...payload]);
      expect(back.columns).toEqual(columns);
    }
    expect(st.read(0, studyCell(study, 0))).toEqual({ problem: 'missing' });
  });

  it.each([
    ['another study\'s cell', (t: string) => t.replace(/"digest":"[0-9a-f]+"/, '"digest":"0000000000000000"'), /another study's cell/],
    ['another cell\'s file', (t: string) => t.replace('"index":1', '"index":2'), /not the cell's/],
    ['a missing column value', (t: string) => t.replace('"go":1', '"gone":1'), /no value for "go"/],
    ['a text where a number belongs', (t: string) => t.replace(/"a \[m\]":[^,]+/, '"a [m]":"big"'), /column "a \[m\]" is not a number/],
    ['a truncated file', (t: string) => t.slice(0, t.length / 2), /not valid JSON/],
  ])('refuses %s', (_what, edit, reason) => {
    const st = store();
    const cell = studyCell(study, 1);
    st.write({ cell, columns, output: { values: { 'a [m]': 1, b: 'n', go: 1 } }, elapsedMs: 1, shard: '0/1', host: 'h' });
    const path = join(st.cellsDir, st.fileName(1));
    writeFileSync(path, edit(readFileSync(path, 'utf8')));
    const r = st.read(1, cell);
    expect('problem' in r && r.problem).toMatch(reason);
    const aside = st.setAside(1);
    expect(readdirSync(st.cellsDir)).toContain(aside.replace(/^.*[\\/]/, ''));
    expect(st.read(1, cell)).toEqual({ problem: 'missing' });
  });

  it('refuses a payload that is missing or altered', () => {
    const st = store();
    const cell = studyCell(study, 2);
    st.write({ cell, columns, output: { values: { 'a [m]': 1, b: 'n', go: 0 }, payload: new Uint8Array(64).fill(7) }, elapsedMs: 1, shard: '0/1', host: 'h' });
    const bin = join(st.cellsDir, st.fileName(2).replace('.json', '.bin'));
    const bytes = readFileSync(bin);
    bytes[10] = 8;
    writeFileSync(bin, bytes);
    expect(st.read(2, cell)).toEqual({ problem: 'its payload file does not match it (size or digest)' });
    rmSync(bin);
    expect(st.read(2, cell)).toEqual({ problem: 'its payload file is missing' });
  });

  it('keeps a folder to one study', () => {
    const st = store();
    const other = parseStudy('kind: k\nseed: 2\naxes: { x: [1, 2, 3] }\n', { fileName: 'b/t.yaml', kinds: { k: kind } });
    expect(() => new CellStore(st.dir, other, 3).open()).toThrow(VesselHydroError);
    expect(readStoredStudy(st.dir).study.digest).toBe(study.digest);
    expect(readStoredStudy(st.dir).study.fileName).toBe('s.yaml');
    new CellStore(st.dir, study, 3).open();
  });
});
