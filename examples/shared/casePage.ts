/**
 * The common wiring of a simulation page: layout, 3-D viewer, HUD (time, pause/resume, reset), live plot,
 * lil-gui controls with URL parameters, and the `window.vesselHydro` hook. A page supplies its parameter
 * declaration, a `build` that (re)creates its scenario and scene objects, and optional per-frame work.
 * `paused` and `timeScale` are handled here for every page.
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

/** Options of {@link createCasePage}. */
export interface CasePageOptions<S extends CommonParams> {
  title: string;
  description: string;
  params: S;
  camera: ViewerOptions;
  plot: LivePlotOptions;
  /**
   * (Re)builds what depends on `changed` parameters (all of them on the first call) and returns the current
   * scenario. Validate before replacing anything, so a failure keeps the previous case.
   */
  build: (changed: readonly (keyof S)[], params: ParamValues<S>, ctx: CasePageContext<S>) => Scenario | Promise<Scenario>;
  /** Called every frame after the scenario advanced: move the scene from its state. */
  frame: (scenario: Scenario, wallSeconds: number, ctx: CasePageContext<S>) => void;
  /** Whether the HUD shows a reset button (restarts the scenario at t = 0); default true. */
  reset?: boolean;
}

/** What a page's callbacks can use. */
export interface CasePageContext<S extends ParamSpec> {
  readonly layout: PageLayout;
  readonly viewer: Viewer;
  readonly hud: Hud;
  readonly plot: LivePlot;
  readonly controls: Controls<S>;
}

/** Builds the page, runs the first `build`, installs the hook and starts the frame loop. */
export async function createCasePage<S extends CommonParams>(options: CasePageOptions<S>): Promise<CasePageContext<S>> {
  const layout = createLayout();
  const viewer = createViewer(layout.viewport, options.camera);
  let scenario: Scenario | undefined;
  const plot = new LivePlot(options.plot);
  // `controls` is assigned below; the callbacks only run after that.
  let ctx: CasePageContext<S> | undefined;
  let attached: Scenario | undefined;

  const syncClock = (params: ParamValues<S>): void => {
    if (!scenario) return;
    scenario.clock.setTimeScale(params.timeScale as number);
    scenario.clock.setPaused(params.paused as boolean);
    if (attached !== scenario || plot.recorderDetached) {
      plot.attach(scenario.process);
      attached = scenario;
    }
  };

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
    syncClock(params);
    plot.redraw();
  };

  const controls = createControls(options.params, { title: options.title, apply, container: layout.right });
  const hud = createHud({
    title: options.title,
    description: options.description,
    time: () => scenario?.time ?? 0,
    paused: () => controls.params.paused as boolean,
    setPaused: (p) => controls.set({ paused: p } as Partial<ParamValues<S>>),
    ...(options.reset === false ? {} : {
      reset: () => {
        scenario?.reset();
        plot.redraw();
      },
    }),
  });
  ctx = { layout, viewer, hud, plot, controls };
  layout.column.appendChild(hud.element);
  addSpacer(layout.column);
  layout.column.appendChild(plot.element);

  const hook: VesselHydroHook<ParamValues<S>> = {
    params: controls.params,
    setParams: (partial) => controls.set(partial),
    time: () => scenario?.time ?? 0,
    bodies: () => scenario?.bodies() ?? [],
    series: () => plot.data(),
    csv: () => scenario?.toCSV() ?? '',
    ready: false,
  };
  installHook(hook);

  await apply(Object.keys(options.params) as (keyof S)[], controls.params);
  viewer.onFrame((dt) => {
    if (!scenario) return;
    scenario.update(dt);
    options.frame(scenario, dt, ctx!);
    plot.tick(dt);
    hud.update();
  });
  viewer.start();
  hook.ready = true;
  return ctx;
}
