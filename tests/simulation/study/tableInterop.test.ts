// The study table as other programs read it (issue 26): tools/study/read_table.py read our Parquet and CSV
// (tests/fixtures/study/ours.*, written by tools/study/write_tables.mjs from tools/study/fixtureTable.ts) with pandas,
// polars and DuckDB and recorded every value as float.hex(); this test holds those values against the table bit for
// bit, checks that today's writers still give the committed files byte for byte, and reads the files pandas wrote
// back with readStudyTable.
import { describe, expect, it } from 'vitest';
import { readFileSync } from 'node:fs';
import { resolve } from 'node:path';
import { readStudyTable, writeStudyCsv, writeStudyParquet } from '../../../src/index.js';
import { fixtureTable } from '../../../tools/study/fixtureTable.js';

const dir = resolve(import.meta.dirname, '../../fixtures/study');
const bytes = (name: string): Uint8Array => new Uint8Array(readFileSync(resolve(dir, name)));

interface Seen {
  dtype: string;
  values: (string | null)[];
}
const read = JSON.parse(readFileSync(resolve(dir, 'read-table.json'), 'utf8')) as {
  versions: Record<string, string>;
  worst_case: Record<string, number[][]>;
  other_spellings: Record<string, Record<string, string>>;
  files: Record<string, Record<string, Record<string, Seen>> & { metadata?: Record<string, unknown>; pyarrow_schema?: string[] }>;
};

/** Python's float.hex() text as a number (exact: the mantissa has 52 bits, the scaling is a power of two). */
function fromHex(text: string): number {
  if (text === 'nan') return NaN;
  if (text === 'inf') return Infinity;
  if (text === '-inf') return -Infinity;
  const m = /^(-)?0x([01])\.([0-9a-f]+)p([+-]\d+)$/.exec(text);
  if (!m) throw new Error(`not a float.hex(): ${text}`);
  const fraction = m[3]!.padEnd(13, '0');
  const mantissa = Number(m[2]) * 2 ** 52 + Number.parseInt(fraction, 16);
  const value = mantissa * 2 ** (Number(m[4]) - 52);
  return m[1] ? -value : value;
}

describe('the study table in pandas, polars and DuckDB (tools/study/read_table.py)', () => {
  const table = fixtureTable();

  it('today\'s writers give the committed ours.parquet and ours.csv byte for byte', () => {
    expect(Buffer.from(writeStudyParquet(table)).equals(Buffer.from(bytes('ours.parquet')))).toBe(true);
    expect(writeStudyCsv(table)).toBe(readFileSync(resolve(dir, 'ours.csv'), 'utf8'));
  });

  for (const file of ['ours.parquet', 'ours.csv']) {
    for (const reader of ['pandas', 'polars', 'duckdb']) {
      it(`${reader} reads ${file} to the table's names and numbers bit for bit (NaN, ±inf, -0, 5e-324 included)`, () => {
        const seen = read.files[file]![reader]!;
        expect(Object.keys(seen)).toEqual(table.columns.map((c) => c.name));
        table.columns.forEach((c, i) => {
          const values = seen[c.name]!.values;
          const data = table.data[i]!;
          expect(values).toHaveLength(table.rows);
          if (data instanceof Float64Array) {
            values.forEach((v, r) => expect(Object.is(fromHex(v!), data[r]), `${c.name} row ${r}: ${v} vs ${data[r]}`).toBe(true));
          } else expect(values).toEqual(data);
        });
      });
    }
  }

  it('pandas\' default CSV float parser is 1 ulp off on 0.1 + 0.2 (why docs/studies/table.md passes float_precision="round_trip")', () => {
    const heave = read.files['ours.csv']!.pandas_default_precision!['barge.heave max [m]']!.values;
    expect(fromHex(heave[0]!)).not.toBe(0.1 + 0.2);
    expect(fromHex(heave[0]!)).toBe(0.3);
  });

  it('JavaScript\'s Infinity is text to polars and a date to DuckDB, nan text to polars (why the CSV writes NaN, inf, -inf)', () => {
    expect(read.other_spellings).toEqual({ polars: { a: 'Int64', infinity: 'String', nan: 'String' }, duckdb: { a: 'BIGINT', infinity: 'DATE', nan: 'DOUBLE' } });
  });

  it('docs/studies/table.md names the versions the check ran with', () => {
    const doc = readFileSync(resolve(import.meta.dirname, '../../../docs/studies/table.md'), 'utf8');
    const v = read.versions;
    expect(doc).toContain(`pandas ${v.pandas}, pyarrow ${v.pyarrow}, polars ${v.polars} and DuckDB ${v.duckdb}`);
    expect(readFileSync(resolve(dir, 'README.md'), 'utf8')).toContain(`pandas ${v.pandas}, pyarrow ${v.pyarrow}, polars ${v.polars} and DuckDB ${v.duckdb}`);
  });

  it('pyarrow sees DOUBLE and STRING columns, not null, and our two key-value metadata entries', () => {
    const entry = read.files['ours.parquet']!;
    expect(entry.pyarrow_schema).toEqual(table.columns.map((c) => `${c.name}: ${c.type === 'number' ? 'double' : 'string'} not null`));
    expect(entry.metadata!['vessel-hydro.study']).toEqual(table.metadata);
    expect(entry.metadata!['vessel-hydro.columns']).toEqual(table.columns);
  });

  it('the docs\' worst-case snippets (pandas groupby, polars group_by, DuckDB GROUP BY) give min(go) over hull and heading', () => {
    const column = (name: string) => table.data[table.columns.findIndex((c) => c.name === name)] as Float64Array;
    const want: number[][] = [];
    for (const hs of [1.5, 2.5]) for (const tp of [8, 10]) {
      let go = 1;
      for (let r = 0; r < table.rows; r++) if (column('hs [m]')[r] === hs && column('tp [s]')[r] === tp) go = Math.min(go, column('go')[r]!);
      want.push([hs, tp, go]);
    }
    expect(want.map((w) => w[2])).toEqual([1, 1, 0, 0]);
    for (const reader of ['pandas', 'polars', 'duckdb']) expect(read.worst_case[reader], reader).toEqual(want);
  });

  for (const file of ['pandas.parquet', 'pandas.csv']) {
    it(`readStudyTable reads ${file} (written by pandas: int64 cell and seed, bool go) to the same roles and values`, async () => {
      const back = await readStudyTable(bytes(file), file);
      expect(back.rows).toBe(table.rows);
      expect(back.columns).toEqual(table.columns);
      expect(back.metadata).toBeUndefined();
      back.data.forEach((data, i) => {
        const want = table.data[i]!;
        if (want instanceof Float64Array) want.forEach((v, r) => expect(Object.is((data as Float64Array)[r], v), `${table.columns[i]!.name} row ${r}`).toBe(true));
        else expect(data).toEqual(want);
      });
    });
  }
});
