import { cloneSpecJson, type BaseObjectSpec } from './spec.js';
import type { ShipWeight } from './weight.js';

/**
 * A kind of object (tank, crane, winch, compartment) with its box dimensions and weight information; derived
 * objects place instances of it in the ship (Vessel.js `BaseObject`).
 */
export class BaseObject {
  /** Identifier (`baseObjects[i].id`) that derived objects refer to. */
  readonly id: string;
  /** Box dimensions [m]: length along x, breadth along y, height along z; 0 where the spec gives none. */
  readonly length: number;
  /** Box breadth along y [m]; 0 when the spec gives none. */
  readonly breadth: number;
  /** Box height along z [m]; 0 when the spec gives none. */
  readonly height: number;
  private readonly spec: BaseObjectSpec;

  /**
   * Wraps one entry of `baseObjects`.
   * @param spec a validated entry of `baseObjects` (see `validateShipSpec`); kept by reference, so do not modify it
   *   afterwards. `toSpec()` returns a copy.
   */
  constructor(spec: BaseObjectSpec) {
    this.spec = spec;
    this.id = spec.id;
    this.length = spec.boxDimensions?.length ?? 0;
    this.breadth = spec.boxDimensions?.breadth ?? 0;
    this.height = spec.boxDimensions?.height ?? 0;
  }

  /** The weight information as given. */
  get weightInformation(): BaseObjectSpec['weightInformation'] {
    return this.spec.weightInformation;
  }

  /** Default state of its derived objects (e.g. `{ fullness: 0.5 }`), as given. */
  get baseState(): BaseObjectSpec['baseState'] {
    return this.spec.baseState;
  }

  /** Free-form labels, as given. */
  get affiliations(): BaseObjectSpec['affiliations'] {
    return this.spec.affiliations;
  }

  /** Content mass when full [kg]: contentDensity × volumeCapacity. */
  get capacityMass(): number {
    const wi = this.spec.weightInformation;
    return (wi.contentDensity ?? 0) * (wi.volumeCapacity ?? 0);
  }

  /**
   * Mass [kg] and centre of gravity relative to the object's reference point (xCentre, yCentre, zBase) [m] at a
   * fullness in [0, 1]: mass = lightweight + contentDensity·volumeCapacity·fullness; the centre is interpolated
   * linearly in `fullnessCGMapping` (clamped to its ends), else the fixed `cg`, else the box centre (0, 0, h/2),
   * as Vessel.js `BaseObject.getWeight` does.
   */
  weight(fullness: number): ShipWeight {
    const wi = this.spec.weightInformation;
    const f = Number.isFinite(fullness) ? fullness : 0;
    const mass = wi.lightweight + this.capacityMass * f;
    const map = wi.fullnessCGMapping;
    if (map) {
      const fs = map.fullnesses;
      const cgs = map.cgs;
      const n = fs.length;
      if (n <= 1 || f <= fs[0]!) return { mass, cg: { x: cgs[0]![0], y: cgs[0]![1], z: cgs[0]![2] } };
      if (f >= fs[n - 1]!) return { mass, cg: { x: cgs[n - 1]![0], y: cgs[n - 1]![1], z: cgs[n - 1]![2] } };
      let i = 0;
      while (fs[i + 1]! < f) i++;
      const mu = (f - fs[i]!) / (fs[i + 1]! - fs[i]!);
      const a = cgs[i]!;
      const b = cgs[i + 1]!;
      return { mass, cg: { x: a[0] + mu * (b[0] - a[0]), y: a[1] + mu * (b[1] - a[1]), z: a[2] + mu * (b[2] - a[2]) } };
    }
    if (wi.cg) return { mass, cg: { x: wi.cg[0], y: wi.cg[1], z: wi.cg[2] } };
    return { mass, cg: { x: 0, y: 0, z: 0.5 * this.height } };
  }

  /** The specification as given (deep copy). */
  toSpec(): BaseObjectSpec {
    return cloneSpecJson(this.spec);
  }
}
