/**
 * Checks of a wetted-surface panel mesh before hydrostatics or the panel-method solver use it: finite vertices,
 * panels with an area, nothing above the waterline, normals out of the body (the sign of the volume enclosed
 * with the waterplane, and panels numbered the other way round from their neighbours), and bodies that overlap.
 * Each defect is a {@link MeshError} that names the file and, when the mesh came from a file, the line of the
 * offending panel.
 */
import { VesselHydroError } from '../../errors.js';
import type { WarningHandler } from '../../warnings.js';
import { createPanelMesh, type PanelMesh } from './panelMesh.js';
import { meshVolume } from './hydrostatics.js';

/** Stable codes of {@link MeshError}. */
export type MeshErrorCode =
  | 'mesh.empty'
  | 'mesh.not-finite'
  | 'mesh.zero-area'
  | 'mesh.above-waterline'
  | 'mesh.dry'
  | 'mesh.inward-normals'
  | 'mesh.inconsistent-normals'
  | 'mesh.duplicate-panel'
  | 'mesh.overlap'
  | 'mesh.zero-volume'
  | 'mesh.out-of-range';

/** A defect of a panel mesh: `code` says which, `panel` (0-based) which panel, `fileName` / `line` where. */
export class MeshError extends VesselHydroError {
  /** Stable code, e.g. `mesh.zero-area`. */
  declare readonly code: MeshErrorCode;
  /** 0-based index of the offending panel, when one is to blame. */
  readonly panel: number | undefined;

  /** The error `code` with `message` (already prefixed with file and line) for panel `panel` at `fileName` / `line`. */
  constructor(code: MeshErrorCode, message: string, location: { fileName?: string; line?: number; panel?: number } = {}) {
    super(code, message, { field: 'mesh', ...(location.fileName !== undefined && { fileName: location.fileName }), ...(location.line !== undefined && { line: location.line }) });
    this.name = 'MeshError';
    this.panel = location.panel;
  }
}

/** Options of {@link validatePanelMesh}. */
export interface ValidateMeshOptions {
  /** File (or body) name for messages; default the mesh's `name`. */
  fileName?: string;
  /** 1-based line in the file where each panel starts (readers pass it), for messages. */
  panelLines?: ArrayLike<number>;
  /** What a panel is called in messages (`panel`, `facet` for STL); default `panel`. */
  panelWord?: string;
  /**
   * Height above z = 0 [m] up to which a vertex still counts as on the waterline; default 1e-6 of the mesh's size
   * (bounding-box diagonal), at least 1e-9 m.
   */
  waterlineTolerance?: number;
  /**
   * Receives `mesh.open-edges` when panel edges below the waterline belong to one panel only (a hole, or vertices
   * hanging on another panel's edge): the volume and waterplane then rely on a surface that is not closed.
   */
  onWarning?: WarningHandler;
}

/** Bounding-box diagonal of a mesh's vertices [m] (0 for no vertices). */
export function meshSize(mesh: PanelMesh): number {
  const v = mesh.vertices;
  if (v.length === 0) return 0;
  const lo = [Infinity, Infinity, Infinity];
  const hi = [-Infinity, -Infinity, -Infinity];
  for (let k = 0; k < v.length; k++) {
    const c = k % 3;
    lo[c] = Math.min(lo[c]!, v[k]!);
    hi[c] = Math.max(hi[c]!, v[k]!);
  }
  return Math.hypot(hi[0]! - lo[0]!, hi[1]! - lo[1]!, hi[2]! - lo[2]!);
}

/** The location of panel `p` for a message: file and line (or file alone), and the prefix of the message. */
function locate(mesh: PanelMesh, p: number | undefined, options: ValidateMeshOptions): { prefix: string; fileName?: string; line?: number; panel?: number } {
  const fileName = options.fileName ?? mesh.name;
  const line = p !== undefined && options.panelLines !== undefined ? options.panelLines[p] : undefined;
  const where = fileName === undefined ? 'panel mesh' : fileName;
  const prefix = line !== undefined && line > 0 ? `${where}, line ${line}: ` : `${where}: `;
  return { prefix, ...(fileName !== undefined && { fileName }), ...(line !== undefined && line > 0 && { line }), ...(p !== undefined && { panel: p }) };
}

function fail(code: MeshErrorCode, mesh: PanelMesh, p: number | undefined, reason: string, options: ValidateMeshOptions): never {
  const { prefix, ...location } = locate(mesh, p, options);
  throw new MeshError(code, prefix + reason, location);
}

