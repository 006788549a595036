/**
 * The five result charts of the hull-to-motions page for one DOF and one heading, against wave period: added mass
 * A_ii, radiation damping B_ii, exciting force |X_i|, RAO amplitude and RAO phase, the RAOs side by side with the
 * closed form of the same ship (Jensen et al. 2004: heave, roll and pitch only) where the case has a ship spec;
 * one curve per body when the page solves several.
 */
import { cabs, carg, type HydroDatabase, type RaoTable, type TransferFunction } from 'vessel-hydro';
import { RaoChart, type ChartCurve } from '../imported/raoChart.js';
import { isNumericalZero, sameKindDofs, ZERO_LABEL } from '../shared/numericalZero.js';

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
  /**
   * Whether |X| and the RAO of this DOF are numerical zero (shared/numericalZero.ts): at most 10⁻⁶ of the largest
   * |X| / RAO amplitude of the same kind of DOF (translations or rotations) of any body at this heading; drawn as zero.
   */
  excitationZero: boolean;
  raoZero: boolean;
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
  /** The first body's numerical-zero flags (see {@link BodyCurves}). */
  excitationZero: boolean;
  raoZero: boolean;
}

/** Largest |X_j| and RAO amplitude [SI / plotted unit] over the DOFs of `dof`'s kind of every body at heading `ih`, all periods. */
function references(db: HydroDatabase, raos: RaoTable, ih: number, dof: number, scale: number, x: Float64Array): { excitation: number; rao: number } {
  let excitation = 0;
  let rao = 0;
  for (let ip = 0; ip < db.periods.length; ip++) {
    db.excitationInto(ip, ih, x);
    for (let body = 0; body < db.bodies.length; body++) {
      for (const d of sameKindDofs(dof)) {
        const j = 6 * body + d;
        excitation = Math.max(excitation, Math.hypot(x[2 * j]!, x[2 * j + 1]!));
        rao = Math.max(rao, cabs(raos.value(ip, ih, j)) * scale);
      }
    }
  }
  return { excitation, rao };
}

/** Curves of DOF `dof` of body `body` at heading index `ih`. */
function bodyCurves(db: HydroDatabase, raos: RaoTable, ih: number, dof: number, body: number, x: Float64Array, ref: { excitation: number; rao: number }): BodyCurves {
  const k = 6 * body + dof;
  const scale = units(dof).scale;
  const out: BodyCurves = { name: db.bodies[body]!.name, addedMass: [], damping: [], excitation: [], raoAmplitude: [], raoPhaseDeg: [], excitationZero: false, raoZero: false };
  for (let ip = 0; ip < db.periods.length; ip++) {
    out.addedMass.push(db.addedMassEntry(ip, k, k));
    out.damping.push(db.dampingEntry(ip, k, k));
    db.excitationInto(ip, ih, x);
    out.excitation.push(Math.hypot(x[2 * k]!, x[2 * k + 1]!));
    const r = raos.value(ip, ih, k);
    out.raoAmplitude.push(cabs(r) * scale);
    out.raoPhaseDeg.push((carg(r) * 180) / Math.PI);
  }
  out.excitationZero = isNumericalZero(out.excitation, ref.excitation);
  out.raoZero = isNumericalZero(out.raoAmplitude, ref.rao);
  return out;
}

/** Curves of DOF `dof` (0–5) of every body at heading index `ih` of `db` / `raos`, and the closed form `jensen` (of the first body) when given. */
export function chartData(db: HydroDatabase, raos: RaoTable, ih: number, dof: number, jensen: TransferFunction | null): ChartData {
  const scale = units(dof).scale;
  const x = new Float64Array(2 * db.dofCount);
  const ref = references(db, raos, ih, dof, scale, x);
  const bodies = db.bodies.map((_, b) => bodyCurves(db, raos, ih, dof, b, x, ref));
  const first = bodies[0]!;
  const out: ChartData = {
    periods: Array.from(db.periods), addedMass: first.addedMass, damping: first.damping, excitation: first.excitation, raoAmplitude: first.raoAmplitude, raoPhaseDeg: first.raoPhaseDeg,
    bodies, jensenAmplitude: null, jensenPhaseDeg: null, excitationZero: first.excitationZero, raoZero: first.raoZero,
  };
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
   * Shows `data` for DOF `dof`, one curve per body; the axes print in powers of 10³ of the SI unit where needed
   * (shared/axes.ts). A numerical-zero |X| or RAO is drawn as zero with a legend saying so, its phase left out.
   */
  show(data: ChartData, dof: number): void {
    const u = units(dof);
    const signature = `${dof}|${data.bodies.length}`;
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
    // One curve per body (the first in the page's blue, then OTHER_BODIES), named when there are several; a
    // numerical-zero curve drawn as zero and said so.
    const many = data.bodies.length > 1;
    const zeros = x.map(() => 0);
    const colour = (i: number): string => (i === 0 ? BEM : OTHER_BODIES[(i - 1) % OTHER_BODIES.length]!);
    const label = (b: BodyCurves, zero: boolean): string => `panel method${many ? `, ${b.name}` : ''}${zero ? ` ${ZERO_LABEL}` : ''}`;
    const perBody = (pick: (b: BodyCurves) => number[], isZero: (b: BodyCurves) => boolean = () => false): ChartCurve[] =>
      data.bodies.map((b, i) => ({ label: label(b, isZero(b)), color: colour(i), x, y: isZero(b) ? zeros : pick(b) }));
    const jensen = (j: number[] | null): ChartCurve[] => (j ? [{ label: many ? `closed form (Jensen), ${data.bodies[0]!.name} alone` : 'closed form (Jensen)', color: JENSEN, dashed: true, x, y: j }] : []);
    const phase: ChartCurve[] = data.bodies.map((b, i) =>
      b.raoZero
        ? { label: `panel method${many ? `, ${b.name}` : ''}: phase undefined (amplitude ≈ 0)`, color: colour(i), x, y: x.map(() => null) }
        : { label: label(b, false), color: colour(i), x, y: b.raoPhaseDeg });
    const allZero = (pick: (b: BodyCurves) => boolean): boolean => data.bodies.every(pick);
    this.charts[0]!.setCurves(perBody((b) => b.addedMass));
    this.charts[1]!.setCurves(perBody((b) => b.damping));
    // A zero curve is drawn at the scale of a 1 N/m or 1 m/m (1 deg/m) response, not magnified.
    this.charts[2]!.setCurves(perBody((b) => b.excitation, (b) => b.excitationZero), allZero((b) => b.excitationZero) ? 1 : undefined);
    this.charts[3]!.setCurves([...perBody((b) => b.raoAmplitude, (b) => b.raoZero), ...jensen(data.jensenAmplitude)], allZero((b) => b.raoZero) ? 1 : undefined);
    this.charts[4]!.setCurves([...phase, ...jensen(data.jensenPhaseDeg)]);
  }
}
