/**
 * The study file of a `time-domain` study, read and checked without files: the `case` block (the user's own
 * database, masses, damping, sea, moorings, run lengths), the `statistics` block and the `criteria` block, turned
 * into a {@link TimeDomainSpec} of plain numbers in SI units (angles still in degrees where the file has them).
 * Every refusal is a VesselHydroError `study.invalid` naming the field (`case.sea.gamma`, `criteria[1].column`).
 * The block's fields and their defaults are documented in docs/studies/time-domain.md.
 */
import { VesselHydroError } from '../../errors.js';
import { isRecord, studyInvalid } from './grid.js';
import type { Study } from './kind.js';

/**
 * The statistics a time-domain study can give of each channel (the channel's unit): the largest and smallest sample,
 * the mean, the population standard deviation, and the most probable maximum of the duration (`mpm`).
 */
export const TIME_DOMAIN_STATISTICS = ['max', 'min', 'mean', 'std', 'mpm'] as const;

/** The statistics of each channel when the study names none. */
export const DEFAULT_TIME_DOMAIN_STATISTICS: readonly TimeDomainStatistic[] = ['max', 'min', 'mean', 'std'];

/** One of {@link TIME_DOMAIN_STATISTICS}. */
export type TimeDomainStatistic = (typeof TIME_DOMAIN_STATISTICS)[number];

/** The sea-state parameters that may be an axis of the study or a field of `case.sea`. */
export const SEA_PARAMETERS = ['hs', 'tp', 'heading', 'gamma', 'spreading'] as const;

/** One of {@link SEA_PARAMETERS}. */
export type SeaParameter = (typeof SEA_PARAMETERS)[number];

/** Mass properties of one body as the study file gives them. */
export interface TimeDomainBodyMass {
  /** Mass [kg]. */
  mass: number;
  /** Centre of gravity relative to the body's origin, body axes [m]. */
  cog: [number, number, number];
  /** Radii of gyration about axes through the centre of gravity [m]. */
  radiiOfGyration: [number, number, number];
}

/** One catenary mooring line as the study file gives it. */
export interface TimeDomainLine {
  /** Name in the channel names (`line 1 tension`); default `line <n>` (1-based). */
  name: string;
  /** The body it holds: its name in the database or its index (0-based); default the first body. */
  body: string | number;
  /** Fairlead in the body frame, relative to the body's origin [m]. */
  fairlead: [number, number, number];
  /** Anchor in the earth frame [m] (on the seabed: z = −depth). */
  anchor: [number, number, number];
  /** Unstretched length [m]. */
  length: number;
  /** Submerged weight per unit length [N/m]. */
  weight: number;
  /** Axial stiffness EA [N] (`Infinity` when not given: inextensible). */
  stiffness: number;
  /** Minimum breaking load [N] (Infinity: never breaks). */
  breakingLoad: number;
}

/** A go / no-go criterion: the column's value must lie within [min, max]. */
export interface TimeDomainCriterion {
  /** A value column of the study, e.g. `barge.heave max [m]`. */
  column: string;
  /** Smallest allowed value (−∞ when not given). */
  min: number;
  /** Largest allowed value (+∞ when not given). */
  max: number;
}

/** A checked time-domain study (see the module comment); the sea parameters an axis gives are null here. */
export interface TimeDomainSpec {
  /** The database file, relative to the study file. */
  database: string;
  /** Mass properties per body in database order, or null: the database's mass matrices. */
  mass: TimeDomainBodyMass[] | null;
  /** Water depth of the wave dispersion [m] (Infinity: deep water). */
  waterDepth: number;
  /** Acceleration of gravity [m/s²]. */
  g: number;
  /** Linear viscous damping of every body per DOF (surge … yaw), fraction of critical [-]. */
  damping: [number, number, number, number, number, number];
  /** Radiation memory. */
  memory: 'state-space' | 'convolution';
  /** Integration step [s]. */
  timeStep: number;
  /** Ramp-up of the wave loads [s]. */
  ramp: number;
  /** Start of the statistics [s]. */
  transient: number;
  /** Length of the statistics [s]. */
  duration: number;
  /** Spectrum shape, components, and the sea parameters not on an axis (hs [m], tp [s], heading [deg], gamma, spreading). */
  sea: { spectrum: 'jonswap' | 'pierson-moskowitz'; components: number } & Record<SeaParameter, number | null>;
  /** Catenary mooring lines. */
  lines: TimeDomainLine[];
  /** Drift loads: true, false, or null (when the database has mean drift coefficients and there is a mooring). */
  drift: boolean | null;
  /** The channels asked for, or null: every channel. */
  channels: string[] | null;
  /** The statistics of each channel. */
  statistics: TimeDomainStatistic[];
  /** The go / no-go criteria (none: no `go` column). */
  criteria: TimeDomainCriterion[];
}

