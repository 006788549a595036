/**
 * Irregular seas (issue 6): a case (single vessel with closed-form motions, FPSO or side-by-side from BEM
 * RAOs) in a JONSWAP sea with optional cos^{2s} spreading and a seed. The ocean and the motions come from the
 * same wave components, so the vessels ride the waves drawn. Panels: wave and response spectra, short-term
 * statistics (spectral and of the synthesised sea), and an operability table computed in a Web Worker.
 */
import uPlot from 'uplot';
import 'uplot/dist/uPlot.min.css';
import {
  IrregularResponse,
  Scenario,
  cos2sSpreading,
  dofChannels,
  irregularSea,
  jonswapSpectrum,
  logFrequencies,
  parseWamit4,
  pointMotionChannel,
  raoTableFromWamit4,
  relativeMotionChannel,
  responseSpectra,
  responseStatistics,
  seaResponseStatistics,
  transferFromJensen,
  transferFromRaoTable,
  type IrregularSea,
  type JensenHullParams,
  type OceanGridEvaluator,
  type ResponseChannel,
  type ResponseStatistics,
  type TransferFunction,
  type WaveSpectrum,
} from 'vessel-hydro';
import { BoxObject, OceanSurface } from 'vessel-hydro/three';
import { createCasePage, commonParams, type CasePageContext } from './shared/casePage.js';
import type { ParamValues } from './shared/params.js';
import { criteriaOf, type HawserCriterion, type OperabilityMessage, type OperabilityRequest, type OperabilitySource } from './operability.worker.js';

const DEG = Math.PI / 180;
const CASES = ['single vessel (closed form)', 'FPSO (BEM)', 'side-by-side (BEM)'] as const;
type CaseName = (typeof CASES)[number];

const params = {
  caseName: { value: 'FPSO (BEM)' as string, options: CASES, label: 'Case', folder: 'Case' },
  hs: { value: 3, min: 0, max: 10, step: 0.25, label: 'Hs [m]', folder: 'Sea state' },
  tp: { value: 11, min: 4, max: 20, step: 0.5, label: 'Tp [s]', folder: 'Sea state' },
  gamma: { value: 3.3, min: 1, max: 7, step: 0.1, label: 'JONSWAP γ (1 = PM)', folder: 'Sea state' },
  waveHeadingDeg: { value: 165, min: 0, max: 360, step: 15, label: 'Wave heading [deg] (180 = head)', folder: 'Sea state' },
  spreadingS: { value: 0, min: 0, max: 10, step: 1, label: 'Spreading s, cos^2s (0 = long-crested)', folder: 'Sea state' },
  seed: { value: 1, min: 1, max: 9999, step: 1, label: 'Seed', folder: 'Sea state' },
  components: { value: 200, min: 20, max: 400, step: 10, label: 'Wave components', folder: 'Sea state' },
  rollLimitDeg: { value: 2, min: 0.5, max: 10, step: 0.5, label: 'Roll sig. amplitude limit [deg]', folder: 'Operability' },
  accelerationLimit: { value: 1.5, min: 0.2, max: 5, step: 0.1, label: 'Crane tip acc. MPM limit [m/s²]', folder: 'Operability' },
  ...commonParams(),
};
type Params = ParamValues<typeof params>;

/** One case: bodies to draw, the transfer function and what the worker needs to rebuild it. */
interface LoadedCase {
  name: CaseName;
  bodies: { name: string; x: number; y: number; length: number; beam: number; depth: number; draft: number }[];
  dofCount: number;
  transfer: TransferFunction;
  source: OperabilitySource;
  /** Wave headings the data cover [deg] (side-by-side: 150–210 only). */
  headingsDeg: number[];
  cranePoint: [number, number, number];
  hawser?: HawserCriterion;
  oceanSize: number;
  camera: [number, number, number];
}

const PSV: JensenHullParams = { length: 80, beam: 18, draft: 6, blockCoefficient: 0.7, waterplaneCoefficient: 0.85, gmt: 1.5 };
const EVERY_15 = Array.from({ length: 24 }, (_, i) => i * 15);

