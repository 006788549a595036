/**
 * Seed paper Sect. 5.7 — FPSO in regular waves from BEM RAOs: the FPSO (a box of Table 1's dimensions) on an
 * ocean whose wave is the one driving the motions; sliders for wave amplitude (5 values), period (30 values) and
 * heading (25 values, every 15°); 6-DOF plots, and the verification of the paper: the plotted amplitude next
 * to RAO × A from the `.4` file. Users can upload their own WAMIT files or RAO table.
 */
import { parseWamit4, type RaoTable, raoTableFromWamit4, RegularWaveResponse, Scenario, SimulationClock } from 'vessel-hydro';
import { BoxObject, OceanSurface } from 'vessel-hydro/three';
import { createLayout, addSpacer } from './shared/page.js';
import { createViewer } from './shared/viewer.js';
import { createControls, type ParamSpec } from './shared/params.js';
import { createHud } from './shared/hud.js';
import { LivePlot } from './shared/plot.js';
import { installHook } from './shared/hook.js';
import './bem/bem.css';
import { AmplitudePanel, amplitudeRows, type AmplitudeRow } from './bem/amplitudeTable.js';
import { DOF_NAMES } from './bem/curves.js';
import { loadCaseTexts } from './bem/data.js';
import { FPSO_HULL, SUEZMAX_HULL } from './bem/design.js';
import { assembleMassMatrix, parseMassProperties, type BemBody } from './bem/massProperties.js';
import { raoWave, regularWaveFromParams } from './bem/motion.js';
import { readUpload, type UploadReport } from './bem/upload.js';
import { createMultiUpload } from './bem/uploadPanel.js';

const spec = {
  waveAmplitude: { value: 1, min: 1, max: 5, step: 1, label: 'Wave amplitude [m]', folder: 'Wave' },
  wavePeriod: { value: 10, min: 1, max: 30, step: 1, label: 'Wave period [s]', folder: 'Wave' },
  waveHeadingDeg: { value: 150, min: 0, max: 360, step: 15, label: 'Wave heading [deg]', folder: 'Wave' },
  timeScale: { value: 1, min: 0.25, max: 8, step: 0.25, label: 'Time scale [-]' },
  paused: { value: false as boolean, label: 'Paused' },
} satisfies ParamSpec;

const COLORS = ['#1f5fbf', '#2e7d32', '#c62828'];

/** The data animated now: the table, its bodies and where it came from. */
interface Source {
  table: RaoTable;
  bodies: { name: string; origin: readonly number[]; length: number; beam: number; depth: number; draft: number }[];
  label: string;
}

function bodyViews(bodies: readonly BemBody[] | null, count: number): Source['bodies'] {
  return Array.from({ length: count }, (_, i) => {
    const b = bodies?.[i];
    const hull = i === 0 ? FPSO_HULL : SUEZMAX_HULL;
    // Body 0 is always called FPSO: the plots and the hook read its channels by that name.
    const name = i === 0 ? 'FPSO' : (b?.name ?? `body ${i + 1}`);
    const length = Number.isFinite(b?.length) ? b!.length : hull.length;
    const beam = Number.isFinite(b?.beam) ? b!.beam : hull.beam;
    const draft = Number.isFinite(b?.draft) ? b!.draft : hull.draft;
    return { name, origin: b?.origin ?? [0, -60 * i, 0], length, beam, depth: Math.max(draft * 1.4, hull.depth), draft };
  });
}

