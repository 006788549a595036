/**
 * The five result charts of the hull-to-motions page for one DOF and one heading, against wave period: added mass
 * A_ii, radiation damping B_ii, exciting force |X_i|, RAO amplitude and RAO phase, the RAOs side by side with the
 * closed form of the same ship (Jensen et al. 2004: heave, roll and pitch only) where the case has a ship spec.
 */
import { cabs, carg, type HydroDatabase, type RaoTable, type TransferFunction } from 'vessel-hydro';
import { RaoChart, type ChartCurve } from '../imported/raoChart.js';

/** DOF names in CONVENTIONS.md order. */
export const DOFS = ['surge', 'sway', 'heave', 'roll', 'pitch', 'yaw'] as const;

const BEM = '#1f5fbf';
const JENSEN = '#c62828';

/** Units per DOF: translations, rotations. */
function units(dof: number): { a: string; b: string; x: string; rao: string; scale: number } {
  return dof >= 3
    ? { a: 'kg·m²', b: 'kg·m²/s', x: 'N·m/m', rao: 'deg/m', scale: 180 / Math.PI }
    : { a: 'kg', b: 'kg/s', x: 'N/m', rao: 'm/m', scale: 1 };
}

/** What the charts show (plain numbers, also for the page hook). */
export interface ChartData {
  periods: number[];
  addedMass: number[];
  damping: number[];
  excitation: number[];
  raoAmplitude: number[];
  raoPhaseDeg: number[];
  /** Closed-form RAO on the same periods, or null when the case has no ship spec or the DOF is not heave/roll/pitch. */
  jensenAmplitude: number[] | null;
  jensenPhaseDeg: number[] | null;
}

/** Curves of DOF `dof` at heading index `ih` of `db` / `raos`, and the closed form `jensen` when given. */
export function chartData(db: HydroDatabase, raos: RaoTable, ih: number, dof: number, jensen: TransferFunction | null): ChartData {
  const n = db.dofCount;
  const scale = units(dof).scale;
  const periods = Array.from(db.periods);
  const out: ChartData = { periods, addedMass: [], damping: [], excitation: [], raoAmplitude: [], raoPhaseDeg: [], jensenAmplitude: null, jensenPhaseDeg: null };
  const heading = db.headings[ih]!;
  const withJensen = jensen !== null && dof >= 2 && dof <= 4;
  if (withJensen) {
    out.jensenAmplitude = [];
    out.jensenPhaseDeg = [];
  }
  const x = new Float64Array(2 * n);
  for (let ip = 0; ip < periods.length; ip++) {
    out.addedMass.push(db.addedMassEntry(ip, dof, dof));
    out.damping.push(db.dampingEntry(ip, dof, dof));
    db.excitationInto(ip, ih, x);
    out.excitation.push(Math.hypot(x[2 * dof]!, x[2 * dof + 1]!));
    const r = raos.value(ip, ih, dof);
    out.raoAmplitude.push(cabs(r) * scale);
    out.raoPhaseDeg.push((carg(r) * 180) / Math.PI);
    if (withJensen) {
      const j = jensen(db.omegas[ip]!, heading, dof);
      out.jensenAmplitude!.push(cabs(j) * scale);
      out.jensenPhaseDeg!.push((carg(j) * 180) / Math.PI);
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
    const e = [exponentOf(data.addedMass), exponentOf(data.damping), exponentOf(data.excitation)] as const;
    const signature = `${dof}|${e.join(',')}`;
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
    const one = (y: readonly number[], exponent = 0): ChartCurve[] => [{ label: 'panel method', color: BEM, x, y: exponent === 0 ? y : y.map((v) => v / 10 ** exponent) }];
    const withJensen = (y: number[], j: number[] | null): ChartCurve[] => (j ? [...one(y), { label: 'closed form (Jensen)', color: JENSEN, dashed: true, x, y: j }] : one(y));
    this.charts[0]!.setCurves(one(data.addedMass, e[0]));
    this.charts[1]!.setCurves(one(data.damping, e[1]));
    this.charts[2]!.setCurves(one(data.excitation, e[2]));
    this.charts[3]!.setCurves(withJensen(data.raoAmplitude, data.jensenAmplitude));
    this.charts[4]!.setCurves(withJensen(data.raoPhaseDeg, data.jensenPhaseDeg));
  }
}
