/**
 * Reads a study's results table back (`readStudyTable`): a Parquet file (found by its `PAR1` magic, read with
 * hyparquet) or else a CSV text (RFC 4180). The columns' roles come from the file's `vessel-hydro.columns` metadata
 * (Parquet written by `writeStudyParquet`), else from the study metadata, else from the column order (the rule of
 * {@link studyColumnRoles}, docs/studies/table.md). A bad file is one `study.bad-table` error with the file, the line
 * (CSV) or the column, and the reason.
 */
import { parquetMetadata, type FileMetaData, type SchemaElement } from 'hyparquet/src/index.js';
import { parquetReadAsync } from 'hyparquet/src/read.js';
import { VesselHydroError } from '../../errors.js';
import type { StudyColumn } from './kind.js';
import { STUDY_COLUMNS_KEY, STUDY_METADATA_KEY, type StudyTable, type StudyTableMetadata } from './table.js';

function bad(fileName: string, reason: string, where: { line?: number; column?: string; cause?: unknown } = {}): VesselHydroError {
  const at = [where.line === undefined ? '' : `, line ${where.line}`, where.column === undefined ? '' : `, column "${where.column}"`].join('');
  return new VesselHydroError('study.bad-table', `${fileName}${at}: ${reason}`, {
    fileName,
    ...(where.line !== undefined && { line: where.line }),
    ...(where.column !== undefined && { field: where.column }),
    ...(where.cause !== undefined && { cause: where.cause }),
  });
}

/**
 * Reads a results table from the bytes of a `.parquet` or `.csv` file. Parquet is recognised by its `PAR1` magic
 * (whatever the name), anything else is read as UTF-8 CSV (but a file named `.parquet` without the magic is refused). Numbers come back bit for bit as written (NaN, ±∞ and −0
 * included); `go` cells must be 0, 1 or NaN. Throws a `study.bad-table` error naming `fileName`, the line or the
 * column, and what is wrong (a truncated file, a ragged row, a word in a number column, …).
 */
export async function readStudyTable(bytes: Uint8Array, fileName: string): Promise<StudyTable> {
  const parquet = isParquet(bytes);
  if (!parquet && /\.parquet$/i.test(fileName)) throw bad(fileName, 'not a Parquet file: it does not start with the PAR1 magic (a damaged file, or another format named .parquet).');
  const table = parquet ? await readParquet(bytes, fileName) : readCsv(bytes, fileName);
  checkGo(table, fileName);
  return table;
}

function isParquet(bytes: Uint8Array): boolean {
  return bytes.length >= 4 && bytes[0] === 0x50 && bytes[1] === 0x41 && bytes[2] === 0x52 && bytes[3] === 0x31;
}

/** A column as read, before roles: its name, type and data. */
interface RawColumn {
  name: string;
  type: 'number' | 'name';
  data: Float64Array | string[];
}

/**
 * The roles of a table's columns when the file does not carry them (CSV, or Parquet written by another tool):
 * `go` is the go column; with study metadata, `cell`, `seed` and the metadata's axis columns are axes; else, with a
 * `seed` column, every column up to and including it is an axis (the order `study merge` writes); else `cell` (when
 * first) and the shortest run of the following columns whose values tell every row apart (the grid's coordinates;
 * when none does, the leading name columns, or the first column) are axes. All other columns are values.
 */
