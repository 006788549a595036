/**
 * The five result charts of the hull-to-motions page for one DOF and one heading, against wave period: added mass
 * A_ii, radiation damping B_ii, exciting force |X_i|, RAO amplitude and RAO phase, the RAOs side by side with the
 * closed form of the same ship (Jensen et al. 2004: heave, roll and pitch only) where the case has a ship spec;
 * one curve per body when the page solves several.
 */
import { cabs, carg, type HydroDatabase, type RaoTable, type TransferFunction } from 'vessel-hydro';
import { RaoChart, type ChartCurve } from '../imported/raoChart.js';

/** DOF names in CONVENTIONS.md order. */
export const DOFS = ['surge', 'sway', 'heave', 'roll', 'pitch', 'yaw'] as const;

const BEM = '#1f5fbf';
const JENSEN = '#c62828';
/** Colours of the second, third … body's curves. */
const OTHER_BODIES = ['#2e7d32', '#ef6c00', '#6a1b9a', '#00838f'];

/** Units per DOF: translations, rotations. */
function units(dof: number): { a: string; b: string; x: string; rao: string; scale: number } {
  return dof >= 3
    ? { a: 'kg·m²', b: 'kg·m²/s', x: 'N·m/m', rao: 'deg/m', scale: 180 / Math.PI }
    : { a: 'kg', b: 'kg/s', x: 'N/m', rao: 'm/m', scale: 1 };
}

/** One body's curves (DOF `dof` of that body). */
export interface BodyCurves {
  name: string;
  addedMass: number[];
  damping: number[];
  excitation: number[];
  raoAmplitude: number[];
  raoPhaseDeg: number[];
}

/** What the charts show (plain numbers, also for the page hook): the first body's curves, and every body's. */
export interface ChartData {
  periods: number[];
  addedMass: number[];
  damping: number[];
  excitation: number[];
  raoAmplitude: number[];
  raoPhaseDeg: number[];
  /** Every body's curves (the first is the fields above), in the database's body order. */
  bodies: BodyCurves[];
  /** Closed-form RAO on the same periods, or null when the case has no ship spec or the DOF is not heave/roll/pitch. */
  jensenAmplitude: number[] | null;
  jensenPhaseDeg: number[] | null;
}

/** Curves of DOF `dof` of body `body` at heading index `ih`. */
function bodyCurves(db: HydroDatabase, raos: RaoTable, ih: number, dof: number, body: number, x: Float64Array): BodyCurves {
  const k = 6 * body + dof;
  const scale = units(dof).scale;
  const out: BodyCurves = { name: db.bodies[body]!.name, addedMass: [], damping: [], excitation: [], raoAmplitude: [], raoPhaseDeg: [] };
  for (let ip = 0; ip < db.periods.length; ip++) {
    out.addedMass.push(db.addedMassEntry(ip, k, k));
    out.damping.push(db.dampingEntry(ip, k, k));
    db.excitationInto(ip, ih, x);
    out.excitation.push(Math.hypot(x[2 * k]!, x[2 * k + 1]!));
    const r = raos.value(ip, ih, k);
    out.raoAmplitude.push(cabs(r) * scale);
    out.raoPhaseDeg.push((carg(r) * 180) / Math.PI);
  }
  return out;
}

/** Curves of DOF `dof` (0–5) of every body at heading index `ih` of `db` / `raos`, and the closed form `jensen` (of the first body) when given. */
export function chartData(db: HydroDatabase, raos: RaoTable, ih: number, dof: number, jensen: TransferFunction | null): ChartData {
  const scale = units(dof).scale;
  const x = new Float64Array(2 * db.dofCount);
  const bodies = db.bodies.map((_, b) => bodyCurves(db, raos, ih, dof, b, x));
  const first = bodies[0]!;
  const out: ChartData = { periods: Array.from(db.periods), addedMass: first.addedMass, damping: first.damping, excitation: first.excitation, raoAmplitude: first.raoAmplitude, raoPhaseDeg: first.raoPhaseDeg, bodies, jensenAmplitude: null, jensenPhaseDeg: null };
  if (jensen !== null && dof >= 2 && dof <= 4) {
    const heading = db.headings[ih]!;
    out.jensenAmplitude = [];
    out.jensenPhaseDeg = [];
    for (let ip = 0; ip < db.periods.length; ip++) {
      const j = jensen(db.omegas[ip]!, heading, dof);
      out.jensenAmplitude.push(cabs(j) * scale);
      out.jensenPhaseDeg.push((carg(j) * 180) / Math.PI);
    }
  }
  return out;
}

