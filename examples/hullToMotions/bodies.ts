/**
 * The bodies of the hull-to-motions page (no DOM): each a mesh in its own frame (the file's or spec's
 * coordinates), placed by a horizontal offset, with the mass properties and external stiffness / damping the user
 * enters (or its source's defaults). From them: the floating-condition check (`checkFloatingCondition`), the
 * solver's bodies, the 6N×6N mass, stiffness and damping of the RAO solve, and the database of a solve with the
 * restoring of the current mass properties — the radiation and diffraction coefficients depend on the geometry
 * only, so a change of mass, centre of gravity, radii or external matrices applies to the last solve at once.
 */
import {
  blockDiagonal,
  checkFloatingCondition,
  databaseData,
  HydroDatabase,
  meshHydrostatics,
  moveMesh,
  restoringMatrix,
  rigidBodyMassMatrix,
  VesselHydroError,
  type FloatingCheck,
  type PanelMesh,
} from 'vessel-hydro';
import type { BodyRequest } from './protocol.js';

/** Water density [kg/m³] of the page (the solver's default). */
export const RHO = 1025;

/** Mass properties of a body as the page shows and edits them (mesh frame: the coordinates of the file or spec). */
export interface MassInput {
  /** Mass m [kg]. */
  mass: number;
  /** Centre of gravity (x, y, z) [m], mesh frame, z = 0 the waterplane. */
  cog: [number, number, number];
  /** Radii of gyration (k_xx, k_yy, k_zz) about the centre of gravity [m]. */
  radii: [number, number, number];
}

/** `x` [m], or 0 when it is round-off (below 10⁻⁹ of `size` [m]): the centre of buoyancy of a symmetric mesh. */
export function roundOff(x: number, size: number): number {
  return Math.abs(x) < 1e-9 * size ? 0 : x;
}

/** Extent (max − min) of the mesh's vertices along axis `axis` (0 = x, 1 = y) [m]. */
function extent(mesh: PanelMesh, axis: number): number {
  let lo = Infinity, hi = -Infinity;
  for (let v = 0; v < mesh.vertexCount; v++) {
    lo = Math.min(lo, mesh.vertices[3 * v + axis]!);
    hi = Math.max(hi, mesh.vertices[3 * v + axis]!);
  }
  return hi - lo;
}

/**
 * The mass properties the page assumes for a mesh without any (a .gdf): m = ρ∇, the centre of gravity on the
 * waterplane above the centre of buoyancy, radii of gyration 0.35 B, 0.25 L, 0.25 L. Shown as assumed and editable;
 * for a deep body (a spar, a semisubmersible) this is statically unstable, which the page says.
 */
export function assumedMassInput(mesh: PanelMesh): MassInput {
  const hydro = meshHydrostatics(mesh, { rho: RHO });
  const length = extent(mesh, 0);
  const breadth = extent(mesh, 1);
  const [xb, yb] = hydro.centerOfBuoyancy.map((c) => roundOff(c, length));
  return { mass: RHO * hydro.volume, cog: [xb!, yb!, 0], radii: [0.35 * breadth, 0.25 * length, 0.25 * length] };
}

/** Text of the assumption {@link assumedMassInput} makes. */
export const ASSUMED_MASS = 'the file carries no mass properties: assumed m = ρ∇, centre of gravity on the waterplane above B, radii of gyration 0.35 B, 0.25 L, 0.25 L; enter the body\'s own';

/** External matrices of one body about its rotation centre (6×6) [N/m, N, N·m/rad] and [N·s/m, N·s, N·m·s/rad]. */
export interface ExternalInput {
  stiffness: number[][];
  damping: number[][];
}

/** One body of the page. */
export interface PageBody {
  /** Unique name (the file or spec name; a repeated one gets " 2", " 3" …). */
  readonly name: string;
  /** The mesh in its own frame (file or spec coordinates) [m]. */
  readonly localMesh: PanelMesh;
  /** Horizontal placement (x, y) [m] of the mesh frame in the earth frame. */
  readonly offset: readonly [number, number];
  /** The mesh in the earth frame. */
  readonly mesh: PanelMesh;
  /** Rotation centre (DOF origin) (x_B, y_B, 0) [m], earth frame. */
  readonly rotationCenter: [number, number, number];
  /** Mass properties in the mesh frame (edited in place by the page). */
  mass: MassInput;
  /** External stiffness and damping (edited in place by the page). */
  external: ExternalInput;
  /** The source's mass properties (or the page's assumption). */
  readonly defaults: MassInput;
  /** Why the defaults are assumed, or null when they come from a spec. */
  readonly assumed: string | null;
}

/** A 6×6 zero matrix. */
export function zeroMatrix(): number[][] {
  return Array.from({ length: 6 }, () => new Array<number>(6).fill(0));
}

/** A name not in `taken`: `name`, else `name 2`, `name 3` … */
export function uniqueName(name: string, taken: readonly string[]): string {
  if (!taken.includes(name)) return name;
  for (let k = 2; ; k++) if (!taken.includes(`${name} ${k}`)) return `${name} ${k}`;
}

