/**
 * The running statistics table of the operations page (`data-testid="operations-statistics"`): for every
 * measured channel the time-domain mean, standard deviation, smallest and largest value so far, next to the linear
 * frequency-domain prediction of the same quantity (rest value plus drift offset, standard deviation, most probable smallest and
 * largest value in the same duration), in the units the page shows. Cells are created once and updated in place.
 */
import { downloadButton, toCsv, type DownloadFile } from '../shared/download.js';
import { createPanel, type Panel } from '../shared/panels.js';
import type { ChannelSummary } from 'vessel-hydro';
import type { ShownChannel } from './channels.js';

const HEADERS = ['quantity', 'unit', 'TD mean', 'TD std', 'TD min', 'TD max', 'FD mean', 'FD std', 'FD min', 'FD max'];
const FIELDS = ['mean', 'std', 'min', 'max'] as const;

/** Formats a value with about four significant digits (— for none). */
export function formatStat(value: number | undefined): string {
  if (value === undefined || !Number.isFinite(value)) return '—';
  const a = Math.abs(value);
  if (a !== 0 && (a < 1e-3 || a >= 1e6)) return value.toExponential(2);
  return value.toFixed(a >= 1000 ? 0 : a >= 100 ? 1 : a >= 1 ? 2 : 3);
}

/** The table panel; `show` refreshes it. */
export class StatisticsPanel {
  readonly panel: Panel;
  private readonly table: HTMLTableElement;
  private readonly note: HTMLDivElement;
  private readonly meanNote: HTMLDivElement;
  private cells: HTMLTableCellElement[][] = [];
  private channels: readonly ShownChannel[] = [];
  /** What `show` last put in the table, in the shown units (full precision), for the downloads. */
  private shown: { seconds: number; rows: { quantity: string; unit: string; td: number[]; fd: number[] }[] } | null = null;

  constructor() {
    this.panel = createPanel('Statistics: time domain (TD) vs linear frequency domain (FD)');
    this.panel.root.dataset.testid = 'operations-statistics-panel';
    this.note = document.createElement('div');
    this.note.className = 'ops-note';
    this.meanNote = document.createElement('div');
    this.meanNote.className = 'ops-note';
    this.meanNote.dataset.testid = 'operations-fd-mean-note';
    this.table = document.createElement('table');
    this.table.className = 'ops-table';
    this.table.dataset.testid = 'operations-statistics';
    const head = this.table.createTHead().insertRow();
    for (const h of HEADERS) {
      const th = document.createElement('th');
      th.textContent = h;
      head.appendChild(th);
    }
    this.table.createTBody();
    const exports = document.createElement('div');
    exports.className = 'vh-row';
    exports.append('Download the table:', downloadButton('CSV', 'operations-statistics-csv', () => this.file('csv')), downloadButton('JSON', 'operations-statistics-json', () => this.file('json')));
    this.panel.body.append(this.note, this.table, this.meanNote, exports);
  }

  /** Rows for `channels` (a new run layout). */
  setChannels(channels: readonly ShownChannel[]): void {
    this.channels = channels;
    const body = this.table.tBodies[0]!;
    body.replaceChildren();
    this.cells = channels.map((c) => {
      const tr = body.insertRow();
      tr.dataset.channel = c.name;
      const cells = HEADERS.map(() => tr.insertCell());
      cells[0]!.textContent = c.name;
      cells[1]!.textContent = c.shownUnit;
      return cells;
    });
  }

  /** The line under the table saying what the FD mean holds (rest value, drift offset). */
  setMeanNote(text: string): void {
    this.meanNote.textContent = text;
  }

  /** Shows time-domain statistics (by channel index) and the prediction (by channel name) after `seconds` of record. */
  show(timeDomain: readonly (ChannelSummary | undefined)[], prediction: ReadonlyMap<string, ChannelSummary>, seconds: number, text: string): void {
    this.note.textContent = text || `Statistics over ${seconds.toFixed(0)} s after the ramp; FD min, max = most probable extremes in the same time.`;
    const rows = this.channels.map((c, i) => {
      const td = timeDomain[i];
      const fd = prediction.get(c.name);
      const row = this.cells[i]!;
      const s = c.shownScale;
      const values = { quantity: c.name, unit: c.shownUnit, td: FIELDS.map((field) => (td ? td[field] * s : NaN)), fd: FIELDS.map((field) => (fd ? fd[field] * s : NaN)) };
      FIELDS.forEach((_, k) => {
        row[2 + k]!.textContent = formatStat(values.td[k]);
        row[6 + k]!.textContent = formatStat(values.fd[k]);
      });
      return values;
    });
    this.shown = { seconds, rows };
  }

  /** The table as last shown, as a CSV or JSON file (values in the shown units at full precision; empty / null for —). */
  file(kind: 'csv' | 'json'): DownloadFile | null {
    const shown = this.shown;
    if (!shown) return null;
    if (kind === 'csv') return { name: 'operations-statistics.csv', type: 'text/csv', text: toCsv(HEADERS, shown.rows.map((r) => [r.quantity, r.unit, ...r.td, ...r.fd])) };
    const stat = (v: number[]): Record<string, number | null> => Object.fromEntries(FIELDS.map((f, k) => [f, Number.isFinite(v[k]) ? v[k]! : null]));
    const rows = shown.rows.map((r) => ({ quantity: r.quantity, unit: r.unit, timeDomain: stat(r.td), prediction: stat(r.fd) }));
    return { name: 'operations-statistics.json', type: 'application/json', text: `${JSON.stringify({ recordedSeconds: shown.seconds, rows }, null, 1)}\n` };
  }
}
