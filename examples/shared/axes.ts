/**
 * Readable uPlot value axes for every chart of the example pages: ticks printed with one common power of ten (the
 * axis label says `[10⁶ kg·m²]` instead of each tick repeating `5.8e7`), the axis as wide as its widest tick text,
 * and ranges that end on a tick, so that a flat, tiny or short series still gets at least two numbered ticks.
 * `createChart` builds a uPlot with these axes and records on its root element what the axes and curves show
 * (`data-axes`, `data-series`: JSON of {@link AxisReport}, {@link SeriesReport}) for the browser tests.
 */
import uPlot from 'uplot';
import 'uplot/dist/uPlot.min.css';
import { engineeringExponent, powerOfTen } from './format.js';

/** Options of {@link valueAxis}. */
export interface ValueAxisOptions {
  /** uPlot scale key (default `y`). */
  scale?: string;
  /** Unit of the plotted values, e.g. `kg·m²` or `deg` (the label adds the power of ten when one is needed). */
  unit: string;
  /** Quantity written before the unit, e.g. `A44` (optional). */
  quantity?: string;
  /** 3 = left (default), 1 = right. */
  side?: 1 | 3;
  /** Draw this axis's grid lines (default true). */
  grid?: boolean;
}

/** What one axis of a chart shows, as recorded in `data-axes` after each draw. */
export interface AxisReport {
  /** uPlot side: 0 top, 1 right, 2 bottom, 3 left. */
  side: number;
  /** The label as drawn. */
  label: string;
  /** The tick texts as drawn. */
  values: string[];
  /** CSS font of the label and of the tick texts (for measuring them). */
  labelFont: string;
  font: string;
  /** Width (y axes) or height (x axes) uPlot gave the tick texts [CSS px], label excluded. */
  size: number;
  /** Width (y) or height (x) of the label strip [CSS px]. */
  labelSize: number;
}

/** What one curve of a chart draws, as recorded in `data-series`: its legend text, point count and max |y|. */
export interface SeriesReport {
  label: string;
  count: number;
  maxAbs: number;
}

/** Below this |value| or from this one up, axes print in powers of 10³ (between them plain numbers read best). */
const PLAIN_MIN = 1e-2;
const PLAIN_MAX = 1e4;

/** The power of ten an axis over [min, max] prints its ticks in: 0 for 0.01 ≤ max |v| < 10⁴, else a multiple of 3. */
export function axisExponent(min: number, max: number): number {
  const m = Math.max(Math.abs(min), Math.abs(max));
  return m >= PLAIN_MIN && m < PLAIN_MAX ? 0 : engineeringExponent(m);
}

/** `quantity [10ᵉ unit]`, the label of an axis printing in powers of 10ᵉ. */
export function axisLabel(unit: string, exponent: number, quantity?: string): string {
  const scaled = exponent === 0 ? unit : `${powerOfTen(exponent)} ${unit}`;
  return quantity ? `${quantity} [${scaled}]` : `[${scaled}]`;
}

/** Number of decimals that writes `step` exactly (2.5 → 1, 0.25 → 2, 20 → 0). */
function decimalsOf(step: number): number {
  for (let d = 0; d < 12; d++) {
    const s = step * 10 ** d;
    if (Math.abs(s - Math.round(s)) <= 1e-6 * Math.max(1, s)) return d;
  }
  return 12;
}

/** Tick texts of `splits` printed in 10ᵉ with the decimals of the tick step `incr`. */
export function tickTexts(splits: readonly number[], incr: number, exponent: number): string[] {
  const scale = 10 ** -exponent;
  const decimals = decimalsOf(incr * scale);
  return splits.map((v) => {
    const text = (v * scale).toFixed(decimals);
    return /^-0(\.0*)?$/.test(text) ? text.slice(1) : text;
  });
}

/** The smallest of 1, 2, 2.5, 5 × 10ᵏ at or above `x` > 0. */
export function niceCeil(x: number): number {
  if (!(x > 0) || !Number.isFinite(x)) return 1;
  const p = 10 ** Math.floor(Math.log10(x));
  for (const m of [1, 2, 2.5, 5, 10]) if (m * p >= x * (1 - 1e-12)) return m * p;
  return 10 * p;
}

/** How a scale is ranged: about zero (motions), from zero up (tensions), or around the data (coefficients). */
export type RangeMode = 'symmetric' | 'positive' | 'auto';

/**
 * A y range over data [min, max] that ends on multiples of a 1-2-2.5-5 step of at most half the range, so that
 * there are at least three tick positions at any height. `floor` (in the plotted unit) is the smallest half-range
 * (`symmetric`), top (`positive`) or span (`auto`); by default 1e-3 × the data's magnitude, or 1 for all-zero
 * data. A flat series so gets readable ticks instead of its last digits magnified to the full height.
 */
export function readableRange(min: number | null, max: number | null, mode: RangeMode, floor?: number): [number, number] {
  let lo = Number.isFinite(min) ? min! : 0;
  let hi = Number.isFinite(max) ? max! : 0;
  const magnitude = Math.max(Math.abs(lo), Math.abs(hi));
  const minSpan = floor ?? (magnitude > 0 ? 1e-3 * magnitude : 1);
  if (mode === 'symmetric') {
    const m = niceCeil(Math.max(magnitude * 1.05, minSpan));
    return [-m, m];
  }
  if (mode === 'positive') return [0, niceCeil(Math.max(hi * 1.05, minSpan))];
  if (hi - lo < minSpan) {
    const mid = (lo + hi) / 2;
    lo = mid - minSpan / 2;
    hi = mid + minSpan / 2;
  }
  if (lo >= 0 && lo < 0.3 * hi) lo = 0; // amplitudes and coefficients that start near zero: show the zero
  const pad = 0.04 * (hi - lo);
  const step = niceCeil((hi - lo + 2 * pad) / 3);
  return [Math.floor((lo - (lo === 0 ? 0 : pad)) / step) * step, Math.ceil((hi + pad) / step) * step];
}

