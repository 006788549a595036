/**
 * The case page of the BEM pages (seed paper Sect. 5.6–5.8): {@link createCasePage} plus what the RAO explorer,
 * the FPSO and the side-by-side page share — one clock, an ocean drawing the regular wave of the GUI, box hulls
 * moved by the library's `RegularWaveResponse` from an RAO table (drawn from their ship specs, `specHulls.ts`), and optional RAO charts, verification table
 * (plotted amplitude vs RAO × A), multi-file upload panel and extra panels. A page's `build` returns the RAO
 * table and the hulls to show ({@link RaoCaseView}); this module turns them into the running scenario.
 */
import { RegularWaveResponse, Scenario, SimulationClock, VesselHydroError, type RaoTable, type ScenarioOptions } from 'vessel-hydro';
import { OceanSurface, type OceanSurfaceOptions, type SceneSync, type ShipObject } from 'vessel-hydro/three';
import { createCasePage, type CasePageContext, type CasePageOptions, type CasePanels, type CommonParams } from '../shared/casePage.js';
import type { NumberParam, ParamValues } from '../shared/params.js';
import './bem.css';
import { AmplitudePanel, amplitudeRows, type AmplitudeRow } from './amplitudeTable.js';
import { DEFAULT_MOORING, FPSO_HULL, SUEZMAX_HULL, type HullDimensions } from './design.js';
import type { MassPropertiesBody } from './massProperties.js';
import { raoWave, regularWaveFromParams, type RegularWaveParams } from './motion.js';
import { RaoChart } from './raoChart.js';
import type { UploadFile } from './upload.js';
import { createMultiUpload, type MultiUpload } from './uploadPanel.js';
import { specShipObject, type HullSpecName } from './specHulls.js';

/** Parameters every BEM page has: the regular wave (GUI units) and the clock. */
export interface BemParams extends CommonParams {
  waveAmplitude: NumberParam;
  wavePeriod: NumberParam;
  waveHeadingDeg: NumberParam;
}

/** Ranges of the wave sliders of a page. */
export interface WaveParamOptions {
  /** Shortest period [s] (the longest is 30 s, the BEM data's). */
  periodMin: number;
  /** Heading slider: min, max, step [deg]. */
  heading: readonly [number, number, number];
  /** GUI folder. */
  folder: string;
}

/** Declarations of `waveAmplitude` (1–5 m), `wavePeriod` (`periodMin`–30 s) and `waveHeadingDeg`, starting at 1 m, 10 s, 150°. */
export function waveParams(o: WaveParamOptions): Pick<BemParams, 'waveAmplitude' | 'wavePeriod' | 'waveHeadingDeg'> {
  const [min, max, step] = o.heading;
  return {
    waveAmplitude: { value: 1, min: 1, max: 5, step: 1, label: 'Wave amplitude [m]', folder: o.folder },
    wavePeriod: { value: 10, min: o.periodMin, max: 30, step: 1, label: 'Wave period [s]', folder: o.folder },
    waveHeadingDeg: { value: 150, min, max, step, label: 'Wave heading [deg]', folder: o.folder },
  };
}

/** Declarations of the FPSO spread mooring sliders (Table 2 design values) and of the viscous roll damping. */
export function mooringParams(): Record<'pretensionKN' | 'lineLength' | 'lineCount' | 'rollDampingPercent', NumberParam> {
  const folder = 'FPSO spread mooring';
  return {
    pretensionKN: { value: DEFAULT_MOORING.pretensionKN, min: 300, max: 4000, step: 50, label: 'Pretension [kN]', folder },
    lineLength: { value: DEFAULT_MOORING.lineLength, min: 1100, max: 4000, step: 50, label: 'Line length [m]', folder },
    lineCount: { value: DEFAULT_MOORING.lineCount, min: 4, max: 32, step: 4, label: 'Number of lines', folder },
    rollDampingPercent: { value: 0, min: 0, max: 20, step: 0.5, label: 'Viscous roll damping [% crit.]' },
  };
}

/** Declarations of `timeScale` (0.25–8) and `paused` of the BEM pages, optionally in a GUI folder. */
export function clockParams(folder?: string): CommonParams {
  const f = folder ? { folder } : {};
  return {
    timeScale: { value: 1, min: 0.25, max: 8, step: 0.25, label: 'Time scale [-]', ...f },
    paused: { value: false, label: 'Paused', ...f },
  };
}

