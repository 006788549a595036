import { defaultEnvironment, type Environment } from '../environment/environment.js';
import { cloneSpecJson, type ParseShipSpecOptions, type ShipSpec } from './spec.js';
import { validateShipSpec } from './specValidation.js';
import type { WarningHandler } from '../warnings.js';
import { BaseObject } from './BaseObject.js';
import { DerivedObject } from './DerivedObject.js';
import { draftAtMass, hullHydrostatics, type Hydrostatics } from './hydrostatics.js';
import { ShipState } from './ShipState.js';
import { Structure, type Inertia, type WeightComponent } from './Structure.js';
import { combineWeights, type ShipWeight, type XYZ } from './weight.js';

/** Options of `new Ship`. */
export interface ShipOptions {
  /** Receives legal-but-suspicious findings (no hull steel coefficient, negative GM, …). */
  onWarning?: WarningHandler;
  /** File name for error messages. */
  fileName?: string;
}

/**
 * Upright floating condition at a load state: equilibrium draft and the hydrostatics there, plus stability.
 * `trim` [rad] is the small-angle trim, positive bow down (= body-frame pitch): atan((LCG − LCB)/GMl).
 * `heel` [rad] is the small-angle heel, positive starboard down (= body-frame roll): −atan((TCG − TCB)/GMt);
 * NaN when GMt ≤ 0 (the upright ship is unstable, reported through `onWarning`). Source: Biran & López-Pulido (2014),
 * ch. 2 and 4 (small-angle stability), as Vessel.js `calculateStability`.
 */
export interface FloatingCondition extends Hydrostatics {
  /** Mean (upright) draft [m above the baseline]. */
  draft: number;
  /** Small-angle trim [rad], positive bow down (= body-frame pitch): atan((LCG − LCB)/GMl). */
  trim: number;
  /** Small-angle heel [rad], positive starboard down (= body-frame roll): −atan((TCG − TCB)/GMt); NaN when GMt ≤ 0. */
  heel: number;
  /** Metacentric heights GM = KB + BM − KG [m]. */
  gmt: number;
  /** Longitudinal metacentric height GM_L = KB + BM_L − KG [m]. */
  gml: number;
  /** Height of the centre of gravity above the baseline [m]. */
  kg: number;
  /** Total mass [kg] and centre of gravity [m, spec frame]. */
  mass: number;
  /** Centre of gravity [m, spec frame: x from the aft end, y from the centreline (port +), z above the baseline]. */
  cg: XYZ;
  /** Drafts at the aft and forward ends of the waterline after trimming about the centre of flotation [m]. */
  draftAft: number;
  /** Draft at the forward end of the waterline after trimming about the centre of flotation [m above the baseline]. */
  draftFore: number;
}

/** Mass, centre of gravity and principal second moments about the centre of gravity. */
export interface MassProperties {
  /** Mass [kg]. */
  mass: number;
  /** Centre of gravity [m, spec frame]. */
  cg: XYZ;
  /** Second moments about axes through the centre of gravity parallel to x, y, z [kg·m²]. */
  inertia: Inertia;
  /** How the inertia was obtained: from the spec's `attributes.radiiOfGyration`, or estimated from the components. */
  inertiaSource: 'radiiOfGyration' | 'components';
}

/**
 * A ship built from a Vessel.js specification: structure (hull, decks, bulkheads), base and derived objects, and its
 * design load state. Weights and hydrostatics follow Vessel.js's meaning (see `Structure`, `BaseObject`).
 */
export class Ship {
  /** Hull, decks and bulkheads, with their structural weights. */
  readonly structure: Structure;
  /** Base objects by id, in spec order. */
  readonly baseObjects: ReadonlyMap<string, BaseObject>;
  /** Derived objects in spec order (every entry, even one whose id repeats an earlier id). */
  readonly derivedObjects: readonly DerivedObject[];
  /** Derived objects that count in weights: one per id, the last entry with that id (as Vessel.js). */
  readonly weighedObjects: readonly DerivedObject[];
  /** The design (default) load state. */
  readonly designState: ShipState;
  private readonly rest: ShipSpec;
  private readonly baseObjectList: BaseObject[];
  private readonly onWarning: WarningHandler | undefined;
  private structureCache: { key: string; parts: readonly WeightComponent[] } | undefined;

  /**
   * Builds the ship from a Vessel.js specification: structure, base and derived objects, design state.
   * @param spec a ship specification (validated again here; throws `SpecError` naming the JSON path).
   */
  constructor(spec: ShipSpec, options: ShipOptions = {}) {
    const parseOptions: ParseShipSpecOptions = {};
    if (options.fileName !== undefined) parseOptions.fileName = options.fileName;
    if (options.onWarning !== undefined) parseOptions.onWarning = options.onWarning;
    const parsed = validateShipSpec(spec, parseOptions);
    this.onWarning = options.onWarning;
    this.rest = parsed;
    this.structure = new Structure(parsed.structure);
    const bases = new Map<string, BaseObject>();
    this.baseObjectList = parsed.baseObjects.map((b) => new BaseObject(b));
    for (const b of this.baseObjectList) bases.set(b.id, b);
    this.baseObjects = bases;
    // A derived object's base is the last base object with that id (Vessel.js keys base objects by id).
    this.derivedObjects = parsed.derivedObjects.map(
      (d) => new DerivedObject(d, typeof d.baseObject === 'string' ? bases.get(d.baseObject)! : new BaseObject(d.baseObject)),
    );
    const unique = new Map<string, DerivedObject>();
    for (const d of this.derivedObjects) unique.set(d.id, d);
    this.weighedObjects = [...unique.values()];
    this.designState = new ShipState(parsed.designState ?? {});
  }

