/**
 * The hulls of the BEM cases drawn from their ship specifications (`specs/fpso.json`, `specs/suezmax.json`,
 * `specs/barge.json`, Vessel.js format) as the library's `ShipObject`: the hull from the offsets, its waterline at
 * the draft of the spec's design condition, and the tanks and deck house of the derived objects. A body whose
 * main dimensions differ from its spec's (an upload with its own mass JSON) gets the spec scaled to them
 * (`scaleShip`), floating at its own draft.
 */
import { Ship, parseShipSpec, scaleShip, type ShipSpec } from 'vessel-hydro';
import { ShipObject, derivedBoxes } from 'vessel-hydro/three';
import fpsoText from '../../specs/fpso.json?raw';
import suezmaxText from '../../specs/suezmax.json?raw';
import bargeText from '../../specs/barge.json?raw';

/** The ship specifications of `specs/` that BEM bodies are drawn from. */
export type HullSpecName = 'fpso' | 'suezmax' | 'barge';

const TEXTS: Record<HullSpecName, string> = { fpso: fpsoText, suezmax: suezmaxText, barge: bargeText };

/** A parsed specification and the draft of its design condition [m]. */
export interface LoadedSpec {
  spec: ShipSpec;
  /** Draft of the design load state from the library's floating condition [m]. */
  draft: number;
  /** Main dimensions of the hull [m]. */
  length: number;
  beam: number;
  depth: number;
}

const loaded = new Map<HullSpecName, LoadedSpec>();

/** The spec `name` of `specs/`, parsed and floated once. */
export function loadSpec(name: HullSpecName): LoadedSpec {
  let entry = loaded.get(name);
  if (!entry) {
    const spec = parseShipSpec(JSON.parse(TEXTS[name]) as unknown, { fileName: `specs/${name}.json` });
    const { LOA, BOA, Depth } = spec.structure.hull.attributes;
    entry = { spec, draft: new Ship(spec).floatingCondition().draft, length: LOA, beam: BOA, depth: Depth };
    loaded.set(name, entry);
  }
  return entry;
}

/** Dimensions and colour a body is drawn with; omitted sizes are the spec's. */
export interface SpecHullOptions {
  /** Length overall [m]. */
  length?: number;
  /** Beam [m]. */
  beam?: number;
  /** Depth, keel to deck [m]. */
  depth?: number;
  /** Draft [m]: the waterline drawn (default the spec's design draft). */
  draft?: number;
  /** CSS colour of the hull above the waterline. */
  color?: string;
}

/** Relative difference below which a body counts as the spec's own size. */
const SAME_SIZE = 1e-6;

/**
 * The body drawn from spec `name`, in its body frame (origin midship on the centreline at the waterline): the
 * spec itself when `options` gives its dimensions (or none), otherwise the spec scaled to them.
 */
export function specShipObject(name: HullSpecName, options: SpecHullOptions = {}): ShipObject {
  const base = loadSpec(name);
  const length = options.length ?? base.length;
  const beam = options.beam ?? base.beam;
  const depth = options.depth ?? base.depth;
  const same = (a: number, b: number): boolean => Math.abs(a - b) <= SAME_SIZE * b;
  const spec = same(length, base.length) && same(beam, base.beam) && same(depth, base.depth)
    ? base.spec
    : scaleShip(base.spec, { length: length / base.length, beam: beam / base.beam, depth: depth / base.depth });
  const draft = options.draft ?? base.draft * (depth / base.depth);
  const hull = spec.structure.hull;
  const style = { ...(hull.style ?? {}), ...(options.color ? { upperColor: options.color } : {}) };
  return new ShipObject({ hull: { ...hull, style }, draft, boxes: derivedBoxes(spec) });
}