export function studyColumnRoles(columns: readonly { name: string; type: 'number' | 'name'; data: ArrayLike<number | string> }[], rows: number, metadata?: StudyTableMetadata): StudyColumn['role'][] {
  const names = columns.map((c) => c.name);
  const role = (axis: (i: number) => boolean) => names.map((n, i): StudyColumn['role'] => (n === 'go' ? 'go' : axis(i) ? 'axis' : 'value'));
  if (metadata) {
    const axes = new Set(['cell', 'seed', ...metadata.axes.map((a) => a.column)]);
    return role((i) => axes.has(names[i]!));
  }
  const seed = names.indexOf('seed');
  if (seed >= 0) return role((i) => i <= seed);
  const start = names[0] === 'cell' ? 1 : 0;
  let end = start;
  while (end < names.length && names[end] !== 'go') end++;
  for (let k = start + 1; k <= end; k++) {
    if (distinctRows(columns.slice(start, k), rows)) return role((i) => i < k);
  }
  let leadingNames = start;
  while (leadingNames < end && columns[leadingNames]!.type === 'name') leadingNames++;
  const last = Math.max(leadingNames, Math.min(start + 1, end));
  return role((i) => i < last);
}

/** Whether the values of `columns` tell every one of `rows` rows apart. */
function distinctRows(columns: readonly { data: ArrayLike<number | string> }[], rows: number): boolean {
  const seen = new Set<string>();
  for (let r = 0; r < rows; r++) {
    const key = columns.map((c) => (typeof c.data[r] === 'string' ? `s${c.data[r] as string}` : `n${String(c.data[r])}`)).join('\u0000');
    if (seen.has(key)) return false;
    seen.add(key);
  }
  return true;
}

/** The table from its raw columns, with the roles of the file's columns metadata when it matches, else the rule. */
function assemble(raw: RawColumn[], rows: number, fileName: string, metadata: StudyTableMetadata | undefined, stored: unknown): StudyTable {
  const names = new Set<string>();
  for (const c of raw) {
    if (c.name === '') throw bad(fileName, 'a column has no name; every column needs a header.');
    if (names.has(c.name)) throw bad(fileName, 'the column name appears twice; column names must be unique.', { column: c.name });
    names.add(c.name);
  }
  for (const axis of metadata?.axes ?? []) {
    if (!names.has(axis.column)) throw bad(fileName, `the study metadata names axis column "${axis.column}", which the file does not have.`, { column: axis.column });
  }
  const fromFile = storedRoles(stored, raw);
  const roles = fromFile ?? studyColumnRoles(raw, rows, metadata);
  return {
    columns: raw.map((c, i) => ({ name: c.name, role: roles[i]!, type: c.type })),
    data: raw.map((c) => c.data),
    rows,
    ...(metadata && { metadata }),
  };
}

/** The roles of `vessel-hydro.columns` when it names exactly the file's columns with their types, else undefined. */
function storedRoles(stored: unknown, raw: RawColumn[]): StudyColumn['role'][] | undefined {
  if (!Array.isArray(stored) || stored.length !== raw.length) return undefined;
  const roles: StudyColumn['role'][] = [];
  for (let i = 0; i < raw.length; i++) {
    const s = stored[i] as Partial<StudyColumn> | null;
    if (!s || s.name !== raw[i]!.name || s.type !== raw[i]!.type || !['axis', 'value', 'go'].includes(s.role as string)) return undefined;
    roles.push(s.role!);
  }
  return roles;
}

function checkGo(table: StudyTable, fileName: string): void {
  table.columns.forEach((c, i) => {
    if (c.role !== 'go') return;
    const data = table.data[i]!;
    if (!(data instanceof Float64Array)) throw bad(fileName, 'the go column must hold 0 (no go) or 1 (go), not names.', { column: c.name });
    for (let r = 0; r < table.rows; r++) {
      const v = data[r]!;
      if (v !== 0 && v !== 1 && !Number.isNaN(v)) throw bad(fileName, `row ${r + 1} holds ${v}; the go column must hold 0 (no go), 1 (go) or NaN (unknown).`, { column: c.name });
    }
  });
}

// --- Parquet ---

const NUMBER_TYPES = new Set(['BOOLEAN', 'INT32', 'INT64', 'FLOAT', 'DOUBLE']);
const NOT_NUMBERS = new Set(['DATE', 'TIME_MILLIS', 'TIME_MICROS', 'TIMESTAMP_MILLIS', 'TIMESTAMP_MICROS', 'INTERVAL']);

