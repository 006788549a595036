import {
  BoxGeometry, BufferGeometry, Color, DoubleSide, Float32BufferAttribute, Group, LineBasicMaterial, LineLoop,
  Mesh, MeshStandardMaterial,
} from 'three';
import { VesselHydroError } from '../errors.js';
import { disposeTree } from './dispose.js';
import { HullGeometry, waterlineLoop, type HullShape } from './hull.js';

/** Spec-frame coordinates [m] of the body origin (x from the aft end, y from the centreline, z from the baseline). */
export interface SpecOrigin {
  /** Distance of the body origin from the aft end (spec x) [m]. */
  x: number;
  /** Distance of the body origin from the centreline (spec y, positive to port) [m]; default 0. */
  y?: number;
  /** Height of the body origin above the baseline (spec z) [m]; usually the draft. */
  z: number;
}

/** A box-shaped derived object (tank, block) of a ship spec, resolved from its base object. */
export interface DerivedBox {
  /** Identifier (`derivedObjects[i].id`). */
  id?: string;
  /** Centre x, y and bottom z in the spec frame [m]. */
  xCentre: number;
  /** Centre y from the centreline (spec frame) [m]. */
  yCentre: number;
  /** Bottom z above the baseline (spec frame) [m]. */
  zBase: number;
  /** Box size [m]. */
  length: number;
  /** Box breadth along y [m]. */
  breadth: number;
  /** Box height along z [m]. */
  height: number;
  /** CSS colour from `style.color`. */
  color?: string;
}

/** The parts of a Vessel.js spec used to list its derived boxes (`baseObjects`, `derivedObjects`). */
export interface DerivedObjectsSpec {
  /** Base objects by `id`, with their box size (length, breadth, height) [m]. */
  baseObjects?: readonly { id: string; boxDimensions?: { length: number; breadth: number; height: number } }[];
  /** Placed instances: a base object (by id or inline) at `referenceState` (xCentre, yCentre, zBase in the spec frame [m]). */
  derivedObjects?: readonly {
    id?: string;
    /** Id of a base object, or the base object itself. */
    baseObject: string | { id?: string; boxDimensions?: { length: number; breadth: number; height: number } };
    referenceState: { xCentre: number; yCentre: number; zBase: number };
    /** Vessel.js `style`; its `color` (a CSS colour string) is used when present. */
    style?: unknown;
  }[];
}

/** Resolves each derived object of a spec to a box (objects whose base object has no `boxDimensions` are skipped). */
export function derivedBoxes(spec: DerivedObjectsSpec): DerivedBox[] {
  const bases = new Map((spec.baseObjects ?? []).map((b) => [b.id, b]));
  const out: DerivedBox[] = [];
  for (const d of spec.derivedObjects ?? []) {
    const dims = typeof d.baseObject === 'string' ? bases.get(d.baseObject)?.boxDimensions : d.baseObject.boxDimensions;
    if (!dims) continue;
    const box: DerivedBox = { xCentre: d.referenceState.xCentre, yCentre: d.referenceState.yCentre, zBase: d.referenceState.zBase, ...dims };
    if (d.id !== undefined) box.id = d.id;
    const color = (d.style as { color?: unknown } | undefined)?.color;
    if (typeof color === 'string') box.color = color;
    out.push(box);
  }
  return out;
}

/**
 * One merged geometry of many boxes in the spec frame [m] with per-vertex colours (`color` attribute) from
 * each box's `color` (default `defaultColor`): a ship with 100 tanks stays one draw call.
 */
export function derivedBoxesGeometry(boxes: readonly DerivedBox[], defaultColor = '#b0b8c0'): BufferGeometry {
  const positions: number[] = [];
  const normals: number[] = [];
  const colors: number[] = [];
  const index: number[] = [];
  const unit = new BoxGeometry(1, 1, 1);
  const up = unit.getAttribute('position');
  const un = unit.getAttribute('normal');
  const ui = unit.getIndex()!;
  const c = new Color();
  for (const b of boxes) {
    c.set(b.color ?? defaultColor);
    const base = positions.length / 3;
    for (let i = 0; i < up.count; i++) {
      positions.push(b.xCentre + up.getX(i) * b.length, b.yCentre + up.getY(i) * b.breadth, b.zBase + (up.getZ(i) + 0.5) * b.height);
      normals.push(un.getX(i), un.getY(i), un.getZ(i));
      colors.push(c.r, c.g, c.b);
    }
    for (let i = 0; i < ui.count; i++) index.push(base + ui.getX(i));
  }
  unit.dispose();
  const g = new BufferGeometry();
  g.setAttribute('position', new Float32BufferAttribute(positions, 3));
  g.setAttribute('normal', new Float32BufferAttribute(normals, 3));
  g.setAttribute('color', new Float32BufferAttribute(colors, 3));
  g.setIndex(index);
  return g;
}

