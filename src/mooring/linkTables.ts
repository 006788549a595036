/**
 * Nonlinear laws of hawsers and fenders as tables: a hawser's load–elongation table (tension [N] against the
 * stretch beyond its free length [m]) and a fender's load–deflection table (reaction [N] against its compression
 * [m]). Between the points the law is linear; beyond the last point it continues with the slope of the last
 * segment. Its slope at the operating point (the segment that holds it; at a knot the segment above) is the
 * stiffness the frequency-domain linearisation uses, so time and frequency domain agree about small motions.
 *
 * Also example curves as data: normalised rope curves (load as a fraction of the minimum breaking load against
 * strain) for polyester and nylon, and a normalised pneumatic-fender curve, with helpers that scale them to a
 * given rope or fender. They are illustrative shapes for demonstrations and tests, not certified product data.
 */
import { MooringError } from './errors.js';
import { formatNumber as fmt } from './format.js';

/** A hawser's nonlinear law: tension against elongation, both starting at 0 (the free length). */
export interface LoadElongationTable {
  /** Elongation beyond the free length [m], starting at 0, strictly increasing. */
  readonly elongation: readonly number[];
  /** Tension at each elongation [N], starting at 0, never decreasing. */
  readonly tension: readonly number[];
}

/** A fender's nonlinear law: reaction (compression force) against deflection, both starting at 0 (first contact). */
export interface LoadDeflectionTable {
  /** Compression of the fender beyond first contact [m], starting at 0, strictly increasing. */
  readonly deflection: readonly number[];
  /** Reaction at each deflection [N] (a positive push), starting at 0, never decreasing. */
  readonly load: readonly number[];
}

/**
 * A validated piecewise-linear law y(x) for x ≥ 0 with its slope; evaluation allocates nothing.
 * @internal
 */
export class PiecewiseLinearLaw {
  /** Abscissae [m], strictly increasing from 0. */
  readonly x: Float64Array;
  /** Ordinates [N], non-decreasing from 0. */
  readonly y: Float64Array;
  /** Slope dy/dx of the last {@link value} [N/m]. */
  slope = 0;
  private segment = 0;

  constructor(x: Float64Array, y: Float64Array) {
    this.x = x;
    this.y = y;
  }

  /** y(x) for x ≥ 0 (linear beyond the last point with the last segment's slope); sets {@link slope}. */
  value(x: number): number {
    const xs = this.x;
    const last = xs.length - 2;
    let s = this.segment;
    while (s > 0 && x < xs[s]!) s--;
    while (s < last && x >= xs[s + 1]!) s++;
    this.segment = s;
    const slope = (this.y[s + 1]! - this.y[s]!) / (xs[s + 1]! - xs[s]!);
    this.slope = slope;
    return this.y[s]! + slope * (x - xs[s]!);
  }

  /** Smallest x ≥ 0 with y(x) = y (y ≥ 0); throws when the table's last segment is flat and y lies above it. */
  inverse(y: number, field: string, what: string): number {
    const ys = this.y;
    const n = ys.length;
    for (let s = 0; s < n - 1; s++) {
      if (y <= ys[s + 1]! && ys[s + 1]! > ys[s]!) return this.x[s]! + ((y - ys[s]!) * (this.x[s + 1]! - this.x[s]!)) / (ys[s + 1]! - ys[s]!);
    }
    const slope = (ys[n - 1]! - ys[n - 2]!) / (this.x[n - 1]! - this.x[n - 2]!);
    if (!(slope > 0)) throw new MooringError('mooring.invalid-table', `${what} ${fmt(y)} N lies above the table's last value ${fmt(ys[n - 1]!)} N and its last segment is flat, so no elongation gives it.`, { field });
    return this.x[n - 1]! + (y - ys[n - 1]!) / slope;
  }
}

/**
 * Bounds of every hawser and fender law (tables and linear laws alike), so that a law's value stays a finite number
 * for any finite stretch a run can reach: loads (table ordinates, pretension) at most 10¹² N and stiffnesses (the
 * linear law's k, every table segment's slope) at most 10¹² N/m — six orders of magnitude above the largest mooring
 * ropes and fenders (MBL and rated reactions of 10⁷ N, stiffnesses of 10⁷ N/m) — and free lengths at most 10⁵ m. A near-vertical table segment
 * (two abscissae one rounding step apart) exceeds the slope bound and is refused instead of giving NaN at its knot
 * (docs/COUPLINGS.md).
 * @internal
 */
