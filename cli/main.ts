/**
 * The `vessel-hydro` command (package.json `bin`): `vessel-hydro bem a.gdf [b.gdf …] --periods … --headings … --out …`
 * solves the panel-method problem of the bodies with `solveBem` on every core (worker_threads, the periods dealt to
 * the workers on demand; the ω = 0 / ∞ limits on the last worker), merges the parts into one
 * HydroDatabase and writes the WAMIT files, with mass properties the `.4` RAOs and the `.mmx` matrices, and a `.gdf`
 * copy of each mesh. Progress (a bar over all problems) and warnings go to stderr; errors name the file and line once.
 */
import { mkdirSync, writeFileSync } from 'node:fs';
import { availableParallelism } from 'node:os';
import { basename, extname, join } from 'node:path';
import { Worker, parentPort, workerData } from 'node:worker_threads';
import packageJson from '../package.json' with { type: 'json' };
import {
  createPanelMesh,
  databaseData,
  databaseTransferables,
  mergeByPeriod,
  solveBem,
  VesselHydroError,
  writeGdf,
  writeWamit,
  type DatabaseData,
  type HydroDatabase,
  type PanelMesh,
  type WarningHandler,
} from '../src/index.js';
import { parseBemArguments, USAGE, USAGE_HINT, type BemArguments } from './args.js';
import { bemBodyOf, externalMatrices, floatingWarnings, loadBodies, motionFiles, type LoadedBody } from './bodies.js';
import { ProgressPrinter } from './progress.js';
import { CASE_USAGE, isCaseArgv, loadCase, parseCaseArguments } from './bemCase.js';
import { CONVERT_USAGE, runConvert } from './convert.js';
import { runStudyMerge } from './studyMerge.js';
import { runStudyRun, STUDY_USAGE } from './studyRun.js';
import { runStudyWorker } from './studyWorker.js';

/** The package version (package.json, inlined by the build). */
export const VERSION: string = packageJson.version;

/** A mesh as arrays (vertices [m], 4 indices per panel), with its lid panels when the file has them. */
interface MeshArrays {
  name: string;
  vertices: Float64Array;
  panels: Uint32Array;
  lid: { vertices: Float64Array; panels: Uint32Array } | null;
}

/** A body as a worker receives it: the mesh as arrays and the mass properties. */
type WorkerBody = Omit<LoadedBody, 'bytes' | 'meshFile' | 'mesh'> & { mesh: MeshArrays };

/** What the main thread sends each worker. */
interface WorkerJob {
  vesselHydroBem: true;
  bodies: WorkerBody[];
  args: BemArguments;
  /** One flag per period (in the solver's ascending order) on memory shared by all workers: a worker solves a period when it sets its flag first (`Atomics.compareExchange`), so each takes the next free period when it is done. */
  claims: Int32Array;
  /** Whether this worker also solves the ω = 0 / ∞ limits. */
  limits: boolean;
}

type WorkerMessage =
  | { type: 'progress'; done: number; total: number }
  | { type: 'warning'; code: string; message: string }
  | { type: 'result'; data: DatabaseData }
  | { type: 'error'; message: string };

/** Where the command writes: stderr for progress and errors, stdout for the summary (replaceable in tests). */
export interface CliStreams {
  stdout: (text: string) => void;
  stderr: (text: string) => void;
  /** Whether stderr is a terminal (progress on one line with carriage returns). */
  stderrIsTTY: boolean;
}

const DEG = Math.PI / 180;

function meshArrays(mesh: PanelMesh): MeshArrays {
  return {
    name: mesh.name ?? 'mesh',
    vertices: mesh.vertices,
    panels: mesh.panels,
    lid: mesh.lid ? { vertices: mesh.lid.vertices, panels: mesh.lid.panels } : null,
  };
}

