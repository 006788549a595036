// The study results table's writers and reader (issue 26): CSV and Parquet round trips are bit exact (NaN, ±∞, −0,
// subnormals, names with commas, quotes and line breaks, 0 rows), Parquet bytes are deterministic, the roles come
// back from the metadata or from the column order, and bad files are `study.bad-table` errors naming the file and
// the line or column.
import { describe, expect, it } from 'vitest';
import { readStudyTable, studyColumnRoles, VesselHydroError, writeStudyCsv, writeStudyParquet, type StudyTable } from '../../../src/index.js';
import { parseStudyCsvNumber } from '../../../src/simulation/study/tableRead.js';
import { studyCsvNumber } from '../../../src/simulation/study/table.js';
import { fixtureTable } from '../../../tools/study/fixtureTable.js';

const text = (s: string): Uint8Array => new TextEncoder().encode(s);

/** Every column's name, role, type and every value the same, numbers compared with Object.is (−0 ≠ 0, NaN = NaN). */
function expectSameTable(back: StudyTable, want: StudyTable): void {
  expect(back.rows).toBe(want.rows);
  expect(back.columns).toEqual(want.columns);
  want.data.forEach((data, i) => {
    const got = back.data[i]!;
    if (data instanceof Float64Array) {
      expect(got).toBeInstanceOf(Float64Array);
      data.forEach((v, r) => expect(Object.is((got as Float64Array)[r], v), `${want.columns[i]!.name} row ${r}: ${(got as Float64Array)[r]} vs ${v}`).toBe(true));
    } else expect(got).toEqual(data);
  });
}

/** A table of awkward values: names with commas, quotes, line breaks, outer spaces, a number-looking name, '' and unicode. */
function awkwardTable(): StudyTable {
  const names = ['a,b', 'say "hi"', 'two\nlines', ' spaced ', '1', '', 'Ø ≤ ∞', 'crlf\r\nx'];
  const rows = names.length;
  const values = [Number.MIN_VALUE, -Number.MAX_VALUE, 0.1 + 0.2, -0, NaN, Infinity, -Infinity, 123456789.12345679];
  return {
    columns: [
      { name: 'cell', role: 'axis', type: 'number' },
      { name: 'hull, "name"', role: 'axis', type: 'name' },
      { name: 'seed', role: 'axis', type: 'number' },
      { name: 'x [m]', role: 'value', type: 'number' },
      { name: 'label', role: 'value', type: 'name' },
      { name: 'go', role: 'go', type: 'number' },
    ],
    data: [Float64Array.from(names, (_, i) => i), names, Float64Array.from(names, (_, i) => 4294967295 - i), Float64Array.from(values), names.map((n) => `${n}!`), Float64Array.from(names, (_, i) => (i % 3 === 0 ? NaN : i % 2))],
    rows,
  };
}

async function thrown(bytes: Uint8Array, fileName: string): Promise<VesselHydroError> {
  try {
    await readStudyTable(bytes, fileName);
  } catch (e) {
    expect(e).toBeInstanceOf(VesselHydroError);
    const error = e as VesselHydroError;
    expect(error.code).toBe('study.bad-table');
    expect(error.fileName).toBe(fileName);
    expect(error.message.startsWith(fileName)).toBe(true);
    return error;
  }
  throw new Error(`${fileName} was read`);
}

describe('CSV numbers', () => {
  it('are written in the shortest round-trip form and read back bit for bit, −0, NaN and ±inf included', () => {
    for (const x of [0, -0, 1, -1.5, 0.1 + 0.2, 1 / 3, 5e-324, 2.2250738585072014e-308, 1.7976931348623157e308, 4294967295, 1e21, 1e-7, NaN, Infinity, -Infinity]) {
      expect(Object.is(parseStudyCsvNumber(studyCsvNumber(x)), x), String(x)).toBe(true);
    }
    expect([studyCsvNumber(-0), studyCsvNumber(NaN), studyCsvNumber(Infinity), studyCsvNumber(-Infinity), studyCsvNumber(0.1 + 0.2)]).toEqual(['-0', 'NaN', 'inf', '-inf', '0.30000000000000004']);
  });

  it('read the spellings pandas, polars and spreadsheets write, and refuse words', () => {
    expect(['', 'nan', 'NaN', '-nan', 'inf', '+Inf', '-Infinity', ' 2.5 ', '1E3', '.5', '5.', 'true', 'False'].map(parseStudyCsvNumber)).toEqual([NaN, NaN, NaN, NaN, Infinity, Infinity, -Infinity, 2.5, 1000, 0.5, 5, 1, 0]);
    for (const word of ['abc', '1.0.0', '0x10', '1,5', '--1', 'e5', '1e', 'Infinityx']) expect(parseStudyCsvNumber(word), word).toBeUndefined();
  });
});

