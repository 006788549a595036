import { BufferGeometry, DoubleSide, Group, GridHelper, Mesh, MeshStandardMaterial, PlaneGeometry } from 'three';
import { VesselHydroError } from '../errors.js';

/** Free-surface elevation ζ(x, y, t) [m] at earth-frame point (x, y) [m] and time t [s] (z up, 0 = calm). */
export type WaveElevation = (x: number, y: number, t: number) => number;

/** Options of {@link OceanSurface}. */
export interface OceanSurfaceOptions {
  /** Side lengths of the square patch [m]; default 400. */
  size?: number;
  /** Quads per side; default 128. */
  segments?: number;
  /** Earth-frame centre of the patch [m]; default the origin. */
  centerX?: number;
  /** Earth-frame y of the patch centre [m]; default 0. */
  centerY?: number;
  /** Colour and opacity; defaults sea blue, 0.75. */
  color?: string;
  /** Opacity, 0 (invisible) … 1 (opaque); default 0.75. */
  opacity?: number;
}

/**
 * The ocean entity: a mesh (as three.js's own `Water` add-on is) of a square grid in the earth frame (z up) whose
 * heights come from the same wave-elevation function as the physics, so the drawn wave matches the motions
 * (seed paper Sect. 4.2). {@link update} rewrites heights and normals in place and allocates nothing. Add it to
 * a scene through `SceneSync.setOcean`, which places it in the physics frame.
 */
export class OceanSurface extends Mesh<BufferGeometry, MeshStandardMaterial> {
  /** Vertices per side. */
  readonly verticesPerSide: number;
  private readonly positions: Float32Array;
  private readonly normals: Float32Array;
  private readonly spacing: number;
  /** The elevation function drawn; replace it to change the sea (regular → irregular). */
  elevation: WaveElevation;

  /**
   * A square patch drawing `elevation` (defaults: 400 m wide, 128 segments, centred on the earth origin); throws
   * a `VesselHydroError` (`three.invalid-option`) for a non-positive size or segment count.
   */
  constructor(elevation: WaveElevation, options: OceanSurfaceOptions = {}) {
    const { size = 400, segments = 128, centerX = 0, centerY = 0, color = '#1d5c8c', opacity = 0.75 } = options;
    if (!(size > 0)) throw new VesselHydroError('three.invalid-option', `OceanSurface: size must be positive [m], got ${size}`, { field: 'size' });
    if (!Number.isInteger(segments) || segments < 1) {
      throw new VesselHydroError('three.invalid-option', `OceanSurface: segments must be a positive integer, got ${segments}`, { field: 'segments' });
    }
    const geometry = new PlaneGeometry(size, size, segments, segments); // in the xy plane, normal +z
    geometry.translate(centerX, centerY, 0);
    geometry.deleteAttribute('uv');
    super(geometry, new MeshStandardMaterial({
      color, roughness: 0.35, metalness: 0.05, transparent: opacity < 1, opacity, side: DoubleSide, depthWrite: false,
    }));
    this.elevation = elevation;
    this.positions = geometry.getAttribute('position').array as Float32Array;
    this.normals = geometry.getAttribute('normal').array as Float32Array;
    this.verticesPerSide = segments + 1;
    this.spacing = size / segments;
    this.name = 'ocean';
    this.frustumCulled = false;
  }

