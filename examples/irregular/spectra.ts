/**
 * Panel of the wave spectrum S_ζ(ω) and the heave, roll and pitch response spectra of body 0 (uPlot, two
 * axes: m²·s and deg²·s), for the sea state the page animates.
 */
import type uPlot from 'uplot';
import { createChart, readableRange, valueAxis, xAxis } from '../shared/axes.js';
import { dofChannels, logFrequencies, responseSpectra, type SeaState, type TransferFunction } from 'vessel-hydro';
import { createPanel, type Panel } from '../shared/panels.js';

const DEG = Math.PI / 180;

function plotOptions(): uPlot.Options {
  const line = (label: string, stroke: string, width: number, scale: string): uPlot.Series => ({ label, stroke, width, scale, points: { show: false } });
  return {
    width: 420,
    height: 190,
    scales: {
      x: { time: false },
      m: { auto: true, range: (_u, _min, max) => readableRange(0, max, 'positive') },
      d: { auto: true, range: (_u, _min, max) => readableRange(0, max, 'positive') },
    },
    axes: [xAxis('ω [rad/s]'), valueAxis({ scale: 'm', unit: 'm²·s' }), valueAxis({ scale: 'd', unit: 'deg²·s', side: 1, grid: false })],
    legend: { live: false },
    cursor: { show: false },
    series: [
      { label: 'ω' },
      line('S_ζ [m²s]', '#1f5fbf', 2, 'm'),
      line('heave [m²s]', '#2e7d32', 1.5, 'm'),
      line('roll [deg²s]', '#c62828', 1.5, 'd'),
      line('pitch [deg²s]', '#ef6c00', 1.5, 'd'),
    ],
  };
}

/** Wave and response spectra of body 0. */
export class SpectraPanel {
  /** The panel (append `panel.root` to the page). */
  readonly panel: Panel = createPanel('Wave and response spectra (body 0)');
  private plot: uPlot | undefined;

  /** Plots S_ζ and |ξ|²S of heave, roll and pitch over 0.15–2.5 rad/s (within the spectrum's range). */
  show(transfer: TransferFunction, dofCount: number, seaState: SeaState): void {
    const { spectrum } = seaState;
    const omega = logFrequencies(Math.max(0.15, spectrum.omegaMin), Math.min(2.5, spectrum.omegaMax), 240);
    const r = responseSpectra(transfer, seaState, dofChannels(dofCount).slice(2, 5), { dofCount, omega });
    const deg2 = 1 / (DEG * DEG);
    const data: uPlot.AlignedData = [
      Array.from(omega),
      Array.from(omega, (w) => spectrum.density(w)),
      Array.from(r[0]!.density),
      Array.from(r[1]!.density, (v) => v * deg2),
      Array.from(r[2]!.density, (v) => v * deg2),
    ];
    if (this.plot) this.plot.setData(data);
    else this.plot = createChart(plotOptions(), data, this.panel.body);
  }
}
