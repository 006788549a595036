import { Group, Vector3, type Object3D } from 'three';
import { VesselHydroError } from '../errors.js';
import { disposeTree } from './dispose.js';
import type { OceanSurface } from './ocean.js';
import type { CatenaryLineObject, HawserObject, ProfilePoint } from './lines.js';

/** Shape and load of one mooring line at an instant (earth frame, z up). */
export interface LineState {
  /** Anchor point [m]. */
  anchor: ArrayLike<number>;
  /** Fairlead point [m]. */
  fairlead: ArrayLike<number>;
  /**
   * Profile from the anchor in the vertical anchor–fairlead plane [m], e.g. `CatenarySolution.points(n)`;
   * used when `points` is not given.
   */
  profile?: ArrayLike<ProfilePoint>;
  /** Earth-frame points interleaved x, y, z [m], e.g. from `MooringLine.pointsInto`; preferred over `profile`. */
  points?: ArrayLike<number>;
  /** Fairlead tension / breaking load. */
  tensionRatio: number;
  /** True when the line has broken (it disappears). */
  broken?: boolean;
}

/** Ends and load of a hawser at an instant (earth frame, z up). */
export interface HawserState {
  /** End on body A [m]. */
  a: ArrayLike<number>;
  /** End on body B [m]. */
  b: ArrayLike<number>;
  /** Tension / breaking load. */
  tensionRatio: number;
  /** True when broken. */
  broken?: boolean;
}

/** The simulation state a scene shows: time, body poses and optional line states. */
export interface SceneState {
  /** Simulation time [s] (drives the ocean surface). */
  time: number;
  /** Earth-frame poses, 6 per body in `addBody` order: x, y, z [m], roll, pitch, yaw [rad] (z-y-x Euler). */
  poses: ArrayLike<number>;
  /** One per `addLine`, in order; omitted lines keep their last shape. */
  lines?: readonly LineState[];
  /** One per `addHawser`, in order. */
  hawsers?: readonly HawserState[];
}

/**
 * Moves every three.js object of a case from the simulation state. It owns the one z-up (physics) to y-up
 * (three.js) transform: {@link root} is rotated −90° about x, so its children are placed in physics
 * coordinates (x, y, z up) and appear y-up in the scene. Nothing else in the project converts frames.
 * {@link update} allocates nothing.
 */
export class SceneSync {
  /** Add this to the three.js scene; everything of the case lives below it, in the physics earth frame. */
  readonly root: Group;
  private readonly bodies: Object3D[] = [];
  private readonly lines: CatenaryLineObject[] = [];
  private readonly hawsers: HawserObject[] = [];
  private ocean: OceanSurface | undefined;

  /** An empty scene root that maps the physics frame (z up) to three.js (y up): (x, y, z) → (x, z, −y). */
  constructor() {
    this.root = new Group();
    this.root.name = 'vessel-hydro (physics frame, z up)';
    // Physics (x, y, z) → three.js (x, z, −y): a proper rotation of −90° about x.
    this.root.rotation.x = -Math.PI / 2;
    this.root.updateMatrixWorld(true);
  }

  /** Adds a body (built in its body frame, e.g. a `ShipObject` or `BoxObject`); returns its index in `SceneState.poses`. */
  addBody(object: Object3D): number {
    object.rotation.order = 'ZYX'; // R = Rz(yaw)·Ry(pitch)·Rx(roll), as CONVENTIONS.md's motions
    this.root.add(object);
    this.bodies.push(object);
    return this.bodies.length - 1;
  }

  /** Removes every body (e.g. before rebuilding a fleet); returns the removed objects for disposal. */
  clearBodies(): Object3D[] {
    for (const b of this.bodies) this.root.remove(b);
    return this.bodies.splice(0, this.bodies.length);
  }

  /** Number of bodies. */
  get bodyCount(): number {
    return this.bodies.length;
  }