/**
 * Checks a wetted-surface mesh (earth frame, z = 0 the free surface, normals out of the body) and throws the first
 * defect found, in this order: no panels (`mesh.empty`), a vertex coordinate that is not finite
 * (`mesh.not-finite`), a panel of zero area (`mesh.zero-area`), a vertex above the waterline beyond the tolerance
 * (`mesh.above-waterline`), no panel below the waterline (`mesh.dry`), no volume enclosed with the waterplane — within
 * 1e-9 of (panel area × mesh size) of zero (`mesh.zero-volume`) — normals pointing into the body — the volume
 * enclosed with the waterplane is negative (`mesh.inward-normals`) — and single panels numbered the other way round
 * from their neighbours across shared edges (`mesh.inconsistent-normals`); a panel given twice
 * (`mesh.duplicate-panel`) is reported before the normals.
 * @throws MeshError naming the file, the line of the panel (when `panelLines` is given) and what to do
 */
export function validatePanelMesh(mesh: PanelMesh, options: ValidateMeshOptions = {}): void {
  const word = options.panelWord ?? 'panel';
  const n = mesh.panelCount;
  if (n === 0) fail('mesh.empty', mesh, undefined, 'the mesh has no panels; give the wetted surface of the body as panels below z = 0.', options);
  const v = mesh.vertices;
  const size = meshSize(mesh);
  checkPanels(mesh, size, word, options);
  const tolerance = options.waterlineTolerance ?? Math.max(1e-6 * size, 1e-9);
  let wet = false;
  for (let p = 0; p < n; p++) {
    let top = -Infinity;
    for (let k = 0; k < 4; k++) top = Math.max(top, v[3 * mesh.panels[4 * p + k]! + 2]!);
    if (top > tolerance) fail('mesh.above-waterline', mesh, p, `${word} ${p + 1} reaches z = ${formatLength(top)} m, above the waterline z = 0 (tolerance ${formatLength(tolerance)} m). A hull mesh holds the wetted surface only: cut it at z = 0 (read the file with { clipAtWaterline: true } or call clipAtWaterline(mesh); a lid for irregular-frequency removal is given separately), or check the vertical origin of the file.`, options);
    if (mesh.centroids[3 * p + 2]! < -tolerance) wet = true;
  }
  if (!wet) fail('mesh.dry', mesh, undefined, `no ${word} lies below the waterline z = 0: the body has no wetted surface. Check the vertical origin (z = 0 is the free surface, z up).`, options);
  checkDuplicates(mesh, word, options);
  const volume = meshVolume(mesh);
  let area = 0;
  for (let p = 0; p < n; p++) area += mesh.areas[p]!;
  if (Math.abs(volume) <= ZERO_VOLUME * area * size) {
    fail('mesh.zero-volume', mesh, undefined, `the ${word}s and the waterplane enclose no volume (${formatVolume(volume)} m³ for ${formatVolume(area)} m² of ${word}s): a wetted hull encloses a displaced volume. Check for missing ${word}s, a plate without thickness, or a corrupted coordinate.`, options);
  }
  if (volume < 0) {
    fail('mesh.inward-normals', mesh, 0, `the normals point into the hull: the volume enclosed by the ${word}s and the waterplane is ${formatVolume(volume)} m³, negative. Number every ${word}'s vertices counter-clockwise seen from the water (normals out of the body), or read the file with { flipNormals: true } or call flipNormals(mesh).`, options);
  }
  const { flipped, open } = edgeCheck(mesh, tolerance);
  if (flipped >= 0) {
    fail('mesh.inconsistent-normals', mesh, flipped, `${word} ${flipped + 1} is numbered the other way round from its neighbours (its normal points into the hull): reverse the order of its vertices.`, options);
  }
  if (open.count > 0 && options.onWarning !== undefined) {
    const { prefix } = locate(mesh, open.first, options);
    options.onWarning({ code: 'mesh.open-edges', message: `${prefix}${open.count} ${word} edge(s) below the waterline belong to one ${word} only (the first in ${word} ${open.first + 1}): the mesh has a hole or vertices hanging on another ${word}'s edge. Volume and waterplane assume a surface closed by the waterplane; close the hole or give every ${word} its neighbours' vertices.` });
  }
}

/** A volume enclosed with the waterplane within this fraction of (panel area × mesh size) of zero is no volume. */
const ZERO_VOLUME = 1e-9;