export const LINK_LAW_LIMITS: { readonly load: number; readonly stiffness: number; readonly length: number } = Object.freeze({ load: 1e12, stiffness: 1e12, length: 1e5 });

/**
 * The one check of a link's scalar options (used by {@link Hawser}, {@link Fender}, `hawserStiffness` and the
 * tables): `value` must be a finite number ≥ 0 and at most its {@link LINK_LAW_LIMITS} bound (load [N], stiffness
 * [N/m] or length [m]).
 * @throws MooringError `mooring.invalid-input` with `field` = `name`
 * @internal
 */
export function checkedLinkValue(value: unknown, kind: 'load' | 'stiffness' | 'length', name: string, owner: string): number {
  const unit = kind === 'load' ? 'N' : kind === 'stiffness' ? 'N/m' : 'm';
  const what = kind === 'load' ? 'tension' : kind === 'stiffness' ? 'axial stiffness' : 'length';
  const limit = LINK_LAW_LIMITS[kind];
  const v = typeof value === 'number' ? value : NaN;
  if (!(v >= 0) || !Number.isFinite(v)) throw new MooringError('mooring.invalid-input', `${owner} ${name} must be a finite ${what} ≥ 0 ${unit}, got ${typeof value === 'number' ? fmt(value) : String(value)}.`, { field: name });
  if (v > limit) throw new MooringError('mooring.invalid-input', `${owner} ${name} ${v.toExponential(3)} ${unit} is above the bound of ${limit.toExponential(0)} ${unit} (the bound of every link law, docs/COUPLINGS.md); check the units.`, { field: name });
  return v;
}

/**
 * Checks a table and returns its law: at least two points, finite numbers, the first point (0, 0), abscissae
 * strictly increasing, ordinates never decreasing and not all zero, no ordinate above {@link LINK_LAW_LIMITS}`.load`
 * and no segment steeper than {@link LINK_LAW_LIMITS}`.stiffness` (a near-vertical step).
 * @throws MooringError `mooring.invalid-table` whose `field` names the table column and index, e.g. `loadElongation.tension[3]`
 * @internal
 */
