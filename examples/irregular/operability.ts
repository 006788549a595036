/**
 * Operability panel: a button runs the go / no-go table over Hs × Tp × heading in a Web Worker
 * (`operability.worker.ts`, which rebuilds the case's transfer function from the same data), a progress bar
 * follows it, and a heading selector shows one Hs × Tp slice of the result.
 */
import type { IrregularCase } from './cases.js';
import { criteriaOf, type OperabilityMessage, type OperabilityRequest } from './operability.worker.js';
import { createPanel, type Panel } from '../shared/panels.js';

/** Significant wave heights [m] and peak periods [s] of the table. */
const HS = [0.5, 1, 1.5, 2, 2.5, 3, 3.5, 4, 5, 6];
const TP = [5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 16, 18];
/** Duration of the short-term statistics the criteria use [s]. */
const DURATION_S = 10800;

/** The page parameters the table depends on (GUI units). */
export interface OperabilityParams {
  gamma: number;
  spreadingS: number;
  waveHeadingDeg: number;
  rollLimitDeg: number;
  accelerationLimit: number;
}

type OperabilityTable = Extract<OperabilityMessage, { type: 'result' }>['table'];

/** A computed table with the request it answers. */
interface OperabilityResult {
  request: OperabilityRequest;
  table: OperabilityTable;
  elapsedMs: number;
}

/** The worker's request for case `c` with parameters `p`. */
export function operabilityRequest(c: IrregularCase, p: OperabilityParams, id: number): OperabilityRequest {
  return {
    id,
    source: c.source,
    dofCount: c.dofCount,
    gamma: p.gamma,
    spreadingS: p.spreadingS,
    hs: HS,
    tp: TP,
    headingsDeg: c.headingsDeg,
    rollLimitDeg: p.rollLimitDeg,
    accelerationLimit: p.accelerationLimit,
    accelerationPoint: c.cranePoint,
    ...(c.hawser ? { hawser: c.hawser } : {}),
    durationS: DURATION_S,
  };
}

/** Index of the heading in `headingsDeg` nearest to `deg` (angles compared modulo 360°). */
function nearestHeading(headingsDeg: readonly number[], deg: number): number {
  const gap = (d: number): number => Math.abs((((d - deg) % 360) + 540) % 360 - 180);
  return headingsDeg.reduce((best, d, k) => (gap(d) < gap(headingsDeg[best]!) ? k : best), 0);
}

/** The Hs × Tp grid of heading `h` (`data-testid="operability-table"`): ✓ / ✗ cells, utilisation on hover. */
function operabilityGrid({ request, table: t }: OperabilityResult, h: number): HTMLTableElement {
  const grid = document.createElement('table');
  grid.dataset.testid = 'operability-table';
  grid.style.borderCollapse = 'collapse';
  const head = grid.createTHead().insertRow();
  const corner = document.createElement('th');
  corner.textContent = 'Hs \\ Tp';
  head.appendChild(corner);
  for (const tp of request.tp) {
    const th = document.createElement('th');
    th.textContent = String(tp);
    th.style.padding = '0 3px';
    head.appendChild(th);
  }
  const body = grid.createTBody();
  for (let i = request.hs.length - 1; i >= 0; i--) {
    const tr = body.insertRow();
    const th = document.createElement('th');
    th.textContent = String(request.hs[i]);
    tr.appendChild(th);
    for (let j = 0; j < request.tp.length; j++) {
      const at = (i * request.tp.length + j) * request.headingsDeg.length + h;
      const td = tr.insertCell();
      const go = t.go[at] === 1;
      td.textContent = go ? '✓' : '✗';
      td.title = `utilisation ${t.utilisation[at]!.toFixed(2)}; governing: ${t.criteria[t.governing[at]!]}`;
      td.style.background = go ? '#c8e6c9' : '#ffcdd2';
      td.style.textAlign = 'center';
      td.style.padding = '0 3px';
    }
  }
  return grid;
}

/** What the panel shows results of: the case and the page's live parameter values (read when a table is computed). */
interface Subject {
  case: IrregularCase;
  params: OperabilityParams;
}

/** The operability panel and its worker. */
export class OperabilityPanel {
  /** The panel (append `panel.root` to the page). */
  readonly panel: Panel = createPanel('Operability (Web Worker)');
  private readonly button = document.createElement('button');
  private readonly progress = document.createElement('progress');
  private readonly status = document.createElement('div');
  private readonly headingSelect = document.createElement('select');
  private readonly tableHolder = document.createElement('div');
  private subject: Subject | undefined;
  private worker: Worker | undefined;
  private requestId = 0;
  private result: OperabilityResult | undefined;
  private pending: { resolve: () => void; reject: (e: Error) => void } | undefined;

