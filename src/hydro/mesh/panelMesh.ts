/**
 * A panel mesh of a body's wetted surface for the panel-method solver: flat quadrilaterals and triangles in the
 * earth frame [m], normals pointing out of the body into the fluid (WAMIT and Capytaine convention).
 */
import { VesselHydroError } from '../../errors.js';

/** A mesh of flat panels: quadrilaterals, or triangles that repeat their last vertex. */
export interface PanelMesh {
  /** Optional name (file name or body name), used in messages. */
  readonly name?: string;
  /** Vertex coordinates x, y, z per vertex [m], earth frame (z up, z = 0 the mean free surface). */
  readonly vertices: Float64Array;
  /** Number of vertices (vertices.length / 3). */
  readonly vertexCount: number;
  /** Four vertex indices per panel (0-based); a triangle repeats its third index as the fourth. */
  readonly panels: Uint32Array;
  /** Number of panels (panels.length / 4). */
  readonly panelCount: number;
  /** Unit normal per panel (3 per panel), pointing out of the body into the fluid. */
  readonly normals: Float64Array;
  /** Centroid per panel (3 per panel) [m]. */
  readonly centroids: Float64Array;
  /** Area per panel [m²]. */
  readonly areas: Float64Array;
  /**
   * Interior free-surface panels (the lid at z = 0, normals up) for irregular-frequency removal, when the source
   * carried them (a WAMIT low-order `.gdf` for IRR = 1 lists them with the hull); not part of the wetted surface.
   */
  readonly lid?: PanelMesh;
}

/**
 * Builds a {@link PanelMesh} from vertices (3 per vertex, m) and panels (4 indices per panel, a triangle repeating
 * its last index), computing normals (from the vertex order, counter-clockwise seen from the fluid), centroids and
 * areas. Keeps the given arrays. Checks indices only; mesh validation (zero areas, orientation) is done by the
 * mesh readers.
 * @throws VesselHydroError `mesh.invalid` for lengths that are not multiples of 3 / 4 or indices out of range
 */
export function createPanelMesh(vertices: Float64Array, panels: Uint32Array, name?: string): PanelMesh {
  if (vertices.length % 3 !== 0) throw new VesselHydroError('mesh.invalid', `panel mesh${name ? ` ${name}` : ''}: vertices must hold 3 numbers per vertex, got ${vertices.length}.`, { field: 'vertices', ...(name ? { fileName: name } : {}) });
  if (panels.length % 4 !== 0) throw new VesselHydroError('mesh.invalid', `panel mesh${name ? ` ${name}` : ''}: panels must hold 4 vertex indices per panel, got ${panels.length}.`, { field: 'panels', ...(name ? { fileName: name } : {}) });
  const vertexCount = vertices.length / 3;
  const panelCount = panels.length / 4;
  for (let k = 0; k < panels.length; k++) {
    if (panels[k]! >= vertexCount) throw new VesselHydroError('mesh.invalid', `panel mesh${name ? ` ${name}` : ''}: panel ${Math.floor(k / 4) + 1} refers to vertex ${panels[k]! + 1} of ${vertexCount}.`, { field: 'panels', ...(name ? { fileName: name } : {}) });
  }
  const normals = new Float64Array(3 * panelCount);
  const centroids = new Float64Array(3 * panelCount);
  const areas = new Float64Array(panelCount);
  for (let p = 0; p < panelCount; p++) panelGeometry(vertices, panels, p, normals, centroids, areas);
  return { ...(name !== undefined ? { name } : {}), vertices, vertexCount, panels, panelCount, normals, centroids, areas };
}

/**
 * Normal, centroid and area of panel `p`: the area vector is half the cross product of the diagonals (exact for a
 * flat quadrilateral and for a triangle with a repeated vertex); the centroid is the mean of the area-weighted
 * centroids of the two diagonal splits, (0,1,2) + (0,2,3) and (1,2,3) + (1,3,0) — for a flat panel both are its
 * centroid, for a warped one the mean does not depend on where the vertex list starts or which way it runs, so a
 * panel and its mirror image (vertex order reversed) have mirror-image centroids, as the solver takes them.
 */
function panelGeometry(v: Float64Array, panels: Uint32Array, p: number, normals: Float64Array, centroids: Float64Array, areas: Float64Array): void {
  const a = 3 * panels[4 * p]!;
  const b = 3 * panels[4 * p + 1]!;
  const c = 3 * panels[4 * p + 2]!;
  const d = 3 * panels[4 * p + 3]!;
  const d1x = v[c]! - v[a]!, d1y = v[c + 1]! - v[a + 1]!, d1z = v[c + 2]! - v[a + 2]!;
  const d2x = v[d]! - v[b]!, d2y = v[d + 1]! - v[b + 1]!, d2z = v[d + 2]! - v[b + 2]!;
  const nx = 0.5 * (d1y * d2z - d1z * d2y);
  const ny = 0.5 * (d1z * d2x - d1x * d2z);
  const nz = 0.5 * (d1x * d2y - d1y * d2x);
  const area = Math.sqrt(nx * nx + ny * ny + nz * nz);
  areas[p] = area;
  if (area > 0) {
    normals[3 * p] = nx / area;
    normals[3 * p + 1] = ny / area;
    normals[3 * p + 2] = nz / area;
  }
  const triangle = d === c || d === a || b === a || b === c;
  const tABC = triangleArea(v, a, b, c), tACD = triangleArea(v, a, c, d);
  const tBCD = triangle ? 0 : triangleArea(v, b, c, d), tBDA = triangle ? 0 : triangleArea(v, b, d, a);
  const w1 = tABC + tACD, w2 = tBCD + tBDA;
  for (let i = 0; i < 3; i++) {
    const pa = v[a + i]!, pb = v[b + i]!, pc = v[c + i]!, pd = v[d + i]!;
    const s1 = w1 > 0 ? (tABC * (pa + pb + pc) + tACD * (pa + pc + pd)) / (3 * w1) : (pa + pb + pc + pd) / 4;
    // A triangle (a repeated index) has one split: its centroid.
    const s2 = triangle ? s1 : w2 > 0 ? (tBCD * (pb + pc + pd) + tBDA * (pb + pd + pa)) / (3 * w2) : (pa + pb + pc + pd) / 4;
    centroids[3 * p + i] = 0.5 * (s1 + s2);
  }
}

