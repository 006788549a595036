/**
 * Ship specification in the Vessel.js format (shiplab/vesseljs): the types, the typed `SpecError` and the JSON-path
 * helpers of its messages. The rules are in `specValidation.ts` (`validateShipSpec` validates a parsed JSON value once
 * and returns it unchanged, a deep copy, as a `ShipSpec`); the reader of files (`parseShipSpec`, JSON text with file
 * names) is in `io/shipSpec.ts`.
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

/** Options of `validateShipSpec`. */
export interface ParseShipSpecOptions {
  /** File name to put in error messages. */
  fileName?: string;
  /** Receives legal-but-suspicious findings (`spec.duplicate-id`, `spec.deck-reversed`). */
  onWarning?: WarningHandler;
}

/** Deep copy of a JSON value (no functions, no cycles). */
export function cloneSpecJson<T>(value: T): T {
  if (Array.isArray(value)) return value.map((v: unknown) => cloneSpecJson(v)) as T;
  if (typeof value === 'object' && value !== null) {
    const out: { [key: string]: unknown } = {};
    for (const [k, v] of Object.entries(value as { [key: string]: unknown })) out[k] = cloneSpecJson(v);
    return out as T;
  }
  return value;
}
