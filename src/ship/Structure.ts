import { defaultEnvironment, type Environment } from '../environment/environment.js';
import { cloneSpecJson, SpecError, type BulkheadSpec, type DeckSpec, type StructureSpec } from './spec.js';
import type { WarningHandler } from '../warnings.js';
import { Hull } from './Hull.js';
import { hullSteelWeight } from './hullSteelWeight.js';
import type { ShipState } from './ShipState.js';
import { combineWeights, type ShipWeight } from './weight.js';

/** Principal second moments of a component about its own centre of gravity [kg·m²]. */
export interface Inertia {
  /** About the longitudinal (x, roll) axis through the centre of gravity [kg·m²]. */
  ixx: number;
  /** About the transverse (y, pitch) axis through the centre of gravity [kg·m²]. */
  iyy: number;
  /** About the vertical (z, yaw) axis through the centre of gravity [kg·m²]. */
  izz: number;
}

/** One contribution to the ship's weight, with its own inertia estimate (see `Ship.massProperties`). */
export interface WeightComponent extends ShipWeight {
  /** Deck or bulkhead name, derived object id, or `hull` for the hull steel. */
  name: string;
  /** What the component is: hull steel, a deck plate, a bulkhead or a derived object. */
  kind: 'hull' | 'deck' | 'bulkhead' | 'object';
  /** Second moments about the component's own centre of gravity [kg·m²]. */
  inertia: Inertia;
}

const KNOT = 1852 / 3600; // m/s

/** Inertia of a thin open box shell (bottom L×B at z = 0, sides L×D at y = ±B/2) about its area centroid, for mass m. */
function shellInertia(m: number, L: number, B: number, D: number): Inertia {
  const bottom = L * B;
  const sides = 2 * L * D;
  const mb = (m * bottom) / (bottom + sides);
  const ms = m - mb;
  const zc = (ms * D) / 2 / m;
  const dzb = zc * zc;
  const dzs = (D / 2 - zc) ** 2;
  return {
    ixx: mb * (B * B / 12 + dzb) + ms * ((B / 2) ** 2 + D * D / 12 + dzs),
    iyy: mb * (L * L / 12 + dzb) + ms * (L * L / 12 + D * D / 12 + dzs),
    izz: (mb * (L * L + B * B)) / 12 + ms * (L * L / 12 + (B / 2) ** 2),
  };
}

/**
 * The ship's structure (Vessel.js `Structure`): the hull, deck plates and transverse bulkheads, and the structural
 * weight estimate that gives existing specifications their meaning:
 * - hull steel from `hullSteelWeight` with K, LWL_design, Draft_design, Cb_design and speed [knots] of the *design*
 *   state's calculation parameters and BOA, Depth of the hull (as Vessel.js, which ignores the load state here);
 *   none when K is absent, blank or 0 (reported through `onWarning`);
 * - each deck: the hull's waterplane area at mid-thickness inside the deck's box × thickness × density, centred on
 *   that area's centroid;
 * - each bulkhead: the hull's section area at mid-thickness (over the whole table height, nulls read as "no hull")
 *   × thickness × density.
 * Known differences from Vessel.js (its own defects, not reproduced): a deck bounded forward but starting at the aft
 * end loses its first station interval there, and waterplane centroids use a mirrored trapezoid centroid formula.
 * On gunnerus.json this makes Deck_1 2 % (4.3 t) heavier here than in Vessel.js.
 */
export class Structure {
  /** The hull (offsets table and its geometry). */
  readonly hull: Hull;
  /** Deck plates by name, as in the spec (`structure.decks`, empty when absent). */
  readonly decks: { readonly [name: string]: DeckSpec };
  /** Transverse bulkheads by name, as in the spec (`structure.bulkheads`, empty when absent). */
  readonly bulkheads: { readonly [name: string]: BulkheadSpec };
  private readonly spec: StructureSpec;

  /**
   * Builds the hull from `spec.hull` and keeps the decks and bulkheads.
   * @param spec `structure` of a validated specification; kept by reference (a `Ship` passes its private copy),
   *   so do not modify it afterwards. `toSpec()` returns copies.
   */
  constructor(spec: StructureSpec) {
    this.spec = spec;
    this.hull = new Hull(this.spec.hull);
    this.decks = this.spec.decks ?? {};
    this.bulkheads = this.spec.bulkheads ?? {};
  }

  /** The specification as given (deep copy). */
  toSpec(): StructureSpec {
    return cloneSpecJson(this.spec);
  }

