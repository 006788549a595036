/**
 * The `time-domain` kind of study: an operability study of the user's own case (a hydrodynamic database of one or
 * several bodies, their masses, viscous roll damping, catenary moorings, drift) run in the time domain for every cell
 * of a grid of sea states (Hs, Tp, heading, γ, spreading, replications): `CumminsModel` with radiation memory fitted
 * once per worker, the cell's seeded irregular sea, `Scenario` + `runTimeDomain` and its streaming statistics of
 * every body motion and line tension, and a go / no-go column from the study's criteria. The study file's blocks are
 * read by `timeDomainCase.ts` and documented in docs/studies/time-domain.md.
 */
import { VesselHydroError } from '../../errors.js';
import type { WarningHandler } from '../../warnings.js';
import type { Channel } from '../../channel.js';
import type { Matrix } from '../../math/matrix.js';
import { Environment } from '../../environment/environment.js';
import { irregularSea, type IrregularSea } from '../../environment/irregular.js';
import { cos2sSpreading, jonswapSpectrum } from '../../environment/spectra.js';
import type { HydroDatabase } from '../../hydro/database.js';
import { DOF_NAMES } from '../../hydro/dofs.js';
import { DriftLoads } from '../../hydro/drift.js';
import { criticalDampingMatrix } from '../../hydro/frequency.js';
import { blockDiagonal, rigidBodyMassMatrix } from '../../hydro/massMatrix.js';
import { CouplingLoads } from '../../mooring/couplings.js';
import { MooringError } from '../../mooring/errors.js';
import { MooringSystem } from '../../mooring/system.js';
import { CumminsModel } from '../../motion/cummins/model.js';
import type { CumminsModelOptions } from '../../motion/cummins/options.js';
import type { LoadFunction } from '../../motion/model.js';
import { fitRadiationStateSpace } from '../../motion/radiation/fit.js';
import type { RadiationStateSpace } from '../../motion/radiation/stateSpace.js';
import { runTimeDomain } from '../runTimeDomain.js';
import { Scenario } from '../scenario.js';
import type { Sink } from '../sink.js';
import { StreamingStatistics, type ChannelSummary } from '../streamingStatistics.js';
import { mostProbableMaximum } from '../../motion/rao/spectralStatistics.js';
import type { CellOutput, Study, StudyAxisInfo, StudyCell, StudyColumn, StudyKind, StudyLoadContext } from './kind.js';
import { mooredEquilibrium } from './timeDomainEquilibrium.js';
import { checkSeaAxis, invalid, readTimeDomainSpec, SEA_PARAMETERS, type SeaParameter, type TimeDomainSpec, type TimeDomainStatistic } from './timeDomainCase.js';

/** The units of the six motion channels of a body: displacements [m], rotations [deg]. */
const MOTION_UNITS = ['m', 'm', 'm', 'deg', 'deg', 'deg'] as const;

/** A time-domain study's case, loaded once per worker and shared by its cells. */
export interface TimeDomainCase {
  /** The checked study file. */
  readonly spec: TimeDomainSpec;
  /** The database of the bodies. */
  readonly database: HydroDatabase;
  /** Rigid-body mass matrix of every body (6N×6N) [kg, kg·m, kg·m²]. */
  readonly mass: Matrix;
  /** External damping Bᴱ: the database's plus the case's fractions of critical (6N×6N) [N·s/m, N·m·s/rad]. */
  readonly externalDamping: Matrix;
  /** External stiffness Cᴱ of the database (a WAMIT `.frc`/`.mmx`), or null. */
  readonly externalStiffness: Matrix | null;
  /** The radiation memory fitted once (memory `'state-space'`), or null (convolution). */
  readonly radiation: RadiationStateSpace | null;
  /** True when the cells run with mean and slowly varying drift loads. */
  readonly drift: boolean;
  /** The body index of each mooring line. */
  readonly lineBodies: readonly number[];
  /** Earth-frame poses the cells start from (6N): the static equilibrium of the lines, or the rest poses without lines. */
  readonly start: Float64Array;
  /** Every channel of a run: each body's six motions, then each line's tension. */
  readonly channels: readonly Channel[];
  /** Indices into {@link channels} of the channels the statistics give, in column order. */
  readonly selected: readonly number[];
  /** Water depth and g of the cells' seas. */
  readonly environment: Environment;
  /** Receives the warnings of the runs. */
  readonly onWarning: WarningHandler;
}

