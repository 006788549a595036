/**
 * Hydrostatics of a panel mesh of a body's wetted surface (normals out of the body, z = 0 the calm free surface):
 * displaced volume, centre of buoyancy, waterplane area and moments, and the 6×6 hydrostatic and gravitational
 * restoring matrix about a rotation centre — the matrix WAMIT writes in `.hst` and Capytaine's
 * `compute_hydrostatic_stiffness` returns.
 *
 * Method: the wetted surface S and the waterplane W (z = 0, normal +z) close the displaced volume, so by the
 * divergence theorem ∫_V ∂f/∂z dV = ∫_S f n_z dS + ∫_W f dA. With f = z·g(x, y) the waterplane term vanishes
 * (z = 0 there): V = ∫_S z n_z dS, V x_B = ∫_S x z n_z dS, V y_B = ∫_S y z n_z dS, V z_B = ½ ∫_S z² n_z dS; with
 * f = g(x, y) the volume term vanishes: ∫_W g dA = −∫_S g n_z dS. Each panel is integrated over the bilinear
 * surface through its four corners (a triangle: one edge collapsed), on which every integrand is a polynomial of
 * degree ≤ 3 in each surface parameter: the 2 × 2 Gauss rule is exact. The bilinear surface of a quadrilateral does
 * not depend on where its corner list starts or which way it runs, so a warped panel contributes the same whichever
 * diagonal a split would take, and a mirror-symmetric mesh gives mirror-symmetric results; for flat panels it is
 * the polygon itself (the results are exact for the polyhedron), for warped ones the ruled surface between the
 * corners (exact for a hull whose surface is bilinear between the mesh's rows and columns, as meshFromHull's).
 *
 * Restoring (WAMIT User Manual v7, section 3.1; Capytaine `each_hydrostatic_stiffness`), about the rotation
 * centre r = (x_r, y_r, z_r), with x' = x − x_r, y' = y − y_r on the waterplane:
 * C33 = ρg A_wp, C34 = C43 = ρg ∫y' dA, C35 = C53 = −ρg ∫x' dA, C44 = ρg(∫y'² dA + V (z_B − z_r)) − m g (z_G − z_r),
 * C45 = C54 = −ρg ∫x'y' dA, C55 = ρg(∫x'² dA + V (z_B − z_r)) − m g (z_G − z_r),
 * C46 = −ρg V (x_B − x_r) + m g (x_G − x_r), C56 = −ρg V (y_B − y_r) + m g (y_G − y_r); all others zero
 * (C64 = C65 = 0: the matrix is not symmetric unless the body floats freely, m = ρV and G above B).
 */
import { VesselHydroError } from '../../errors.js';
import { defaultEnvironment } from '../../environment/environment.js';
import type { Matrix } from '../../math/matrix.js';
import type { PanelMesh } from './panelMesh.js';

/** Raw surface integrals of a mesh closed by the waterplane z = 0 (see the module notes). */
interface RawIntegrals {
  /** ∫ z n_z dS = V [m³]. */
  volume: number;
  /** ∫ x z n_z, ∫ y z n_z, ½∫ z² n_z [m⁴]: first moments of the volume. */
  vx: number;
  vy: number;
  vz: number;
  /** −∫ n_z dS, −∫ x n_z, −∫ y n_z, −∫ x² n_z, −∫ y² n_z, −∫ x y n_z: waterplane integrals [m², m³, m⁴]. */
  a: number;
  ax: number;
  ay: number;
  axx: number;
  ayy: number;
  axy: number;
  /** Wetted area Σ panel areas [m²]. */
  wetted: number;
}

// Gauss–Legendre 2-point rule on [0, 1] in each parameter (weight ¼ per point): exact to degree 3 in u and in v.
const GAUSS_LO = 0.5 - Math.sqrt(3) / 6;
const GAUSS_HI = 0.5 + Math.sqrt(3) / 6;

/**
 * Adds the integrals of the panel with corners (i, j, k, l) (vertex indices; a triangle repeats one) into `r`, over
 * the bilinear surface r(u, v) = (1−u)(1−v) p_i + u(1−v) p_j + uv p_k + (1−u)v p_l, whose area vector
 * r_u × r_v du dv is linear in u and v: every integrand is of degree ≤ 3 in each, so the 2 × 2 Gauss rule is exact.
 * The surface is the same whichever corner the list starts at and whichever way it runs (reversed, the normal
 * flips): no diagonal is chosen. Flat panels and triangles (a collapsed edge) are integrated exactly.
 */
