/**
 * Hull to motions, in the browser: a Vessel.js ship spec (one of specs/ or an upload) is panelled by
 * `meshFromHull` at the chosen draft and panel size (or a WAMIT .gdf is uploaded), drawn as panels, solved by the
 * panel-method solver (`solveBem`) in a small pool of Web Workers (the periods split over them) with progress and
 * Cancel, and shown as A(T), B(T), |X|(T) and the RAOs against period beside the closed form of the same ship
 * (Jensen et al. 2004). The WAMIT files of the result (`writeWamit`) and the mesh (`writeGdf`) can be downloaded.
 */
import { criticalDampingMatrix, solveRaos, type HydroDatabase, type RaoTable } from 'vessel-hydro';
import { PanelMeshObject } from 'vessel-hydro/three';
import { createLayout } from './shared/page.js';
import { createViewer } from './shared/viewer.js';
import { createControls, type ParamValues } from './shared/params.js';
import { installHook, type VesselHydroHook } from './shared/hook.js';
import { createPanel, createNote } from './shared/panels.js';
import { createUpload } from './shared/upload.js';
import { chartData, DOFS, ResultCharts, type ChartData } from './hullToMotions/charts.js';
import { buildCase, bundledSource, parseUpload, SPEC_NAMES, type HullCase, type HullSource } from './hullToMotions/hullCase.js';
import { DownloadLinks } from './hullToMotions/downloads.js';
import { SolveCancelled, SolverPanel, type SolveResult } from './hullToMotions/solverPanel.js';
import './hullToMotions/page.css';

const HEADING_SETS = ['180', '90, 180', '90, 135, 180', '0, 45, 90, 135, 180'] as const;
const params = {
  hull: { value: 'psv', options: [...SPEC_NAMES, 'uploaded'], label: 'Hull (specs/ or uploaded)', folder: 'Mesh' },
  draft: { value: 0, min: 0, max: 30, step: 0.05, label: 'Draft [m] (0 = design)', folder: 'Mesh' },
  panelSize: { value: 0, min: 0, max: 20, step: 0.1, label: 'Panel size [m] (0 = auto)', folder: 'Mesh' },
  showNormals: { value: false, label: 'Show panel normals', folder: 'Mesh' },
  periodMin: { value: 4, min: 1, max: 30, step: 0.5, label: 'Shortest period [s]', folder: 'Problems' },
  periodMax: { value: 20, min: 2, max: 60, step: 0.5, label: 'Longest period [s]', folder: 'Problems' },
  periodCount: { value: 20, min: 2, max: 60, step: 1, label: 'Number of periods', folder: 'Problems' },
  headings: { value: '90, 135, 180', options: HEADING_SETS, label: 'Headings [deg]', folder: 'Problems' },
  depth: { value: 0, min: 0, max: 1000, step: 1, label: 'Water depth [m] (0 = deep)', folder: 'Problems' },
  dof: { value: 'heave', options: DOFS, label: 'DOF plotted', folder: 'Plots' },
  plotHeadingDeg: { value: 180, min: 0, max: 180, step: 45, label: 'Heading plotted [deg]', folder: 'Plots' },
  rollDampingPercent: { value: 20, min: 0, max: 50, step: 1, label: 'Roll damping [% critical]', folder: 'Plots' },
};
type Values = ParamValues<typeof params>;

/** Parameters that change the mesh; the others change the problems or only the plots. */
const MESH_PARAMS: readonly string[] = ['hull', 'draft', 'panelSize'];
const PLOT_PARAMS: readonly string[] = ['dof', 'plotHeadingDeg', 'rollDampingPercent', 'showNormals'];

const layout = createLayout();
// The scene is static (one mesh): draw it only when it or the camera changes, so a software-rendered page leaves
// the cores to the solver's workers.
const viewer = createViewer(layout.viewport, { cameraPosition: [-70, -110, 45], target: [0, 0, -3], onDemand: true });
document.body.classList.add('vh-htm');

