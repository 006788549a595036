/**
 * First-order diffraction–radiation panel method (docs/BEM.md): constant-strength sources on flat panels, the
 * free-surface Green function of infinite or finite depth, normal-velocity boundary condition (indirect method, as Nemoh and
 * Capytaine's default), one complex LU per period for all 6N radiation and every diffraction right-hand side,
 * irregular-frequency removal by an interior lid at the waterplane (extended boundary condition).
 *
 * Inside, the solver works with e^{−iωt} (the Green function's textbook form); the results are conjugated into
 * the library's e^{+iωt} (CONVENTIONS.md) before they go into the {@link HydroDatabase}.
 */
import { VesselHydroError } from '../../errors.js';
import { complexLuFactor, complexLuSolve } from '../../math/linear.js';
import { HydroDatabase } from '../database.js';
import type { PanelMesh } from '../mesh/panelMesh.js';
import { waterplaneLid } from '../mesh/lid.js';
import { meshBodiesOverlap } from '../mesh/validate.js';
import { restoringMatrix } from '../mesh/hydrostatics.js';
import { DeepGreenTable, type DeepGreenValues } from './greenDeep.js';
import { FiniteDepthGreen, type FiniteDepthValues } from './greenFinite.js';
import { waveNumber } from '../../environment/waves.js';
import { blockedComplexLu } from './lu.js';
import { farFieldDrift } from './drift.js';
import { panelSet, rankinePanel, type PanelSet } from './rankine.js';

/** One body of a {@link solveBem} run. */
export interface BemBody {
  /** Wetted-surface mesh in the earth frame [m], normals into the fluid; panels above z = 0 are an error. */
  mesh: PanelMesh;
  /** Point about which rotations and moments are taken (the body's DOF origin) [m], earth frame. */
  rotationCenter: readonly [number, number, number] | readonly number[];
  /** Body mass [kg] for the weight terms of the restoring matrix; default the displaced mass ρV. */
  mass?: number;
  /** Centre of gravity [m], earth frame; without it the restoring has no weight terms (as with the centre of gravity at the rotation centre). */
  centerOfGravity?: readonly [number, number, number] | readonly number[];
  /** Rigid-body mass matrix about the rotation centre (6×6) [kg, kg·m, kg·m²]; needed for mean drift (free-floating motions). */
  massMatrix?: readonly (readonly number[])[];
  /**
   * Interior lid for irregular-frequency removal: panels on (or just below) z = 0 inside the waterline (any
   * orientation). Default: the mesh's own `lid` (e.g. from a `.gdf`), else `waterplaneLid` of the mesh with cells of
   * the hull's mean panel size, 1 % of it below z = 0; none for a fully submerged body.
   */
  lid?: PanelMesh;
}

/** Options of {@link solveBem}. */
export interface BemOptions {
  /** Wave periods [s], each > 0; sorted ascending in the result. */
  periods: readonly number[];
  /** Wave propagation directions β [rad] (CONVENTIONS.md: 0 = towards +x, π = head seas); sorted ascending in the result. */
  headings: readonly number[];
  /** Water depth h [m] (> 0, default Infinity): the finite-depth Green function (seabed at z = −h, dispersion ω² = gk tanh kh) when finite; mean drift needs deep water. */
  depth?: number;
  /** Water density [kg/m³], default 1025. */
  rho?: number;
  /** Gravity [m/s²], default 9.81. */
  g?: number;
  /** Remove irregular frequencies with an interior lid (default true). */
  irregularFrequencyRemoval?: boolean;
  /**
   * Far-field mean drift (Maruo/Newman, Kochin functions of the total potential with the free-floating motions; needs
   * every body's `massMatrix`): `db.meanDrift(iPeriod, iHeading)` gives the whole system's surge and sway force
   * [N/m²] and yaw moment about the earth z axis [N·m/m²] per unit wave amplitude squared. The far field sees the
   * system only: the loads sit on body 0's DOFs (moments about the earth origin). Default false.
   */
  meanDrift?: boolean;
  /** Called after setup and after each period with (done, total) steps. */
  onProgress?: (done: number, total: number) => void;
}

/**
 * The influence matrices of a panel set for one wavenumber at a time, factored, with a solve that returns the hull
 * potential for a normal-velocity right-hand side. When every panel has a mirror image about y = 0 (mesh, lids and
 * bodies all symmetric; panels on y = 0 may be their own image), only the rows of the half y ≥ 0 are assembled and
 * the system splits exactly into a symmetric and an antisymmetric half-size system (K_HH ± K_HM; the panels on
 * y = 0 carry no antisymmetric source): any right-hand side is split into its two parts, about a quarter of the LU
 * work and half the assembly, the same answer.
 */
class InfluenceSystem {
  private readonly set: PanelSet;
  private readonly hullCount: number;
  /** Assembled rows: all panels, or the half y > 0 when symmetric. */
  private readonly rows: Int32Array;
  /** Mirror panel of each row (symmetric case), else null; panels on y = 0 that are their own mirror come last. */
  private readonly mirror: Int32Array | null;
  /** Rows that have a distinct mirror partner (the first `pairCount` rows); the rest lie on y = 0. */
  private readonly pairCount: number;
  private readonly rank: RankineMatrices;
  private readonly near: NearPairs;
  private readonly table = new DeepGreenTable();
  private readonly values: DeepGreenValues = { f: 0, fx: 0, j0: 0, j1: 0 };
  private readonly kRows: Float64Array;
  private readonly sRows: Float64Array;
  /** Factored systems: one (full) or two (symmetric, antisymmetric), with their S matrices. */
  private readonly blocks: { k: Float64Array; s: Float64Array; pivots: Int32Array }[];
  private readonly bufA: Float64Array;
  private readonly bufB: Float64Array;
  private readonly bufC: Float64Array;

  private readonly depth: number;