/** Every vertex finite (`mesh.not-finite`) and every panel with an area (`mesh.zero-area`). */
function checkPanels(mesh: PanelMesh, size: number, word: string, options: ValidateMeshOptions): void {
  const n = mesh.panelCount;
  const v = mesh.vertices;
  for (let p = 0; p < n; p++) {
    for (let k = 0; k < 4; k++) {
      const at = 3 * mesh.panels[4 * p + k]!;
      for (let c = 0; c < 3; c++) {
        const value = v[at + c]!;
        if (!Number.isFinite(value)) fail('mesh.not-finite', mesh, p, `${word} ${p + 1}: vertex ${k + 1} has ${'xyz'[c]} = ${value}, not a finite number of metres.`, options);
      }
    }
  }
  const areaFloor = 1e-12 * Math.max(size * size, 1e-300);
  for (let p = 0; p < n; p++) {
    if (!(mesh.areas[p]! > areaFloor)) fail('mesh.zero-area', mesh, p, `${word} ${p + 1} has zero area (${mesh.areas[p]!.toExponential(2)} m²): its vertices coincide or lie on one line. Remove the ${word} or fix its vertices.`, options);
  }
}

/** No panel given twice (`mesh.duplicate-panel`). */
function checkDuplicates(mesh: PanelMesh, word: string, options: ValidateMeshOptions): void {
  const seen = new Map<string, number>();
  for (let p = 0; p < mesh.panelCount; p++) {
    const key = Array.from(new Set(mesh.panels.subarray(4 * p, 4 * p + 4))).sort((a, b) => a - b).join(',');
    const first = seen.get(key);
    if (first !== undefined) {
      const firstLine = options.panelLines?.[first];
      fail('mesh.duplicate-panel', mesh, p, `${word} ${p + 1} has the same vertices as ${word} ${first + 1}${firstLine !== undefined && firstLine > 0 ? ` (line ${firstLine})` : ''}: a panel given twice counts twice. Remove one of them.`, options);
    }
    seen.set(key, p);
  }
}

/**
 * Checks an interior free-surface lid (panels in z = 0, normals up: `mesh.lid` of a file) as
 * {@link validatePanelMesh} checks a hull where that applies: panels (`mesh.empty`), finite vertices
 * (`mesh.not-finite`), panels with an area (`mesh.zero-area`), every vertex within `waterlineTolerance` [m] of z = 0
 * (`mesh.out-of-range`; default as for the hull), no panel given twice (`mesh.duplicate-panel`), and every panel
 * numbered the same way round as its neighbours (`mesh.inconsistent-normals`).
 * @throws MeshError naming the file and the line of the panel (when `panelLines` is given)
 */
export function validateLidMesh(lid: PanelMesh, options: ValidateMeshOptions = {}): void {
  const word = `lid ${options.panelWord ?? 'panel'}`;
  if (lid.panelCount === 0) fail('mesh.empty', lid, undefined, 'the lid has no panels; leave it out, or give the interior free surface as panels in z = 0.', options);
  const size = meshSize(lid);
  checkPanels(lid, size, word, options);
  const tolerance = options.waterlineTolerance ?? Math.max(1e-6 * size, 1e-9);
  for (let k = 0; k < lid.vertexCount; k++) {
    const z = lid.vertices[3 * k + 2]!;
    if (Math.abs(z) > tolerance) {
      const p = lid.panels.findIndex((id) => id === k) >> 2;
      fail('mesh.out-of-range', lid, p, `${word} ${p + 1} has a vertex at z = ${formatLength(z)} m; a lid lies in the waterplane z = 0 (tolerance ${formatLength(tolerance)} m).`, options);
    }
  }
  checkDuplicates(lid, word, options);
  const { flipped } = edgeCheck(lid, tolerance);
  if (flipped >= 0) fail('mesh.inconsistent-normals', lid, flipped, `${word} ${flipped + 1} is numbered the other way round from its neighbours: reverse the order of its vertices (every lid panel's normal points up, or every one down).`, options);
}

function formatLength(value: number): string {
  return Math.abs(value) >= 1e-3 ? String(Number(value.toPrecision(6))) : value.toExponential(2);
}

function formatVolume(value: number): string {
  return String(Number(value.toPrecision(6)));
}

/**
 * Edge checks: `flipped` is the first panel whose shared edges are mostly traversed in the same direction as by
 * the neighbour across them (in a consistently oriented surface each shared edge is traversed once each way),
 * when such panels are a minority, else −1; `open` counts the edges used by one panel only that are not on the
 * waterline (within `tolerance`), with the first such panel.
 */
