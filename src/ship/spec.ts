/**
 * Ship specification in the Vessel.js format (shiplab/vesseljs): types, the typed `SpecError`, and
 * `validateShipSpec`, which validates a parsed JSON value once and returns it unchanged (a deep copy) as a
 * `ShipSpec`. The reader of files (`parseShipSpec`, JSON text with file names) is in `io/shipSpec.ts`.
 *
 * Units (CONVENTIONS.md): lengths in m, densities in kg/m³, masses (`lightweight`) in kg. Coordinates in the spec
 * frame: x from the aft end of the hull, y from the centreline (positive to port), z from the baseline.
 *
 * Keys this library does not use (`header`, `style`, `file3D`, `capabilities`, `appendices`, …) are kept as they
 * are, so that `new Ship(validateShipSpec(x)).toSpec()` equals `x`.
 */

import { VesselHydroError } from '../errors.js';
import type { WarningHandler } from '../warnings.js';

/** A JSON value (what `JSON.parse` returns). */
export type JsonValue = null | boolean | number | string | JsonValue[] | { [key: string]: JsonValue };

/**
 * A numeric field that real Vessel.js files sometimes leave as an empty string (e.g. `"speed": ""`).
 * Vessel.js's arithmetic turns `""` into 0; this library does the same and documents it where it matters.
 */
export type NumberOrBlank = number | '';

/** Hull attributes. LOA, BOA and Depth are required; the others are optional. */
export interface HullAttributesSpec {
  /** Length overall [m]; stations are fractions of it. */
  LOA: number;
  /** Breadth overall [m]; half-breadths are fractions of BOA/2. */
  BOA: number;
  /** Moulded depth [m]; waterlines are fractions of it. */
  Depth: number;
  /** Aft perpendicular position [m from the aft end]; optional (default: aft end of the waterline). */
  APP?: number;
  /** Whether the hull has a bulb (informative only; default false). */
  bulb?: boolean | JsonValue;
  /** Whether the hull has a transom (informative only; default false). */
  transom?: boolean | JsonValue;
  /** Prismatic length ratio used by closed-form motion models (optional; default 0.6 where a model needs it). */
  prismaticLengthRatio?: number;
  /** Other keys, kept as given (round-trip through `toSpec()`). */
  [key: string]: unknown;
}

/** Table of offsets. */
export interface HalfBreadthsSpec {
  /** Waterline heights as fractions of Depth, increasing, ≥ 0 (may exceed 1 above the deck line); two equal entries make a horizontal step. */
  waterlines: number[];
  /** Station positions as fractions of LOA from the aft end, increasing, ≥ 0; two equal entries make a vertical step. */
  stations: number[];
  /** `table[iWaterline][iStation]`: half-breadth as a fraction of BOA/2, ≥ 0; `null` = no hull at that point. */
  table: (number | null)[][];
  /** Other keys, kept as given (round-trip through `toSpec()`). */
  [key: string]: unknown;
}

/** `structure.hull`. */
export interface HullSpec {
  /** Main dimensions (LOA, BOA, Depth [m]) and flags. */
  attributes: HullAttributesSpec;
  /** Table of offsets, as fractions of LOA, Depth and BOA/2. */
  halfBreadths: HalfBreadthsSpec;
  /** Other keys, kept as given (round-trip through `toSpec()`). */
  [key: string]: unknown;
}

/** A deck plate: its mass is the hull's waterplane area at mid-thickness inside the bounds × thickness × density. */
export interface DeckSpec {
  /** Height of the deck's lower face above the baseline [m]. */
  zFloor: number;
  /** Plate thickness [m]. */
  thickness: number;
  /** Aft and forward ends [m from the aft end]. */
  xAft: number;
  /** Forward end [m from the aft end]. */
  xFwd: number;
  /** Transverse centre [m, positive to port] and breadth [m] of the bounding box. */
  yCentre: number;
  /** Breadth of the bounding box [m]. */
  breadth: number;
  /** Material density [kg/m³]. */
  density: number;
  /** Other keys, kept as given (round-trip through `toSpec()`). */
  [key: string]: unknown;
}

/** A transverse bulkhead: its mass is the hull's section area at mid-thickness × thickness × density. */
export interface BulkheadSpec {
  /** Aft face position [m from the aft end]. */
  xAft: number;
  /** Plate thickness [m]. */
  thickness: number;
  /** Material density [kg/m³]. */
  density: number;
  /** Other keys, kept as given (round-trip through `toSpec()`). */
  [key: string]: unknown;
}

