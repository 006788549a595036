/**
 * Seed paper Sect. 5.8 in the time domain — side-by-side offloading as a marine operation: the FPSO on its spread
 * mooring and the Suezmax alongside on four nonlinear polyester hawsers and four pneumatic fenders, in an
 * irregular sea, simulated live with the library's `CumminsModel` (by default the coupled 12-DOF model of the gap-lid
 * database, ε = 0.05, its radiation memory fitted as one passive 12×12 system; the couplings evaluated at the
 * current poses). Plots of motions, hawser and fender loads and the gap; a running
 * statistics table next to the linear frequency-domain prediction of the same quantities; an operability study
 * on time-domain statistics in Web Workers. The physics time per frame is measured and shown.
 */
import { mostProbableMaximum, StreamingStatistics, type ChannelSummary, type Scenario } from 'vessel-hydro';
import { createCasePage, commonParams, type CasePageContext } from './shared/casePage.js';
import { everySeconds } from './imported/bemCasePage.js';
import { WATER_DEPTH } from './imported/design.js';
import { BODY_NAMES, buildOperation, coupledRadiation, HYDRO_MODELS, shipsRadiation, TRANSIENT, type Operation, type OperationCase, type OperationSettings } from './operations/case.js';
import { hydroOfChoice } from './operations/settings.js';
import { loadOperationCase } from './operations/caseData.js';
import { linearPrediction, linearRaos, meanOffset, type LinearPrediction } from './operations/linear.js';
import { describePhysicsTiming, PhysicsTimer } from './operations/physicsTiming.js';
import { operationScenario } from './operations/scenario.js';
import { OperabilityPanel } from './operations/operabilityPanel.js';
import { StudyFilePanel } from './operations/studyFilePanel.js';
import { OperationsScene } from './operations/scene.js';
import { StatisticsPanel } from './operations/statisticsPanel.js';
import './operations/operations.css';

const params = {
  hs: { value: 2, min: 0.5, max: 5, step: 0.25, label: 'Hs [m]', folder: 'Sea' },
  tp: { value: 10, min: 5, max: 16, step: 0.5, label: 'Tp [s]', folder: 'Sea' },
  waveHeadingDeg: { value: 180, min: 150, max: 210, step: 5, label: 'Wave heading [deg]', folder: 'Sea' },
  spreadingS: { value: 0, min: 0, max: 20, step: 1, label: 'Spreading s, cos²ˢ (0 = long-crested) [-]', folder: 'Sea' },
  seed: { value: 1, min: 1, max: 999, step: 1, label: 'Seed [-]', folder: 'Sea' },
  hydro: { value: HYDRO_MODELS['coupled-lid'].choice, options: [HYDRO_MODELS['coupled-lid'].choice, HYDRO_MODELS['per-ship'].choice], label: 'Hydrodynamic model', folder: 'Physics' },
  memory: { value: 'state-space', options: ['state-space', 'convolution'], label: 'Radiation memory', folder: 'Physics' },
  drift: { value: true as boolean, label: 'Wave drift', folder: 'Physics' },
  rollDampingPercent: { value: 5, min: 0, max: 20, step: 0.5, label: 'Viscous roll damping [% crit.]', folder: 'Physics' },
  mooring: { value: true as boolean, label: 'Spread mooring (16 lines)', folder: 'Couplings' },
  hawsers: { value: true as boolean, label: 'Hawsers (4)', folder: 'Couplings' },
  fenders: { value: true as boolean, label: 'Fenders (4)', folder: 'Couplings' },
  suezmaxOffset: { value: 0, min: -6, max: 6, step: 0.5, label: 'Suezmax start offset to port [m]', folder: 'Couplings' },
  timeStep: { value: '0.05', options: ['0.025', '0.05', '0.1', '0.2', '0.5', '1'], label: 'Time step Δt [s]', folder: 'Physics' },
  view: { value: 'ships', options: ['ships', 'mooring spread'], label: 'Camera' },
  ...commonParams(1),
};
type Params = typeof params;
type Ctx = CasePageContext<Params>;
type Values = Ctx['controls']['params'];

const VIEWS: Record<string, { position: [number, number, number]; target: [number, number, number] }> = {
  ships: { position: [420, -420, 150], target: [-10, -28, -90] },
  'mooring spread': { position: [-2300, -3300, 1500], target: [0, 0, -500] },
};
const COLORS = ['#1f5fbf', '#c62828', '#2e7d32', '#8e24aa'];
const HAWSER_NAMES = ['fwd breast', 'fwd spring', 'aft spring', 'aft breast'];
const FENDER_NAMES = ['1', '2', '3', '4'];
/** Physics budget per frame [ms]. */
const BUDGET_MS = 4;