/** Options of {@link ShipObject}. */
export interface ShipObjectOptions {
  /** The hull (`spec.structure.hull`). */
  hull: HullShape;
  /** Draft above the baseline [m]: the waterline drawn and the colour split. */
  draft: number;
  /** Spec-frame position of the body origin; default midship on the centreline at the draft. */
  origin?: SpecOrigin;
  /** Derived boxes (see {@link derivedBoxes}). */
  boxes?: readonly DerivedBox[];
  /** Colour of the waterline loop; default dark blue. */
  waterlineColor?: string;
}

/**
 * A ship as a three.js group in its body frame (x to the bow, y to port, z up; origin on the calm waterplane):
 * the hull mesh (underwater part in `style.lowerColor`, the rest in `style.upperColor`), its waterline loop and
 * its derived objects, in a child group shifted by the spec origin. Add it to a `SceneSync` as a body; the
 * group itself is moved there. `clone()` shares geometries and materials, as three.js clones do.
 */
export class ShipObject extends Group {
  /**
   * The ship of `options`. Without options an empty group named `ship` (what three.js's `clone()` and `copy()`
   * start from).
   */
  constructor(options?: ShipObjectOptions) {
    super();
    this.name = 'ship';
    if (options === undefined) return;
    const { hull, draft } = options;
    const origin = options.origin ?? { x: hull.attributes.LOA / 2, y: 0, z: draft };
    const style = hull.style ?? {};
    const opacity = style.opacity ?? 1;
    const material = (color: string): MeshStandardMaterial => new MeshStandardMaterial({
      color, roughness: 0.7, metalness: 0.1, side: DoubleSide, transparent: opacity < 1, opacity, depthWrite: opacity >= 1,
    });
    const content = new Group();
    content.position.set(-origin.x, -(origin.y ?? 0), -origin.z);
    this.add(content);
    const hullMesh = new Mesh(new HullGeometry(hull, { draft }), [material(style.lowerColor ?? '#7a1f1f'), material(style.upperColor ?? '#d8d8d8')]);
    hullMesh.name = 'hull';
    content.add(hullMesh);
    const loop = waterlineLoop(hull, draft);
    if (loop.length >= 9) {
      const lg = new BufferGeometry();
      lg.setAttribute('position', new Float32BufferAttribute(loop, 3));
      const line = new LineLoop(lg, new LineBasicMaterial({ color: options.waterlineColor ?? '#0a2a66' }));
      line.name = 'waterline';
      content.add(line);
    }
    if (options.boxes && options.boxes.length > 0) {
      const boxes = new Mesh(derivedBoxesGeometry(options.boxes), new MeshStandardMaterial({ vertexColors: true, roughness: 0.8 }));
      boxes.name = 'derivedObjects';
      content.add(boxes);
    }
  }

  /** Frees the GPU resources of the hull, waterline and derived-object geometries and materials (shared with clones). */
  override dispose(): void {
    disposeTree(this);
  }
}

/** Options of {@link BoxObject}. */
export interface BoxObjectOptions {
  /** Length along body x [m]. */
  length: number;
  /** Breadth along body y [m]. */
  breadth: number;
  /** Height along body z [m]. */
  height: number;
  /** Draft [m]: the box bottom is at z = −draft in the body frame. */
  draft: number;
  /** CSS colour above the waterline; default grey. */
  upperColor?: string;
  /** CSS colour below the waterline; default dark red. */
  lowerColor?: string;
}

/**
 * A box body (barge, BEM body placeholder) in its body frame: bottom at z = −draft, a darker underwater
 * part, and the waterline drawn at z = 0. A {@link ShipObject} with a box hull.
 */
export class BoxObject extends ShipObject {
  /**
   * A box of `length` × `breadth` × `height` [m] (each > 0, otherwise a `VesselHydroError` `three.invalid-option`)
   * floating at `draft` [m]. Without options an empty group named `box` (for `clone()`).
   */
  constructor(options?: BoxObjectOptions) {
    if (options === undefined) {
      super();
    } else {
      const { length, breadth, height, draft } = options;
      for (const [name, v] of [['length', length], ['breadth', breadth], ['height', height]] as const) {
        if (!(v > 0)) throw new VesselHydroError('three.invalid-option', `BoxObject: ${name} must be positive [m], got ${v}`, { field: name });
      }
      const hull: HullShape = {
        attributes: { LOA: length, BOA: breadth, Depth: height },
        halfBreadths: { waterlines: [0, 1], stations: [0, 1], table: [[1, 1], [1, 1]] },
        style: { upperColor: options.upperColor ?? '#c9c9c9', lowerColor: options.lowerColor ?? '#7a1f1f' },
      };
      super({ hull, draft, origin: { x: length / 2, y: 0, z: draft } });
    }
    this.name = 'box';
  }
}