describe('writeStudyCsv / writeStudyParquet → readStudyTable', () => {
  it('the CSV round trip of awkward names and numbers is exact, roles from the column order (up to seed)', async () => {
    const table = awkwardTable();
    const csv = writeStudyCsv(table);
    expect(csv.split('\n')[0]).toBe('cell,"hull, ""name""",seed,x [m],label,go');
    expectSameTable(await readStudyTable(text(csv), 'awkward.csv'), table);
  });

  it('a CSV saved with CRLF line ends and a byte-order mark (a spreadsheet) reads the same; Parquet is found by its magic, not its name', async () => {
    const table = fixtureTable();
    const { metadata: _, ...plain } = table;
    const crlf = `\ufeff${writeStudyCsv(table).replace(/\n/g, '\r\n')}`;
    expectSameTable(await readStudyTable(text(crlf), 'excel.csv'), plain);
    const e = await thrown(text(crlf.replace('"barge",2.5,10', '"barge",2.5')), 'excel.csv');
    expect(e.line).toBe(9);
    const named = await readStudyTable(writeStudyParquet(table), 'results.csv');
    expect(named.metadata).toEqual(table.metadata);
  });

  it('the Parquet round trip is exact, with roles and study metadata from the key-value metadata', async () => {
    for (const table of [awkwardTable(), fixtureTable()]) {
      const back = await readStudyTable(writeStudyParquet(table), 'table.parquet');
      expectSameTable(back, table);
      expect(back.metadata).toEqual(table.metadata);
    }
  });

  it('Parquet keeps roles the column order would not give (no seed column, a value before an axis)', async () => {
    const table: StudyTable = {
      columns: [
        { name: 'max [N]', role: 'value', type: 'number' },
        { name: 'hs [m]', role: 'axis', type: 'number' },
      ],
      data: [new Float64Array([3, 4]), new Float64Array([1, 1])],
      rows: 2,
    };
    expectSameTable(await readStudyTable(writeStudyParquet(table), 'odd.parquet'), table);
    expect((await readStudyTable(text(writeStudyCsv(table)), 'odd.csv')).columns.map((c) => c.role)).toEqual(['axis', 'value']);
  });

  it('a table of 0 rows round-trips (Parquet exactly; CSV keeps the names and roles, its columns become numbers)', async () => {
    const table = fixtureTable();
    const empty: StudyTable = { ...table, rows: 0, data: table.data.map((d) => (d instanceof Float64Array ? new Float64Array(0) : [])) };
    const back = await readStudyTable(writeStudyParquet(empty), 'empty.parquet');
    expectSameTable(back, empty);
    const csv = await readStudyTable(text(writeStudyCsv(empty)), 'empty.csv');
    expect(csv.rows).toBe(0);
    expect(csv.columns.map((c) => [c.name, c.role])).toEqual(table.columns.map((c) => [c.name, c.role]));
    expect(csv.columns.every((c) => c.type === 'number')).toBe(true);
  });

  it('Parquet bytes are deterministic: the same table, rebuilt, gives the same file', () => {
    const a = writeStudyParquet(fixtureTable());
    const rebuilt = fixtureTable();
    const m = rebuilt.metadata!;
    rebuilt.metadata = { axes: m.axes, digest: m.digest, seed: m.seed, kind: m.kind, name: m.name }; // other key order
    expect(Buffer.from(writeStudyParquet(rebuilt)).equals(Buffer.from(a))).toBe(true);
    rebuilt.data[6] = Float64Array.from(rebuilt.data[6] as Float64Array, (v, r) => (r === 7 ? v + 1 : v));
    expect(Buffer.from(writeStudyParquet(rebuilt)).equals(Buffer.from(a))).toBe(false);
  });

  it('the writers refuse a malformed table with a study.bad-table error naming the column', () => {
    const table = fixtureTable();
    const cases: [StudyTable, string][] = [
      [{ ...table, data: table.data.slice(1) }, 'data'],
      [{ ...table, rows: 9 }, 'columns[0]'],
      [{ ...table, columns: table.columns.map((c, i) => (i === 2 ? { ...c, name: 'cell' } : c)) }, 'columns[2]'],
      [{ ...table, columns: table.columns.map((c, i) => (i === 1 ? { ...c, type: 'number' as const } : c)) }, 'columns[1]'],
      [{ ...table, columns: table.columns.map((c, i) => (i === 0 ? { ...c, name: '' } : c)) }, 'columns[0]'],
    ];
    for (const [bad, field] of cases) {
      for (const write of [writeStudyCsv, writeStudyParquet]) {
        expect(() => write(bad)).toThrow(expect.objectContaining({ code: 'study.bad-table', field }));
      }
    }
  });
});