  constructor(set: PanelSet, hullCount: number, depth = Infinity) {
    this.set = set;
    this.depth = depth;
    this.hullCount = hullCount;
    const n = set.count;
    const pairs = mirrorPairs(set);
    if (pairs) {
      this.rows = pairs.half;
      this.mirror = pairs.mirror;
      this.pairCount = pairs.pairCount;
    } else {
      this.rows = Int32Array.from({ length: n }, (_, i) => i);
      this.mirror = null;
      this.pairCount = 0;
    }
    const nr = this.rows.length;
    this.rank = rankineMatrices(set, this.rows, depth);
    this.near = nearPairs(set, this.rows);
    this.kRows = new Float64Array(2 * nr * n);
    this.sRows = new Float64Array(2 * nr * n);
    const m = this.mirror ? nr : n;
    const count = this.mirror ? 2 : 1;
    this.blocks = [];
    // symmetric block: all assembled rows; antisymmetric block: the paired rows only (σ vanishes on y = 0 panels)
    for (let b = 0; b < count; b++) {
      const size = b === 0 ? m : this.pairCount;
      this.blocks.push({ k: this.mirror ? new Float64Array(2 * size * size) : this.kRows, s: this.mirror ? new Float64Array(2 * size * size) : this.sRows, pivots: new Int32Array(size) });
    }
    this.bufA = new Float64Array(2 * m);
    this.bufB = new Float64Array(2 * m);
    this.bufC = new Float64Array(2 * m);
  }

  /** True when the y = 0 symmetry is used. */
  get symmetric(): boolean {
    return this.mirror !== null;
  }

  /** Assembles and factors the system at K = ω²/g [1/m] (and, at finite depth, the wavenumber k₀ of the dispersion relation). */
  factor(k: number, k0 = k): void {
    assemble(this.set, this.rows, this.rank, this.near, this.table, k, this.kRows, this.sRows, this.values);
    if (this.depth !== Infinity) addFiniteDepth(this.set, this.rows, new FiniteDepthGreen(k, k0, this.depth, this.table), this.kRows, this.sRows);
    const mirror = this.mirror;
    const n = this.set.count;
    if (!mirror) {
      blockedComplexLu(this.kRows, n, this.blocks[0]!.pivots);
      return;
    }
    const m = this.rows.length;
    const mp = this.pairCount;
    const plus = this.blocks[0]!;
    const minus = this.blocks[1]!;
    const kr = this.kRows;
    const sr = this.sRows;
    for (let a = 0; a < m; a++) {
      for (let b = 0; b < m; b++) {
        const hh = 2 * (a * n + this.rows[b]!);
        const at = 2 * (a * m + b);
        if (b >= mp) {
          // a source on y = 0 is its own mirror: one column in the symmetric system, none in the antisymmetric one
          plus.k[at] = kr[hh]!;
          plus.k[at + 1] = kr[hh + 1]!;
          plus.s[at] = sr[hh]!;
          plus.s[at + 1] = sr[hh + 1]!;
          continue;
        }
        const hm = 2 * (a * n + mirror[b]!);
        plus.k[at] = kr[hh]! + kr[hm]!;
        plus.k[at + 1] = kr[hh + 1]! + kr[hm + 1]!;
        plus.s[at] = sr[hh]! + sr[hm]!;
        plus.s[at + 1] = sr[hh + 1]! + sr[hm + 1]!;
        if (a < mp) {
          const am = 2 * (a * mp + b);
          minus.k[am] = kr[hh]! - kr[hm]!;
          minus.k[am + 1] = kr[hh + 1]! - kr[hm + 1]!;
          minus.s[am] = sr[hh]! - sr[hm]!;
          minus.s[am + 1] = sr[hh + 1]! - sr[hm + 1]!;
        }
      }
    }
    blockedComplexLu(plus.k, m, plus.pivots);
    if (mp > 0) blockedComplexLu(minus.k, mp, minus.pivots);
  }

  /** Source strengths σ (interleaved, all panels) for the normal velocity `rhs` (interleaved, all panels). */
  sources(rhs: Float64Array, sigma: Float64Array): void {
    const n = this.set.count;
    const mirror = this.mirror;
    if (!mirror) {
      const block = this.blocks[0]!;
      complexLuSolve(block.k, n, block.pivots, rhs, sigma);
      return;
    }
    const rows = this.rows;
    for (let sign = 0; sign < 2; sign++) {
      const f = sign === 0 ? 1 : -1;
      const m = sign === 0 ? this.rows.length : this.pairCount;
      if (m === 0) continue;
      const v = this.bufB;
      for (let a = 0; a < m; a++) {
        const h = rows[a]!, g = mirror[a]!;
        v[2 * a] = 0.5 * (rhs[2 * h]! + f * rhs[2 * g]!);
        v[2 * a + 1] = 0.5 * (rhs[2 * h + 1]! + f * rhs[2 * g + 1]!);
      }
      const block = this.blocks[sign]!;
      const part = complexLuSolve(block.k, m, block.pivots, v, this.bufA);
      for (let a = 0; a < m; a++) {
        const h = rows[a]!, g = mirror[a]!;
        sigma[2 * h] = (sign === 0 ? 0 : sigma[2 * h]!) + part[2 * a]!;
        sigma[2 * h + 1] = (sign === 0 ? 0 : sigma[2 * h + 1]!) + part[2 * a + 1]!;
        if (g === h) continue;
        sigma[2 * g] = (sign === 0 ? 0 : sigma[2 * g]!) + f * part[2 * a]!;
        sigma[2 * g + 1] = (sign === 0 ? 0 : sigma[2 * g + 1]!) + f * part[2 * a + 1]!;
      }
    }
  }

  /** Hull potential `phi` (interleaved, hull panels) for the normal velocity `rhs` (interleaved, all panels). */
  solve(rhs: Float64Array, phi: Float64Array): void {
    const n = this.set.count;
    const hull = this.hullCount;
    const mirror = this.mirror;
    if (!mirror) {
      const block = this.blocks[0]!;
      const sigma = complexLuSolve(block.k, n, block.pivots, rhs, this.bufA);
      matVec(this.sRows, n, n, hull, sigma, phi, 0);
      return;
    }
    const rows = this.rows;
    for (let sign = 0; sign < 2; sign++) {
      const m = sign === 0 ? this.rows.length : this.pairCount;
      if (m === 0) continue;
      const v = this.bufB;
      for (let a = 0; a < m; a++) {
        const h = rows[a]!, g = mirror[a]!;
        const f = sign === 0 ? 1 : -1;
        v[2 * a] = 0.5 * (rhs[2 * h]! + f * rhs[2 * g]!);
        v[2 * a + 1] = 0.5 * (rhs[2 * h + 1]! + f * rhs[2 * g + 1]!);
      }
      const block = this.blocks[sign]!;
      const sigma = complexLuSolve(block.k, m, block.pivots, v, this.bufA);
      const part = this.bufC;
      matVec(block.s, m, m, m, sigma, part, 0);
      for (let a = 0; a < m; a++) {
        const h = rows[a]!, g = mirror[a]!;
        const f = sign === 0 ? 1 : -1;
        if (h < hull) {
          phi[2 * h] = (sign === 0 ? 0 : phi[2 * h]!) + part[2 * a]!;
          phi[2 * h + 1] = (sign === 0 ? 0 : phi[2 * h + 1]!) + part[2 * a + 1]!;
        }
        if (g < hull && g !== h) {
          phi[2 * g] = (sign === 0 ? 0 : phi[2 * g]!) + f * part[2 * a]!;
          phi[2 * g + 1] = (sign === 0 ? 0 : phi[2 * g + 1]!) + f * part[2 * a + 1]!;
        }
      }
    }
  }
}

