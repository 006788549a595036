/**
 * The go / no-go table of a study's merged results (`vessel-hydro study merge`, read with `readStudyTable`): the
 * table's axes, the grid cells the file lacks, and a two-axis table in which every other axis is reduced to its worst
 * case (a cell is go only when every grid cell it covers is present and go) or held at one chosen value. Go is the
 * file's `go` column, or `value ≤ limit` on a value column chosen by the user (NaN is no go). Plain data, no DOM:
 * the page's panel (`studyFilePanel.ts`) draws it and the unit tests check it in Node.
 */
import type { StudyTable } from 'vessel-hydro';

/** One axis of the table (an axis column other than `cell` and `seed`). */
export interface StudyAxis {
  /** Column name in the file, e.g. `hs [m]`. */
  column: string;
  /** Short name (the study's axis name, e.g. `hs`, else the column name without its unit). */
  label: string;
  /** Unit ('' for none), from the metadata or the column name's brackets. */
  unit: string;
  /** The axis values in grid order: the metadata's, else the file's distinct values (numbers ascending). */
  values: (number | string)[];
  /** Index of the column in the table. */
  index: number;
}

/** How go is decided: the file's go column, or a value column against a limit (go = value ≤ limit). */
export type GoCriterion = { kind: 'go' } | { kind: 'limit'; column: string; limit: number };

/** One cell of the drawn table. */
export interface GoNoGoCell {
  /** 'no-go' when a covered grid cell is no go; else 'missing' when one is absent from the file; else 'go'. */
  state: 'go' | 'no-go' | 'missing';
  /** Grid cells the cell covers (the product of the reduced axes' sizes). */
  covered: number;
  /** Of those, present in the file. */
  present: number;
  /** Of those, no go. */
  noGo: number;
  /** Largest value of the criterion's column over the present cells (NaN for the go column or none). */
  worst: number;
}

/** The drawn table: row and column values and the cells, `cells[row][column]`. */
export interface GoNoGoTable {
  rowAxis: StudyAxis;
  columnAxis: StudyAxis | null;
  rowValues: (number | string)[];
  columnValues: (number | string)[];
  cells: GoNoGoCell[][];
}

/** Which two axes span the table and what the other axes are held at ('worst' = worst case over the axis). */
export interface GoNoGoOptions {
  rows: string;
  columns: string | null;
  /** By column name: a value of that axis, or 'worst'; an axis left out is reduced to its worst case. */
  fixed?: Readonly<Record<string, number | string>>;
  criterion: GoCriterion;
}

/** The unit in a column name's brackets (`line 1 tension max [N]` → `N`), or ''. */
export function columnUnit(name: string): string {
  return /\[([^\]]*)\]\s*$/.exec(name)?.[1] ?? '';
}

const withoutUnit = (name: string): string => name.replace(/\s*\[[^\]]*\]\s*$/, '');

/** The table's axes (its axis columns but `cell` and `seed`), in the metadata's order, else the file's. */
export function studyAxes(table: StudyTable): StudyAxis[] {
  const out: StudyAxis[] = [];
  const byColumn = new Map((table.metadata?.axes ?? []).map((a) => [a.column, a]));
  table.columns.forEach((c, index) => {
    if (c.role !== 'axis' || c.name === 'cell' || c.name === 'seed') return;
    const meta = byColumn.get(c.name);
    const data = table.data[index]!;
    let values: (number | string)[];
    if (meta) values = [...meta.values];
    else {
      values = [...new Set<number | string>(Array.from(data as ArrayLike<number | string>))];
      if (c.type === 'number') (values as number[]).sort((a, b) => a - b);
    }
    out.push({ column: c.name, label: meta?.name ?? withoutUnit(c.name), unit: meta?.unit ?? columnUnit(c.name), values, index });
  });
  if (table.metadata) out.sort((a, b) => table.metadata!.axes.findIndex((m) => m.column === a.column) - table.metadata!.axes.findIndex((m) => m.column === b.column));
  return out;
}

/** Default table axes: Hs down the rows and Tp across when the file has them, else its first two axes. */
export function defaultAxes(axes: readonly StudyAxis[]): { rows: string; columns: string | null } {
  const find = (name: string) => axes.find((a) => a.label.toLowerCase() === name || withoutUnit(a.column).toLowerCase() === name);
  const rows = find('hs') ?? axes[0];
  if (!rows) throw new Error('the table has no axis columns');
  const columns = find('tp') ?? axes.find((a) => a !== rows);
  return { rows: rows.column, columns: columns && columns !== rows ? columns.column : null };
}

/** The numeric value columns a limit can be put on. */
export function limitColumns(table: StudyTable): string[] {
  return table.columns.filter((c) => c.role === 'value' && c.type === 'number').map((c) => c.name);
}

/** Go (1) or no go (0) of every row: the go column (NaN = no go), or value ≤ limit (NaN = no go). */
export function rowsGo(table: StudyTable, criterion: GoCriterion): Uint8Array {
  const out = new Uint8Array(table.rows);
  const column = criterion.kind === 'go' ? table.columns.findIndex((c) => c.role === 'go') : table.columns.findIndex((c) => c.name === criterion.column);
  const data = table.data[column];
  if (!(data instanceof Float64Array)) throw new Error(criterion.kind === 'go' ? 'the table has no go column; choose a value and a limit' : `no number column "${criterion.column}"`);
  for (let r = 0; r < table.rows; r++) out[r] = criterion.kind === 'go' ? (data[r] === 1 ? 1 : 0) : data[r]! <= criterion.limit ? 1 : 0;
  return out;
}