  /** Sets every vertex height to ζ(x, y, t) at time `t` [s] and recomputes normals by central differences. Allocates nothing. */
  update(t: number): void {
    const p = this.positions;
    const nrm = this.normals;
    const n = this.verticesPerSide;
    const zeta = this.elevation;
    for (let i = 0, k = 0; i < n * n; i++, k += 3) p[k + 2] = zeta(p[k]!, p[k + 1]!, t);
    const h2 = 2 * this.spacing;
    // PlaneGeometry rows run from +y (row 0) to −y; columns from −x to +x.
    for (let r = 0; r < n; r++) {
      const rUp = r === 0 ? r : r - 1;
      const rDown = r === n - 1 ? r : r + 1;
      for (let c = 0; c < n; c++) {
        const cL = c === 0 ? c : c - 1;
        const cR = c === n - 1 ? c : c + 1;
        const dzdx = (p[3 * (r * n + cR) + 2]! - p[3 * (r * n + cL) + 2]!) / (h2 * (cR - cL) / 2);
        const dzdy = (p[3 * (rUp * n + c) + 2]! - p[3 * (rDown * n + c) + 2]!) / (h2 * (rDown - rUp) / 2);
        const inv = 1 / Math.sqrt(dzdx * dzdx + dzdy * dzdy + 1);
        const k = 3 * (r * n + c);
        nrm[k] = -dzdx * inv;
        nrm[k + 1] = -dzdy * inv;
        nrm[k + 2] = inv;
      }
    }
    const g = this.geometry;
    g.getAttribute('position').needsUpdate = true;
    g.getAttribute('normal').needsUpdate = true;
  }

  /** Height [m] of vertex (row, column) as last drawn (row 0 at +y, column 0 at −x). */
  heightAt(row: number, column: number): number {
    return this.positions[3 * (row * this.verticesPerSide + column) + 2]!;
  }

  /** Frees the GPU resources of its geometry and material. */
  override dispose(): void {
    this.geometry.dispose();
    this.material.dispose();
    super.dispose();
  }
}

/** Options of {@link SeabedObject}. */
export interface SeabedOptions {
  /** Side length [m]; default 600. */
  size?: number;
  /** Earth-frame centre [m]. */
  centerX?: number;
  /** Earth-frame y of the seabed centre [m]; default 0. */
  centerY?: number;
  /** Colour; default sand. */
  color?: string;
  /** Grid line spacing [m] drawn on the seabed; default 25 (0 = none). */
  gridSpacing?: number;
}

/** The seabed entity: a flat plane at z = −depth [m] with a faint grid, in the earth frame (add with `SceneSync.addStatic`). */
export class SeabedObject extends Group {
  /** The sand-coloured plane. */
  readonly plane: Mesh<PlaneGeometry, MeshStandardMaterial>;
  /** The grid drawn on it, or undefined for `gridSpacing: 0`. */
  readonly grid: GridHelper | undefined;

  /**
   * A seabed `depth` [m] below the calm surface (finite, > 0; otherwise a `VesselHydroError`
   * `three.invalid-option`), `size` [m] square, centred on (`centerX`, `centerY`) [m].
   */
  constructor(depth: number, options: SeabedOptions = {}) {
    if (!(depth > 0) || !Number.isFinite(depth)) {
      throw new VesselHydroError('three.invalid-option', `SeabedObject: depth must be a finite positive depth [m], got ${depth}`, { field: 'depth' });
    }
    super();
    const { size = 600, centerX = 0, centerY = 0, color = '#a08a60', gridSpacing = 25 } = options;
    this.name = 'seabed';
    this.plane = new Mesh(new PlaneGeometry(size, size), new MeshStandardMaterial({ color, roughness: 1, side: DoubleSide }));
    this.plane.position.set(centerX, centerY, -depth);
    this.add(this.plane);
    if (gridSpacing > 0) {
      const divisions = Math.max(1, Math.round(size / gridSpacing));
      const grid = new GridHelper(size, divisions, '#6e5e40', '#8a7650');
      grid.rotation.x = Math.PI / 2; // GridHelper lies in its xz plane; the seabed lies in the earth xy plane
      grid.position.set(centerX, centerY, -depth + 0.05);
      this.add(grid);
      this.grid = grid;
    } else {
      this.grid = undefined;
    }
  }

  /** Frees the GPU resources of the plane and the grid. */
  override dispose(): void {
    this.plane.geometry.dispose();
    this.plane.material.dispose();
    this.grid?.dispose();
    super.dispose();
  }
}