/** The axes of a time-domain study. */
const AXES: Readonly<Record<string, StudyAxisInfo>> = Object.freeze({
  hs: { description: 'significant wave height', unit: 'm', type: 'number' },
  tp: { description: 'spectral peak period', unit: 's', type: 'number' },
  heading: { description: 'wave direction, travelling to, from the earth x axis (180 = head seas)', unit: 'deg', type: 'number' },
  gamma: { description: 'JONSWAP peak enhancement factor', unit: '', type: 'number' },
  spreading: { description: 'cos²ˢ directional spreading exponent s (0 = long-crested)', unit: '', type: 'number' },
  replication: { description: 'replication (another seed of the same sea state)', unit: '', type: 'number' },
});

/** The unit of a channel named `name` of a time-domain study (`<body>.<dof>` or `<line> tension`), or null. */
function channelUnit(name: string): string | null {
  if (name.endsWith(' tension')) return 'N';
  const dot = name.lastIndexOf('.');
  const dof = DOF_NAMES.indexOf(name.slice(dot + 1) as (typeof DOF_NAMES)[number]);
  return dot > 0 && dof >= 0 ? MOTION_UNITS[dof]! : null;
}

/** The value and go columns of `spec` for the selected channels. */
function columnsOf(study: Study, spec: TimeDomainSpec, channels: readonly Channel[]): StudyColumn[] {
  const columns: StudyColumn[] = [];
  for (const channel of channels) for (const stat of spec.statistics) columns.push({ name: `${channel.name} ${stat} [${channel.unit}]`, role: 'value', type: 'number' });
  spec.criteria.forEach((criterion, i) => {
    if (!columns.some((c) => c.name === criterion.column)) {
      throw invalid(study, `criteria[${i}].column`, `'${criterion.column}' is not a column of the study; its columns are ${columns.slice(0, 8).map((c) => `'${c.name}'`).join(', ')}${columns.length > 8 ? ' …' : ''}.`);
    }
  });
  if (spec.criteria.length > 0) columns.push({ name: 'go', role: 'go', type: 'number' });
  return columns;
}

/**
 * The kind `time-domain` (see the module comment and docs/studies/time-domain.md): axes `hs` [m], `tp` [s],
 * `heading` [deg], `gamma`, `spreading`, `replication`; columns `<channel> <statistic> [<unit>]` and `go`.
 */
export const timeDomainStudy: StudyKind<TimeDomainCase> = Object.freeze({
  name: 'time-domain',
  axes: AXES,
  check(study: Study): void {
    readTimeDomainSpec(study);
    for (const axis of study.axes) {
      if ((SEA_PARAMETERS as readonly string[]).includes(axis.name)) for (const v of axis.values) checkSeaAxis(study, axis.name as SeaParameter, v);
    }
  },
  columns(study: Study, c?: TimeDomainCase): StudyColumn[] {
    if (c) return columnsOf(study, c.spec, c.selected.map((i) => c.channels[i]!));
    const spec = readTimeDomainSpec(study);
    if (spec.channels === null) {
      throw invalid(study, 'statistics.channels', "are named after the database's bodies: the columns of a study without statistics.channels need the loaded case (columns(study, case)).");
    }
    return columnsOf(study, spec, spec.channels.map((name, i) => {
      const unit = channelUnit(name);
      if (unit === null) throw invalid(study, `statistics.channels[${i}]`, `'${name}' is not a channel: give '<body>.<surge|sway|heave|roll|pitch|yaw>' or '<line name> tension'.`);
      return { name, unit };
    }));
  },
  load: loadTimeDomainCase,
  run: runTimeDomainCell,
});

