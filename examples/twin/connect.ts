/**
 * The source panel of the twin page: a WebSocket URL with Connect / Disconnect, a CSV upload, a button for the
 * bundled recording, the units of header cells without one, the source's state and counters, and the latest messages (errors, data defects, states) as
 * text. A refused file or header shows its message here and the twin keeps its last good state.
 */
import { checkUpload, createUpload, type Upload } from '../shared/upload.js';
import { createPanel, type Panel } from '../shared/panels.js';
import type { DefaultUnits } from 'vessel-hydro';
import type { TwinSource } from './source.js';

const SHOWN_MESSAGES = 8;
const ACCEPT = ['.csv', '.txt'];

/** What the panel asks the page to do. */
export interface ConnectActions {
  connect(url: string): void;
  disconnect(): void;
  loadBundled(): void;
  loadCsv(text: string, fileName: string): string;
  /** The units chosen for header cells without one changed. */
  unitsChanged(): void;
}

/** Choices of the units selector for header cells without a unit (motion-sensor logs: `t,heave,roll,pitch`). */
const UNIT_CHOICES = { time: ['s', 'ms'], length: ['m', 'cm', 'mm', 'ft'], angle: ['deg', 'rad'] } as const;

/** The source panel. */
export class ConnectPanel {
  readonly panel: Panel = createPanel('Measurements: WebSocket or CSV');
  readonly url = document.createElement('input');
  readonly upload: Upload;
  private readonly state = document.createElement('div');
  private readonly messages = document.createElement('ul');
  private readonly unitSelects: Record<keyof typeof UNIT_CHOICES, HTMLSelectElement>;

  constructor(private readonly source: TwinSource, actions: ConnectActions, defaultUrl: string) {
    const row = document.createElement('div');
    row.style.display = 'flex';
    row.style.gap = '4px';
    this.url.type = 'text';
    this.url.value = defaultUrl;
    this.url.size = 26;
    this.url.dataset.testid = 'twin-url';
    this.url.setAttribute('aria-label', 'WebSocket URL');
    const connect = button('Connect', 'twin-connect', () => actions.connect(this.url.value.trim()));
    const disconnect = button('Disconnect', 'twin-disconnect', () => actions.disconnect());
    row.append(this.url, connect, disconnect);
    this.upload = createUpload({ label: 'Open or drop a recording (.csv)', accept: ACCEPT, onFile: (text, name) => actions.loadCsv(text, name), testId: 'twin-upload' });
    const bundled = button('Bundled recording', 'twin-bundled', () => actions.loadBundled());
    const hint = document.createElement('div');
    hint.className = 'vh-note';
    hint.textContent = 'Replay a file as a live ship: npm run twin:replay -- data/twin/psv-recording.csv --speed 10';
    this.state.dataset.testid = 'twin-source-state';
    this.messages.dataset.testid = 'twin-messages';
    this.messages.style.margin = '4px 0 0 0';
    this.messages.style.paddingLeft = '18px';
    this.messages.style.maxHeight = '9em';
    this.messages.style.overflowY = 'auto';
    this.messages.style.fontSize = '11px';
    const uploadRow = document.createElement('div');
    uploadRow.style.display = 'flex';
    uploadRow.style.gap = '6px';
    uploadRow.style.alignItems = 'center';
    uploadRow.append(this.upload.element, bundled);
    const unitsRow = document.createElement('div');
    unitsRow.className = 'vh-note';
    unitsRow.dataset.testid = 'twin-units';
    unitsRow.append('Columns without units (e.g. t,heave,roll,pitch):');
    this.unitSelects = { time: unitSelect('time', actions), length: unitSelect('length', actions), angle: unitSelect('angle', actions) };
    for (const [quantity, select] of Object.entries(this.unitSelects)) {
      const label = document.createElement('label');
      label.style.marginLeft = '6px';
      label.append(`${quantity} `, select);
      unitsRow.append(label);
    }
    this.panel.body.append(row, uploadRow, unitsRow, hint, this.state, this.messages);
    // A CSV dropped anywhere on the page is read like an upload (same checks, same messages).
    document.addEventListener('dragover', (event) => event.preventDefault());
    document.addEventListener('drop', (event) => {
      event.preventDefault();
      const file = event.dataTransfer?.files[0];
      if (!file) return;
      const problem = checkUpload(file, ACCEPT);
      if (problem) {
        this.upload.showError(problem);
        return;
      }
      void file.text().then((text) => this.upload.showMessage(actions.loadCsv(text, file.name))).catch((e: unknown) => this.upload.showError(e instanceof Error ? e.message : String(e)));
    });
    this.update();
  }

  /** The units chosen for header cells without one. */
  units(): DefaultUnits {
    return { time: this.unitSelects.time.value, length: this.unitSelects.length.value, angle: this.unitSelects.angle.value };
  }

  /** Redraws the state line and the latest messages. */
  update(): void {
    const s = this.source;
    const counts = s.stream?.counts;
    this.state.textContent = s.mode === 'stream' || s.stream
      ? `Stream ${s.state}: ${counts?.samples ?? 0} samples, ${counts?.dropped ?? 0} dropped, ${counts?.gaps ?? 0} gaps${s.mode === 'file' ? ` (showing ${s.label} until the first sample)` : ''}.`
      : `Recording ${s.label}.`;
    const latest = s.messages.slice(-SHOWN_MESSAGES);
    this.messages.replaceChildren(...latest.map((m) => {
      const li = document.createElement('li');
      li.textContent = m.text;
      li.dataset.level = m.level;
      li.style.color = m.level === 'error' ? '#b00020' : m.level === 'warning' ? '#a05a00' : '#333';
      return li;
    }));
    this.messages.scrollTop = this.messages.scrollHeight;
  }
}

function unitSelect(quantity: keyof typeof UNIT_CHOICES, actions: ConnectActions): HTMLSelectElement {
  const select = document.createElement('select');
  select.dataset.testid = `twin-unit-${quantity}`;
  select.setAttribute('aria-label', `unit of ${quantity} columns without a unit`);
  for (const unit of UNIT_CHOICES[quantity]) select.append(new Option(unit, unit));
  select.addEventListener('change', () => actions.unitsChanged());
  return select;
}

function button(text: string, testId: string, onClick: () => void): HTMLButtonElement {
  const b = document.createElement('button');
  b.type = 'button';
  b.textContent = text;
  b.dataset.testid = testId;
  b.addEventListener('click', onClick);
  return b;
}