function edgeCheck(mesh: PanelMesh, tolerance: number): { flipped: number; open: { count: number; first: number } } {
  const n = mesh.panelCount;
  const nv = mesh.vertexCount;
  // Undirected edge key a·nv + b (a < b): sum of +1 per traversal a→b and −1 per b→a, number of uses, first panel.
  const edges = new Map<number, { sum: number; count: number; first: number }>();
  const panelEdges: number[][] = [];
  for (let p = 0; p < n; p++) {
    const list: number[] = [];
    for (let k = 0; k < 4; k++) {
      const a = mesh.panels[4 * p + k]!;
      const b = mesh.panels[4 * p + ((k + 1) % 4)]!;
      if (a === b) continue;
      const key = a < b ? a * nv + b : b * nv + a;
      const sign = a < b ? 1 : -1;
      const entry = edges.get(key);
      if (entry === undefined) edges.set(key, { sum: sign, count: 1, first: p });
      else {
        entry.sum += sign;
        entry.count++;
      }
      list.push(key);
    }
    panelEdges.push(list);
  }
  const bad: number[] = [];
  for (let p = 0; p < n; p++) {
    let same = 0;
    let opposite = 0;
    for (const key of panelEdges[p]!) {
      const entry = edges.get(key)!;
      if (entry.count !== 2) continue; // boundary (waterline) edge, or a non-manifold edge: no verdict
      if (entry.sum === 0) opposite++;
      else same++;
    }
    if (same > opposite) bad.push(p);
  }
  const z = (i: number): number => mesh.vertices[3 * i + 2]!;
  let count = 0;
  let first = -1;
  for (const [key, entry] of edges) {
    if (entry.count !== 1) continue;
    const a = Math.floor(key / nv);
    const b = key - a * nv;
    if (Math.abs(z(a)) <= tolerance && Math.abs(z(b)) <= tolerance) continue;
    count++;
    if (first < 0 || entry.first < first) first = entry.first;
  }
  return { flipped: bad.length > 0 && 2 * bad.length < n ? bad[0]! : -1, open: { count, first } };
}

/**
 * The mesh with every panel's vertex order reversed, so every normal points the other way (areas and centroids
 * unchanged). A triangle (fourth index repeating the third) stays a triangle with its repeated index last.
 */
export function flipNormals(mesh: PanelMesh): PanelMesh {
  const panels = new Uint32Array(mesh.panels.length);
  for (let p = 0; p < mesh.panelCount; p++) {
    const a = mesh.panels[4 * p]!, b = mesh.panels[4 * p + 1]!, c = mesh.panels[4 * p + 2]!, d = mesh.panels[4 * p + 3]!;
    if (d === c) panels.set([a, c, b, b], 4 * p);
    else panels.set([a, d, c, b], 4 * p);
  }
  const flipped = createPanelMesh(mesh.vertices.slice(), panels, mesh.name);
  return mesh.lid !== undefined ? { ...flipped, lid: mesh.lid } : flipped;
}

/** Axis-aligned bounding box of a mesh's vertices: [xmin, ymin, zmin, xmax, ymax, zmax] [m]. */
function boundingBox(mesh: PanelMesh): number[] {
  const box = [Infinity, Infinity, Infinity, -Infinity, -Infinity, -Infinity];
  const v = mesh.vertices;
  for (let k = 0; k < v.length; k++) {
    const c = k % 3;
    box[c] = Math.min(box[c]!, v[k]!);
    box[c + 3] = Math.max(box[c + 3]!, v[k]!);
  }
  return box;
}

/**
 * Winding number of point (px, py, pz) (below z = 0) about the volume of `mesh` closed by the waterplane: the solid
 * angles of its triangles and of their mirror images in z = 0 (reversed), over 4π (1 inside, 0 outside, ½ on the
 * surface). Van Oosterom & Strackee (1983) solid angle of a triangle.
 * @internal
 */
