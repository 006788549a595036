/**
 * The common wiring of a simulation page: layout, 3-D viewer, HUD (time, pause/resume, reset), live plots,
 * lil-gui controls with URL parameters, and the `window.vesselHydro` hook. A page supplies its parameter
 * declaration, a `build` that (re)creates its scenario and scene objects, and optional per-frame work.
 * `paused` and `timeScale` are handled here for every page. Optional: more plots, extra panels (left column,
 * right side), extra hook fields, a reset callback, closed GUI folders.
 */
import type { Scenario } from 'vessel-hydro';
import { createLayout, addSpacer, type PageLayout } from './page.js';
import { createViewer, type Viewer, type ViewerOptions } from './viewer.js';
import { createControls, type Controls, type ParamSpec, type ParamValues, type NumberParam, type BooleanParam } from './params.js';
import { LivePlot, type LivePlotOptions } from './plot.js';
import { createHud, type Hud } from './hud.js';
import { installHook, type VesselHydroHook } from './hook.js';

/** The parameters every case page has (API.md shared names). */
export interface CommonParams extends ParamSpec {
  timeScale: NumberParam;
  paused: BooleanParam;
}

/** Declarations of `timeScale` (0–8×) and `paused`, for a page's ParamSpec. */
export function commonParams(timeScale = 1): CommonParams {
  return {
    timeScale: { value: timeScale, min: 0, max: 8, step: 0.25, label: 'Speed [× real time]', folder: 'Simulation' },
    paused: { value: false, label: 'Paused', folder: 'Simulation' },
  };
}

/** One live plot of a case page: the plot's options and how the page shows it. */
export interface CasePlotOptions extends LivePlotOptions {
  /** `data-testid` of the plot panel. */
  testId?: string;
  /** Prefix of this plot's curve labels in the hook's `series()` (e.g. `FPSO ` for `FPSO heave`); default none. */
  seriesPrefix?: string;
  /**
   * Whether the plot applies to `scenario` (e.g. a second vessel's plot when there is one); a plot that does not
   * is hidden, not attached, not ticked and left out of `series()`. Default: always.
   */
  shown?: (scenario: Scenario) => boolean;
}

/** Extra panels of a case page (created once, after the HUD and before the first `build`). */
export interface CasePanels {
  /** Panels of the left column, below the HUD (the plots stay at the bottom). */
  left?: readonly HTMLElement[];
  /** Panels of a fixed container on the right (under the GUI); its class is `rightClass`. */
  right?: readonly HTMLElement[];
  /** Class of the right container (positions it); default `vh-right-panels`. */
  rightClass?: string;
  /** Elements appended to the page body as they are (e.g. a chart area). */
  body?: readonly HTMLElement[];
}

/** Options of {@link createCasePage}. */
export interface CasePageOptions<S extends CommonParams> {
  title: string;
  description: string;
  /** Title of the GUI panel; default `title`. */
  guiTitle?: string;
  params: S;
  camera: ViewerOptions;
  /** The live plot, or several (the first is `ctx.plot`; all are `ctx.plots`, top to bottom). */
  plot: LivePlotOptions | readonly CasePlotOptions[];
  /**
   * (Re)builds what depends on `changed` parameters (all of them on the first call) and returns the current
   * scenario. Validate before replacing anything, so a failure keeps the previous case.
   */
  build: (changed: readonly (keyof S)[], params: ParamValues<S>, ctx: CasePageContext<S>) => Scenario | Promise<Scenario>;
  /** Called every frame after the scenario advanced: move the scene from its state. */
  frame: (scenario: Scenario, wallSeconds: number, ctx: CasePageContext<S>) => void;
  /** Whether the HUD shows a reset button (restarts the scenario at t = 0); default true. */
  reset?: boolean;
  /** Called after the reset button restarted the scenario. */
  onReset?: (scenario: Scenario, ctx: CasePageContext<S>) => void;
  /** Extra panels, built with the page's context (their callbacks may use it later). */
  panels?: (ctx: CasePageContext<S>) => CasePanels;
  /** Extra (or replacing) fields of `window.vesselHydro`, e.g. a page's own read-outs for tests and scripts. */
  hook?: (ctx: CasePageContext<S>) => Partial<VesselHydroHook<ParamValues<S>>> & Record<string, unknown>;
  /** GUI folders shown closed at start. */
  closedFolders?: readonly string[];
  /** Class added to `document.body` (page-specific layout). */
  bodyClass?: string;
  /** Class toggled (besides the `hidden` attribute) on a plot panel that is not shown. */
  hiddenPlotClass?: string;
}

/** What a page's callbacks can use. */
export interface CasePageContext<S extends ParamSpec> {
  readonly layout: PageLayout;
  readonly viewer: Viewer;
  readonly hud: Hud;
  /** The first live plot. */
  readonly plot: LivePlot;
  /** Every live plot, in the order given. */
  readonly plots: readonly LivePlot[];
  readonly controls: Controls<S>;
  /** The current scenario (undefined before the first `build` returned). */
  readonly scenario: Scenario | undefined;
}

/** The hook's `series()` of several plots: one time axis (the first plot's), curve labels with their prefixes. */
export function mergeSeries(parts: readonly { prefix: string; plot: LivePlot }[]): { time: number[]; values: Record<string, number[]> } {
  const values: Record<string, number[]> = {};
  let time: number[] = [];
  parts.forEach(({ prefix, plot }, i) => {
    const d = plot.data();
    if (i === 0) time = d.time;
    for (const [label, v] of Object.entries(d.values)) values[prefix + label] = v;
  });
  return { time, values };
}

