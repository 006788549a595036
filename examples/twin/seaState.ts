/**
 * The estimated sea state panel of the twin page: Hs, Tp, γ, mean heading with their standard errors, a heading
 * dial (the ship seen from above, bow up, and the direction the waves travel to), the fitted frequency spectrum
 * (and the non-parametric one) in a uPlot chart, and a confidence line (fit residual, heading ambiguity).
 * Updated once per estimation window by the page.
 */
import type uPlot from 'uplot';
import { createChart, readableRange, valueAxis, xAxis } from '../shared/axes.js';
import type { SeaStateEstimate } from 'vessel-hydro';
import { createPanel, type Panel } from '../shared/panels.js';
import { downloadButton, toCsv, type DownloadFile } from '../shared/download.js';
import { plusMinus } from './format.js';

const DEG = Math.PI / 180;

/** A sea-state estimate with where it came from. */
export interface TwinEstimate {
  estimate: SeaStateEstimate;
  /** Window of the estimate [s]: first and last sample time. */
  from: number;
  to: number;
  /** Wall time the estimation took [ms]. */
  elapsedMs: number;
}

/** The panel; `show(e)` draws an estimate, `showStatus(text)` a line such as "waiting for data". */
export class SeaStatePanel {
  readonly panel: Panel = createPanel('Estimated sea state (from the motions)');
  private readonly values = document.createElement('div');
  private readonly status = document.createElement('div');
  private readonly dial = document.createElement('canvas');
  private readonly chartBox = document.createElement('div');
  private plot: uPlot | undefined;
  /** The estimates of the current source, oldest first (the downloads). */
  private readonly history: TwinEstimate[] = [];
  private source = '';

  constructor() {
    const row = document.createElement('div');
    row.style.display = 'flex';
    row.style.gap = '10px';
    row.style.alignItems = 'flex-start';
    this.values.dataset.testid = 'twin-estimate';
    this.values.style.fontVariantNumeric = 'tabular-nums';
    this.values.style.minWidth = '190px';
    this.values.style.whiteSpace = 'pre';
    this.dial.width = 120;
    this.dial.height = 120;
    this.dial.dataset.testid = 'twin-heading-dial';
    row.append(this.values, this.dial);
    this.status.className = 'vh-note';
    this.status.dataset.testid = 'twin-estimate-status';
    const exports = document.createElement('div');
    exports.className = 'vh-row';
    exports.append('Download the estimates:', downloadButton('CSV', 'twin-estimates-csv', () => this.file('csv')), downloadButton('JSON', 'twin-estimates-json', () => this.file('json')));
    this.panel.body.append(row, this.chartBox, this.status, exports);
    this.values.textContent = 'Hs –\nTp –\nheading –';
    this.drawDial(undefined);
  }

  /** A status line under the panel (e.g. waiting for enough data). */
  showStatus(text: string): void {
    this.status.textContent = text;
  }

  /** Forgets the estimates (a new source, named `source` in the downloads): dashes, an empty dial and spectrum, and `text` as status. */
  clear(text: string, source: string): void {
    this.history.length = 0;
    this.source = source;
    this.values.textContent = 'Hs –\nTp –\nheading –';
    this.drawDial(undefined);
    this.plot?.setData([[], [], []]);
    this.showStatus(text);
  }

  /** Shows an estimate (and keeps it for the downloads). */
  show(e: TwinEstimate): void {
    this.history.push(e);
    const s = e.estimate;
    const u = s.uncertainty;
    const headingDeg = s.heading / DEG;
    this.values.textContent = [
      `Hs       ${plusMinus(s.hs, u.hs)} m`,
      `Tp       ${plusMinus(s.tp, u.tp)} s`,
      `γ        ${plusMinus(s.gamma, u.gamma)}`,
      `heading  ${plusMinus(headingDeg, u.heading / DEG)}°`,
      `spread s ${s.spreading.toFixed(1)}`,
      ...(s.directional ? [`Bayes    Hs ${s.directional.hs.toFixed(2)} m, Tp ${s.directional.tp.toFixed(1)} s, ${(s.directional.heading / DEG).toFixed(0)}°`] : []),
    ].join('\n');
    const residual = s.diagnostics.relativeResidual;
    // channels estimateSeaState left out (a dead or stuck sensor, a spike, a wrong unit): said, not hidden
    const left = s.diagnostics.dropped.length > 0 ? ` Left out: ${s.diagnostics.dropped.map((d) => d.message).join('; ')}.` : '';
    const confidence = residual < 0.25 && !s.diagnostics.headingAmbiguous ? 'good' : residual < 0.5 ? 'fair' : 'poor';
    this.showStatus(`Window ${e.from.toFixed(0)}–${e.to.toFixed(0)} s (${((e.to - e.from) / 60).toFixed(1)} min), ${s.diagnostics.channels.join(' + ')}; fit residual ${(100 * residual).toFixed(0)} %: confidence ${confidence}${s.diagnostics.headingAmbiguous ? ', heading ambiguous (mirror fits as well)' : ''}.${left} ${e.elapsedMs.toFixed(0)} ms.`);
    this.drawDial(s.heading, u.heading);
    this.drawSpectrum(s);
  }

