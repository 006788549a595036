/**
 * Seed paper Sect. 5.6 — RAO explorer: heave, roll and pitch RAOs (amplitude and phase against period) of the
 * FPSO or the Suezmax, isolated and side by side, for waves from 150° and 210° (the paper's Figs. 11 and 12),
 * solved live by the library's coupled solver (Eq. 5) from the Capytaine `.1`/`.3`/`.hst` files, with the
 * external stiffness Cᴱ of the library's own mooring lines and hawsers. Every slider re-solves the curves.
 */
import { type RaoTable, RegularWaveResponse, Scenario, SimulationClock } from 'vessel-hydro';
import { BoxObject, OceanSurface } from 'vessel-hydro/three';
import { createLayout, addSpacer } from './shared/page.js';
import { createViewer } from './shared/viewer.js';
import { LivePlot } from './shared/plot.js';
import { createControls, type ParamSpec } from './shared/params.js';
import { installHook } from './shared/hook.js';
import './bem/bem.css';
import { amplitudeUnit, DOF_NAMES } from './bem/curves.js';
import { loadCaseTexts } from './bem/data.js';
import { DEFAULT_MOORING, FPSO_HULL, POLYESTER_DIAMETER, POLYESTER_EA, SUEZMAX_HULL, WATER_DEPTH, polyesterWeightInWater } from './bem/design.js';
import { raoWave, regularWaveFromParams } from './bem/motion.js';
import { DEFAULT_EXPLORER, EXPLORER_DOFS, explorerSeries, type ExplorerParams, type ExplorerResult } from './bem/explorer.js';
import { loadBemCase, type OffloadingCases } from './bem/models.js';
import { RaoChart, type ChartCurve } from './bem/raoChart.js';
import { spreadMooringStiffness } from './bem/spreadMooring.js';

const spec = {
  vessel: { value: DEFAULT_EXPLORER.vessel, options: ['FPSO', 'Suezmax'], label: 'Vessel shown' },
  mooring: { value: DEFAULT_EXPLORER.mooring, label: 'Mooring + hawsers (Cᴱ)' },
  pretensionKN: { value: DEFAULT_MOORING.pretensionKN, min: 300, max: 4000, step: 50, label: 'Pretension [kN]', folder: 'FPSO spread mooring' },
  lineLength: { value: DEFAULT_MOORING.lineLength, min: 1100, max: 4000, step: 50, label: 'Line length [m]', folder: 'FPSO spread mooring' },
  lineCount: { value: DEFAULT_MOORING.lineCount, min: 4, max: 32, step: 4, label: 'Number of lines', folder: 'FPSO spread mooring' },
  rollDampingPercent: { value: DEFAULT_EXPLORER.rollDampingPercent, min: 0, max: 20, step: 0.5, label: 'Viscous roll damping [% crit.]' },
  preview: { value: 'side by side', options: ['isolated', 'side by side'], label: 'Preview configuration', folder: 'Preview in a regular wave' },
  waveAmplitude: { value: 1, min: 1, max: 5, step: 1, label: 'Wave amplitude [m]', folder: 'Preview in a regular wave' },
  wavePeriod: { value: 10, min: 4, max: 30, step: 1, label: 'Wave period [s]', folder: 'Preview in a regular wave' },
  waveHeadingDeg: { value: 150, min: 150, max: 210, step: 60, label: 'Wave heading [deg]', folder: 'Preview in a regular wave' },
  timeScale: { value: 1, min: 0.25, max: 8, step: 0.25, label: 'Time scale [-]', folder: 'Preview in a regular wave' },
  paused: { value: false as boolean, label: 'Paused', folder: 'Preview in a regular wave' },
} satisfies ParamSpec;

const COLORS = { isolated: '#111111', 150: '#1f5fbf', 210: '#c62828' } as const;