/** The `study.invalid` error of field `field`. */
export function invalid(study: Study, field: string, message: string): VesselHydroError {
  return studyInvalid(study.fileName, field, message);
}

/** Reads the fields of one object of the study file, refusing the ones it does not know. */
class Fields {
  constructor(
    private readonly study: Study,
    private readonly path: string,
    private readonly value: Readonly<Record<string, unknown>>,
    known: readonly string[],
  ) {
    for (const key of Object.keys(value)) {
      if (!known.includes(key)) throw invalid(study, this.at(key), `is not a field of ${path} (its fields: ${known.join(', ')}).`);
    }
  }

  at(key: string): string {
    return `${this.path}.${key}`;
  }

  has(key: string): boolean {
    return this.value[key] !== undefined;
  }

  raw(key: string): unknown {
    return this.value[key];
  }

  fail(key: string, message: string): never {
    throw invalid(this.study, this.at(key), message);
  }

  /** A finite number in [lo, hi] (open at lo when `above`), or the default. */
  number(key: string, fallback: number, what: string, lo = -Infinity, hi = Infinity, above = false): number {
    const v = this.value[key];
    if (v === undefined) return fallback;
    if (typeof v !== 'number' || !Number.isFinite(v) || (above ? !(v > lo) : !(v >= lo)) || v > hi) this.fail(key, `must be ${what}, got ${show(v)}.`);
    return v;
  }

  /** A whole number in [lo, hi], or the default. */
  integer(key: string, fallback: number, what: string, lo: number, hi: number): number {
    const v = this.number(key, fallback, what, lo, hi);
    if (!Number.isInteger(v)) this.fail(key, `must be ${what}, got ${show(v)}.`);
    return v;
  }

  /** One of `choices`, or the default. */
  choice<T extends string>(key: string, fallback: T, choices: readonly T[]): T {
    const v = this.value[key];
    if (v === undefined) return fallback;
    if (typeof v !== 'string' || !choices.includes(v as T)) this.fail(key, `must be one of ${choices.map((c) => `'${c}'`).join(', ')}, got ${show(v)}.`);
    return v as T;
  }

  /** Three finite numbers. */
  point(key: string, what: string): [number, number, number] {
    const v = this.value[key];
    if (!Array.isArray(v) || v.length !== 3 || !v.every((x) => typeof x === 'number' && Number.isFinite(x))) this.fail(key, `must be ${what}: three finite numbers [x, y, z], got ${show(v)}.`);
    return [v[0] as number, v[1] as number, v[2] as number];
  }

  /** An object (a nested block), or undefined when not given. */
  block(key: string): Readonly<Record<string, unknown>> | undefined {
    const v = this.value[key];
    if (v === undefined) return undefined;
    if (!isRecord(v)) this.fail(key, `must be an object of fields, got ${show(v)}.`);
    return v;
  }
}


/** A value for an error message. */
function show(v: unknown): string {
  if (typeof v === 'string') return `'${v}'`;
  if (typeof v === 'number') return String(v);
  if (v === null) return 'null';
  if (Array.isArray(v)) return `a list of ${v.length}`;
  return typeof v;
}

const CASE_FIELDS = ['database', 'mass', 'waterDepth', 'g', 'damping', 'memory', 'timeStep', 'ramp', 'transient', 'duration', 'sea', 'mooring', 'drift'];
const SEA_FIELDS = ['spectrum', 'components', ...SEA_PARAMETERS];
const MASS_FIELDS = ['mass', 'cog', 'radiiOfGyration'];
const LINE_FIELDS = ['name', 'body', 'fairlead', 'anchor', 'length', 'weight', 'stiffness', 'breakingLoad'];