  constructor() {
    this.button.type = 'button';
    this.button.textContent = 'Compute operability table';
    this.button.dataset.testid = 'operability-run';
    this.progress.max = 1;
    this.progress.value = 0;
    this.progress.dataset.testid = 'operability-progress';
    this.progress.style.width = '100%';
    this.status.dataset.testid = 'operability-status';
    this.headingSelect.dataset.testid = 'operability-heading';
    this.panel.body.append(this.button, this.progress, this.status, this.headingSelect, this.tableHolder);
    this.headingSelect.addEventListener('change', () => this.showTable());
    this.button.addEventListener('click', () => void this.run().catch(() => undefined));
  }

  /** The case the next table is computed for, and the live parameter values it reads then. */
  setCase(c: IrregularCase, params: OperabilityParams): void {
    this.subject = { case: c, params };
  }

  /** Computes the table in a new worker (ending any running one); resolves when the table is shown. */
  run(): Promise<void> {
    const subject = this.subject;
    if (!subject) return Promise.reject(new Error('operability: the case is not loaded yet'));
    this.worker?.terminate();
    this.pending?.reject(new Error('operability: superseded by a new request'));
    const worker = new Worker(new URL('./operability.worker.ts', import.meta.url), { type: 'module' });
    this.worker = worker;
    const request = operabilityRequest(subject.case, subject.params, ++this.requestId);
    this.progress.value = 0;
    this.status.textContent = `Computing ${HS.length} Hs × ${TP.length} Tp × ${request.headingsDeg.length} headings …`;
    this.button.disabled = true;
    return new Promise<void>((resolve, reject) => {
      this.pending = { resolve, reject };
      worker.onmessage = (event: MessageEvent<OperabilityMessage>) => {
        const m = event.data;
        if (m.id !== request.id) return;
        if (m.type === 'progress') this.progress.value = m.fraction;
        else if (m.type === 'error') this.fail(`Operability failed: ${m.message}`, m.message);
        else this.done({ request, table: m.table, elapsedMs: m.elapsedMs }, subject.params.waveHeadingDeg);
      };
      worker.onerror = (e) => this.fail(`Operability worker error: ${e.message}`, e.message);
      worker.postMessage(request);
    });
  }

  private fail(text: string, message: string): void {
    this.status.textContent = text;
    this.button.disabled = false;
    const pending = this.pending;
    this.pending = undefined;
    pending?.reject(new Error(message));
  }

  private done(result: OperabilityResult, animatedHeadingDeg: number): void {
    this.progress.value = 1;
    this.result = result;
    const headings = result.request.headingsDeg;
    this.headingSelect.replaceChildren(...headings.map((d) => {
      const o = document.createElement('option');
      o.textContent = `heading ${d}°`;
      return o;
    }));
    // Show the heading nearest to the one animated.
    this.headingSelect.selectedIndex = nearestHeading(headings, animatedHeadingDeg);
    let go = 0;
    for (const v of result.table.go) go += v;
    this.status.textContent = `${result.table.go.length} cells in ${result.elapsedMs.toFixed(0)} ms: ${go} go, ${result.table.go.length - go} no-go.`;
    this.button.disabled = false;
    this.showTable();
    const pending = this.pending;
    this.pending = undefined;
    pending?.resolve();
  }

  private showTable(): void {
    if (!this.result) return;
    const legend = document.createElement('div');
    legend.textContent = `Criteria: ${this.result.table.criteria.join('; ')}. Hover a cell for its utilisation.`;
    this.tableHolder.replaceChildren(operabilityGrid(this.result, Math.max(0, this.headingSelect.selectedIndex)), legend);
  }

  /** Hook extensions: run the table, its last result as plain data, and the criteria's names. */
  hook(): { operability: () => Promise<void>; lastOperability: () => LastOperability | null; criteria: () => string[] } {
    return {
      operability: () => this.run(),
      lastOperability: () => {
        const r = this.result;
        if (!r) return null;
        const { hs, tp, headingsDeg } = r.request;
        return { hs, tp, headingsDeg, criteria: r.table.criteria, go: Array.from(r.table.go), utilisation: Array.from(r.table.utilisation), elapsedMs: r.elapsedMs, progress: this.progress.value };
      },
      criteria: () => (this.subject ? criteriaOf(operabilityRequest(this.subject.case, this.subject.params, 0)).criteria.map((c) => c.name) : []),
    };
  }
}

/** The last operability result as plain data (`go` 1/0 and utilisation per cell, Hs-major then Tp then heading). */
export interface LastOperability {
  hs: number[];
  tp: number[];
  headingsDeg: number[];
  criteria: string[];
  go: number[];
  utilisation: number[];
  elapsedMs: number;
  progress: number;
}