// Left column: title, then the charts.
const title = createPanel('Hull to motions: panel method in the browser');
title.root.classList.add('vh-hud');
createNote(title.body, 'Pick a ship spec or upload one (.json) or a WAMIT mesh (.gdf), choose draft and panel size, and solve the radiation and diffraction problem here, in Web Workers (one per core). Dashed red: the closed form of the same ship.');
const back = document.createElement('a');
back.href = './index.html';
back.className = 'vh-back';
back.textContent = '← all examples';
title.body.appendChild(back);
const charts = new ResultCharts();
layout.column.classList.add('vh-htm-left');
layout.column.append(title.root, charts.element);

// Right: GUI, then the mesh, solver and download panels.
const side = document.createElement('div');
side.className = 'vh-htm-side';
const meshPanel = createPanel('Mesh');
const meshInfo = document.createElement('div');
meshInfo.dataset.testid = 'mesh-info';
meshPanel.body.appendChild(meshInfo);
const sources = new Map<string, HullSource>();
let uploaded: HullSource | undefined;
const upload = createUpload({
  label: 'Upload a ship spec (.json) or a mesh (.gdf), ≤ 50 MB',
  accept: ['.json', '.gdf'],
  testId: 'hull-upload',
  onFile: async (text, fileName) => {
    const source = parseUpload(text, fileName); // throws with file, line / JSON path: the previous case stays
    const built = buildCase(source, controls.params.draft, controls.params.panelSize); // a spec must also mesh
    uploaded = source;
    await controls.set({ hull: 'uploaded' });
    return `${fileName}: ${built.mesh.panelCount} panels.`;
  },
});
meshPanel.body.appendChild(upload.element);
const solver = new SolverPanel(() => void solve().catch(() => undefined));
const downloads = new DownloadLinks();
side.append(meshPanel.root, solver.panel.root, downloads.panel.root);

let current: HullCase | undefined;
let meshObject: PanelMeshObject | undefined;
let result: ShownResult | undefined;
let raos: RaoTable | undefined;
let shown: ChartData | null = null;
let frames = 0;
let viewTime = 0;

function sourceOf(p: Values): HullSource {
  if (p.hull === 'uploaded') {
    if (!uploaded) throw new Error('No uploaded hull yet: upload a ship spec (.json) or a mesh (.gdf) first.');
    return uploaded;
  }
  let s = sources.get(p.hull);
  if (!s) {
    s = bundledSource(p.hull);
    sources.set(p.hull, s);
  }
  return s;
}

/** Rebuilds the mesh and its drawing; a failure keeps the previous case. */
function remesh(p: Values): void {
  const next = buildCase(sourceOf(p), p.draft, p.panelSize);
  current = next;
  meshObject?.removeFromParent();
  meshObject?.dispose();
  meshObject = new PanelMeshObject(next.mesh, { showNormals: p.showNormals });
  viewer.sync.root.add(meshObject);
  viewer.requestRender();
  const r = next.size;
  viewer.setView([next.center[0] - 0.9 * r, next.center[1] - 1.4 * r, 0.6 * r], [next.center[0], next.center[1], -0.1 * r]);
  meshInfo.replaceChildren(...next.summary.map((line) => {
    const d = document.createElement('div');
    d.textContent = line;
    return d;
  }));
}

function periodsOf(p: Values): number[] {
  const n = Math.max(2, Math.round(p.periodCount));
  const a = Math.min(p.periodMin, p.periodMax);
  const b = Math.max(p.periodMin, p.periodMax);
  return Array.from({ length: n }, (_, i) => a + ((b - a) * i) / (n - 1));
}

function headingsOf(p: Values): number[] {
  return p.headings.split(',').map((h) => (Number(h) * Math.PI) / 180);
}

/** RAOs of the last result with the roll damping of the controls (external, % of critical), and the charts. */
function replot(p: Values): void {
  if (!result || !current) return;
  const db: HydroDatabase = result.db;
  const body = result.request.body;
  const mass = current.massMatrixFor(db.dofCount);
  const damping = criticalDampingMatrix(db, mass, [0, 0, 0, p.rollDampingPercent, 0, 0]);
  raos = solveRaos(db, { mass, externalDamping: damping }); // origins: db.bodies (solveBem's rotation centres)
  const target = (p.plotHeadingDeg * Math.PI) / 180;
  let ih = 0;
  for (let i = 1; i < db.headings.length; i++) if (Math.abs(db.headings[i]! - target) < Math.abs(db.headings[ih]! - target)) ih = i;
  const dof = DOFS.indexOf(p.dof as (typeof DOFS)[number]);
  shown = chartData(db, raos, ih, dof, result.jensen ? result.jensen(p.rollDampingPercent) : null);
  charts.show(shown, dof);
}

