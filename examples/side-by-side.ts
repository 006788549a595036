/**
 * Seed paper Sect. 5.8 — side-by-side offloading: the FPSO with its spread mooring to the seabed and the
 * Suezmax alongside on hawsers and fenders. Each GUI toggle ("Suezmax present", "FPSO moored", "hawsers")
 * switches to the hydrodynamic model it means — one body or two (hydrodynamic coupling), with or without Cᴱ —
 * solved by the library from the BEM coefficients, never pre-baked. Live plots of both vessels' motions and of
 * the line and hawser tensions; the catenaries and hawsers follow the moving fairleads.
 */
import { type ProcessChannel, type RaoTable, RegularWaveResponse, Scenario, SimulationClock, VesselHydroError } from 'vessel-hydro';
import { BoxObject, CatenaryLineObject, HawserObject, MarkerObject, OceanSurface, SeabedObject } from 'vessel-hydro/three';
import { createLayout, addSpacer } from './shared/page.js';
import { createViewer } from './shared/viewer.js';
import { createControls, type ParamSpec } from './shared/params.js';
import { createHud } from './shared/hud.js';
import { LivePlot, type PlotSeries } from './shared/plot.js';
import { installHook } from './shared/hook.js';
import './bem/bem.css';
import { amplitudeRows } from './bem/amplitudeTable.js';
import { loadCaseTexts } from './bem/data.js';
import { COUPLINGS, DEFAULT_MOORING, FPSO_HULL, SUEZMAX_HULL, WATER_DEPTH } from './bem/design.js';
import { caseFromUpload, chooseOffloadingModel, loadBemCase, solveModel, type HydroModel, type OffloadingCases } from './bem/models.js';
import { raoWave, regularWaveFromParams } from './bem/motion.js';
import { OffloadingState, LINE_POINTS, type SpringDrawState } from './bem/offloadingState.js';
import { buildSpreadMooring, type SpreadMooring } from './bem/spreadMooring.js';
import { readUpload } from './bem/upload.js';
import { createMultiUpload } from './bem/uploadPanel.js';

const spec = {
  suezmaxPresent: { value: true as boolean, label: 'Suezmax present', folder: 'Case' },
  fpsoMoored: { value: true as boolean, label: 'FPSO moored', folder: 'Case' },
  hawsers: { value: true as boolean, label: 'Hawsers (and fenders)', folder: 'Case' },
  waveAmplitude: { value: 1, min: 1, max: 5, step: 1, label: 'Wave amplitude [m]', folder: 'Wave' },
  wavePeriod: { value: 10, min: 4, max: 30, step: 1, label: 'Wave period [s]', folder: 'Wave' },
  waveHeadingDeg: { value: 150, min: 150, max: 210, step: 30, label: 'Wave heading [deg]', folder: 'Wave' },
  pretensionKN: { value: DEFAULT_MOORING.pretensionKN, min: 300, max: 4000, step: 50, label: 'Pretension [kN]', folder: 'FPSO spread mooring' },
  lineLength: { value: DEFAULT_MOORING.lineLength, min: 1100, max: 4000, step: 50, label: 'Line length [m]', folder: 'FPSO spread mooring' },
  lineCount: { value: DEFAULT_MOORING.lineCount, min: 4, max: 32, step: 4, label: 'Number of lines', folder: 'FPSO spread mooring' },
  rollDampingPercent: { value: 0, min: 0, max: 20, step: 0.5, label: 'Viscous roll damping [% crit.]' },
  view: { value: 'ships', options: ['ships', 'mooring spread'], label: 'Camera' },
  timeScale: { value: 1, min: 0.25, max: 8, step: 0.25, label: 'Time scale [-]' },
  paused: { value: false as boolean, label: 'Paused' },
} satisfies ParamSpec;

const VIEWS: Record<string, { position: [number, number, number]; target: [number, number, number] }> = {
  ships: { position: [470, -330, 95], target: [-40, -20, -25] },
  'mooring spread': { position: [-2300, -3300, 1500], target: [0, 0, -500] },
};
const MOTION_COLORS = ['#1f5fbf', '#c62828', '#2e7d32'];
const TENSION_COLORS = ['#1f5fbf', '#5b8fd6', '#0d3b80', '#8fb3e8', '#c62828', '#e57373', '#8e1b1b', '#f2a0a0'];
const CLUSTERS = ['bow port', 'stern port', 'stern stbd', 'bow stbd'];
const DEG = 180 / Math.PI;