function addPanel(v: Float64Array, i: number, j: number, k: number, l: number, r: RawIntegrals): void {
  const x0 = v[3 * i]!, y0 = v[3 * i + 1]!, z0 = v[3 * i + 2]!;
  const x1 = v[3 * j]!, y1 = v[3 * j + 1]!, z1 = v[3 * j + 2]!;
  const x2 = v[3 * k]!, y2 = v[3 * k + 1]!, z2 = v[3 * k + 2]!;
  const x3 = v[3 * l]!, y3 = v[3 * l + 1]!, z3 = v[3 * l + 2]!;
  for (let q = 0; q < 4; q++) {
    const u = q & 1 ? GAUSS_HI : GAUSS_LO;
    const w = q & 2 ? GAUSS_HI : GAUSS_LO;
    // r_u = (1−w)(p1 − p0) + w(p2 − p3), r_v = (1−u)(p3 − p0) + u(p2 − p1); only their x, y enter n_z.
    const ux = (1 - w) * (x1 - x0) + w * (x2 - x3), uy = (1 - w) * (y1 - y0) + w * (y2 - y3);
    const vx = (1 - u) * (x3 - x0) + u * (x2 - x1), vy = (1 - u) * (y3 - y0) + u * (y2 - y1);
    const s = 0.25 * (ux * vy - uy * vx); // weight × (r_u × r_v)_z
    if (s === 0) continue;
    const c0 = (1 - u) * (1 - w), c1 = u * (1 - w), c2 = u * w, c3 = (1 - u) * w;
    const x = c0 * x0 + c1 * x1 + c2 * x2 + c3 * x3;
    const y = c0 * y0 + c1 * y1 + c2 * y2 + c3 * y3;
    const z = c0 * z0 + c1 * z1 + c2 * z2 + c3 * z3;
    r.volume += s * z;
    r.vx += s * x * z;
    r.vy += s * y * z;
    r.vz += 0.5 * s * z * z;
    r.a -= s;
    r.ax -= s * x;
    r.ay -= s * y;
    r.axx -= s * x * x;
    r.ayy -= s * y * y;
    r.axy -= s * x * y;
  }
}

/** The raw integrals of every panel of `mesh` (see the module notes). */
function rawIntegrals(mesh: PanelMesh): RawIntegrals {
  const r: RawIntegrals = { volume: 0, vx: 0, vy: 0, vz: 0, a: 0, ax: 0, ay: 0, axx: 0, ayy: 0, axy: 0, wetted: 0 };
  const { panels, vertices } = mesh;
  for (let p = 0; p < mesh.panelCount; p++) {
    addPanel(vertices, panels[4 * p]!, panels[4 * p + 1]!, panels[4 * p + 2]!, panels[4 * p + 3]!, r);
    r.wetted += mesh.areas[p]!;
  }
  return r;
}

/**
 * Displaced volume [m³] of a wetted-surface mesh closed by the waterplane z = 0 (∫ z n_z dS). Negative when the
 * normals point into the body.
 */
export function meshVolume(mesh: PanelMesh): number {
  return rawIntegrals(mesh).volume;
}

/** Hydrostatic properties of a wetted-surface mesh (earth frame, z = 0 the free surface). */
export interface MeshHydrostatics {
  /** Displaced volume ∇ [m³]. */
  volume: number;
  /** Centre of buoyancy (x, y, z) [m]. */
  centerOfBuoyancy: [number, number, number];
  /** Wetted surface area (sum of the panel areas) [m²]. */
  wettedArea: number;
  /** Waterplane area A_wp [m²]. */
  waterplaneArea: number;
  /** Centre of flotation (waterplane centroid) (x, y) [m]; NaN when the waterplane area is zero. */
  waterplaneCenter: [number, number];
  /**
   * Second moments of the waterplane area about axes through the rotation centre's (x, y) [m⁴]: `ixx` = ∫(y − y_r)² dA
   * (about the axis parallel to x; gives BMt), `iyy` = ∫(x − x_r)² dA, `ixy` = ∫(x − x_r)(y − y_r) dA.
   */
  waterplaneMoments: { ixx: number; iyy: number; ixy: number };
  /** Transverse and longitudinal metacentric radii about the centre of flotation, BM = I_cf / ∇ [m]. */
  bmt: number;
  /** Longitudinal metacentric radius BM_L = I_yy,cf / ∇ [m]. */
  bml: number;
  /** Rotation centre the moments and `restoring` refer to [m]. */
  rotationCenter: [number, number, number];
  /** The hydrostatic part of the restoring matrix (6×6, no weight terms) about `rotationCenter` [N/m, N, N·m/rad]. */
  restoring: Matrix;
}

