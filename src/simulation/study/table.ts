/**
 * The results table of a study (`vessel-hydro study merge`): one row per cell, the cell's index, axis values and seed,
 * then its values and go / no-go columns, with the study's description as metadata. Written as CSV and Parquet with the
 * same column names (units in brackets, e.g. `hs [m]`), read back by the operability page (`readStudyTable`,
 * `./tableRead.ts`). The format is documented in docs/studies/table.md.
 */
import { parquetWriteBuffer } from 'hyparquet-writer/src/index.js';
import { VesselHydroError } from '../../errors.js';
import type { StudyColumn } from './kind.js';

/** What the table records of its study (Parquet key-value metadata `vessel-hydro.study`; CSV: none). */
export interface StudyTableMetadata {
  /** The study's name. */
  name: string;
  /** Its kind (`'time-domain'`, `'bem'`). */
  kind: string;
  /** The study seed (integer ≥ 0). */
  seed: number;
  /** The digest of the study's content (hex). */
  digest: string;
  /**
   * The axes with their values and units, in the study's order: axis name (`hs`), column name (`hs [m]`), unit ('m',
   * '' for none) and the values in grid order.
   */
  axes: { name: string; column: string; unit: string; values: (number | string)[] }[];
}

/** A results table: columns and their data (numbers as Float64Array, names as string arrays), `rows` long. */
export interface StudyTable {
  /** The columns in table order: axes (`cell`, the study's axes, `seed`), values, then an optional `go`. */
  columns: StudyColumn[];
  /** One array per column: a Float64Array for a 'number' column (values in the column's unit), strings for 'name'. */
  data: (Float64Array | string[])[];
  /** Number of rows (cells). */
  rows: number;
  /** The study's description, when the file carries it (Parquet written by us). */
  metadata?: StudyTableMetadata;
}

/** Parquet key-value metadata key of the table's {@link StudyTableMetadata} (JSON). */
export const STUDY_METADATA_KEY = 'vessel-hydro.study';
/** Parquet key-value metadata key of the table's columns with their roles and types (JSON `StudyColumn[]`). */
export const STUDY_COLUMNS_KEY = 'vessel-hydro.columns';

function badTable(message: string, field?: string): VesselHydroError {
  return new VesselHydroError('study.bad-table', message, field === undefined ? {} : { field });
}

/**
 * Checks that `table` is well formed before it is written: as many data arrays as columns, each `rows` long and of
 * its column's type (Float64Array for 'number', strings for 'name'), column names non-empty and unique, roles and
 * types known. Throws a `study.bad-table` error naming the column (`columns[i]`) otherwise.
 */
export function checkStudyTable(table: StudyTable): void {
  if (!Number.isInteger(table.rows) || table.rows < 0) throw badTable(`study table: rows must be an integer ≥ 0 (got ${table.rows}).`, 'rows');
  if (table.data.length !== table.columns.length) throw badTable(`study table: ${table.columns.length} columns but ${table.data.length} data arrays.`, 'data');
  const seen = new Set<string>();
  table.columns.forEach((column, i) => {
    const field = `columns[${i}]`;
    if (typeof column.name !== 'string' || column.name === '') throw badTable(`study table: column ${i} has no name.`, field);
    if (seen.has(column.name)) throw badTable(`study table: column "${column.name}" appears twice; column names must be unique.`, field);
    seen.add(column.name);
    if (!['axis', 'value', 'go'].includes(column.role)) throw badTable(`study table: column "${column.name}" has role "${String(column.role)}"; use 'axis', 'value' or 'go'.`, field);
    const data = table.data[i]!;
    if (column.type === 'number' ? !(data instanceof Float64Array) : column.type !== 'name' || !Array.isArray(data) || data.some((s) => typeof s !== 'string')) {
      throw badTable(`study table: column "${column.name}" of type '${String(column.type)}' needs ${column.type === 'number' ? 'a Float64Array' : 'an array of strings'}.`, field);
    }
    if (data.length !== table.rows) throw badTable(`study table: column "${column.name}" has ${data.length} values for ${table.rows} rows.`, field);
  });
}

/** `x` as the CSV writes it: the shortest round-trip form (`String`, with `-0` kept), `NaN`, `inf`, `-inf`. */
export function studyCsvNumber(x: number): string {
  if (Number.isNaN(x)) return 'NaN';
  if (x === Infinity) return 'inf';
  if (x === -Infinity) return '-inf';
  return Object.is(x, -0) ? '-0' : String(x);
}

/** `s` as an RFC 4180 field, always quoted (inner quotes doubled): a name cell stays a name when it looks like a number. */
function quoted(s: string): string {
  return `"${s.replace(/"/g, '""')}"`;
}

/** A header name as an RFC 4180 field: quoted when it holds a quote, a comma, a line break or outer spaces. */
function headerField(s: string): string {
  return /[",\r\n]|^\s|\s$/.test(s) ? quoted(s) : s;
}

/**
 * The table as CSV text (RFC 4180, `\n` line ends, a final newline): a header row of the column names, then one
 * row per cell. Numbers in their shortest round-trip form (`String(x)`, so that reading them back is bit exact;
 * `-0`, `NaN`, `inf`, `-inf` as pandas, polars and DuckDB read them), names always quoted. CSV carries no
 * metadata: `readStudyTable` recovers the roles from the column order (docs/studies/table.md).
 */
export function writeStudyCsv(table: StudyTable): string {
  checkStudyTable(table);
  const lines: string[] = [table.columns.map((c) => headerField(c.name)).join(',')];
  const cells: string[] = new Array<string>(table.columns.length);
  for (let r = 0; r < table.rows; r++) {
    for (let c = 0; c < table.columns.length; c++) {
      const data = table.data[c]!;
      cells[c] = data instanceof Float64Array ? studyCsvNumber(data[r]!) : quoted(data[r]!);
    }
    lines.push(cells.join(','));
  }
  return `${lines.join('\n')}\n`;
}

/** The metadata as JSON with its keys in a fixed order (the same metadata gives the same bytes). */
function metadataJson(m: StudyTableMetadata): string {
  const axes = m.axes.map((a) => ({ name: a.name, column: a.column, unit: a.unit, values: a.values }));
  return JSON.stringify({ name: m.name, kind: m.kind, seed: m.seed, digest: m.digest, axes });
}

/**
 * The table as a Parquet file (hyparquet-writer; one REQUIRED column per table column: DOUBLE for numbers, NaN and
 * ±∞ included, STRING (UTF-8) for names; Snappy pages), with the table's columns (`vessel-hydro.columns`: names,
 * roles, types) and its {@link StudyTableMetadata} (`vessel-hydro.study`) as JSON in the file's key-value
 * metadata. Deterministic: the same table gives the same bytes.
 */
export function writeStudyParquet(table: StudyTable): Uint8Array {
  checkStudyTable(table);
  const columns = table.columns.map((c) => ({ name: c.name, role: c.role, type: c.type }));
  const kvMetadata = [{ key: STUDY_COLUMNS_KEY, value: JSON.stringify(columns) }];
  if (table.metadata) kvMetadata.push({ key: STUDY_METADATA_KEY, value: metadataJson(table.metadata) });
  const buffer = parquetWriteBuffer({
    columnData: table.columns.map((c, i) => ({ name: c.name, data: table.data[i]!, type: c.type === 'number' ? 'DOUBLE' : 'STRING', nullable: false })),
    kvMetadata,
    createdBy: 'vessel-hydro (hyparquet-writer)',
  });
  return new Uint8Array(buffer);
}