let opCase: OperationCase | undefined;
/** Wall time of each radiation fit made in this page [s]. */
const fitSeconds: Partial<Record<OperationSettings['hydro'], number>> = {};
let scene: OperationsScene | undefined;
let operation: Operation | undefined;
let statistics: StreamingStatistics | undefined;
const timer = new PhysicsTimer();
let stepsShown = 0;
let prediction: LinearPrediction | undefined;
let settings: OperationSettings | undefined;
const table = new StatisticsPanel();
let operability: OperabilityPanel | undefined;
let studyFile: StudyFilePanel | undefined;
let status: { case: (t: string) => void; physics: (t: string) => void; run: (t: string) => void } | undefined;
const tableDue = everySeconds(0.5);
const statusDue = everySeconds(0.5);
const hawserDraw = HAWSER_NAMES.map(() => ({ positionA: new Float64Array(3), positionB: new Float64Array(3), ratio: 0 }));

function settingsOf(p: Values): OperationSettings {
  return {
    hs: p.hs,
    tp: p.tp,
    headingDeg: p.waveHeadingDeg,
    spreadingS: p.spreadingS,
    seed: p.seed,
    hydro: hydroOfChoice(p.hydro),
    memory: p.memory as OperationSettings['memory'],
    drift: p.drift,
    mooring: p.mooring,
    hawsers: p.hawsers,
    fenders: p.fenders,
    rollDampingPercent: p.rollDampingPercent,
    suezmaxOffset: p.suezmaxOffset,
    timeStep: Number(p.timeStep),
  };
}

/** Time-domain statistics of the live run, by channel. */
function timeDomainStatistics(): (ChannelSummary | undefined)[] {
  const s = statistics;
  if (!s || !operation) return [];
  return operation.channels.info.map((_, i) => s.channel(i) ?? undefined);
}

/** Simulated time in the statistics [s]: one step per sample. */
function recordedTime(): number {
  return statistics && settings ? statistics.count * settings.timeStep : 0;
}

/** The prediction for the recorded duration: mean, std and mean ∓ most probable largest amplitude in that time. */
function predictionNow(): Map<string, ChannelSummary> {
  const out = new Map<string, ChannelSummary>();
  if (!prediction) return out;
  const recorded = recordedTime();
  const seconds = Math.max(recorded, 1);
  // No record yet: no largest value to predict.
  for (const [name, p] of prediction) {
    const amplitude = recorded > 0 ? mostProbableMaximum(p.statistics.m0, p.statistics.m2, seconds) : NaN;
    out.set(name, { mean: p.mean, std: p.statistics.rms, min: p.mean - amplitude, max: p.mean + amplitude });
  }
  return out;
}

/** What the FD mean column holds for this run. */
function meanNote(drift: boolean, offset: Float64Array | null): string {
  if (!drift) return 'FD mean = the rest value: first-order waves have no mean (the drift is off).';
  if (!offset) return 'FD mean = the rest value: without the mooring nothing holds the ships against the mean drift, so the linear prediction has no static offset (the time domain drifts away).';
  return `FD mean = the rest value plus the static offset under the mean drift load, x̄ = (C + Cᴱ)⁻¹ F̄ with the couplings' stiffness at rest (FPSO surge ${offset[0]!.toFixed(2)} m, Suezmax surge ${offset[6]!.toFixed(2)} m); the time domain has the same mean drift plus its slow part (Newman), so its mean converges slowly (slow-drift periods of minutes), and differs where hawsers or fenders are far from linear.`;
}

/** The radiation memory of the run, with the coupled fit's size and errors. */
function memoryNote(c: OperationCase, s: OperationSettings): string {
  const fit = s.hydro === 'coupled-lid' ? c.coupledRadiation : c.radiation;
  if (s.memory !== 'state-space' || !fit) return `${s.memory} memory`;
  const d = fit.diagnostics;
  const took = fitSeconds[s.hydro];
  return `state-space memory, ${fit.stateCount} states (${d.form} fit, B within ${(100 * d.diagonalDampingError).toFixed(1)} %, A within ${(100 * d.diagonalAddedMassError).toFixed(1)} % RMS of the table${took === undefined ? '' : `, fitted in ${took.toFixed(1)} s`})`;
}