  /**
   * Hull steel weight component, or undefined when the design state gives no K (see class notes); the Froude
   * number U/√(g L) takes g [m/s²] from `environment` (default `defaultEnvironment`).
   */
  hullSteel(designState: ShipState, onWarning?: WarningHandler, environment: Environment = defaultEnvironment): WeightComponent | undefined {
    const k = designState.parameter('K');
    if (!(k > 0)) {
      onWarning?.({
        code: 'ship.no-hull-steel',
        message: 'designState.calculationParameters.K is absent, blank or 0: the hull steel weight is taken as 0 (as Vessel.js does). Give K (≈ 0.03 for offshore vessels) to include it.',
      });
      return undefined;
    }
    const need = (name: string): number => {
      const v = designState.parameter(name);
      if (!(v > 0)) {
        throw new SpecError(`designState.calculationParameters.${name}`, 'must be a number > 0 when K is given (the hull steel weight needs it)', {
          found: designState.calculationParameters[name],
        });
      }
      return v;
    };
    const length = need('LWL_design');
    const draft = need('Draft_design');
    const blockCoefficient = need('Cb_design');
    const speed = designState.parameter('speed') * KNOT;
    const w = hullSteelWeight({
      k,
      length,
      beam: this.hull.boa,
      draft,
      depth: this.hull.depth,
      blockCoefficient,
      froudeNumber: speed / Math.sqrt(environment.g * length),
    });
    return { name: 'hull', kind: 'hull', ...w, inertia: shellInertia(w.mass, length, this.hull.boa, this.hull.depth) };
  }

  /** Weight component of one deck plate. */
  deckWeight(name: string, deck: DeckSpec): WeightComponent {
    const zc = deck.zFloor + 0.5 * deck.thickness;
    // A deck whose ends are given the wrong way round (xFwd < xAft, as in Vessel.js's Cruise.json) spans the same interval.
    const wp = this.hull.waterplane(zc, {
      minX: Math.min(deck.xAft, deck.xFwd),
      maxX: Math.max(deck.xAft, deck.xFwd),
      minY: deck.yCentre - 0.5 * deck.breadth,
      maxY: deck.yCentre + 0.5 * deck.breadth,
    });
    const mass = wp.area * deck.thickness * deck.density;
    const lx = wp.area > 0 ? wp.maxX - wp.minX : 0;
    const ly = wp.area > 0 ? wp.area / lx : 0; // equivalent rectangle of the same area
    return {
      name,
      kind: 'deck',
      mass,
      cg: { x: wp.area > 0 ? wp.xc : 0.5 * (deck.xAft + deck.xFwd), y: wp.area > 0 ? wp.yc : deck.yCentre, z: zc },
      inertia: { ixx: (mass * ly * ly) / 12, iyy: (mass * lx * lx) / 12, izz: (mass * (lx * lx + ly * ly)) / 12 },
    };
  }

  /** Weight component of one transverse bulkhead. */
  bulkheadWeight(name: string, bulkhead: BulkheadSpec): WeightComponent {
    const xc = bulkhead.xAft + 0.5 * bulkhead.thickness;
    const sc = this.hull.section(xc, this.hull.topZ, 'empty');
    const mass = sc.area * bulkhead.thickness * bulkhead.density;
    const h = this.hull.topZ - this.hull.bottomZ;
    const b = sc.area > 0 ? sc.area / h : 0; // equivalent rectangle of the same area
    return {
      name,
      kind: 'bulkhead',
      mass,
      cg: { x: xc, y: 0, z: sc.area > 0 ? sc.zc : 0.5 * (this.hull.topZ + this.hull.bottomZ) },
      inertia: { ixx: (mass * (b * b + h * h)) / 12, iyy: (mass * h * h) / 12, izz: (mass * b * b) / 12 },
    };
  }

  /** All structural weight components (hull steel when known, decks, bulkheads), in spec order; g from `environment`. */
  components(designState: ShipState, onWarning?: WarningHandler, environment: Environment = defaultEnvironment): WeightComponent[] {
    const out: WeightComponent[] = [];
    const steel = this.hullSteel(designState, onWarning, environment);
    if (steel) out.push(steel);
    for (const [name, deck] of Object.entries(this.decks)) out.push(this.deckWeight(name, deck));
    for (const [name, bh] of Object.entries(this.bulkheads)) out.push(this.bulkheadWeight(name, bh));
    return out;
  }

  /** Structural weight [kg] and its centre [m, spec frame]; g (for the hull steel's Froude number) from `environment`. */
  weight(designState: ShipState, onWarning?: WarningHandler, environment: Environment = defaultEnvironment): ShipWeight {
    return combineWeights(this.components(designState, onWarning, environment));
  }
}
