/**
 * Page parameters: one declaration gives the lil-gui controls, the URL query (shareable, reloadable view) and
 * the `setParams` path of the `window.vesselHydro` hook, so a scripted change behaves exactly like moving a
 * control. Values are in GUI units (the names say so: `waveHeadingDeg`).
 */
import GUI, { type Controller } from 'lil-gui';
import { VesselHydroError } from 'vessel-hydro';
// lil-gui's stylesheet: its own injected <style> and its data: icon font would both break the site's CSP
// (default-src 'self'), so the rules are adopted as a constructed stylesheet without the @font-face.
import lilGuiCss from '../../node_modules/lil-gui/dist/lil-gui.css?raw';

let lilGuiStylesAdopted = false;
function adoptLilGuiStyles(): void {
  if (lilGuiStylesAdopted) return;
  lilGuiStylesAdopted = true;
  const sheet = new CSSStyleSheet();
  sheet.replaceSync(lilGuiCss.replace(/@font-face\s*{[^}]*}/g, ''));
  document.adoptedStyleSheets = [...document.adoptedStyleSheets, sheet];
}

/** A numeric slider. */
export interface NumberParam {
  value: number;
  min: number;
  max: number;
  step: number;
  /** Label shown in the GUI, with the unit, e.g. `Wave amplitude [m]`. */
  label: string;
  /** Folder name in the GUI (optional). */
  folder?: string;
}
/** A checkbox. */
export interface BooleanParam {
  value: boolean;
  label: string;
  folder?: string;
}
/** A drop-down of strings. */
export interface ChoiceParam {
  value: string;
  options: readonly string[];
  label: string;
  folder?: string;
}
/** Declaration of every parameter of a page. */
export type ParamSpec = Record<string, NumberParam | BooleanParam | ChoiceParam>;
/** The values of a {@link ParamSpec}. */
export type ParamValues<S extends ParamSpec> = { [K in keyof S]: S[K]['value'] };

/** Options of {@link createControls}. */
export interface ControlsOptions<S extends ParamSpec> {
  /** GUI title. */
  title: string;
  /**
   * Applies changed values (rebuild hull, fleet, lines…). Called once per user change or `set` call with the
   * names that changed; the promise it returns is what `set` (and the hook's `setParams`) waits for.
   */
  apply: (changed: readonly (keyof S)[], params: ParamValues<S>) => void | Promise<void>;
  /** Query string to read initial values from; default `location.search`. */
  search?: string;
  /** Whether to keep the URL in step with the values; default true. */
  updateUrl?: boolean;
  /** Element to put the GUI in; default lil-gui's own fixed top-right placement. */
  container?: HTMLElement;
}

/** What {@link createControls} returns. */
export interface Controls<S extends ParamSpec> {
  /** Current values (GUI units); mutated in place, also exposed as `window.vesselHydro.params`. */
  readonly params: ParamValues<S>;
  /** The lil-gui instance (add buttons to it). */
  readonly gui: GUI;
  /** Sets values as if the user had moved the controls; resolves once `apply` has finished. */
  set(partial: Partial<ParamValues<S>>): Promise<void>;
  /**
   * Runs `apply` again for `changed` (default all) with the current values, in the same queue as user changes
   * (e.g. after an upload changed data the parameters depend on).
   */
  refresh(changed?: readonly (keyof S)[]): Promise<void>;
}

function isNumberParam(p: NumberParam | BooleanParam | ChoiceParam): p is NumberParam {
  return typeof p.value === 'number';
}
function isChoiceParam(p: NumberParam | BooleanParam | ChoiceParam): p is ChoiceParam {
  return typeof p.value === 'string';
}

/**
 * Reads values from a query string: numbers are parsed, clamped to [min, max] and snapped to `step`; booleans
 * accept `1/0/true/false`; choices must be one of the options. Anything else falls back to the default.
 */
export function readParams<S extends ParamSpec>(spec: S, search: string): ParamValues<S> {
  const query = new URLSearchParams(search);
  const out: Record<string, number | boolean | string> = {};
  for (const [key, p] of Object.entries(spec)) {
    const raw = query.get(key);
    out[key] = raw === null ? p.value : coerce(p, raw);
  }
  return out as ParamValues<S>;
}