const measure = ((): CanvasRenderingContext2D | null => (typeof document === 'undefined' ? null : document.createElement('canvas').getContext('2d')))();

/** Widest of `texts` in `font` [CSS px] (uPlot keeps fonts scaled by the device pixel ratio: undo that). */
function textWidth(texts: readonly string[], font: string): number {
  if (!measure) return 8 * Math.max(0, ...texts.map((t) => t.length));
  measure.font = font;
  let w = 0;
  for (const t of texts) w = Math.max(w, measure.measureText(t).width);
  return w / (typeof devicePixelRatio === 'number' && devicePixelRatio > 0 ? devicePixelRatio : 1);
}

/** The power of ten of axis `axisIdx` of `u`, from its scale's current range. */
function exponentOfAxis(u: uPlot, axisIdx: number): number {
  const s = u.scales[u.axes[axisIdx]!.scale ?? 'y'];
  return axisExponent(s?.min ?? 0, s?.max ?? 0);
}

/**
 * Width of a value axis [CSS px]: tick length (uPlot's 10) + gap + the widest tick text + a little air. It only
 * grows over a chart's life: uPlot lays the chart out in at most three passes, and an axis whose width went back
 * and forth between passes (ticks "0" ↔ "0.05") could be left drawn wider than the space it was given.
 */
function axisWidth(u: uPlot, values: readonly string[] | null, axisIdx: number): number {
  const font = (u.axes[axisIdx]!.font as unknown as string[] | undefined)?.[0] ?? '12px sans-serif';
  const width = Math.ceil(10 + 4 + textWidth(values ?? [], font) + 4);
  const widths = axisWidths.get(u) ?? [];
  axisWidths.set(u, widths);
  widths[axisIdx] = Math.max(widths[axisIdx] ?? 0, width);
  return widths[axisIdx]!;
}
const axisWidths = new WeakMap<uPlot, number[]>();

/** A uPlot value axis (y, left or right) with the readable ticks, label and width described above. */
export function valueAxis(o: ValueAxisOptions): uPlot.Axis {
  return {
    scale: o.scale ?? 'y',
    side: o.side ?? 3,
    stroke: '#333',
    grid: { show: o.grid ?? true, stroke: '#e4e4e4' },
    space: 20,
    labelSize: 22,
    gap: 4,
    values: (u, splits, axisIdx, _space, incr) => tickTexts(splits, incr, exponentOfAxis(u, axisIdx)),
    label: (u, axisIdx) => axisLabel(o.unit, exponentOfAxis(u, axisIdx), o.quantity),
    size: axisWidth,
  };
}

/** The x axis of the charts: `label`, light grid. */
export function xAxis(label: string): uPlot.Axis {
  return { label, stroke: '#333', grid: { stroke: '#e4e4e4' }, labelSize: 22, size: 34 };
}

type InternalAxis = uPlot.Axis & { _values?: (string | number | null)[] | null; _size?: number; font?: unknown; labelFont?: unknown };

/** Writes what the axes of `u` show into `u.root.dataset.axes` (read by tests/e2e/readable.test.ts). */
function reportAxes(u: uPlot): void {
  const reports: AxisReport[] = u.axes.map((a, i) => {
    const ax = a as InternalAxis;
    const label = typeof ax.label === 'function' ? ax.label(u, i, 0, 0) : (ax.label ?? '');
    const fontOf = (f: unknown): string => (Array.isArray(f) ? String(f[2] !== undefined ? String(f[0]).replace(/\d+(\.\d+)?px/, `${f[2]}px`) : f[0]) : String(f ?? ''));
    return {
      side: ax.side ?? (i === 0 ? 2 : 3),
      label,
      values: (ax._values ?? []).filter((v) => v !== null && v !== '').map(String),
      labelFont: fontOf(ax.labelFont),
      font: fontOf(ax.font),
      size: ax._size ?? 0,
      labelSize: ax.label ? (ax.labelSize ?? 30) : 0,
    };
  });
  u.root.dataset.axes = JSON.stringify(reports);
  u.root.dataset.series = JSON.stringify(u.series.slice(1).map((se, k) => {
    let maxAbs = 0;
    let count = 0;
    for (const v of u.data[k + 1] ?? []) {
      if (v === null || v === undefined || !Number.isFinite(v)) continue;
      count++;
      maxAbs = Math.max(maxAbs, Math.abs(v));
    }
    return { label: typeof se.label === 'string' ? se.label : '', count, maxAbs } satisfies SeriesReport;
  }));
}

/** `new uPlot(options, data, parent)` that also records its axes after each draw (see {@link AxisReport}). */
export function createChart(options: uPlot.Options, data: uPlot.AlignedData, parent: HTMLElement): uPlot {
  const hooks = { ...options.hooks, draw: [...(options.hooks?.draw ?? []), reportAxes] };
  return new uPlot({ ...options, hooks }, data, parent);
}