/** A hull drawn from a ship spec (scaled to its dimensions) and moved by one body of the RAO table. */
export interface BemHull extends HullDimensions {
  /** Body name (the recorder's channels are `<name>.heave` …). */
  name: string;
  /** The ship spec of `specs/` it is drawn from. */
  spec: HullSpecName;
  /** Earth-frame rest origin [m] (its x, y are the body's placement). */
  origin: readonly number[];
  /** Colour above the waterline. */
  color: string;
}

/** The FPSO (Table 1) as a hull at `origin`. */
export function fpsoHull(name = 'FPSO', origin: readonly number[] = [0, 0, 0]): BemHull {
  return { name, spec: 'fpso', origin, ...FPSO_HULL, color: '#c9c9c9' };
}

/** The Suezmax (Table 1) as a hull at `origin` (default alongside the FPSO). */
export function suezmaxHull(name = 'Suezmax', origin: readonly number[] = [0, -56, 0]): BemHull {
  return { name, spec: 'suezmax', origin, ...SUEZMAX_HULL, color: '#d8c49a' };
}

/**
 * Hulls of `count` bodies from a mass JSON's bodies (an upload's, when it had one): body 0 is always called FPSO
 * (the plots and the hook read its channels by that name); sizes not on file are Table 1's (FPSO, then Suezmax).
 */
export function hullsOf(bodies: readonly MassPropertiesBody[] | null, count: number): BemHull[] {
  return Array.from({ length: count }, (_, i) => {
    const b = bodies?.[i];
    const hull = i === 0 ? FPSO_HULL : SUEZMAX_HULL;
    const length = Number.isFinite(b?.length) ? b!.length : hull.length;
    const beam = Number.isFinite(b?.beam) ? b!.beam : hull.beam;
    const draft = Number.isFinite(b?.draft) ? b!.draft : hull.draft;
    const name = i === 0 ? 'FPSO' : (b?.name ?? `body ${i + 1}`);
    return { name, spec: i === 0 ? 'fpso' : 'suezmax', origin: b?.origin ?? [0, -60 * i, 0], length, beam, depth: Math.max(draft * 1.4, hull.depth), draft, color: i === 0 ? '#c9c9c9' : '#d9c9a0' };
  });
}

/** What a BEM page shows: an RAO table and the hulls its bodies move. */
export interface RaoCaseView {
  table: RaoTable;
  hulls: readonly BemHull[];
  /** Start a new scenario (new recorder, new hull objects) even when the hulls are the same. */
  restart?: boolean;
  /** Recording of a new scenario; default 20 Hz, 1200 samples. */
  record?: ScenarioOptions['record'];
  /** Adds page objects to a new hull's object (e.g. fender markers). */
  decorate?: (ship: ShipObject, index: number) => void;
}

/**
 * The running case of a BEM page: one clock for every scenario (up to 8 simulated seconds per frame, the RAO
 * model's steps are cheap), the ocean drawing the wave, and the scenario of the table shown.
 */
export class RaoWaveCase {
  /** The page's one clock. */
  readonly clock = new SimulationClock({ timeScale: 1, paused: false, maxSubSteps: 960 });
  /** The scenario shown (undefined before the first {@link show}). */
  scenario: Scenario | undefined;
  /** The motion model running now. */
  motion: RegularWaveResponse | undefined;
  /** Simulation time of the last change of the model [s] (amplitudes are measured after it). */
  changedAt = 0;
  private ocean: OceanSurface | undefined;
  private hullKey = '';

  constructor(private readonly sync: SceneSync, private readonly oceanOptions: OceanSurfaceOptions) {}

