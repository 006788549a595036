/**
 * The "Bodies" panel of the hull-to-motions page: per body its mass properties (mass, centre of gravity, radii of
 * gyration, with units; an assumption said as such), its position (extra bodies), its external stiffness and
 * damping (diagonal, or a full 6×6), the hydrostatics of its mesh (∇, A_wp, centre of buoyancy, C33/C44/C55,
 * GM_T, GM_L) and the warnings of the floating-condition check, loud. DOM by `textContent` only (the site's CSP).
 */
import type { FloatingCheck } from 'vessel-hydro';
import { createPanel, type Panel } from '../shared/panels.js';
import { DOFS } from './charts.js';
import { massIsDefault, parseMatrix, roundOff, zeroMatrix, type PageBody } from './bodies.js';

/** What the page does when the user edits a body. */
export interface BodiesPanelEvents {
  /** Mass properties or external matrices of body `index` changed (in place). */
  changed(index: number): void;
  /** Body `index` (not the first) is to be moved to (x, y) [m]. */
  moved(index: number, offset: [number, number]): void;
  /** Body `index` (not the first) is to be removed. */
  removed(index: number): void;
}

const STIFFNESS_UNITS = ['N/m', 'N/m', 'N/m', 'N·m/rad', 'N·m/rad', 'N·m/rad'];
const DAMPING_UNITS = ['N·s/m', 'N·s/m', 'N·s/m', 'N·m·s/rad', 'N·m·s/rad', 'N·m·s/rad'];

/** `x` with `digits` significant digits (default 4; exponent form from 10⁶ and below 10⁻³). */
export function formatNumber(x: number, digits = 4): string {
  const a = Math.abs(x);
  if (!Number.isFinite(x)) return String(x);
  return a !== 0 && (a >= 1e6 || a < 1e-3) ? x.toExponential(digits - 1) : String(Number(x.toPrecision(digits)));
}

/** Significant digits an input shows: enough that reading it back changes a value by at most 10⁻⁶ of itself. */
const INPUT_DIGITS = 7;

function el<K extends keyof HTMLElementTagNameMap>(tag: K, text?: string, className?: string): HTMLElementTagNameMap[K] {
  const e = document.createElement(tag);
  if (text !== undefined) e.textContent = text;
  if (className) e.className = className;
  return e;
}

/** A labelled number input in a grid row: label, input, unit. */
function numberField(grid: HTMLElement, label: string, unit: string, value: number, testid: string, onValue: (v: number) => boolean): HTMLInputElement {
  const input = el('input');
  input.type = 'text';
  input.inputMode = 'decimal';
  input.value = formatNumber(value, INPUT_DIGITS);
  input.dataset.testid = testid;
  input.setAttribute('aria-label', `${label} [${unit}]`);
  input.addEventListener('change', () => {
    const v = Number(input.value.trim());
    const ok = input.value.trim() !== '' && Number.isFinite(v) && onValue(v);
    input.classList.toggle('vh-invalid', !ok);
    input.title = ok ? '' : `${label}: enter a number in ${unit}`;
  });
  grid.append(el('span', label), input, el('span', unit, 'vh-htm-unit'));
  return input;
}

/** One body's card. */
class BodyCard {
  readonly root = el('div', undefined, 'vh-htm-body');
  private readonly info = el('div');
  private readonly warnings = el('div');
  private readonly defaultsNote = el('div', undefined, 'vh-htm-note');
  /** Each input with the value it shows, to show the body's values again after a reset or a full matrix. */
  private readonly fields: [HTMLInputElement, () => number][] = [];