async function main(): Promise<void> {
  const layout = createLayout();
  const viewer = createViewer(layout.viewport, { cameraPosition: VIEWS.ships!.position, target: VIEWS.ships!.target, far: 20000 });
  const controls = createControls(spec, { title: 'Side-by-side offloading', apply: (changed) => apply(changed) });
  const params = controls.params;

  const [fpsoTexts, sbsTexts] = await Promise.all([loadCaseTexts('fpso'), loadCaseTexts('side-by-side')]);
  const cases: OffloadingCases & { suezmax: OffloadingCases['suezmax'] } = {
    fpso: loadBemCase('fpso', fpsoTexts),
    sideBySide: loadBemCase('side-by-side', sbsTexts),
    suezmax: undefined as unknown as OffloadingCases['suezmax'], // not used on this page
  };

  // Up to 8 simulated seconds per frame (timeScale 8 at a 4 Hz frame rate): the RAO model's steps are cheap.
  const clock = new SimulationClock({ timeScale: params.timeScale, paused: params.paused, maxSubSteps: 960 });
  let mooring: SpreadMooring = buildSpreadMooring(params);
  let hydro: HydroModel = chooseOffloadingModel(cases, params, mooring, params.rollDampingPercent);
  let table: RaoTable = solveModel(hydro);
  let uploaded: { table: RaoTable; label: string } | null = null;
  // The RAO response is the motion model; each body's origin is its placement.
  const motionModel = (): RegularWaveResponse =>
    new RegularWaveResponse(table, raoWave(params), { placements: bodyList().map((b) => ({ x: b.origin[0], y: b.origin[1] })) });
  let motion = motionModel();
  let state = new OffloadingState([], []);
  let scenario: Scenario | null = null;
  let changedAt = 0;

  // Scene: ocean, seabed, hulls, lines, hawsers, fenders.
  const initialWave = regularWaveFromParams(params);
  const ocean = new OceanSurface((x, y, t) => initialWave.elevation(x, y, t), { size: 4000, segments: 200, opacity: 0.6 });
  viewer.sync.setOcean(ocean);
  viewer.sync.addStatic(new SeabedObject(WATER_DEPTH, { size: 5200, gridSpacing: 200 }));
  // Hawser objects are created once; a hawser not in the model is drawn as broken (hidden).
  const hawserObjects = COUPLINGS.filter((c) => c.kind === 'hawser').map(() => {
    const h = new HawserObject();
    viewer.sync.addHawser(h);
    return h;
  });
  const anchorMarkers: MarkerObject[] = [];

  const hud = createHud({
    title: 'Side-by-side offloading (Sect. 5.8)',
    description:
      `Polyester spread mooring in ${WATER_DEPTH} m (our choice; the BEM data is for infinite depth, valid here: k·h > 4.4 up to 30 s). ` +
      'Suezmax 4 m alongside on 4 hawsers and 4 fenders. Each toggle re-solves Eq. 5.',
    time: () => clock.time,
    paused: () => clock.paused,
    setPaused: (p) => controls.set({ paused: p }),
    reset: () => {
      scenario?.reset();
      changedAt = 0;
    },
  });
  const setModelText = hud.addStatus('');
  const setMooringText = hud.addStatus('');
  const setError = hud.addStatus('');
  const fpsoPlot = new LivePlot({
    title: 'FPSO motions',
    series: [motionSeries('FPSO', 'heave', 0), motionSeries('FPSO', 'roll', 1), motionSeries('FPSO', 'pitch', 2)],
    windowSeconds: 60,
    height: 105,
  });
  const suezPlot = new LivePlot({
    title: 'Suezmax motions',
    series: [motionSeries('Suezmax', 'heave', 0), motionSeries('Suezmax', 'roll', 1), motionSeries('Suezmax', 'pitch', 2)],
    windowSeconds: 60,
    height: 105,
  });
  suezPlot.element.dataset.testid = 'plot-suezmax';
  let tensionPlot: LivePlot | null = null;
  const tensionSlot = document.createElement('div');
  const upload = createMultiUpload({
    label: 'Upload WAMIT files or an RAO table',
    onFiles: async (files) => {
      const template = cases.sideBySide;
      const result = await readUpload(files, { fallbackMass: { mass: params.suezmaxPresent ? template.mass : cases.fpso.mass, caseName: params.suezmaxPresent ? 'side-by-side.json' : 'fpso.json' } });
      const name = result.report.files[0]!.replace(/\.[^.]+$/, '');
      if (result.db && result.mass) {
        // Coefficients: they replace the BEM case of their body count; the toggles keep choosing Cᴱ.
        const twoBodies = result.db.dofCount === 12;
        if (result.db.dofCount !== 6 && !twoBodies) throw new VesselHydroError('upload.dof-count', `${name}: ${result.db.dofCount} DOFs; this page takes one body (the FPSO) or two (FPSO, Suezmax).`, { fileName: result.report.files[0]! });
        const next = caseFromUpload(name, result.db, result.mass, result.bodies, twoBodies ? cases.sideBySide : cases.fpso);
        if (twoBodies) cases.sideBySide = next;
        else cases.fpso = next;
        uploaded = null;
        rebuild(true);
        return `${result.report.summary}. Used as the ${twoBodies ? 'side-by-side' : 'FPSO-alone'} case; the toggles still choose Cᴱ.`;
      }
      if (result.table.dofCount !== 6 && result.table.dofCount !== 12) throw new VesselHydroError('upload.dof-count', `${name}: ${result.table.dofCount} DOFs; this page takes one body or two.`, { fileName: result.report.files[0]! });
      uploaded = { table: result.table, label: result.report.files.join(', ') };
      rebuild(true);
      return `${result.report.summary}. Animated as uploaded (the toggles do not change uploaded RAOs; "Use library model" returns to them).`;
    },
  });
  const back = document.createElement('button');
  back.type = 'button';
  back.textContent = 'Use library model';
  back.dataset.testid = 'use-library-model';
  back.addEventListener('click', () => {
    uploaded = null;
    rebuild(true);
    upload.showMessage('Back to the library model of the toggles.');
  });
  upload.element.appendChild(back);

  // Left: the case and the live plots beside the scene; right, under the GUI: the upload.
  layout.column.append(hud.element);
  addSpacer(layout.column);
  layout.column.append(fpsoPlot.element, suezPlot.element, tensionSlot);
  const right = document.createElement('div');
  right.className = 'bem-right bem-bottom';
  right.append(upload.element);
  document.body.appendChild(right);
  for (const folder of controls.gui.folders) if (folder._title !== 'Case') folder.close();

  function motionSeries(body: string, dof: 'heave' | 'roll' | 'pitch', i: number): PlotSeries {
    return { channel: `${body}.${dof}`, label: dof, unit: dof === 'heave' ? 'm' : 'deg', scale: dof === 'heave' ? 1 : DEG, color: MOTION_COLORS[i]! };
  }

  /** Rebuilds model, scenario, lines and plots for the current params (`structure`: toggles or mooring changed). */
  function rebuild(structure: boolean): void {
    if (structure) {
      try {
        mooring = buildSpreadMooring(params);
        setError('');
      } catch (e) {
        // Impossible mooring: keep the previous lines and say why.
        setError(e instanceof Error ? e.message : String(e));
      }
      hydro = chooseOffloadingModel(cases, params, mooring, params.rollDampingPercent);
      table = uploaded?.table ?? solveModel(hydro);
    }
    motion = motionModel();
    const wave = regularWaveFromParams(params);
    ocean.elevation = (x, y, t) => wave.elevation(x, y, t);
    const bodies = bodyList();
    if (structure || !scenario) {
      const moored = !uploaded && params.fpsoMoored;
      const coupled = !uploaded && params.suezmaxPresent && params.hawsers;
      state = new OffloadingState(moored ? mooring.lines : [], coupled ? COUPLINGS.filter((c) => c.kind === 'hawser') : [], [[0, 0, 0], [0, -56, 0]]);
      const extra: ProcessChannel[] = [];
      const tensionSeries: PlotSeries[] = [];
      if (moored) {
        CLUSTERS.forEach((name, i) => {
          extra.push({ name: `line ${name}`, unit: 'kN' });
          tensionSeries.push({ channel: `line ${name}`, label: `line ${name}`, unit: 'kN', color: TENSION_COLORS[i]! });
        });
      }
      if (coupled) {
        COUPLINGS.filter((c) => c.kind === 'hawser').forEach((c, i) => {
          extra.push({ name: `hawser ${c.name}`, unit: 'kN' });
          tensionSeries.push({ channel: `hawser ${c.name}`, label: `hawser ${c.name}`, unit: 'kN', color: TENSION_COLORS[4 + i]! });
        });
      }
      const perCluster = moored ? mooring.lines.length / 4 : 0;
      const pretension = params.pretensionKN * 1e3;
      scenario = new Scenario({
        bodies: bodies.map((b) => ({ name: b.name })),
        model: motion,
        clock,
        record: {
          interval: 1 / 10,
          capacity: 1200,
          ...(extra.length > 0
            ? {
                extraChannels: extra,
                sample: (sc: Scenario, out: Float64Array) => {
                  state.update(sc.poses, 0, sc.bodyCount > 1 ? 1 : -1);
                  let k = 0;
                  for (let c = 0; c < 4 && perCluster > 0; c++) {
                    let most = 0;
                    for (let j = 0; j < perCluster; j++) most = Math.max(most, state.lineTensions[c * perCluster + j]!);
                    // Plotted as the change from the pretension, so the wave-frequency part is visible.
                    out[k++] = (most - pretension) / 1e3;
                  }
                  for (let h = 0; h < state.springForces.length; h++) out[k++] = (state.springForces[h]! - state.springs[h]!.preload) / 1e3;
                },
              }
            : {}),
        },
      });
      changedAt = clock.time;
      // Scene objects for this configuration.
      for (const old of viewer.sync.clearBodies()) old.dispose();
      bodies.forEach((b, i) => {
        const object = new BoxObject({ length: b.length, breadth: b.beam, height: b.depth, draft: b.draft, upperColor: i === 0 ? '#c9c9c9' : '#d8c49a' });
        if (i === 0 && coupled) {
          for (const f of COUPLINGS.filter((c) => c.kind === 'fender')) object.add(new MarkerObject([f.pointFpso[0], f.pointFpso[1] - 2, 0], 2.2, '#222222'));
        }
        viewer.sync.addBody(object);
      });
      for (const line of viewer.sync.clearLines()) line.dispose();
      for (const m of anchorMarkers.splice(0)) {
        m.removeFromParent();
        m.dispose();
      }
      for (const spec of state.lines) {
        const object = new CatenaryLineObject(LINE_POINTS);
        viewer.sync.addLine(object);
        const marker = new MarkerObject(spec.anchor, 12, '#ffcc00');
        anchorMarkers.push(marker);
        viewer.sync.addStatic(marker);
      }
      fpsoPlot.attach(scenario.process);
      suezPlot.element.classList.toggle('bem-hidden', bodies.length < 2);
      if (bodies.length > 1) suezPlot.attach(scenario.process);
      tensionSlot.replaceChildren();
      tensionPlot = null;
      if (tensionSeries.length > 0) {
        tensionPlot = new LivePlot({ title: 'ΔT from pretension: lines (most loaded per cluster), hawsers', series: tensionSeries, windowSeconds: 60, height: 110 });
        tensionPlot.attach(scenario.process);
        tensionSlot.appendChild(tensionPlot.element);
      }
    } else {
      scenario.setModel(motion);
      changedAt = clock.time;
    }
    const source = uploaded ? `uploaded RAOs (${uploaded.label})` : `${hydro.description} — solved from ${hydro.bemCase.name}.1/.3/.hst`;
    setModelText(`Model: ${source}.`);
    const ref = mooring.reference;
    setMooringText(
      !uploaded && params.fpsoMoored
        ? `Mooring: ${mooring.lines.length} lines × ${params.lineLength} m, anchors ${mooring.horizontalSpan.toFixed(0)} m out, pretension ${params.pretensionKN} kN (H ${(ref.fairleadHorizontal / 1e3).toFixed(0)} kN, V ${(ref.fairleadVertical / 1e3).toFixed(0)} kN).`
        : 'Mooring: none.',
    );
  }

  function bodyList(): { name: string; origin: [number, number, number]; length: number; beam: number; depth: number; draft: number }[] {
    const count = (uploaded?.table ?? table).dofCount / 6;
    const out = [{ name: 'FPSO', origin: [0, 0, 0] as [number, number, number], ...FPSO_HULL }];
    if (count > 1) out.push({ name: 'Suezmax', origin: [0, -56, 0], ...SUEZMAX_HULL });
    return out;
  }

  function apply(changed: readonly string[]): void {
    if (changed.includes('timeScale')) clock.setTimeScale(params.timeScale);
    if (changed.includes('paused')) clock.setPaused(params.paused);
    if (changed.includes('view')) viewer.setView(VIEWS[params.view]!.position, VIEWS[params.view]!.target);
    const structural = ['suezmaxPresent', 'fpsoMoored', 'hawsers', 'pretensionKN', 'lineLength', 'lineCount', 'rollDampingPercent'];
    if (changed.some((k) => structural.includes(k))) rebuild(true);
    else if (changed.some((k) => k === 'waveAmplitude' || k === 'wavePeriod' || k === 'waveHeadingDeg')) rebuild(false);
  }

  rebuild(true);
  if (params.view !== 'ships') viewer.setView(VIEWS[params.view]!.position, VIEWS[params.view]!.target);

  let sinceTable = Infinity;
  viewer.onFrame((dt) => {
    const sc = scenario!;
    sc.update(dt);
    state.update(sc.poses, 0, sc.bodyCount > 1 ? 1 : -1);
    const hawsers = hawserStates();
    viewer.sync.update({ time: sc.time, poses: sc.poses, lines: state.lineStates, hawsers });
    fpsoPlot.tick(dt);
    if (sc.bodyCount > 1) suezPlot.tick(dt);
    tensionPlot?.tick(dt);
    hud.update();
    sinceTable += dt;
    if (sinceTable > 0.5) {
      sinceTable = 0;
      if (state.lastError) setError(state.lastError);
    }
  });
  const hidden: SpringDrawState = { a: new Float64Array(3), b: new Float64Array(3), tensionRatio: 0, broken: true };
  const hawserSlots: SpringDrawState[] = COUPLINGS.filter((c) => c.kind === 'hawser').map(() => hidden);
  function hawserStates(): SpringDrawState[] {
    for (let i = 0; i < hawserSlots.length; i++) hawserSlots[i] = state.springStates[i] ?? hidden;
    return hawserSlots;
  }
  viewer.start();

  const hook = installHook({
    params,
    setParams: (partial) => controls.set(partial),
    time: () => clock.time,
    bodies: () => scenario!.bodies(),
    series: () => {
      // Plot legends are short (heave, roll …); the hook names each curve with its vessel.
      const parts: [string, { time: number[]; values: Record<string, number[]> }][] = [['FPSO ', fpsoPlot.data()]];
      if (scenario!.bodyCount > 1) parts.push(['Suezmax ', suezPlot.data()]);
      if (tensionPlot) parts.push(['', tensionPlot.data()]);
      const values: Record<string, number[]> = {};
      for (const [prefix, p] of parts) for (const [label, v] of Object.entries(p.values)) values[prefix + label] = v;
      return { time: parts[0]![1].time, values };
    },
    csv: () => scenario!.toCSV(),
    ready: false,
  });
  Object.assign(hook, {
    /** The hydrodynamic model in use: description, DOF count, whether Cᴱ holds mooring / hawsers. */
    model: () => ({ description: uploaded ? `uploaded: ${uploaded.label}` : hydro.description, dofCount: table.dofCount, moored: !uploaded && hydro.mooring !== null, hawsers: !uploaded && hydro.hawsers }),
    /** FPSO verification rows (RAO, RAO × A, plotted amplitude). */
    amplitudes: () => amplitudeRows(motion, scenario!.process, 'FPSO', 0, changedAt),
    /** Objects in the scene: bodies, mooring lines, visible hawsers. */
    sceneCounts: () => ({ bodies: viewer.sync.bodyCount, lines: state.lines.length, hawsers: state.springStates.length }),
    /** Drawn mooring-line objects: visibility, vertex count, first and last vertex (physics frame) [m]. */
    drawnLines: () => {
      const out: { visible: boolean; count: number; first: number[]; last: number[] }[] = [];
      viewer.sync.root.traverse((o) => {
        if (o.name !== 'mooringLine') return;
        const line = o as unknown as { visible: boolean; geometry: { drawRange: { count: number }; getAttribute(n: string): { array: ArrayLike<number> } } };
        const a = line.geometry.getAttribute('position').array;
        const n = line.geometry.drawRange.count;
        out.push({ visible: line.visible, count: n, first: [a[0]!, a[1]!, a[2]!], last: [a[3 * n - 3]!, a[3 * n - 2]!, a[3 * n - 1]!] });
      });
      return out;
    },
    /** Fairlead positions [m] and tensions [kN] of the mooring lines, hawser ends and forces, as drawn now. */
    lines: () => ({
      error: state.lastError,
      mooring: state.lineStates.map((l, i) => ({ fairlead: Array.from(l.fairlead), tensionKN: state.lineTensions[i]! / 1e3, profileEnd: { ...l.profile[l.profile.length - 1]! } })),
      hawsers: state.springStates.map((h, i) => ({ a: Array.from(h.a), b: Array.from(h.b), forceKN: state.springForces[i]! / 1e3 })),
    }),
  });
  hook.ready = true;
}

void main();