/** The live plots of a page: which apply to the scenario, attached to its recorder, ticked, merged for the hook. */
class CasePlots {
  readonly plots: LivePlot[];
  private readonly attached: (Scenario | undefined)[];

  constructor(private readonly options: readonly CasePlotOptions[], private readonly hiddenClass?: string) {
    this.plots = options.map((o) => {
      const p = new LivePlot(o);
      if (o.testId) p.element.dataset.testid = o.testId;
      return p;
    });
    this.attached = this.plots.map(() => undefined);
  }

  private shown(i: number, scenario: Scenario | undefined): boolean {
    return scenario !== undefined && (this.options[i]!.shown?.(scenario) ?? true);
  }

  /** Shows the plots that apply to `scenario` and attaches them to its recorder (after a rebuild or `setSeries`). */
  sync(scenario: Scenario): void {
    this.plots.forEach((plot, i) => {
      const shown = this.shown(i, scenario);
      plot.element.hidden = !shown;
      if (this.hiddenClass) plot.element.classList.toggle(this.hiddenClass, !shown);
      if (shown && (this.attached[i] !== scenario || plot.recorderDetached)) {
        plot.attach(scenario.process);
        this.attached[i] = scenario;
      }
    });
  }

  redraw(scenario: Scenario | undefined): void {
    this.plots.forEach((plot, i) => this.shown(i, scenario) && plot.redraw());
  }

  tick(scenario: Scenario, wallSeconds: number): void {
    for (let i = 0; i < this.plots.length; i++) if (this.shown(i, scenario)) this.plots[i]!.tick(wallSeconds);
  }

  /** The hook's `series()`: the shown plots' curves with their prefixes. */
  series(scenario: Scenario | undefined): { time: number[]; values: Record<string, number[]> } {
    return mergeSeries(this.plots.flatMap((plot, i) => (this.shown(i, scenario) ? [{ prefix: this.options[i]!.seriesPrefix ?? '', plot }] : [])));
  }
}

/** Builds the page, runs the first `build`, installs the hook and starts the frame loop. */
export async function createCasePage<S extends CommonParams>(options: CasePageOptions<S>): Promise<CasePageContext<S>> {
  if (options.bodyClass) document.body.classList.add(options.bodyClass);
  const layout = createLayout();
  const viewer = createViewer(layout.viewport, options.camera);
  let scenario: Scenario | undefined;
  const plots = new CasePlots(Array.isArray(options.plot) ? options.plot : [options.plot as LivePlotOptions], options.hiddenPlotClass);
  // `controls` is assigned below; the callbacks only run after that.
  let ctx: CasePageContext<S> | undefined;

  const apply = async (changed: readonly (keyof S)[], params: ParamValues<S>): Promise<void> => {
    const rest = changed.filter((k) => k !== 'paused' && k !== 'timeScale');
    if (rest.length > 0 || !scenario) {
      try {
        scenario = await options.build(scenario ? rest : (Object.keys(options.params) as (keyof S)[]), params, ctx!);
        layout.clearError();
      } catch (e) {
        layout.showError(`${e instanceof Error ? e.message : String(e)} The previous settings are kept.`);
        throw e;
      }
    }
    scenario.clock.setTimeScale(params.timeScale as number);
    scenario.clock.setPaused(params.paused as boolean);
    plots.sync(scenario);
    plots.redraw(scenario);
  };

  const controls = createControls(options.params, { title: options.guiTitle ?? options.title, apply, container: layout.right });
  for (const folder of controls.gui.folders) if (options.closedFolders?.includes(folder._title)) folder.close();
  const hud = createHud({
    title: options.title,
    description: options.description,
    time: () => scenario?.time ?? 0,
    paused: () => controls.params.paused as boolean,
    setPaused: (p) => controls.set({ paused: p } as Partial<ParamValues<S>>),
    ...(options.reset === false ? {} : {
      reset: () => {
        if (!scenario) return;
        scenario.reset();
        options.onReset?.(scenario, ctx!);
        plots.redraw(scenario);
      },
    }),
  });
  ctx = { layout, viewer, hud, plot: plots.plots[0]!, plots: plots.plots, controls, get scenario() { return scenario; } };
  layout.column.appendChild(hud.element);
  addPanels(layout, options.panels?.(ctx) ?? {}, plots.plots);

  const hook: VesselHydroHook<ParamValues<S>> = {
    params: controls.params,
    setParams: (partial) => controls.set(partial),
    time: () => scenario?.time ?? 0,
    bodies: () => scenario?.bodies() ?? [],
    series: () => plots.series(scenario),
    csv: () => scenario?.toCSV() ?? '',
    ready: false,
  };
  if (options.hook) Object.assign(hook, options.hook(ctx));
  installHook(hook);

  await apply(Object.keys(options.params) as (keyof S)[], controls.params);
  viewer.onFrame((dt) => {
    if (!scenario) return;
    scenario.update(dt);
    options.frame(scenario, dt, ctx!);
    plots.tick(scenario, dt);
    hud.update();
  });
  viewer.start();
  hook.ready = true;
  return ctx;
}

/** Left panels below the HUD, the plots at the bottom of the column, the right container and body elements. */
function addPanels(layout: PageLayout, panels: CasePanels, plots: readonly LivePlot[]): void {
  layout.column.append(...(panels.left ?? []));
  addSpacer(layout.column);
  layout.column.append(...plots.map((p) => p.element));
  if (panels.right && panels.right.length > 0) {
    const right = document.createElement('div');
    right.className = panels.rightClass ?? 'vh-right-panels';
    right.append(...panels.right);
    document.body.appendChild(right);
  }
  document.body.append(...(panels.body ?? []));
}
