import { validateShipStateSpec } from './specValidation.js';
import {
  cloneSpecJson,
  type CalculationParametersSpec,
  type ObjectOverrideSpec,
  type ObjectOverridesSpec,
  type ShipStateSpec,
} from './spec.js';
import type { DerivedObject } from './DerivedObject.js';

/** State of one derived object in a load state: position [m, spec frame], fullness in [0, 1], existence. */
export interface ObjectState {
  /** Longitudinal centre of the object [m from the aft end]. */
  xCentre: number;
  /** Transverse centre of the object [m from the centreline, port +]. */
  yCentre: number;
  /** Bottom of the object [m above the baseline]. */
  zBase: number;
  /** Tank fullness in [0, 1]; 0 for objects whose base state has none (or a blank `""`, as in Vessel.js). */
  fullness: number;
  /** `false` removes the object from weights. */
  exists: boolean;
}

/** Which derived objects an override targets (exactly one key). */
export type OverrideTarget = { all: true } | { baseId: string } | { group: string } | { id: string };

/**
 * A load state (Vessel.js `ShipState`): design calculation parameters plus object overrides. An object's state
 * starts from its base object's `baseState` and its own `referenceState`; overrides are applied in the order
 * `common`, `baseByID[baseId]`, `derivedByGroup[affiliations.group]`, `derivedByID[id]`, later ones winning, and —
 * as in Vessel.js — only to keys that the state already has (fullness only where the base state has a fullness).
 * `exists: false` is always honoured and removes the object.
 */
export class ShipState {
  private readonly spec: ShipStateSpec;

  /**
   * A load state from its specification, validated and copied.
   * @param spec a `designState`-shaped specification (validated; throws `SpecError`). Default: empty.
   */
  constructor(spec: ShipStateSpec = {}) {
    validateShipStateSpec(spec);
    this.spec = cloneSpecJson(spec);
  }

  /** Design parameters (K, LWL_design, Draft_design, Cb_design, speed, …) as given. */
  get calculationParameters(): CalculationParametersSpec {
    return this.spec.calculationParameters ?? {};
  }

  /** Object overrides as given. */
  get objectOverrides(): ObjectOverridesSpec {
    return this.spec.objectOverrides ?? {};
  }

  /** A numeric calculation parameter; blank (`""`) or absent gives `fallback` (Vessel.js arithmetic makes `""` 0). */
  parameter(name: string, fallback = 0): number {
    const v = this.calculationParameters[name];
    return typeof v === 'number' ? v : fallback;
  }

  /** An independent copy. */
  clone(): ShipState {
    return new ShipState(this.spec);
  }

  /** The specification (deep copy); `new ShipState(s.toSpec())` is equivalent to `s`. */
  toSpec(): ShipStateSpec {
    return cloneSpecJson(this.spec);
  }

  /**
   * Sets override values (fullness, xCentre, …, exists) for a target: all objects, a base object's instances, a
   * group, or one derived object. Returns `this`. Validates the result (throws `SpecError` on a bad value).
   */
  setOverride(target: OverrideTarget, values: ObjectOverrideSpec): this {
    const oo = (this.spec.objectOverrides ??= {});
    let record: ObjectOverrideSpec;
    if ('all' in target) record = oo.common ??= {};
    else {
      const [section, key] =
        'baseId' in target ? (['baseByID', target.baseId] as const) : 'group' in target ? (['derivedByGroup', target.group] as const) : (['derivedByID', target.id] as const);
      const table = (oo[section] ??= {});
      record = table[key] ??= {};
    }
    for (const [k, v] of Object.entries(values)) if (v !== undefined) record[k] = v;
    validateShipStateSpec(this.spec, 'state');
    return this;
  }

  /** Shorthand for `setOverride(target, { fullness })`. */
  setFullness(target: OverrideTarget, fullness: number): this {
    return this.setOverride(target, { fullness });
  }

  /** The state of one derived object in this load state. */
  objectState(object: DerivedObject): ObjectState {
    // Vessel.js builds the state as {...baseState, ...referenceState} and lets overrides replace existing keys only.
    const base = (object.baseObject.baseState ?? {}) as { [key: string]: unknown };
    const ref = object.referenceState as { [key: string]: unknown };
    let xCentre = ref.xCentre as number;
    let yCentre = ref.yCentre as number;
    let zBase = ref.zBase as number;
    let fullness: unknown = ref.fullness !== undefined ? ref.fullness : base.fullness;
    let exists = (ref.exists ?? base.exists) !== false;
    const oo = this.objectOverrides;
    for (let s = 0; s < 4; s++) {
      const source =
        s === 0 ? oo.common : s === 1 ? oo.baseByID?.[object.baseObject.id] : s === 2 ? (object.group !== undefined ? oo.derivedByGroup?.[object.group] : undefined) : oo.derivedByID?.[object.id];
      if (!source) continue;
      for (const k in source) {
        const v = source[k];
        if (k === 'exists') exists = v !== false;
        else if (k === 'fullness') {
          if (fullness !== undefined) fullness = v;
        } else if (k === 'xCentre') xCentre = v as number;
        else if (k === 'yCentre') yCentre = v as number;
        else if (k === 'zBase') zBase = v as number;
      }
    }
    return { xCentre, yCentre, zBase, fullness: typeof fullness === 'number' ? fullness : 0, exists };
  }
}
