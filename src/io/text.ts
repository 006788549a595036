/**
 * The one text scanner of the file readers (WAMIT, Nemoh, plain RAO tables, ship-spec JSON, and next the meshes):
 * it splits lines (LF, CRLF or CR), reads Fortran numbers, tells header lines from data rows and reports every
 * malformed row as the one parse error, {@link WamitParseError}, with the file name, the 1-based line and the
 * 1-based column of the offending token.
 *
 * The rule for numeric tables: only the lines before the first data row (titles, column names, comments) may be
 * skipped; once a table has started, every non-blank line is a data row and one that does not parse is an error
 * naming its line and column. Readers whose files hold several tables (Tecplot zones, `.mmx` sections) recognise
 * their header lines themselves and call {@link isDataLine} for the rest.
 */
import { VesselHydroError } from '../errors.js';

/** Where a parse error was found besides file and line: the column of the bad token and the error code. */
export interface ParseErrorDetail {
  /** 1-based character column of the offending token in its line. */
  column?: number;
  /** Stable error code; default `wamit.parse` (`nemoh.parse`, `rao-table.parse`, `wamit.invalid-option` …). */
  code?: string;
  /** The offending reader option, for an option error (`rho`, `dofCount` …). */
  field?: string;
}

/**
 * The parse error of every text reader (WAMIT, Nemoh, plain RAO tables, JSON text): a {@link VesselHydroError} with
 * the file name, the 1-based line (0 when the problem concerns the whole file) and, for a bad token, its column.
 * The name stays `WamitParseError` (API.md) although Nemoh and the RAO table reader throw it too.
 */
export class WamitParseError extends VesselHydroError {
  /** File name given in the reader's `fileName` option (or a default such as `WAMIT .1 file`). */
  declare readonly fileName: string;
  /** 1-based line number of the offending line; 0 when the problem concerns the whole file. */
  declare readonly line: number;
  /** The reason alone, without the file/line prefix that `message` carries. */
  readonly reason: string;

  /** The message is `<fileName>, line <line>: <reason>`, or `<fileName>: <reason>` when `line` is 0. */
  constructor(fileName: string, line: number, reason: string, detail: ParseErrorDetail = {}) {
    super(detail.code ?? 'wamit.parse', line > 0 ? `${fileName}, line ${line}: ${reason}` : `${fileName}: ${reason}`, {
      fileName,
      line,
      ...(detail.column !== undefined && { column: detail.column }),
      ...(detail.field !== undefined && { field: detail.field }),
    });
    this.name = 'WamitParseError';
    this.reason = reason;
  }
}

/** A decimal number, optionally with an E/D exponent or Fortran's letterless 3-digit exponent (`1.0-100`). */
const NUMBER_PATTERN = /^[+-]?(?:\d+\.?\d*|\.\d+)(?:[eEdD][+-]?\d+|[+-]\d{2,3})?$/;
/** Tokens that look like numbers gone wrong rather than a header word. */
const NOT_A_NUMBER_PATTERN = /^[+-]?(?:nan|inf|infinity|\*+)$/i;

/**
 * Parses one number token in Fortran or C notation (`1.5E+01`, `1.5D+01`, `1.5d1`, `0.15+002`).
 * @returns the value, or NaN when the token is not a number
 */
export function parseFortranNumber(token: string): number {
  if (!NUMBER_PATTERN.test(token)) return Number.NaN;
  // Plain decimal and E notation: the pattern already excludes everything else Number() would accept (hex, Infinity).
  const direct = Number(token);
  if (!Number.isNaN(direct)) return direct;
  let text = token.replace(/[dD]/, 'e');
  if (!/[eE]/.test(text)) {
    // Fortran drops the letter when the exponent has three digits: 0.123-100 means 0.123e-100.
    const signAt = Math.max(text.lastIndexOf('+'), text.lastIndexOf('-'));
    if (signAt > 0) text = `${text.slice(0, signAt)}e${text.slice(signAt)}`;
  }
  return Number(text);
}

/** True when `token` is a number in Fortran or C notation (see {@link parseFortranNumber}). */
export function isNumberToken(token: string): boolean {
  return NUMBER_PATTERN.test(token);
}

/** True when `token` is a number gone wrong (`NaN`, `Inf`, `****`) rather than a word. */
export function isNotANumberToken(token: string): boolean {
  return NOT_A_NUMBER_PATTERN.test(token);
}