async function main(): Promise<void> {
  const layout = createLayout();
  const viewer = createViewer(layout.viewport, { cameraPosition: [-420, -300, 160], target: [40, 60, -10], far: 8000 });
  const controls = createControls(spec, { title: 'FPSO in regular waves', apply: (changed) => apply(changed) });
  const params = controls.params;

  const texts = await loadCaseTexts('fpso');
  const properties = parseMassProperties(JSON.parse(texts.json) as unknown, 'fpso.json');
  const warnings: string[] = [];
  const onWarning = (w: { message: string }): void => {
    if (!warnings.includes(w.message)) warnings.push(w.message);
  };
  let source: Source = {
    table: raoTableFromWamit4(parseWamit4(texts['4']!, { fileName: 'fpso.4' }), { onWarning }),
    bodies: bodyViews(properties.bodies, 1),
    label: 'fpso.4 (Capytaine, FPSO alone, no mooring)',
  };

  // The RAO response is the motion model; the bodies' origins are its placements.
  const motionModel = (): RegularWaveResponse =>
    new RegularWaveResponse(source.table, raoWave(params), { placements: source.bodies.map((b) => ({ x: b.origin[0] ?? 0, y: b.origin[1] ?? 0 })) });
  let model = motionModel();
  // One clock for every scenario of the page; up to 8 simulated seconds per frame (the RAO model's steps are cheap).
  const clock = new SimulationClock({ timeScale: params.timeScale, paused: params.paused, maxSubSteps: 960 });
  const makeScenario = (): Scenario =>
    new Scenario({
      bodies: source.bodies.map((b) => ({ name: b.name })),
      model,
      clock,
      record: { interval: 1 / 20, capacity: 2400 },
    });
  let scenario = makeScenario();
  let changedAt = 0;

  const initialWave = regularWaveFromParams(params);
  const ocean = new OceanSurface((x, y, t) => initialWave.elevation(x, y, t), { size: 1400, segments: 140 });
  viewer.sync.setOcean(ocean);
  const addBodies = (): void => {
    for (const old of viewer.sync.clearBodies()) old.dispose();
    source.bodies.forEach((b, i) => viewer.sync.addBody(new BoxObject({ length: b.length, breadth: b.beam, height: b.depth, draft: b.draft, upperColor: i === 0 ? '#c9c9c9' : '#d9c9a0' })));
  };
  addBodies();

  const hud = createHud({
    title: 'FPSO in regular waves from BEM RAOs (Sect. 5.7)',
    description: 'Motions x(t) = A·|ξ|·cos(ωt + arg ξ) from the RAO table; the ocean shows the same wave. Between BEM periods ξ is interpolated linearly in ω on (Re, Im).',
    time: () => scenario.time,
    paused: () => scenario.clock.paused,
    setPaused: (p) => controls.set({ paused: p }),
    reset: () => {
      scenario.reset();
      changedAt = 0;
    },
  });
  const setSource = hud.addStatus('');
  const setWarning = hud.addStatus('');
  const amplitudes = new AmplitudePanel('Verification: plotted amplitude vs RAO × A');
  const upload = createMultiUpload({
    label: 'Upload WAMIT files or an RAO table',
    onFiles: async (files) => {
      const fallbackMass = { mass: assembleMassMatrix(properties.bodies), caseName: 'fpso.json' };
      const result = await readUpload(files, { fallbackMass });
      // Everything validated: only now replace the running data.
      const bodies = bodyViews(result.bodies, result.table.dofCount / 6);
      source = { table: result.table, bodies, label: `${result.report.files.join(', ')} (uploaded)` };
      rebuild(true);
      lastReport = result.report;
      return result.report.summary;
    },
  });
  let lastReport: UploadReport | null = null;
  const translations = new LivePlot({
    title: 'FPSO translations',
    series: (['surge', 'sway', 'heave'] as const).map((d, i) => ({ channel: `FPSO.${d}`, label: d, unit: 'm', color: COLORS[i]! })),
    windowSeconds: 40,
    height: 170,
  });
  const rotations = new LivePlot({
    title: 'FPSO rotations',
    series: (['roll', 'pitch', 'yaw'] as const).map((d, i) => ({ channel: `FPSO.${d}`, label: d, unit: 'deg', scale: 180 / Math.PI, color: COLORS[i]! })),
    windowSeconds: 40,
    height: 170,
  });
  // Left: case, time and the live plots; right (under the GUI): verification table and upload.
  layout.column.append(hud.element);
  addSpacer(layout.column);
  layout.column.append(translations.element, rotations.element);
  const right = document.createElement('div');
  right.className = 'bem-right bem-below-gui';
  right.append(amplitudes.element, upload.element);
  document.body.appendChild(right);

  let rows: AmplitudeRow[] = [];
  const describeSource = (): void => {
    const t = source.table;
    const p = params.wavePeriod;
    const inRange = p >= t.periods[0]! - 1e-9 && p <= t.periods[t.periods.length - 1]! + 1e-9;
    setSource(`Data: ${source.label}. ${inRange ? '' : `T = ${p} s is outside the table's periods (${t.periods[0]!.toFixed(1)}–${t.periods[t.periods.length - 1]!.toFixed(1)} s): ξ is held at the nearest period.`}`);
    setWarning(warnings.length > 0 ? `Note: ${warnings[warnings.length - 1]}` : '');
  };
  const attachPlots = (): void => {
    translations.attach(scenario.process);
    rotations.attach(scenario.process);
  };
  const rebuild = (newBodies: boolean): void => {
    model = motionModel();
    const wave = regularWaveFromParams(params);
    ocean.elevation = (x, y, t) => wave.elevation(x, y, t);
    if (newBodies) {
      scenario = makeScenario();
      addBodies();
      attachPlots();
      changedAt = scenario.time;
    } else {
      scenario.setModel(model);
      changedAt = scenario.time;
    }
    describeSource();
  };
  function apply(changed: readonly string[]): void {
    if (changed.includes('timeScale')) scenario.clock.setTimeScale(params.timeScale);
    if (changed.includes('paused')) scenario.clock.setPaused(params.paused);
    if (changed.some((k) => k === 'waveAmplitude' || k === 'wavePeriod' || k === 'waveHeadingDeg')) rebuild(false);
  }
  attachPlots();
  describeSource();

  let sinceTable = Infinity;
  viewer.onFrame((dt) => {
    scenario.update(dt);
    viewer.sync.update({ time: scenario.time, poses: scenario.poses });
    translations.tick(dt);
    rotations.tick(dt);
    hud.update();
    sinceTable += dt;
    if (sinceTable > 0.25) {
      sinceTable = 0;
      rows = amplitudeRows(model, scenario.process, 'FPSO', 0, changedAt);
      amplitudes.show(rows);
    }
  });
  viewer.start();

  const hook = installHook({
    params,
    setParams: (partial) => controls.set(partial),
    time: () => scenario.time,
    bodies: () => scenario.bodies(),
    series: () => {
      const a = translations.data();
      const b = rotations.data();
      return { time: a.time, values: { ...a.values, ...b.values } };
    },
    csv: () => scenario.toCSV(),
    ready: false,
  });
  Object.assign(hook, {
    /** Verification rows (RAO, RAO × A, plotted amplitude) in m and deg. */
    amplitudes: () => amplitudeRows(model, scenario.process, 'FPSO', 0, changedAt),
    /** Report of the last accepted upload. */
    uploadReport: () => lastReport,
    /** The wave as the model uses it and the time of the last change [s]. */
    state: () => ({ changedAt, omega: model.omega, dofs: DOF_NAMES }),
  });
  hook.ready = true;
}

void main();
