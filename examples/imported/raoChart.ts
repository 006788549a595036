/**
 * Static RAO chart (uPlot): curves against wave period, each with its own period grid (joined with gaps), for
 * the RAO explorer. Rebuilt when the set of curves changes; data-only updates reuse the chart.
 */
import uPlot from 'uplot';
import { createChart, readableRange, valueAxis, xAxis } from '../shared/axes.js';

/** One curve of a chart. */
export interface ChartCurve {
  label: string;
  color: string;
  /** Dashed line (reference curves). */
  dashed?: boolean;
  /** Periods [s], ascending. */
  x: readonly number[];
  /** Values in the chart's unit (null: no value, a gap). */
  y: readonly (number | null)[];
}

/** A chart panel with a title and a y unit. */
export class RaoChart {
  readonly element: HTMLDivElement;
  private plot: uPlot | null = null;
  private signature = '';
  private floor: number | undefined;
  private readonly body: HTMLDivElement;

  constructor(private readonly title: string, private readonly unit: string, private readonly width = 420, private readonly height = 210) {
    this.element = document.createElement('div');
    this.element.className = 'vh-panel vh-plot';
    const heading = document.createElement('div');
    heading.className = 'vh-panel-title';
    heading.textContent = title;
    this.body = document.createElement('div');
    this.element.append(heading, this.body);
  }

  /**
   * Shows `curves` (replacing the previous ones). `floor` [chart unit] is the smallest y span (see
   * `readableRange`): give the physical scale of the quantity when a curve may be all zero.
   */
  setCurves(curves: readonly ChartCurve[], floor?: number): void {
    this.floor = floor;
    const joined = uPlot.join(curves.map((c) => [Array.from(c.x), Array.from(c.y)] as uPlot.AlignedData));
    const signature = curves.map((c) => `${c.label}|${c.color}|${c.dashed ? 1 : 0}`).join(';');
    if (this.plot && signature === this.signature) {
      this.plot.setData(joined);
      return;
    }
    this.plot?.destroy();
    this.signature = signature;
    this.plot = createChart(
      {
        width: this.width,
        height: this.height,
        scales: { x: { time: false }, y: { auto: true, range: (_u, min, max) => readableRange(min, max, 'auto', this.floor) } },
        axes: [xAxis('wave period [s]'), valueAxis({ unit: this.unit })],
        legend: { live: false, markers: { dash: (u, i) => (u.series[i]?.dash ? 'dashed' : 'solid') } },
        cursor: { show: false },
        series: [
          { label: 'T [s]' },
          ...curves.map((c) => ({
            label: c.label,
            stroke: c.color,
            width: c.dashed ? 1.2 : 1.8,
            dash: c.dashed ? [6, 4] : undefined,
            spanGaps: true,
            points: { show: false },
          })),
        ],
      },
      joined,
      this.body,
    );
  }

  /** Chart title (for tests). */
  get name(): string {
    return this.title;
  }
}