/** Longest run a cell may ask for [s] (30 days): beyond it a typo (ms for s) is more likely than a wish. */
const LONGEST_RUN = 30 * 86400;

/**
 * Reads and checks the case, statistics and criteria blocks of a time-domain study (no files are read).
 * @throws VesselHydroError `study.invalid` naming the first bad field
 */
export function readTimeDomainSpec(study: Study): TimeDomainSpec {
  const axes = new Set(study.axes.map((a) => a.name));
  const c: Fields = new Fields(study, 'case', study.case, CASE_FIELDS);
  const database = c.raw('database');
  if (typeof database !== 'string' || database.trim() === '') c.fail('database', `must be the path of the database file (relative to the study file), e.g. 'barge.1', got ${show(database)}.`);
  const timeStep = c.number('timeStep', 0.05, 'an integration step > 0 in s (at most 10 s)', 0, 10, true);
  if (timeStep < 1e-4) c.fail('timeStep', `must be at least 1e-4 s (a twentieth of the shortest wave period is plenty), got ${timeStep}.`);
  const ramp = c.number('ramp', 30, 'a ramp-up time ≥ 0 in s', 0, LONGEST_RUN);
  const transient = c.number('transient', 100, 'a time ≥ 0 in s before the statistics start', 0, LONGEST_RUN);
  if (ramp > transient) c.fail('ramp', `(${ramp} s) must not be longer than case.transient (${transient} s): the statistics would count the ramp-up.`);
  const duration = c.number('duration', 10800, 'a duration > 0 in s', 0, LONGEST_RUN, true);
  if (duration < 10 * timeStep) c.fail('duration', `(${duration} s) must hold at least 10 steps of case.timeStep (${timeStep} s).`);
  const depth = c.raw('waterDepth');
  const waterDepth = depth === 'infinite' ? Infinity : c.number('waterDepth', Infinity, "a water depth > 0 in m, or 'infinite'", 0, Infinity, true);
  const drift = c.raw('drift');
  if (drift !== undefined && typeof drift !== 'boolean') c.fail('drift', `must be true or false, got ${show(drift)}.`);
  return {
    database: database as string,
    mass: readMass(study, c),
    waterDepth,
    g: c.number('g', 9.81, 'an acceleration > 0 in m/s²', 0, 100, true),
    damping: readDamping(study, c),
    memory: c.choice('memory', 'state-space', ['state-space', 'convolution'] as const),
    timeStep,
    ramp,
    transient,
    duration,
    sea: readSea(study, new Fields(study, 'case.sea', c.block('sea') ?? {}, SEA_FIELDS), axes),
    lines: readLines(study, c),
    drift: drift === undefined ? null : (drift as boolean),
    ...readStatistics(study),
    criteria: readCriteria(study),
  };
}

/** The DOF names of the damping block, in DOF order. */
const DOFS = ['surge', 'sway', 'heave', 'roll', 'pitch', 'yaw'] as const;

/** Fraction of critical damping in roll when the study gives none (viscous roll damping of a ship-shaped hull). */
export const DEFAULT_ROLL_DAMPING = 0.05;

function readDamping(study: Study, c: Fields): TimeDomainSpec['damping'] {
  const f: Fields = new Fields(study, 'case.damping', c.block('damping') ?? {}, DOFS);
  return DOFS.map((dof) => f.number(dof, dof === 'roll' ? DEFAULT_ROLL_DAMPING : 0, 'a fraction of critical damping from 0 to 1 (0.05 = 5 %)', 0, 1)) as TimeDomainSpec['damping'];
}