function meshFromArrays(m: MeshArrays): PanelMesh {
  const mesh = createPanelMesh(m.vertices, m.panels, m.name);
  return m.lid ? { ...mesh, lid: createPanelMesh(m.lid.vertices, m.lid.panels, `${m.name} lid`) } : mesh;
}

/**
 * The solver's body of a loaded body (named after its mesh file, mass properties when given).
 * @internal exported for tests
 */
export const bodyOf = bemBodyOf;

/** Solves the job's periods (inside a worker, or in-process for one thread). */
function solveJob(job: WorkerJob, onProgress: (done: number, total: number) => void, onWarning: WarningHandler): DatabaseData {
  const args = job.args;
  const db = solveBem(job.bodies.map((b) => bemBodyOf({ ...b, mesh: meshFromArrays(b.mesh) })), {
    periods: args.periods,
    claimPeriod: (index) => Atomics.compareExchange(job.claims, index, 0, 1) === 0,
    headings: args.headingsDeg.map((h) => h * DEG),
    depth: args.depth,
    rho: args.rho,
    g: args.g,
    irregularFrequencyRemoval: args.lid,
    meanDrift: args.drift,
    frequencyLimits: job.limits,
    onProgress,
    onWarning,
  });
  return databaseData(db);
}

/** The worker side: call from the `bin` script when it runs as a worker thread. */
export function runWorker(): void {
  if ((workerData as { vesselHydroStudy?: boolean } | undefined)?.vesselHydroStudy) {
    void runStudyWorker();
    return;
  }
  const job = workerData as WorkerJob;
  const port = parentPort;
  if (!port || !job?.vesselHydroBem) return;
  try {
    const data = solveJob(
      job,
      (done, total) => port.postMessage({ type: 'progress', done, total } satisfies WorkerMessage),
      (w) => port.postMessage({ type: 'warning', code: w.code, message: w.message } satisfies WorkerMessage),
    );
    port.postMessage({ type: 'result', data } satisfies WorkerMessage, databaseTransferables(data));
  } catch (e) {
    port.postMessage({ type: 'error', message: describeError(e) } satisfies WorkerMessage);
  }
}

/**
 * An error as one line, the file named once: `file:line:column: reason [code]` when the error knows where (a reader's
 * own `file, line N:` prefix of the message is dropped, since the location leads already).
 */
export function describeError(e: unknown): string {
  if (e instanceof VesselHydroError) {
    if (!e.fileName) return `${e.message} [${e.code}]`;
    const line = e.line !== undefined && e.line > 0 ? `:${e.line}${e.column !== undefined ? `:${e.column}` : ''}` : '';
    const escaped = e.fileName.replace(/[.*+?^${}()|[\]\\]/g, '\\$&');
    const reason = e.message.replace(new RegExp(`^${escaped}(, line \\d+)?: `), '');
    return `${e.fileName}${line}: ${reason} [${e.code}]`;
  }
  return e instanceof Error ? e.message : String(e);
}

/**
 * Runs the workers and merges their parts; rejects with the first worker's error. The periods are dealt on demand:
 * every worker gets them all and a shared flag per period, and solves the next one no other worker has taken
 * (`claimPeriod`), so a worker slowed by the machine's load takes fewer. `progress(done)` gets the problems (periods
 * and limits) finished over all workers; the last worker also solves the limits, after its periods; the solver's
 * warnings (coarse mesh, negative damping, seabed clearance …) go to `warn`.
 */