/** out[0 … rowsOut−1] = A x for a row-major interleaved complex matrix of `columns` columns. */
function matVec(a: Float64Array, _rows: number, columns: number, rowsOut: number, x: Float64Array, out: Float64Array, _offset: number): void {
  for (let i = 0; i < rowsOut; i++) {
    let re = 0;
    let im = 0;
    const row = 2 * i * columns;
    for (let j = 0; j < columns; j++) {
      const ar = a[row + 2 * j]!, ai = a[row + 2 * j + 1]!;
      const br = x[2 * j]!, bi = x[2 * j + 1]!;
      re += ar * br - ai * bi;
      im += ar * bi + ai * br;
    }
    out[2 * i] = re;
    out[2 * i + 1] = im;
  }
}

/**
 * Mirror images about y = 0: when every panel p has a partner with the mirrored centroid, area and normal, or lies
 * on y = 0 and is its own mirror (centroid on the plane, n_y = 0, corners symmetric: e.g. keel panels across the
 * centreline), the rows to assemble (`half`: the panels with y > 0, then those on y = 0), their partners (`mirror`,
 * the panel itself on y = 0) and the number of paired rows; else null.
 */
function mirrorPairs(set: PanelSet): { half: Int32Array; mirror: Int32Array; pairCount: number } | null {
  const n = set.count;
  if (n < 2) return null;
  let size = 0;
  for (let p = 0; p < n; p++) size = Math.max(size, set.radii[p]!);
  const tol = 1e-6 * Math.max(size, 1e-9);
  const key = (x: number, y: number, z: number): string => `${Math.round(x / tol)},${Math.round(y / tol)},${Math.round(z / tol)}`;
  const index = new Map<string, number>();
  for (let p = 0; p < n; p++) index.set(key(set.centroids[3 * p]!, set.centroids[3 * p + 1]!, set.centroids[3 * p + 2]!), p);
  const half: number[] = [];
  const mirror: number[] = [];
  const self: number[] = [];
  const c = set.corners;
  for (let p = 0; p < n; p++) {
    const y = set.centroids[3 * p + 1]!;
    if (Math.abs(y) <= tol) {
      if (Math.abs(set.normals[3 * p + 1]!) > 1e-6) return null;
      // every corner has its mirror among the panel's corners
      for (let v = 0; v < 4; v++) {
        let found = false;
        for (let w = 0; w < 4 && !found; w++) {
          found = Math.abs(c[12 * p + 3 * v]! - c[12 * p + 3 * w]!) <= tol && Math.abs(c[12 * p + 3 * v + 1]! + c[12 * p + 3 * w + 1]!) <= tol && Math.abs(c[12 * p + 3 * v + 2]! - c[12 * p + 3 * w + 2]!) <= tol;
        }
        if (!found) return null;
      }
      self.push(p);
      continue;
    }
    if (y < 0) continue;
    const q = index.get(key(set.centroids[3 * p]!, -y, set.centroids[3 * p + 2]!));
    if (q === undefined) return null;
    if (Math.abs(set.areas[q]! - set.areas[p]!) > 1e-6 * set.areas[p]!) return null;
    const dn = Math.abs(set.normals[3 * q]! - set.normals[3 * p]!) + Math.abs(set.normals[3 * q + 1]! + set.normals[3 * p + 1]!) + Math.abs(set.normals[3 * q + 2]! - set.normals[3 * p + 2]!);
    if (dn > 1e-6) return null;
    half.push(p);
    mirror.push(q);
  }
  const pairCount = half.length;
  if (pairCount === 0 || 2 * pairCount + self.length !== n) return null;
  return { half: Int32Array.from([...half, ...self]), mirror: Int32Array.from([...mirror, ...self]), pairCount };
}

const NEAR_FACTOR = 3;

/** 4×4 Gauss points on [0, 1]. */
const G4 = [0.06943184420297371, 0.33000947820757187, 0.6699905217924281, 0.9305681557970262];
const W4 = [0.17392742256872692, 0.3260725774312731, 0.3260725774312731, 0.17392742256872692];

/**
 * Solves the first-order radiation and diffraction problems of `bodies` (full hydrodynamic interaction) for every
 * period and heading and returns the {@link HydroDatabase} (dimensional SI, e^{+iωt}, phases relative to the
 * incident wave crest at the earth origin): added mass A(ω) [kg, kg·m, kg·m²] and damping B(ω) [kg/s …] for all 6N
 * DOFs about each body's rotation centre, exciting force X = Froude–Krylov + diffraction [N/m, N·m/m], and the
 * restoring matrix (hydrostatics of the mesh + weight of `mass` at `centerOfGravity`).
 * @throws VesselHydroError `bem.no-bodies`, `bem.no-periods`, `bem.invalid-period`, `bem.invalid-heading`,
 *   `bem.no-wetted-panels`, `bem.panel-above-waterline`, `bem.below-seabed`, `bem.overlapping-bodies`, `bem.invalid-input` (depth ≤ 0), `bem.unsupported` (mean drift at finite depth)
 */
