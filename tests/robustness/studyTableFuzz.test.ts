// Corrupted study results tables (issue 26): seeded edits of a CSV (hostile cells, dropped or extra cells, stray
// quotes, cut or swapped lines) and of a Parquet file (flipped bytes, cuts, spliced ranges). Every case either reads
// to a well-formed table (each column as long as the table, of its type; go cells 0, 1 or NaN) or is refused with a
// `study.bad-table` error that names the file (and, for CSV, the line it gives starts the message).
import { describe, expect, it } from 'vitest';
import { readStudyTable, VesselHydroError, writeStudyCsv, writeStudyParquet, type StudyTable } from '../../src/index.js';
import { fixtureTable } from '../../tools/study/fixtureTable.js';
import { hostileCells, seeded } from '../helpers/fuzz.js';

function expectWellFormed(table: StudyTable): void {
  expect(table.data).toHaveLength(table.columns.length);
  table.columns.forEach((c, i) => {
    const data = table.data[i]!;
    expect(data).toHaveLength(table.rows);
    if (c.type === 'number') expect(data).toBeInstanceOf(Float64Array);
    else expect((data as string[]).every((s) => typeof s === 'string')).toBe(true);
    if (c.role === 'go') for (const v of data as Float64Array) expect(v === 0 || v === 1 || Number.isNaN(v)).toBe(true);
  });
  expect(new Set(table.columns.map((c) => c.name)).size).toBe(table.columns.length);
}

/** Reads `bytes`; returns 'read' or 'refused', failing the test on anything but a table or a coded error. */
async function outcome(bytes: Uint8Array, fileName: string): Promise<'read' | 'refused'> {
  try {
    expectWellFormed(await readStudyTable(bytes, fileName));
    return 'read';
  } catch (error) {
    expect(error).toBeInstanceOf(VesselHydroError);
    const e = error as VesselHydroError;
    expect(e.code).toBe('study.bad-table');
    expect(e.fileName).toBe(fileName);
    expect(e.message.startsWith(e.line === undefined ? `${fileName}` : `${fileName}, line ${e.line}`)).toBe(true);
    if (e.line !== undefined) expect(Number.isInteger(e.line) && e.line >= 1).toBe(true);
    return 'refused';
  }
}

function mutateCsv(lines: string[], pick: (n: number) => number): string {
  const out = [...lines];
  for (let e = 1 + pick(3); e > 0; e--) {
    const at = pick(out.length);
    const cells = out[at]!.split(',');
    switch (pick(7)) {
      case 0: case 1: out[at] = hostileCells(cells, pick).join(','); break;
      case 2: out[at] = pick(2) === 0 ? cells.slice(1).join(',') : `${out[at]},1`; break;
      case 3: { const k = pick(out[at]!.length + 1); out[at] = `${out[at]!.slice(0, k)}"${out[at]!.slice(k)}`; break; }
      case 4: { const other = pick(out.length); [out[at], out[other]] = [out[other]!, out[at]!]; break; }
      case 5: return out.join('\n').slice(0, pick(out.join('\n').length));
      default: out.splice(at, 1); break;
    }
  }
  return out.join('\n');
}

function mutateBytes(bytes: Uint8Array, pick: (n: number) => number): Uint8Array {
  let out = Uint8Array.from(bytes);
  for (let e = 1 + pick(3); e > 0; e--) {
    switch (pick(4)) {
      case 0: case 1: out[pick(out.length)] = pick(256); break;
      case 2: out = out.subarray(0, 4 + pick(out.length - 4)); break;
      default: { const from = pick(out.length); const to = pick(out.length); out.copyWithin(from, to, Math.min(out.length, to + 1 + pick(16))); break; }
    }
  }
  return out;
}

describe('readStudyTable on corrupted files', () => {
  it('400 seeded CSV cases: a well-formed table or a study.bad-table error with file and line', async () => {
    const pick = seeded(2611);
    const lines = writeStudyCsv(fixtureTable()).split('\n');
    const counts = { read: 0, refused: 0 };
    const started = performance.now();
    for (let k = 0; k < 400; k++) counts[await outcome(new TextEncoder().encode(mutateCsv(lines, pick)), 'fuzz.csv')]++;
    expect(performance.now() - started).toBeLessThan(10_000);
    expect(counts.read).toBeGreaterThan(20);
    expect(counts.refused).toBeGreaterThan(20);
  });

  it('400 seeded Parquet cases: a well-formed table or a study.bad-table error naming the file', async () => {
    const pick = seeded(2612);
    const bytes = writeStudyParquet(fixtureTable());
    const counts = { read: 0, refused: 0 };
    const started = performance.now();
    for (let k = 0; k < 400; k++) counts[await outcome(mutateBytes(bytes, pick), 'fuzz.parquet')]++;
    expect(performance.now() - started).toBeLessThan(10_000);
    expect(counts.refused).toBeGreaterThan(100);
  });
});