function readMass(study: Study, c: Fields): TimeDomainBodyMass[] | null {
  const v = c.raw('mass');
  if (v === undefined) return null;
  const list = Array.isArray(v) ? v : [v];
  if (list.length === 0) c.fail('mass', 'must give one body (an object) or one entry per body of the database, got an empty list.');
  return list.map((entry, i) => {
    const path = Array.isArray(v) ? `case.mass[${i}]` : 'case.mass';
    if (!isRecord(entry)) throw invalid(study, path, `must be an object { mass, cog, radiiOfGyration }, got ${show(entry)}.`);
    const f: Fields = new Fields(study, path, entry, MASS_FIELDS);
    if (!f.has('mass')) f.fail('mass', 'must be given: the body mass in kg.');
    const radii = f.point('radiiOfGyration', 'the radii of gyration about the centre of gravity in m');
    if (!radii.every((r) => r > 0)) f.fail('radiiOfGyration', `must be three lengths > 0 in m, got [${radii.join(', ')}].`);
    return { mass: f.number('mass', 0, 'a mass > 0 in kg', 0, Infinity, true), cog: f.point('cog', 'the centre of gravity relative to the body origin in m'), radiiOfGyration: radii };
  });
}

function readSea(study: Study, f: Fields, axes: ReadonlySet<string>): TimeDomainSpec['sea'] {
  const spectrum = f.choice('spectrum', 'jonswap', ['jonswap', 'pierson-moskowitz'] as const);
  for (const key of SEA_PARAMETERS) {
    if (f.has(key) && axes.has(key)) f.fail(key, `is also an axis of the study: give it once (as the axis, or here).`);
  }
  if (spectrum === 'pierson-moskowitz' && (f.has('gamma') || axes.has('gamma'))) f.fail('gamma', "is the JONSWAP peak enhancement: a 'pierson-moskowitz' spectrum has none (it is JONSWAP with gamma 1).");
  for (const key of ['hs', 'tp'] as const) {
    if (!f.has(key) && !axes.has(key)) f.fail(key, `must be given, here or as an axis of the study (${key === 'hs' ? 'significant wave height in m' : 'peak period in s'}).`);
  }
  const given = (key: SeaParameter, fallback: number, what: string, lo: number, hi: number, above = false): number | null =>
    axes.has(key) ? null : f.number(key, fallback, what, lo, hi, above);
  return {
    spectrum,
    components: f.integer('components', 200, 'a whole number of wave components from 1 to 10000', 1, 10000),
    hs: given('hs', NaN, 'a significant wave height ≥ 0 in m', 0, 100),
    tp: given('tp', NaN, 'a peak period > 0 in s', 0, 100, true),
    heading: given('heading', 180, 'a wave direction in deg (travelling to, from the x axis; 180 = head seas)', -720, 720),
    gamma: given('gamma', spectrum === 'jonswap' ? 3.3 : 1, 'a JONSWAP peak enhancement from 1 to 20', 1, 20),
    spreading: given('spreading', 0, 'a cos²ˢ spreading exponent s ≥ 0 (0: long-crested)', 0, 1000),
  };
}

/** Checks an axis value of a sea parameter as {@link readSea} checks the field (the machinery gives the cells). */
export function checkSeaAxis(study: Study, name: SeaParameter, value: number | string): number {
  const bounds: Record<SeaParameter, [number, number, boolean, string]> = {
    hs: [0, 100, false, 'a significant wave height ≥ 0 in m'],
    tp: [0, 100, true, 'a peak period > 0 in s'],
    heading: [-720, 720, false, 'a wave direction in deg'],
    gamma: [1, 20, false, 'a JONSWAP peak enhancement from 1 to 20'],
    spreading: [0, 1000, false, 'a cos²ˢ spreading exponent s ≥ 0'],
  };
  const [lo, hi, above, what] = bounds[name];
  if (typeof value !== 'number' || !Number.isFinite(value) || (above ? !(value > lo) : !(value >= lo)) || value > hi) throw invalid(study, `axes.${name}`, `values must each be ${what}, got ${show(value)}.`);
  return value;
}