export function solveBem(bodies: readonly BemBody[], options: BemOptions): HydroDatabase {
  const rho = options.rho ?? 1025;
  const g = options.g ?? 9.81;
  const depth = options.depth ?? Infinity;
  validate(bodies, options, depth);
  const periods = Float64Array.from(options.periods).sort();
  for (let i = 1; i < periods.length; i++) if (periods[i] === periods[i - 1]) throw new VesselHydroError('bem.invalid-period', `solveBem: period ${periods[i]} s is listed twice.`, { field: 'periods' });
  const headings = Float64Array.from(options.headings).sort();
  for (let i = 1; i < headings.length; i++) if (headings[i] === headings[i - 1]) throw new VesselHydroError('bem.invalid-heading', `solveBem: heading ${headings[i]} rad is listed twice.`, { field: 'headings' });
  const nB = bodies.length;
  const nDof = 6 * nB;
  const nP = periods.length;
  const nH = headings.length;
  const total = nP + 1;

  const hulls = bodies.map((b) => b.mesh);
  const lids = options.irregularFrequencyRemoval === false ? [] : lidsOf(bodies);
  const set = panelSet([...hulls, ...lids]);
  let hullCount = 0;
  for (const h of hulls) hullCount += h.panelCount;
  orientLidDown(set, hullCount);
  const bodyOf = new Int32Array(hullCount);
  {
    let p = 0;
    bodies.forEach((b, ib) => {
      for (let q = 0; q < b.mesh.panelCount; q++) bodyOf[p++] = ib;
    });
  }
  const n = set.count;
  const system = new InfluenceSystem(set, hullCount, depth);
  options.onProgress?.(1, total);

  // Generalized normals of the 6N rigid modes on hull panels (zero on other bodies and the lid).
  const modes = new Float64Array(nDof * n);
  for (let p = 0; p < hullCount; p++) {
    const b = bodyOf[p]!;
    const c = bodies[b]!.rotationCenter;
    const nx = set.normals[3 * p]!, ny = set.normals[3 * p + 1]!, nz = set.normals[3 * p + 2]!;
    const rx = set.centroids[3 * p]! - c[0]!, ry = set.centroids[3 * p + 1]! - c[1]!, rz = set.centroids[3 * p + 2]! - c[2]!;
    const row = 6 * b;
    modes[(row + 0) * n + p] = nx;
    modes[(row + 1) * n + p] = ny;
    modes[(row + 2) * n + p] = nz;
    modes[(row + 3) * n + p] = ry * nz - rz * ny;
    modes[(row + 4) * n + p] = rz * nx - rx * nz;
    modes[(row + 5) * n + p] = rx * ny - ry * nx;
  }

  const restoring = new Float64Array(nDof * nDof);
  bodies.forEach((body, ib) => {
    const c = restoringMatrix(body.mesh, { rotationCenter: body.rotationCenter, rho, g, ...(body.mass !== undefined && { mass: body.mass }), ...(body.centerOfGravity !== undefined && { centerOfGravity: body.centerOfGravity }) });
    for (let i = 0; i < 6; i++) for (let j = 0; j < 6; j++) restoring[(6 * ib + i) * nDof + 6 * ib + j] = c[i]![j]!;
  });
  const addedMass: Float64Array[] = [];
  const damping: Float64Array[] = [];
  const excitation = new Float64Array(nP * nH * nDof * 2);
  const rhs = new Float64Array(2 * n);
  const phi = new Float64Array(2 * hullCount);
  const incident = new Float64Array(2 * hullCount);
  const drift = options.meanDrift ? new Float64Array(nP * nH * nDof) : null;
  const radiationSources = drift ? new Float64Array(nDof * 2 * n) : null;
  const totalSources = drift ? new Float64Array(2 * n) : null;
  const massFlat = new Float64Array(nDof * nDof);
  if (drift) bodies.forEach((body, ib) => {
    for (let i = 0; i < 6; i++) for (let j = 0; j < 6; j++) massFlat[(6 * ib + i) * nDof + 6 * ib + j] = body.massMatrix![i]![j]!;
  });

  for (let ip = 0; ip < nP; ip++) {
    const omega = (2 * Math.PI) / periods[ip]!;
    const k = (omega * omega) / g;
    // finite depth: k0 tanh k0h = K (incident wave, Green function's propagating mode)
    const k0 = depth === Infinity ? k : waveNumber(omega, depth, g);
    system.factor(k, k0);
    const a = new Float64Array(nDof * nDof);
    const bm = new Float64Array(nDof * nDof);
    // Radiation: ∂φ_j/∂n = n_j; F_i = −iωρ ∫ φ_j n_i dS per unit velocity → A_ij = −ρ Re ∫φ_j n_i, B_ij = −ρω Im ∫φ_j n_i.
    for (let j = 0; j < nDof; j++) {
      for (let p = 0; p < n; p++) {
        rhs[2 * p] = modes[j * n + p]!;
        rhs[2 * p + 1] = 0;
      }
      system.solve(rhs, phi);
      if (radiationSources) system.sources(rhs, radiationSources.subarray(j * 2 * n, (j + 1) * 2 * n));
      for (let i = 0; i < nDof; i++) {
        let re = 0;
        let im = 0;
        for (let p = 0; p < hullCount; p++) {
          const w = modes[i * n + p]! * set.areas[p]!;
          re += phi[2 * p]! * w;
          im += phi[2 * p + 1]! * w;
        }
        a[i * nDof + j] = -rho * re;
        bm[i * nDof + j] = -rho * omega * im;
      }
    }
    addedMass.push(a);
    damping.push(bm);
    // Diffraction: φ_I = −(i g/ω) e^{kz} e^{ik(x cos β + y sin β)}, ∂φ_D/∂n = −∂φ_I/∂n; X_i = −iωρ ∫(φ_I + φ_D) n_i dS.
    for (let ih = 0; ih < nH; ih++) {
      const cb = Math.cos(headings[ih]!);
      const sb = Math.sin(headings[ih]!);
      rhs.fill(0);
      for (let p = 0; p < hullCount; p++) {
        const x = set.centroids[3 * p]!, y = set.centroids[3 * p + 1]!, z = set.centroids[3 * p + 2]!;
        // cosh k0(z+h)/cosh k0h (e^{kz} in deep water) and its z derivative ratio tanh k0(z+h)
        const amp = (g / omega) * (depth === Infinity ? Math.exp(k * z) : (Math.exp(k0 * z) + Math.exp(-k0 * (z + 2 * depth))) / (1 + Math.exp(-2 * k0 * depth)));
        const th = k0 * (x * cb + y * sb);
        // −i (g/ω) e^{kz} (cos θ + i sin θ) = (g/ω) e^{kz} (sin θ − i cos θ)
        const pr = amp * Math.sin(th);
        const pi = -amp * Math.cos(th);
        incident[2 * p] = pr;
        incident[2 * p + 1] = pi;
        // ∇φ_I = φ_I (ik cos β, ik sin β, k): ∂φ_I/∂n = φ_I (ik (nx cos β + ny sin β) + k nz)
        const nh = k0 * (set.normals[3 * p]! * cb + set.normals[3 * p + 1]! * sb);
        const nv = (depth === Infinity ? k : k0 * Math.tanh(k0 * (z + depth))) * set.normals[3 * p + 2]!;
        const dnRe = pr * nv - pi * nh;
        const dnIm = pi * nv + pr * nh;
        rhs[2 * p] = -dnRe;
        rhs[2 * p + 1] = -dnIm;
      }
      system.solve(rhs, phi);
      const base = 2 * (ip * nH + ih) * nDof;
      for (let i = 0; i < nDof; i++) {
        let re = 0;
        let im = 0;
        for (let p = 0; p < hullCount; p++) {
          const w = modes[i * n + p]! * set.areas[p]!;
          re += (phi[2 * p]! + incident[2 * p]!) * w;
          im += (phi[2 * p + 1]! + incident[2 * p + 1]!) * w;
        }
        // X = −iωρ (re + i im) = ωρ (im − i re); e^{+iωt}: conjugate
        excitation[base + 2 * i] = omega * rho * im;
        excitation[base + 2 * i + 1] = omega * rho * re;
      }
      if (drift && radiationSources && totalSources) {
        // free-floating motions (e^{−iωt}): [−ω²(M + A) − iωB + C] ξ = X⁻ (X⁻ = conj of the stored X)
        const z = new Float64Array(2 * nDof * nDof);
        for (let q = 0; q < nDof * nDof; q++) {
          z[2 * q] = -omega * omega * (massFlat[q]! + a[q]!) + restoring[q]!;
          z[2 * q + 1] = -omega * bm[q]!;
        }
        const piv = new Int32Array(nDof);
        complexLuFactor(z, nDof, piv);
        const xm = new Float64Array(2 * nDof);
        for (let i = 0; i < nDof; i++) {
          xm[2 * i] = excitation[base + 2 * i]!;
          xm[2 * i + 1] = -excitation[base + 2 * i + 1]!;
        }
        const xi = complexLuSolve(z, nDof, piv, xm, new Float64Array(2 * nDof));
        system.sources(rhs, totalSources);
        // σ_T = σ_D + Σ_j (−iω ξ_j) σ_j
        for (let j = 0; j < nDof; j++) {
          const vr = omega * xi[2 * j + 1]!;
          const vi = -omega * xi[2 * j]!;
          const src = radiationSources.subarray(j * 2 * n, (j + 1) * 2 * n);
          for (let p = 0; p < n; p++) {
            totalSources[2 * p] = totalSources[2 * p]! + vr * src[2 * p]! - vi * src[2 * p + 1]!;
            totalSources[2 * p + 1] = totalSources[2 * p + 1]! + vr * src[2 * p + 1]! + vi * src[2 * p]!;
          }
        }
        const d = farFieldDrift(set, totalSources, k, omega, headings[ih]!, rho, g);
        // the far field gives the whole system's load: on body 0's DOFs, about the earth origin
        const at = (ip * nH + ih) * nDof;
        drift[at] = d.fx;
        drift[at + 1] = d.fy;
        drift[at + 5] = d.mz;
      }
    }
    options.onProgress?.(ip + 2, total);
  }

  return new HydroDatabase({
    periods,
    headings,
    dofCount: nDof,
    addedMass,
    damping,
    excitation,
    restoring,
    ...(drift && { meanDrift: { values: drift, method: 'far-field' as const } }),
  });
}