  constructor(private readonly body: PageBody, index: number, events: BodiesPanelEvents) {
    const id = `body-${index}`;
    this.root.dataset.testid = id;
    const head = el('div', `Body ${index + 1}: ${body.name}`, 'vh-panel-title');
    this.root.appendChild(head);
    if (index > 0) {
      const remove = el('button', 'Remove');
      remove.type = 'button';
      remove.dataset.testid = `${id}-remove`;
      remove.addEventListener('click', () => events.removed(index));
      head.append(' ', remove);
    }
    this.root.appendChild(this.defaultsNote);
    const grid = el('div', undefined, 'vh-htm-grid');
    const m = body.mass;
    const changed = (): boolean => {
      events.changed(index);
      return true;
    };
    // The handlers read body.mass at call time: a reset replaces the object.
    this.field(numberField(grid, 'Mass', 't', m.mass / 1e3, `${id}-mass`, (v) => v > 0 && ((body.mass.mass = v * 1e3), changed())), () => body.mass.mass / 1e3);
    ['x', 'y', 'z'].forEach((axis, i) => this.field(numberField(grid, `CoG ${axis}`, 'm', m.cog[i]!, `${id}-cog-${axis}`, (v) => ((body.mass.cog[i] = v), changed())), () => body.mass.cog[i]!));
    ['xx', 'yy', 'zz'].forEach((axis, i) => this.field(numberField(grid, `k_${axis}`, 'm', m.radii[i]!, `${id}-k${axis}`, (v) => v >= 0 && ((body.mass.radii[i] = v), changed())), () => body.mass.radii[i]!));
    if (index > 0) {
      ['x', 'y'].forEach((axis, i) => numberField(grid, `Position ${axis}`, 'm', body.offset[i]!, `${id}-offset-${axis}`, (v) => {
        const next: [number, number] = [body.offset[0], body.offset[1]];
        next[i] = v;
        events.moved(index, next);
        return true;
      }));
    }
    const reset = el('button', body.assumed ? 'Reset to the assumed values' : 'Reset to the spec\'s values');
    reset.type = 'button';
    reset.dataset.testid = `${id}-reset`;
    reset.addEventListener('click', () => {
      body.mass = { mass: body.defaults.mass, cog: [...body.defaults.cog], radii: [...body.defaults.radii] };
      this.syncInputs();
      events.changed(index);
    });
    this.root.append(el('div', 'Mass properties (centre of gravity in the mesh file\'s frame, z = 0 the waterplane; radii about the CoG):', 'vh-htm-note'), grid, reset);
    this.root.appendChild(this.externalInputs(id, index, events));
    this.warnings.dataset.testid = `${id}-warnings`;
    this.info.dataset.testid = `${id}-hydrostatics`;
    this.root.append(this.warnings, this.info);
  }

  private externalInputs(id: string, index: number, events: BodiesPanelEvents): HTMLElement {
    const box = el('details');
    box.appendChild(el('summary', 'External stiffness and damping (mooring, viscous), about the rotation centre'));
    const diagonal = (kind: 'stiffness' | 'damping', unitsOf: readonly string[]): HTMLElement => {
      const grid = el('div', undefined, 'vh-htm-grid');
      DOFS.forEach((dof, i) => this.field(numberField(grid, `${kind === 'stiffness' ? 'C' : 'B'} ${dof}`, unitsOf[i]!, this.body.external[kind][i]![i]!, `${id}-${kind}-${dof}`, (v) => {
        this.body.external[kind][i]![i] = v;
        events.changed(index);
        return true;
      }), () => this.body.external[kind][i]![i]!));
      return grid;
    };
    const full = (kind: 'stiffness' | 'damping'): HTMLElement => {
      const area = el('textarea');
      area.rows = 6;
      area.cols = 40;
      area.dataset.testid = `${id}-${kind}-matrix`;
      area.placeholder = 'six rows of six numbers (SI); empty = the diagonal above';
      const message = el('div', undefined, 'vh-message');
      area.addEventListener('change', () => {
        try {
          const matrix = area.value.trim() === '' ? zeroMatrix() : parseMatrix(area.value, `external ${kind}`);
          this.body.external[kind] = matrix;
          message.textContent = area.value.trim() === '' ? 'Cleared: zero.' : 'Full matrix in use; the diagonal fields above show and edit its diagonal.';
          message.className = 'vh-message vh-ok';
          this.syncInputs();
          events.changed(index);
        } catch (e) {
          message.textContent = e instanceof Error ? e.message : String(e);
          message.className = 'vh-message vh-error';
        }
      });
      const wrap = el('div');
      wrap.append(el('div', `Full 6×6 external ${kind}, rows surge … yaw:`), area, message);
      return wrap;
    };
    box.append(el('div', 'Stiffness Cᴱ (diagonal):'), diagonal('stiffness', STIFFNESS_UNITS), el('div', 'Damping Bᴱ (diagonal; the roll damping % of the controls is added):'), diagonal('damping', DAMPING_UNITS), full('stiffness'), full('damping'));
    return box;
  }