/**
 * Reads the database of `study` through `context` and builds what every cell shares: masses, the start poses
 * (the lines' static equilibrium), external damping (the database's plus the case's fractions of critical damping,
 * with the lines' stiffness at the start), the state-space radiation memory (fitted once), the channels.
 * @throws VesselHydroError `study.invalid` for a bad study, a database without the masses or drift it needs, a line on
 *   an unknown body or out of reach at rest, or a channel or criterion column that does not exist; the database
 *   reader's and the fit's errors
 */
export async function loadTimeDomainCase(study: Study, context: StudyLoadContext): Promise<TimeDomainCase> {
  timeDomainStudy.check(study);
  const spec = readTimeDomainSpec(study);
  const database = await context.readDatabase(spec.database);
  const mass = massOf(study, spec, database);
  const lineBodies = spec.lines.map((line, i) => bodyIndex(study, database, line.body, i));
  const stiffness = database.forceMatrices?.externalStiffness ?? null;
  const { start, mooringStiffness } = mooringStart(study, spec, database, lineBodies, stiffness, context.onWarning);
  if (spec.drift === true && !database.hasMeanDrift) throw invalid(study, 'case.drift', `is true but ${spec.database} has no mean drift coefficients (a WAMIT .8 or .9, or a solver's drift): remove it or give a database with drift.`);
  const drift = spec.drift ?? (database.hasMeanDrift && spec.lines.length > 0);
  if (drift && spec.lines.length === 0) {
    context.onWarning({ code: 'study.drift-unmoored', message: `${study.fileName}: drift loads on a body without mooring lines push it away without bound (nothing restores surge, sway and yaw); add case.mooring or set case.drift to false.` });
  }
  const channels = channelsOf(database, spec);
  const selected = selectedChannels(study, spec, channels);
  const c: TimeDomainCase = {
    spec,
    database,
    mass,
    externalDamping: dampingOf(database, mass, spec.damping, sumMatrices(stiffness, mooringStiffness)),
    externalStiffness: stiffness,
    radiation: spec.memory === 'state-space' ? fitRadiationStateSpace(database, { onWarning: context.onWarning }) : null,
    drift,
    lineBodies,
    start,
    channels,
    selected,
    environment: new Environment({ g: spec.g, depth: spec.waterDepth }),
    onWarning: context.onWarning,
  };
  timeDomainStudy.columns(study, c);
  // A model in calm water checks what the cells' models will be built from (masses, database, memory) before any run.
  new CumminsModel(modelOptions(c, []));
  return c;
}

/**
 * Where the cells start — the static equilibrium of the lines ({@link mooredEquilibrium}), else (with the warning
 * `study.no-equilibrium`) the rest poses — and the lines' stiffness there (undefined without lines).
 * @throws VesselHydroError `study.invalid` on `case.mooring.lines` for lines that cannot be solved at rest
 */
function mooringStart(study: Study, spec: TimeDomainSpec, database: HydroDatabase, lineBodies: readonly number[], stiffness: Matrix | null, onWarning: WarningHandler): { start: Float64Array; mooringStiffness: Matrix | undefined } {
  const rest = restPoses(database);
  const coupling = couplingOf(spec, lineBodies, database.bodyCount, onWarning);
  if (!coupling) return { start: rest, mooringStiffness: undefined };
  try {
    coupling.update(rest);
  } catch (error) {
    if (!(error instanceof MooringError)) throw error;
    throw invalid(study, 'case.mooring.lines', `cannot be solved at rest (${error.message}); check the fairleads (body frame), anchors (earth frame) and lengths in m.`);
  }
  const found = equilibriumOf(sumMatrices(database.restoring, stiffness ?? undefined)!, coupling, rest);
  if (!found) {
    onWarning({ code: 'study.no-equilibrium', message: `${study.fileName}: the lines of case.mooring hold the bodies in no static equilibrium the search reaches from their rest positions (a single line, or lines that all pull one way, balance only where they hang slack); the cells start at rest and the bodies move under the lines' pull.` });
    coupling.update(rest);
  }
  const start = found ?? rest;
  return { start, mooringStiffness: coupling.stiffness(start) };
}

