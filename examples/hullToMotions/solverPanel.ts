/**
 * Solve panel of the hull-to-motions page: a Solve button, a progress bar, a Cancel button and a status line
 * around a small pool of Web Workers per run: one per core (`navigator.hardwareConcurrency`, at most
 * {@link MAX_WORKERS}, at most one per period), the periods split over them interleaved (`splitInterleaved`),
 * their progress summed into one bar that moves after every period, and their parts merged into one HydroDatabase
 * (`mergeByPeriod`, as the `vessel-hydro bem` command merges its worker threads'). A new run or Cancel terminates
 * every worker of the running one, so nothing of it arrives.
 */
import { splitInterleaved, type DatabaseData, type HydroDatabase, type HydroWarning } from 'vessel-hydro';
import { createPanel, type Panel } from '../shared/panels.js';
import { databaseFromParts, type SolveMessage, type SolveRequest, type WorkerJob } from './protocol.js';

/**
 * Most workers one run starts. Each holds its own influence matrices (about 50 MB for 1,000 panels) and repeats
 * the frequency-independent set-up (about a tenth of a 20-period solve), so more than 4 gains little.
 */
export const MAX_WORKERS = 4;

/** Workers for a run of `periodCount` periods on `cores` logical cores (`navigator.hardwareConcurrency`). */
export function poolSize(periodCount: number, cores: number | undefined): number {
  const c = Number.isFinite(cores) && cores! >= 1 ? Math.floor(cores!) : 1;
  return Math.max(1, Math.min(MAX_WORKERS, c, periodCount));
}

/** A finished solve. */
export interface SolveResult {
  db: HydroDatabase;
  /** Wall time of the run from the start of the workers to the merged database [ms]. */
  elapsedMs: number;
  /** Time each worker spent in its solve (set-up and its periods) [ms]. */
  workerMs: number[];
  request: SolveRequest;
  /** The solver's warnings (`onWarning`), each once however many workers reported it. */
  warnings: HydroWarning[];
}

/** Raised (as the rejection of {@link SolverPanel.run}) when a run is cancelled or superseded. */
export class SolveCancelled extends Error {
  constructor(message = 'solve cancelled') {
    super(message);
    this.name = 'SolveCancelled';
  }
}

/** The panel and its workers. */
export class SolverPanel {
  /** The panel (append `panel.root`). */
  readonly panel: Panel = createPanel('Panel-method solver (Web Workers)');
  /** Starts a run with the page's current case (set by the page). */
  readonly solveButton = document.createElement('button');
  readonly cancelButton = document.createElement('button');
  readonly progress = document.createElement('progress');
  readonly status = document.createElement('div');
  private workers: Worker[] | undefined;
  private requestId = 0;
  private pending: { reject: (e: Error) => void } | undefined;
  private started = 0;
  private lastWorkerCount = 0;

  constructor(onSolve: () => void) {
    this.solveButton.type = 'button';
    this.solveButton.textContent = 'Solve';
    this.solveButton.dataset.testid = 'solve';
    this.cancelButton.type = 'button';
    this.cancelButton.textContent = 'Cancel';
    this.cancelButton.dataset.testid = 'cancel';
    this.cancelButton.disabled = true;
    this.progress.max = 1;
    this.progress.value = 0;
    this.progress.dataset.testid = 'solve-progress';
    this.progress.style.width = '100%';
    this.status.dataset.testid = 'solve-status';
    const buttons = document.createElement('div');
    buttons.style.display = 'flex';
    buttons.style.gap = '6px';
    buttons.append(this.solveButton, this.cancelButton);
    this.panel.body.append(buttons, this.progress, this.status);
    this.solveButton.addEventListener('click', onSolve);
    this.cancelButton.addEventListener('click', () => this.cancel());
  }

  /** Whether a run is going. */
  get running(): boolean {
    return this.workers !== undefined;
  }

  /** Workers of the running (or last) run. */
  get workerCount(): number {
    return this.lastWorkerCount;
  }

