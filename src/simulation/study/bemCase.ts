/**
 * The case block of a panel-method study (`kind: bem`, docs/studies/bem.md): the hulls (a Vessel.js spec meshed at
 * each draft, or a mesh file moved to each draft and cut at the waterline), the headings and the water, checked
 * without reading files (`checkBemStudy`), then loaded (`loadBemCase`): every hull meshed at every draft of the
 * study once per worker, with the mass properties of the floating condition at that draft.
 */
import { VesselHydroError } from '../../errors.js';
import type { BemBody } from '../../hydro/bem/solver.js';
import { meshHydrostatics } from '../../hydro/mesh/hydrostatics.js';
import { meshFromHull } from '../../hydro/mesh/fromHull.js';
import type { PanelMesh } from '../../hydro/mesh/panelMesh.js';
import { rigidBodyMassMatrix } from '../../hydro/massMatrix.js';
import { parseGdf, parseNemohMesh, parseStl, type MeshReadOptions } from '../../io/mesh.js';
import { parseShipSpec } from '../../io/shipSpec.js';
import { Ship } from '../../ship/Ship.js';
import type { WarningHandler } from '../../warnings.js';
import { isRecord } from './grid.js';
import type { Study, StudyLoadContext } from './kind.js';

/** One hull of the case block, as written (lengths [m]). */
export interface BemHullBlock {
  /** A Vessel.js ship spec (.json), meshed with `meshFromHull` at each draft. */
  spec?: string;
  /** A mesh file (.gdf, Nemoh .dat, .stl) with z = 0 its waterline as written; moved to each draft and cut at z = 0. */
  mesh?: string;
  /** Panel size of a spec hull's mesh [m]; default LOA / 20 (at least 0.2 m). */
  panelSize?: number;
  /** Draft of a mesh hull as written [m]: its baseline is at z = −meshDraft; default its lowest vertex. */
  meshDraft?: number;
  /** Vertical centre of gravity KG [m above the baseline]; default a spec's design floating condition's, a mesh's none. */
  kg?: number;
  /** Radii of gyration (kxx, kyy, kzz) about the centre of gravity [m]; default a spec's weight model's, a mesh's none. */
  gyration?: [number, number, number];
}

/** The checked settings of a panel-method study (SI; headings in rad, sorted as the solver sorts them). */
export interface BemSettings {
  /** The hull blocks by name, checked (`case.hulls`). */
  hulls: Readonly<Record<string, BemHullBlock>>;
  /** Headings as written [deg]. */
  headingsDeg: number[];
  /** Water depth [m] (Infinity for deep water). */
  depth: number;
  /** Water density [kg/m³] (default 1025). */
  rho: number;
  /** Gravity [m/s²] (default 9.81). */
  g: number;
  /** Irregular-frequency removal with an interior lid (default true). */
  irregularFrequencyRemoval: boolean;
  /** Far-field mean drift (default false; needs every hull's mass properties). */
  meanDrift: boolean;
  /** The ω = 0 / ∞ added mass, solved by the cell at the shortest period (default false). */
  frequencyLimits: boolean;
  /** The hulls of the study (the `hull` axis, or the case's only hull). */
  hullNames: string[];
  /** The drafts of the study [m] (the `draft` axis), or [null]: each hull at its own draft. */
  drafts: (number | null)[];
  /** The periods of the `period` axis, ascending [s]. */
  periods: number[];
}

/** One hull at one draft: the solver's body and what the results table shows of it. */
export interface BemCondition {
  /** The hull's name (a key of `case.hulls`; the body's name in the database). */
  hull: string;
  /** Draft [m] (the axis value, or the hull's own). */
  draft: number;
  /** The solver's body: the mesh at the draft [m], rotation centre at the waterline, mass properties when known. */
  body: BemBody;
  /** Displaced mass ρ∇ of the mesh [kg]. */
  displacement: number;
}

/** The loaded case: settings and every condition (hull × draft) of the study. */
export interface BemCase {
  /** The study's checked settings. */
  settings: BemSettings;
  /** By {@link bemConditionKey}. */
  conditions: Map<string, BemCondition>;
  /** Receives the warnings of the loads and of the cells' solves. */
  onWarning: WarningHandler;
}

const CASE_KEYS = ['hulls', 'headings', 'depth', 'rho', 'g', 'irregularFrequencyRemoval', 'meanDrift', 'frequencyLimits'];
const HULL_KEYS = ['spec', 'mesh', 'panelSize', 'meshDraft', 'kg', 'gyration'];
/** Axes of the kind. */
export const BEM_AXES = ['hull', 'draft', 'period'];
/** A hull name: a file name (the merged files are named after it). */
const HULL_NAME = /^[A-Za-z0-9_][A-Za-z0-9_.-]{0,63}$/;