/** Options of {@link meshHydrostatics} and {@link restoringMatrix}. */
export interface MeshHydrostaticsOptions {
  /** Rotation centre (x, y, z) [m], earth frame; default the origin. */
  rotationCenter?: readonly number[];
  /** Water density [kg/m³]; default 1025. */
  rho?: number;
  /** Gravity [m/s²]; default 9.81. */
  g?: number;
}

function point3(value: readonly number[] | undefined, field: string, fallback: [number, number, number]): [number, number, number] {
  if (value === undefined) return fallback;
  if (value.length !== 3 || !value.every(Number.isFinite)) throw new VesselHydroError('mesh.invalid-option', `${field} must be three finite coordinates [x, y, z] in m, got ${JSON.stringify(value)}.`, { field });
  return [value[0]!, value[1]!, value[2]!];
}

function positive(value: number | undefined, field: string, fallback: number): number {
  if (value === undefined) return fallback;
  if (!(value > 0) || !Number.isFinite(value)) throw new VesselHydroError('mesh.invalid-option', `${field} must be a positive finite number, got ${value}.`, { field });
  return value;
}

/**
 * Volume, centre of buoyancy, waterplane area and moments, and the hydrostatic restoring (without the weight
 * terms, see {@link weightRestoring}) of a wetted-surface mesh about `rotationCenter` (see the module notes for the
 * formulas). The mesh must end at the waterline z = 0 with outward normals (`validatePanelMesh`).
 * @throws VesselHydroError `mesh.invalid-option` for a bad option, `mesh.dry` when the mesh displaces no volume
 */
export function meshHydrostatics(mesh: PanelMesh, options: MeshHydrostaticsOptions = {}): MeshHydrostatics {
  const rc = point3(options.rotationCenter, 'rotationCenter', [0, 0, 0]);
  const rho = positive(options.rho, 'rho', defaultEnvironment.rho);
  const g = positive(options.g, 'g', defaultEnvironment.g);
  const r = rawIntegrals(mesh);
  if (!(r.volume > 0)) {
    throw new VesselHydroError('mesh.dry', `panel mesh${mesh.name !== undefined ? ` ${mesh.name}` : ''}: the enclosed volume is ${r.volume} m³; a wetted-surface mesh below z = 0 with normals out of the body is needed (negative: the normals point into the hull, use flipNormals).`, { field: 'mesh', ...(mesh.name !== undefined && { fileName: mesh.name }) });
  }
  const [xr, yr, zr] = rc;
  const V = r.volume;
  const xb = r.vx / V, yb = r.vy / V, zb = r.vz / V;
  // Waterplane moments about (x_r, y_r).
  const sx = r.ax - xr * r.a; // ∫ x' dA
  const sy = r.ay - yr * r.a; // ∫ y' dA
  const ixx = r.ayy - 2 * yr * r.ay + yr * yr * r.a;
  const iyy = r.axx - 2 * xr * r.ax + xr * xr * r.a;
  const ixy = r.axy - xr * r.ay - yr * r.ax + xr * yr * r.a;
  const xf = r.a > 0 ? r.ax / r.a : NaN;
  const yf = r.a > 0 ? r.ay / r.a : NaN;
  const ixxCf = r.a > 0 ? r.ayy - r.ay * r.ay / r.a : 0;
  const iyyCf = r.a > 0 ? r.axx - r.ax * r.ax / r.a : 0;
  const rg = rho * g;
  const C: Matrix = Array.from({ length: 6 }, () => new Array<number>(6).fill(0));
  C[2]![2] = rg * r.a;
  C[2]![3] = C[3]![2] = rg * sy;
  C[2]![4] = C[4]![2] = -rg * sx;
  C[3]![3] = rg * (ixx + V * (zb - zr));
  C[3]![4] = C[4]![3] = -rg * ixy;
  C[4]![4] = rg * (iyy + V * (zb - zr));
  C[3]![5] = -rg * V * (xb - xr);
  C[4]![5] = -rg * V * (yb - yr);
  return {
    volume: V,
    centerOfBuoyancy: [xb, yb, zb],
    wettedArea: r.wetted,
    waterplaneArea: r.a,
    waterplaneCenter: [xf, yf],
    waterplaneMoments: { ixx, iyy, ixy },
    bmt: ixxCf / V,
    bml: iyyCf / V,
    rotationCenter: rc,
    restoring: C,
  };
}