/** 'number', 'name' or undefined (a type the table cannot hold) for a Parquet leaf column. */
function parquetColumnType(e: SchemaElement): 'number' | 'name' | undefined {
  const logical = e.logical_type?.type;
  if (e.type !== undefined && NUMBER_TYPES.has(e.type) && !NOT_NUMBERS.has(e.converted_type ?? '') && !['DATE', 'TIME', 'TIMESTAMP', 'FLOAT16'].includes(logical ?? '')) return 'number';
  if (e.type === 'BYTE_ARRAY' && (e.converted_type === 'UTF8' || e.converted_type === 'ENUM' || logical === 'STRING' || logical === 'ENUM')) return 'name';
  return undefined;
}

async function readParquet(bytes: Uint8Array, fileName: string): Promise<StudyTable> {
  const buffer = bytes.buffer.slice(bytes.byteOffset, bytes.byteOffset + bytes.byteLength) as ArrayBuffer;
  let meta: FileMetaData;
  try {
    meta = parquetMetadata(buffer);
  } catch (e) {
    throw bad(fileName, `not a readable Parquet file (${e instanceof Error ? e.message : String(e)}); the file may be truncated.`, { cause: e });
  }
  const rows = Number(meta.num_rows);
  if (!Number.isSafeInteger(rows) || rows < 0) throw bad(fileName, `the Parquet footer gives ${String(meta.num_rows)} rows.`);
  const raw = parquetColumns(meta, fileName, rows);
  const kv = new Map((meta.key_value_metadata ?? []).map((k) => [k.key, k.value]));
  const metadata = kv.has(STUDY_METADATA_KEY) ? parseMetadata(kv.get(STUDY_METADATA_KEY), fileName) : undefined;
  const stored = kv.has(STUDY_COLUMNS_KEY) ? parseJson(kv.get(STUDY_COLUMNS_KEY), STUDY_COLUMNS_KEY, fileName) : undefined;
  checkChunks(meta, raw, fileName, bytes.length);
  await readChunks(buffer, meta, raw, fileName);
  return assemble(raw, rows, fileName, metadata, stored);
}

/**
 * Checks the footer's row groups before any read starts (hyparquet starts every column chunk's read at once, and a
 * chunk it cannot place would fail unobserved): each group has one chunk per column, in the schema's order, within
 * the file, and the groups' rows add up to the file's.
 */
function checkChunks(meta: FileMetaData, raw: RawColumn[], fileName: string, fileLength: number): void {
  let total = 0;
  for (const group of meta.row_groups) {
    const rows = Number(group.num_rows);
    if (!Number.isSafeInteger(rows) || rows < 0) throw bad(fileName, `a row group of ${String(group.num_rows)} rows.`);
    total += rows;
    if (group.columns.length !== raw.length) throw bad(fileName, `a row group has ${group.columns.length} column chunks for ${raw.length} columns.`);
    group.columns.forEach((chunk, i) => {
      const m = chunk.meta_data;
      const path = m?.path_in_schema ?? [];
      if (!m || path.length !== 1 || path[0] !== raw[i]!.name) throw bad(fileName, 'a column chunk does not match the schema.', { column: raw[i]!.name });
      const startByte = Number(m.dictionary_page_offset ?? m.data_page_offset);
      const endByte = startByte + Number(m.total_compressed_size);
      if (!(startByte >= 4 && endByte <= fileLength && endByte > startByte)) throw bad(fileName, `a column chunk lies outside the file's ${fileLength} bytes; the file may be truncated.`, { column: raw[i]!.name });
    });
  }
  if (total !== Number(meta.num_rows)) throw bad(fileName, `the row groups hold ${total} rows, the footer ${String(meta.num_rows)}.`);
}

