/**
 * "Open study results…" panel of the operations page: reads the merged table of a study (`vessel-hydro study merge`,
 * `.parquet` or `.csv`) with the library's `readStudyTable` and draws its go / no-go table (`studyTable.ts`): the
 * user picks the row and column axes, holds each other axis at a value or reduces it to its worst case, and, with no
 * `go` column (or by choice), a value column and a limit (go = value ≤ limit). A file that cannot be read leaves the
 * previous table in place and says why.
 */
import { readStudyTable, type StudyTable } from 'vessel-hydro';
import { formatNumber } from '../shared/format.js';
import { checkUpload } from '../shared/upload.js';
import { columnUnit, defaultAxes, goNoGoTable, limitColumns, missingCells, studyAxes, type GoCriterion, type GoNoGoTable, type StudyAxis } from './studyTable.js';

/** What the panel shows, for the page's hook. */
export interface StudyFileState {
  /** Files handled so far (read or refused). */
  loads: number;
  fileName: string;
  /** Rows of the file and cells of its grid, and the grid cells it lacks. */
  rows: number;
  total: number;
  missing: number;
  axes: string[];
  rowAxis: string;
  columnAxis: string | null;
  /** Held axes (by column) and their value; the others are reduced to their worst case. */
  fixed: Record<string, number | string>;
  criterion: GoCriterion | null;
  /** The drawn table: axis values and per cell its state and text, `[row][column]` in the axes' order. */
  table: { rowValues: (number | string)[]; columnValues: (number | string)[]; states: string[][]; texts: string[][] } | null;
  /** The last message (file summary) and error (a refused file), as shown. */
  message: string;
  error: string;
}

const ACCEPT = ['.parquet', '.csv'];
const WORST = 'worst';

function element<K extends keyof HTMLElementTagNameMap>(tag: K, text = '', className = ''): HTMLElementTagNameMap[K] {
  const e = document.createElement(tag);
  if (text) e.textContent = text;
  if (className) e.className = className;
  return e;
}

function select(testId: string, options: readonly [value: string, label: string][], value: string): HTMLSelectElement {
  const s = element('select');
  s.dataset.testid = testId;
  for (const [v, label] of options) {
    const o = element('option', label);
    o.value = v;
    s.appendChild(o);
  }
  s.value = value;
  return s;
}

/** The median of the finite values of a column (the default limit), or 0. */
function medianOf(data: Float64Array): number {
  const finite = Array.from(data).filter(Number.isFinite).sort((a, b) => a - b);
  return finite.length ? Number(formatNumber(finite[Math.floor(finite.length / 2)]!, 3)) : 0;
}

/** The panel: the file input, the controls, the message and the table. */
export class StudyFilePanel {
  readonly element: HTMLDivElement = element('div', '', 'vh-panel');
  readonly input: HTMLInputElement = element('input');
  private readonly message = element('div', '', 'vh-message');
  private readonly controls = element('div', '', 'vh-row ops-study-controls');
  private readonly grid = element('div', '', 'ops-study-grid');
  private table: StudyTable | undefined;
  private axes: StudyAxis[] = [];
  private state_: StudyFileState = { loads: 0, fileName: '', rows: 0, total: 0, missing: 0, axes: [], rowAxis: '', columnAxis: null, fixed: {}, criterion: null, table: null, message: '', error: '' };
  private summary = '';

  constructor() {
    this.element.dataset.testid = 'study-file-panel';
    const title = element('div', 'Study results: go / no go (vessel-hydro study merge)', 'vh-panel-title');
    const label = element('label', 'Open study results… (.parquet, .csv) ', 'vh-upload-label');
    this.input.type = 'file';
    this.input.accept = ACCEPT.join(',');
    this.input.dataset.testid = 'study-file';
    label.appendChild(this.input);
    this.message.dataset.testid = 'study-file-message';
    this.message.setAttribute('role', 'status');
    this.message.textContent = 'The merged table of a study (npx vessel-hydro study run, then study merge): its go / no-go cells over two of its axes.';
    this.element.append(title, label, this.message, this.controls, this.grid);
    this.input.addEventListener('change', () => {
      const file = this.input.files?.[0];
      if (file) void this.open(file).finally(() => (this.input.value = ''));
    });
  }