/** The body of `localMesh` placed at `offset` [m], with the given (or default) mass properties and external matrices. */
export function placeBody(init: { name: string; localMesh: PanelMesh; offset?: readonly [number, number]; defaults: MassInput; assumed: string | null; mass?: MassInput; external?: ExternalInput }): PageBody {
  const offset: [number, number] = [init.offset?.[0] ?? 0, init.offset?.[1] ?? 0];
  const mesh = offset[0] === 0 && offset[1] === 0 ? init.localMesh : moveMesh(init.localMesh, [offset[0], offset[1], 0]);
  const [xb, yb] = meshHydrostatics(mesh, { rho: RHO }).centerOfBuoyancy;
  const copy = (m: MassInput): MassInput => ({ mass: m.mass, cog: [...m.cog], radii: [...m.radii] });
  return {
    name: init.name,
    localMesh: init.localMesh,
    offset,
    mesh,
    rotationCenter: [xb, yb, 0],
    mass: copy(init.mass ?? init.defaults),
    external: init.external ?? { stiffness: zeroMatrix(), damping: zeroMatrix() },
    defaults: copy(init.defaults),
    assumed: init.assumed,
  };
}

/** The centre of gravity in the earth frame [m]. */
export function cogEarth(body: PageBody): [number, number, number] {
  return [body.mass.cog[0] + body.offset[0], body.mass.cog[1] + body.offset[1], body.mass.cog[2]];
}

/** Whether the body's mass properties are still its source's (or the assumed) ones. */
export function massIsDefault(body: PageBody): boolean {
  const a = body.mass, b = body.defaults;
  return a.mass === b.mass && a.cog.every((v, i) => v === b.cog[i]) && a.radii.every((v, i) => v === b.radii[i]);
}

/** The floating-condition check of the body with its current mass properties and external stiffness. */
export function floatingCheckOf(body: PageBody): FloatingCheck {
  return checkFloatingCondition(body.mesh, { mass: body.mass.mass, centerOfGravity: cogEarth(body), rotationCenter: body.rotationCenter, externalStiffness: body.external.stiffness }, { rho: RHO });
}

/** Rigid-body mass matrix (6×6) about the rotation centre [kg, kg·m, kg·m²]. */
export function massMatrixOf(body: PageBody): number[][] {
  const g = cogEarth(body);
  const r = body.rotationCenter;
  return rigidBodyMassMatrix({ mass: body.mass.mass, cog: [g[0] - r[0], g[1] - r[1], g[2] - r[2]], radiiOfGyration: body.mass.radii });
}

/** The solver's body (fresh copies of the arrays, which the worker message transfers). */
export function bodyRequest(body: PageBody): BodyRequest {
  const mesh = body.mesh;
  return {
    name: body.name,
    vertices: Float64Array.from(mesh.vertices),
    panels: Uint32Array.from(mesh.panels),
    ...(mesh.lid ? { lid: { vertices: Float64Array.from(mesh.lid.vertices), panels: Uint32Array.from(mesh.lid.panels) } } : {}),
    rotationCenter: [...body.rotationCenter],
    mass: body.mass.mass,
    centerOfGravity: cogEarth(body),
    massMatrix: massMatrixOf(body),
  };
}

/** 6N×6N mass, external stiffness and external damping of `bodies` (no coupling between them). */
export function systemMatrices(bodies: readonly PageBody[]): { mass: number[][]; stiffness: number[][]; damping: number[][] } {
  return {
    mass: blockDiagonal(bodies.map(massMatrixOf)),
    stiffness: blockDiagonal(bodies.map((b) => b.external.stiffness)),
    damping: blockDiagonal(bodies.map((b) => b.external.damping)),
  };
}

/**
 * The coefficients of `db` (solved for `bodies`' meshes and rotation centres) with the restoring of the bodies'
 * current mass properties (hydrostatics + weight, as `solveBem` computes it) and their mass matrices.
 */
export function withMassProperties(db: HydroDatabase, bodies: readonly PageBody[]): HydroDatabase {
  const blocks = bodies.map((b) => restoringMatrix(b.mesh, { rotationCenter: b.rotationCenter, rho: RHO, mass: b.mass.mass, centerOfGravity: cogEarth(b) }));
  const restoring = Float64Array.from(blockDiagonal(blocks).flat());
  return new HydroDatabase({ ...databaseData(db), restoring, bodies: bodies.map((b) => ({ name: b.name, origin: b.rotationCenter, massMatrix: massMatrixOf(b) })) });
}

/**
 * A 6×6 matrix from text: six lines of six numbers (spaces, commas or tabs between them); blank text is the zero matrix.
 * @throws VesselHydroError `page.invalid-matrix` naming the line, for a line without six numbers or a seventh line
 */
export function parseMatrix(text: string, field: string): number[][] {
  const lines = text.split(/\r?\n/).map((l) => l.trim());
  while (lines.length > 0 && lines[lines.length - 1] === '') lines.pop();
  if (lines.length === 0) return zeroMatrix();
  if (lines.length !== 6) throw new VesselHydroError('page.invalid-matrix', `${field}: ${lines.length} rows; give six rows of six numbers (SI units).`, { field, line: Math.min(lines.length, 7) });
  return lines.map((line, i) => {
    const row = line.split(/[\s,;]+/).map(Number);
    if (row.length !== 6 || !row.every(Number.isFinite)) throw new VesselHydroError('page.invalid-matrix', `${field}, row ${i + 1}: "${line}" is not six numbers.`, { field, line: i + 1 });
    return row;
  });
}