/** A `study.invalid` error naming `field`. */
export function invalid(field: string, message: string, extra: { fileName?: string; line?: number; column?: number; cause?: unknown } = {}): VesselHydroError {
  return new VesselHydroError('study.invalid', `${field}: ${message}`, { field, ...extra });
}

/** Key of a (hull, draft) condition in `BemCase.conditions` (draft null: the hull at its own draft, without a `draft` axis). */
export function bemConditionKey(hull: string, draft: number | null): string {
  return `${hull}\u0000${draft ?? ''}`;
}


function positive(v: unknown, field: string, unit: string): number {
  if (typeof v !== 'number' || !(v > 0) || !Number.isFinite(v)) throw invalid(field, `must be a positive finite number of ${unit}, got ${JSON.stringify(v)}.`);
  return v;
}

function optional<T>(block: Record<string, unknown>, key: string, read: (v: unknown) => T, fallback: T): T {
  return block[key] === undefined ? fallback : read(block[key]);
}

function bool(v: unknown, field: string): boolean {
  if (typeof v !== 'boolean') throw invalid(field, `must be true or false, got ${JSON.stringify(v)}.`);
  return v;
}

function unknownKeys(block: Record<string, unknown>, allowed: readonly string[], prefix: string): void {
  for (const key of Object.keys(block)) if (!allowed.includes(key)) throw invalid(`${prefix}.${key}`, `unknown field (known: ${allowed.join(', ')}).`);
}

/** One hull block, checked. */
function checkHull(name: string, v: unknown): BemHullBlock {
  const at = `case.hulls.${name}`;
  if (!HULL_NAME.test(name)) throw invalid(at, 'a hull name must be 1 to 64 letters, digits, "_", "-" or "." (not first): the merged files are named after it.');
  if (!isRecord(v)) throw invalid(at, 'must be an object with `spec` (a Vessel.js ship spec file) or `mesh` (a mesh file).');
  unknownKeys(v, HULL_KEYS, at);
  if ((v.spec === undefined) === (v.mesh === undefined)) throw invalid(at, 'give exactly one of `spec` (a Vessel.js ship spec file) and `mesh` (a .gdf, .dat or .stl file).');
  const file = (key: 'spec' | 'mesh'): string => {
    const f = v[key];
    if (typeof f !== 'string' || f.trim() === '') throw invalid(`${at}.${key}`, `must be a file name (relative to the study file), got ${JSON.stringify(f)}.`);
    if (key === 'mesh' && !/\.(gdf|dat|stl)$/i.test(f)) throw invalid(`${at}.mesh`, `"${f}" is not a .gdf, Nemoh .dat or .stl file.`);
    return f;
  };
  const hull: BemHullBlock = v.spec !== undefined ? { spec: file('spec') } : { mesh: file('mesh') };
  if (v.panelSize !== undefined) {
    if (hull.mesh !== undefined) throw invalid(`${at}.panelSize`, 'applies to `spec` hulls only (a mesh file keeps its panels).');
    hull.panelSize = positive(v.panelSize, `${at}.panelSize`, 'metres');
  }
  if (v.meshDraft !== undefined) {
    if (hull.spec !== undefined) throw invalid(`${at}.meshDraft`, 'applies to `mesh` hulls only (a spec is meshed at each draft).');
    hull.meshDraft = positive(v.meshDraft, `${at}.meshDraft`, 'metres');
  }
  if (v.kg !== undefined) {
    if (typeof v.kg !== 'number' || !Number.isFinite(v.kg)) throw invalid(`${at}.kg`, `must be a finite number of metres above the baseline, got ${JSON.stringify(v.kg)}.`);
    hull.kg = v.kg;
  }
  if (v.gyration !== undefined) {
    const k = v.gyration;
    if (!Array.isArray(k) || k.length !== 3 || !k.every((x) => typeof x === 'number' && x >= 0 && Number.isFinite(x))) throw invalid(`${at}.gyration`, `must be three non-negative radii of gyration [kxx, kyy, kzz] in metres, got ${JSON.stringify(k)}.`);
    hull.gyration = [k[0] as number, k[1] as number, k[2] as number];
  }
  return hull;
}

/** The values of axis `name`, or undefined when the study has no such axis. */
export function axisValues(study: Study, name: string): readonly (number | string)[] | undefined {
  return study.axes.find((a) => a.name === name)?.values;
}