/**
 * Lid normals point down, into the body's interior (the side where the extended boundary condition ∂φ/∂n = 0 is
 * imposed, as Capytaine's lid_mesh); corners are reversed with the normal so they stay counter-clockwise about it.
 * A lid panel on z = 0 is lowered by 1 % of its radius (its source would otherwise sit on its own image).
 */
function orientLidDown(set: PanelSet, hullCount: number): void {
  for (let p = hullCount; p < set.count; p++) {
    // a lid exactly on z = 0 (e.g. read from a .gdf) would put each source on its own image: lower it by 1 % of its size
    if (set.centroids[3 * p + 2]! > -1e-3 * set.radii[p]!) {
      const shift = -0.01 * set.radii[p]! - set.centroids[3 * p + 2]!;
      set.centroids[3 * p + 2] = set.centroids[3 * p + 2]! + shift;
      for (let v = 0; v < 4; v++) set.corners[12 * p + 3 * v + 2] = set.corners[12 * p + 3 * v + 2]! + shift;
    }

    if (set.normals[3 * p + 2]! <= 0) continue;
    for (let i = 0; i < 3; i++) set.normals[3 * p + i] = -set.normals[3 * p + i]!;
    const sides = set.sides[p]!;
    const c = set.corners;
    for (let a = 0, b = sides - 1; a < b; a++, b--) {
      for (let i = 0; i < 3; i++) {
        const t = c[12 * p + 3 * a + i]!;
        c[12 * p + 3 * a + i] = c[12 * p + 3 * b + i]!;
        c[12 * p + 3 * b + i] = t;
      }
    }
  }
}