  /** Reads `file`; on success replaces the table, else shows the error and keeps the previous table. */
  async open(file: File): Promise<void> {
    try {
      const problem = checkUpload(file, ACCEPT);
      if (problem) throw new Error(problem);
      const table = await readStudyTable(new Uint8Array(await file.arrayBuffer()), file.name);
      const axes = studyAxes(table);
      if (axes.length === 0) throw new Error(`${file.name}: the table has no axis columns (cell, the study's axes, seed come first); nothing to draw.`);
      const go = table.columns.some((c) => c.role === 'go');
      const values = limitColumns(table);
      if (!go && values.length === 0) throw new Error(`${file.name}: the table has neither a go column nor a number column to put a limit on.`);
      const { rows, columns } = defaultAxes(axes);
      const criterion: GoCriterion = go ? { kind: 'go' } : { kind: 'limit', column: values[0]!, limit: medianOf(table.data[table.columns.findIndex((c) => c.name === values[0])] as Float64Array) };
      const missing = missingCells(table, axes);
      this.table = table;
      this.axes = axes;
      this.summary = `${file.name}: ${table.rows} rows, ${missing.total} cells over ${axes.map((a) => `${a.label} (${a.values.length})`).join(' × ')}${table.metadata ? `, study "${table.metadata.name}" (${table.metadata.kind})` : ''}.`;
      const missingText = missing.missing > 0 ? ` Incomplete: ${missing.missing} of ${missing.total} cells missing (${missing.examples.join('; ')}${missing.missing > missing.examples.length ? '; …' : ''}).` : '';
      this.state_ = { ...this.state_, fileName: file.name, rows: table.rows, total: missing.total, missing: missing.missing, axes: axes.map((a) => a.column), rowAxis: rows, columnAxis: columns, fixed: {}, criterion, error: '' };
      this.say(this.summary + missingText, missing.missing > 0 ? 'vh-warn' : 'vh-ok');
      this.buildControls();
      this.draw();
    } catch (e) {
      const text = e instanceof Error ? e.message : String(e);
      this.state_.error = text;
      this.say(`${text}${this.table ? ` The table of ${this.state_.fileName} stays shown.` : ''}`, 'vh-error');
    } finally {
      this.state_.loads++;
    }
  }

  /** The state for the hook. */
  state(): StudyFileState {
    return structuredClone(this.state_);
  }

  private say(text: string, kind: 'vh-ok' | 'vh-warn' | 'vh-error'): void {
    this.message.className = `vh-message ${kind}`;
    this.message.textContent = text;
    this.state_.message = text;
  }

  /** The axis, hold and criterion selects for the current table. */
  private buildControls(): void {
    const table = this.table!;
    const s = this.state_;
    const axisOptions = this.axes.map((a): [string, string] => [a.column, a.column]);
    const rows = select('study-rows', axisOptions, s.rowAxis);
    const columns = select('study-columns', [...axisOptions, ['', '— none —']], s.columnAxis ?? '');
    const holds = this.axes.map((a) => {
      const hold = select(`study-hold-${a.label}`, [[WORST, `${a.label}: worst case`], ...a.values.map((v): [string, string] => [String(v), `${a.label} = ${String(v)}${a.unit ? ` ${a.unit}` : ''}`])], WORST);
      hold.addEventListener('change', () => {
        if (hold.value === WORST) delete s.fixed[a.column];
        else s.fixed[a.column] = a.values.find((v) => String(v) === hold.value)!;
        this.draw();
      });
      return { axis: a, hold };
    });
    const go = table.columns.some((c) => c.role === 'go');
    const criterion = select('study-criterion', [...(go ? [['', 'go column'] as [string, string]] : []), ...limitColumns(table).map((c): [string, string] => [c, `${c} ≤ limit`])], s.criterion?.kind === 'limit' ? s.criterion.column : '');
    const limit = element('input');
    limit.type = 'number';
    limit.step = 'any';
    limit.dataset.testid = 'study-limit';
    limit.className = 'ops-study-limit';
    const unit = element('span', '', 'ops-note');
    unit.dataset.testid = 'study-limit-unit';
    const showLimit = (): void => {
      const c = s.criterion;
      limit.hidden = unit.hidden = c?.kind !== 'limit';
      if (c?.kind === 'limit') {
        limit.value = String(c.limit);
        unit.textContent = columnUnit(c.column) || '(no unit)';
      }
    };
    const showHolds = (): void => holds.forEach(({ axis, hold }) => (hold.hidden = axis.column === s.rowAxis || axis.column === s.columnAxis));
    rows.addEventListener('change', () => {
      s.rowAxis = rows.value;
      if (s.columnAxis === s.rowAxis) columns.value = s.columnAxis = this.axes.find((a) => a.column !== s.rowAxis)?.column ?? '';
      if (!s.columnAxis) s.columnAxis = null;
      showHolds();
      this.draw();
    });
    columns.addEventListener('change', () => {
      s.columnAxis = columns.value || null;
      if (s.columnAxis === s.rowAxis) rows.value = s.rowAxis = this.axes.find((a) => a.column !== s.columnAxis)!.column;
      showHolds();
      this.draw();
    });
    criterion.addEventListener('change', () => {
      const name = criterion.value;
      s.criterion = name === '' ? { kind: 'go' } : { kind: 'limit', column: name, limit: medianOf(table.data[table.columns.findIndex((c) => c.name === name)] as Float64Array) };
      showLimit();
      this.draw();
    });
    limit.addEventListener('input', () => {
      if (s.criterion?.kind === 'limit' && limit.value !== '' && Number.isFinite(Number(limit.value))) {
        s.criterion = { ...s.criterion, limit: Number(limit.value) };
        this.draw();
      }
    });
    showLimit();
    showHolds();
    const labelled = (text: string, ...inputs: HTMLElement[]): HTMLSpanElement => {
      const span = element('span', text, 'ops-note');
      span.append(...inputs);
      return span;
    };
    this.controls.replaceChildren(labelled('rows ', rows), labelled('columns ', columns), ...holds.map((h) => h.hold), labelled('go: ', criterion, limit, unit));
  }

