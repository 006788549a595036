import { VesselHydroError } from '../errors.js';
import type { ShipSpec } from './spec.js';
import { validateShipSpec } from './specValidation.js';

/** Linear scale factors of the main dimensions (default 1). */
export interface ScaleFactors {
  /** Factor on lengths along x (LOA, APP, positions and lengths of objects, decks, bulkheads, LWL_design). */
  length?: number;
  /** Factor on lengths along y (BOA, transverse positions and breadths). */
  beam?: number;
  /** Factor on lengths along z (Depth, heights, deck levels, Draft_design). */
  depth?: number;
}

/** Options of `scaleShip`. */
export interface ScaleShipOptions {
  /**
   * How object lightweights change: `'constant'` (default, as Vessel.js's scaling example: equipment keeps its mass)
   * or `'volume'` (each lightweight scales with length × beam × depth like its box, so the whole ship scales
   * roughly geometrically and keeps floating at a proportional draft over wide slider ranges).
   */
  lightweight?: 'constant' | 'volume';
}

/**
 * A new specification with the main dimensions scaled geometrically (the paper's length/beam/depth sliders,
 * after Vessel.js's `scaleShipSpec` example): the hull's LOA, BOA, Depth and APP scale while its offsets — fractions
 * of them — stay; decks, bulkheads, object positions, box dimensions and centres of gravity scale along their axes;
 * tank capacities scale with length × beam × depth; `LWL_design` scales with length and `Draft_design` with depth.
 * Plate thicknesses stay, so structure weights follow the new areas when the ship recomputes them; object
 * lightweights stay too (as in Vessel.js) unless `options.lightweight` is `'volume'`. `attributes.radiiOfGyration` (if any) scales kxx with beam, kyy and kzz with length.
 * The input is not modified; the result is validated (`SpecError` on a non-positive factor).
 */
export function scaleShip(spec: ShipSpec, factors: ScaleFactors, options: ScaleShipOptions = {}): ShipSpec {
  const fl = factors.length ?? 1;
  const fb = factors.beam ?? 1;
  const fd = factors.depth ?? 1;
  for (const [name, f] of [['length', fl], ['beam', fb], ['depth', fd]] as const) {
    if (!(f > 0) || !Number.isFinite(f)) throw new VesselHydroError('ship.invalid-scale', `scaleShip: the ${name} factor must be a positive number, got ${f}.`, { field: name });
  }
  const out = validateShipSpec(spec); // a validated private copy
  const ha = out.structure.hull.attributes;
  ha.LOA *= fl;
  ha.BOA *= fb;
  ha.Depth *= fd;
  if (typeof ha.APP === 'number') ha.APP *= fl;
  for (const deck of Object.values(out.structure.decks ?? {})) {
    deck.xAft *= fl;
    deck.xFwd *= fl;
    deck.yCentre *= fb;
    deck.breadth *= fb;
    deck.zFloor *= fd;
  }
  for (const bh of Object.values(out.structure.bulkheads ?? {})) bh.xAft *= fl;
  const cp = out.designState?.calculationParameters;
  if (cp) {
    if (typeof cp.LWL_design === 'number') cp.LWL_design *= fl;
    if (typeof cp.Draft_design === 'number') cp.Draft_design *= fd;
  }
  const scaleCg = (cg: [number, number, number]): void => {
    cg[0] *= fl;
    cg[1] *= fb;
    cg[2] *= fd;
  };
  const inline = out.derivedObjects.flatMap((d) => (typeof d.baseObject === 'string' ? [] : [d.baseObject]));
  for (const b of [...out.baseObjects, ...inline]) {
    if (b.boxDimensions) {
      if (typeof b.boxDimensions.length === 'number') b.boxDimensions.length *= fl;
      if (typeof b.boxDimensions.breadth === 'number') b.boxDimensions.breadth *= fb;
      if (typeof b.boxDimensions.height === 'number') b.boxDimensions.height *= fd;
    }
    const wi = b.weightInformation;
    if (typeof wi.volumeCapacity === 'number') wi.volumeCapacity *= fl * fb * fd;
    if (options.lightweight === 'volume') wi.lightweight *= fl * fb * fd;
    if (wi.cg) scaleCg(wi.cg);
    if (wi.fullnessCGMapping) for (const cg of wi.fullnessCGMapping.cgs) scaleCg(cg);
  }
  for (const d of out.derivedObjects) {
    d.referenceState.xCentre *= fl;
    d.referenceState.yCentre *= fb;
    d.referenceState.zBase *= fd;
  }
  const radii = out.attributes?.radiiOfGyration;
  if (radii && typeof radii === 'object' && !Array.isArray(radii)) {
    const r = radii as { [key: string]: unknown };
    if (typeof r.kxx === 'number') r.kxx *= fb;
    if (typeof r.kyy === 'number') r.kyy *= fl;
    if (typeof r.kzz === 'number') r.kzz *= fl;
  }
  return validateShipSpec(out);
}