export function checkedLaw(xs: readonly number[] | undefined, ys: readonly number[] | undefined, names: { table: string; x: string; y: string; xUnit: string; yUnit: string }, owner: string): PiecewiseLinearLaw {
  const xField = `${names.table}.${names.x}`;
  const yField = `${names.table}.${names.y}`;
  const fail = (field: string, reason: string): never => {
    throw new MooringError('mooring.invalid-table', `${owner} ${names.table}: ${reason}`, { field });
  };
  if (!Array.isArray(xs) && !ArrayBuffer.isView(xs)) fail(xField, `${names.x} must be an array of numbers [${names.xUnit}].`);
  if (!Array.isArray(ys) && !ArrayBuffer.isView(ys)) fail(yField, `${names.y} must be an array of numbers [${names.yUnit}].`);
  const x = xs!;
  const y = ys!;
  if (x.length !== y.length) fail(yField, `${names.x} has ${x.length} entries but ${names.y} has ${y.length}; give one ${names.y} per ${names.x}.`);
  if (x.length < 2) fail(xField, `needs at least two points (the first is (0, 0)), got ${x.length}.`);
  for (let i = 0; i < x.length; i++) {
    if (!Number.isFinite(x[i])) fail(`${xField}[${i}]`, `${names.x}[${i}] is ${String(x[i])}, not a finite number of ${names.xUnit}.`);
    if (!Number.isFinite(y[i])) fail(`${yField}[${i}]`, `${names.y}[${i}] is ${String(y[i])}, not a finite number of ${names.yUnit}.`);
  }
  if (x[0] !== 0) fail(`${xField}[0]`, `must start at ${names.x} 0 (the free length / first contact), got ${fmt(x[0]!)} ${names.xUnit}.`);
  if (y[0] !== 0) fail(`${yField}[0]`, `must start at ${names.y} 0 (no load at ${names.x} 0), got ${fmt(y[0]!)} ${names.yUnit}; give pretension separately.`);
  for (let i = 1; i < x.length; i++) {
    if (!(x[i]! > x[i - 1]!)) fail(`${xField}[${i}]`, `${names.x} must be strictly increasing, but [${i}] = ${fmt(x[i]!)} ${names.xUnit} follows [${i - 1}] = ${fmt(x[i - 1]!)} ${names.xUnit}.`);
    if (y[i]! < y[i - 1]!) fail(`${yField}[${i}]`, `${names.y} must not decrease (the table is not monotonic): [${i}] = ${fmt(y[i]!)} ${names.yUnit} is below [${i - 1}] = ${fmt(y[i - 1]!)} ${names.yUnit}.`);
    if (y[i]! > LINK_LAW_LIMITS.load) fail(`${yField}[${i}]`, `${names.y}[${i}] = ${y[i]!.toExponential(3)} ${names.yUnit} is above the bound of ${LINK_LAW_LIMITS.load.toExponential(0)} N (the bound of every link law, docs/COUPLINGS.md); check the units.`);
    const slope = (y[i]! - y[i - 1]!) / (x[i]! - x[i - 1]!);
    if (!(slope <= LINK_LAW_LIMITS.stiffness)) fail(`${xField}[${i}]`, `the segment from ${names.x} [${i - 1}] = ${String(x[i - 1])} to [${i}] = ${String(x[i])} ${names.xUnit} rises ${fmt(y[i]! - y[i - 1]!)} ${names.yUnit}, a slope of ${slope.toExponential(3)} N/m above the bound of ${LINK_LAW_LIMITS.stiffness.toExponential(0)} N/m (the bound of every link law, docs/COUPLINGS.md): a near-vertical step; spread the points or lower the load.`);
  }
  if (!(y[y.length - 1]! > 0)) fail(yField, `every ${names.y} is 0; the table carries no load.`);
  return new PiecewiseLinearLaw(Float64Array.from(x), Float64Array.from(y));
}

/**
 * A normalised load–elongation curve of a rope: load as a fraction of its minimum breaking load (MBL) against
 * strain (elongation / length), from 0 to the break.
 */
export interface NormalisedRopeCurve {
  /** Name of the material, e.g. `polyester`. */
  readonly name: string;
  /** Where the numbers come from and how they were made. */
  readonly source: string;
  /** Strain ε = elongation / unstretched length [-], starting at 0. */
  readonly strain: readonly number[];
  /** Tension / MBL [-] at each strain, starting at 0, 1 at the break. */
  readonly loadFraction: readonly number[];
}

/**
 * Example normalised rope curves (new, wet rope, first loading), in the form OCIMF's Mooring Equipment Guidelines
 * (MEG4, 2018) present line characteristics (load as %MBL against strain). Illustrative, not product data: each is
 * F/MBL = (ε/ε_b)ⁿ at ε/ε_b = 0, 0.1, … 1 with an elongation at break ε_b typical of the material (polyester
 * 14 %, nylon 25 % — the figure commonly quoted for new nylon rope) and n = 1.3 (polyester) or 1.6 (nylon), which
 * gives the stiffening shape of synthetic-rope curves. Use a manufacturer's curve for real design work.
 */
export const ROPE_CURVES: { readonly polyester: NormalisedRopeCurve; readonly nylon: NormalisedRopeCurve } = Object.freeze({
  polyester: Object.freeze({
    name: 'polyester',
    source: 'illustrative: F/MBL = (ε/0.14)^1.3, elongation at break 14 % (typical of polyester mooring rope); vessel-hydro example data',
    strain: Object.freeze([0, 0.014, 0.028, 0.042, 0.056, 0.07, 0.084, 0.098, 0.112, 0.126, 0.14]),
    loadFraction: Object.freeze([0, 0.0501, 0.1234, 0.2091, 0.3039, 0.4061, 0.5148, 0.629, 0.7482, 0.872, 1]),
  }),
  nylon: Object.freeze({
    name: 'nylon',
    source: 'illustrative: F/MBL = (ε/0.25)^1.6, elongation at break 25 % (commonly quoted for new nylon rope); vessel-hydro example data',
    strain: Object.freeze([0, 0.025, 0.05, 0.075, 0.1, 0.125, 0.15, 0.175, 0.2, 0.225, 0.25]),
    loadFraction: Object.freeze([0, 0.0251, 0.0761, 0.1457, 0.2308, 0.3299, 0.4416, 0.5651, 0.6998, 0.8449, 1]),
  }),
});