function refreshTable(sc: Scenario | undefined): void {
  if (!sc) return;
  const seconds = recordedTime();
  const text = sc.time < TRANSIENT ? `Ramp-up and start transient: statistics start at t = ${TRANSIENT} s.` : '';
  table.show(timeDomainStatistics(), predictionNow(), seconds, text);
}

async function build(changed: readonly (keyof Params)[], p: Values, ctx: Ctx): Promise<Scenario> {
  if (!opCase) {
    opCase = await loadOperationCase();
    scene = new OperationsScene(ctx.viewer, HAWSER_NAMES.length);
    status = { case: ctx.hud.addStatus(''), physics: ctx.hud.addStatus(''), run: ctx.hud.addStatus('') };
  }
  if (changed.includes('view')) ctx.viewer.setView(VIEWS[p.view]!.position, VIEWS[p.view]!.target);
  const next = settingsOf(p);
  if (ctx.scenario && settings && JSON.stringify(next) === JSON.stringify(settings)) return ctx.scenario;
  if (next.memory === 'state-space' && !(next.hydro === 'coupled-lid' ? opCase.coupledRadiation : opCase.radiation)) {
    // A fit takes seconds on the main thread (the coupled one about 5 s): say so and let the browser paint it first.
    status!.case(next.hydro === 'coupled-lid' ? 'Fitting the coupled radiation memory … (the 12×12 memory of both hulls on the gap-lid database as one passive system; a few seconds)' : 'Fitting each ship’s radiation memory …');
    await new Promise<void>((resolve) => requestAnimationFrame(() => setTimeout(resolve, 0)));
    const start = performance.now();
    if (next.hydro === 'coupled-lid') coupledRadiation(opCase);
    else opCase.radiation = shipsRadiation(opCase);
    fitSeconds[next.hydro] = (performance.now() - start) / 1000;
  }
  // Build everything first: an error keeps the previous run and scene.
  const op = buildOperation(opCase, next);
  const raos = linearRaos(op.bemCase, op.links, op.externalDamping);
  const offset = op.meanDriftLoad ? meanOffset(op.bemCase, op.links, op.meanDriftLoad) : null;
  const predicted = linearPrediction(raos, op.links, BODY_NAMES, op.sea, offset);
  const stats = new StreamingStatistics({ channelCount: op.channels.info.length, from: TRANSIENT });
  const clock = { maxSubSteps: Math.ceil(2 / next.timeStep), timeScale: p.timeScale, paused: p.paused };
  const scenario = operationScenario(op, { step: next.timeStep, clock, sinks: [stats], stopOnError: true });
  operation = op;
  settings = next;
  prediction = predicted;
  statistics = stats;
  timer.clear();
  stepsShown = 0;
  scene!.setSea(op.sea);
  scene!.setLayout(op.links.lines, op.links.fenderLayouts.map((f) => f.pointA));
  table.setChannels(op.channels.info);
  table.setMeanNote(meanNote(op.meanDriftLoad !== null, offset));
  operability?.setSettings(next);
  const parts = [p.mooring ? '16 mooring lines' : 'no mooring', p.hawsers ? '4 hawsers' : 'no hawsers', p.fenders ? '4 fenders' : 'no fenders'];
  status!.case(`Hydrodynamics: ${HYDRO_MODELS[next.hydro].description}; ${memoryNote(opCase, next)}. ${parts.join(', ')}, drift ${p.drift && opCase.ships ? 'on' : 'off'}; Δt = ${next.timeStep} s.`);
  status!.run('');
  return scenario;
}

function frame(sc: Scenario, dt: number): void {
  if (!operation || !scene || !settings) return;
  if (sc.steps < stepsShown) stepsShown = 0; // reset
  const timing = timer.frame(sc.physicsMs, (sc.steps - stepsShown) * settings.timeStep);
  stepsShown = sc.steps;
  const c = operation.links.coupling;
  c.update(sc.poses);
  for (let i = 0; i < hawserDraw.length; i++) {
    const h = c.hawsers[i];
    if (!h) continue;
    hawserDraw[i]!.positionA.set(h.positionA);
    hawserDraw[i]!.positionB.set(h.positionB);
    hawserDraw[i]!.ratio = h.tension / operation.links.hawserLayouts[i]!.breakingLoad;
  }
  scene.update(sc.time, sc.poses, c.hawsers.length > 0 ? hawserDraw : []);
  if (statusDue(dt)) {
    status!.physics(describePhysicsTiming(timing, BUDGET_MS));
    status!.run(sc.failure ? `Stopped: ${sc.failure} Showing the last good state (t = ${sc.time.toFixed(2)} s); change a setting or reset to run again.` : scene.lineError);
  }
  if (tableDue(dt)) refreshTable(sc);
}