  /** Moves `view.hulls` with `view.table` in the wave `wave`: a new scenario when the hulls change or `restart`, else only a new model. */
  show(view: RaoCaseView, wave: RegularWaveParams, restart = false): Scenario {
    const placements = view.hulls.map((h) => ({ x: h.origin[0] ?? 0, y: h.origin[1] ?? 0 }));
    const motion = new RegularWaveResponse(view.table, raoWave(wave), { placements });
    const drawn = regularWaveFromParams(wave);
    if (this.ocean) this.ocean.elevation = (x, y, t) => drawn.elevation(x, y, t);
    else this.sync.setOcean((this.ocean = new OceanSurface((x, y, t) => drawn.elevation(x, y, t), this.oceanOptions)));
    const key = view.hulls.map((h) => `${h.name}:${h.spec}:${h.length}:${h.beam}:${h.depth}:${h.draft}:${h.origin.join()}:${h.color}`).join('|');
    if (!this.scenario || restart || view.restart || key !== this.hullKey) {
      this.scenario = new Scenario({
        bodies: view.hulls.map((h) => ({ name: h.name })),
        model: motion,
        clock: this.clock,
        record: view.record ?? { interval: 1 / 20, capacity: 1200 },
      });
      this.hullKey = key;
      for (const old of this.sync.clearBodies()) old.dispose();
      view.hulls.forEach((h, i) => {
        const ship = specShipObject(h.spec, { length: h.length, beam: h.beam, depth: h.depth, draft: h.draft, color: h.color });
        view.decorate?.(ship, i);
        this.sync.addBody(ship);
      });
    } else {
      this.scenario.setModel(motion);
    }
    this.motion = motion;
    this.changedAt = this.clock.time;
    return this.scenario;
  }

  /** Verification rows of body `name` (RAO, RAO × A, plotted amplitude) in m and deg. */
  amplitudes(name: string): AmplitudeRow[] {
    if (!this.scenario || !this.motion) return [];
    const body = Math.max(0, this.scenario.bodyList.findIndex((b) => b.name === name));
    return amplitudeRows(this.motion, this.scenario.process, name, body, this.changedAt);
  }
}

/** A static RAO chart of the page (amplitude or phase against period). */
export interface RaoChartSpec {
  key: string;
  title: string;
  unit: string;
  testId?: string;
  width?: number;
  height?: number;
}

/** An extra button of the upload panel; its result is shown as the upload message. */
export interface UploadButton<S extends BemParams> {
  label: string;
  testId: string;
  onClick: (ctx: BemCasePageContext<S>) => Promise<string>;
}

/** What a BEM page's callbacks can use, besides the case page's context. */
export interface BemCasePageContext<S extends BemParams> extends CasePageContext<S> {
  /** The running case: clock, scenario, motion model, time of the last change. */
  readonly rao: RaoWaveCase;
  /** The static charts by key. */
  readonly charts: ReadonlyMap<string, RaoChart>;
  /** The upload panel, when the page has one. */
  readonly upload: MultiUpload | undefined;
  /** Runs `build` again for `changed` (default all parameters) and starts a new scenario (after an upload). */
  reload(changed?: readonly (keyof S)[]): Promise<void>;
}

/** Options of {@link createBemCasePage}. */
export interface BemCasePageOptions<S extends BemParams> extends Omit<CasePageOptions<S>, 'build' | 'frame' | 'panels' | 'hook' | 'onReset'> {
  /** The ocean patch drawing the wave. */
  ocean: OceanSurfaceOptions;
  /**
   * Returns the case for the current parameters, or undefined when `changed` leaves it as it is (e.g. only the
   * camera moved). Validate before replacing anything.
   */
  build: (changed: readonly (keyof S)[], params: ParamValues<S>, ctx: BemCasePageContext<S>) => RaoCaseView | undefined | Promise<RaoCaseView | undefined>;
  /** Every frame after the scenario advanced: move the scene (`ctx.viewer.sync.update`). */
  frame: (scenario: Scenario, wallSeconds: number, ctx: BemCasePageContext<S>) => void;
  /** The verification of body `body` (hook field `amplitudes`); with `title`, also a table panel on the right. */
  verification?: { body: string; title?: string };
  /** A multi-file upload panel on the right; `onFiles` validates, replaces the page's data and calls `ctx.reload`. */
  upload?: { label: string; onFiles: (files: UploadFile[], ctx: BemCasePageContext<S>) => Promise<string>; buttons?: readonly UploadButton<S>[] };
  /** Static RAO charts in a grid beside the scene. */
  charts?: readonly RaoChartSpec[];
  /** Extra panels of the left column. */
  panels?: (ctx: BemCasePageContext<S>) => readonly HTMLElement[];
  /** Class of the right container: `bem-below-gui` (under the GUI) or `bem-bottom`; default `bem-below-gui`. */
  rightPosition?: 'bem-below-gui' | 'bem-bottom';
  /** Extra fields of `window.vesselHydro`. */
  hook?: (ctx: BemCasePageContext<S>) => Record<string, unknown>;
}