function solveInWorkers(args: BemArguments, bodies: WorkerBody[], threads: number, workerUrl: URL, progress: (done: number) => void, warn: WarningHandler): Promise<DatabaseData[]> {
  const count = Math.max(1, Math.min(threads, args.periods.length));
  const claims = new Int32Array(new SharedArrayBuffer(4 * args.periods.length));
  // problems finished per worker: its steps minus the setup step
  const done = new Array<number>(count).fill(0);
  const workers: Worker[] = [];
  return new Promise<DatabaseData[]>((resolve, reject) => {
    const results = new Array<DatabaseData | undefined>(count);
    let remaining = count;
    let failed = false;
    const fail = (message: string): void => {
      if (failed) return;
      failed = true;
      for (const w of workers) void w.terminate();
      reject(new Error(message));
    };
    for (let k = 0; k < count; k++) {
      const job: WorkerJob = { vesselHydroBem: true, bodies, args, claims, limits: args.limits && k === count - 1 };
      const worker = new Worker(workerUrl, { workerData: job });
      workers.push(worker);
      worker.on('message', (m: WorkerMessage) => {
        if (m.type === 'progress') {
          done[k] = Math.max(0, m.done - 1);
          progress(done.reduce((a, b) => a + b, 0));
        } else if (m.type === 'warning') warn({ code: m.code, message: m.message });
        else if (m.type === 'error') fail(m.message);
        else {
          results[k] = m.data;
          void worker.terminate();
          if (--remaining === 0) resolve(results as DatabaseData[]);
        }
      });
      worker.on('error', (e) => fail(e.message));
      worker.on('exit', (code) => {
        if (results[k] === undefined && !failed) fail(`worker ${k + 1} stopped (exit code ${code}) before it finished.`);
      });
    }
  });
}

/** Writes the output files of the run into `args.out`; returns their paths. */
function writeOutputs(args: BemArguments, bodies: readonly LoadedBody[], db: HydroDatabase, motion: { '4': string; mmx: string } | null): string[] {
  const name = args.name ?? bodies.map((b) => b.name).join('+');
  mkdirSync(args.out, { recursive: true });
  const written: string[] = [];
  const write = (file: string, content: string | Buffer): void => {
    const path = join(args.out, file);
    writeFileSync(path, content);
    written.push(path);
  };
  for (const [ext, text] of Object.entries(writeWamit(db, { rho: args.rho, g: args.g })) as [string, string | undefined][]) if (text !== undefined) write(`${name}.${ext}`, text);
  if (motion) {
    write(`${name}.4`, motion['4']);
    write(`${name}.mmx`, motion.mmx);
  }
  for (const b of bodies) write(`${bodies.length === 1 ? name : b.name}.gdf`, extname(b.meshFile).toLowerCase() === '.gdf' ? b.bytes : writeGdf(b.mesh));
  return written;
}

