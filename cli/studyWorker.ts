/**
 * A worker thread of `vessel-hydro study run`: loads the study and its case once, then runs the cells the main thread
 * sends it one at a time (on demand: a worker that is done asks for the next), reporting each cell's progress, result
 * or error. The main thread writes the cell files, so one process has one writer.
 */
import { parentPort, workerData } from 'node:worker_threads';
import { VesselHydroError, type CellOutput, type StudyCell, type StudyColumn } from '../src/index.js';
import { loadContext, loadStudy } from './studyLoad.js';

/** What the main thread gives a study worker. */
export interface StudyWorkerData {
  vesselHydroStudy: true;
  /** The study file (absolute path). */
  studyPath: string;
}

/** Main thread → worker. */
export type StudyWorkerRequest = { type: 'cell'; cell: StudyCell } | { type: 'stop' };

/** Worker → main thread. */
export type StudyWorkerMessage =
  | { type: 'ready'; loadMs: number; columns: StudyColumn[] }
  | { type: 'progress'; index: number; fraction: number }
  | { type: 'warning'; code: string; message: string }
  | { type: 'done'; index: number; output: CellOutput; elapsedMs: number }
  /** `recorded`: the case's own error (a VesselHydroError: the case fails in this cell: a result, kept in the cell file); else not written, the cell runs again next time. */
  | { type: 'failed'; index: number; message: string; elapsedMs: number; recorded: boolean }
  | { type: 'load-error'; message: string };

/** An error as one line with its code. */
function messageOf(e: unknown): string {
  return e instanceof VesselHydroError ? `${e.message} [${e.code}]` : e instanceof Error ? e.message : String(e);
}

/** Whether `e` is the case's own error (a VesselHydroError, or one named so by a kind module of the user's), not a crash. */
function isCaseError(e: unknown): boolean {
  return e instanceof VesselHydroError || (e instanceof Error && e.name === 'VesselHydroError');
}

/** The worker side of `study run` (call from the bin script in a worker thread; returns at once elsewhere). */
export async function runStudyWorker(): Promise<void> {
  const data = workerData as StudyWorkerData | undefined;
  const port = parentPort;
  if (!port || !data?.vesselHydroStudy) return;
  const post = (m: StudyWorkerMessage, transfer: ArrayBuffer[] = []): void => port.postMessage(m, transfer);
  const warned = new Set<string>();
  const onWarning = (w: { code: string; message: string }): void => {
    // each warning once per worker: the same case warns alike in every cell
    if (warned.has(w.message)) return;
    warned.add(w.message);
    post({ type: 'warning', code: w.code, message: w.message });
  };
  const started = performance.now();
  let loaded: Awaited<ReturnType<typeof loadStudy>>;
  let c: unknown;
  try {
    loaded = await loadStudy(data.studyPath);
    c = await loaded.kind.load(loaded.study, loadContext(data.studyPath, onWarning));
  } catch (e) {
    post({ type: 'load-error', message: messageOf(e) });
    return;
  }
  const { study, kind } = loaded;
  let columns: StudyColumn[];
  try {
    columns = kind.columns(study, c);
  } catch (e) {
    post({ type: 'load-error', message: messageOf(e) });
    return;
  }
  post({ type: 'ready', loadMs: performance.now() - started, columns });
  port.on('message', (m: StudyWorkerRequest) => {
    if (m.type === 'stop') {
      port.close();
      return;
    }
    const t0 = performance.now();
    let lastReport = 0;
    const onProgress = (fraction: number): void => {
      const now = performance.now();
      if (now - lastReport < 500) return;
      lastReport = now;
      post({ type: 'progress', index: m.cell.index, fraction });
    };
    Promise.resolve()
      .then(() => kind.run(c, m.cell, study, onProgress))
      .then(
        (output) => {
          const transfer = output.payload ? [output.payload.buffer as ArrayBuffer] : [];
          post({ type: 'done', index: m.cell.index, output, elapsedMs: performance.now() - t0 }, transfer);
        },
        (e: unknown) => post({ type: 'failed', index: m.cell.index, message: messageOf(e), elapsedMs: performance.now() - t0, recorded: isCaseError(e) }),
      );
  });
}
