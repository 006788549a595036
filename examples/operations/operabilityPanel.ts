/**
 * Operability panel of the operations page: the largest hawser tension over Hs × Tp × heading from time-domain
 * runs of the page's current settings (`operability.worker.ts`), in as many Web Workers as the machine has cores
 * (at most 8), with a progress bar and Cancel. Each cell shows its largest tension [kN], red above the allowed
 * tension (MBL / safety factor), green below.
 */
import { HAWSER_BREAKING_LOAD } from '../imported/offloadingState.js';
import { SAFETY_FACTOR, type OperationSettings } from './settings.js';
import { allowedTension, splitCells, studyCells, type CellResult, type StudyRequest } from './study.js';
import type { WorkerMessage, WorkerRequest } from './operability.worker.js';
import { downloadButton, toCsv, type DownloadFile } from '../shared/download.js';

/** The grid of the page's study. */
export const STUDY_HS = [1, 2, 3, 4];
export const STUDY_TP = [8, 10, 12, 14];
export const STUDY_HEADINGS_DEG = [150, 180, 210];
/** Durations offered per cell [s]. */
export const STUDY_DURATIONS: readonly { label: string; seconds: number }[] = [
  { label: '2 min', seconds: 120 },
  { label: '10 min', seconds: 600 },
  { label: '30 min', seconds: 1800 },
  { label: '3 h', seconds: 10800 },
];

/** The study's state for the hook. */
export interface StudyState {
  running: boolean;
  done: number;
  total: number;
  progress: number;
  workers: number;
  request: StudyRequest | null;
  results: (CellResult | null)[];
  message: string;
}

function element<K extends keyof HTMLElementTagNameMap>(tag: K, text = '', className = ''): HTMLElementTagNameMap[K] {
  const e = document.createElement(tag);
  if (text) e.textContent = text;
  if (className) e.className = className;
  return e;
}

/** The panel (`element`), its workers and the last result. */
export class OperabilityPanel {
  readonly element: HTMLDivElement = element('div', '', 'vh-panel');
  private readonly runButton = element('button', 'Run study');
  private readonly cancelButton = element('button', 'Cancel');
  private readonly duration = element('select');
  private readonly progress = element('progress', '', 'ops-progress');
  private readonly message = element('div', '', 'ops-note');
  private readonly grid = element('div');
  private workers: Worker[] = [];
  private requestId = 0;
  private fractions: number[] = [];
  private state_: StudyState = { running: false, done: 0, total: 0, progress: 0, workers: 0, request: null, results: [], message: '' };

  constructor(private readonly settings: () => OperationSettings | undefined) {
    this.element.dataset.testid = 'operability-panel';
    const title = element('div', 'Operability: largest hawser tension in time-domain runs', 'vh-panel-title');
    const row = element('div', '', 'vh-row');
    for (const d of STUDY_DURATIONS) {
      const o = element('option', `${d.label} per cell`);
      o.value = String(d.seconds);
      this.duration.appendChild(o);
    }
    this.duration.dataset.testid = 'operability-duration';
    this.runButton.dataset.testid = 'operability-run';
    this.cancelButton.dataset.testid = 'operability-cancel';
    this.cancelButton.disabled = true;
    this.progress.max = 1;
    this.progress.value = 0;
    this.progress.dataset.testid = 'operability-progress';
    this.message.dataset.testid = 'operability-message';
    this.message.textContent = `${STUDY_HS.length} Hs × ${STUDY_TP.length} Tp × ${STUDY_HEADINGS_DEG.length} headings with the current settings; allowed tension MBL/${SAFETY_FACTOR} = ${(allowedTension(HAWSER_BREAKING_LOAD, SAFETY_FACTOR) / 1e3).toFixed(0)} kN.`;
    row.append(this.duration, this.runButton, this.cancelButton, downloadButton('CSV', 'operability-csv', () => this.file('csv')), downloadButton('JSON', 'operability-json', () => this.file('json')));
    this.element.append(title, row, this.progress, this.message, this.grid);
    this.runButton.addEventListener('click', () => void this.run(Number(this.duration.value)).catch(() => undefined));
    this.cancelButton.addEventListener('click', () => this.cancel());
  }

  /** The page's settings changed (a running study keeps the settings it started with). */
  setSettings(_settings: OperationSettings): void {
    if (!this.state_.running && this.state_.request) this.message.textContent = 'Settings changed since the last study; run it again for the new ones.';
  }