function triangleArea(v: Float64Array, a: number, b: number, c: number): number {
  const ux = v[b]! - v[a]!, uy = v[b + 1]! - v[a + 1]!, uz = v[b + 2]! - v[a + 2]!;
  const wx = v[c]! - v[a]!, wy = v[c + 1]! - v[a + 1]!, wz = v[c + 2]! - v[a + 2]!;
  const cx = uy * wz - uz * wy, cy = uz * wx - ux * wz, cz = ux * wy - uy * wx;
  return 0.5 * Math.sqrt(cx * cx + cy * cy + cz * cz);
}

/** Options of {@link meshFromCorners}. */
export interface MeshFromCornersOptions {
  /** Mesh name (file or body name), used in messages. */
  name?: string;
  /** Leave out panels with fewer than three distinct corners (default false: keep them, so checks can name them). */
  dropDegenerate?: boolean;
}

/**
 * Builds a {@link PanelMesh} from the corners of its panels, 12 numbers (x, y, z of four corners, m) per panel:
 * corners closer than 1e-9 of the mesh size (bounding-box diagonal) become one vertex, and a panel whose corners
 * collapse to three distinct vertices becomes a triangle with its repeated index last; vertices no panel uses are
 * left out. Returns the mesh and, per panel of it, the index of the input panel it came from.
 */
export function meshFromCorners(corners: ArrayLike<number>, options: MeshFromCornersOptions = {}): { mesh: PanelMesh; source: Int32Array } {
  if (corners.length % 12 !== 0) throw new VesselHydroError('mesh.invalid', `panel mesh${options.name !== undefined ? ` ${options.name}` : ''}: corners must hold 12 numbers per panel, got ${corners.length}.`, { field: 'corners' });
  const lo = [Infinity, Infinity, Infinity];
  const hi = [-Infinity, -Infinity, -Infinity];
  for (let k = 0; k < corners.length; k++) {
    const value = corners[k]!;
    if (!Number.isFinite(value)) continue;
    lo[k % 3] = Math.min(lo[k % 3]!, value);
    hi[k % 3] = Math.max(hi[k % 3]!, value);
  }
  const extent = Math.hypot(hi[0]! - lo[0]!, hi[1]! - lo[1]!, hi[2]! - lo[2]!);
  const quantum = Math.max(1e-9 * (Number.isFinite(extent) ? extent : 1), 1e-12);
  const coords: number[] = [];
  const index = new Map<string, number>();
  const vertexOf = (x: number, y: number, z: number): number => {
    if (!(Number.isFinite(x) && Number.isFinite(y) && Number.isFinite(z))) {
      coords.push(x, y, z); // kept apart, so that the checks name the panel
      return coords.length / 3 - 1;
    }
    const qx = Math.round(x / quantum), qy = Math.round(y / quantum), qz = Math.round(z / quantum);
    const same = index.get(`${qx},${qy},${qz}`);
    if (same !== undefined) return same;
    // The neighbouring cells too: two copies of a point may round to adjacent cells.
    for (let dx = -1; dx <= 1; dx++) {
      for (let dy = -1; dy <= 1; dy++) {
        for (let dz = -1; dz <= 1; dz++) {
          const found = index.get(`${qx + dx},${qy + dy},${qz + dz}`);
          if (found !== undefined && Math.abs(coords[3 * found]! - x) <= quantum && Math.abs(coords[3 * found + 1]! - y) <= quantum && Math.abs(coords[3 * found + 2]! - z) <= quantum) return found;
        }
      }
    }
    const id = coords.length / 3;
    coords.push(x, y, z);
    index.set(`${qx},${qy},${qz}`, id);
    return id;
  };
  const panels: number[] = [];
  const source: number[] = [];
  const ids = [0, 0, 0, 0];
  for (let p = 0; p < corners.length / 12; p++) {
    for (let k = 0; k < 4; k++) ids[k] = vertexOf(corners[12 * p + 3 * k]!, corners[12 * p + 3 * k + 1]!, corners[12 * p + 3 * k + 2]!);
    const distinct: number[] = [];
    for (let k = 0; k < 4; k++) if (ids[k] !== ids[(k + 3) % 4]) distinct.push(ids[k]!);
    if (distinct.length === 4) panels.push(...distinct);
    else if (distinct.length === 3) panels.push(distinct[0]!, distinct[1]!, distinct[2]!, distinct[2]!);
    else if (options.dropDegenerate === true) continue;
    else panels.push(...ids);
    source.push(p);
  }
  // Vertices of dropped panels only: renumber the others.
  const used = new Int32Array(coords.length / 3).fill(-1);
  for (const id of panels) used[id] = 0;
  let count = 0;
  const kept: number[] = [];
  for (let k = 0; k < used.length; k++) {
    if (used[k] === -1) continue;
    used[k] = count++;
    kept.push(coords[3 * k]!, coords[3 * k + 1]!, coords[3 * k + 2]!);
  }
  const renumbered = Uint32Array.from(panels, (id) => used[id]!);
  return { mesh: createPanelMesh(Float64Array.from(kept), renumbered, options.name), source: Int32Array.from(source) };
}
