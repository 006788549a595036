/**
 * The rules of a Vessel.js ship specification (types in `spec.ts`): `validateShipSpec` checks a parsed JSON value once
 * and returns a deep copy typed as `ShipSpec`, or throws a `SpecError` naming the JSON path of the first bad field,
 * the rule it breaks and how to fix it; `validateHullSpec` and `validateShipStateSpec` check those parts alone.
 */
import type { WarningHandler } from '../warnings.js';
import {
  cloneSpecJson,
  jsonPathIndex,
  jsonPathKey,
  SpecError,
  type HullSpec,
  type ParseShipSpecOptions,
  type ShipSpec,
  type ShipStateSpec,
} from './spec.js';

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