function distinct(values: readonly (number | string)[], field: string): void {
  const seen = new Set<number | string>();
  for (const v of values) {
    if (seen.has(v)) throw invalid(field, `${JSON.stringify(v)} is given twice.`);
    seen.add(v);
  }
}

/** The axes of the study, checked against the case's hulls and water depth. */
function checkAxes(study: Study, hulls: Readonly<Record<string, BemHullBlock>>, depth: number): Pick<BemSettings, 'hullNames' | 'drafts' | 'periods'> {
  for (const axis of study.axes) if (!BEM_AXES.includes(axis.name)) throw invalid(`axes.${axis.name}`, `unknown axis of a bem study (axes: ${BEM_AXES.join(', ')}; headings are the case's \`headings\`, since one solve covers them all).`);
  const names = Object.keys(hulls);
  const hullAxis = axisValues(study, 'hull');
  if (hullAxis === undefined && names.length !== 1) throw invalid('axes.hull', `the case defines ${names.length} hulls (${names.join(', ')}); give a \`hull\` axis naming those to solve.`);
  const hullNames = (hullAxis ?? names).map((h, i) => {
    if (typeof h !== 'string' || !Object.hasOwn(hulls, h)) throw invalid(`axes.hull[${i}]`, `${JSON.stringify(h)} is not a hull of case.hulls (hulls: ${names.join(', ')}).`);
    return h;
  });
  distinct(hullNames, 'axes.hull');
  const draftAxis = axisValues(study, 'draft');
  const drafts = draftAxis === undefined ? [null] : draftAxis.map((d, i) => {
    const draft = positive(d, `axes.draft[${i}]`, 'metres');
    if (draft >= depth) throw invalid(`axes.draft[${i}]`, `draft ${draft} m reaches the seabed (case.depth = ${depth} m).`);
    return draft;
  });
  distinct(drafts.filter((d) => d !== null), 'axes.draft');
  const periodAxis = axisValues(study, 'period');
  if (periodAxis === undefined) throw invalid('axes.period', 'a bem study needs a `period` axis [s]: each cell solves one period.');
  const periods = periodAxis.map((p, i) => positive(p, `axes.period[${i}]`, 'seconds'));
  distinct(periods, 'axes.period');
  return { hullNames, drafts, periods: [...periods].sort((a, b) => a - b) };
}

/**
 * The settings of a panel-method study, checked without reading files.
 * @throws VesselHydroError `study.invalid` naming the first bad field (`case.hulls.barge.panelSize`, `axes.draft[2]` …)
 */
export function bemSettings(study: Study): BemSettings {
  const c = study.case;
  if (!isRecord(c)) throw invalid('case', 'must be an object (hulls, headings, depth, rho, g …).');
  unknownKeys(c, CASE_KEYS, 'case');
  if (study.statistics !== undefined) throw invalid('statistics', 'a bem study has no statistics block (its values are the panel count, displacement and headline coefficients of each cell).');
  if (study.criteria !== undefined) throw invalid('criteria', 'a bem study has no criteria block.');
  if (!isRecord(c.hulls) || Object.keys(c.hulls).length === 0) throw invalid('case.hulls', 'must name at least one hull: { name: { spec: file.json } } or { name: { mesh: file.gdf } }.');
  const hullBlocks = c.hulls;
  const hulls = Object.fromEntries(Object.keys(hullBlocks).map((name) => [name, checkHull(name, hullBlocks[name])]));
  const h = c.headings;
  if (!Array.isArray(h) || h.length === 0) throw invalid('case.headings', `must be a non-empty list of wave headings in degrees (180 = head seas), got ${JSON.stringify(h)}.`);
  const headingsDeg = h.map((x, i) => {
    if (typeof x !== 'number' || !Number.isFinite(x)) throw invalid(`case.headings[${i}]`, `must be a finite number of degrees, got ${JSON.stringify(x)}.`);
    return x;
  });
  distinct(headingsDeg, 'case.headings');
  const depth = optional(c, 'depth', (v) => (v === 'infinite' ? Infinity : positive(v, 'case.depth', 'metres (or "infinite")')), Infinity);
  const settings = {
    hulls,
    headingsDeg,
    depth,
    rho: optional(c, 'rho', (v) => positive(v, 'case.rho', 'kg/m³'), 1025),
    g: optional(c, 'g', (v) => positive(v, 'case.g', 'm/s²'), 9.81),
    irregularFrequencyRemoval: optional(c, 'irregularFrequencyRemoval', (v) => bool(v, 'case.irregularFrequencyRemoval'), true),
    meanDrift: optional(c, 'meanDrift', (v) => bool(v, 'case.meanDrift'), false),
    frequencyLimits: optional(c, 'frequencyLimits', (v) => bool(v, 'case.frequencyLimits'), false),
    ...checkAxes(study, hulls, depth),
  };
  if (settings.meanDrift) {
    for (const name of settings.hullNames) {
      const b = hulls[name]!;
      if (b.mesh !== undefined && (b.kg === undefined || b.gyration === undefined)) throw invalid(`case.hulls.${name}`, 'mean drift needs the free-floating motions: give the mesh hull\'s `kg` and `gyration` (its mass is ρ∇ at each draft).');
    }
  }
  return settings;
}