interface ShownResult extends SolveResult {
  jensen: HullCase['jensen'];
}

/** Solves the current case in the worker; the plots and downloads change only when it finishes. */
async function solve(): Promise<{ elapsedMs: number; workerMs: number[]; workers: number; panelCount: number; periods: number }> {
  const c = current;
  if (!c) throw new Error('No mesh to solve.');
  const p = controls.params;
  const request = { body: c.bodyRequest(), periods: periodsOf(p), headings: headingsOf(p), depth: p.depth > 0 ? p.depth : Infinity };
  const describe = `${c.mesh.panelCount} panels × ${request.periods.length} periods × ${request.headings.length} headings`;
  let r: SolveResult;
  try {
    r = await solver.run(request, describe);
  } catch (e) {
    if (!(e instanceof SolveCancelled)) layout.showError(e instanceof Error ? e.message : String(e));
    throw e;
  }
  result = { ...r, jensen: c.jensen };
  replot(p);
  downloads.set(c.baseName, r.db, c.mesh);
  return { elapsedMs: r.elapsedMs, workerMs: r.workerMs, workers: r.workerMs.length, panelCount: c.mesh.panelCount, periods: request.periods.length };
}

const controls = createControls(params, {
  title: 'Hull to motions',
  container: layout.right,
  apply: (changed, p) => {
    try {
      if (changed.some((k) => MESH_PARAMS.includes(k as string))) remesh(p);
      if (changed.includes('showNormals') && meshObject) {
        meshObject.showNormals = p.showNormals;
        viewer.requestRender();
      }
      if (changed.some((k) => PLOT_PARAMS.includes(k as string))) replot(p);
      layout.clearError();
    } catch (e) {
      layout.showError(e instanceof Error ? e.message : String(e));
    }
  },
});
layout.right.appendChild(side);

const hook: VesselHydroHook<Values> = {
  params: controls.params,
  setParams: (partial) => controls.set(partial),
  // No simulation on this page: the clock is the view's (seconds of frames drawn since load).
  time: () => viewTime,
  bodies: () => (current ? [{ name: current.baseName, pose: [0, 0, 0, 0, 0, 0] }] : []),
  ready: false,
};
Object.assign(hook, {
  /** Solves the current case (as the Solve button); resolves with the wall time, each worker's time [ms] and the case size. */
  solve: () => solve(),
  /** Cancels a running solve. */
  cancel: () => solver.cancel(),
  /** Progress of the running (or last) solve, 0–1. */
  progress: () => solver.progress.value,
  /** Whether a solve is running. */
  solving: () => solver.running,
  /** Workers of the running (or last) solve. */
  workers: () => solver.workerCount,
  /** The mesh drawn: name, panel count, panels drawn. */
  mesh: () => (current ? { name: current.baseName, panelCount: current.mesh.panelCount, drawnPanels: meshObject?.panelCount ?? 0 } : null),
  /** The curves plotted (plain numbers), or null before the first solve. */
  charts: () => shown,
  /** The WAMIT files of the last result, or null. */
  wamitFiles: () => downloads.files(),
  /** Animation frames run since the page loaded (the main thread keeps running them while it solves). */
  frames: () => frames,
  /** Scenes drawn since the page loaded (only when the mesh or the camera changed). */
  renders: () => viewer.renderCount,
});
installHook(hook);
viewer.onFrame((dt) => {
  frames++;
  viewTime += dt;
});

void controls
  .refresh()
  .then(() => {
    hook.ready = true;
  })
  .catch((e: unknown) => layout.showError(e instanceof Error ? e.message : String(e)));
viewer.start();