/** `structure`. Decks and bulkheads may be absent (no plates). */
export interface StructureSpec {
  /** The hull: attributes and table of offsets. */
  hull: HullSpec;
  /** Deck plates by name. */
  decks?: { [name: string]: DeckSpec };
  /** Transverse bulkheads by name. */
  bulkheads?: { [name: string]: BulkheadSpec };
  /** Other keys, kept as given (round-trip through `toSpec()`). */
  [key: string]: unknown;
}

/** How a tank's centre of gravity moves with its fullness. */
export interface FullnessCGMappingSpec {
  /** Fullness values in [0, 1], strictly increasing. */
  fullnesses: number[];
  /** Centre of gravity [x, y, z] of the whole object [m] at each fullness, relative to (xCentre, yCentre, zBase). */
  cgs: [number, number, number][];
  /** Other keys, kept as given (round-trip through `toSpec()`). */
  [key: string]: unknown;
}

/** Weight of a base object: mass = lightweight + contentDensity × volumeCapacity × fullness [kg]. */
export interface WeightInformationSpec {
  /** Empty mass [kg]. */
  lightweight: number;
  /** Density of the content [kg/m³] (optional; default 0). */
  contentDensity?: number;
  /** Content volume when full [m³] (optional; default 0). */
  volumeCapacity?: number;
  /** Centre of gravity as a function of fullness (takes precedence over `cg`). */
  fullnessCGMapping?: FullnessCGMappingSpec;
  /** Fixed centre of gravity [x, y, z] relative to (xCentre, yCentre, zBase) [m]. */
  cg?: [number, number, number];
  /** Other keys, kept as given (round-trip through `toSpec()`). */
  [key: string]: unknown;
}

/** A base object: a kind of object (tank, crane, winch) that derived objects place in the ship. */
export interface BaseObjectSpec {
  /** Identifier that derived objects name in their `baseObject`. */
  id: string;
  /** Box dimensions [m]: length along x, breadth along y, height along z (optional). */
  boxDimensions?: { length: number; breadth: number; height: number; [key: string]: unknown };
  /** Empty mass [kg], content and centre of gravity. */
  weightInformation: WeightInformationSpec;
  /** Default state of every derived object of this base (e.g. `{ fullness: 0.5 }`). */
  baseState?: { fullness?: NumberOrBlank; [key: string]: unknown };
  /** Free-form labels, kept as given. */
  affiliations?: { [key: string]: JsonValue };
  /** Other keys, kept as given (round-trip through `toSpec()`). */
  [key: string]: unknown;
}

/** Placement of a derived object [m, spec frame]: centre in x and y, base (bottom) in z. */
export interface ReferenceStateSpec {
  /** Longitudinal centre [m from the aft end]. */
  xCentre: number;
  /** Transverse centre [m from the centreline, port +]. */
  yCentre: number;
  /** Bottom [m above the baseline]. */
  zBase: number;
  /** Other keys, kept as given (round-trip through `toSpec()`). */
  [key: string]: unknown;
}

/** A derived object: one instance of a base object at a position. */
export interface DerivedObjectSpec {
  /** Identifier, used by `objectOverrides.derivedByID`; the last entry with an id counts in weights. */
  id: string;
  /** Id of its base object, or (as Vessel.js also accepts) an inline base object of its own. */
  baseObject: string | BaseObjectSpec;
  /** Where the object sits [m, spec frame]. */
  referenceState: ReferenceStateSpec;
  /** Free-form labels; `group` is used by `designState.objectOverrides.derivedByGroup`. */
  affiliations?: { group?: string; [key: string]: unknown };
  /** Other keys, kept as given (round-trip through `toSpec()`). */
  [key: string]: unknown;
}

/** One override record: keys that exist in an object's state (fullness, xCentre, …) get these values. */
export type ObjectOverrideSpec = { fullness?: NumberOrBlank; exists?: boolean; [key: string]: unknown };