function validate(bodies: readonly BemBody[], options: BemOptions, depth: number): void {
  if (!Array.isArray(bodies) || bodies.length === 0) throw new VesselHydroError('bem.no-bodies', 'solveBem: give at least one body ({ mesh, rotationCenter }).', { field: 'bodies' });
  if (!options.periods || options.periods.length === 0) throw new VesselHydroError('bem.no-periods', 'solveBem: the period list is empty; give at least one wave period in seconds.', { field: 'periods' });
  options.periods.forEach((t, i) => {
    if (!(t > 0) || !Number.isFinite(t)) throw new VesselHydroError('bem.invalid-period', `solveBem: periods[${i}] is ${t}; every period must be a finite number of seconds > 0.`, { field: `periods[${i}]` });
  });
  if (!options.headings) throw new VesselHydroError('bem.invalid-heading', 'solveBem: headings are required (rad; an empty list gives radiation only).', { field: 'headings' });
  options.headings.forEach((b, i) => {
    if (!Number.isFinite(b)) throw new VesselHydroError('bem.invalid-heading', `solveBem: headings[${i}] is ${b}; give finite angles in radians.`, { field: `headings[${i}]` });
  });
  if (!(depth > 0)) throw new VesselHydroError('bem.invalid-input', `solveBem: depth is ${depth}; give the water depth in metres (> 0) or Infinity.`, { field: 'depth' });
  if (options.meanDrift && depth !== Infinity) throw new VesselHydroError('bem.unsupported', `solveBem: far-field mean drift at finite depth (${depth} m) is not implemented; use depth = Infinity for drift.`, { field: 'meanDrift' });
  if (options.meanDrift) {
    bodies.forEach((body, ib) => {
      const m = body.massMatrix;
      if (!m || m.length !== 6 || m.some((row: readonly number[]) => row.length !== 6 || !row.every(Number.isFinite))) throw new VesselHydroError('bem.invalid-input', `solveBem: meanDrift needs the free-floating motions, so bodies[${ib}].massMatrix must be a 6×6 matrix of finite numbers (kg, kg·m, kg·m² about the rotation centre).`, { field: `bodies[${ib}].massMatrix` });
    });
  }
  bodies.forEach((body, ib) => {
    const mesh = body.mesh;
    const name = mesh.name ?? `body ${ib}`;
    if (!body.rotationCenter || body.rotationCenter.length !== 3 || !body.rotationCenter.every(Number.isFinite)) throw new VesselHydroError('bem.invalid-input', `solveBem: bodies[${ib}].rotationCenter must be [x, y, z] in metres.`, { field: `bodies[${ib}].rotationCenter` });
    let wetted = 0;
    for (let p = 0; p < mesh.panelCount; p++) {
      const cz = mesh.centroids[3 * p + 2]!;
      if (cz > 1e-9 * Math.sqrt(mesh.areas[p]!) + 1e-12 && mesh.areas[p]! > 0) {
        throw new VesselHydroError('bem.panel-above-waterline', `solveBem: ${name}: panel ${p + 1} has its centre at z = ${cz} m above the waterline; cut the mesh at z = 0 (only the wetted surface is panelled).`, { field: `bodies[${ib}].mesh`, fileName: name });
      }
      if (mesh.areas[p]! > 0) wetted++;
      for (const v of mesh.panels.subarray(4 * p, 4 * p + 4)) {
        if (mesh.vertices[3 * v + 2]! < -depth) throw new VesselHydroError('bem.below-seabed', `solveBem: ${name}: panel ${p + 1} reaches z = ${mesh.vertices[3 * v + 2]} m, below the seabed at −${depth} m.`, { field: `bodies[${ib}].mesh`, fileName: name });
      }
    }
    if (wetted === 0) throw new VesselHydroError('bem.no-wetted-panels', `solveBem: ${name} has no panels below the waterline (z < 0).`, { field: `bodies[${ib}].mesh`, fileName: name });
  });
  for (let a = 0; a < bodies.length; a++) {
    for (let b = a + 1; b < bodies.length; b++) {
      if (meshBodiesOverlap(bodies[a]!.mesh, bodies[b]!.mesh)) throw new VesselHydroError('bem.overlapping-bodies', `solveBem: bodies ${a} (${bodies[a]!.mesh.name ?? 'unnamed'}) and ${b} (${bodies[b]!.mesh.name ?? 'unnamed'}) overlap (a panel centre of one lies inside the other); move them apart.`, { field: 'bodies' });
    }
  }
}

interface RankineMatrices {
  /** Φ_j(p_i) + Φ_j(p_i*) (row-major n×n). */
  s0: Float64Array;
  /** n_i · [∇Φ_j(p_i) + M ∇Φ_j(p_i*)], with −2π on the diagonal. */
  k0: Float64Array;
  /** n_iz Φ_j(p_i*), for the 2k/r₁ part of ∂W/∂z. */
  img: Float64Array;
}

function rankineMatrices(set: PanelSet, rows: Int32Array, depth: number): RankineMatrices {
  const n = set.count;
  const nr = rows.length;
  const s0 = new Float64Array(nr * n);
  const k0 = new Float64Array(nr * n);
  const img = new Float64Array(nr * n);
  const out = new Float64Array(4);
  for (let r = 0; r < nr; r++) {
    const i = rows[r]!;
    const px = set.centroids[3 * i]!, py = set.centroids[3 * i + 1]!, pz = set.centroids[3 * i + 2]!;
    const nx = set.normals[3 * i]!, ny = set.normals[3 * i + 1]!, nz = set.normals[3 * i + 2]!;
    for (let j = 0; j < n; j++) {
      rankinePanel(set, j, px, py, pz, i === j, out);
      let s = out[0]!;
      let kk = nx * out[1]! + ny * out[2]! + nz * out[3]!;
      if (i === j) kk -= 2 * Math.PI;
      rankinePanel(set, j, px, py, -pz, false, out);
      s += out[0]!;
      kk += nx * out[1]! + ny * out[2]! - nz * out[3]!;
      img[r * n + j] = nz * out[0]!;
      if (depth !== Infinity) {
        // seabed image 1/r₂ (field point mirrored in z = −h)
        rankinePanel(set, j, px, py, -2 * depth - pz, false, out);
        s += out[0]!;
        kk += nx * out[1]! + ny * out[2]! - nz * out[3]!;
      }
      s0[r * n + j] = s;
      k0[r * n + j] = kk;
    }
  }
  return { s0, k0, img };
}

/** Pairs (row r of the assembled rows, panel j) where the field point of that row is close to the image of panel j: the wave term is integrated on 4×4 Gauss points. */
interface NearPairs {
  i: Int32Array;
  j: Int32Array;
  /** 16 points × 3 coordinates and 16 weights (area-scaled) per listed panel j, indexed by pair. */
  points: Float64Array;
  weights: Float64Array;
}