/** One non-blank line of a text: its 1-based number, its whitespace-separated tokens and their 1-based columns. */
export interface TextLine {
  /** 1-based line number in the file. */
  line: number;
  /** The trimmed text of the line. */
  text: string;
  /** Whitespace-separated tokens, in order. */
  tokens: string[];
  /** 1-based character column of each token. */
  columns: number[];
}

/**
 * Splits `text` into its non-blank lines (LF, CRLF or CR), each with its tokens and their columns.
 * A UTF-8 byte-order mark at the start is dropped.
 */
export function textLines(text: string): TextLine[] {
  const lines = text.split(/\r\n|\n|\r/);
  if (lines.length > 0 && lines[0]!.charCodeAt(0) === 0xfeff) lines[0] = lines[0]!.slice(1);
  const out: TextLine[] = [];
  for (let index = 0; index < lines.length; index++) {
    const raw = lines[index]!;
    const tokens: string[] = [];
    const columns: number[] = [];
    const pattern = /\S+/g;
    for (let match = pattern.exec(raw); match !== null; match = pattern.exec(raw)) {
      tokens.push(match[0]);
      columns.push(match.index + 1);
    }
    if (tokens.length === 0) continue;
    out.push({ line: index + 1, text: raw.trim(), tokens, columns });
  }
  return out;
}

/**
 * True when `line` is meant as a row of numbers: its first token is a number (or a number gone wrong such as
 * `NaN`), or at least two of its tokens are numbers and they are the majority — so a row whose first value is
 * corrupted (`x.yzE+00 0.0 1 …`) is a bad data row, not a title.
 */
export function isDataLine(line: TextLine): boolean {
  const first = line.tokens[0]!;
  if (NUMBER_PATTERN.test(first) || NOT_A_NUMBER_PATTERN.test(first)) return true;
  let numeric = 0;
  for (const token of line.tokens) if (NUMBER_PATTERN.test(token) || NOT_A_NUMBER_PATTERN.test(token)) numeric++;
  return numeric >= 2 && 2 * numeric > line.tokens.length;
}

/** One data row: its 1-based line number and its numeric columns. */
export interface TextRow {
  /** 1-based line number in the file. */
  line: number;
  /** The numeric columns of the row, in file order. */
  values: number[];
}

/** Largest DOF index (and DOF count) the readers accept: 600, i.e. 100 bodies of 6 DOFs. */
export const MAX_DOF_INDEX = 600;

/** Describes the rows a reader expects, for the scanner's messages. */
export interface RowLayout {
  /** Column names in file order, e.g. `['PER', 'I', 'J', 'A', 'B']`. */
  columns: readonly string[];
  /** Allowed column counts (e.g. `[4, 5]` for `.1` rows with or without damping). */
  counts: readonly number[];
  /** Zero-based indices of columns that must hold DOF indices: integers 1 … {@link MAX_DOF_INDEX}. */
  integerColumns?: readonly number[];
  /** Error code of the reader; default `wamit.parse`. */
  code?: string;
}

/**
 * Returns the numeric rows of a one-table text. Lines before the first data row are headers and skipped; from the
 * first data row on every non-blank line must be a row matching `layout`.
 * @throws WamitParseError for a line inside the table that is not a row of numbers, a wrong column count (a
 *   truncated line), a non-numeric or non-finite entry, or a DOF index that is not a positive integer
 */
export function scanRows(text: string, fileName: string, layout: RowLayout): TextRow[] {
  const lines = textLines(text);
  const rows: TextRow[] = [];
  let started = false;
  for (let index = 0; index < lines.length; index++) {
    const line = lines[index]!;
    if (!started && !isDataLine(line)) continue; // title or column names before the table
    started = true;
    rows.push({ line: line.line, values: parseRow(line, fileName, layout, index === lines.length - 1) });
  }
  return rows;
}

/**
 * Reads one data row of a table against `layout`; `isLast` says whether it is the last non-blank line (to
 * recognise a truncated file).
 * @throws WamitParseError naming the line and the column of the first bad token
 */