describe('roles without metadata', () => {
  it('a foreign table without seed: the shortest leading run of columns that tells the rows apart is the axes', async () => {
    const csv = 'heading [deg],Hs [m],Tp [s],max hawser tension [kN],over allowed\n150,1,8,100,no\n150,1,10,120,no\n150,2,8,300,yes\n150,2,10,310,yes\n';
    const back = await readStudyTable(text(csv), 'operability.csv');
    expect(back.columns.map((c) => `${c.name}:${c.role}:${c.type}`)).toEqual(['heading [deg]:axis:number', 'Hs [m]:axis:number', 'Tp [s]:axis:number', 'max hawser tension [kN]:value:number', 'over allowed:value:name']);
  });

  it('cell first, go anywhere, and leading name columns when no run is unique', () => {
    const col = (name: string, data: (number | string)[]) => ({ name, type: typeof data[0] === 'string' ? ('name' as const) : ('number' as const), data });
    expect(studyColumnRoles([col('cell', [0, 1]), col('hs [m]', [1, 2]), col('max', [5, 5]), col('go', [1, 0])], 2)).toEqual(['axis', 'axis', 'value', 'go']);
    expect(studyColumnRoles([col('hull', ['a', 'a']), col('x', [1, 1]), col('y', [2, 2])], 2)).toEqual(['axis', 'value', 'value']);
    expect(studyColumnRoles([col('x', [1, 1]), col('y', [2, 2])], 2)).toEqual(['axis', 'value']);
  });
});

describe('bad files are study.bad-table errors with the file and the line or column', () => {
  const csv = writeStudyCsv(fixtureTable());
  const lines = csv.split('\n');

  it('a ragged row names its line', async () => {
    const e = await thrown(text([...lines.slice(0, 3), `${lines[3]},1`, ...lines.slice(4)].join('\n')), 'ragged.csv');
    expect(e.line).toBe(4);
    expect(e.message).toBe('ragged.csv, line 4: 10 cells for the header\'s 9 columns.');
  });

  it('a word in a number column names the line and the column', async () => {
    const e = await thrown(text(csv.replace('1.7976931348623157e+308', 'lots')), 'word.csv');
    expect([e.line, e.field]).toEqual([8, 'barge.heave max [m]']);
    expect(e.message).toBe('word.csv, line 8, column "barge.heave max [m]": "lots" is not a number (the column\'s other cells are numbers; quote names).');
  });

  it('an unclosed quote, a stray quote, a duplicate or empty header, an empty or binary file, a go of 2', async () => {
    expect((await thrown(text(csv.replace('"barge",2.5,10', '"barge,2.5,10')), 'quote.csv')).line).toBe(9);
    expect((await thrown(text(csv.replace('"barge",2.5,10', 'bar"ge,2.5,10')), 'stray.csv')).line).toBe(9);
    expect((await thrown(text(csv.replace('"barge",2.5,10', '"barge"x,2.5,10')), 'after.csv')).message).toContain('text after a closing quote');
    expect((await thrown(text(csv.replace('tp [s]', 'hs [m]')), 'twice.csv')).field).toBe('hs [m]');
    expect((await thrown(text(csv.replace('tp [s]', '')), 'noname.csv')).message).toContain('a column has no name');
    expect((await thrown(text(''), 'empty.csv')).message).toContain('the file is empty');
    expect((await thrown(new Uint8Array([0x00, 0xff, 0xfe, 0x01]), 'binary.csv')).message).toContain('neither a Parquet file');
    expect((await thrown(text(csv), 'text.parquet')).message).toBe('text.parquet: not a Parquet file: it does not start with the PAR1 magic (a damaged file, or another format named .parquet).');
    expect((await thrown(text(csv.replace(/,1\n/, ',2\n')), 'go.csv')).field).toBe('go');
  });

  it('a Parquet file cut anywhere, or with its footer bytes flipped, is refused (never read to wrong data)', async () => {
    const bytes = writeStudyParquet(fixtureTable());
    for (const length of [4, 8, 100, bytes.length >> 1, bytes.length - 9, bytes.length - 4, bytes.length - 1]) {
      const e = await thrown(bytes.subarray(0, length), 'cut.parquet');
      expect(e.message).toMatch(/Parquet|PAR1|rows|column/);
    }
  });

  it('Parquet with a column of a type the table cannot hold (a list) or with bad study metadata is refused', async () => {
    const { parquetWriteBuffer } = await import('hyparquet-writer/src/index.js');
    const list = new Uint8Array(parquetWriteBuffer({ columnData: [{ name: 'x', data: [[1, 2], [3]] }] }));
    expect((await thrown(list, 'list.parquet')).field).toBe('x');
    const badMeta = new Uint8Array(parquetWriteBuffer({ columnData: [{ name: 'x', data: [1, 2], type: 'DOUBLE' }], kvMetadata: [{ key: 'vessel-hydro.study', value: '{"name":1}' }] }));
    expect((await thrown(badMeta, 'meta.parquet')).message).toBe('meta.parquet: the key-value metadata "vessel-hydro.study" has no valid name.');
    const notJson = new Uint8Array(parquetWriteBuffer({ columnData: [{ name: 'x', data: [1, 2], type: 'DOUBLE' }], kvMetadata: [{ key: 'vessel-hydro.columns', value: '[' }] }));
    expect((await thrown(notJson, 'json.parquet')).message).toContain('is not valid JSON');
  });
});
