/**
 * Comparison and alarms of the twin page: per motion channel the measured standard deviation and largest value
 * over the window, the standard deviation the model predicts in the estimated sea (`responseStatistics`, the same
 * spectral statistics as the irregular-sea page) and their ratio; threshold alarms on roll and on line tensions by
 * the library's `evaluateAlarms` (measured maximum, most probable 3-hour maximum and exceedance probability from the
 * window's spectral moments), a discrepancy alarm when measured and modelled RMS differ by more than the allowed
 * ratio, and a data alarm when the source is lost. Statistics use the window's last gap-free segment only.
 */
import { dofChannel, evaluateAlarms, jonswapSpectrum, responseStatistics, type AlarmLimit, type MeasurementRecord, type SeaStateEstimate, type TransferFunction } from 'vessel-hydro';
import { createPanel, createTable, type Panel } from '../shared/panels.js';
import { formatNumber } from '../shared/format.js';

const DEG = Math.PI / 180;

/** Limits of the alarms (GUI units). */
export interface AlarmLimits {
  rollLimitDeg: number;
  tensionLimitKN: number;
  /** Allowed ratio of measured to modelled RMS (and its inverse). */
  rmsRatioLimit: number;
}

/** One row of the comparison. */
export interface ComparisonRow {
  channel: string;
  unit: string;
  measuredRms: number;
  modelRms: number;
  ratio: number;
  max: number;
}

/** One active alarm. */
export interface Alarm {
  level: 'alarm' | 'warning';
  text: string;
}

function rmsAndMax(values: Float64Array): { rms: number; max: number } {
  let mean = 0;
  for (const v of values) mean += v / values.length;
  let sum = 0;
  let max = 0;
  for (const v of values) {
    sum += (v - mean) ** 2;
    max = Math.max(max, Math.abs(v));
  }
  return { rms: Math.sqrt(sum / values.length), max };
}

/** The comparison table and the alarm list. */
export class AlarmsPanel {
  readonly panel: Panel = createPanel('Model vs measured, alarms');
  private readonly tableBox = document.createElement('div');
  private readonly list = document.createElement('ul');
  rows: ComparisonRow[] = [];
  alarms: Alarm[] = [];

  constructor() {
    this.list.dataset.testid = 'twin-alarms';
    this.list.style.margin = '4px 0 0 0';
    this.list.style.paddingLeft = '18px';
    this.panel.body.append(this.tableBox, this.list);
    this.render();
  }

  /**
   * Compares the window with the model in the estimated sea and raises the alarms. `lost` is a message when the
   * source is lost (the data alarm).
   */
  update(window: MeasurementRecord | undefined, estimate: SeaStateEstimate | undefined, transfer: TransferFunction, limits: AlarmLimits, lost?: string): void {
    this.rows = [];
    this.alarms = [];
    if (lost) this.alarms.push({ level: 'alarm', text: lost });
    const segment = window && window.segments.length > 0 ? window.segments[window.segments.length - 1]! : undefined;
    if (window && segment && segment.end - segment.start >= 16 && window.bodies.length > 0) {
      const part = window.slice(segment.start, segment.end);
      const body = part.bodies[0]!;
      const model = estimate
        ? responseStatistics(transfer, { spectrum: jonswapSpectrum({ hs: estimate.hs, tp: estimate.tp, gamma: estimate.gamma }), heading: estimate.heading }, [dofChannel(2, 6), dofChannel(3, 6), dofChannel(4, 6)])
        : undefined;
      ([['heave', 2, 'm', 1], ['roll', 3, 'deg', 1 / DEG], ['pitch', 4, 'deg', 1 / DEG]] as const).forEach(([name, dof, unit, scale], k) => {
        const values = body.pose[dof];
        if (!values) return;
        const { rms, max } = rmsAndMax(values);
        const modelRms = model ? model[k]!.rms * scale : NaN;
        const row = { channel: name, unit, measuredRms: rms * scale, modelRms, ratio: (rms * scale) / modelRms, max: max * scale };
        this.rows.push(row);
        if (Number.isFinite(row.ratio) && (row.ratio > limits.rmsRatioLimit || row.ratio < 1 / limits.rmsRatioLimit)) {
          this.alarms.push({ level: 'warning', text: `Model and measurement disagree on ${name}: RMS ratio ${row.ratio.toFixed(2)} (allowed ${(1 / limits.rmsRatioLimit).toFixed(2)}–${limits.rmsRatioLimit.toFixed(2)}).` });
        }
      });
      // Threshold alarms (roll in degrees, tensions in kN, so the limits read as set).
      const channels: Record<string, Float64Array> = {};
      const thresholds: AlarmLimit[] = [];
      if (body.pose[3]) {
        channels.roll = body.pose[3].map((v) => v / DEG);
        thresholds.push({ channel: 'roll', limit: limits.rollLimitDeg });
      }
      for (const t of part.tensions) {
        channels[t.channel.name] = t.values.map((v) => v / 1e3);
        thresholds.push({ channel: t.channel.name, limit: limits.tensionLimitKN, kind: 'upper' });
      }
      try {
        for (const a of evaluateAlarms({ time: part.time, channels }, thresholds)) {
          if (a.level === 'ok') continue;
          const unit = a.channel === 'roll' ? '°' : ' kN';
          this.alarms.push({
            level: a.level,
            text: `${a.channel}: measured max ${a.measuredMax.toFixed(1)}${unit}, 3-h most probable max ${a.predictedMax.toFixed(1)}${unit}, limit ${a.limit}${unit} (P exceed in 3 h ${(100 * a.exceedanceProbability).toFixed(0)} %).`,
          });
        }
      } catch (e) {
        this.alarms.push({ level: 'warning', text: `Alarms not evaluated: ${e instanceof Error ? e.message : String(e)}` });
      }
    }
    this.render();
  }

  private render(): void {
    const f = (x: number, d = 3): string => (Number.isFinite(x) ? formatNumber(x, d) : '–');
    const table = createTable(
      ['channel', 'measured RMS', 'model RMS', 'ratio', 'max |x|'],
      this.rows.map((r) => [`${r.channel} [${r.unit}]`, f(r.measuredRms), f(r.modelRms), f(r.ratio), f(r.max)]),
      'twin-comparison',
    );
    this.tableBox.replaceChildren(table);
    const items = this.alarms.length > 0 ? this.alarms : [{ level: 'ok' as const, text: 'No alarm.' }];
    this.list.replaceChildren(...items.map((a) => {
      const li = document.createElement('li');
      li.textContent = a.text;
      li.dataset.level = a.level;
      li.style.color = a.level === 'alarm' ? '#b00020' : a.level === 'warning' ? '#a05a00' : '#2e7d32';
      return li;
    }));
  }
}