export function parseRow(line: TextLine, fileName: string, layout: RowLayout, isLast: boolean): number[] {
  const { tokens } = line;
  const code = layout.code;
  const expected = layout.columns.join(' ');
  const fail = (reason: string, column?: number): never => {
    throw new WamitParseError(fileName, line.line, reason, { ...(column !== undefined && { column }), ...(code !== undefined && { code }) });
  };
  const first = tokens[0]!;
  if (!NUMBER_PATTERN.test(first)) fail(`column 1 (${layout.columns[0]}) is '${first}', not a finite number; expected columns ${expected}. Fix or remove this row.`, line.columns[0]);
  if (!layout.counts.includes(tokens.length)) {
    const wanted = layout.counts.join(' or ');
    const truncated = isLast && tokens.length < Math.min(...layout.counts);
    fail(truncated
      ? `the last row has ${tokens.length} columns, expected ${wanted} (${expected}): the file looks truncated; export it again or delete the incomplete row.`
      : `found ${tokens.length} columns, expected ${wanted} (${expected}). Check that this is the right file type and that no row is split or merged.`);
  }
  const values = new Array<number>(tokens.length);
  for (let column = 0; column < tokens.length; column++) {
    const token = tokens[column]!;
    const value = parseFortranNumber(token);
    const name = layout.columns[column] ?? `column ${column + 1}`;
    if (!Number.isFinite(value)) {
      const cut = isLast && column === tokens.length - 1 && /^[+-]?[\d.]*[eEdD]?[+-]?$/.test(token) ? ' The file looks truncated in its last row; export it again or delete the incomplete row.' : '';
      fail(`column ${column + 1} (${name}) is '${token}', not a finite number; expected columns ${expected}.${cut}`, line.columns[column]);
    }
    if (layout.integerColumns?.includes(column) === true && !(Number.isInteger(value) && value >= 1 && value <= MAX_DOF_INDEX)) {
      fail(`column ${column + 1} (${name}) is '${token}'; a DOF index must be a positive integer (1..6N, at most ${MAX_DOF_INDEX}: 100 bodies).`, line.columns[column]);
    }
    values[column] = value;
  }
  return values;
}

/**
 * Sorted distinct values and a lookup from value to index; values within a relative 1e-9 of each other
 * (the same number printed twice) share one index.
 */
export class SortedKeys {
  /** The distinct values, ascending. */
  readonly values: Float64Array;

  /** Sorts `raw` and merges values within a relative 1e-9 of each other. */
  constructor(raw: Iterable<number>) {
    const sorted = [...new Set(raw)].sort((a, b) => a - b);
    const unique: number[] = [];
    for (const value of sorted) {
      const last = unique[unique.length - 1];
      if (last === undefined || Math.abs(value - last) > 1e-9 * Math.max(Math.abs(value), Math.abs(last), 1e-300)) unique.push(value);
    }
    this.values = Float64Array.from(unique);
  }

  /** Index of `value` (binary search, relative tolerance `relativeTolerance`, default 1e-9), or −1. */
  indexOf(value: number, relativeTolerance = 1e-9): number {
    const values = this.values;
    let lo = 0;
    let hi = values.length - 1;
    const tolerance = relativeTolerance * Math.max(Math.abs(value), 1e-300);
    while (lo <= hi) {
      const mid = (lo + hi) >> 1;
      const difference = values[mid]! - value;
      if (Math.abs(difference) <= tolerance) return mid;
      if (difference < 0) lo = mid + 1;
      else hi = mid - 1;
    }
    return -1;
  }
}

/**
 * Line and column (1-based) of a `JSON.parse` syntax error in `text`, read from the `position N` (V8) or
 * `line L column C` (SpiderMonkey) of its message; at the end of the text when the message names no position
 * (`Unexpected end of JSON input`).
 */
export function jsonErrorPosition(text: string, message: string): { line: number; column: number } {
  const lineColumn = /line (\d+) column (\d+)/.exec(message);
  if (lineColumn) return { line: Number(lineColumn[1]), column: Number(lineColumn[2]) };
  const position = /position (\d+)/.exec(message);
  const at = position ? Number(position[1]) : text.length;
  let line = 1;
  let start = 0;
  for (let k = 0; k < at && k < text.length; k++) {
    const c = text.charCodeAt(k);
    if (c === 10 || (c === 13 && text.charCodeAt(k + 1) !== 10)) {
      line++;
      start = k + 1;
    }
  }
  return { line, column: at - start + 1 };
}
