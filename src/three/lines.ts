import { BufferAttribute, BufferGeometry, Line, LineBasicMaterial, Mesh, MeshStandardMaterial, SphereGeometry } from 'three';
import { VesselHydroError } from '../errors.js';

/** A point [m] of a catenary profile in the line's vertical plane: horizontal distance from the anchor, height above it. */
export interface ProfilePoint {
  /** Horizontal distance from the anchor along the line plane [m]. */
  x: number;
  /** Height above the anchor [m]. */
  z: number;
}

/**
 * Colour for a tension ratio T / breaking load (0 → green, 0.5 → yellow, ≥ 1 → red), written into
 * `out` as r, g, b in 0..1. Allocates nothing.
 */
export function tensionColor(ratio: number, out: { r: number; g: number; b: number }): { r: number; g: number; b: number } {
  const f = Math.min(Math.max(Number.isFinite(ratio) ? ratio : 1, 0), 1);
  out.r = f < 0.5 ? 0.15 + 1.7 * f : 1;
  out.g = f < 0.5 ? 0.8 : 0.8 * (1 - f) * 2;
  out.b = 0.15 * (1 - f);
  return out;
}

/**
 * A catenary mooring line: a three.js `Line` with a fixed number of vertices, rewritten in place by
 * {@link setShape} or {@link setPoints} (the seed paper's "vectors containing empty positions", Sect. 4.2).
 * Coloured by tension relative to the breaking load; hidden when broken. Its vertices are in the physics earth
 * frame: add it with `SceneSync.addLine`.
 */
export class CatenaryLineObject extends Line<BufferGeometry, LineBasicMaterial> {
  /** Vertex capacity. */
  readonly maxPoints: number;
  private readonly positions: Float32Array;

  /** A line with room for `maxPoints` vertices (integer ≥ 2, default 64); throws a `VesselHydroError` (`three.invalid-option`) otherwise. */
  constructor(maxPoints = 64) {
    if (!Number.isInteger(maxPoints) || maxPoints < 2) {
      throw new VesselHydroError('three.invalid-option', `CatenaryLineObject: maxPoints must be an integer ≥ 2, got ${maxPoints}`, { field: 'maxPoints' });
    }
    const positions = new Float32Array(3 * maxPoints);
    const g = new BufferGeometry();
    // BufferAttribute keeps this very array (Float32BufferAttribute would copy it), so writes reach the GPU.
    g.setAttribute('position', new BufferAttribute(positions, 3));
    g.setDrawRange(0, 0);
    super(g, new LineBasicMaterial({ color: '#33cc44' }));
    this.maxPoints = maxPoints;
    this.positions = positions;
    this.name = 'mooringLine';
    this.frustumCulled = false;
  }

  /**
   * Places the profile (points from the anchor, in the vertical plane through anchor and fairlead) in the
   * earth frame: each point is anchor + x·ĥ + z·ẑ with ĥ the horizontal unit vector from anchor to fairlead.
   * Uses at most `maxPoints` points. Allocates nothing.
   */
  setShape(anchor: ArrayLike<number>, fairlead: ArrayLike<number>, profile: ArrayLike<ProfilePoint>): void {
    const dx = fairlead[0]! - anchor[0]!;
    const dy = fairlead[1]! - anchor[1]!;
    const h = Math.hypot(dx, dy);
    const ux = h > 0 ? dx / h : 1;
    const uy = h > 0 ? dy / h : 0;
    const n = Math.min(profile.length, this.maxPoints);
    const p = this.positions;
    for (let i = 0; i < n; i++) {
      const q = profile[i]!;
      p[3 * i] = anchor[0]! + q.x * ux;
      p[3 * i + 1] = anchor[1]! + q.x * uy;
      p[3 * i + 2] = anchor[2]! + q.z;
    }
    this.geometry.setDrawRange(0, n);
    this.geometry.getAttribute('position').needsUpdate = true;
  }