void createCasePage<Params>({
  title: 'Side-by-side offloading in the time domain (Sect. 5.8)',
  guiTitle: 'Offloading operation',
  description: `FPSO on 16 polyester lines in ${WATER_DEPTH} m, Suezmax alongside on 4 nonlinear hawsers and 4 fenders; Cummins equation with radiation memory, by default coupled 12-DOF, gap lid ε = 0.05 (both hulls' radiation memory as one passive system on the gap-lid database; the choice under Physics).`,
  params,
  camera: { cameraPosition: VIEWS.ships!.position, target: VIEWS.ships!.target, far: 20000 },
  closedFolders: ['Physics', 'Couplings'],
  bodyClass: 'ops-page',
  plot: [
    {
      title: 'Motions',
      series: [
        { channel: 'FPSO.surge', label: 'surge', unit: 'm', color: COLORS[0]! },
        { channel: 'FPSO.heave', label: 'heave', unit: 'm', color: COLORS[1]! },
        { channel: 'Suezmax.heave', label: 'Suezmax heave', unit: 'm', color: COLORS[2]! },
        { channel: 'FPSO.roll', label: 'roll', unit: 'deg', scale: 180 / Math.PI, color: COLORS[3]! },
      ],
      windowSeconds: 120,
      height: 140,
    },
    { title: 'Hawser tensions', series: HAWSER_NAMES.map((n, i) => ({ channel: `hawser ${n} tension`, label: n, unit: 'kN', scale: 1e-3, color: COLORS[i]! })), windowSeconds: 120, height: 140, range: 'positive', testId: 'plot-hawsers', shown: () => (operation?.links.hawsers.length ?? 0) > 0 },
    {
      title: 'Fender compression (minus the load) and the hulls’ gap',
      series: [...FENDER_NAMES.map((n, i) => ({ channel: `fender ${n} load`, label: `fender ${n}`, unit: 'kN', scale: -1e-3, color: COLORS[i]! })), { channel: 'hull gap', label: 'gap', unit: 'm', color: '#555555' }],
      windowSeconds: 120,
      height: 140,
      range: 'positive',
      testId: 'plot-fenders',
      shown: () => (operation?.links.fenders.length ?? 0) > 0,
    },
  ],
  panels: () => {
    operability = new OperabilityPanel(() => settings);
    studyFile = new StudyFilePanel();
    return { right: [table.panel.root, operability.element, studyFile.element], rightClass: 'ops-right' };
  },
  build,
  frame,
  onReset: (sc) => {
    timer.clear();
    stepsShown = 0;
    refreshTable(sc);
  },
  hook: (ctx) => ({
    /** The live run: time, steps, statistics (SI, by channel), the prediction, the physics timing and the failure. */
    operation: () => {
      const stats = timeDomainStatistics();
      const fd = predictionNow();
      return {
        time: ctx.scenario?.time ?? 0,
        steps: ctx.scenario?.steps ?? 0,
        recordedTime: recordedTime(),
        settings,
        channels: operation?.channels.info.map((c, i) => ({ name: c.name, unit: c.unit, timeDomain: stats[i] ?? null, prediction: fd.get(c.name) ?? null })) ?? [],
        physics: ctx.scenario ? timer.physics : null,
        failure: ctx.scenario?.failure ?? '',
        /** Wall time of the radiation fits made in this page, by model [s]. */
        fitSeconds: { ...fitSeconds },
      };
    },
    /** The statistics table as shown (header and cell texts). */
    statisticsTable: () => Array.from(document.querySelectorAll('[data-testid="operations-statistics"] tr'), (tr) => Array.from(tr.children, (c) => c.textContent ?? '')),
    /** The operability study: state and last result. */
    operability: () => operability?.state() ?? null,
    /** Runs the study for `duration` s per cell (optionally on a smaller grid); resolves when it is done. */
    runOperability: (duration: number, grid?: { hs?: number[]; tp?: number[]; headingsDeg?: number[] }) => operability!.run(duration, grid),
    /** Cancels a running study. */
    cancelOperability: () => operability?.cancel(),
    /** The study results file opened in the page ("Open study results…") and its go / no-go table as drawn. */
    studyFile: () => studyFile?.state() ?? null,
  }),
});