/**
 * The load–elongation table of a rope of unstretched `length` [m] and minimum breaking load `breakingLoad` [N]
 * from a normalised curve (e.g. {@link ROPE_CURVES}`.nylon`): elongation = ε·length, tension = fraction·MBL.
 * @throws MooringError `mooring.invalid-input` for a length or breaking load that is not a positive finite number
 */
export function ropeLoadElongation(curve: NormalisedRopeCurve, options: { breakingLoad: number; length: number }): LoadElongationTable {
  const { breakingLoad, length } = options;
  if (!(breakingLoad > 0) || !Number.isFinite(breakingLoad)) throw new MooringError('mooring.invalid-input', `ropeLoadElongation breakingLoad must be a positive finite load in N, got ${fmt(breakingLoad)}.`, { field: 'breakingLoad' });
  if (!(length > 0) || !Number.isFinite(length)) throw new MooringError('mooring.invalid-input', `ropeLoadElongation length must be a positive finite length in m, got ${fmt(length)}.`, { field: 'length' });
  return { elongation: curve.strain.map((e) => e * length), tension: curve.loadFraction.map((f) => f * breakingLoad) };
}

/** A normalised fender curve: reaction / rated reaction against deflection / diameter (or height). */
export interface NormalisedFenderCurve {
  /** Kind of fender, e.g. `pneumatic`. */
  readonly name: string;
  /** Where the numbers come from and how they were made. */
  readonly source: string;
  /** Deflection / fender diameter [-], starting at 0. */
  readonly deflectionFraction: readonly number[];
  /** Reaction / rated reaction [-], starting at 0 (1 at the rated deflection). */
  readonly reactionFraction: readonly number[];
}

/**
 * Example normalised curve of a floating pneumatic fender (the kind used between ships in ship-to-ship transfer):
 * the reaction rises ever more steeply up to its rated value at 60 % deflection (ISO 17357-1 rates pneumatic
 * fenders at 60 % deflection) and beyond. Illustrative shape for demonstrations, not a manufacturer's curve.
 */
export const PNEUMATIC_FENDER_CURVE: NormalisedFenderCurve = Object.freeze({
  name: 'pneumatic',
  source: 'illustrative: monotonic stiffening curve reaching the rated reaction at 60 % deflection (rating point of ISO 17357-1); vessel-hydro example data',
  deflectionFraction: Object.freeze([0, 0.1, 0.2, 0.3, 0.4, 0.5, 0.55, 0.6, 0.65]),
  reactionFraction: Object.freeze([0, 0.06, 0.16, 0.29, 0.46, 0.68, 0.83, 1, 1.22]),
});

/**
 * The load–deflection table of a fender of `diameter` [m] and `ratedReaction` [N] from a normalised curve
 * (e.g. {@link PNEUMATIC_FENDER_CURVE}): deflection = fraction·diameter, load = fraction·rated reaction.
 * @throws MooringError `mooring.invalid-input` for a diameter or rated reaction that is not a positive finite number
 */
export function fenderLoadDeflection(curve: NormalisedFenderCurve, options: { diameter: number; ratedReaction: number }): LoadDeflectionTable {
  const { diameter, ratedReaction } = options;
  if (!(diameter > 0) || !Number.isFinite(diameter)) throw new MooringError('mooring.invalid-input', `fenderLoadDeflection diameter must be a positive finite length in m, got ${fmt(diameter)}.`, { field: 'diameter' });
  if (!(ratedReaction > 0) || !Number.isFinite(ratedReaction)) throw new MooringError('mooring.invalid-input', `fenderLoadDeflection ratedReaction must be a positive finite load in N, got ${fmt(ratedReaction)}.`, { field: 'ratedReaction' });
  return { deflection: curve.deflectionFraction.map((d) => d * diameter), load: curve.reactionFraction.map((r) => r * ratedReaction) };
}
