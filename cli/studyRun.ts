/**
 * `vessel-hydro study run <study> [--shard I/N] --out DIR [--workers N]`: runs this shard's cells of a study on every
 * core (worker threads, cells dealt on demand), one result file per cell written atomically into DIR/cells/, skipping
 * the cells already there; the shard comes from `--shard`, else from the scheduler's environment variables (Slurm,
 * Kubernetes, GitLab: `shardFromEnvironment`), else the whole study. Progress with the time left goes to stderr.
 */
import { availableParallelism } from 'node:os';
import { basename, resolve } from 'node:path';
import { Worker } from 'node:worker_threads';
import { cellCount, parseShard, shardCells, shardFromEnvironment, studyCells, VesselHydroError, type Shard, type StudyCell, type StudyColumn } from '../src/index.js';
import { parseOptions } from './args.js';
import { describeError, type CliStreams } from './main.js';
import { ProgressPrinter } from './progress.js';
import { loadStudy } from './studyLoad.js';
import { CellStore, describeCell, HOST, type StoredCell } from './studyStore.js';
import type { StudyWorkerData, StudyWorkerMessage, StudyWorkerRequest } from './studyWorker.js';

/** What `study run` asks for. */
export interface StudyRunArguments {
  study: string;
  out: string;
  shard: Shard | undefined;
  workers: number | undefined;
}

function bad(message: string, field: string): VesselHydroError {
  return new VesselHydroError('cli.bad-argument', `vessel-hydro study run: ${message}`, { field });
}

/** The arguments of `study run`. @throws VesselHydroError `cli.bad-argument`, `study.bad-shard` */
export function parseStudyRunArguments(argv: readonly string[]): StudyRunArguments {
  const parsed = parseOptions(argv, { shard: { type: 'string' }, out: { type: 'string' }, workers: { type: 'string' } }, bad);
  const { values, positionals } = parsed;
  if (positionals.length !== 1) throw bad(`give one study file, got ${positionals.length}.`, 'study');
  if (values.out === undefined || values.out === '') throw bad('give the output folder with --out DIR (every shard of the study writes its cells there).', 'out');
  let workers: number | undefined;
  if (values.workers !== undefined) {
    workers = Number(values.workers);
    if (!Number.isInteger(workers) || workers < 1) throw bad(`--workers expects a whole number ≥ 1, got "${values.workers}".`, 'workers');
  }
  return { study: positionals[0]!, out: values.out, shard: values.shard === undefined ? undefined : parseShard(values.shard), workers };
}

/** Usage of `study`. */
export const STUDY_USAGE = `Usage: vessel-hydro study run <study.json|yaml> [--shard I/N] --out DIR [--workers N]
       vessel-hydro study merge DIR --out results.parquet|results.csv [--out …] [--partial]

run    runs shard I of N (0-based, cells I, I+N, I+2N, …) of the study on N worker threads (default: every core),
       writing DIR/cells/c000012.json per cell (atomically: a killed run loses only the cells in flight; a rerun skips
       the finished cells). Without --shard the shard comes from VESSEL_HYDRO_SHARD=I/N, a Slurm job array
       (SLURM_ARRAY_TASK_ID, SLURM_ARRAY_TASK_MIN, SLURM_ARRAY_TASK_COUNT), a Kubernetes Indexed Job
       (JOB_COMPLETION_INDEX with VESSEL_HYDRO_SHARD_COUNT) or GitLab parallel jobs (CI_NODE_INDEX, CI_NODE_TOTAL);
       else the whole study runs. Each cell is seeded from the study seed and its index: its result does not depend
       on the shards.
merge  checks that every cell is there (lists the missing ones; --partial writes the table anyway) and writes one
       table, a row per cell with the study's axes (Parquet or CSV by the extension), and the kind's own files (the
       panel-method kind: one database per hull and draft) next to it.
`;

/** A worker and the cell it is running. */
interface Running {
  worker: Worker;
  /** The kind's columns, as the worker's loaded case gives them. */
  columns: StudyColumn[];
  cell: StudyCell | null;
  fraction: number;
}

/**
 * Runs `cells` on `count` workers; `record` gets each finished cell (written by the caller), `failed` each cell whose
 * run threw what is not a VesselHydroError (not written: it runs again next time). Resolves when all are done.
 */