/** Load state overrides, applied in this order (later wins): common, baseByID, derivedByGroup, derivedByID. */
export interface ObjectOverridesSpec {
  /** Applied to every derived object. */
  common?: ObjectOverrideSpec;
  /** Applied to the derived objects of a base object, by base id. */
  baseByID?: { [baseId: string]: ObjectOverrideSpec };
  /** Applied to the derived objects whose `affiliations.group` matches, by group. */
  derivedByGroup?: { [group: string]: ObjectOverrideSpec };
  /** Applied to one derived object, by its id. */
  derivedByID?: { [derivedId: string]: ObjectOverrideSpec };
  /** Other keys, kept as given (round-trip through `toSpec()`). */
  [key: string]: unknown;
}

/**
 * Design parameters used by the parametric hull steel weight (Watson–Gilfillan): structural weight coefficient
 * `K` (gives tonnes), `LWL_design` [m], `Draft_design` [m], `Cb_design`, `speed` [knots].
 */
export interface CalculationParametersSpec {
  /** Structural weight coefficient K of the hull steel formula [-] (gives tonnes); blank or 0: no hull steel. */
  K?: NumberOrBlank;
  /** Design waterline length [m]. */
  LWL_design?: NumberOrBlank;
  /** Design draft [m]. */
  Draft_design?: NumberOrBlank;
  /** Design block coefficient [-]. */
  Cb_design?: NumberOrBlank;
  /** Design speed [knots] (not m/s: the formula is in knots, as in Vessel.js). */
  speed?: NumberOrBlank;
  /** Other keys, kept as given (round-trip through `toSpec()`). */
  [key: string]: unknown;
}

/** A ship state specification (`designState`). */
export interface ShipStateSpec {
  /** Design parameters of the hull steel weight. */
  calculationParameters?: CalculationParametersSpec;
  /** Fullness and existence of derived objects in this state. */
  objectOverrides?: ObjectOverridesSpec;
  /** Other keys, kept as given (round-trip through `toSpec()`). */
  [key: string]: unknown;
}

/**
 * A whole specification. `attributes` may carry the vessel-hydro extension
 * `radiiOfGyration: { kxx, kyy, kzz }` [m, about the centre of gravity], used by `Ship.massProperties`.
 */
export interface ShipSpec {
  /** Free-form ship attributes; `radiiOfGyration: { kxx, kyy, kzz }` [m] is read when present. */
  attributes?: { [key: string]: JsonValue };
  /** The design load state (default: empty). */
  designState?: ShipStateSpec;
  /** Hull, decks and bulkheads. */
  structure: StructureSpec;
  /** Kinds of objects (tanks, cranes …) by id. */
  baseObjects: BaseObjectSpec[];
  /** Placed instances of the base objects. */
  derivedObjects: DerivedObjectSpec[];
  /** Other keys, kept as given (round-trip through `toSpec()`). */
  [key: string]: unknown;
}

/**
 * A specification that breaks a rule. `path` is the JSON path of the first bad field
 * (e.g. `structure.hull.halfBreadths.table[3][2]`), `rule` says what it must be, `fix` how to repair it.
 */
export class SpecError extends VesselHydroError {
  /** JSON path of the offending field (`''` for the root); `field` holds the same path. */
  readonly path: string;
  /** The rule broken, e.g. `must be a number ≥ 0 or null`. */
  readonly rule: string;
  /** Name of the file the spec came from, when the caller said so. */
  declare readonly fileName: string | undefined;

  /**
   * Builds the message `<file>: <path>: <rule> (found …). <fix>` from the JSON path, the rule and the options;
   * `code` defaults to `spec.invalid` (`spec.json-syntax` for JSON text that does not parse, with `line` and `column`).
   */
  constructor(path: string, rule: string, options: { found?: unknown; fix?: string; fileName?: string; code?: string; line?: number; column?: number } = {}) {
    const where = (options.fileName ? `${options.fileName}: ` : '') + (path || '(root)');
    const found = 'found' in options ? ` (found ${describe(options.found)})` : '';
    const fix = options.fix ? ` ${options.fix}` : '';
    super(options.code ?? 'spec.invalid', `${where}: ${rule}${found}.${fix}`, {
      field: path,
      ...(options.fileName !== undefined && { fileName: options.fileName }),
      ...(options.line !== undefined && { line: options.line }),
      ...(options.column !== undefined && { column: options.column }),
    });
    this.name = 'SpecError';
    this.path = path;
    this.rule = rule;
  }
}

function describe(value: unknown): string {
  if (value === undefined) return 'nothing';
  try {
    const text = JSON.stringify(value);
    return text.length > 60 ? `${text.slice(0, 57)}...` : text;
  } catch {
    return String(value);
  }
}