  /** Draws the table for the current choices (largest row value on top, as the study panel above). */
  private draw(): void {
    const s = this.state_;
    const t = goNoGoTable(this.table!, this.axes, { rows: s.rowAxis, columns: s.columnAxis, fixed: s.fixed, criterion: s.criterion! });
    const limit = s.criterion?.kind === 'limit';
    const text = (c: GoNoGoTable['cells'][number][number]): string => (limit ? (c.present > 0 ? formatNumber(c.worst, 3) : '?') : c.state === 'go' ? 'go' : c.state === 'no-go' ? 'no go' : '?');
    const texts = t.cells.map((row) => row.map(text));
    s.table = { rowValues: t.rowValues, columnValues: t.columnValues, states: t.cells.map((row) => row.map((c) => c.state)), texts };
    const table = element('table', '', 'ops-grid');
    table.dataset.testid = 'study-go-table';
    const held = this.axes.filter((a) => a !== t.rowAxis && a !== t.columnAxis).map((a) => `${a.label} ${a.column in s.fixed ? `= ${String(s.fixed[a.column])}${a.unit ? ` ${a.unit}` : ''}` : 'worst case'}`);
    const criterion = s.criterion?.kind === 'limit' ? `${s.criterion.column} ≤ ${s.criterion.limit}${columnUnit(s.criterion.column) ? ` ${columnUnit(s.criterion.column)}` : ''} (largest value${columnUnit(s.criterion.column) ? ` in ${columnUnit(s.criterion.column)}` : ''} shown)` : 'go column';
    const caption = element('div', `${criterion}${held.length ? `; ${held.join(', ')}` : ''}`, 'ops-note');
    caption.dataset.testid = 'study-go-caption';
    const head = table.createTHead().insertRow();
    head.appendChild(element('th', t.columnAxis ? `${t.rowAxis.label} \\ ${t.columnAxis.label}${t.columnAxis.unit ? ` [${t.columnAxis.unit}]` : ''}` : t.rowAxis.label));
    for (const v of t.columnAxis ? t.columnValues : ['']) head.appendChild(element('th', String(v)));
    const body = table.createTBody();
    const order = t.rowValues.map((_, i) => i);
    if (t.rowValues.every((v) => typeof v === 'number')) order.reverse();
    for (const i of order) {
      const tr = body.insertRow();
      tr.appendChild(element('th', `${String(t.rowValues[i])}${t.rowAxis.unit ? ` ${t.rowAxis.unit}` : ''}`));
      t.cells[i]!.forEach((c, j) => {
        const td = tr.insertCell();
        td.textContent = texts[i]![j]!;
        td.className = c.state === 'go' ? 'ops-under' : c.state === 'no-go' ? 'ops-over' : 'ops-missing';
        td.dataset.state = c.state;
        td.dataset.row = String(t.rowValues[i]);
        td.dataset.column = t.columnAxis ? String(t.columnValues[j]) : '';
        td.title = `${c.present} of ${c.covered} cells in the file, ${c.noGo} no go`;
      });
    }
    this.grid.replaceChildren(caption, table);
  }
}