/** Reads every chunk into `raw` (all reads observed, the first failure reported as a `study.bad-table` error). */
async function readChunks(buffer: ArrayBuffer, meta: FileMetaData, raw: RawColumn[], fileName: string): Promise<void> {
  const rows = Number(meta.num_rows);
  let groups: ReturnType<typeof parquetReadAsync>;
  try {
    groups = parquetReadAsync({ file: buffer, metadata: meta });
  } catch (e) {
    throw bad(fileName, `the Parquet data cannot be read (${e instanceof Error ? e.message : String(e)}); the file may be corrupt.`, { cause: e });
  }
  const columns = groups.flatMap((g) => g.asyncColumns.map((c) => ({ group: g, column: c })));
  const settled = await Promise.allSettled(columns.map((c) => c.column.data));
  const failed = settled.find((r): r is PromiseRejectedResult => r.status === 'rejected');
  if (failed) {
    const e: unknown = failed.reason;
    throw bad(fileName, `the Parquet data cannot be read (${e instanceof Error ? e.message : String(e)}); the file may be truncated or corrupt.`, { cause: e });
  }
  const index = new Map(raw.map((c, i) => [c.name, i]));
  const filled = raw.map(() => 0);
  columns.forEach(({ group, column }, k) => {
    const i = index.get(column.pathInSchema[0] ?? '');
    const pages = (settled[k] as PromiseFulfilledResult<Awaited<typeof column.data>>).value;
    if (i === undefined || column.pathInSchema.length !== 1) throw bad(fileName, 'a column chunk does not match the schema.', { column: column.pathInSchema.join('.') });
    let at = group.groupStart + pages.skipped;
    for (const values of pages.data) {
      if (at + values.length > group.groupStart + group.groupRows) throw bad(fileName, `a row group holds more values than its ${group.groupRows} rows.`, { column: raw[i]!.name });
      const problem = storeValues(raw[i]!, values as ArrayLike<unknown>, at, fileName);
      if (problem) throw problem;
      at += values.length;
      filled[i]! += values.length;
    }
  });
  raw.forEach((c, i) => {
    if (filled[i] !== rows) throw bad(fileName, `${filled[i]} of the footer's ${rows} rows could be read.`, { column: c.name });
  });
}

/** The file's top-level columns, each a flat number or name column (nested, list and other types are refused). */
function parquetColumns(meta: FileMetaData, fileName: string, rows: number): RawColumn[] {
  const schema = meta.schema;
  const count = schema[0]?.num_children ?? 0;
  const out: RawColumn[] = [];
  for (let i = 1; i < schema.length; i++) {
    const e = schema[i]!;
    if ((e.num_children ?? 0) > 0 || e.repetition_type === 'REPEATED') throw bad(fileName, 'nested or list columns are not part of a study table; write flat columns of numbers or names.', { column: e.name });
    const type = parquetColumnType(e);
    if (!type) throw bad(fileName, `Parquet type ${e.type ?? '?'}${e.converted_type ? ` (${e.converted_type})` : ''} is not a number or a name.`, { column: e.name });
    out.push({ name: e.name, type, data: type === 'number' ? new Float64Array(rows) : new Array<string>(rows).fill('') });
  }
  if (out.length !== count || out.length === 0) throw bad(fileName, `the Parquet schema has ${out.length} leaf columns for ${count} top-level columns.`);
  return out;
}

/**
 * Writes a chunk's values into the column at `rowStart` (numbers: number, bigint, boolean, null → NaN; names:
 * strings); returns the error of a value that does not fit, or undefined.
 */