function nearPairs(set: PanelSet, rows: Int32Array): NearPairs {
  const n = set.count;
  const is: number[] = [];
  const js: number[] = [];
  for (let r = 0; r < rows.length; r++) {
    const i = rows[r]!;
    const px = set.centroids[3 * i]!, py = set.centroids[3 * i + 1]!, pz = set.centroids[3 * i + 2]!;
    for (let j = 0; j < n; j++) {
      const dx = px - set.centroids[3 * j]!, dy = py - set.centroids[3 * j + 1]!, dz = pz + set.centroids[3 * j + 2]!;
      const radius = NEAR_FACTOR * set.radii[j]!;
      if (dx * dx + dy * dy + dz * dz < radius * radius) {
        is.push(r);
        js.push(j);
      }
    }
  }
  const count = is.length;
  const points = new Float64Array(48 * count);
  const weights = new Float64Array(16 * count);
  const c = set.corners;
  for (let q = 0; q < count; q++) {
    const j = js[q]!;
    const b = 12 * j;
    // bilinear map of the (projected) quadrilateral; a triangle has corner 3 = corner 2
    let wsum = 0;
    for (let u = 0; u < 4; u++) {
      for (let v = 0; v < 4; v++) {
        const s = G4[u]!, t = G4[v]!;
        const w00 = (1 - s) * (1 - t), w10 = s * (1 - t), w11 = s * t, w01 = (1 - s) * t;
        const at = 48 * q + 3 * (4 * u + v);
        const ds = [0, 0, 0];
        const dt = [0, 0, 0];
        for (let k = 0; k < 3; k++) {
          points[at + k] = w00 * c[b + k]! + w10 * c[b + 3 + k]! + w11 * c[b + 6 + k]! + w01 * c[b + 9 + k]!;
          ds[k] = -(1 - t) * c[b + k]! + (1 - t) * c[b + 3 + k]! + t * c[b + 6 + k]! - t * c[b + 9 + k]!;
          dt[k] = -(1 - s) * c[b + k]! - s * c[b + 3 + k]! + s * c[b + 6 + k]! + (1 - s) * c[b + 9 + k]!;
        }
        const cx = ds[1]! * dt[2]! - ds[2]! * dt[1]!, cy = ds[2]! * dt[0]! - ds[0]! * dt[2]!, cz = ds[0]! * dt[1]! - ds[1]! * dt[0]!;
        const jac = Math.sqrt(cx * cx + cy * cy + cz * cz);
        weights[16 * q + 4 * u + v] = W4[u]! * W4[v]! * jac;
        wsum += W4[u]! * W4[v]! * jac;
      }
    }
    // scale to the exact panel area
    const scale = wsum > 0 ? set.areas[j]! / wsum : 0;
    for (let m = 0; m < 16; m++) weights[16 * q + m] = weights[16 * q + m]! * scale;
  }
  return { i: Int32Array.from(is), j: Int32Array.from(js), points, weights };
}

/**
 * Wave part W = 2k [F + iπ e^{−Y} J0] at field point p from a unit source at q, with its R derivative, added with
 * weight w into (sRe, sIm, kRe, kIm) through `acc`: S += w W, K += w [n_z k W + n_R ∂W/∂R].
 */
function waveTerm(table: DeepGreenTable, k: number, px: number, py: number, pz: number, nx: number, ny: number, nz: number, qx: number, qy: number, qz: number, w: number, values: DeepGreenValues, acc: Float64Array): void {
  const dx = px - qx, dy = py - qy;
  const rh = Math.sqrt(dx * dx + dy * dy);
  let yy = -k * (pz + qz);
  if (yy < 0) yy = 0;
  const xx = k * rh;
  if (xx === 0 && yy === 0) return;
  table.evaluate(xx, yy, values);
  const two = 2 * k * w;
  const wRe = two * values.f;
  const wIm = two * Math.PI * values.j0;
  const dRe = two * k * values.fx;
  const dIm = -two * k * Math.PI * values.j1;
  const nR = rh > 0 ? (nx * dx + ny * dy) / rh : 0;
  acc[0] = acc[0]! + wRe;
  acc[1] = acc[1]! + wIm;
  acc[2] = acc[2]! + nz * k * wRe + nR * dRe;
  acc[3] = acc[3]! + nz * k * wIm + nR * dIm;
}

function assemble(set: PanelSet, rows: Int32Array, rank: RankineMatrices, near: NearPairs, table: DeepGreenTable, k: number, kMat: Float64Array, sMat: Float64Array, values: DeepGreenValues): void {
  const n = set.count;
  const acc = new Float64Array(4);
  const c = set.centroids;
  for (let r = 0; r < rows.length; r++) {
    const i = rows[r]!;
    const px = c[3 * i]!, py = c[3 * i + 1]!, pz = c[3 * i + 2]!;
    const nx = set.normals[3 * i]!, ny = set.normals[3 * i + 1]!, nz = set.normals[3 * i + 2]!;
    for (let j = 0; j < n; j++) {
      acc[0] = 0;
      acc[1] = 0;
      acc[2] = 0;
      acc[3] = 0;
      waveTerm(table, k, px, py, pz, nx, ny, nz, c[3 * j]!, c[3 * j + 1]!, c[3 * j + 2]!, set.areas[j]!, values, acc);
      const at = r * n + j;
      sMat[2 * at] = rank.s0[at]! + acc[0]!;
      sMat[2 * at + 1] = acc[1]!;
      kMat[2 * at] = rank.k0[at]! + 2 * k * rank.img[at]! + acc[2]!;
      kMat[2 * at + 1] = acc[3]!;
    }
  }
  // Near the free surface, replace the one-point wave term by 4×4 Gauss points.
  for (let q = 0; q < near.i.length; q++) {
    const r = near.i[q]!;
    const i = rows[r]!;
    const j = near.j[q]!;
    const px = c[3 * i]!, py = c[3 * i + 1]!, pz = c[3 * i + 2]!;
    const nx = set.normals[3 * i]!, ny = set.normals[3 * i + 1]!, nz = set.normals[3 * i + 2]!;
    acc[0] = 0;
    acc[1] = 0;
    acc[2] = 0;
    acc[3] = 0;
    waveTerm(table, k, px, py, pz, nx, ny, nz, c[3 * j]!, c[3 * j + 1]!, c[3 * j + 2]!, -set.areas[j]!, values, acc);
    for (let m = 0; m < 16; m++) {
      const at = 48 * q + 3 * m;
      waveTerm(table, k, px, py, pz, nx, ny, nz, near.points[at]!, near.points[at + 1]!, near.points[at + 2]!, near.weights[16 * q + m]!, values, acc);
    }
    const at = r * n + j;
    sMat[2 * at] = sMat[2 * at]! + acc[0]!;
    sMat[2 * at + 1] = sMat[2 * at + 1]! + acc[1]!;
    kMat[2 * at] = kMat[2 * at]! + acc[2]!;
    kMat[2 * at + 1] = kMat[2 * at + 1]! + acc[3]!;
  }
}

/**
 * Finite depth: adds the smooth correction E of the finite-depth Green function (greenFinite.ts) to the deep-water
 * system at K, one point per source panel (its centroid): S += A_j E, K += A_j (n_R ∂E/∂R + n_z ∂E/∂z).
 */