/** A file's error as a `study.invalid` error naming the case field, keeping the file, line and code. */
function fileError(field: string, file: string, e: unknown): VesselHydroError {
  const code = e instanceof VesselHydroError ? ` [${e.code}]` : '';
  const reason = e instanceof Error ? e.message : String(e);
  return invalid(field, `${file}: ${reason}${code}`, { fileName: e instanceof VesselHydroError && e.fileName !== undefined ? e.fileName : file, ...(e instanceof VesselHydroError && e.line !== undefined && { line: e.line }), ...(e instanceof VesselHydroError && e.column !== undefined && { column: e.column }), cause: e });
}

/** A mesh file's reader: the mesh moved up by `lift` [m] and cut at the waterline (the file's lid kept at lift 0). */
type MeshReader = (lift: number) => PanelMesh;

/** Reads a mesh file (by its extension) once; the reader parses it at each draft. */
async function meshReader(file: string, context: StudyLoadContext): Promise<MeshReader> {
  const fileName = file.split(/[\\/]/).pop()!;
  const options = (lift: number): MeshReadOptions => ({ fileName, onWarning: context.onWarning, offset: [0, 0, lift], clipAtWaterline: true });
  if (/\.stl$/i.test(file)) {
    const bytes = await context.readBytes(file);
    return (lift) => parseStl(bytes, options(lift));
  }
  const text = await context.readText(file);
  return /\.gdf$/i.test(file) ? (lift) => parseGdf(text, options(lift)) : (lift) => parseNemohMesh(text, options(lift));
}

/** A hull's source: a ship or a mesh as read. */
type HullSource = { ship: Ship } | { read: MeshReader; bottom: number };

/** The mass properties at a draft: mass ρ∇, centre of gravity over the centre of buoyancy at KG, radii. */
function bodyAt(name: string, mesh: PanelMesh, draft: number, kg: number | undefined, gyration: readonly [number, number, number] | undefined, settings: BemSettings): BemCondition {
  const hs = meshHydrostatics(mesh, { rho: settings.rho, g: settings.g });
  const displacement = settings.rho * hs.volume;
  const body: BemBody = { name, mesh, rotationCenter: [0, 0, 0] };
  if (kg !== undefined) {
    const [xb, yb] = hs.centerOfBuoyancy;
    let extent = 0;
    for (let i = 0; i < mesh.vertices.length; i++) extent = Math.max(extent, Math.abs(mesh.vertices[i]!));
    // a symmetric hull's centre of buoyancy is off the centreline by round-off only: put the centre of gravity on it
    const cg: [number, number, number] = [xb, Math.abs(yb) < 1e-9 * extent ? 0 : yb, kg - draft];
    body.mass = displacement;
    body.centerOfGravity = cg;
    if (gyration) body.massMatrix = rigidBodyMassMatrix({ mass: displacement, cog: cg, radiiOfGyration: gyration });
  }
  return { hull: name, draft, body, displacement };
}

/** The spec's design floating condition (its draft and KG), or a `study.invalid` error saying what to give instead. */
function designCondition(name: string, ship: Ship): { draft: number; kg: number } {
  try {
    return ship.floatingCondition();
  } catch (e) {
    if (!(e instanceof VesselHydroError)) throw e;
    throw invalid(`case.hulls.${name}.kg`, `the spec's design floating condition, whose KG (and draft without a draft axis) the hull takes, fails: ${e.message} [${e.code}]; give \`kg\` and a \`draft\` axis.`, { cause: e });
  }
}

