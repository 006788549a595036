/**
 * The `vessel-hydro` command (package.json `bin`): `vessel-hydro bem mesh.gdf --periods … --headings … --out …`
 * solves the panel-method problem with `solveBem` on every core (worker_threads, the periods split over the
 * workers), merges the parts into one HydroDatabase and writes the WAMIT files and a `.gdf` copy of the mesh.
 * Progress goes to stderr; errors name the file and line where the reader found them.
 */
import { mkdirSync, readFileSync, writeFileSync } from 'node:fs';
import { availableParallelism } from 'node:os';
import { basename, extname, join } from 'node:path';
import { Worker, parentPort, workerData } from 'node:worker_threads';
import {
  createPanelMesh,
  databaseData,
  databaseTransferables,
  mergeByPeriod,
  parseGdf,
  parseNemohMesh,
  parseStl,
  rigidBodyMassMatrix,
  solveBem,
  splitInterleaved,
  VesselHydroError,
  writeGdf,
  writeWamit,
  type DatabaseData,
  type PanelMesh,
} from '../src/index.js';
import { parseBemArguments, USAGE, type BemArguments } from './args.js';

/** A mesh as arrays (vertices [m], 4 indices per panel), with its lid panels when the file has them. */
interface MeshArrays {
  name: string;
  vertices: Float64Array;
  panels: Uint32Array;
  lid: { vertices: Float64Array; panels: Uint32Array } | null;
}

/** What the main thread sends each worker. */
interface WorkerJob {
  vesselHydroBem: true;
  mesh: MeshArrays;
  args: BemArguments;
  /** Indices into `args.periods` this worker solves. */
  periodIndices: number[];
}

type WorkerMessage = { type: 'progress'; done: number; total: number } | { type: 'result'; data: DatabaseData } | { type: 'error'; message: string };

/** Where the command writes: stderr for progress and errors, stdout for the summary (replaceable in tests). */
export interface CliStreams {
  stdout: (text: string) => void;
  stderr: (text: string) => void;
  /** Whether stderr is a terminal (progress on one line with carriage returns). */
  stderrIsTTY: boolean;
}

const DEG = Math.PI / 180;

/** Reads a mesh file by its extension (.gdf, Nemoh .dat, ASCII or binary .stl); errors carry the file name and line. */
function readMesh(path: string, bytes: Buffer): PanelMesh {
  const ext = extname(path).toLowerCase();
  const fileName = basename(path);
  if (ext === '.gdf') return parseGdf(bytes.toString('utf8'), { fileName });
  if (ext === '.dat') return parseNemohMesh(bytes.toString('utf8'), { fileName });
  if (ext === '.stl') return parseStl(new Uint8Array(bytes.buffer, bytes.byteOffset, bytes.byteLength), { fileName });
  throw new VesselHydroError('cli.bad-argument', `${fileName}: unknown mesh type "${ext}"; give a WAMIT .gdf, a Nemoh .dat or an .stl file.`, { field: 'mesh', fileName });
}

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
 * The solver's body from the arguments: named after the mesh file (without extension), mass properties about the
 * rotation centre when given.
 * @internal exported for tests
 */
export function bodyOf(mesh: PanelMesh, args: BemArguments): Parameters<typeof solveBem>[0][number] {
  const body: Parameters<typeof solveBem>[0][number] = { mesh, rotationCenter: args.rotationCenter, name: basename(args.mesh, extname(args.mesh)) };
  if (args.mass !== undefined && args.cg) {
    body.mass = args.mass;
    body.centerOfGravity = args.cg;
    if (args.gyration) {
      const c = args.rotationCenter;
      body.massMatrix = rigidBodyMassMatrix({ mass: args.mass, cog: [args.cg[0] - c[0], args.cg[1] - c[1], args.cg[2] - c[2]], radiiOfGyration: args.gyration });
    }
  }
  return body;
}

/** Solves the job's periods (inside a worker, or in-process for one thread). */
function solveJob(job: WorkerJob, onProgress: (done: number, total: number) => void): DatabaseData {
  const mesh = meshFromArrays(job.mesh);
  const args = job.args;
  const db = solveBem([bodyOf(mesh, args)], {
    periods: job.periodIndices.map((i) => args.periods[i]!),
    headings: args.headingsDeg.map((h) => h * DEG),
    depth: args.depth,
    rho: args.rho,
    g: args.g,
    irregularFrequencyRemoval: args.lid,
    meanDrift: args.drift,
    onProgress,
  });
  return databaseData(db);
}

/** The worker side: call from the `bin` script when it runs as a worker thread. */
export function runWorker(): void {
  const job = workerData as WorkerJob;
  const port = parentPort;
  if (!port || !job?.vesselHydroBem) return;
  try {
    const data = solveJob(job, (done, total) => port.postMessage({ type: 'progress', done, total } satisfies WorkerMessage));
    port.postMessage({ type: 'result', data } satisfies WorkerMessage, databaseTransferables(data));
  } catch (e) {
    port.postMessage({ type: 'error', message: describeError(e) } satisfies WorkerMessage);
  }
}

/** An error as one line: `file:line:column: message` when the error knows where. */
export function describeError(e: unknown): string {
  if (e instanceof VesselHydroError) {
    const where = e.fileName ? `${e.fileName}${e.line !== undefined ? `:${e.line}${e.column !== undefined ? `:${e.column}` : ''}` : ''}: ` : '';
    return `${where}${e.message} [${e.code}]`;
  }
  return e instanceof Error ? e.message : String(e);
}

