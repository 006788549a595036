#!/usr/bin/env node
// Time-domain operability study of the side-by-side offloading (the operations page's study) from Node, on every
// core: each cell (Hs, Tp, heading) is one `runTimeDomain` run of the page's case (examples/operations/case.ts,
// CumminsModel with the nonlinear hawsers, fenders and spread mooring) for the given duration; the table gives the
// largest hawser tension and fender load of each cell. Cells are dealt to worker_threads round robin.
//
//   node tools/operability.mjs [--hs 1,2,3,4] [--tp 8,10,12,14] [--heading 150,180,210] [--duration 10800]
//                              [--workers N] [--seed 1] [--spreading 0] [--memory state-space|convolution]
//                              [--no-drift] [--no-mooring] [--no-hawsers] [--no-fenders] [--out table.csv]
//   node tools/operability.mjs --write-kind operations-kind.mjs
//
// --write-kind bundles the same case as a study kind (examples/operations/studyKind.ts, its data and the library
// inlined: one self-contained file) for `vessel-hydro study run` (a study file with `kind: ./operations-kind.mjs`),
// so the study runs sharded on a cluster (docs/STUDIES.md).
//
// The case modules are TypeScript with Vite imports (data files as `?raw`), so the script first bundles
// examples/operations/node.ts with Vite (SSR build, the package aliases of vite.config.ts) into a temporary
// folder, which every worker thread imports.
import { availableParallelism, tmpdir } from 'node:os';
import { mkdtempSync, rmSync, writeFileSync } from 'node:fs';
import { basename, dirname, join, resolve } from 'node:path';
import { fileURLToPath, pathToFileURL } from 'node:url';
import { Worker, isMainThread, parentPort, workerData } from 'node:worker_threads';

const root = resolve(dirname(fileURLToPath(import.meta.url)), '..');

function parseArgs(argv) {
  const options = { hs: [1, 2, 3, 4], tp: [8, 10, 12, 14], heading: [150, 180, 210], duration: 10800, workers: availableParallelism(), out: '', settings: {} };
  const list = (v, name) => {
    const values = v.split(',').map(Number);
    if (values.length === 0 || values.some((x) => !Number.isFinite(x))) throw new Error(`--${name} needs comma-separated numbers, got "${v}"`);
    return values;
  };
  for (let i = 0; i < argv.length; i++) {
    const arg = argv[i];
    const next = () => {
      const v = argv[++i];
      if (v === undefined) throw new Error(`${arg} needs a value`);
      return v;
    };
    if (arg === '--hs') options.hs = list(next(), 'hs');
    else if (arg === '--tp') options.tp = list(next(), 'tp');
    else if (arg === '--heading') options.heading = list(next(), 'heading');
    else if (arg === '--duration') options.duration = Number(next());
    else if (arg === '--workers') options.workers = Math.max(1, Math.floor(Number(next())));
    else if (arg === '--out') options.out = next();
    else if (arg === '--seed') options.settings.seed = Number(next());
    else if (arg === '--spreading') options.settings.spreadingS = Number(next());
    else if (arg === '--memory') options.settings.memory = next();
    else if (arg === '--no-drift') options.settings.drift = false;
    else if (arg === '--no-mooring') options.settings.mooring = false;
    else if (arg === '--no-hawsers') options.settings.hawsers = false;
    else if (arg === '--no-fenders') options.settings.fenders = false;
    else if (arg === '--write-kind') options.writeKind = next();
    else if (arg === '--help' || arg === '-h') options.help = true;
    else throw new Error(`unknown option ${arg} (see --help)`);
  }
  if (!(options.duration > 0)) throw new Error(`--duration must be a positive time in s, got ${options.duration}`);
  return options;
}

// The package aliases of vite.config.ts (`packageEntries`): the case modules import the library by name.
const ALIAS = [
  { find: /^vessel-hydro\/three$/, replacement: join(root, 'src/three/index.ts') },
  { find: /^vessel-hydro$/, replacement: join(root, 'src/index.ts') },
];

/** Bundles the case modules for Node; returns the bundle's path and a cleanup. */
async function bundle() {
  const { build } = await import('vite');
  const outDir = mkdtempSync(join(tmpdir(), 'vessel-hydro-operability-'));
  await build({
    configFile: false,
    root,
    logLevel: 'warn',
    resolve: { alias: ALIAS },
    build: { ssr: join(root, 'examples/operations/node.ts'), outDir, emptyOutDir: false, minify: false, rollupOptions: { output: { format: 'es', entryFileNames: 'node.mjs' } } },
  });
  return { path: join(outDir, 'node.mjs'), cleanup: () => rmSync(outDir, { recursive: true, force: true }) };
}