/** Builds a BEM page: the case page, the running RAO case, the charts, verification table and upload panel. */
export function createBemCasePage<S extends BemParams>(options: BemCasePageOptions<S>): Promise<CasePageContext<S>> {
  let ctx: BemCasePageContext<S> | undefined;
  let restartNext = false;
  const tableDue = everySeconds(0.25);
  let table: AmplitudePanel | undefined;
  const { build, frame, verification, upload, charts, panels, rightPosition, hook, ocean, ...page } = options;

  // The case page calls `panels` once, before the first `build`: the BEM context is made there.
  const casePanels = (base: CasePageContext<S>): CasePanels => {
    const charted = new Map<string, RaoChart>();
    const uploadPanel = upload && createMultiUpload({ label: upload.label, onFiles: (files) => upload.onFiles(files, c) });
    const c: BemCasePageContext<S> = Object.assign(base, {
      rao: new RaoWaveCase(base.viewer.sync, ocean),
      charts: charted,
      upload: uploadPanel,
      reload: (changed?: readonly (keyof S)[]): Promise<void> => {
        restartNext = true;
        return base.controls.refresh(changed);
      },
    });
    ctx = c;
    const right: HTMLElement[] = [];
    if (verification?.title) right.push((table = new AmplitudePanel(verification.title)).element);
    if (uploadPanel) {
      for (const b of upload.buttons ?? []) uploadPanel.element.appendChild(uploadButton(b, () => b.onClick(c), uploadPanel));
      right.push(uploadPanel.element);
    }
    return { left: panels?.(c) ?? [], right, rightClass: `bem-right ${rightPosition ?? 'bem-below-gui'}`, body: charts ? [chartGrid(charts, charted)] : [] };
  };

  return createCasePage<S>({
    ...page,
    hiddenPlotClass: 'bem-hidden',
    panels: casePanels,
    async build(changed, params) {
      const c = ctx!;
      const view = await build(changed, params, c);
      const restart = restartNext;
      restartNext = false;
      if (view === undefined && c.rao.scenario) return c.rao.scenario;
      if (view === undefined) throw new VesselHydroError('page.no-case', 'createBemCasePage: the first build must return a case', { field: 'build' });
      return c.rao.show(view, params as unknown as RegularWaveParams, restart);
    },
    frame(scenario, dt) {
      frame(scenario, dt, ctx!);
      if (table && verification && tableDue(dt)) table.show(ctx!.rao.amplitudes(verification.body));
    },
    onReset: () => {
      if (ctx) ctx.rao.changedAt = 0;
    },
    hook: () => ({
      ...(verification ? { amplitudes: () => ctx!.rao.amplitudes(verification.body) } : {}),
      ...(hook?.(ctx!) ?? {}),
    }),
  });
}

/** A throttle for per-frame work: returns true once every `seconds` of wall time (and on the first call). */
export function everySeconds(seconds: number): (wallSeconds: number) => boolean {
  let since = Infinity;
  return (dt) => {
    since += dt;
    if (since <= seconds) return false;
    since = 0;
    return true;
  };
}

/** A panel with a title and lines of note text; returns the element and a setter per line. */
export function notePanel(title: string, notes: readonly string[]): { element: HTMLDivElement; set: ((text: string) => void)[] } {
  const element = document.createElement('div');
  element.className = 'vh-panel';
  const heading = document.createElement('div');
  heading.className = 'vh-panel-title';
  heading.textContent = title;
  element.appendChild(heading);
  const set = notes.map((text) => {
    const p = document.createElement('p');
    p.className = 'bem-note';
    p.textContent = text;
    element.appendChild(p);
    return (t: string): void => {
      p.textContent = t;
    };
  });
  return { element, set };
}

function uploadButton(spec: { label: string; testId: string }, onClick: () => Promise<string>, panel: MultiUpload): HTMLButtonElement {
  const button = document.createElement('button');
  button.type = 'button';
  button.textContent = spec.label;
  button.dataset.testid = spec.testId;
  button.addEventListener('click', () => void onClick().then((text) => panel.showMessage(text)));
  return button;
}

function chartGrid(specs: readonly RaoChartSpec[], into: Map<string, RaoChart>): HTMLDivElement {
  const area = document.createElement('div');
  area.className = 'bem-charts';
  const grid = document.createElement('div');
  grid.className = 'bem-grid';
  area.appendChild(grid);
  for (const s of specs) {
    const chart = new RaoChart(s.title, s.unit, s.width ?? 390, s.height ?? 170);
    if (s.testId) chart.element.dataset.testid = s.testId;
    into.set(s.key, chart);
    grid.appendChild(chart.element);
  }
  return area;
}