  /** Body object `i`. */
  body(i: number): Object3D {
    const b = this.bodies[i];
    if (!b) throw new VesselHydroError('three.index-out-of-range', `SceneSync: no body ${i}; ${this.bodies.length} bodies were added`, { field: 'i' });
    return b;
  }

  /** Adds a mooring line; returns its index in `SceneState.lines`. */
  addLine(line: CatenaryLineObject): number {
    this.root.add(line);
    this.lines.push(line);
    return this.lines.length - 1;
  }

  /** Removes every mooring line; returns them for disposal. */
  clearLines(): CatenaryLineObject[] {
    for (const l of this.lines) this.root.remove(l);
    return this.lines.splice(0, this.lines.length);
  }

  /** Adds a hawser; returns its index in `SceneState.hawsers`. */
  addHawser(hawser: HawserObject): number {
    this.root.add(hawser);
    this.hawsers.push(hawser);
    return this.hawsers.length - 1;
  }

  /** Sets (or with undefined removes) the ocean surface. */
  setOcean(ocean: OceanSurface | undefined): void {
    if (this.ocean) this.root.remove(this.ocean);
    this.ocean = ocean;
    if (ocean) this.root.add(ocean);
  }

  /** Adds a static object given in earth coordinates (seabed, anchor markers). */
  addStatic(object: Object3D): void {
    this.root.add(object);
  }

  /** Moves bodies, redraws the ocean at `state.time` and updates line shapes and colours. Allocates nothing. */
  update(state: SceneState): void {
    const p = state.poses;
    const n = Math.min(this.bodies.length, Math.floor(p.length / 6));
    for (let i = 0; i < n; i++) {
      const o = 6 * i;
      const b = this.bodies[i]!;
      b.position.set(p[o]!, p[o + 1]!, p[o + 2]!);
      b.rotation.set(p[o + 3]!, p[o + 4]!, p[o + 5]!, 'ZYX');
    }
    this.ocean?.update(state.time);
    const ls = state.lines;
    if (ls) {
      for (let i = 0; i < ls.length && i < this.lines.length; i++) {
        const s = ls[i]!;
        const line = this.lines[i]!;
        line.setBroken(s.broken === true);
        if (s.broken) continue;
        if (s.points) line.setPoints(s.points);
        else if (s.profile) line.setShape(s.anchor, s.fairlead, s.profile);
        line.setTensionRatio(s.tensionRatio);
      }
    }
    const hs = state.hawsers;
    if (hs) {
      for (let i = 0; i < hs.length && i < this.hawsers.length; i++) {
        const s = hs[i]!;
        const h = this.hawsers[i]!;
        h.setBroken(s.broken === true);
        if (s.broken) continue;
        h.setEnds(s.a, s.b);
        h.setTensionRatio(s.tensionRatio);
      }
    }
  }

  /**
   * Frees the GPU resources of everything below {@link root} (bodies, ocean, lines, hawsers, static objects: their
   * geometries and materials) and empties the scene; the `SceneSync` can then be filled again.
   */
  dispose(): void {
    for (const child of this.root.children) disposeTree(child);
    this.root.clear();
    this.bodies.length = 0;
    this.lines.length = 0;
    this.hawsers.length = 0;
    this.ocean = undefined;
  }

  /** Earth-frame point (x, y, z up) [m] → three.js world coordinates (y up), into `out` (for cameras and labels). */
  toView(x: number, y: number, z: number, out: Vector3): Vector3 {
    return out.set(x, y, z).applyMatrix4(this.root.matrixWorld);
  }

  /** three.js world coordinates → earth frame (inverse of {@link toView}), into `out` as x, y, z. */
  fromView(v: Vector3, out: Vector3): Vector3 {
    // The root is a pure rotation (−90° about x) at the scene origin: its inverse maps (X, Y, Z) → (X, −Z, Y).
    return out.set(v.x, -v.z, v.y);
  }
}
