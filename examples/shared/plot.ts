/**
 * Live time-series plot panel (uPlot) reading a scenario's recorded process. One y axis per unit (first on
 * the left, second on the right), labelled with the unit; x is simulation time [s]. Redraws at most `hz`
 * times per second from preallocated buffers.
 */
import type uPlot from 'uplot';
import { VesselHydroError, type ProcessRecorder } from 'vessel-hydro';
import { createChart, readableRange, valueAxis, xAxis } from './axes.js';

/** One plotted curve. */
export interface PlotSeries {
  /** Channel name in the recorder, e.g. `psv.heave`. */
  channel: string;
  /** Legend label, e.g. `heave`. */
  label: string;
  /** Unit shown on its axis after scaling, e.g. `m` or `deg`. */
  unit: string;
  /** Factor from the recorded value to the plotted one (e.g. 180/π for rad → deg); default 1. */
  scale?: number;
  /** CSS colour. */
  color: string;
}

/** Options of {@link LivePlot}. */
export interface LivePlotOptions {
  /** Panel title. */
  title: string;
  /** The curves. */
  series: readonly PlotSeries[];
  /** Width of the time window shown [s]; default 30. */
  windowSeconds?: number;
  /** Redraws per second; default 10. */
  hz?: number;
  /** Y ranges symmetric about zero (motions, default) or from zero up (tensions): `'symmetric'` | `'positive'`. */
  range?: 'symmetric' | 'positive';
  /** Size [px]; default 420 × 200; heights below 130 are raised to it (room for three numbered y ticks). */
  width?: number;
  height?: number;
}

/** A live plot of some channels of a {@link ProcessRecorder}. */
export class LivePlot {
  /** The panel element (append it to the page). */
  readonly element: HTMLDivElement;
  private plot: uPlot;
  private series: readonly PlotSeries[];
  private readonly options: LivePlotOptions;
  private recorder: ProcessRecorder | undefined;
  private channelIndex: number[] = [];
  private time = new Float64Array(0);
  private values: Float64Array[] = [];
  private count = 0;
  private sinceDraw = Infinity;
  private readonly interval: number;
  private readonly windowSeconds: number;

  constructor(options: LivePlotOptions) {
    this.options = options;
    this.series = options.series;
    this.interval = 1 / (options.hz ?? 10);
    this.windowSeconds = options.windowSeconds ?? 30;
    this.element = document.createElement('div');
    this.element.className = 'vh-panel vh-plot';
    const title = document.createElement('div');
    title.className = 'vh-panel-title';
    title.textContent = options.title;
    this.element.appendChild(title);
    this.plot = this.createPlot();
  }

  private createPlot(): uPlot {
    const series = this.series;
    const units = [...new Set(series.map((s) => s.unit))];
    const axes: uPlot.Axis[] = [xAxis('time [s]'), ...units.map((u, i) => valueAxis({ scale: u, unit: u, side: i === 0 ? 3 : 1, grid: i === 0 }))];
    const scales: uPlot.Scales = { x: { time: false } };
    const mode = this.options.range ?? 'symmetric';
    for (const u of units) scales[u] = { auto: true, range: (_u, min, max) => readableRange(min, max, mode, RANGE_FLOOR) };
    return createChart({
      width: this.options.width ?? 420,
      height: Math.max(this.options.height ?? 200, MIN_HEIGHT),
      scales,
      axes,
      legend: { live: false },
      cursor: { show: false },
      series: [{ label: 't [s]' }, ...series.map((s) => ({ label: `${s.label} [${s.unit}]`, stroke: s.color, width: 1.5, scale: s.unit, points: { show: false } }))],
    }, [[], ...series.map(() => [])], this.element);
  }

  /** Replaces the curves (e.g. when the number of mooring lines changes); call {@link attach} afterwards. */
  setSeries(series: readonly PlotSeries[]): void {
    this.plot.destroy();
    this.series = series;
    this.values = series.map(() => new Float64Array(this.time.length));
    this.count = 0;
    this.recorder = undefined;
    this.plot = this.createPlot();
  }