/** Appends an object key to a JSON path (`a.b`, or `a["odd key"]` when the key is not an identifier). */
export function jsonPathKey(path: string, key: string): string {
  if (/^[A-Za-z_$][A-Za-z0-9_$]*$/.test(key)) return path ? `${path}.${key}` : key;
  return `${path}[${JSON.stringify(key)}]`;
}

/** Appends an array index to a JSON path. */
export function jsonPathIndex(path: string, index: number): string {
  return `${path}[${index}]`;
}

type Obj = { [key: string]: unknown };

/** Validation context: the file name to put in errors. */
interface Ctx {
  fileName: string | undefined;
  onWarning?: WarningHandler | undefined;
}

function fail(ctx: Ctx, path: string, rule: string, found?: unknown, fix?: string): never {
  const options: { found?: unknown; fix?: string; fileName?: string } = {};
  if (found !== undefined) options.found = found;
  if (fix) options.fix = fix;
  if (ctx.fileName) options.fileName = ctx.fileName;
  throw new SpecError(path, rule, options);
}

function isObj(v: unknown): v is Obj {
  return typeof v === 'object' && v !== null && !Array.isArray(v);
}

function reqObject(ctx: Ctx, parent: Obj, key: string, path: string): Obj {
  const p = jsonPathKey(path, key);
  const v = parent[key];
  if (v === undefined) fail(ctx, p, 'is required and missing', undefined, `Add an object "${key}".`);
  if (!isObj(v)) fail(ctx, p, 'must be an object', v);
  return v;
}

function optObject(ctx: Ctx, parent: Obj, key: string, path: string): Obj | undefined {
  const v = parent[key];
  if (v === undefined) return undefined;
  if (!isObj(v)) fail(ctx, jsonPathKey(path, key), 'must be an object', v);
  return v;
}

interface NumRule {
  min?: number;
  /** Strict lower bound. */
  above?: number;
  max?: number;
  /** Accept `""` (Vessel.js files leave unknown values blank; it counts as 0). */
  blank?: boolean;
}

function ruleText(rule: NumRule): string {
  const parts = ['must be a finite number'];
  if (rule.above !== undefined) parts.push(`> ${rule.above}`);
  if (rule.min !== undefined) parts.push(`≥ ${rule.min}`);
  if (rule.max !== undefined) parts.push(`≤ ${rule.max}`);
  let text = parts.join(' ');
  if (rule.blank) text += ' (or "")';
  return text;
}

function checkNumber(ctx: Ctx, v: unknown, path: string, rule: NumRule): void {
  if (rule.blank && v === '') return;
  const ok =
    typeof v === 'number' &&
    Number.isFinite(v) &&
    (rule.min === undefined || v >= rule.min) &&
    (rule.above === undefined || v > rule.above) &&
    (rule.max === undefined || v <= rule.max);
  if (!ok) fail(ctx, path, ruleText(rule), v);
}

function reqNumber(ctx: Ctx, parent: Obj, key: string, path: string, rule: NumRule = {}): void {
  const p = jsonPathKey(path, key);
  if (parent[key] === undefined) fail(ctx, p, `is required and missing; it ${ruleText(rule)}`);
  checkNumber(ctx, parent[key], p, rule);
}

function optNumber(ctx: Ctx, parent: Obj, key: string, path: string, rule: NumRule = {}): void {
  if (parent[key] === undefined) return;
  checkNumber(ctx, parent[key], jsonPathKey(path, key), rule);
}

function checkIncreasing(ctx: Ctx, arr: unknown, path: string, what: string, min: number, max?: number): number[] {
  if (!Array.isArray(arr)) fail(ctx, path, `must be an array of ${what}`, arr);
  if (arr.length < 2) fail(ctx, path, `must hold at least 2 ${what}`, arr, 'An offsets table needs two waterlines and two stations.');
  for (let i = 0; i < arr.length; i++) {
    const rule: NumRule = { min };
    if (max !== undefined) rule.max = max;
    checkNumber(ctx, arr[i], jsonPathIndex(path, i), rule);
    // Equal neighbours are legal: a repeated waterline is a horizontal step (Vessel.js barges use [0, 0, 1] for a
    // flat bottom with vertical sides), a repeated station a vertical one (a transom). Three in a row are not.
    if (i > 0 && !((arr[i] as number) >= (arr[i - 1] as number))) {
      fail(ctx, jsonPathIndex(path, i), `must not be less than the previous entry ${arr[i - 1] as number} (${what} increase; two equal entries make a step)`, arr[i]);
    }
    if (i > 1 && arr[i] === arr[i - 1] && arr[i] === arr[i - 2]) {
      fail(ctx, jsonPathIndex(path, i), `is the third entry equal to ${arr[i] as number}; a step needs two equal ${what}, a third adds nothing. Remove it.`, arr[i]);
    }
  }
  if (!((arr[arr.length - 1] as number) > (arr[0] as number))) fail(ctx, jsonPathIndex(path, arr.length - 1), `must be greater than the first entry ${arr[0] as number}: the ${what} span nothing`, arr[arr.length - 1]);
  return arr as number[];
}