/** `vessel-hydro bem …`: returns the exit code (0 done, 1 failed, 2 bad arguments). */
export async function runBem(argv: readonly string[], workerUrl: URL, streams: CliStreams): Promise<number> {
  let args: BemArguments;
  try {
    args = isCaseArgv(argv) ? parseCaseArguments(argv, parseBemArguments) : parseBemArguments(argv);
  } catch (e) {
    streams.stderr(`${describeError(e)}\n${USAGE_HINT}`);
    return 2;
  }
  const started = performance.now();
  let clock: ReturnType<typeof setInterval> | undefined;
  try {
    // errors with file and line before any worker starts; the readers' warnings to stderr
    const warn: WarningHandler = (w) => streams.stderr(`vessel-hydro bem: warning: ${w.message}\n`);
    const loaded = args.caseFile !== undefined ? loadCase(args, warn) : { args, bodies: loadBodies(args, warn), external: externalMatrices(args) };
    ({ args } = loaded);
    const { bodies, external } = loaded;
    const threads = Math.min(args.threads ?? availableParallelism(), args.periods.length);
    const panels = bodies.map((b) => b.mesh.panelCount).reduce((a, b) => a + b, 0);
    const what = bodies.length === 1 ? basename(args.bodies[0]!.mesh) : `${bodies.length} bodies (${bodies.map((b) => b.name).join(', ')})`;
    const limits = args.limits ? (args.depth === Infinity ? ' + the ω = 0 and ω = ∞ limits' : ' + the ω = ∞ limit') : '';
    streams.stderr(`vessel-hydro bem: ${what}, ${panels} panels, ${args.periods.length} periods × ${args.headingsDeg.length} headings${limits} on ${threads} thread${threads === 1 ? '' : 's'}\n`);
    const printer = new ProgressPrinter(streams.stderr, streams.stderrIsTTY, args.periods.length + (args.limits ? 1 : 0), () => performance.now(), started);
    printer.update(0);
    if (streams.stderrIsTTY) clock = setInterval(() => printer.tick(), 1000);
    const workerBodies = bodies.map(({ bytes: _bytes, meshFile: _file, mesh, ...rest }) => ({ ...rest, mesh: meshArrays(mesh) }));
    // the solver's warnings, each once (every worker warns of what it sees), printed after the progress bar
    const solverWarnings = new Set<string>();
    const db = mergeByPeriod(await solveInWorkers(args, workerBodies, threads, workerUrl, (done) => printer.update(done), (w) => solverWarnings.add(`${w.message} [${w.code}]`)));
    clearInterval(clock);
    for (const warning of solverWarnings) streams.stderr(`vessel-hydro bem: warning: ${warning}\n`);
    for (const warning of floatingWarnings(bodies, db.restoring, external.stiffness, args.rho, args.g)) streams.stderr(`vessel-hydro bem: warning: ${warning}\n`);
    const motion = motionFiles(bodies, db, external);
    if (!motion && bodies.some((b) => b.mass !== undefined)) streams.stderr('vessel-hydro bem: no .4 / .mmx: give every body\'s mass matrix (--gyration or --mass-matrix) for the RAOs.\n');
    streams.stdout(`${writeOutputs(args, bodies, db, motion).join('\n')}\n`);
    streams.stderr(`vessel-hydro bem: done in ${((performance.now() - started) / 1000).toFixed(1)} s\n`);
    return 0;
  } catch (e) {
    clearInterval(clock);
    streams.stderr(`vessel-hydro bem: ${describeError(e)}\n`);
    return 1;
  }
}

/** `vessel-hydro study run|merge …`. */
async function runStudy(argv: readonly string[], workerUrl: URL, streams: CliStreams): Promise<number> {
  const [sub, ...rest] = argv;
  if (sub === undefined || sub === '--help' || sub === '-h' || rest.includes('--help') || rest.includes('-h')) {
    streams.stdout(STUDY_USAGE);
    return sub === undefined ? 2 : 0;
  }
  if (sub === 'run') return runStudyRun(rest, workerUrl, streams);
  if (sub === 'merge') return runStudyMerge(rest, streams);
  streams.stderr(`vessel-hydro study: unknown sub-command "${sub}" (run, merge).\nsee vessel-hydro study --help\n`);
  return 2;
}

/** Entry of the `bin` script: `vessel-hydro <command> …`. */
export async function run(argv: readonly string[], workerUrl: URL, streams: CliStreams): Promise<number> {
  const [command, ...rest] = argv;
  if (command === '--version' || command === '-v' || (command === 'bem' && rest.includes('--version'))) {
    streams.stdout(`${VERSION}\n`);
    return 0;
  }
  if (command === 'bem') {
    if (rest.includes('--help') || rest.includes('-h')) {
      streams.stdout(`${USAGE}${CASE_USAGE}`);
      return 0;
    }
    return runBem(rest, workerUrl, streams);
  }
  if (command === 'convert') return runConvert(rest, streams);
  if (command === 'study') return runStudy(rest, workerUrl, streams);
  if (command === undefined || command === '--help' || command === '-h' || command === 'help') {
    streams.stdout(`${USAGE}${CASE_USAGE}\n${CONVERT_USAGE}\n${STUDY_USAGE}`);
    return command === undefined ? 2 : 0;
  }
  streams.stderr(`vessel-hydro: unknown command "${command}" (commands: bem, convert, study).\n${USAGE_HINT}`);
  return 2;
}