  /** Reads from `recorder` from now on (e.g. after a scenario was rebuilt); sizes the buffers to its capacity. */
  attach(recorder: ProcessRecorder): void {
    this.recorder = recorder;
    this.channelIndex = this.series.map((s) => {
      const i = recorder.channelIndex(s.channel);
      if (i < 0) {
        throw new VesselHydroError('page.unknown-channel', `LivePlot: the recorder has no channel "${s.channel}"; it has ${recorder.channels.map((c) => c.name).join(', ')}`, { field: s.channel });
      }
      return i;
    });
    if (this.time.length !== recorder.capacity || this.values.length !== this.series.length) {
      this.time = new Float64Array(recorder.capacity);
      this.values = this.series.map(() => new Float64Array(recorder.capacity));
    }
    this.sinceDraw = Infinity;
  }

  /** True after {@link setSeries} until the next {@link attach}. */
  get recorderDetached(): boolean {
    return this.recorder === undefined;
  }

  /** Call every frame with the wall-clock interval [s]; redraws when due. */
  tick(wallSeconds: number): void {
    this.sinceDraw += wallSeconds;
    if (this.sinceDraw >= this.interval) this.redraw();
  }

  /** Copies the recorder's samples and redraws now. */
  redraw(): void {
    this.sinceDraw = 0;
    const rec = this.recorder;
    if (!rec) return;
    this.count = rec.copyInto(this.channelIndex, this.time, this.values);
    // Show the last windowSeconds only.
    const tEnd = this.count > 0 ? this.time[this.count - 1]! : 0;
    let start = 0;
    while (start < this.count && this.time[start]! < tEnd - this.windowSeconds) start++;
    for (let k = 0; k < this.series.length; k++) {
      const s = this.series[k]!.scale ?? 1;
      if (s !== 1) {
        const v = this.values[k]!;
        for (let i = 0; i < this.count; i++) v[i] = v[i]! * s;
      }
    }
    this.plot.setData([this.time.subarray(start, this.count), ...this.values.map((v) => v.subarray(start, this.count))]);
    this.markOverlaps(start);
  }

  /**
   * Names in the legend a curve that lies on an earlier one of the same unit (within 10⁻³ of their largest |value|
   * over the window: under a pixel), e.g. the symmetric mooring lines of a barge in head seas, so that a plot
   * showing two of four tension curves says why.
   */
  private markOverlaps(start: number): void {
    const labels = this.plot.root.querySelectorAll<HTMLElement>('.u-legend .u-series .u-label');
    this.series.forEach((s, k) => {
      let same = -1;
      for (let j = 0; j < k && same < 0; j++) {
        if (this.series[j]!.unit === s.unit && sameCurve(this.values[j]!, this.values[k]!, start, this.count)) same = j;
      }
      const text = same < 0 ? `${s.label} [${s.unit}]` : `${s.label} [${s.unit}] = ${this.series[same]!.label} (same curve)`;
      const el = labels[k + labels.length - this.series.length]; // a live legend has a row for x too
      if (el && el.textContent !== text) el.textContent = text;
    });
  }

  /** The data last drawn, in plotted units (for `window.vesselHydro.series()` and tests). */
  data(): { time: number[]; values: Record<string, number[]> } {
    const values: Record<string, number[]> = {};
    this.series.forEach((s, k) => {
      values[s.label] = Array.from(this.values[k]?.subarray(0, this.count) ?? []);
    });
    return { time: Array.from(this.time.subarray(0, this.count)), values };
  }
}

/** Whether `a` and `b` agree over [start, end) within 10⁻³ of their largest |value| (and have samples). */
function sameCurve(a: Float64Array, b: Float64Array, start: number, end: number): boolean {
  if (end - start < 2) return false;
  let scale = 0;
  let diff = 0;
  for (let i = start; i < end; i++) {
    scale = Math.max(scale, Math.abs(a[i]!), Math.abs(b[i]!));
    diff = Math.max(diff, Math.abs(a[i]! - b[i]!));
  }
  return scale > 0 && diff <= 1e-3 * scale;
}

/** Smallest chart height [px]: x axis and its label take 56, which leaves a plot area with three numbered y ticks. */
const MIN_HEIGHT = 130;

/** Smallest half-range of a live plot's y axis [plotted unit], so that a calm sea does not zoom into noise. */
const RANGE_FLOOR = 1e-3;