  /** Solves `request` (its id is set here) in new workers; resolves with the merged database, rejects on error or cancel. */
  run(request: Omit<SolveRequest, 'id'>, describe: string): Promise<SolveResult> {
    this.stop(new SolveCancelled('superseded by a new solve'));
    const full: SolveRequest = { ...request, id: ++this.requestId };
    const groups = splitInterleaved(full.periods.length, poolSize(full.periods.length, navigator.hardwareConcurrency));
    const workers = groups.map(() => new Worker(new URL('./solver.worker.ts', import.meta.url), { type: 'module' }));
    this.workers = workers;
    this.lastWorkerCount = workers.length;
    // The last worker (fewest periods) also solves the ω = 0 / ∞ limits, as the command's last thread does.
    const limitsOn = groups.map((_, w) => w === groups.length - 1);
    // Steps per worker: its set-up, then one per period, then the limits (solveBem's onProgress).
    const done = groups.map(() => 0);
    const totals = groups.map((g, w) => g.length + 1 + (limitsOn[w] ? 1 : 0));
    const parts = new Array<DatabaseData | undefined>(groups.length);
    const workerMs = groups.map(() => 0);
    const warnings = new Map<string, HydroWarning>();
    let remaining = groups.length;
    const on = `${workers.length} worker${workers.length === 1 ? '' : 's'}`;
    this.progress.value = 0;
    this.started = performance.now();
    this.status.textContent = `Solving ${describe} on ${on} …`;
    this.solveButton.disabled = true;
    this.cancelButton.disabled = false;
    return new Promise<SolveResult>((resolve, reject) => {
      this.pending = { reject };
      const fail = (text: string): void => {
        this.finish(`Solve failed: ${text}`);
        reject(new Error(text));
      };
      workers.forEach((worker, w) => {
        worker.onmessage = (event: MessageEvent<SolveMessage>) => {
          const m = event.data;
          if (m.id !== full.id || this.workers !== workers) return;
          if (m.type === 'progress') {
            done[w] = m.done;
            totals[w] = m.total;
            const sumDone = done.reduce((a, b) => a + b, 0);
            const sumTotal = totals.reduce((a, b) => a + b, 0);
            this.progress.value = sumTotal > 0 ? sumDone / sumTotal : 0;
            const periodsDone = done.reduce((a, d, k) => a + Math.min(Math.max(0, d - 1), groups[k]!.length), 0);
            this.status.textContent = `Solving ${describe} on ${on}: ${periodsDone} of ${full.periods.length} periods, ${((performance.now() - this.started) / 1000).toFixed(1)} s`;
          } else if (m.type === 'error') {
            fail(m.message);
          } else {
            parts[w] = m.data;
            workerMs[w] = m.elapsedMs;
            for (const warning of m.warnings) warnings.set(`${warning.code}\n${warning.message}`, warning);
            worker.terminate();
            if (--remaining > 0) return;
            let db: HydroDatabase;
            try {
              db = databaseFromParts(parts as DatabaseData[]);
            } catch (e) {
              fail(e instanceof Error ? e.message : String(e));
              return;
            }
            const elapsedMs = performance.now() - this.started;
            this.progress.value = 1;
            this.finish(`Solved ${describe} in ${(elapsedMs / 1000).toFixed(1)} s on ${on}.`);
            resolve({ db, elapsedMs, workerMs, request: full, warnings: [...warnings.values()] });
          }
        };
        worker.onerror = (e) => {
          e.preventDefault();
          if (this.workers !== workers) return;
          this.finish(`Solver worker error: ${e.message}`);
          reject(new Error(e.message));
        };
        const job: WorkerJob = { request: full, periodIndices: groups[w]!, limits: limitsOn[w]! };
        worker.postMessage(job);
      });
    });
  }

  /** Cancels the running solve (the previous results stay shown). */
  cancel(): void {
    if (!this.workers) return;
    this.stop(new SolveCancelled());
    this.progress.value = 0;
    this.status.textContent = 'Cancelled; the plots keep the previous results.';
  }

  private stop(reason: Error): void {
    this.terminateAll();
    const pending = this.pending;
    this.pending = undefined;
    pending?.reject(reason);
    this.solveButton.disabled = false;
    this.cancelButton.disabled = true;
  }

  private finish(text: string): void {
    this.terminateAll();
    this.pending = undefined;
    this.status.textContent = text;
    this.solveButton.disabled = false;
    this.cancelButton.disabled = true;
  }

  private terminateAll(): void {
    for (const worker of this.workers ?? []) worker.terminate();
    this.workers = undefined;
  }
}