/** A spec hull at `draftInput` (null: its design draft). */
function specCondition(name: string, block: BemHullBlock, ship: Ship, draftInput: number | null, settings: BemSettings, field: string, onWarning: WarningHandler): BemCondition {
  const hull = ship.structure.hull;
  if (draftInput !== null && draftInput > hull.depth) throw invalid(field, `draft ${draftInput} m of hull "${name}" is above its depth (${hull.depth} m): the deck would be under water.`);
  const design = block.kg === undefined || draftInput === null ? designCondition(name, ship) : null;
  const draft = draftInput ?? design!.draft;
  const panelSize = block.panelSize ?? Math.max(0.2, Math.round((hull.loa / 20) * 10) / 10);
  const mesh = meshFromHull(ship, { draft, panelSize, name, onWarning });
  let gyration = block.gyration;
  if (gyration === undefined) {
    const mp = ship.massProperties();
    const k = (i: number): number => Math.sqrt(i / mp.mass);
    gyration = [k(mp.inertia.ixx), k(mp.inertia.iyy), k(mp.inertia.izz)];
  }
  return bodyAt(name, mesh, draft, block.kg ?? design!.kg, gyration, settings);
}

/** A mesh hull moved to `draftInput` (null: as written) and cut at the waterline. */
function meshCondition(name: string, block: BemHullBlock, source: { read: MeshReader; bottom: number }, draftInput: number | null, settings: BemSettings, field: string): BemCondition {
  const meshDraft = block.meshDraft ?? -source.bottom;
  const draft = draftInput ?? meshDraft;
  const lift = meshDraft - draft;
  const mesh = source.read(lift);
  let top = -Infinity;
  for (let v = 0; v < mesh.vertexCount; v++) top = Math.max(top, mesh.vertices[3 * v + 2]!);
  if (top < -1e-9 * Math.max(1, draft)) throw invalid(field, `draft ${draft} m of hull "${name}" is above the top of its mesh (${meshDraft + top - lift} m above the baseline): the mesh does not reach the waterline there; give a mesh of the whole hull (above z = 0 too) to solve deeper drafts.`);
  return bodyAt(name, mesh, draft, block.kg, block.gyration, settings);
}

/** Throws unless the hull's keel is above the seabed (a mesh hull at its own draft is not checked by the axis). */
function checkSeabed(condition: BemCondition, depth: number, field: string): void {
  const v = condition.body.mesh.vertices;
  let keel = Infinity;
  for (let i = 2; i < v.length; i += 3) keel = Math.min(keel, v[i]!);
  if (!(keel > -depth)) throw invalid(field, `hull "${condition.hull}" at draft ${condition.draft} m reaches z = ${keel} m, at or below the seabed (case.depth = ${depth} m).`);
}

/** Reads a hull's file. */
async function readSource(name: string, block: BemHullBlock, context: StudyLoadContext): Promise<HullSource> {
  const key = block.spec !== undefined ? 'spec' : 'mesh';
  const file = block[key]!;
  const field = `case.hulls.${name}.${key}`;
  try {
    if (block.spec !== undefined) {
      const fileName = file.split(/[\\/]/).pop()!;
      const spec = parseShipSpec(await context.readText(file), { fileName, onWarning: context.onWarning });
      return { ship: new Ship(spec, { fileName, onWarning: context.onWarning }) };
    }
    const read = await meshReader(file, context);
    const mesh = read(0);
    let bottom = Infinity;
    for (let v = 0; v < mesh.vertexCount; v++) bottom = Math.min(bottom, mesh.vertices[3 * v + 2]!);
    return { read, bottom };
  } catch (e) {
    throw fileError(field, file, e);
  }
}

/**
 * Loads the case of a panel-method study: reads every hull's file and builds each hull at each draft of the study
 * (mesh, mass properties), so that a draft no hull can take fails before any cell runs.
 * @throws VesselHydroError `study.invalid` naming the field: a bad case block, a file that cannot be read or parsed
 *   (with its file and line), a draft above a hull's depth or the top of its mesh or that the mesher refuses
 */
export async function loadBemCase(study: Study, context: StudyLoadContext): Promise<BemCase> {
  const settings = bemSettings(study);
  const conditions = new Map<string, BemCondition>();
  for (const name of settings.hullNames) {
    const block = settings.hulls[name]!;
    const source = await readSource(name, block, context);
    settings.drafts.forEach((draft, i) => {
      const field = draft === null ? `case.hulls.${name}` : `axes.draft[${i}]`;
      try {
        const condition = 'ship' in source ? specCondition(name, block, source.ship, draft, settings, field, context.onWarning) : meshCondition(name, block, source, draft, settings, field);
        checkSeabed(condition, settings.depth, field);
        conditions.set(bemConditionKey(name, draft), condition);
      } catch (e) {
        if (!(e instanceof VesselHydroError) || e.code === 'study.invalid') throw e;
        throw invalid(field, `hull "${name}"${draft === null ? '' : ` at draft ${draft} m`}: ${e.message} [${e.code}]`, { cause: e });
      }
    });
  }
  return { settings, conditions, onWarning: context.onWarning };
}