/**
 * Validates a hull specification (`structure.hull`); throws `SpecError` at the first bad field.
 * @param path JSON path of the hull inside its document, used in error messages.
 */
export function validateHullSpec(json: unknown, path = 'structure.hull', fileName?: string): asserts json is HullSpec {
  const ctx: Ctx = { fileName };
  if (!isObj(json)) fail(ctx, path, 'must be an object', json);
  const attributes = reqObject(ctx, json, 'attributes', path);
  const ap = jsonPathKey(path, 'attributes');
  reqNumber(ctx, attributes, 'LOA', ap, { above: 0 });
  reqNumber(ctx, attributes, 'BOA', ap, { above: 0 });
  reqNumber(ctx, attributes, 'Depth', ap, { above: 0 });
  optNumber(ctx, attributes, 'APP', ap, { blank: true });
  optNumber(ctx, attributes, 'prismaticLengthRatio', ap, { above: 0, max: 1 });
  const hb = reqObject(ctx, json, 'halfBreadths', path);
  const hp = jsonPathKey(path, 'halfBreadths');
  for (const key of ['waterlines', 'stations', 'table']) {
    if (hb[key] === undefined) fail(ctx, jsonPathKey(hp, key), 'is required and missing');
  }
  const wls = checkIncreasing(ctx, hb.waterlines, jsonPathKey(hp, 'waterlines'), 'waterline heights (fractions of Depth)', 0);
  const sts = checkIncreasing(ctx, hb.stations, jsonPathKey(hp, 'stations'), 'station positions (fractions of LOA)', 0);
  const tp = jsonPathKey(hp, 'table');
  const table = hb.table;
  if (!Array.isArray(table)) fail(ctx, tp, 'must be an array of rows, one per waterline', table);
  if (table.length !== wls.length) {
    fail(ctx, tp, `must have one row per waterline (${wls.length} rows)`, `${table.length} rows`, 'Each row lists the half-breadths of one waterline at every station.');
  }
  let numbers = 0;
  for (let i = 0; i < table.length; i++) {
    const row: unknown = table[i];
    const rp = jsonPathIndex(tp, i);
    if (!Array.isArray(row)) fail(ctx, rp, 'must be an array of half-breadths, one per station', row);
    if (row.length !== sts.length) fail(ctx, rp, `must have one entry per station (${sts.length} entries)`, `${row.length} entries`);
    for (let j = 0; j < row.length; j++) {
      const v: unknown = row[j];
      if (v === null) continue;
      if (typeof v !== 'number' || !Number.isFinite(v) || v < 0) {
        fail(ctx, jsonPathIndex(rp, j), 'must be a half-breadth ≥ 0 (fraction of BOA/2) or null for "no hull"', v);
      }
      numbers++;
    }
  }
  if (numbers === 0) fail(ctx, tp, 'must contain at least one half-breadth that is not null', table);
}