/** Mass matrices from the study file (rigidBodyMassMatrix of each body) or from the database's bodies. */
function massOf(study: Study, spec: TimeDomainSpec, db: HydroDatabase): Matrix {
  if (spec.mass === null) {
    const missing = db.bodies.filter((b) => b.massMatrix === null).map((b) => `'${b.name}'`);
    if (missing.length > 0) throw invalid(study, 'case.mass', `must be given: ${spec.database} has no mass matrix for ${missing.join(', ')} (give case.mass: { mass, cog, radiiOfGyration } per body, or a database with mass matrices, e.g. a WAMIT .mmx).`);
    return blockDiagonal(db.bodies.map((b) => b.massMatrix!));
  }
  if (spec.mass.length !== db.bodyCount) throw invalid(study, 'case.mass', `gives ${spec.mass.length} bodies but ${spec.database} has ${db.bodyCount} (${db.bodies.map((b) => `'${b.name}'`).join(', ')}): give one entry per body, in the database's order.`);
  return blockDiagonal(spec.mass.map((m) => rigidBodyMassMatrix({ mass: m.mass, cog: m.cog, radiiOfGyration: m.radiiOfGyration })));
}

/** The index of a line's body given by name or index. */
function bodyIndex(study: Study, db: HydroDatabase, body: string | number, line: number): number {
  const index = typeof body === 'number' ? body : db.bodies.findIndex((b) => b.name === body);
  if (index < 0 || index >= db.bodyCount) throw invalid(study, `case.mooring.lines[${line}].body`, `${typeof body === 'number' ? `${body}` : `'${body}'`} is not a body of the database (its bodies: ${db.bodies.map((b, i) => `${i} '${b.name}'`).join(', ')}).`);
  return index;
}

/** The earth-frame rest pose of every body origin (the database frame is the earth frame). */
function restPoses(db: HydroDatabase): Float64Array {
  const pose = new Float64Array(db.dofCount);
  db.bodies.forEach((b, i) => pose.set(b.origin, 6 * i));
  return pose;
}

/** Fresh mooring lines of the case (each run has its own: they keep warm starts and broken flags), or null. */
function couplingOf(spec: TimeDomainSpec, lineBodies: readonly number[], bodyCount: number, onWarning: WarningHandler): CouplingLoads | null {
  if (spec.lines.length === 0) return null;
  const mooring = [];
  for (let body = 0; body < bodyCount; body++) {
    const lines = spec.lines.filter((_, i) => lineBodies[i] === body);
    if (lines.length === 0) continue;
    mooring.push({ body, system: new MooringSystem(lines.map((l) => ({ fairlead: l.fairlead, anchor: l.anchor, length: l.length, weight: l.weight, ea: l.stiffness })), { names: lines.map((l) => l.name), breakingLoad: lines.map((l) => l.breakingLoad), onWarning }) });
  }
  return new CouplingLoads({ bodyCount, mooring });
}

/** A + B for matrices that may be missing. */
function sumMatrices(a: Matrix | null, b: Matrix | undefined): Matrix | undefined {
  if (!a) return b;
  if (!b) return a;
  return a.map((row, i) => row.map((v, j) => v + b[i]![j]!));
}

/** The database's external damping plus `fractions` of critical in each DOF of every body (criticalDampingMatrix). */
function dampingOf(db: HydroDatabase, mass: Matrix, fractions: TimeDomainSpec['damping'], stiffness: Matrix | undefined): Matrix {
  const percent = Array.from({ length: db.dofCount }, (_, dof) => 100 * fractions[dof % 6]!);
  return sumMatrices(db.forceMatrices?.externalDamping ?? null, criticalDampingMatrix(db, mass, percent, stiffness))!;
}

/** Each body's six motions (from rest; rotations in deg), then each line's fairlead tension. */
function channelsOf(db: HydroDatabase, spec: TimeDomainSpec): Channel[] {
  const channels: Channel[] = [];
  for (const body of db.bodies) DOF_NAMES.forEach((dof, d) => channels.push({ name: `${body.name}.${dof}`, unit: MOTION_UNITS[d]! }));
  for (const line of spec.lines) channels.push({ name: `${line.name} tension`, unit: 'N' });
  return channels;
}