function storeValues(column: RawColumn, values: ArrayLike<unknown>, rowStart: number, fileName: string): VesselHydroError | undefined {
  const { data } = column;
  for (let k = 0; k < values.length; k++) {
    const v = values[k];
    if (data instanceof Float64Array) {
      if (typeof v === 'number') data[rowStart + k] = v;
      else if (typeof v === 'bigint') data[rowStart + k] = Number(v);
      else if (typeof v === 'boolean') data[rowStart + k] = v ? 1 : 0;
      else if (v === null || v === undefined) data[rowStart + k] = NaN;
      else return bad(fileName, `row ${rowStart + k + 1} is not a number.`, { column: column.name });
    } else if (typeof v === 'string') data[rowStart + k] = v;
    else return bad(fileName, `row ${rowStart + k + 1} is ${v === null || v === undefined ? 'empty (null)' : 'not a text'}; name columns need a text in every row.`, { column: column.name });
  }
  return undefined;
}

function parseJson(text: string | undefined, key: string, fileName: string): unknown {
  try {
    return JSON.parse(text ?? '');
  } catch (e) {
    throw bad(fileName, `the key-value metadata "${key}" is not valid JSON.`, { cause: e });
  }
}

/** The `vessel-hydro.study` metadata, checked field by field. */
function parseMetadata(text: string | undefined, fileName: string): StudyTableMetadata {
  const m = parseJson(text, STUDY_METADATA_KEY, fileName) as Partial<StudyTableMetadata> | null;
  const fail = (field: string): never => {
    throw bad(fileName, `the key-value metadata "${STUDY_METADATA_KEY}" has no valid ${field}.`);
  };
  if (!m || typeof m !== 'object') return fail('object');
  if (typeof m.name !== 'string') fail('name');
  if (typeof m.kind !== 'string') fail('kind');
  if (typeof m.seed !== 'number') fail('seed');
  if (typeof m.digest !== 'string') fail('digest');
  if (!Array.isArray(m.axes)) return fail('axes');
  m.axes.forEach((a, i) => {
    if (!a || typeof a.name !== 'string' || typeof a.column !== 'string' || typeof a.unit !== 'string') fail(`axes[${i}]`);
    if (!Array.isArray(a.values) || a.values.some((v) => typeof v !== 'string' && !(typeof v === 'number' && Number.isFinite(v)))) fail(`axes[${i}].values`);
  });
  return { name: m.name!, kind: m.kind!, seed: m.seed!, digest: m.digest!, axes: m.axes.map((a) => ({ name: a.name, column: a.column, unit: a.unit, values: [...a.values] })) };
}

// --- CSV ---

/** One CSV record: its fields, which of them were quoted, and the line it starts on (1-based). */
interface CsvRecord {
  fields: string[];
  quoted: boolean[];
  line: number;
}

/** The records of an RFC 4180 text (`,` separated, `"` quoted with `""` inside, LF, CRLF or CR line ends); blank lines skipped. */
function csvRecords(text: string, fileName: string): CsvRecord[] {
  const records: CsvRecord[] = [];
  const n = text.length;
  let i = 0;
  let line = 1;
  while (i < n) {
    const record: CsvRecord = { fields: [], quoted: [], line };
    for (;;) {
      let field: string;
      const quoted = text[i] === '"';
      if (quoted) {
        const parts: string[] = [];
        let from = i + 1;
        for (;;) {
          const close = text.indexOf('"', from);
          if (close < 0) throw bad(fileName, 'a quoted field is never closed (a missing ").', { line: record.line });
          parts.push(text.slice(from, close));
          if (text[close + 1] !== '"') {
            i = close + 1;
            break;
          }
          parts.push('"');
          from = close + 2;
        }
        field = parts.join('');
        for (let k = field.indexOf('\n'); k >= 0; k = field.indexOf('\n', k + 1)) line++;
        if (i < n && text[i] !== ',' && text[i] !== '\n' && text[i] !== '\r') throw bad(fileName, 'text after a closing quote; quote the whole field.', { line });
      } else {
        let end = i;
        while (end < n && text[end] !== ',' && text[end] !== '\n' && text[end] !== '\r') end++;
        field = text.slice(i, end);
        if (field.includes('"')) throw bad(fileName, `a quote inside an unquoted field (${JSON.stringify(field.slice(0, 40))}); quote the field and double its quotes.`, { line });
        i = end;
      }
      record.fields.push(field);
      record.quoted.push(quoted);
      if (text[i] === ',') {
        i++;
        continue;
      }
      if (text[i] === '\r') i++;
      if (text[i] === '\n') i++;
      line++;
      break;
    }
    const blank = record.fields.length === 1 && record.fields[0] === '' && !record.quoted[0];
    if (!blank) records.push(record);
  }
  return records;
}