function validateDeck(ctx: Ctx, deck: unknown, path: string, loa: number): void {
  if (!isObj(deck)) fail(ctx, path, 'must be an object', deck);
  reqNumber(ctx, deck, 'zFloor', path);
  reqNumber(ctx, deck, 'thickness', path, { min: 0 });
  reqNumber(ctx, deck, 'xAft', path);
  reqNumber(ctx, deck, 'xFwd', path);
  if (!((deck.xFwd as number) >= (deck.xAft as number))) {
    // Vessel.js's Cruise.json has decks with xAft = LOA and xFwd = 0: the two ends swapped, both on the hull. Such a
    // deck spans the same interval (Structure.deckWeight uses [min, max]) and the file loads unchanged; an end
    // outside 0..LOA is a typo we cannot interpret.
    const inside = (x: number): boolean => x >= 0 && x <= loa;
    if (!(inside(deck.xAft as number) && inside(deck.xFwd as number))) fail(ctx, jsonPathKey(path, 'xFwd'), `must be ≥ xAft (${deck.xAft as number})`, deck.xFwd);
    ctx.onWarning?.({
      code: 'spec.deck-reversed',
      message: `${ctx.fileName ? `${ctx.fileName}: ` : ''}${jsonPathKey(path, 'xFwd')} (${deck.xFwd as number}) is aft of xAft (${deck.xAft as number}); the deck is taken to span ${deck.xFwd as number}–${deck.xAft as number} m. Swap the two values to silence this warning.`,
    });
  }
  reqNumber(ctx, deck, 'yCentre', path);
  reqNumber(ctx, deck, 'breadth', path, { min: 0 });
  reqNumber(ctx, deck, 'density', path, { min: 0 });
}

function validateBulkhead(ctx: Ctx, bulkhead: unknown, path: string): void {
  if (!isObj(bulkhead)) fail(ctx, path, 'must be an object', bulkhead);
  reqNumber(ctx, bulkhead, 'xAft', path);
  reqNumber(ctx, bulkhead, 'thickness', path, { min: 0 });
  reqNumber(ctx, bulkhead, 'density', path, { min: 0 });
}

function validateVec3(ctx: Ctx, v: unknown, path: string): void {
  if (!Array.isArray(v) || v.length !== 3) fail(ctx, path, 'must be an array [x, y, z] of 3 numbers in m', v);
  for (let k = 0; k < 3; k++) checkNumber(ctx, v[k], jsonPathIndex(path, k), {});
}

function validateBaseObject(ctx: Ctx, o: unknown, path: string): string {
  if (!isObj(o)) fail(ctx, path, 'must be an object', o);
  if (typeof o.id !== 'string' || o.id === '') fail(ctx, jsonPathKey(path, 'id'), 'must be a non-empty string', o.id);
  const box = optObject(ctx, o, 'boxDimensions', path);
  if (box) {
    const bp = jsonPathKey(path, 'boxDimensions');
    for (const key of ['length', 'breadth', 'height']) optNumber(ctx, box, key, bp, { min: 0 });
  }
  const wi = reqObject(ctx, o, 'weightInformation', path);
  const wp = jsonPathKey(path, 'weightInformation');
  reqNumber(ctx, wi, 'lightweight', wp, { min: 0 });
  optNumber(ctx, wi, 'contentDensity', wp, { min: 0 });
  optNumber(ctx, wi, 'volumeCapacity', wp, { min: 0 });
  if (wi.cg !== undefined) validateVec3(ctx, wi.cg, jsonPathKey(wp, 'cg'));
  const map = optObject(ctx, wi, 'fullnessCGMapping', wp);
  if (map) {
    const mp = jsonPathKey(wp, 'fullnessCGMapping');
    if (map.fullnesses === undefined) fail(ctx, jsonPathKey(mp, 'fullnesses'), 'is required and missing');
    const fs = map.fullnesses;
    if (!Array.isArray(fs)) fail(ctx, jsonPathKey(mp, 'fullnesses'), 'must be an array of fullnesses in [0, 1]', fs);
    for (let i = 0; i < fs.length; i++) {
      checkNumber(ctx, fs[i], jsonPathIndex(jsonPathKey(mp, 'fullnesses'), i), { min: 0, max: 1 });
      if (i > 0 && !((fs[i] as number) > (fs[i - 1] as number))) {
        fail(ctx, jsonPathIndex(jsonPathKey(mp, 'fullnesses'), i), 'must be greater than the previous fullness (strictly increasing)', fs[i]);
      }
    }
    const cgs = map.cgs;
    // Real Vessel.js files write a constant centre as `fullnesses: []` with a single entry in `cgs`.
    const expected = fs.length === 0 ? 1 : fs.length;
    if (!Array.isArray(cgs) || cgs.length !== expected) {
      const rule = fs.length === 0 ? 'must hold exactly one [x, y, z] centre when fullnesses is empty' : `must be an array of ${fs.length} [x, y, z] centres, one per fullness`;
      fail(ctx, jsonPathKey(mp, 'cgs'), rule, cgs);
    }
    for (let i = 0; i < cgs.length; i++) validateVec3(ctx, cgs[i], jsonPathIndex(jsonPathKey(mp, 'cgs'), i));
  }
  const baseState = optObject(ctx, o, 'baseState', path);
  if (baseState) optNumber(ctx, baseState, 'fullness', jsonPathKey(path, 'baseState'), { min: 0, max: 1, blank: true });
  optObject(ctx, o, 'affiliations', path);
  return o.id;
}

