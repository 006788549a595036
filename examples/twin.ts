/**
 * A digital twin (issue 16): the measured vessel, drawn solid, beside its model "ghost" (transparent) driven by
 * the sea state estimated from the measured motions ("the ship as a wave buoy"). The measurements come from a
 * recording (the bundled one, synthesised by the library from a known sea plus sensor noise, loads at start; or
 * an uploaded CSV) or from a live WebSocket (JSON lines; `npm run twin:replay -- file.csv` plays a file as a
 * ship). Every `updateSeconds` the last `windowMinutes` of motions give a new estimate (Hs, Tp, γ, heading,
 * spreading, with standard errors, and the non-parametric spectrum); the ghost, the plots (measured vs
 * modelled), the comparison and the alarms follow. Bad input (a refused CSV, a bad JSON line, a dropped socket)
 * is reported on the page and the twin keeps its last good state.
 *
 * Recipe: `params` declares the controls; `build` makes the scenario of the current source (two bodies, one
 * TwinModel); `frame` moves the scene and, with a stream, follows its newest sample. Modules in `./twin/`.
 */
import psvText from '../specs/psv.json?raw';
import recordingText from '../data/twin/psv-recording.csv?raw';
import { jensenParamsFromFloatingCondition, parseShipSpec, Scenario, Ship, transferFromJensen, type ShipSpec } from 'vessel-hydro';
import { derivedBoxes, OceanSurface, ShipObject } from 'vessel-hydro/three';
import { createCasePage, commonParams } from './shared/casePage.js';
import { StatusLine } from './shared/statusLine.js';
import { addPanels } from './shared/panels.js';
import type { ParamValues } from './shared/params.js';
import { TwinSource } from './twin/source.js';
import { TwinModel } from './twin/model.js';
import { SeaStatePanel, type TwinEstimate } from './twin/seaState.js';
import { AlarmsPanel } from './twin/alarms.js';
import { ConnectPanel } from './twin/connect.js';
import { Estimator } from './twin/estimator.js';

const DEG = Math.PI / 180;
const BUNDLED = 'psv-recording.csv';
/** Shortest window the estimator accepts [s]. */
const MIN_WINDOW = 300;

const params = {
  windowMinutes: { value: 10, min: 5, max: 25, step: 1, label: 'Estimation window [min]', folder: 'Estimation' },
  updateSeconds: { value: 30, min: 10, max: 300, step: 10, label: 'New estimate every [s of data]', folder: 'Estimation' },
  rollLimitDeg: { value: 4, min: 0.5, max: 15, step: 0.5, label: 'Roll alarm [deg]', folder: 'Alarms' },
  tensionLimitKN: { value: 500, min: 10, max: 5000, step: 10, label: 'Tension alarm [kN]', folder: 'Alarms' },
  rmsRatioLimit: { value: 1.5, min: 1.1, max: 3, step: 0.05, label: 'Allowed RMS ratio measured/model', folder: 'Alarms' },
  ...commonParams(),
};

// The PSV: its closed-form RAOs (a RaoTable in the estimation worker, a transfer function for the ghost).
const spec = parseShipSpec(JSON.parse(psvText), { fileName: 'specs/psv.json' });
const condition = new Ship(spec).floatingCondition();
const hullParams = jensenParamsFromFloatingCondition(condition);
const transfer = transferFromJensen(hullParams);
const ghostSpec: ShipSpec = { ...spec, structure: { ...spec.structure, hull: { ...spec.structure.hull, style: { ...(spec.structure.hull.style ?? {}), opacity: 0.35, upperColor: '#8fb8ff', lowerColor: '#4f78c0' } } } };

// A WebSocket to connect to at start (`?ws=ws://…`), read before the controls rewrite the query string.
const startUrl = new URLSearchParams(window.location.search).get('ws');
const source = new TwinSource();
const seaPanel = new SeaStatePanel();
const alarms = new AlarmsPanel();
const status = new StatusLine();
let model: TwinModel | undefined;
let scenario: Scenario | undefined;
let builtVersion = -1;
let sourceVersion = 0;
let lastEstimate: TwinEstimate | undefined;
let lastEstimateAt = -Infinity; // record time of the last estimate [s]
let lastEstimateWall = -Infinity; // performance.now() of the last estimate [ms]
let estimateError = '';
let sceneReady = false;
let lastState = '';
let lastWindow: ReturnType<TwinSource['window']>;
let lastLost: string | undefined;
let currentParams: ParamValues<typeof params> | undefined;
const estimator = new Estimator(hullParams, (e) => {
  lastEstimate = e;
  estimateError = '';
  seaPanel.show(e);
  model?.setSea({ hs: e.estimate.hs, tp: e.estimate.tp, heading: e.estimate.heading, gamma: e.estimate.gamma });
  if (currentParams) alarms.update(lastWindow, e.estimate, transfer, currentParams, lastLost);
}, (message) => {
  estimateError = message;
  seaPanel.showStatus(`No estimate from this window: ${message}${lastEstimate ? ' The last estimate is kept.' : ''}`);
});
let endReached = false;
const ocean = new OceanSurface((x, y, t) => model?.sea?.elevation(x, y, t) ?? 0, { size: 320, segments: 64 });