/** Runs the workers and merges their parts; rejects with the first worker's error. */
function solveInWorkers(args: BemArguments, mesh: MeshArrays, threads: number, workerUrl: URL, progress: (done: number, total: number) => void): Promise<DatabaseData[]> {
  const groups = splitInterleaved(args.periods.length, threads);
  const done = new Array<number>(groups.length).fill(0);
  const totals = new Array<number>(groups.length).fill(0);
  const workers: Worker[] = [];
  const report = (): void => progress(done.reduce((a, b) => a + b, 0), totals.reduce((a, b) => a + b, 0));
  return new Promise<DatabaseData[]>((resolve, reject) => {
    const results = new Array<DatabaseData | undefined>(groups.length);
    let remaining = groups.length;
    let failed = false;
    const fail = (message: string): void => {
      if (failed) return;
      failed = true;
      for (const w of workers) void w.terminate();
      reject(new Error(message));
    };
    groups.forEach((periodIndices, k) => {
      const job: WorkerJob = { vesselHydroBem: true, mesh, args, periodIndices };
      const worker = new Worker(workerUrl, { workerData: job });
      workers.push(worker);
      worker.on('message', (m: WorkerMessage) => {
        if (m.type === 'progress') {
          done[k] = m.done;
          totals[k] = m.total;
          report();
        } else if (m.type === 'error') fail(m.message);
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
    });
  });
}

/** Progress printer: one updating line on a terminal, otherwise a line every 10 %. */
function progressPrinter(streams: CliStreams, started: number): (done: number, total: number) => void {
  let lastTenth = -1;
  return (done, total) => {
    if (total <= 0) return;
    const fraction = done / total;
    const text = `vessel-hydro bem: ${(100 * fraction).toFixed(0)} % (${done}/${total} problems, ${((performance.now() - started) / 1000).toFixed(1)} s)`;
    if (streams.stderrIsTTY) streams.stderr(`\r${text}${done === total ? '\n' : ''}`);
    else {
      const tenth = Math.floor(10 * fraction);
      if (tenth > lastTenth) {
        lastTenth = tenth;
        streams.stderr(`${text}\n`);
      }
    }
  };
}

/** `vessel-hydro bem …`: returns the exit code (0 done, 1 failed, 2 bad arguments). */
export async function runBem(argv: readonly string[], workerUrl: URL, streams: CliStreams): Promise<number> {
  let args: BemArguments;
  try {
    args = parseBemArguments(argv);
  } catch (e) {
    streams.stderr(`${describeError(e)}\n\n${USAGE}`);
    return 2;
  }
  const started = performance.now();
  try {
    let bytes: Buffer;
    try {
      bytes = readFileSync(args.mesh);
    } catch (e) {
      throw new VesselHydroError('cli.file', `${args.mesh}: cannot read the mesh file (${e instanceof Error ? e.message : String(e)}).`, { fileName: args.mesh, cause: e });
    }
    const mesh = readMesh(args.mesh, bytes); // errors with file and line before any worker starts
    const threads = Math.min(args.threads ?? availableParallelism(), args.periods.length);
    streams.stderr(`vessel-hydro bem: ${basename(args.mesh)}, ${mesh.panelCount} panels, ${args.periods.length} periods × ${args.headingsDeg.length} headings on ${threads} thread${threads === 1 ? '' : 's'}\n`);
    const parts = await solveInWorkers(args, meshArrays(mesh), threads, workerUrl, progressPrinter(streams, started));
    const db = mergeByPeriod(parts);
    const name = args.name ?? basename(args.mesh, extname(args.mesh));
    mkdirSync(args.out, { recursive: true });
    const files = writeWamit(db, { rho: args.rho, g: args.g });
    const written: string[] = [];
    for (const [ext, text] of Object.entries(files) as [string, string | undefined][]) {
      if (text === undefined) continue;
      const path = join(args.out, `${name}.${ext}`);
      writeFileSync(path, text);
      written.push(path);
    }
    const gdfPath = join(args.out, `${name}.gdf`);
    writeFileSync(gdfPath, extname(args.mesh).toLowerCase() === '.gdf' ? bytes : writeGdf(mesh));
    written.push(gdfPath);
    streams.stdout(`${written.join('\n')}\n`);
    streams.stderr(`vessel-hydro bem: done in ${((performance.now() - started) / 1000).toFixed(1)} s\n`);
    return 0;
  } catch (e) {
    streams.stderr(`vessel-hydro bem: ${describeError(e)}\n`);
    return 1;
  }
}

/** Entry of the `bin` script: `vessel-hydro <command> …`. */
export async function run(argv: readonly string[], workerUrl: URL, streams: CliStreams): Promise<number> {
  const [command, ...rest] = argv;
  if (command === 'bem') {
    if (rest.includes('--help') || rest.includes('-h')) {
      streams.stdout(USAGE);
      return 0;
    }
    return runBem(rest, workerUrl, streams);
  }
  if (command === undefined || command === '--help' || command === '-h' || command === 'help') {
    streams.stdout(USAGE);
    return command === undefined ? 2 : 0;
  }
  streams.stderr(`vessel-hydro: unknown command "${command}".\n\n${USAGE}`);
  return 2;
}