function coerce(p: NumberParam | BooleanParam | ChoiceParam, raw: unknown): number | boolean | string {
  if (isNumberParam(p)) {
    const x = typeof raw === 'number' ? raw : Number(raw);
    if (!Number.isFinite(x) || (typeof raw === 'string' && raw.trim() === '')) return p.value;
    const clamped = Math.min(p.max, Math.max(p.min, x));
    const snapped = p.min + Math.round((clamped - p.min) / p.step) * p.step;
    return Number(Math.min(p.max, snapped).toPrecision(12));
  }
  if (isChoiceParam(p)) return typeof raw === 'string' && p.options.includes(raw) ? raw : p.value;
  if (typeof raw === 'boolean') return raw;
  if (raw === 'true' || raw === '1') return true;
  if (raw === 'false' || raw === '0') return false;
  return p.value;
}

/** The query string (with leading `?`, or empty) holding the values that differ from the spec's defaults. */
export function writeParams<S extends ParamSpec>(spec: S, values: ParamValues<S>): string {
  const query = new URLSearchParams();
  for (const [key, p] of Object.entries(spec)) {
    const v = values[key as keyof S];
    if (v !== p.value) query.set(key, typeof v === 'boolean' ? (v ? '1' : '0') : String(v));
  }
  const s = query.toString();
  return s ? `?${s}` : '';
}

/** Builds the GUI for `spec`, reading initial values from the URL and keeping the URL updated. */
export function createControls<S extends ParamSpec>(spec: S, options: ControlsOptions<S>): Controls<S> {
  const search = options.search ?? window.location.search;
  const params = readParams(spec, search) as ParamValues<S> & Record<string, number | boolean | string>;
  adoptLilGuiStyles();
  const gui = new GUI({ title: options.title, injectStyles: false, ...(options.container ? { container: options.container } : {}) });
  const folders = new Map<string, GUI>();
  const controllers = new Map<string, Controller>();
  let pending: Promise<void> = Promise.resolve();

  // The last values `apply` accepted: a failed apply (e.g. a ship that would sink) puts them back.
  const lastGood = { ...params };
  const writeUrl = (): void => {
    if (options.updateUrl ?? true) {
      const url = `${window.location.pathname}${writeParams(spec, params)}${window.location.hash}`;
      window.history.replaceState(null, '', url);
    }
  };
  const commit = (changed: readonly (keyof S)[]): Promise<void> => {
    writeUrl();
    // Serialise applies so a slow rebuild never interleaves with the next one; a failed apply rejects its
    // own promise, restores the previous values and does not block the next one.
    const run = pending.catch(() => undefined).then(() => options.apply(changed, params)).then(
      () => {
        Object.assign(lastGood, params);
      },
      (e: unknown) => {
        Object.assign(params, lastGood);
        for (const c of controllers.values()) c.updateDisplay();
        writeUrl();
        throw e;
      },
    );
    pending = run;
    return run;
  };

  for (const [key, p] of Object.entries(spec)) {
    let parent = gui;
    if (p.folder) {
      let f = folders.get(p.folder);
      if (!f) {
        f = gui.addFolder(p.folder);
        folders.set(p.folder, f);
      }
      parent = f;
    }
    const c = isNumberParam(p)
      ? parent.add(params, key, p.min, p.max, p.step)
      : isChoiceParam(p)
        ? parent.add(params, key, [...p.options])
        : parent.add(params, key);
    c.name(p.label);
    // The page shows a failed apply itself (and the values revert), so the rejection is handled here.
    c.onFinishChange(() => commit([key as keyof S]).catch(() => undefined));
    controllers.set(key, c);
  }

  const set = (partial: Partial<ParamValues<S>>): Promise<void> => {
    const changed: (keyof S)[] = [];
    for (const [key, raw] of Object.entries(partial)) {
      const p = spec[key];
      if (!p) throw new VesselHydroError('page.unknown-parameter', `setParams: unknown parameter "${key}"; known: ${Object.keys(spec).join(', ')}`, { field: key });
      const v = coerce(p, raw);
      if (v !== params[key]) {
        (params as Record<string, number | boolean | string>)[key] = v;
        changed.push(key as keyof S);
      }
      controllers.get(key)?.updateDisplay();
    }
    if (changed.length === 0) return pending;
    return commit(changed);
  };
  const refresh = (changed: readonly (keyof S)[] = Object.keys(spec) as (keyof S)[]): Promise<void> => commit(changed);
  return { params, gui, set, refresh };
}