function validateDerivedObject(ctx: Ctx, o: unknown, path: string, baseIds: Set<string>): string {
  if (!isObj(o)) fail(ctx, path, 'must be an object', o);
  if (typeof o.id !== 'string' || o.id === '') fail(ctx, jsonPathKey(path, 'id'), 'must be a non-empty string', o.id);
  const bp = jsonPathKey(path, 'baseObject');
  if (o.baseObject === undefined) fail(ctx, bp, 'is required and missing; it names the id of a base object');
  if (isObj(o.baseObject)) validateBaseObject(ctx, o.baseObject, bp);
  else if (typeof o.baseObject !== 'string') fail(ctx, bp, 'must be the id (a string) of an entry of baseObjects, or an inline base object', o.baseObject);
  else if (!baseIds.has(o.baseObject)) {
    fail(ctx, bp, 'must name an existing base object', o.baseObject, 'Add a base object with that id to baseObjects or correct the id.');
  }
  const rs = reqObject(ctx, o, 'referenceState', path);
  const rp = jsonPathKey(path, 'referenceState');
  reqNumber(ctx, rs, 'xCentre', rp);
  reqNumber(ctx, rs, 'yCentre', rp);
  reqNumber(ctx, rs, 'zBase', rp);
  const aff = optObject(ctx, o, 'affiliations', path);
  if (aff && aff.group !== undefined && typeof aff.group !== 'string') {
    fail(ctx, jsonPathKey(jsonPathKey(path, 'affiliations'), 'group'), 'must be a string', aff.group);
  }
  return o.id;
}

function validateOverride(ctx: Ctx, v: unknown, path: string): void {
  if (!isObj(v)) fail(ctx, path, 'must be an object of state overrides', v);
  optNumber(ctx, v, 'fullness', path, { min: 0, max: 1, blank: true });
  for (const key of ['xCentre', 'yCentre', 'zBase']) optNumber(ctx, v, key, path);
  if (v.exists !== undefined && typeof v.exists !== 'boolean') fail(ctx, jsonPathKey(path, 'exists'), 'must be true or false', v.exists);
}

/**
 * Validates a ship state specification (`designState` or a load state); throws `SpecError`.
 * @param path JSON path used in error messages.
 */
export function validateShipStateSpec(json: unknown, path = 'designState', fileName?: string): asserts json is ShipStateSpec {
  const ctx: Ctx = { fileName };
  if (!isObj(json)) fail(ctx, path, 'must be an object', json);
  const cp = optObject(ctx, json, 'calculationParameters', path);
  if (cp) {
    const pp = jsonPathKey(path, 'calculationParameters');
    optNumber(ctx, cp, 'K', pp, { min: 0, blank: true });
    optNumber(ctx, cp, 'LWL_design', pp, { min: 0, blank: true });
    optNumber(ctx, cp, 'Draft_design', pp, { min: 0, blank: true });
    optNumber(ctx, cp, 'Cb_design', pp, { min: 0, max: 1, blank: true });
    optNumber(ctx, cp, 'speed', pp, { min: 0, blank: true });
  }
  const oo = optObject(ctx, json, 'objectOverrides', path);
  if (oo) {
    const op = jsonPathKey(path, 'objectOverrides');
    if (oo.common !== undefined) validateOverride(ctx, oo.common, jsonPathKey(op, 'common'));
    for (const key of ['baseByID', 'derivedByGroup', 'derivedByID']) {
      const group = optObject(ctx, oo, key, op);
      if (!group) continue;
      for (const [name, value] of Object.entries(group)) validateOverride(ctx, value, jsonPathKey(jsonPathKey(op, key), name));
    }
  }
}

/** Options of `validateShipSpec`. */
export interface ParseShipSpecOptions {
  /** File name to put in error messages. */
  fileName?: string;
  /** Receives legal-but-suspicious findings (`spec.duplicate-id`, `spec.deck-reversed`). */
  onWarning?: WarningHandler;
}

