import { cloneSpecJson, type DerivedObjectSpec } from './spec.js';
import type { BaseObject } from './BaseObject.js';

/** One instance of a base object placed in the ship (Vessel.js `DerivedObject`). */
export class DerivedObject {
  /** Identifier (`derivedObjects[i].id`), used by `derivedByID` overrides. */
  readonly id: string;
  /** The base object this is an instance of (dimensions and weight information). */
  readonly baseObject: BaseObject;
  /** `affiliations.group`, used by `derivedByGroup` overrides; undefined when absent. */
  readonly group: string | undefined;
  private readonly spec: DerivedObjectSpec;

  /**
   * Places `baseObject` in the ship as described by one entry of `derivedObjects`.
   * @param spec a validated entry of `derivedObjects`; kept by reference, so do not modify it afterwards.
   * @param baseObject the base object its `baseObject` id names (or built from its inline base object).
   */
  constructor(spec: DerivedObjectSpec, baseObject: BaseObject) {
    this.spec = spec;
    this.id = spec.id;
    this.baseObject = baseObject;
    const group = spec.affiliations?.group;
    this.group = typeof group === 'string' ? group : undefined;
  }

  /** Reference state [m, spec frame]: centre in x and y, base in z. */
  get referenceState(): DerivedObjectSpec['referenceState'] {
    return this.spec.referenceState;
  }

  /** Free-form labels, as given. */
  get affiliations(): DerivedObjectSpec['affiliations'] {
    return this.spec.affiliations;
  }

  /** The specification as given (deep copy). */
  toSpec(): DerivedObjectSpec {
    return cloneSpecJson(this.spec);
  }
}