source.loadCsv(recordingText, BUNDLED);
seaPanel.clear('Waiting for the first estimate.', BUNDLED);

function estimateNow(time: number, p: ParamValues<typeof params>): void {
  const window = source.window(time, p.windowMinutes * 60);
  const lost = source.mode === 'stream' && (source.state === 'failed' || source.state === 'reconnecting') ? `Data: the stream is ${source.state}; the twin shows its last good state.` : undefined;
  lastWindow = window;
  lastLost = lost;
  currentParams = p;
  if (!window || window.duration < MIN_WINDOW) {
    seaPanel.showStatus(`Waiting for ${MIN_WINDOW} s of data (have ${(window?.duration ?? 0).toFixed(0)} s)${lastEstimate ? '; showing the last estimate' : ''}.`);
    alarms.update(window, lastEstimate?.estimate, transfer, p, lost);
    return;
  }
  lastEstimateAt = time;
  lastEstimateWall = performance.now();
  try {
    estimator.request(window.toSeaStateInput({ segment: 'last', window: p.windowMinutes * 60 }));
    seaPanel.showStatus(`Estimating from ${window.duration.toFixed(0)} s of motions…${lastEstimate ? ' (showing the last estimate)' : ''}`);
  } catch (e) {
    // No gap-free window: keep the last good estimate; say why.
    estimateError = e instanceof Error ? e.message : String(e);
    seaPanel.showStatus(`No estimate from this window: ${estimateError}${lastEstimate ? ' The last estimate is kept.' : ''}`);
  }
  alarms.update(window, lastEstimate?.estimate, transfer, p, lost);
}

const connectPanel = new ConnectPanel(source, {
  connect: (url) => source.connect(url),
  disconnect: () => source.disconnect(),
  loadBundled: () => {
    lastUpload = undefined;
    return source.loadCsv(recordingText, BUNDLED);
seaPanel.clear('Waiting for the first estimate.', BUNDLED);
  },
  loadCsv: (text, name) => {
    const summary = source.loadCsv(text, name, connectPanel.units());
    lastUpload = { text, name };
    return summary;
  },
  unitsChanged: () => {
    // Read the last upload again in the new units (a refused file keeps the current data and says why).
    if (!lastUpload) return;
    try {
      connectPanel.upload.showMessage(source.loadCsv(lastUpload.text, lastUpload.name, connectPanel.units()));
    } catch (e) {
      connectPanel.upload.showError(e instanceof Error ? e.message : String(e));
    }
  },
}, startUrl ?? 'ws://127.0.0.1:8765');
/** The last uploaded CSV, read again when the units of cells without one change. */
let lastUpload: { text: string; name: string } | undefined;
source.onChange = () => connectPanel.update();