/**
 * Validates a Vessel.js ship specification (a parsed JSON value; `parseShipSpec` in `io/` reads JSON text) and
 * returns a deep copy typed as `ShipSpec`. Throws `SpecError` naming the JSON path of the first bad field
 * and the rule it breaks (missing required field, non-numeric or negative value, empty table, unknown base object…).
 * Optional fields (`prismaticLengthRatio`, `bulb`, `decks`, `bulkheads`, `designState`, …) may be absent.
 */
export function validateShipSpec(json: unknown, options: ParseShipSpecOptions = {}): ShipSpec {
  const ctx: Ctx = { fileName: options.fileName, onWarning: options.onWarning };
  const value = json;
  if (!isObj(value)) fail(ctx, '', 'must be a JSON object with structure, baseObjects and derivedObjects', value);
  const root = value;
  if (root.attributes !== undefined && !isObj(root.attributes)) fail(ctx, 'attributes', 'must be an object', root.attributes);
  const radii = isObj(root.attributes) ? optObject(ctx, root.attributes, 'radiiOfGyration', 'attributes') : undefined;
  if (radii) for (const key of ['kxx', 'kyy', 'kzz']) reqNumber(ctx, radii, key, 'attributes.radiiOfGyration', { above: 0 });
  if (root.designState !== undefined) validateShipStateSpec(root.designState, 'designState', options.fileName);
  const structure = reqObject(ctx, root, 'structure', '');
  if (structure.hull === undefined) fail(ctx, 'structure.hull', 'is required and missing', undefined, 'Add the hull with attributes and halfBreadths.');
  validateHullSpec(structure.hull, 'structure.hull', options.fileName);
  const decks = optObject(ctx, structure, 'decks', 'structure');
  if (decks) for (const [name, deck] of Object.entries(decks)) validateDeck(ctx, deck, jsonPathKey('structure.decks', name), (structure.hull as { attributes: { LOA: number } }).attributes.LOA);
  const bulkheads = optObject(ctx, structure, 'bulkheads', 'structure');
  if (bulkheads) for (const [name, bh] of Object.entries(bulkheads)) validateBulkhead(ctx, bh, jsonPathKey('structure.bulkheads', name));
  for (const key of ['baseObjects', 'derivedObjects']) {
    if (root[key] === undefined) fail(ctx, key, 'is required and missing; it must be an array (possibly empty)');
    if (!Array.isArray(root[key])) fail(ctx, key, 'must be an array', root[key]);
  }
  const baseIds = new Set<string>();
  // Ids should be unique, but real Vessel.js files repeat some; Vessel.js keys objects by id, so a later entry
  // replaces an earlier one. That meaning is kept (see `Ship`) and reported as a warning.
  const duplicate = (kind: string, path: string, id: string): void =>
    options.onWarning?.({
      code: 'spec.duplicate-id',
      message: `${options.fileName ? `${options.fileName}: ` : ''}${path}: ${kind} id "${id}" is used before; as in Vessel.js this entry replaces the earlier one in weights and overrides. Give it a unique id.`,
    });
  (root.baseObjects as unknown[]).forEach((o, i) => {
    const id = validateBaseObject(ctx, o, jsonPathIndex('baseObjects', i));
    if (baseIds.has(id)) duplicate('base object', jsonPathKey(jsonPathIndex('baseObjects', i), 'id'), id);
    baseIds.add(id);
  });
  const derivedIds = new Set<string>();
  (root.derivedObjects as unknown[]).forEach((o, i) => {
    const id = validateDerivedObject(ctx, o, jsonPathIndex('derivedObjects', i), baseIds);
    if (derivedIds.has(id)) duplicate('derived object', jsonPathKey(jsonPathIndex('derivedObjects', i), 'id'), id);
    derivedIds.add(id);
  });
  return cloneSpecJson(root) as ShipSpec;
}

/** Deep copy of a JSON value (no functions, no cycles). */
export function cloneSpecJson<T>(value: T): T {
  if (Array.isArray(value)) return value.map((v: unknown) => cloneSpecJson(v)) as T;
  if (typeof value === 'object' && value !== null) {
    const out: Obj = {};
    for (const [k, v] of Object.entries(value as Obj)) out[k] = cloneSpecJson(v);
    return out as T;
  }
  return value;
}