function readLines(study: Study, c: Fields): TimeDomainLine[] {
  const mooring = c.block('mooring');
  if (mooring === undefined) return [];
  const m: Fields = new Fields(study, 'case.mooring', mooring, ['lines']);
  const lines = m.raw('lines');
  if (!Array.isArray(lines)) m.fail('lines', `must be a list of lines { fairlead, anchor, length, weight, stiffness }, got ${show(lines)}.`);
  const names = new Set<string>();
  return lines.map((entry, i) => {
    const path = `case.mooring.lines[${i}]`;
    if (!isRecord(entry)) throw invalid(study, path, `must be an object { fairlead, anchor, length, weight, stiffness }, got ${show(entry)}.`);
    const f: Fields = new Fields(study, path, entry, LINE_FIELDS);
    const name = f.raw('name') ?? `line ${i + 1}`;
    if (typeof name !== 'string' || name.trim() === '') f.fail('name', `must be a name, got ${show(name)}.`);
    if (names.has(name)) f.fail('name', `'${name}' is the name of another line: give each line its own.`);
    names.add(name);
    const body = f.raw('body') ?? 0;
    if (!(typeof body === 'string' || (typeof body === 'number' && Number.isInteger(body) && body >= 0))) f.fail('body', `must be a body's name in the database or its index (0, 1 …), got ${show(body)}.`);
    for (const key of ['length', 'weight']) if (!f.has(key)) f.fail(key, `must be given (${key === 'length' ? 'unstretched length in m' : 'submerged weight in N/m'}).`);
    return {
      name,
      body,
      fairlead: f.point('fairlead', 'the fairlead in the body frame in m'),
      anchor: f.point('anchor', 'the anchor in the earth frame in m'),
      length: f.number('length', 0, 'an unstretched length > 0 in m', 0, 1e5, true),
      weight: f.number('weight', 0, 'a submerged weight > 0 in N/m', 0, Infinity, true),
      stiffness: f.number('stiffness', Infinity, 'an axial stiffness EA > 0 in N', 0, Infinity, true),
      breakingLoad: f.number('breakingLoad', Infinity, 'a breaking load > 0 in N', 0, Infinity, true),
    };
  });
}

function readStatistics(study: Study): Pick<TimeDomainSpec, 'channels' | 'statistics'> {
  const s = study.statistics;
  if (s === undefined || s === null) return { channels: null, statistics: [...DEFAULT_TIME_DOMAIN_STATISTICS] };
  if (!isRecord(s)) throw invalid(study, 'statistics', `must be an object { channels, of }, got ${show(s)}.`);
  const f: Fields = new Fields(study, 'statistics', s, ['channels', 'of']);
  const channels = f.raw('channels');
  if (channels !== undefined && (!Array.isArray(channels) || channels.length === 0 || !channels.every((x) => typeof x === 'string' && x !== ''))) {
    f.fail('channels', `must be a non-empty list of channel names (e.g. 'barge.heave', 'line 1 tension'), got ${show(channels)}.`);
  }
  if (channels !== undefined && new Set(channels as string[]).size !== (channels as string[]).length) f.fail('channels', 'names a channel twice.');
  const of = f.raw('of') ?? [...DEFAULT_TIME_DOMAIN_STATISTICS];
  if (!Array.isArray(of) || of.length === 0 || !of.every((x) => (TIME_DOMAIN_STATISTICS as readonly unknown[]).includes(x)) || new Set(of).size !== of.length) {
    f.fail('of', `must be a list of distinct statistics among ${TIME_DOMAIN_STATISTICS.join(', ')}, got ${Array.isArray(of) ? `[${of.map(show).join(', ')}]` : show(of)}.`);
  }
  return { channels: channels === undefined ? null : [...(channels as string[])], statistics: of as TimeDomainStatistic[] };
}

function readCriteria(study: Study): TimeDomainCriterion[] {
  const v = study.criteria;
  if (v === undefined || v === null) return [];
  if (!Array.isArray(v)) throw invalid(study, 'criteria', `must be a list of { column, max } or { column, min }, got ${show(v)}.`);
  return v.map((entry, i) => {
    const path = `criteria[${i}]`;
    if (!isRecord(entry)) throw invalid(study, path, `must be an object { column, min?, max? }, got ${show(entry)}.`);
    const f: Fields = new Fields(study, path, entry, ['column', 'min', 'max']);
    const column = f.raw('column');
    if (typeof column !== 'string' || column === '') f.fail('column', `must be the name of a value column, e.g. 'barge.heave max [m]', got ${show(column)}.`);
    if (!f.has('min') && !f.has('max')) f.fail('max', 'or min must be given: the limit of the column.');
    const min = f.number('min', -Infinity, 'a finite number (the column unit)');
    const max = f.number('max', Infinity, 'a finite number (the column unit)');
    if (min > max) f.fail('min', `(${min}) must not be above max (${max}).`);
    return { column, min, max };
  });
}