export function windingNumber(mesh: PanelMesh, px: number, py: number, pz: number): number {
  const v = mesh.vertices;
  let total = 0;
  const tri = (i: number, j: number, k: number, mirror: number): number => {
    const ax = v[3 * i]! - px, ay = v[3 * i + 1]! - py, az = mirror * v[3 * i + 2]! - pz;
    const bx = v[3 * j]! - px, by = v[3 * j + 1]! - py, bz = mirror * v[3 * j + 2]! - pz;
    const cx = v[3 * k]! - px, cy = v[3 * k + 1]! - py, cz = mirror * v[3 * k + 2]! - pz;
    const la = Math.hypot(ax, ay, az), lb = Math.hypot(bx, by, bz), lc = Math.hypot(cx, cy, cz);
    const det = ax * (by * cz - bz * cy) - ay * (bx * cz - bz * cx) + az * (bx * cy - by * cx);
    const den = la * lb * lc + (ax * bx + ay * by + az * bz) * lc + (ax * cx + ay * cy + az * cz) * lb + (bx * cx + by * cy + bz * cz) * la;
    return 2 * Math.atan2(det, den);
  };
  for (let p = 0; p < mesh.panelCount; p++) {
    const a = mesh.panels[4 * p]!, b = mesh.panels[4 * p + 1]!, c = mesh.panels[4 * p + 2]!, d = mesh.panels[4 * p + 3]!;
    total += tri(a, b, c, 1) - tri(a, b, c, -1);
    if (d !== c) total += tri(a, c, d, 1) - tri(a, c, d, -1);
  }
  return total / (4 * Math.PI);
}

/**
 * Whether two wetted-surface meshes (earth frame) overlap: their bounding boxes intersect and a panel centroid or
 * vertex of one, or a point just inside it behind one of its panels, lies strictly inside the volume of the other
 * (closed by the waterplane): a body given twice overlaps itself. Bodies that only touch (a shared face) do not overlap.
 */
export function meshBodiesOverlap(a: PanelMesh, b: PanelMesh): boolean {
  return overlapWitness(a, b) !== null;
}

/** A point of `b` inside `a`, or of `a` inside `b`: which mesh it belongs to and its index; null when separate. */
function overlapWitness(a: PanelMesh, b: PanelMesh): { inner: 'a' | 'b'; point: number[] } | null {
  const boxA = boundingBox(a);
  const boxB = boundingBox(b);
  const slack = 1e-9 * Math.max(meshSize(a), meshSize(b));
  for (let c = 0; c < 3; c++) if (boxA[c]! >= boxB[c + 3]! - slack || boxB[c]! >= boxA[c + 3]! - slack) return null;
  const test = (outer: PanelMesh, inner: PanelMesh, box: number[]): number[] | null => {
    const points: number[][] = [];
    for (let p = 0; p < inner.panelCount; p++) points.push([inner.centroids[3 * p]!, inner.centroids[3 * p + 1]!, inner.centroids[3 * p + 2]!]);
    for (let k = 0; k < inner.vertexCount; k++) points.push([inner.vertices[3 * k]!, inner.vertices[3 * k + 1]!, inner.vertices[3 * k + 2]!]);
    // just inside `inner` behind each panel (normals point into the fluid): inside `outer` too when the two share surface (a body given twice)
    for (let p = 0; p < inner.panelCount; p++) {
      const step = 1e-3 * Math.sqrt(inner.areas[p]!);
      points.push([0, 1, 2].map((c) => inner.centroids[3 * p + c]! - step * inner.normals[3 * p + c]!));
    }
    for (const [x, y, z] of points) {
      if (x! <= box[0]! || x! >= box[3]! || y! <= box[1]! || y! >= box[4]! || z! <= box[2]! || !(z! < 0)) continue;
      if (windingNumber(outer, x!, y!, z!) > 0.75) return [x!, y!, z!];
    }
    return null;
  };
  const inA = test(a, b, boxA);
  if (inA) return { inner: 'b', point: inA };
  const inB = test(b, a, boxB);
  return inB ? { inner: 'a', point: inB } : null;
}

/**
 * Throws when any two of `meshes` overlap (see {@link meshBodiesOverlap}); `names` label the bodies in the message
 * (default `body 1`, `body 2` …).
 * @throws MeshError `mesh.overlap` naming the two bodies and a point of one inside the other
 */
export function checkBodiesSeparate(meshes: readonly PanelMesh[], names?: readonly string[]): void {
  for (let i = 0; i < meshes.length; i++) {
    for (let j = i + 1; j < meshes.length; j++) {
      const witness = overlapWitness(meshes[i]!, meshes[j]!);
      if (witness === null) continue;
      const nameI = names?.[i] ?? `body ${i + 1}`;
      const nameJ = names?.[j] ?? `body ${j + 1}`;
      const [inner, outer] = witness.inner === 'b' ? [nameJ, nameI] : [nameI, nameJ];
      const at = witness.point.map((c) => Number(c.toPrecision(6))).join(', ');
      throw new MeshError('mesh.overlap', `${nameI} and ${nameJ} overlap: the point (${at}) m of ${inner} lies inside ${outer}. Move the bodies apart (check their positions and rotation centres); the panel method needs bodies that do not intersect.`);
    }
  }
}