async function loadCase(name: CaseName): Promise<LoadedCase> {
  if (name === 'single vessel (closed form)') {
    return {
      name,
      bodies: [{ name: 'vessel', x: 0, y: 0, length: PSV.length, beam: PSV.beam, depth: 9, draft: PSV.draft }],
      dofCount: 6,
      transfer: transferFromJensen(PSV),
      source: { kind: 'jensen', hull: PSV },
      headingsDeg: EVERY_15,
      cranePoint: [25, -7, 12],
      oceanSize: 400,
      camera: [-120, -140, 60],
    };
  }
  if (name === 'FPSO (BEM)') {
    const text4 = (await import('../data/fpso/fpso.4?raw')).default;
    const table = raoTableFromWamit4(parseWamit4(text4, { fileName: 'fpso.4' }));
    return {
      name,
      bodies: [{ name: 'vessel', x: 0, y: 0, length: 316.5, beam: 56, depth: 28, draft: 10 }],
      dofCount: 6,
      transfer: transferFromRaoTable(table),
      source: { kind: 'bem', text4, fileName: 'fpso.4' },
      headingsDeg: EVERY_15,
      cranePoint: [120, 22, 30],
      oceanSize: 900,
      camera: [-420, -330, 160],
    };
  }
  const text4 = (await import('../data/side-by-side/side-by-side.4?raw')).default;
  const table = raoTableFromWamit4(parseWamit4(text4, { fileName: 'side-by-side.4' }));
  return {
    name,
    bodies: [
      { name: 'vessel', x: 0, y: 0, length: 316.5, beam: 56, depth: 28, draft: 10 },
      { name: 'suezmax', x: 0, y: -56, length: 264.8, beam: 48, depth: 24, draft: 16.4 },
    ],
    dofCount: 12,
    transfer: transferFromRaoTable(table),
    source: { kind: 'bem', text4, fileName: 'side-by-side.4' },
    headingsDeg: [150, 165, 180, 195, 210],
    cranePoint: [120, 22, 30],
    // Bow hawser: FPSO side (y = −28) to the Suezmax's port bow (y = −56 + 24), 10 m apart along x.
    hawser: { a: [100, -28, 4], b: [90, 24, 4], stiffness: 1.2e6, pretension: 3e5, breakingLoad: 3e6, safetyFactor: 1.67 },
    oceanSize: 900,
    camera: [-420, -380, 170],
  };
}

/** Ocean heights for `OceanSurface` from one grid pass per frame (its vertex rows run from +y to −y). */
function gridElevation(sea: IrregularSea, size: number, segments: number): { elevation: (x: number, y: number, t: number) => number; evaluator: OceanGridEvaluator } {
  const spacing = size / segments;
  const evaluator = sea.createGridEvaluator({ x0: -size / 2, y0: size / 2, dx: spacing, dy: -spacing, nx: segments + 1, ny: segments + 1 });
  return { elevation: evaluator.elevationFunction(), evaluator };
}

// ---------------------------------------------------------------------------------------------------------
// Panels (DOM built with textContent only)

function panel(title: string): { root: HTMLDivElement; body: HTMLDivElement } {
  const root = document.createElement('div');
  root.className = 'vh-panel';
  root.style.marginTop = '8px';
  root.style.maxWidth = '520px';
  const t = document.createElement('div');
  t.className = 'vh-panel-title';
  t.textContent = title;
  const body = document.createElement('div');
  root.append(t, body);
  return { root, body };
}

function table(headers: readonly string[], rows: readonly (readonly string[])[], testid: string): HTMLTableElement {
  const el = document.createElement('table');
  el.dataset.testid = testid;
  el.style.borderCollapse = 'collapse';
  el.style.fontVariantNumeric = 'tabular-nums';
  const head = el.createTHead().insertRow();
  for (const h of headers) {
    const th = document.createElement('th');
    th.textContent = h;
    th.style.padding = '1px 6px';
    th.style.textAlign = 'right';
    head.appendChild(th);
  }
  const body = el.createTBody();
  for (const r of rows) {
    const tr = body.insertRow();
    r.forEach((v, i) => {
      const td = tr.insertCell();
      td.textContent = v;
      td.style.padding = '1px 6px';
      td.style.textAlign = i === 0 ? 'left' : 'right';
    });
  }
  return el;
}