/** The indices of the channels the statistics block asks for (all by default). */
function selectedChannels(study: Study, spec: TimeDomainSpec, channels: readonly Channel[]): number[] {
  if (spec.channels === null) return channels.map((_, i) => i);
  return spec.channels.map((name, i) => {
    const index = channels.findIndex((c) => c.name === name);
    if (index < 0) throw invalid(study, `statistics.channels[${i}]`, `'${name}' is not a channel of the case; its channels are ${channels.map((c) => `'${c.name}'`).join(', ')}.`);
    return index;
  });
}

/** The sea-state parameters of `cell`: its axis values, else the case's. */
function seaParameters(c: TimeDomainCase, cell: StudyCell): Record<SeaParameter, number> {
  const out = {} as Record<SeaParameter, number>;
  for (const key of SEA_PARAMETERS) {
    const v = cell.values[key];
    out[key] = typeof v === 'number' ? v : c.spec.sea[key]!;
  }
  return out;
}

/** The seeded irregular sea of `cell` (the spectrum of the case, the cell's parameters and seed). */
export function timeDomainSea(c: TimeDomainCase, cell: StudyCell): IrregularSea {
  const p = seaParameters(c, cell);
  const spectrum = jonswapSpectrum({ hs: p.hs, tp: p.tp, gamma: p.gamma }, { onWarning: c.onWarning, environment: c.environment });
  return irregularSea(spectrum, {
    count: c.spec.sea.components,
    seed: cell.seed,
    heading: (p.heading * Math.PI) / 180,
    environment: c.environment,
    onWarning: c.onWarning,
    ...(p.spreading > 0 ? { spreading: cos2sSpreading(p.spreading) } : {}),
  });
}

/**
 * Warnings a CumminsModel gives when it is built, from the database alone: the calm-water model of the load reports
 * them, the cells' models (built from the same database and memory) do not repeat them.
 */
const CONSTRUCTION_WARNINGS: ReadonlySet<string> = new Set(['cummins.negative-damping', 'cummins.fit-tolerance']);

/**
 * The options of the model of a cell of `c` with `loads` in `sea`, or (no sea) of the load's calm-water model, which
 * alone reports the {@link CONSTRUCTION_WARNINGS}.
 */
function modelOptions(c: TimeDomainCase, loads: readonly LoadFunction[], sea?: IrregularSea): CumminsModelOptions {
  const onWarning: WarningHandler = !sea ? c.onWarning : (w) => {
    if (!CONSTRUCTION_WARNINGS.has(w.code)) c.onWarning(w);
  };
  return {
    database: c.database,
    mass: c.mass,
    externalDamping: c.externalDamping,
    ...(c.externalStiffness ? { externalStiffness: c.externalStiffness } : {}),
    memory: c.spec.memory,
    ...(sea ? { waves: sea } : {}),
    loads,
    rampDuration: c.spec.ramp,
    timeStep: c.spec.timeStep,
    onWarning,
    ...(c.radiation ? { radiation: c.radiation } : {}),
    ...(c.lineBodies.length > 0 ? { initialState: { pose: c.start } } : {}),
  };
}

/** {@link mooredEquilibrium}, null also when the lines cannot be solved on the way or the system is singular. */
function equilibriumOf(restoring: Matrix, coupling: CouplingLoads, rest: Float64Array): Float64Array | null {
  try {
    return mooredEquilibrium(restoring, coupling, rest);
  } catch (error) {
    if (error instanceof VesselHydroError) return null;
    throw error;
  }
}

/**
 * The scenario of one cell: a fresh model, fresh mooring lines and drift loads on the cell's sea, channels sampled at
 * every step (motions from rest, rotations in deg, line tensions at the step's poses).
 */