const SUPERSCRIPT: Record<string, string> = { '-': '⁻', '0': '⁰', '1': '¹', '2': '²', '3': '³', '4': '⁴', '5': '⁵', '6': '⁶', '7': '⁷', '8': '⁸', '9': '⁹' };

/** Power of 1000 that keeps the largest |value| of `values` below 1000 (0 for an all-zero series). */
function exponentOf(values: readonly number[]): number {
  const max = Math.max(0, ...values.map(Math.abs).filter(Number.isFinite));
  return max > 0 ? 3 * Math.floor(Math.log10(max) / 3) : 0;
}

/** `unit` with a power-of-ten factor, e.g. `10⁶ kg`. */
function scaledUnit(unit: string, exponent: number): string {
  return exponent === 0 ? unit : `10${String(exponent).replace(/./g, (c) => SUPERSCRIPT[c] ?? c)} ${unit}`;
}

/** The five charts. */
export class ResultCharts {
  readonly element = document.createElement('div');
  private readonly charts: RaoChart[] = [];
  private signature = '';

  constructor() {
    this.element.dataset.testid = 'result-charts';
    this.element.className = 'vh-htm-charts';
  }

  /**
   * Shows `data` for DOF `dof`. Coefficients are drawn in powers of 10³ of their SI unit (the axis says which);
   * the charts are rebuilt when the DOF or a power changes.
   */
  show(data: ChartData, dof: number): void {
    const u = units(dof);
    const all = (pick: (b: BodyCurves) => number[]): number[] => data.bodies.flatMap(pick);
    const e = [exponentOf(all((b) => b.addedMass)), exponentOf(all((b) => b.damping)), exponentOf(all((b) => b.excitation))] as const;
    const signature = `${dof}|${e.join(',')}|${data.bodies.length}`;
    if (signature !== this.signature) {
      this.signature = signature;
      const name = DOFS[dof]!;
      const ij = `${dof + 1}${dof + 1}`;
      for (const c of this.charts) c.element.remove();
      this.charts.length = 0;
      // Shown RAOs first (beside the closed form), then the coefficients; kept in this.charts in the order
      // added mass, damping, exciting force, RAO amplitude, RAO phase.
      this.charts.push(
        new RaoChart(`Added mass A${ij}(T), ${name}`, scaledUnit(u.a, e[0]), 420, 130),
        new RaoChart(`Radiation damping B${ij}(T), ${name}`, scaledUnit(u.b, e[1]), 420, 130),
        new RaoChart(`Exciting force |X${dof + 1}|(T), ${name}`, scaledUnit(u.x, e[2]), 420, 130),
        new RaoChart(`RAO amplitude, ${name}`, u.rao, 420, 130),
        new RaoChart(`RAO phase, ${name}`, 'deg', 420, 130),
      );
      this.charts.forEach((c, i) => {
        c.element.dataset.testid = `chart-${['added-mass', 'damping', 'excitation', 'rao-amplitude', 'rao-phase'][i]}`;
      });
      for (const i of [3, 4, 0, 1, 2]) this.element.appendChild(this.charts[i]!.element);
    }
    const x = data.periods;
    // One curve per body (the first in the page's blue, then OTHER_BODIES), named when there are several.
    const many = data.bodies.length > 1;
    const perBody = (pick: (b: BodyCurves) => number[], exponent = 0): ChartCurve[] => data.bodies.map((b, i) => {
      const y = pick(b);
      return { label: many ? `panel method, ${b.name}` : 'panel method', color: i === 0 ? BEM : OTHER_BODIES[(i - 1) % OTHER_BODIES.length]!, x, y: exponent === 0 ? y : y.map((v) => v / 10 ** exponent) };
    });
    const withJensen = (pick: (b: BodyCurves) => number[], j: number[] | null): ChartCurve[] => (j ? [...perBody(pick), { label: many ? `closed form (Jensen), ${data.bodies[0]!.name} alone` : 'closed form (Jensen)', color: JENSEN, dashed: true, x, y: j }] : perBody(pick));
    this.charts[0]!.setCurves(perBody((b) => b.addedMass, e[0]));
    this.charts[1]!.setCurves(perBody((b) => b.damping, e[1]));
    this.charts[2]!.setCurves(perBody((b) => b.excitation, e[2]));
    this.charts[3]!.setCurves(withJensen((b) => b.raoAmplitude, data.jensenAmplitude));
    this.charts[4]!.setCurves(withJensen((b) => b.raoPhaseDeg, data.jensenPhaseDeg));
  }
}
