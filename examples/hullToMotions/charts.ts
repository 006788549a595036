/**
 * The five result charts of the hull-to-motions page for one DOF and one heading, against wave period: added mass
 * A_ii, radiation damping B_ii, exciting force |X_i|, RAO amplitude and RAO phase, the RAOs side by side with the
 * closed form of the same ship (Jensen et al. 2004: heave, roll and pitch only) where the case has a ship spec.
 */
import { cabs, carg, type HydroDatabase, type RaoTable, type TransferFunction } from 'vessel-hydro';
import { RaoChart, type ChartCurve } from '../imported/raoChart.js';
import { isNumericalZero, sameKindDofs, ZERO_LABEL } from '../shared/numericalZero.js';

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
  /**
   * Whether |X| and the RAO of this DOF are numerical zero (shared/numericalZero.ts): at most 10⁻⁶ of the largest
   * |X| / RAO amplitude of the same kind of DOF (translations or rotations) at this heading; drawn as zero.
   */
  excitationZero: boolean;
  raoZero: boolean;
}

/** Largest |X_j| and RAO amplitude [SI / plotted unit] over the DOFs of `dof`'s kind at heading `ih`, all periods. */
function references(db: HydroDatabase, raos: RaoTable, ih: number, dof: number, scale: number): { excitation: number; rao: number } {
  const x = new Float64Array(2 * db.dofCount);
  let excitation = 0;
  let rao = 0;
  for (let ip = 0; ip < db.periods.length; ip++) {
    db.excitationInto(ip, ih, x);
    for (const j of sameKindDofs(dof)) {
      excitation = Math.max(excitation, Math.hypot(x[2 * j]!, x[2 * j + 1]!));
      rao = Math.max(rao, cabs(raos.value(ip, ih, j)) * scale);
    }
  }
  return { excitation, rao };
}

/** Curves of DOF `dof` at heading index `ih` of `db` / `raos`, and the closed form `jensen` when given. */
export function chartData(db: HydroDatabase, raos: RaoTable, ih: number, dof: number, jensen: TransferFunction | null): ChartData {
  const n = db.dofCount;
  const scale = units(dof).scale;
  const periods = Array.from(db.periods);
  const out: ChartData = { periods, addedMass: [], damping: [], excitation: [], raoAmplitude: [], raoPhaseDeg: [], jensenAmplitude: null, jensenPhaseDeg: null, excitationZero: false, raoZero: false };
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
  const ref = references(db, raos, ih, dof, scale);
  out.excitationZero = isNumericalZero(out.excitation, ref.excitation);
  out.raoZero = isNumericalZero(out.raoAmplitude, ref.rao);
  return out;
}

/** Height of each chart [px]: room for a plot area that the rotated unit label (`[10⁶ kg·m²/s]`) fits beside. */
const CHART_HEIGHT = 160;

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
   * Shows `data` for DOF `dof`; the axes print in powers of 10³ of the SI unit where needed (shared/axes.ts). A
   * numerical-zero |X| or RAO is drawn as zero with a legend saying so, its phase left out (undefined).
   */
  show(data: ChartData, dof: number): void {
    const u = units(dof);
    const signature = `${dof}`;
    if (signature !== this.signature) {
      this.signature = signature;
      const name = DOFS[dof]!;
      const ij = `${dof + 1}${dof + 1}`;
      for (const c of this.charts) c.element.remove();
      this.charts.length = 0;
      // Shown RAOs first (beside the closed form), then the coefficients; kept in this.charts in the order
      // added mass, damping, exciting force, RAO amplitude, RAO phase.
      this.charts.push(
        new RaoChart(`Added mass A${ij}(T), ${name}`, u.a, 420, CHART_HEIGHT),
        new RaoChart(`Radiation damping B${ij}(T), ${name}`, u.b, 420, CHART_HEIGHT),
        new RaoChart(`Exciting force |X${dof + 1}|(T), ${name}`, u.x, 420, CHART_HEIGHT),
        new RaoChart(`RAO amplitude, ${name}`, u.rao, 420, CHART_HEIGHT),
        new RaoChart(`RAO phase, ${name}`, 'deg', 420, CHART_HEIGHT),
      );
      this.charts.forEach((c, i) => {
        c.element.dataset.testid = `chart-${['added-mass', 'damping', 'excitation', 'rao-amplitude', 'rao-phase'][i]}`;
      });
      for (const i of [3, 4, 0, 1, 2]) this.element.appendChild(this.charts[i]!.element);
    }
    const x = data.periods;
    const zeros = x.map(() => 0);
    const one = (y: readonly number[], zero = false): ChartCurve[] => [{ label: zero ? `panel method ${ZERO_LABEL}` : 'panel method', color: BEM, x, y: zero ? zeros : y }];
    const withJensen = (y: readonly number[], j: number[] | null, zero = false): ChartCurve[] => (j ? [...one(y, zero), { label: 'closed form (Jensen)', color: JENSEN, dashed: true, x, y: j }] : one(y, zero));
    const phase = data.raoZero ? [{ label: 'panel method: phase undefined (amplitude ≈ 0)', color: BEM, x, y: x.map(() => null) }] : one(data.raoPhaseDeg);
    this.charts[0]!.setCurves(one(data.addedMass));
    this.charts[1]!.setCurves(one(data.damping));
    // A zero curve is drawn at the scale of a 1 N/m or 1 m/m (1 deg/m) response, not magnified.
    this.charts[2]!.setCurves(one(data.excitation, data.excitationZero), data.excitationZero ? 1 : undefined);
    this.charts[3]!.setCurves(withJensen(data.raoAmplitude, data.jensenAmplitude, data.raoZero), data.raoZero ? 1 : undefined);
    this.charts[4]!.setCurves(data.jensenPhaseDeg ? [...phase, { label: 'closed form (Jensen)', color: JENSEN, dashed: true, x, y: data.jensenPhaseDeg }] : phase);
  }
}