  /** Runs the study for `duration` s per cell; resolves when every cell is done (rejects on an error or Cancel). */
  run(duration: number, grid: { hs?: number[]; tp?: number[]; headingsDeg?: number[] } = {}): Promise<void> {
    const base = this.settings();
    if (!base) return Promise.reject(new Error('operability: the case is not loaded yet'));
    this.stopWorkers();
    const request: StudyRequest = { hs: grid.hs ?? STUDY_HS, tp: grid.tp ?? STUDY_TP, headingsDeg: grid.headingsDeg ?? STUDY_HEADINGS_DEG, base, duration };
    const cells = studyCells(request);
    const parts = splitCells(cells, Math.min(8, navigator.hardwareConcurrency || 2));
    const id = ++this.requestId;
    this.fractions = cells.map(() => 0);
    this.state_ = { running: true, done: 0, total: cells.length, progress: 0, workers: parts.length, request, results: cells.map(() => null), message: '' };
    this.runButton.disabled = true;
    this.cancelButton.disabled = false;
    this.progress.value = 0;
    this.say(`Running ${cells.length} cells of ${duration} s in ${parts.length} workers …`);
    this.draw();
    const started = performance.now();
    return new Promise<void>((resolve, reject) => {
      let finished = 0;
      const fail = (text: string): void => {
        this.stopWorkers();
        this.finish(text);
        reject(new Error(text));
      };
      this.workers = parts.map((part) => {
        const worker = new Worker(new URL('./operability.worker.ts', import.meta.url), { type: 'module' });
        worker.onmessage = (event: MessageEvent<WorkerMessage>) => {
          const m = event.data;
          if (m.id !== id) return;
          if (m.type === 'progress') {
            this.fractions[m.index] = m.fraction;
            this.updateProgress();
          } else if (m.type === 'cell') {
            this.fractions[m.result.index] = 1;
            this.state_.results[m.result.index] = m.result;
            this.state_.done++;
            this.updateProgress();
            this.draw();
          } else if (m.type === 'error') {
            fail(`Study failed: ${m.message}`);
          } else if (++finished === parts.length) {
            this.stopWorkers();
            this.finish(`${cells.length} cells in ${((performance.now() - started) / 1000).toFixed(1)} s (${parts.length} workers).`);
            resolve();
          }
        };
        worker.onerror = (e) => fail(`Study worker error: ${e.message}`);
        const message: WorkerRequest = { id, request, cells: part };
        worker.postMessage(message);
        return worker;
      });
      this.cancelled = () => {
        this.finish(`Cancelled after ${this.state_.done} of ${cells.length} cells.`);
        reject(new Error('operability: cancelled'));
      };
    });
  }

  private cancelled: (() => void) | undefined;

  /** Stops a running study (its workers are terminated; finished cells stay shown). */
  cancel(): void {
    if (!this.state_.running) return;
    this.stopWorkers();
    const cancelled = this.cancelled;
    this.cancelled = undefined;
    cancelled?.();
  }

  /**
   * The finished cells of the last study as a CSV or JSON file: heading, Hs, Tp, the largest hawser tension and
   * fender load [kN] at full precision, and whether the tension is over the allowed one (null before a study).
   */
  file(kind: 'csv' | 'json'): DownloadFile | null {
    const request = this.state_.request;
    if (!request) return null;
    const allowed = allowedTension(HAWSER_BREAKING_LOAD, SAFETY_FACTOR);
    const cells = studyCells(request).flatMap((cell) => {
      const r = this.state_.results[cell.index];
      return r ? [{ headingDeg: cell.headingDeg, hs: cell.hs, tp: cell.tp, maxHawserTensionKN: r.maxHawserTension / 1e3, maxFenderLoadKN: r.maxFenderLoad / 1e3, overAllowed: r.maxHawserTension > allowed }] : [];
    });
    if (kind === 'csv') {
      const header = ['heading [deg]', 'Hs [m]', 'Tp [s]', 'max hawser tension [kN]', 'max fender load [kN]', 'over allowed'];
      return { name: 'operability.csv', type: 'text/csv', text: toCsv(header, cells.map((c) => [c.headingDeg, c.hs, c.tp, c.maxHawserTensionKN, c.maxFenderLoadKN, c.overAllowed ? 'yes' : 'no'])) };
    }
    const study = { durationSeconds: request.duration, hs: request.hs, tp: request.tp, headingsDeg: request.headingsDeg, settings: request.base, allowedTensionKN: allowed / 1e3 };
    return { name: 'operability.json', type: 'application/json', text: `${JSON.stringify({ study, done: cells.length, total: this.state_.total, cells }, null, 1)}\n` };
  }

  /** The state for the hook. */
  state(): StudyState {
    return { ...this.state_, results: [...this.state_.results] };
  }

  private stopWorkers(): void {
    for (const w of this.workers) w.terminate();
    this.workers = [];
  }

  private finish(text: string): void {
    this.state_.running = false;
    this.runButton.disabled = false;
    this.cancelButton.disabled = true;
    this.say(text);
  }

  private say(text: string): void {
    this.state_.message = text;
    this.message.textContent = text;
  }

  private updateProgress(): void {
    const total = this.fractions.length;
    const sum = this.fractions.reduce((a, b) => a + b, 0);
    this.state_.progress = total > 0 ? sum / total : 0;
    this.progress.value = this.state_.progress;
  }

  /** One Hs × Tp table per heading: largest hawser tension [kN] of each finished cell. */
  private draw(): void {
    const request = this.state_.request;
    if (!request) return;
    const allowed = allowedTension(HAWSER_BREAKING_LOAD, SAFETY_FACTOR);
    const tables = request.headingsDeg.map((heading, h) => {
      const t = element('table', '', 'ops-grid');
      t.dataset.testid = `operability-grid-${heading}`;
      const caption = t.createCaption();
      caption.textContent = `heading ${heading}°: max hawser tension [kN]`;
      const head = t.createTHead().insertRow();
      head.appendChild(element('th', 'Hs \\ Tp'));
      for (const tp of request.tp) head.appendChild(element('th', String(tp)));
      const body = t.createTBody();
      for (let i = request.hs.length - 1; i >= 0; i--) {
        const tr = body.insertRow();
        tr.appendChild(element('th', String(request.hs[i])));
        request.tp.forEach((_, j) => {
          const td = tr.insertCell();
          const r = this.state_.results[(i * request.tp.length + j) * request.headingsDeg.length + h];
          if (!r) {
            td.textContent = '…';
            return;
          }
          td.textContent = (r.maxHawserTension / 1e3).toFixed(0);
          td.className = r.maxHawserTension > allowed ? 'ops-over' : 'ops-under';
        });
      }
      return t;
    });
    const holder = element('div', '', 'vh-row');
    holder.append(...tables);
    this.grid.replaceChildren(holder);
  }
}
