/**
 * The verification table of the BEM pages (seed paper Sect. 5.7): for every DOF of a body, the RAO |ξ| of the
 * table at the current wave, the expected amplitude RAO × A and the amplitude measured on the plotted curve
 * (half the peak-to-peak range over the last full wave period of recorded samples).
 */
import type { ProcessRecorder, RegularWaveResponse } from 'vessel-hydro';
import { DOF_NAMES } from './curves.js';

/** One row of the table, in plotted units (m or deg). */
export interface AmplitudeRow {
  dof: string;
  /** |ξ| per metre of wave amplitude: m/m or deg/m. */
  rao: number;
  /** RAO × A: m or deg. */
  expected: number;
  /** Measured on the recorded curve over the last period: m or deg; NaN until a full period is recorded. */
  measured: number;
}

/** Half the peak-to-peak range of channel `channel` over samples with time ≥ `since`. */
export function measuredAmplitude(process: ProcessRecorder, channel: number, since: number): number {
  let lo = Infinity;
  let hi = -Infinity;
  let count = 0;
  for (let i = 0; i < process.length; i++) {
    if (process.time(i) < since) continue;
    const v = process.value(channel, i);
    if (v < lo) lo = v;
    if (v > hi) hi = v;
    count++;
  }
  return count >= 8 ? 0.5 * (hi - lo) : Number.NaN;
}

/**
 * Rows for body `body` named `bodyName` in the recorder: the RAO × A of the model and the amplitude measured
 * since max(`changedAt`, now − T) once a whole period T has passed since the last change.
 */
export function amplitudeRows(model: RegularWaveResponse, process: ProcessRecorder, bodyName: string, body: number, changedAt: number): AmplitudeRow[] {
  const period = (2 * Math.PI) / model.omega;
  const now = process.length > 0 ? process.time(process.length - 1) : 0;
  const full = now - changedAt >= period;
  return DOF_NAMES.map((name, local) => {
    const dof = 6 * body + local;
    const scale = local >= 3 ? 180 / Math.PI : 1;
    const channel = process.channelIndex(`${bodyName}.${name}`);
    return {
      dof: name,
      rao: model.raoAmplitude(dof) * scale,
      expected: model.amplitude(dof) * scale,
      measured: full && channel >= 0 ? measuredAmplitude(process, channel, now - period) * scale : Number.NaN,
    };
  });
}

/** A table panel showing {@link AmplitudeRow}s; cells carry `data-testid="amp-<dof>-<column>"`. */
export class AmplitudePanel {
  readonly element: HTMLDivElement;
  private readonly cells = new Map<string, HTMLTableCellElement>();
  private readonly caption: HTMLDivElement;

  constructor(title: string, testPrefix = 'amp') {
    this.element = document.createElement('div');
    this.element.className = 'vh-panel';
    this.caption = document.createElement('div');
    this.caption.className = 'vh-panel-title';
    this.caption.textContent = title;
    const table = document.createElement('table');
    table.className = 'bem-table';
    const head = table.createTHead().insertRow();
    for (const h of ['DOF', 'RAO |ξ|', 'RAO × A', 'plotted']) {
      const th = document.createElement('th');
      th.textContent = h;
      head.appendChild(th);
    }
    const body = table.createTBody();
    for (const name of DOF_NAMES) {
      const row = body.insertRow();
      const unit = DOF_NAMES.indexOf(name) >= 3 ? 'deg' : 'm';
      const label = row.insertCell();
      label.textContent = `${name} [${unit}]`;
      for (const column of ['rao', 'expected', 'measured']) {
        const cell = row.insertCell();
        cell.dataset.testid = `${testPrefix}-${name}-${column}`;
        this.cells.set(`${name}-${column}`, cell);
      }
    }
    const note = document.createElement('p');
    note.className = 'bem-note';
    note.textContent = 'RAO per metre of wave (m/m, deg/m); "plotted" = half the peak-to-peak of the plotted curve over the last wave period.';
    this.element.append(this.caption, table, note);
  }

  /** Sets the title line. */
  setTitle(text: string): void {
    this.caption.textContent = text;
  }

  /** Writes the rows. */
  show(rows: readonly AmplitudeRow[]): void {
    for (const r of rows) {
      this.cells.get(`${r.dof}-rao`)!.textContent = format(r.rao);
      this.cells.get(`${r.dof}-expected`)!.textContent = format(r.expected);
      this.cells.get(`${r.dof}-measured`)!.textContent = Number.isFinite(r.measured) ? format(r.measured) : '…';
    }
  }
}

function format(x: number): string {
  if (x === 0) return '0';
  return Math.abs(x) >= 0.01 ? x.toFixed(3) : x.toExponential(2);
}