/**
 * The weight part alone of the restoring matrix (6×6) of a body of mass `mass` [kg] with its centre of gravity at
 * `centerOfGravity` [m], about `rotationCenter` [m] (earth frame): C44 = C55 = −m g (z_G − z_r),
 * C46 = m g (x_G − x_r), C56 = m g (y_G − y_r), all else zero — the gravitational terms WAMIT adds into `.hst`.
 * Add it to a restoring matrix whose weight terms were computed with another centre of gravity (for example a
 * WAMIT `.hst` written with the centre of gravity at the origin, as in OpenFAST decks; see CONVENTIONS.md).
 * @param options `g` [m/s²], default 9.81
 * @throws VesselHydroError `mesh.invalid-option` for a negative or non-finite mass or bad coordinates
 */
export function weightRestoring(mass: number, centerOfGravity: readonly number[], rotationCenter: readonly number[] = [0, 0, 0], options: { g?: number } = {}): Matrix {
  if (!(mass >= 0) || !Number.isFinite(mass)) throw new VesselHydroError('mesh.invalid-option', `mass must be a finite number of kg ≥ 0, got ${mass}.`, { field: 'mass' });
  const [xg, yg, zg] = point3(centerOfGravity, 'centerOfGravity', [0, 0, 0]);
  const [xr, yr, zr] = point3(rotationCenter, 'rotationCenter', [0, 0, 0]);
  const g = positive(options.g, 'g', defaultEnvironment.g);
  const mg = mass * g;
  const C: Matrix = Array.from({ length: 6 }, () => new Array<number>(6).fill(0));
  C[3]![3] = -mg * (zg - zr);
  C[4]![4] = -mg * (zg - zr);
  C[3]![5] = mg * (xg - xr);
  C[4]![5] = mg * (yg - yr);
  return C;
}

/** Options of {@link restoringMatrix}: those of {@link meshHydrostatics} plus the body's mass and centre of gravity. */
export interface RestoringOptions extends MeshHydrostaticsOptions {
  /** Body mass [kg]; default the displaced mass ρ∇ (a freely floating body). */
  mass?: number;
  /**
   * Centre of gravity (x, y, z) [m], earth frame. Without it the matrix has no weight terms (the hydrostatic part
   * alone, as {@link meshHydrostatics} gives).
   */
  centerOfGravity?: readonly number[];
}

/**
 * The full restoring matrix (6×6) [N/m, N, N·m/rad] of a body about `rotationCenter`: the hydrostatics of its
 * wetted-surface mesh plus the weight terms of `mass` (default ρ∇) at `centerOfGravity` — what WAMIT writes in
 * `.hst`. Without a centre of gravity only the hydrostatic part.
 * @throws VesselHydroError as {@link meshHydrostatics} and {@link weightRestoring}
 */
export function restoringMatrix(mesh: PanelMesh, options: RestoringOptions = {}): Matrix {
  const hydro = meshHydrostatics(mesh, options);
  const C = hydro.restoring;
  if (options.centerOfGravity === undefined) return C;
  const rho = options.rho ?? defaultEnvironment.rho;
  const mass = options.mass ?? rho * hydro.volume;
  const weight = weightRestoring(mass, options.centerOfGravity, hydro.rotationCenter, options.g !== undefined ? { g: options.g } : {});
  for (let i = 0; i < 6; i++) for (let j = 0; j < 6; j++) C[i]![j]! += weight[i]![j]!;
  return C;
}