  /**
   * Copies `count` earth-frame points [m] given interleaved (x0, y0, z0, x1, …), e.g. from
   * `MooringLine.pointsInto`; at most `maxPoints`. Allocates nothing.
   */
  setPoints(points: ArrayLike<number>, count: number = Math.floor(points.length / 3)): void {
    const n = Math.min(count, this.maxPoints, Math.floor(points.length / 3));
    const p = this.positions;
    for (let i = 0; i < 3 * n; i++) p[i] = points[i]!;
    this.geometry.setDrawRange(0, n);
    this.geometry.getAttribute('position').needsUpdate = true;
  }

  /** Colours the line by tension / breaking load (dimensionless). */
  setTensionRatio(ratio: number): void {
    tensionColor(ratio, this.material.color);
  }

  /** Hides a broken line (and shows it again when repaired). */
  setBroken(broken: boolean): void {
    this.visible = !broken;
  }

  /** Vertex `i` as last written (earth frame [m]), into `out`. */
  vertex(i: number, out: number[] = [0, 0, 0]): number[] {
    out[0] = this.positions[3 * i]!;
    out[1] = this.positions[3 * i + 1]!;
    out[2] = this.positions[3 * i + 2]!;
    return out;
  }

  /** Number of vertices drawn. */
  get pointCount(): number {
    return this.geometry.drawRange.count;
  }

  /** Frees the GPU resources of its geometry and material. */
  override dispose(): void {
    this.geometry.dispose();
    this.material.dispose();
    super.dispose();
  }
}

/** A hawser: a three.js `Line` between two attachment points (earth frame), coloured by tension ratio, hidden when broken. */
export class HawserObject extends Line<BufferGeometry, LineBasicMaterial> {
  private readonly positions: Float32Array;

  /** A two-vertex line with its own position buffer; add it with `SceneSync.addHawser`. */
  constructor() {
    const positions = new Float32Array(6);
    const g = new BufferGeometry();
    // BufferAttribute keeps this very array (Float32BufferAttribute would copy it), so writes reach the GPU.
    g.setAttribute('position', new BufferAttribute(positions, 3));
    super(g, new LineBasicMaterial({ color: '#33cc44' }));
    this.positions = positions;
    this.name = 'hawser';
    this.frustumCulled = false;
  }

  /** Sets both ends (earth frame [m]). Allocates nothing. */
  setEnds(a: ArrayLike<number>, b: ArrayLike<number>): void {
    for (let i = 0; i < 3; i++) {
      this.positions[i] = a[i]!;
      this.positions[3 + i] = b[i]!;
    }
    this.geometry.getAttribute('position').needsUpdate = true;
  }

  /** Colours by tension / breaking load (dimensionless). */
  setTensionRatio(ratio: number): void {
    tensionColor(ratio, this.material.color);
  }

  /** Hides a broken hawser. */
  setBroken(broken: boolean): void {
    this.visible = !broken;
  }

  /** Frees the GPU resources of its geometry and material. */
  override dispose(): void {
    this.geometry.dispose();
    this.material.dispose();
    super.dispose();
  }
}

/**
 * A small sphere marking a fairlead (on a body: add it to the body's object, in body coordinates) or an
 * anchor (on the seabed, earth coordinates: `SceneSync.addStatic`).
 */
export class MarkerObject extends Mesh<SphereGeometry, MeshStandardMaterial> {
  /** A sphere of `radius` [m] (default 0.6) at `position` (x, y, z) [m], in CSS `color` (default amber). */
  constructor(position: ArrayLike<number> = [0, 0, 0], radius = 0.6, color = '#ffcc00') {
    super(new SphereGeometry(1, 12, 8), new MeshStandardMaterial({ color }));
    this.scale.setScalar(radius);
    this.position.set(position[0]!, position[1]!, position[2]!);
    this.name = 'marker';
  }

  /** Frees the GPU resources of its geometry and material. */
  override dispose(): void {
    this.geometry.dispose();
    this.material.dispose();
    super.dispose();
  }
}