async function main(): Promise<void> {
  document.body.classList.add('bem-explorer-page');
  const layout = createLayout();
  const column = layout.column;
  const viewer = createViewer(layout.viewport, { cameraPosition: [-360, -560, 230], target: [0, -30, -10], far: 8000 });
  const header = document.createElement('div');
  header.className = 'vh-panel vh-hud';
  const back = document.createElement('a');
  back.href = './index.html';
  back.className = 'vh-back';
  back.textContent = '← all examples';
  const h1 = document.createElement('h1');
  h1.textContent = 'RAO explorer: FPSO and Suezmax side by side (Sect. 5.6)';
  const about = document.createElement('p');
  about.textContent =
    'RAOs solved in the page from the Capytaine .1/.3/.hst files (infinite depth) with Eq. 5. Black: vessel alone; blue: side by side, waves from 150° (FPSO sheltered); red: 210° (Suezmax sheltered). With Cᴱ on, dashed = side by side without Cᴱ. Phase = lead on the wave crest at the earth origin.';
  const time = document.createElement('div');
  time.className = 'vh-time';
  time.dataset.testid = 'sim-time';
  const status = document.createElement('div');
  status.className = 'vh-status';
  status.dataset.testid = 'explorer-status';
  const error = document.createElement('div');
  error.className = 'vh-message vh-error';
  error.dataset.testid = 'explorer-error';
  header.append(back, h1, about, status, error);
  const mooringPanel = document.createElement('div');
  mooringPanel.className = 'vh-panel';
  const mooringTitle = document.createElement('div');
  mooringTitle.className = 'vh-panel-title';
  mooringTitle.textContent = 'Mooring design (Table 2; our choices)';
  const mooringText = document.createElement('div');
  mooringText.className = 'bem-note';
  mooringText.dataset.testid = 'mooring-summary';
  const designNote = document.createElement('p');
  designNote.className = 'bem-note';
  designNote.textContent =
    `Polyester D = ${POLYESTER_DIAMETER} m: EA = 1.09e9·D² = ${(POLYESTER_EA / 1e6).toFixed(1)} MN, ` +
    `weight in water ${polyesterWeightInWater().toFixed(1)} N/m. Water depth ${WATER_DEPTH} m, our choice (the BEM data is for ` +
    'infinite depth; at 1000 m k·h > 4.4 for every period up to 30 s). Four clusters at ±45° off bow and stern, fairleads on the side ' +
    'shell 2 m above the keel. Side by side, Cᴱ also holds 4 hawsers and 4 fenders.';
  mooringPanel.append(mooringTitle, mooringText, designNote);
  const livePlot = new LivePlot({
    title: 'Preview: motions of the vessel shown',
    series: [
      { channel: 'shown.heave', label: 'heave', unit: 'm', color: '#1f5fbf' },
      { channel: 'shown.roll', label: 'roll', unit: 'deg', scale: 180 / Math.PI, color: '#c62828' },
      { channel: 'shown.pitch', label: 'pitch', unit: 'deg', scale: 180 / Math.PI, color: '#2e7d32' },
    ],
    windowSeconds: 40,
    height: 120,
  });
  column.append(header, mooringPanel);
  addSpacer(column);
  column.append(time, livePlot.element);

  const chartsPanel = document.createElement('div');
  chartsPanel.className = 'bem-charts';
  const grid = document.createElement('div');
  grid.className = 'bem-grid';
  chartsPanel.appendChild(grid);
  document.body.appendChild(chartsPanel);
  const charts = new Map<string, RaoChart>();
  for (const dof of EXPLORER_DOFS) {
    const name = DOF_NAMES[dof]!;
    const amplitude = new RaoChart(`${name} amplitude`, amplitudeUnit(dof), 390, 170);
    const phase = new RaoChart(`${name} phase (lead)`, 'deg', 390, 170);
    amplitude.element.dataset.testid = `chart-${name}-amplitude`;
    phase.element.dataset.testid = `chart-${name}-phase`;
    charts.set(`${name}-amplitude`, amplitude);
    charts.set(`${name}-phase`, phase);
    grid.append(amplitude.element, phase.element);
  }

  status.textContent = 'Loading the BEM files…';
  const [fpso, suezmax, sideBySide] = await Promise.all([loadCaseTexts('fpso'), loadCaseTexts('suezmax'), loadCaseTexts('side-by-side')]);
  const cases: OffloadingCases = {
    fpso: loadBemCase('fpso', fpso),
    suezmax: loadBemCase('suezmax', suezmax),
    sideBySide: loadBemCase('side-by-side', sideBySide),
  };

  // Preview in a regular wave: the configuration shown, moving with the RAOs just solved.
  const clock = new SimulationClock({ timeScale: 1, paused: false, maxSubSteps: 960 });
  const initialWave = regularWaveFromParams({ waveAmplitude: 1, wavePeriod: 10, waveHeadingDeg: 150 });
  const ocean = new OceanSurface((x, y, t) => initialWave.elevation(x, y, t), { size: 1400, segments: 140 });
  viewer.sync.setOcean(ocean);
  let scenario: Scenario | null = null;
  let previewKey = '';

  let result: ExplorerResult | null = null;
  const preview = (params: typeof controls.params): void => {
    if (!result) return;
    const twoBodies = params.preview === 'side by side';
    const table: RaoTable = twoBodies ? result.tables.sideBySide : result.tables.isolated;
    const shownFpso = params.vessel === 'FPSO';
    const names = twoBodies ? (shownFpso ? ['shown', 'other'] : ['other', 'shown']) : ['shown'];
    const model = new RegularWaveResponse(table, raoWave(params), { placements: names.map((_, i) => ({ x: 0, y: twoBodies && i === 1 ? -56 : 0 })) });
    const wave = regularWaveFromParams(params);
    ocean.elevation = (x, y, t) => wave.elevation(x, y, t);
    const key = `${names.join()}|${params.vessel}`;
    if (!scenario || key !== previewKey) {
      previewKey = key;
      scenario = new Scenario({
        bodies: names.map((name) => ({ name })),
        model,
        clock,
        record: { interval: 1 / 20, capacity: 1200 },
      });
      for (const old of viewer.sync.clearBodies()) old.dispose();
      const hulls = twoBodies ? [FPSO_HULL, SUEZMAX_HULL] : [shownFpso ? FPSO_HULL : SUEZMAX_HULL];
      for (const h of hulls) viewer.sync.addBody(new BoxObject({ length: h.length, breadth: h.beam, height: h.depth, draft: h.draft, upperColor: h === FPSO_HULL ? '#c9c9c9' : '#d8c49a' }));
      livePlot.attach(scenario.process);
    } else {
      scenario.setModel(model);
    }
  };

  const draw = (params: typeof controls.params): void => {
    const started = performance.now();
    let next: ExplorerResult;
    try {
      next = explorerSeries(cases, params);
    } catch (e) {
      // An impossible mooring (pretension below the hanging weight …): keep the previous curves.
      error.textContent = e instanceof Error ? e.message : String(e);
      return;
    }
    error.textContent = '';
    result = next;
    for (const dof of EXPLORER_DOFS) {
      const name = DOF_NAMES[dof]!;
      const toCurves = (key: 'amplitude' | 'phaseDeg'): ChartCurve[] =>
        next.series.map((s) => ({
          label: s.label,
          color: s.configuration === 'isolated' ? COLORS.isolated : COLORS[s.headingDeg as 150 | 210],
          dashed: params.mooring && !s.moored,
          x: s.curves[dof]!.periods,
          y: s.curves[dof]![key],
        }));
      charts.get(`${name}-amplitude`)!.setCurves(toCurves('amplitude'));
      charts.get(`${name}-phase`)!.setCurves(toCurves('phaseDeg'));
    }
    const ms = performance.now() - started;
    status.textContent = `${params.vessel}: ${next.models.length} models solved in ${ms.toFixed(0)} ms — ${[...new Set(next.models)].join(' | ')}`;
    if (next.mooring) {
      const k = spreadMooringStiffness(next.mooring);
      const ref = next.mooring.reference;
      mooringText.textContent =
        `${next.mooring.lines.length} lines, anchors ${next.mooring.horizontalSpan.toFixed(0)} m from the fairleads, ${ref.profileType} profile, ` +
        `H = ${(ref.fairleadHorizontal / 1e3).toFixed(0)} kN, V = ${(ref.fairleadVertical / 1e3).toFixed(0)} kN. ` +
        `Cᴱ diagonal: surge ${(k[0]![0]! / 1e3).toFixed(1)} kN/m, sway ${(k[1]![1]! / 1e3).toFixed(1)} kN/m, heave ${(k[2]![2]! / 1e3).toFixed(1)} kN/m, ` +
        `roll ${(k[3]![3]! / 1e6).toFixed(0)} MN·m/rad, pitch ${(k[4]![4]! / 1e6).toFixed(0)} MN·m/rad, yaw ${(k[5]![5]! / 1e6).toFixed(0)} MN·m/rad.`;
    } else {
      mooringText.textContent = 'Cᴱ off: potential flow and hydrostatics only (the BEM .4 case).';
    }
  };

  const controls = createControls(spec, {
    title: 'RAO explorer',
    apply: (changed, params) => {
      if (changed.includes('timeScale')) clock.setTimeScale(params.timeScale);
      if (changed.includes('paused')) clock.setPaused(params.paused);
      const previewOnly = ['preview', 'waveAmplitude', 'wavePeriod', 'waveHeadingDeg', 'timeScale', 'paused'];
      if (changed.some((k) => !previewOnly.includes(k))) draw(params);
      preview(params);
    },
  });
  for (const folder of controls.gui.folders) if (folder._title.startsWith('Preview')) folder.close();
  clock.setTimeScale(controls.params.timeScale);
  clock.setPaused(controls.params.paused);
  draw(controls.params);
  preview(controls.params);

  viewer.onFrame((dt) => {
    if (!scenario) return;
    scenario.update(dt);
    viewer.sync.update({ time: scenario.time, poses: scenario.poses });
    livePlot.tick(dt);
    time.textContent = `t = ${scenario.time.toFixed(1)} s (preview: ${controls.params.preview}, ${controls.params.wavePeriod} s, ${controls.params.waveHeadingDeg}°)`;
  });
  viewer.start();

  const hook = installHook({
    params: controls.params,
    setParams: (partial) => controls.set(partial),
    time: () => clock.time,
    bodies: () => scenario?.bodies() ?? [],
    series: () => livePlot.data(),
    ready: false,
  });
  Object.assign(hook, {
    /** The RAO curves shown: per series label, per DOF, periods [s], amplitude (m/m or deg/m) and phase [deg]. */
    curves: () =>
      (result?.series ?? []).map((s) => ({
        label: s.label,
        configuration: s.configuration,
        headingDeg: s.headingDeg,
        moored: s.moored,
        curves: Object.fromEntries(EXPLORER_DOFS.map((dof) => [DOF_NAMES[dof], s.curves[dof]])),
      })),
  });
  hook.ready = true;
}

void main();