  private field(input: HTMLInputElement, value: () => number): void {
    this.fields.push([input, value]);
  }

  private syncInputs(): void {
    for (const [input, value] of this.fields) {
      input.value = formatNumber(value(), INPUT_DIGITS);
      input.classList.remove('vh-invalid');
    }
  }

  /** Shows the check of the body's current mass properties. */
  update(check: FloatingCheck): void {
    const h = check.hydrostatics;
    const scale = Math.abs(h.centerOfBuoyancy[2]) + Math.sqrt(h.waterplaneArea);
    const [xb, yb, zb] = h.centerOfBuoyancy.map((c) => roundOff(c, scale)) as [number, number, number];
    const rows: [string, string][] = [
      ['∇', `${formatNumber(h.volume)} m³ (ρ∇ = ${formatNumber(check.displacedMass / 1e3)} t, m/ρ∇ = ${check.massRatio.toFixed(3)})`],
      ['A_wp', `${formatNumber(h.waterplaneArea)} m²`],
      ['B (x, y, z)', `${formatNumber(xb)}, ${formatNumber(yb)}, ${formatNumber(zb)} m`],
      ['C33', `${formatNumber(check.c33)} N/m`],
      ['C44, C55', `${formatNumber(check.c44)}, ${formatNumber(check.c55)} N·m/rad`],
      ['GM_T, GM_L', `${formatNumber(check.gmt)}, ${formatNumber(check.gml)} m`],
    ];
    const table = el('table', undefined, 'vh-htm-hydro');
    for (const [k, v] of rows) {
      const tr = table.insertRow();
      tr.insertCell().textContent = k;
      tr.insertCell().textContent = v;
    }
    this.info.replaceChildren(el('div', 'Hydrostatics of the mesh (C with weight and external stiffness, about the rotation centre):', 'vh-htm-note'), table);
    this.warnings.replaceChildren(...check.warnings.map((w) => {
      const d = el('div', w.message, 'vh-htm-warning');
      d.dataset.code = w.code;
      d.setAttribute('role', 'alert');
      return d;
    }));
    const assumed = this.body.assumed !== null && massIsDefault(this.body);
    this.defaultsNote.textContent = assumed ? `Assumed: ${this.body.assumed}.` : massIsDefault(this.body) ? 'Mass properties of the ship spec.' : 'Mass properties as entered.';
    this.defaultsNote.className = assumed ? 'vh-htm-note vh-htm-assumed' : 'vh-htm-note';
  }
}

/** The panel with one card per body. */
export class BodiesPanel {
  readonly panel: Panel = createPanel('Bodies: mass properties, hydrostatics, floating condition');
  private cards: BodyCard[] = [];

  constructor(private readonly events: BodiesPanelEvents) {
    this.panel.root.dataset.testid = 'bodies';
  }

  /** Rebuilds the cards for `bodies` (after a body was added, moved, removed or remeshed). */
  render(bodies: readonly PageBody[]): void {
    this.cards = bodies.map((b, i) => new BodyCard(b, i, this.events));
    this.panel.body.replaceChildren(...this.cards.map((c) => c.root));
  }

  /** Shows each body's check (same order as {@link render}'s bodies). */
  update(checks: readonly FloatingCheck[]): void {
    checks.forEach((c, i) => this.cards[i]?.update(c));
  }
}