/** Position of every row in the grid of `axes` (mixed radix, the first axis slowest), −1 for a row off the grid. */
function gridIndex(table: StudyTable, axes: readonly StudyAxis[]): Int32Array {
  const lookups = axes.map((a) => new Map<number | string, number>(a.values.map((v, i) => [v, i])));
  const out = new Int32Array(table.rows);
  for (let r = 0; r < table.rows; r++) {
    let index = 0;
    for (let k = 0; k < axes.length && index >= 0; k++) {
      const at = lookups[k]!.get((table.data[axes[k]!.index] as ArrayLike<number | string>)[r]!);
      index = at === undefined ? -1 : index * axes[k]!.values.length + at;
    }
    out[r] = index;
  }
  return out;
}

/** The larger of two values, NaN (an unknown value) winning. */
const worstOf = (a: number, b: number): number => (Number.isNaN(a) || Number.isNaN(b) ? NaN : Math.max(a, b));

/** The grid cells present in the file: go only when every row of the cell is go, with the worst value. */
function gridCells(table: StudyTable, axes: readonly StudyAxis[], criterion: GoCriterion): Map<number, { go: boolean; worst: number }> {
  const go = rowsGo(table, criterion);
  const index = gridIndex(table, axes);
  const values = criterion.kind === 'limit' ? (table.data[table.columns.findIndex((c) => c.name === criterion.column)] as Float64Array) : undefined;
  const cells = new Map<number, { go: boolean; worst: number }>();
  for (let r = 0; r < table.rows; r++) {
    if (index[r]! < 0) continue;
    const cell = cells.get(index[r]!) ?? { go: true, worst: -Infinity };
    cell.go &&= go[r] === 1;
    cell.worst = worstOf(cell.worst, values ? values[r]! : -Infinity);
    cells.set(index[r]!, cell);
  }
  return cells;
}

/** Number of grid cells (the product of the axes' sizes) and the ones the file lacks (count and up to `examples` named). */
export function missingCells(table: StudyTable, axes: readonly StudyAxis[], examples = 5): { total: number; missing: number; examples: string[] } {
  const total = axes.reduce((n, a) => n * a.values.length, 1);
  const present = new Set(Array.from(gridIndex(table, axes)).filter((i) => i >= 0));
  const named: string[] = [];
  for (let i = 0; i < total && named.length < examples && present.size < total; i++) {
    if (present.has(i)) continue;
    let rest = i;
    const parts: string[] = [];
    for (let k = axes.length - 1; k >= 0; k--) {
      const a = axes[k]!;
      parts.unshift(`${a.label} ${String(a.values[rest % a.values.length])}${a.unit ? ` ${a.unit}` : ''}`);
      rest = Math.floor(rest / a.values.length);
    }
    named.push(parts.join(', '));
  }
  return { total, missing: total - present.size, examples: named };
}

/** The go / no-go table of `table` over `options.rows` × `options.columns`, the other axes reduced or held. */
export function goNoGoTable(table: StudyTable, axes: readonly StudyAxis[], options: GoNoGoOptions): GoNoGoTable {
  const rowK = axes.findIndex((a) => a.column === options.rows);
  const columnK = options.columns === null ? -1 : axes.findIndex((a) => a.column === options.columns);
  if (rowK < 0 || (options.columns !== null && (columnK < 0 || columnK === rowK))) throw new Error('choose two different axes of the table');
  const held = axes.map((a, k) => {
    const v = k === rowK || k === columnK ? 'worst' : (options.fixed?.[a.column] ?? 'worst');
    return v === 'worst' ? -1 : a.values.indexOf(v);
  });
  const covered = axes.reduce((n, a, k) => (k === rowK || k === columnK || held[k]! >= 0 ? n : n * a.values.length), 1);
  const rowValues = axes[rowK]!.values;
  const columnValues = columnK >= 0 ? axes[columnK]!.values : [''];
  const cells = rowValues.map(() => columnValues.map((): GoNoGoCell => ({ state: 'go', covered, present: 0, noGo: 0, worst: -Infinity })));
  for (const [index, cell] of gridCells(table, axes, options.criterion)) {
    let rest = index;
    const at = new Array<number>(axes.length);
    for (let k = axes.length - 1; k >= 0; k--) {
      at[k] = rest % axes[k]!.values.length;
      rest = Math.floor(rest / axes[k]!.values.length);
    }
    if (held.some((h, k) => h >= 0 && at[k] !== h)) continue;
    const target = cells[at[rowK]!]![columnK >= 0 ? at[columnK]! : 0]!;
    target.present++;
    if (!cell.go) target.noGo++;
    target.worst = worstOf(target.worst, cell.worst);
  }
  for (const row of cells) {
    for (const c of row) {
      c.state = c.noGo > 0 ? 'no-go' : c.present < c.covered ? 'missing' : 'go';
      if (options.criterion.kind === 'go' || c.present === 0) c.worst = NaN;
    }
  }
  return { rowAxis: axes[rowK]!, columnAxis: columnK >= 0 ? axes[columnK]! : null, rowValues, columnValues: columnK >= 0 ? columnValues : [], cells };
}