function addFiniteDepth(set: PanelSet, rows: Int32Array, green: FiniteDepthGreen, kMat: Float64Array, sMat: Float64Array): void {
  const n = set.count;
  const c = set.centroids;
  const e: FiniteDepthValues = { re: 0, im: 0, reR: 0, imR: 0, reZ: 0, imZ: 0 };
  for (let r = 0; r < rows.length; r++) {
    const i = rows[r]!;
    const px = c[3 * i]!, py = c[3 * i + 1]!, pz = c[3 * i + 2]!;
    const nx = set.normals[3 * i]!, ny = set.normals[3 * i + 1]!, nz = set.normals[3 * i + 2]!;
    for (let j = 0; j < n; j++) {
      const dx = px - c[3 * j]!, dy = py - c[3 * j + 1]!;
      const rh = Math.sqrt(dx * dx + dy * dy);
      green.correction(rh, pz, c[3 * j + 2]!, e);
      const w = set.areas[j]!;
      const nR = rh > 0 ? (nx * dx + ny * dy) / rh : 0;
      const at = 2 * (r * n + j);
      sMat[at] = sMat[at]! + w * e.re;
      sMat[at + 1] = sMat[at + 1]! + w * e.im;
      kMat[at] = kMat[at]! + w * (nR * e.reR + nz * e.reZ);
      kMat[at + 1] = kMat[at + 1]! + w * (nR * e.imR + nz * e.imZ);
    }
  }
}

/**
 * The default interior lid of a body: the mesh module's {@link waterplaneLid} with cells of the hull's mean panel
 * size, 1 % of that below z = 0; none for a body that does not pierce the free surface.
 */
function defaultLid(mesh: PanelMesh): PanelMesh | null {
  let area = 0;
  for (let p = 0; p < mesh.panelCount; p++) area += mesh.areas[p]!;
  const size = Math.sqrt(area / Math.max(1, mesh.panelCount));
  try {
    return waterplaneLid(mesh, { panelSize: size, z: -0.01 * size });
  } catch (error) {
    if (error instanceof VesselHydroError && error.code === 'mesh.no-waterline') return null;
    throw error;
  }
}

function lidsOf(bodies: readonly BemBody[]): PanelMesh[] {
  const lids: PanelMesh[] = [];
  for (const b of bodies) {
    const lid = b.lid ?? b.mesh.lid ?? defaultLid(b.mesh);
    if (lid && lid.panelCount > 0) lids.push(lid);
  }
  return lids;
}

/**
 * Whether `solveBem` would use the y = 0 mirror symmetry for these bodies (every hull and lid panel has a mirror image).
 * @internal
 */
export function usesMirrorSymmetry(bodies: readonly BemBody[], irregularFrequencyRemoval = true): boolean {
  const hulls = bodies.map((b) => b.mesh);
  const lids = irregularFrequencyRemoval ? lidsOf(bodies) : [];
  return mirrorPairs(panelSet([...hulls, ...lids])) !== null;
}

/**
 * Radiation damping of every DOF two ways at one period: near field (pressure on the hull, B_jj = −ρω Im ∫φ_j n_j dS as
 * in `solveBem`) and far
 * field from the Kochin function H_j(θ) = Σ_p σ_p A_p e^{k z_p} e^{−ik(x_p cos θ + y_p sin θ)} of the source
 * strengths (all panels, lid included): the radiated wave φ ≈ 2πik e^{kz} √(2/(πkR)) e^{i(kR − π/4)} H(θ) carries
 * the power ρω|φ|²/4 per unit crest length, so B_jj = 4πρωk ∫₀^{2π} |H_j|² dθ. For tests of energy consistency.
 * @internal
 */
export function dampingNearAndFar(bodies: readonly BemBody[], period: number, options: { rho?: number; g?: number; irregularFrequencyRemoval?: boolean } = {}): { near: Float64Array; far: Float64Array } {
  const rho = options.rho ?? 1025;
  const g = options.g ?? 9.81;
  validate(bodies, { periods: [period], headings: [] }, Infinity);
  const hulls = bodies.map((b) => b.mesh);
  const lids = options.irregularFrequencyRemoval === false ? [] : lidsOf(bodies);
  const set = panelSet([...hulls, ...lids]);
  let hullCount = 0;
  for (const h of hulls) hullCount += h.panelCount;
  orientLidDown(set, hullCount);
  const n = set.count;
  const omega = (2 * Math.PI) / period;
  const k = (omega * omega) / g;
  const system = new InfluenceSystem(set, hullCount);
  system.factor(k);
  const nDof = 6 * bodies.length;
  const near = new Float64Array(nDof);
  const far = new Float64Array(nDof);
  const rhs = new Float64Array(2 * n);
  const sigma = new Float64Array(2 * n);
  const phi = new Float64Array(2 * hullCount);
  const nTheta = 360;
  let p0 = 0;
  const bodyStart: number[] = [];
  for (const h of hulls) {
    bodyStart.push(p0);
    p0 += h.panelCount;
  }
  for (let j = 0; j < nDof; j++) {
    rhs.fill(0);
    const b = Math.floor(j / 6);
    const c = bodies[b]!.rotationCenter;
    for (let p = bodyStart[b]!; p < bodyStart[b]! + hulls[b]!.panelCount; p++) {
      const nx = set.normals[3 * p]!, ny = set.normals[3 * p + 1]!, nz = set.normals[3 * p + 2]!;
      const rx = set.centroids[3 * p]! - c[0]!, ry = set.centroids[3 * p + 1]! - c[1]!, rz = set.centroids[3 * p + 2]! - c[2]!;
      const mode = [nx, ny, nz, ry * nz - rz * ny, rz * nx - rx * nz, rx * ny - ry * nx];
      rhs[2 * p] = mode[j % 6]!;
    }
    system.solve(rhs, phi);
    let im = 0;
    for (let p = 0; p < hullCount; p++) im += phi[2 * p + 1]! * rhs[2 * p]! * set.areas[p]!;
    near[j] = -rho * omega * im;
    system.sources(rhs, sigma);
    let integral = 0;
    for (let t = 0; t < nTheta; t++) {
      const th = (2 * Math.PI * t) / nTheta;
      const ct = Math.cos(th), st = Math.sin(th);
      let hr = 0, hi = 0;
      for (let p = 0; p < n; p++) {
        const w = set.areas[p]! * Math.exp(k * set.centroids[3 * p + 2]!);
        const ph = -k * (set.centroids[3 * p]! * ct + set.centroids[3 * p + 1]! * st);
        const cr = Math.cos(ph), ci = Math.sin(ph);
        hr += w * (sigma[2 * p]! * cr - sigma[2 * p + 1]! * ci);
        hi += w * (sigma[2 * p]! * ci + sigma[2 * p + 1]! * cr);
      }
      integral += hr * hr + hi * hi;
    }
    far[j] = 4 * Math.PI * rho * omega * k * integral * ((2 * Math.PI) / nTheta);
  }
  return { near, far };
}