/** Bundles examples/operations/studyKind.ts with everything it imports inlined into the one file `path`. */
async function writeKind(path) {
  const { build } = await import('vite');
  const target = resolve(path);
  await build({
    configFile: false,
    root,
    // numeric's direct eval is reported for every use; errors only
    logLevel: 'error',
    resolve: { alias: ALIAS },
    ssr: { noExternal: true },
    build: { ssr: join(root, 'examples/operations/studyKind.ts'), outDir: dirname(target), emptyOutDir: false, minify: false, copyPublicDir: false, rollupOptions: { output: { format: 'es', entryFileNames: basename(target), codeSplitting: false } } },
  });
  process.stderr.write(`wrote ${path}: the operations study kind (name it in a study file: kind: ./${basename(target)})\n`);
}

async function main() {
  const options = parseArgs(process.argv.slice(2));
  if (options.help) {
    process.stdout.write(readmeText());
    return;
  }
  if (options.writeKind) {
    await writeKind(options.writeKind);
    return;
  }
  const started = Date.now();
  const { path, cleanup } = await bundle();
  try {
    const study = await import(pathToFileURL(path).href);
    const request = study.studyRequest({ hs: options.hs, tp: options.tp, headingsDeg: options.heading, duration: options.duration, settings: options.settings });
    const cells = study.studyCells(request);
    const parts = study.splitCells(cells, options.workers);
    process.stderr.write(`${cells.length} cells × ${options.duration} s in ${parts.length} worker threads …\n`);
    const results = new Array(cells.length).fill(null);
    let done = 0;
    await Promise.all(parts.map((part) => new Promise((ok, fail) => {
      const worker = new Worker(fileURLToPath(import.meta.url), { workerData: { bundle: path, request, cells: part } });
      worker.on('message', (m) => {
        results[m.index] = m;
        done++;
        process.stderr.write(`  ${done}/${cells.length}: Hs ${cells[m.index].hs} m, Tp ${cells[m.index].tp} s, heading ${cells[m.index].headingDeg}°: max hawser ${(m.maxHawserTension / 1e3).toFixed(0)} kN (${(m.elapsedMs / 1000).toFixed(1)} s, ${m.speedUp.toFixed(0)}× real time)\n`);
      });
      worker.on('error', fail);
      worker.on('exit', (code) => (code === 0 ? ok() : fail(new Error(`worker exited with code ${code}`))));
    })));
    const header = 'hs_m,tp_s,heading_deg,max_hawser_tension_kN,max_fender_load_kN,allowed_kN,go,elapsed_s';
    const allowed = study.ALLOWED_HAWSER_TENSION;
    const rows = cells.map((c, i) => {
      const r = results[i];
      return [c.hs, c.tp, c.headingDeg, (r.maxHawserTension / 1e3).toFixed(1), (r.maxFenderLoad / 1e3).toFixed(1), (allowed / 1e3).toFixed(0), r.maxHawserTension <= allowed ? 1 : 0, (r.elapsedMs / 1000).toFixed(2)].join(',');
    });
    const csv = `${header}\n${rows.join('\n')}\n`;
    // The CSV goes to the --out file when one is given, else to stdout (never both: stdout stays free for pipes).
    if (options.out) {
      writeFileSync(options.out, csv);
      process.stderr.write(`wrote ${options.out} (${cells.length} cells)\n`);
    } else process.stdout.write(csv);
    process.stderr.write(`done in ${((Date.now() - started) / 1000).toFixed(1)} s\n`);
  } finally {
    cleanup();
  }
}

function readmeText() {
  return 'Usage: node tools/operability.mjs [--hs 1,2,3,4] [--tp 8,10,12,14] [--heading 150,180,210] [--duration 10800] [--workers N]\n' +
    '  [--seed 1] [--spreading 0] [--memory state-space|convolution] [--no-drift] [--no-mooring] [--no-hawsers] [--no-fenders] [--out table.csv]\n' +
    '       node tools/operability.mjs --write-kind operations-kind.mjs   (the case as a study kind for vessel-hydro study run)\n' +
    'Largest hawser tension and fender load per cell of time-domain runs of the operations page case; CSV to the --out file, else on stdout.\n';
}

if (isMainThread) {
  main().catch((e) => {
    process.stderr.write(`operability: ${e instanceof Error ? e.message : String(e)}\n`);
    process.exitCode = 1;
  });
} else {
  const { bundle: path, request, cells } = workerData;
  const study = await import(pathToFileURL(path).href);
  const c = await study.loadOperationCase();
  for (const cell of cells) parentPort.postMessage(study.runStudyCell(c, request, cell));
}