function runCells(studyPath: string, cells: StudyCell[], count: number, workerUrl: URL, hooks: {
  record: (cell: StudyCell, columns: StudyColumn[], m: Extract<StudyWorkerMessage, { type: 'done' | 'failed' }>) => void;
  progress: (done: number) => void;
  warn: (message: string) => void;
}): Promise<void> {
  const queue = [...cells];
  let finished = 0;
  return new Promise<void>((resolvePromise, reject) => {
    const running: Running[] = [];
    let alive = count;
    let failed = false;
    const report = (): void => hooks.progress(finished + running.reduce((s, r) => s + (r.cell ? r.fraction : 0), 0));
    const next = (r: Running): void => {
      const cell = queue.shift();
      r.cell = cell ?? null;
      r.fraction = 0;
      r.worker.postMessage((cell ? { type: 'cell', cell } : { type: 'stop' }) satisfies StudyWorkerRequest);
    };
    const exit = (): void => {
      if (--alive === 0 && !failed) resolvePromise();
    };
    for (let k = 0; k < count; k++) {
      const worker = new Worker(workerUrl, { workerData: { vesselHydroStudy: true, studyPath } satisfies StudyWorkerData });
      const r: Running = { worker, columns: [], cell: null, fraction: 0 };
      running.push(r);
      worker.on('message', (m: StudyWorkerMessage) => {
        if (m.type === 'ready') {
          r.columns = m.columns;
          next(r);
        }
        else if (m.type === 'progress') {
          r.fraction = m.fraction;
          report();
        } else if (m.type === 'warning') hooks.warn(`${m.message} [${m.code}]`);
        else if (m.type === 'load-error') {
          failed = true;
          for (const x of running) void x.worker.terminate();
          reject(new Error(m.message));
        } else {
          hooks.record(r.cell!, r.columns, m);
          finished++;
          report();
          next(r);
        }
      });
      worker.on('error', (e) => {
        hooks.warn(`worker ${k + 1} failed (${e.message})${r.cell ? `: cell ${r.cell.index} was not finished and runs again next time` : ''}.`);
      });
      worker.on('exit', exit);
    }
  });
}

/** `vessel-hydro study run …`: the exit code (0 all this shard's cells done, 1 failed or cells left, 2 bad arguments). */
export async function runStudyRun(argv: readonly string[], workerUrl: URL, streams: CliStreams, env: Readonly<Record<string, string | undefined>> = process.env): Promise<number> {
  let args: StudyRunArguments;
  try {
    args = parseStudyRunArguments(argv);
  } catch (e) {
    streams.stderr(`${describeError(e)}\nsee vessel-hydro study --help\n`);
    return 2;
  }
  const log = (text: string): void => streams.stderr(`vessel-hydro study: ${text}\n`);
  try {
    const studyPath = resolve(args.study);
    const { study, kind, kindModule } = await loadStudy(studyPath);
    const fromEnv = args.shard ? null : shardFromEnvironment(env);
    const shard = args.shard ?? fromEnv ?? { index: 0, count: 1 };
    const total = cellCount(study);
    const store = new CellStore(resolve(args.out), study, total);
    store.open(kindModule);
    store.removeStaleTemporaries();
    const mine = shardCells(studyCells(study), shard);
    const todo: StudyCell[] = [];
    for (const cell of mine) {
      const stored = store.read(cell.index, cell);
      if (!('problem' in stored)) continue;
      if (stored.problem !== 'missing') log(`warning: ${store.fileName(cell.index)} (cell ${cell.index}) is corrupt (${stored.problem}); moved aside to ${basename(store.setAside(cell.index))}, the cell runs again.`);
      todo.push(cell);
    }
    const label = `shard ${shard.index}/${shard.count}`;
    const threads = Math.max(1, Math.min(args.workers ?? availableParallelism(), todo.length));
    log(`${study.name} (${kind.name}): ${total} cells; ${label}${fromEnv ? ` (from ${fromEnv.source})` : ''} has ${mine.length}, ${mine.length - todo.length} done already, ${todo.length} to run${todo.length ? ` on ${threads} worker thread${threads === 1 ? '' : 's'}` : ''}.`);
    if (todo.length === 0) return 0;
    const printer = new ProgressPrinter(streams.stderr, streams.stderrIsTTY, todo.length, () => performance.now(), performance.now(), { unit: 'cells', label: `${label}:` });
    printer.update(0);
    const warnings = new Set<string>();
    let written = 0;
    let errors = 0;
    await runCells(studyPath, todo, threads, workerUrl, {
      record: (cell, columns, m) => {
        if (m.type === 'failed' && !m.recorded) {
          log(`cell ${cell.index} failed (${m.message}); not recorded, it runs again next time.`);
          return;
        }
        const ran = { cell, columns, elapsedMs: m.elapsedMs, shard: `${shard.index}/${shard.count}`, host: HOST };
        const stored: StoredCell = m.type === 'done' ? { ...ran, output: m.output } : { ...ran, output: { values: failedValues(columns) }, error: m.message };
        if (m.type === 'failed') {
          errors++;
          log(`${describeCell(cell)} failed: ${m.message}; recorded with its error.`);
        }
        store.write(stored);
        written++;
      },
      progress: (done) => printer.update(done),
      warn: (message) => warnings.add(message),
    });
    for (const w of warnings) log(`warning: ${w}`);
    const lost = todo.length - written;
    log(`${label}: ${written} cell${written === 1 ? '' : 's'} written to ${store.cellsDir}${errors ? `, ${errors} of them with the case's error` : ''}${lost ? `; ${lost} not finished, run again to complete` : ''}.`);
    return lost > 0 ? 1 : 0;
  } catch (e) {
    log(describeError(e));
    return 1;
  }
}

/** The values of a cell whose run failed: NaN for numbers, '' for names, 0 (no-go) for go columns. */
function failedValues(columns: readonly { name: string; role: string; type: string }[]): Record<string, number | string> {
  return Object.fromEntries(columns.map((c) => [c.name, c.role === 'go' ? 0 : c.type === 'name' ? '' : Number.NaN]));
}