export function timeDomainScenario(c: TimeDomainCase, cell: StudyCell): Scenario {
  const { spec, database } = c;
  const sea = timeDomainSea(c, cell);
  const coupling = couplingOf(spec, c.lineBodies, database.bodyCount, c.onWarning);
  const loads: LoadFunction[] = [];
  if (coupling) loads.push(coupling.addLoads);
  if (c.drift) loads.push(new DriftLoads({ database, sea, rampDuration: spec.ramp, onWarning: c.onWarning }).addLoads);
  const model = new CumminsModel(modelOptions(c, loads, sea));
  const rest = restPoses(database);
  const n = database.dofCount;
  const toDeg = 180 / Math.PI;
  const sample = (scenario: Scenario, out: Float64Array): void => {
    const poses = scenario.poses;
    for (let k = 0; k < n; k++) out[k] = (poses[k]! - rest[k]!) * (k % 6 >= 3 ? toDeg : 1);
    if (!coupling) return;
    coupling.update(poses);
    for (let i = 0; i < coupling.lineTensions.length; i++) out[n + i] = coupling.lineTensions[i]!;
  };
  return new Scenario({
    bodies: database.bodies.map((b) => ({ name: b.name })),
    model,
    clock: { fixedStep: spec.timeStep },
    record: { interval: spec.transient + spec.duration, capacity: 2, motions: false, extraChannels: c.channels, sample },
  });
}

/**
 * Streaming statistics of the channels' rates of change, from the finite differences of consecutive samples (the
 * σ of ẋ behind the zero-crossing period Tz = 2π σ_x / σ_ẋ, Rice 1944). Allocates nothing per sample.
 */
class RateStatistics implements Sink {
  readonly rates: StreamingStatistics;
  private readonly previous: Float64Array;
  private readonly rate: Float64Array;
  private previousTime = NaN;

  constructor(channelCount: number, from: number) {
    this.rates = new StreamingStatistics({ channelCount, from });
    this.previous = new Float64Array(channelCount);
    this.rate = new Float64Array(channelCount);
  }

  record(time: number, values: ArrayLike<number>): void {
    const dt = time - this.previousTime;
    if (dt > 0) {
      for (let k = 0; k < this.rate.length; k++) this.rate[k] = (values[k]! - this.previous[k]!) / dt;
      this.rates.record(time, this.rate);
    }
    for (let k = 0; k < this.rate.length; k++) this.previous[k] = values[k]!;
    this.previousTime = time;
  }

  clear(): void {
    this.rates.clear();
    this.previousTime = NaN;
  }
}

/**
 * Statistic `stat` of channel `i`: its summary's, or for `mpm` the most probable maximum of the duration D,
 * mean + σ √(2 ln(D/Tz)) with Tz = 2π σ/σ_ẋ (narrow-banded Gaussian, Rayleigh maxima: Ochi 1998 eq. 8.27,
 * DNV-RP-C205 (2021) eq. 3.5.10.2; the mean when fewer than one cycle fits).
 */
function statisticOf(summary: ChannelSummary, stat: TimeDomainStatistic, rates: RateStatistics | null, i: number, duration: number): number {
  if (stat !== 'mpm') return summary[stat];
  const rateStd = rates!.rates.std(i);
  return summary.mean + mostProbableMaximum(summary.std * summary.std, rateStd * rateStd, duration);
}

/**
 * Runs one cell: {@link timeDomainScenario} for `transient + duration`, the statistics of the selected channels after
 * the transient, and `go` (1 when every criterion holds, else 0; a NaN value fails its criterion).
 */
export function runTimeDomainCell(c: TimeDomainCase, cell: StudyCell, _study: Study, onProgress?: (fraction: number) => void): CellOutput {
  const { spec } = c;
  const scenario = timeDomainScenario(c, cell);
  const rates = spec.statistics.includes('mpm') ? new RateStatistics(c.channels.length, scenario.time + spec.transient) : null;
  if (rates) scenario.addSink(rates);
  const result = runTimeDomain(scenario, { transient: spec.transient, duration: spec.duration, ...(onProgress ? { onProgress } : {}) });
  const values: Record<string, number> = {};
  for (const i of c.selected) {
    const channel = c.channels[i]!;
    for (const stat of spec.statistics) values[`${channel.name} ${stat} [${channel.unit}]`] = statisticOf(result.statistics[i]!, stat, rates, i, spec.duration);
  }
  if (c.spec.criteria.length > 0) values.go = c.spec.criteria.every((k) => values[k.column]! >= k.min && values[k.column]! <= k.max) ? 1 : 0;
  return { values };
}