const NUMBER = /^[+-]?(?:\d+\.?\d*|\.\d+)(?:[eE][+-]?\d+)?$/;
const SPECIAL: Record<string, number> = { true: 1, false: 0, nan: NaN, '+nan': NaN, '-nan': NaN, inf: Infinity, '+inf': Infinity, '-inf': -Infinity, infinity: Infinity, '+infinity': Infinity, '-infinity': -Infinity };

/**
 * The number a CSV cell spells (`1.5`, `-0`, `1e-7`, `NaN`, `nan`, `inf`, `-Infinity`; empty = NaN; `true` / `false`,
 * as pandas and polars write booleans, = 1 / 0; case-insensitive), or undefined.
 */
export function parseStudyCsvNumber(cell: string): number | undefined {
  const s = cell.trim();
  if (s === '') return NaN;
  if (NUMBER.test(s)) return Number(s);
  const special = SPECIAL[s.toLowerCase()];
  return special;
}

function decodeText(bytes: Uint8Array, fileName: string): string {
  let text: string;
  try {
    text = new TextDecoder('utf-8', { fatal: true }).decode(bytes);
  } catch (e) {
    throw bad(fileName, 'neither a Parquet file (no PAR1 magic) nor UTF-8 CSV text.', { cause: e });
  }
  if (text.includes('\u0000')) throw bad(fileName, 'neither a Parquet file (no PAR1 magic) nor CSV text (it holds binary data).');
  return text.charCodeAt(0) === 0xfeff ? text.slice(1) : text;
}

function readCsv(bytes: Uint8Array, fileName: string): StudyTable {
  const records = csvRecords(decodeText(bytes, fileName), fileName);
  const header = records[0];
  if (!header) throw bad(fileName, 'the file is empty; a study table starts with a header row of column names.');
  const width = header.fields.length;
  for (const r of records) {
    if (r.fields.length !== width) throw bad(fileName, `${r.fields.length} cells for the header's ${width} columns.`, { line: r.line });
  }
  const body = records.slice(1);
  const raw = header.fields.map((name, c) => csvColumn(name, c, body, fileName));
  return assemble(raw, body.length, fileName, undefined, undefined);
}

/**
 * Column `c` of the records: names when a cell is quoted or no cell is a number, else numbers (every cell must then
 * spell one; a word there is an error at its line).
 */
function csvColumn(name: string, c: number, body: readonly CsvRecord[], fileName: string): RawColumn {
  let anyNumber = false;
  let firstWord = -1;
  let anyQuoted = false;
  for (let r = 0; r < body.length; r++) {
    if (body[r]!.quoted[c]) anyQuoted = true;
    const cell = body[r]!.fields[c]!;
    if (parseStudyCsvNumber(cell) === undefined) {
      if (firstWord < 0) firstWord = r;
    } else if (cell.trim() !== '') anyNumber = true;
  }
  if (anyQuoted || (firstWord >= 0 && !anyNumber)) return { name, type: 'name', data: body.map((r) => r.fields[c]!) };
  if (firstWord >= 0) {
    const r = body[firstWord]!;
    throw bad(fileName, `${JSON.stringify(r.fields[c]!.slice(0, 40))} is not a number (the column's other cells are numbers; quote names).`, { line: r.line, column: name });
  }
  const data = new Float64Array(body.length);
  for (let r = 0; r < body.length; r++) data[r] = parseStudyCsvNumber(body[r]!.fields[c]!)!;
  return { name, type: 'number', data };
}