/** Unit and display factor of a channel: rotations in degrees. */
function display(channel: ResponseChannel): { unit: string; scale: number } {
  if (/roll|pitch|yaw/.test(channel.name)) return { unit: 'deg', scale: 1 / DEG };
  if (/acceleration/.test(channel.name)) return { unit: 'm/s²', scale: 1 };
  if (/tension/.test(channel.name)) return { unit: 'kN', scale: 1e-3 };
  return { unit: 'm', scale: 1 };
}

interface StatisticsRow {
  channel: string;
  unit: string;
  /** From the spectrum: significant value 4√m0, zero-crossing period, 3-hour most probable maximum. */
  significant: number;
  tz: number;
  mpm3h: number;
  /** Of the synthesised sea's components (what the animation shows). */
  significantSea: number;
}

async function main(): Promise<void> {
  let loaded: LoadedCase | undefined;
  let loadedName: CaseName | undefined;
  let sea: IrregularSea | undefined;
  let spectrum: WaveSpectrum | undefined;
  let response: IrregularResponse | undefined;
  let scenario: Scenario | undefined;
  let ocean: OceanSurface | undefined;
  let oceanGrid: OceanGridEvaluator | undefined;
  let statistics: StatisticsRow[] = [];
  let setStatus: ((text: string) => void) | undefined;
  let spectraPlot: uPlot | undefined;
  const statsPanel = panel('Short-term statistics (3 h)');
  const spectraPanel = panel('Wave and response spectra (body 0)');
  const operabilityPanel = panel('Operability (Web Worker)');

  const channelsOf = (c: LoadedCase): ResponseChannel[] => {
    const list: ResponseChannel[] = dofChannels(c.dofCount);
    list.push(pointMotionChannel({ dofCount: c.dofCount, point: c.cranePoint, derivative: 2, name: 'crane tip vertical acceleration' }));
    if (c.hawser) {
      const h = c.hawser;
      list.push(relativeMotionChannel({ dofCount: c.dofCount, a: { body: 0, point: h.a }, b: { body: 1, point: h.b }, direction: [h.b[0] - h.a[0], h.b[1] - h.a[1], h.b[2] - h.a[2]], scale: h.stiffness, name: 'hawser dynamic tension' }));
    }
    return list;
  };

  const showSpectra = (c: LoadedCase, p: Params): void => {
    if (!spectrum) return;
    const omega = logFrequencies(Math.max(0.15, spectrum.omegaMin), Math.min(2.5, spectrum.omegaMax), 240);
    const seaState = { spectrum, heading: p.waveHeadingDeg * DEG, ...(p.spreadingS > 0 ? { spreading: cos2sSpreading(p.spreadingS) } : {}) };
    const channels = dofChannels(c.dofCount).slice(2, 5);
    const r = responseSpectra(c.transfer, seaState, channels, { dofCount: c.dofCount, omega });
    const wave = Array.from(omega, (w) => spectrum!.density(w));
    const deg2 = 1 / (DEG * DEG);
    const data: uPlot.AlignedData = [Array.from(omega), wave, Array.from(r[0]!.density), Array.from(r[1]!.density, (v) => v * deg2), Array.from(r[2]!.density, (v) => v * deg2)];
    if (!spectraPlot) {
      spectraPlot = new uPlot({
        width: 420,
        height: 190,
        scales: { x: { time: false }, m: { auto: true }, d: { auto: true } },
        axes: [
          { label: 'ω [rad/s]', stroke: '#333' },
          { scale: 'm', label: '[m²·s]', stroke: '#333' },
          { scale: 'd', label: '[deg²·s]', side: 1, stroke: '#333', grid: { show: false } },
        ],
        legend: { live: false },
        cursor: { show: false },
        series: [
          { label: 'ω' },
          { label: 'S_ζ [m²s]', stroke: '#1f5fbf', width: 2, scale: 'm', points: { show: false } },
          { label: 'heave [m²s]', stroke: '#2e7d32', width: 1.5, scale: 'm', points: { show: false } },
          { label: 'roll [deg²s]', stroke: '#c62828', width: 1.5, scale: 'd', points: { show: false } },
          { label: 'pitch [deg²s]', stroke: '#ef6c00', width: 1.5, scale: 'd', points: { show: false } },
        ],
      }, data, spectraPanel.body);
    } else spectraPlot.setData(data);
  };

  const showStatistics = (c: LoadedCase, p: Params): void => {
    if (!spectrum || !sea) return;
    const channels = channelsOf(c);
    const seaState = { spectrum, heading: p.waveHeadingDeg * DEG, ...(p.spreadingS > 0 ? { spreading: cos2sSpreading(p.spreadingS) } : {}) };
    const spectral: ResponseStatistics[] = responseStatistics(c.transfer, seaState, channels, { dofCount: c.dofCount, durationS: 10800, directions: 15 });
    const synthesised = seaResponseStatistics(c.transfer, sea, channels, { dofCount: c.dofCount });
    statistics = channels.map((ch, i) => {
      const { unit, scale } = display(ch);
      return {
        channel: ch.name,
        unit,
        significant: spectral[i]!.significant * scale,
        tz: spectral[i]!.zeroCrossingPeriod,
        mpm3h: spectral[i]!.mostProbableMaximum * scale,
        significantSea: synthesised[i]!.significant * scale,
      };
    });
    const f = (v: number, d = 3): string => (Number.isFinite(v) ? v.toPrecision(d) : '–');
    const label = (name: string): string => name.replace('vertical acceleration', 'vert. acc.').replace('dynamic tension', 'dyn. tension');
    const rows = statistics.map((s) => [`${label(s.channel)} [${s.unit}]`, f(s.significant), f(s.significantSea), f(s.tz), f(s.mpm3h)]);
    statsPanel.body.replaceChildren(
      table(['channel', 'sig. 4√m0', 'sea 4√m0', 'Tz [s]', 'MPM ampl.'], rows, 'statistics'),
    );
    const note = document.createElement('div');
    note.textContent = `sig.: from |ξ|²S over frequency and spreading; sea: from the ${sea.count} drawn components (discretised Hs = ${sea.significantWaveHeight.toFixed(3)} m); MPM ampl.: most probable largest amplitude in 3 h.`;
    note.style.marginTop = '4px';
    statsPanel.body.appendChild(note);
  };

  const build = async (changed: readonly (keyof typeof params)[], p: Params, ctx: CasePageContext<typeof params>): Promise<Scenario> => {
    const caseName = p.caseName as CaseName;
    const caseChanged = loadedName !== caseName || !loaded;
    const next = caseChanged ? await loadCase(caseName) : loaded!;
    const seaChanged = caseChanged || changed.some((k) => ['hs', 'tp', 'gamma', 'waveHeadingDeg', 'spreadingS', 'seed', 'components'].includes(k as string));
    if (seaChanged) {
      // Build everything new before replacing anything, so a failure keeps the running case.
      const nextSpectrum = jonswapSpectrum({ hs: p.hs, tp: p.tp, gamma: p.gamma });
      const nextSea = irregularSea(nextSpectrum, {
        count: p.components,
        seed: p.seed,
        heading: p.waveHeadingDeg * DEG,
        ...(p.spreadingS > 0 ? { spreading: cos2sSpreading(p.spreadingS) } : {}),
      });
      // The response is the motion model; the case's body positions are its placements.
      const nextResponse = new IrregularResponse(nextSea, next.transfer, { dofCount: next.dofCount, placements: next.bodies.map((b) => ({ x: b.x, y: b.y })) });
      spectrum = nextSpectrum;
      sea = nextSea;
      response = nextResponse;
    }
    loaded = next;
    loadedName = caseName;
    const model = response!;
    if (caseChanged || !scenario) {
      scenario = new Scenario({
        bodies: next.bodies.map((b) => ({ name: b.name })),
        model,
        record: { interval: 1 / 20, capacity: 2400 },
      });
      for (const old of ctx.viewer.sync.clearBodies()) old.dispose();
      next.bodies.forEach((b, i) => ctx.viewer.sync.addBody(new BoxObject({ length: b.length, breadth: b.beam, height: b.depth, draft: b.draft, upperColor: i === 0 ? '#c9c9c9' : '#d9c9a0' })));
      if (ocean) ocean.dispose();
      const grid = gridElevation(sea!, next.oceanSize, 128);
      ocean = new OceanSurface(grid.elevation, { size: next.oceanSize, segments: 128 });
      oceanGrid = grid.evaluator;
      ctx.viewer.sync.setOcean(ocean);
      ctx.viewer.setView(next.camera, [0, next.bodies.length > 1 ? -28 : 0, 0]);
    } else {
      scenario.setModel(model);
      if (seaChanged && ocean) {
        const grid = gridElevation(sea!, next.oceanSize, 128);
        ocean.elevation = grid.elevation;
        oceanGrid = grid.evaluator;
      }
    }
    if (!setStatus) setStatus = ctx.hud.addStatus('');
    const headingNote = next.headingsDeg.includes(p.waveHeadingDeg) || next.name !== 'side-by-side (BEM)' ? '' : ' (outside the 150–210° of the BEM data: interpolated across the gap)';
    setStatus(`${next.name}: ${sea!.count} components, seed ${p.seed}, Hs ${p.hs} m, Tp ${p.tp} s, γ ${p.gamma}, heading ${p.waveHeadingDeg}°${headingNote}.`);
    showStatistics(next, p);
    showSpectra(next, p);
    return scenario;
  };

  const ctx = await createCasePage({
    title: 'Irregular sea: responses and operability',
    description: 'JONSWAP sea with random phases from a seed; the ocean and all motions are sums of the same components. Spectra, 3-hour statistics and a go / no-go table.',
    params,
    camera: { cameraPosition: [-420, -330, 160], target: [0, 0, 0], far: 8000 },
    plot: {
      title: 'Body 0 motions',
      series: [
        { channel: 'vessel.heave', label: 'heave', unit: 'm', color: '#2e7d32' },
        { channel: 'vessel.roll', label: 'roll', unit: 'deg', scale: 1 / DEG, color: '#c62828' },
        { channel: 'vessel.pitch', label: 'pitch', unit: 'deg', scale: 1 / DEG, color: '#ef6c00' },
      ],
      windowSeconds: 120,
      height: 170,
    },
    build,
    frame(sc, _dt, c) {
      c.viewer.sync.update({ time: sc.time, poses: sc.poses });
    },
  });

  ctx.layout.column.appendChild(spectraPanel.root);
  const right = ctx.layout.right;
  right.style.maxHeight = 'calc(100vh - 20px)';
  right.style.overflowY = 'auto';
  right.append(operabilityPanel.root, statsPanel.root);
  ctx.controls.gui.folders.find((f) => f._title === 'Simulation')?.close();

  // ---- Operability: worker, progress bar, table for one heading
  const button = document.createElement('button');
  button.type = 'button';
  button.textContent = 'Compute operability table';
  button.dataset.testid = 'operability-run';
  const progress = document.createElement('progress');
  progress.max = 1;
  progress.value = 0;
  progress.dataset.testid = 'operability-progress';
  progress.style.width = '100%';
  const status = document.createElement('div');
  status.dataset.testid = 'operability-status';
  const headingSelect = document.createElement('select');
  headingSelect.dataset.testid = 'operability-heading';
  const tableHolder = document.createElement('div');
  operabilityPanel.body.append(button, progress, status, headingSelect, tableHolder);

  const HS = [0.5, 1, 1.5, 2, 2.5, 3, 3.5, 4, 5, 6];
  const TP = [5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 16, 18];
  let worker: Worker | undefined;
  let requestId = 0;
  let result: { request: OperabilityRequest; table: Extract<OperabilityMessage, { type: 'result' }>['table']; elapsedMs: number } | undefined;
  let pending: { resolve: () => void; reject: (e: Error) => void } | undefined;

  const showTable = (): void => {
    if (!result) return;
    const { table: t, request } = result;
    const h = Math.max(0, headingSelect.selectedIndex);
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
    const legend = document.createElement('div');
    legend.textContent = `Criteria: ${t.criteria.join('; ')}. Hover a cell for its utilisation.`;
    tableHolder.replaceChildren(grid, legend);
  };
  headingSelect.addEventListener('change', showTable);

  const runOperability = (): Promise<void> => {
    const c = loaded;
    if (!c) return Promise.reject(new Error('operability: the case is not loaded yet'));
    worker?.terminate();
    pending?.reject(new Error('operability: superseded by a new request'));
    worker = new Worker(new URL('./operability.worker.ts', import.meta.url), { type: 'module' });
    const p = ctx.controls.params;
    const request: OperabilityRequest = {
      id: ++requestId,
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
      durationS: 10800,
    };
    progress.value = 0;
    status.textContent = `Computing ${HS.length} Hs × ${TP.length} Tp × ${c.headingsDeg.length} headings …`;
    button.disabled = true;
    return new Promise<void>((resolve, reject) => {
      pending = { resolve, reject };
      worker!.onmessage = (event: MessageEvent<OperabilityMessage>) => {
        const m = event.data;
        if (m.id !== request.id) return;
        if (m.type === 'progress') progress.value = m.fraction;
        else if (m.type === 'error') {
          status.textContent = `Operability failed: ${m.message}`;
          button.disabled = false;
          pending = undefined;
          reject(new Error(m.message));
        } else {
          progress.value = 1;
          result = { request, table: m.table, elapsedMs: m.elapsedMs };
          headingSelect.replaceChildren(...c.headingsDeg.map((d) => {
            const o = document.createElement('option');
            o.textContent = `heading ${d}°`;
            return o;
          }));
          // Show the heading nearest to the one animated (angles compared modulo 360°).
          const gap = (d: number): number => Math.abs((((d - p.waveHeadingDeg) % 360) + 540) % 360 - 180);
          headingSelect.selectedIndex = c.headingsDeg.reduce((best, d, k) => (gap(d) < gap(c.headingsDeg[best]!) ? k : best), 0);
          let go = 0;
          for (const v of m.table.go) go += v;
          status.textContent = `${m.table.go.length} cells in ${m.elapsedMs.toFixed(0)} ms: ${go} go, ${m.table.go.length - go} no-go.`;
          button.disabled = false;
          showTable();
          pending = undefined;
          resolve();
        }
      };
      worker!.onerror = (e) => {
        status.textContent = `Operability worker error: ${e.message}`;
        button.disabled = false;
        pending = undefined;
        reject(new Error(e.message));
      };
      worker!.postMessage(request);
    });
  };
  button.addEventListener('click', () => void runOperability().catch(() => undefined));

  // ---- Hook extensions for tests and users' scripts.
  const hook = window.vesselHydro!;
  Object.assign(hook, {
    /** Rows of the statistics panel (display units: m, deg, m/s², kN). */
    statistics: () => statistics.map((s) => ({ ...s })),
    /** The synthesised sea: component count, seed, discretised Hs and a few components. */
    sea: () => (sea ? { count: sea.count, seed: sea.seed, hs: sea.significantWaveHeight, phases: Array.from(sea.phase.subarray(0, 5)), omega: Array.from(sea.omega.subarray(0, 5)) } : null),
    /** Drawn ocean height of vertex (row, column) against the sea's own ζ at that point and the current time. */
    oceanCheck: (row: number, column: number) => {
      if (!ocean || !sea || !scenario || !loaded) return null;
      const size = loaded.oceanSize;
      const x = -size / 2 + (column * size) / 128;
      const y = size / 2 - (row * size) / 128;
      return { drawn: ocean.heightAt(row, column), expected: sea.elevation(x, y, scenario.time), time: scenario.time, x, y, grid: oceanGrid ? oceanGrid.nx : 0 };
    },
    /** Runs the operability table in the worker; resolves when the table is shown. */
    operability: () => runOperability(),
    /** The last operability result (plain data), or null. */
    lastOperability: () =>
      result
        ? {
            hs: result.request.hs,
            tp: result.request.tp,
            headingsDeg: result.request.headingsDeg,
            criteria: result.table.criteria,
            go: Array.from(result.table.go),
            utilisation: Array.from(result.table.utilisation),
            elapsedMs: result.elapsedMs,
            progress: progress.value,
          }
        : null,
    /** The criteria the worker applies, as names. */
    criteria: () => (loaded ? criteriaOf({ dofCount: loaded.dofCount, gamma: 1, spreadingS: 0, hs: [], tp: [], headingsDeg: [], rollLimitDeg: ctx.controls.params.rollLimitDeg, accelerationLimit: ctx.controls.params.accelerationLimit, accelerationPoint: loaded.cranePoint, ...(loaded.hawser ? { hawser: loaded.hawser } : {}), durationS: 10800 }).criteria.map((c) => c.name) : []),
  });
}

void main();