  /** Free-form ship attributes, as given. */
  get attributes(): ShipSpec['attributes'] {
    return this.rest.attributes;
  }

  /** The specification: equal to the input of the constructor (with the design state's current overrides). */
  toSpec(): ShipSpec {
    const out = cloneSpecJson(this.rest);
    out.structure = this.structure.toSpec();
    out.baseObjects = this.baseObjectList.map((b) => b.toSpec());
    out.derivedObjects = this.derivedObjects.map((d) => d.toSpec());
    if (this.rest.designState !== undefined || Object.keys(this.designState.toSpec()).length > 0) out.designState = this.designState.toSpec();
    return out;
  }

  /**
   * Every weight contribution at a load state: structure (hull steel, decks, bulkheads — from the design state, as
   * Vessel.js) and each existing derived object (mass from fullness, centre at its reference point + the base
   * object's centre). Derived objects are modelled as uniform boxes of their box dimensions for the inertia.
   */
  weightComponents(state: ShipState = this.designState): WeightComponent[] {
    const out = [...this.structureComponents()];
    for (const o of this.weighedObjects) {
      const s = state.objectState(o);
      if (!s.exists) continue;
      const w = o.baseObject.weight(s.fullness);
      const { length: l, breadth: b, height: h } = o.baseObject;
      const m = w.mass;
      out.push({
        name: o.id,
        kind: 'object',
        mass: m,
        cg: { x: s.xCentre + w.cg.x, y: s.yCentre + w.cg.y, z: s.zBase + w.cg.z },
        inertia: { ixx: (m * (b * b + h * h)) / 12, iyy: (m * (l * l + h * h)) / 12, izz: (m * (l * l + b * b)) / 12 },
      });
    }
    return out;
  }

  /**
   * Structural components, computed once per design calculation parameters (they do not depend on the load
   * state) and frozen.
   */
  private structureComponents(): readonly WeightComponent[] {
    const key = JSON.stringify(this.designState.calculationParameters);
    if (this.structureCache?.key !== key) {
      const parts = this.structure.components(this.designState, this.onWarning).map((p) => Object.freeze({ ...p, cg: Object.freeze({ ...p.cg }), inertia: Object.freeze({ ...p.inertia }) }) as WeightComponent);
      this.structureCache = { key, parts };
    }
    return this.structureCache.parts;
  }

  /** Total mass [kg] and centre of gravity [m, spec frame] at a load state (default: the design state). */
  weight(state: ShipState = this.designState): ShipWeight {
    return combineWeights(this.weightComponents(state));
  }

  /**
   * Mass, centre of gravity and second moments about the centre of gravity at a load state.
   * When the spec's `attributes.radiiOfGyration = { kxx, kyy, kzz }` [m] is given, I = m k²; otherwise each
   * component's own inertia (uniform boxes for objects, thin plates for decks and bulkheads, a thin open box shell
   * LWL_design × BOA × Depth for the hull steel) is moved to the common centre with the parallel-axis theorem.
   */
  massProperties(state: ShipState = this.designState): MassProperties {
    const parts = this.weightComponents(state);
    const total = combineWeights(parts);
    const radii = this.attributes?.radiiOfGyration;
    if (radii && typeof radii === 'object' && !Array.isArray(radii)) {
      const r = radii as { [key: string]: unknown };
      if (typeof r.kxx === 'number' && typeof r.kyy === 'number' && typeof r.kzz === 'number') {
        const m = total.mass;
        return { ...total, inertia: { ixx: m * r.kxx ** 2, iyy: m * r.kyy ** 2, izz: m * r.kzz ** 2 }, inertiaSource: 'radiiOfGyration' };
      }
    }
    let ixx = 0;
    let iyy = 0;
    let izz = 0;
    const c = total.cg;
    for (const p of parts) {
      if (p.mass === 0) continue;
      const dx = p.cg.x - c.x;
      const dy = p.cg.y - c.y;
      const dz = p.cg.z - c.z;
      ixx += p.inertia.ixx + p.mass * (dy * dy + dz * dz);
      iyy += p.inertia.iyy + p.mass * (dx * dx + dz * dz);
      izz += p.inertia.izz + p.mass * (dx * dx + dy * dy);
    }
    return { ...total, inertia: { ixx, iyy, izz }, inertiaSource: 'components' };
  }

  /**
   * Equilibrium draft, hydrostatics and small-angle stability at a load state (default: the design state).
   * Throws `HydrostaticsError` when the ship sinks or floats out of its offsets table.
   */
  floatingCondition(state: ShipState = this.designState, env: Environment = defaultEnvironment): FloatingCondition {
    const w = this.weight(state);
    const hull = this.structure.hull;
    const draft = draftAtMass(hull, w.mass, env);
    const h = hullHydrostatics(hull, draft, env);
    const kg = w.cg.z;
    const gmt = h.kb + h.bmt - kg;
    const gml = h.kb + h.bml - kg;
    const trim = Math.atan((w.cg.x - h.lcb) / gml);
    let heel = NaN;
    if (gmt > 0) heel = -Math.atan((w.cg.y - h.tcb) / gmt);
    else {
      this.onWarning?.({
        code: 'ship.negative-gm',
        message: `GMt = ${gmt.toFixed(3)} m ≤ 0 at draft ${draft.toFixed(3)} m: the upright ship is unstable, so no small-angle heel is given (heel = NaN). Lower the centre of gravity.`,
      });
    }
    const wp = hull.waterplane(draft);
    const tanTrim = Math.tan(trim);
    return {
      ...h,
      draft,
      trim,
      heel,
      gmt,
      gml,
      kg,
      mass: w.mass,
      cg: w.cg,
      draftAft: draft - (h.lcf - wp.minX) * tanTrim,
      draftFore: draft + (wp.maxX - h.lcf) * tanTrim,
    };
  }
}