  /**
   * The estimates of the current source as a CSV or JSON file: window [s], Hs [m], Tp [s], γ, heading [deg],
   * spreading s, each with its standard error, the fit residual, at full precision (null before the first).
   */
  file(kind: 'csv' | 'json'): DownloadFile | null {
    if (this.history.length === 0) return null;
    const rows = this.history.map(({ estimate: s, from, to }) => ({
      from,
      to,
      hs: s.hs,
      hsSigma: s.uncertainty.hs,
      tp: s.tp,
      tpSigma: s.uncertainty.tp,
      gamma: s.gamma,
      gammaSigma: s.uncertainty.gamma,
      headingDeg: s.heading / DEG,
      headingSigmaDeg: s.uncertainty.heading / DEG,
      spreading: s.spreading,
      relativeResidual: s.diagnostics.relativeResidual,
      headingAmbiguous: s.diagnostics.headingAmbiguous,
    }));
    const base = `twin-estimates-${this.source.replace(/\.[^.]*$/, '').replace(/[^\w.-]+/g, '_') || 'source'}`;
    if (kind === 'json') return { name: `${base}.json`, type: 'application/json', text: `${JSON.stringify({ source: this.source, estimates: rows }, null, 1)}\n` };
    const header = ['from [s]', 'to [s]', 'Hs [m]', 'Hs sigma [m]', 'Tp [s]', 'Tp sigma [s]', 'gamma', 'gamma sigma', 'heading [deg]', 'heading sigma [deg]', 'spreading s', 'relative residual', 'heading ambiguous'];
    return { name: `${base}.csv`, type: 'text/csv', text: toCsv(header, rows.map((r) => [r.from, r.to, r.hs, r.hsSigma, r.tp, r.tpSigma, r.gamma, r.gammaSigma, r.headingDeg, r.headingSigmaDeg, r.spreading, r.relativeResidual, r.headingAmbiguous ? 'yes' : 'no'])) };
  }

  /** Ship from above, bow up; the arrow is the direction the waves travel to (β counterclockwise from the bow). */
  private drawDial(heading: number | undefined, sigma = 0): void {
    const c = this.dial.getContext('2d');
    if (!c) return;
    const w = this.dial.width;
    const r = w / 2 - 8;
    c.clearRect(0, 0, w, w);
    c.save();
    c.translate(w / 2, w / 2);
    c.strokeStyle = '#999';
    c.beginPath();
    c.arc(0, 0, r, 0, 2 * Math.PI);
    c.stroke();
    c.fillStyle = '#555';
    c.font = '10px sans-serif';
    c.textAlign = 'center';
    c.fillText('bow', 0, -r + 10);
    // Hull outline, bow up.
    c.fillStyle = '#c9c9c9';
    c.beginPath();
    c.moveTo(0, -26);
    c.quadraticCurveTo(9, -14, 9, 0);
    c.lineTo(9, 22);
    c.lineTo(-9, 22);
    c.lineTo(-9, 0);
    c.quadraticCurveTo(-9, -14, 0, -26);
    c.fill();
    if (heading !== undefined) {
      // Body x (bow) is up, body y (port) is left: β = 0 points up, β = 90° points left.
      const dir = (b: number): [number, number] => [-Math.sin(b), -Math.cos(b)];
      if (sigma > 0) {
        c.fillStyle = 'rgba(31, 95, 191, 0.18)';
        c.beginPath();
        c.moveTo(0, 0);
        for (let k = 0; k <= 20; k++) {
          const [x, y] = dir(heading - sigma + (2 * sigma * k) / 20);
          c.lineTo(r * x, r * y);
        }
        c.closePath();
        c.fill();
      }
      const [x, y] = dir(heading);
      c.strokeStyle = '#1f5fbf';
      c.fillStyle = '#1f5fbf';
      c.lineWidth = 3;
      c.beginPath();
      c.moveTo(-r * x * 0.85, -r * y * 0.85);
      c.lineTo(r * x * 0.8, r * y * 0.8);
      c.stroke();
      const a = Math.atan2(y, x);
      c.beginPath();
      c.moveTo(r * x * 0.95, r * y * 0.95);
      c.lineTo(r * x * 0.75 + 6 * Math.cos(a + Math.PI / 2), r * y * 0.75 + 6 * Math.sin(a + Math.PI / 2));
      c.lineTo(r * x * 0.75 - 6 * Math.cos(a + Math.PI / 2), r * y * 0.75 - 6 * Math.sin(a + Math.PI / 2));
      c.fill();
    }
    c.restore();
  }

  private drawSpectrum(s: SeaStateEstimate): void {
    const omega = Array.from(s.spectrum.omega);
    const fitted = Array.from(s.spectrum.density);
    let bayes: (number | null)[] = omega.map(() => null);
    const d = s.directional;
    if (d) {
      // The Bayesian cells on the fitted spectrum's ω grid (linear between cell centres; none outside).
      bayes = omega.map((w) => {
        const o = d.omega;
        if (w < o[0]! || w > o[o.length - 1]!) return null;
        let k = 0;
        while (k < o.length - 2 && o[k + 1]! < w) k++;
        const f = (w - o[k]!) / (o[k + 1]! - o[k]!);
        return d.frequencyDensity[k]! + f * (d.frequencyDensity[k + 1]! - d.frequencyDensity[k]!);
      });
    }
    const data: uPlot.AlignedData = [omega, fitted, bayes];
    if (!this.plot) {
      this.plot = createChart({
        width: 330,
        height: 170,
        scales: { x: { time: false }, y: { auto: true, range: (_u, _min, max) => readableRange(0, max, 'positive', 1e-6) } },
        axes: [xAxis('ω [rad/s]'), valueAxis({ unit: 'm²·s', quantity: 'S(ω)' })],
        legend: { live: false, markers: { dash: (u, i) => (u.series[i]?.dash ? 'dashed' : 'solid') } },
        cursor: { show: false },
        series: [
          { label: 'ω [rad/s]' },
          { label: 'JONSWAP fit [m²s]', stroke: '#1f5fbf', width: 2, points: { show: false } },
          { label: 'Bayesian [m²s]', stroke: '#ef6c00', width: 1.5, dash: [5, 3], points: { show: false } },
        ],
      }, data, this.chartBox);
    } else this.plot.setData(data);
  }
}