void createCasePage({
  title: 'Digital twin: sea state from the ship’s motions',
  description: 'Measured PSV (solid) and its model (transparent) driven by the sea state estimated from the measured heave, roll and pitch. Load a CSV or connect to a WebSocket; the bundled recording is synthesised (Hs 2.5 m, Tp 9 s, heading 150°, 5 % noise).',
  params,
  camera: { cameraPosition: [-150, -160, 80], target: [0, -22, 0], far: 4000 },
  plot: [
    {
      title: 'Heave: measured vs model',
      series: [
        { channel: 'measured.heave', label: 'measured heave', unit: 'm', color: '#1f1f1f' },
        { channel: 'model.heave', label: 'model heave', unit: 'm', color: '#1f77b4' },
      ],
      windowSeconds: 120,
      height: 150,
      testId: 'twin-plot-heave',
    },
    {
      title: 'Roll and pitch: measured vs model',
      series: [
        { channel: 'measured.roll', label: 'measured roll', unit: 'deg', scale: 1 / DEG, color: '#b00020' },
        { channel: 'model.roll', label: 'model roll', unit: 'deg', scale: 1 / DEG, color: '#ff8a80' },
        { channel: 'measured.pitch', label: 'measured pitch', unit: 'deg', scale: 1 / DEG, color: '#2e7d32' },
        { channel: 'model.pitch', label: 'model pitch', unit: 'deg', scale: 1 / DEG, color: '#9ccc65' },
      ],
      windowSeconds: 120,
      height: 150,
      testId: 'twin-plot-rotations',
    },
  ],
  panels: () => ({ left: [connectPanel.panel.root] }),
  build(_changed, p, ctx) {
    if (!sceneReady) {
      const solid = new ShipObject({ hull: spec.structure.hull, draft: condition.draft, boxes: derivedBoxes(spec) });
      const ghost = new ShipObject({ hull: ghostSpec.structure.hull, draft: condition.draft });
      ctx.viewer.sync.addBody(solid);
      ctx.viewer.sync.addBody(ghost);
      ctx.viewer.sync.setOcean(ocean);
      sceneReady = true;
    }
    if (scenario && builtVersion === sourceVersion) {
      // Only the estimation or alarm settings changed: estimate again with them.
      estimateNow(scenario.time, p);
      return scenario;
    }
    const span = source.span();
    const start = source.mode === 'stream' ? span.end : Math.min(span.start + p.windowMinutes * 60, span.end);
    const next = new TwinModel(source, transfer);
    next.setSea(model?.sea && lastEstimate ? { hs: lastEstimate.estimate.hs, tp: lastEstimate.estimate.tp, heading: lastEstimate.estimate.heading, gamma: lastEstimate.estimate.gamma } : undefined);
    const built = new Scenario({
      bodies: [{ name: 'measured' }, { name: 'model' }],
      model: next,
      clock: { fixedStep: 1 / 20, maxSubSteps: 2000 },
      startTime: Number.isFinite(start) ? start : 0,
      record: { interval: 0.25, capacity: 2000 },
    });
    model = next;
    scenario = built;
    builtVersion = sourceVersion;
    endReached = false;
    lastEstimateAt = -Infinity;
    lastEstimateWall = -Infinity;
    status.show(ctx.hud, `${source.mode === 'stream' ? 'Live' : 'Recording'}: ${source.label}`);
    estimateNow(built.time, p);
    return built;
  },
  frame(sc, _dt, ctx) {
    const p = ctx.controls.params;
    if (source.mode === 'stream') {
      // The stream's newest sample is the time; the page clock does not run ahead of it.
      sc.clock.setTimeScale(0);
      const end = source.span().end;
      if (!p.paused && Number.isFinite(end) && end > sc.time + 1e-9) sc.advance(end - sc.time);
    } else {
      const end = source.span().end;
      if (sc.time >= end) {
        // The end of the recording: the time stops there (the next source restores the clock's speed).
        sc.clock.setTimeScale(0);
        if (!endReached) {
          endReached = true;
          status.show(ctx.hud, `Recording: ${source.label} — end reached; load another or connect to a stream.`);
        }
      }
    }
    if (source.state !== lastState) {
      // The data alarm follows the connection at once (not only at the next window).
      lastState = source.state;
      const lost = source.mode === 'stream' && (lastState === 'failed' || lastState === 'reconnecting') ? `Data: the stream is ${lastState}; the twin shows its last good state.` : undefined;
      lastLost = lost;
      alarms.update(lastWindow, lastEstimate?.estimate, transfer, p, lost);
    }
    const dueByData = sc.time - lastEstimateAt >= p.updateSeconds;
    const dueByWall = performance.now() - lastEstimateWall >= 2000; // at most one estimate per 2 s of wall time
    if (dueByData && dueByWall) {
      estimateNow(sc.time, p);
      connectPanel.update();
    }
    ctx.viewer.sync.update({ time: sc.time, poses: sc.poses });
  },
}).then((ctx) => {
  addPanels(ctx.layout, { right: [seaPanel.panel, alarms.panel] });
  ctx.controls.gui.folders.find((f) => f._title === 'Simulation')?.close();
  source.onNewSource = () => {
    // A new source: the previous source's estimate (and a window of it still being estimated) is not shown.
    sourceVersion++;
    lastEstimate = undefined;
    estimateError = '';
    estimator.reset();
    model?.setSea(undefined);
    seaPanel.clear(`No estimate yet for ${source.label}.`, source.label);
    void ctx.controls.refresh(['windowMinutes']).catch(() => undefined);
  };
  if (startUrl) source.connect(startUrl);
  // Hook extensions for tests and users' scripts (window.vesselHydro.twin).
  Object.assign(window.vesselHydro!, {
    twin: {
      mode: () => source.mode,
      label: () => source.label,
      state: () => source.state,
      connect: (url: string) => source.connect(url),
      disconnect: () => source.disconnect(),
      arrivals: () => source.arrivals.slice(),
      counts: () => ({ ...(source.stream?.counts ?? { messages: 0, samples: 0, dropped: 0, gaps: 0, missing: 0 }) }),
      recordLength: () => (source.mode === 'stream' ? source.stream?.buffer?.length ?? 0 : source.record?.length ?? 0),
      span: () => source.span(),
      messages: () => source.messages.slice(),
      estimate: () => (lastEstimate ? { hs: lastEstimate.estimate.hs, tp: lastEstimate.estimate.tp, heading: lastEstimate.estimate.heading, gamma: lastEstimate.estimate.gamma, from: lastEstimate.from, to: lastEstimate.to, uncertainty: { ...lastEstimate.estimate.uncertainty } } : null),
      estimateError: () => estimateError,
      estimatesDone: () => estimator.completed,
      comparison: () => alarms.rows.map((r) => ({ ...r })),
      alarms: () => alarms.alarms.map((a) => ({ ...a })),
    },
  });
});
