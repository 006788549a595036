import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { createPanelMesh, meshHydrostatics, restoringMatrix, validatePanelMesh, weightRestoring, VesselHydroError, type PanelMesh } from '../../src/index.js';
import { thrown } from '../helpers/thrown.js';
import { boxMesh, cylinderMesh, gridMesh, hemisphereMesh } from '../helpers/meshes.js';

const rho = 1025;
const g = 9.81;
const rg = rho * g;

/** Largest |entry| difference over the largest |entry| of `reference`. */
function relativeMatrixError(actual: number[][], reference: number[][]): number {
  let scale = 0;
  let worst = 0;
  for (let i = 0; i < 6; i++) {
    for (let j = 0; j < 6; j++) {
      scale = Math.max(scale, Math.abs(reference[i]![j]!));
      worst = Math.max(worst, Math.abs(actual[i]![j]! - reference[i]![j]!));
    }
  }
  return worst / scale;
}

describe('meshHydrostatics: analytic bodies', () => {
  it('box: exact volume, centre of buoyancy, waterplane and restoring about an offset rotation centre', () => {
    const L = 4, B = 2, T = 1;
    const [xr, yr, zr] = [0.5, 0.2, -0.3];
    const h = meshHydrostatics(boxMesh(L, B, T, 2), { rotationCenter: [xr, yr, zr] });
    const V = L * B * T;
    const A = L * B;
    expect(h.volume).toBeCloseTo(V, 12);
    h.centerOfBuoyancy.forEach((c, k) => expect(c).toBeCloseTo([0, 0, -T / 2][k]!, 12));
    expect(h.waterplaneArea).toBeCloseTo(A, 12);
    expect(h.wettedArea).toBeCloseTo(A + 2 * (L + B) * T, 12);
    const ixx = (L * B ** 3) / 12 + A * yr * yr;
    const iyy = (B * L ** 3) / 12 + A * xr * xr;
    expect(h.waterplaneMoments.ixx).toBeCloseTo(ixx, 12);
    expect(h.waterplaneMoments.iyy).toBeCloseTo(iyy, 12);
    expect(h.waterplaneMoments.ixy).toBeCloseTo(A * xr * yr, 12);
    expect(h.bmt).toBeCloseTo(B ** 2 / (12 * T), 12);
    expect(h.bml).toBeCloseTo(L ** 2 / (12 * T), 12);
    const C = h.restoring;
    const expected = [
      [0, 0, 0, 0, 0, 0],
      [0, 0, 0, 0, 0, 0],
      [0, 0, rg * A, rg * -yr * A, -rg * -xr * A, 0],
      [0, 0, rg * -yr * A, rg * (ixx + V * (-T / 2 - zr)), -rg * A * xr * yr, -rg * V * (0 - xr)],
      [0, 0, -rg * -xr * A, -rg * A * xr * yr, rg * (iyy + V * (-T / 2 - zr)), -rg * V * (0 - yr)],
      [0, 0, 0, 0, 0, 0],
    ];
    for (let i = 0; i < 6; i++) for (let j = 0; j < 6; j++) expect(C[i]![j]).toBeCloseTo(expected[i]![j]!, 4);
  });

  it('free-floating box: C44 = ρ g ∇ GMt and C55 = ρ g ∇ GMl; C46 = C56 = 0 with G above B', () => {
    const L = 10, B = 4, T = 2, KG = 1.5;
    const mesh = boxMesh(L, B, T, 1);
    const V = L * B * T;
    const C = restoringMatrix(mesh, { centerOfGravity: [0, 0, KG - T] });
    const gmt = T / 2 + B ** 2 / (12 * T) - KG;
    const gml = T / 2 + L ** 2 / (12 * T) - KG;
    expect(C[3]![3]! / (rg * V * gmt)).toBeCloseTo(1, 12);
    expect(C[4]![4]! / (rg * V * gml)).toBeCloseTo(1, 12);
    expect(C[3]![5]).toBeCloseTo(0, 6);
    expect(C[4]![5]).toBeCloseTo(0, 6);
    // A centre of gravity 1 m forward of the centre of buoyancy: C46 = m g (x_G − x_B) (WAMIT .hst).
    const shifted = restoringMatrix(mesh, { centerOfGravity: [1, 0, KG - T], mass: rho * V });
    expect(shifted[3]![5]! / (rg * V)).toBeCloseTo(1, 12);
    expect(shifted[5]![3]).toBe(0);
  });

  it('truncated vertical cylinder converges to the circle (second order in the number of sides)', () => {
    const R = 5, T = 8;
    const errors = [16, 32, 64].map((n) => {
      const h = meshHydrostatics(cylinderMesh(R, T, n, 4, 3));
      expect(h.centerOfBuoyancy[2]).toBeCloseTo(-T / 2, 10);
      return [h.volume / (Math.PI * R * R * T) - 1, h.waterplaneArea / (Math.PI * R * R) - 1, h.waterplaneMoments.ixx / ((Math.PI * R ** 4) / 4) - 1];
    });
    // Inscribed polygons: every quantity below the circle's, the error falling by about 4 per halving.
    for (let q = 0; q < 3; q++) {
      expect(errors[0]![q]).toBeLessThan(0);
      expect(errors[1]![q]! / errors[0]![q]!).toBeGreaterThan(0.24);
      expect(errors[1]![q]! / errors[0]![q]!).toBeLessThan(0.26);
      expect(Math.abs(errors[2]![q]!)).toBeLessThan(0.005);
    }
  });

  it('half-submerged sphere: ∇ = 2πR³/3, z_B = −3R/8, A_wp = πR², I = πR⁴/4 within 1 %', () => {
    const R = 3;
    const h = meshHydrostatics(hemisphereMesh(R, 64, 24));
    expect(Math.abs(h.volume / ((2 * Math.PI * R ** 3) / 3) - 1)).toBeLessThan(0.01);
    expect(Math.abs(h.centerOfBuoyancy[2] / ((-3 * R) / 8) - 1)).toBeLessThan(0.01);
    expect(Math.abs(h.waterplaneArea / (Math.PI * R * R) - 1)).toBeLessThan(0.01);
    expect(Math.abs(h.waterplaneMoments.ixx / ((Math.PI * R ** 4) / 4) - 1)).toBeLessThan(0.01);
    expect(Math.abs(h.waterplaneMoments.iyy / ((Math.PI * R ** 4) / 4) - 1)).toBeLessThan(0.01);
    // With G at the centre the metacentre of a sphere is the centre: C44 = ρg(πR⁴/4 − ∇·3R/8) = 0 (1 % of ρg I).
    const C = restoringMatrix(hemisphereMesh(R, 64, 24), { centerOfGravity: [0, 0, 0] });
    expect(Math.abs(C[3]![3]!)).toBeLessThan(0.01 * rg * ((Math.PI * R ** 4) / 4));
    expect(Math.abs(C[4]![4]!)).toBeLessThan(0.01 * rg * ((Math.PI * R ** 4) / 4));
    expect(C[2]![2]! / (rg * Math.PI * R * R)).toBeCloseTo(h.waterplaneArea / (Math.PI * R * R), 12);
  });
});

describe('weightRestoring', () => {
  it('gives the weight terms alone, with the signs of WAMIT .hst', () => {
    const m = 2e6;
    const C = weightRestoring(m, [3, -1, 2], [1, 0.5, -1]);
    const expected = Array.from({ length: 6 }, () => new Array<number>(6).fill(0));
    expected[3]![3] = -m * g * (2 - -1);
    expected[4]![4] = -m * g * (2 - -1);
    expected[3]![5] = m * g * (3 - 1);
    expected[4]![5] = m * g * (-1 - 0.5);
    expect(C).toEqual(expected);
    // Full restoring = hydrostatic part + weight part.
    const mesh = boxMesh(6, 3, 2, 1);
    const hydro = meshHydrostatics(mesh, { rotationCenter: [1, 0.5, -1] }).restoring;
    const full = restoringMatrix(mesh, { rotationCenter: [1, 0.5, -1], mass: m, centerOfGravity: [3, -1, 2] });
    for (let i = 0; i < 6; i++) for (let j = 0; j < 6; j++) expect(full[i]![j]).toBeCloseTo(hydro[i]![j]! + C[i]![j]!, 6);
  });
  it('corrects a .hst written with the centre of gravity at the origin (OpenFAST decks), as CONVENTIONS.md says', () => {
    const mesh = boxMesh(8, 4, 2, 1);
    const m = 1025 * 64;
    const G = [0.3, 0, -0.4];
    const hstAtOrigin = restoringMatrix(mesh, { mass: m, centerOfGravity: [0, 0, 0] });
    const truth = restoringMatrix(mesh, { mass: m, centerOfGravity: G });
    const corrected = weightRestoring(m, G);
    for (let i = 0; i < 6; i++) for (let j = 0; j < 6; j++) expect(hstAtOrigin[i]![j]! + corrected[i]![j]!).toBeCloseTo(truth[i]![j]!, 6);
    // About another rotation centre r: C = C_hst + W(m, G, r) − W(m, 0, r).
    const r = [1, 0, -1];
    const hstR = restoringMatrix(mesh, { rotationCenter: r, mass: m, centerOfGravity: [0, 0, 0] });
    const truthR = restoringMatrix(mesh, { rotationCenter: r, mass: m, centerOfGravity: G });
    const plus = weightRestoring(m, G, r);
    const minus = weightRestoring(m, [0, 0, 0], r);
    for (let i = 0; i < 6; i++) for (let j = 0; j < 6; j++) expect(hstR[i]![j]! + plus[i]![j]! - minus[i]![j]!).toBeCloseTo(truthR[i]![j]!, 6);
  });
  it('rejects a bad mass or point', () => {
    expect(thrown(() => weightRestoring(-1, [0, 0, 0])).message).toBe('mass must be a finite number of kg ≥ 0, got -1.');
    expect(thrown(() => weightRestoring(1, [0, 0])).message).toBe('centerOfGravity must be three finite coordinates [x, y, z] in m, got [0,0].');
    const error = thrown(() => meshHydrostatics(boxMesh(1, 1, 1), { rho: 0 }), VesselHydroError);
    expect(error.code).toBe('mesh.invalid-option');
  });
});

interface CapytaineCase {
  name: string;
  vertices: number[][];
  faces: number[][];
  rotation_center: number[];
  center_of_mass: number[];
  mass: number;
  volume: number;
  center_of_buoyancy: number[];
  waterplane_area: number;
  waterplane_center: number[];
  hydrostatic_stiffness_centroid: number[][];
  hydrostatic_stiffness_gauss2: number[][];
}

describe('meshHydrostatics against Capytaine (tests/fixtures/bem/hydrostatics.json)', () => {
  const data = JSON.parse(readFileSync(new URL('../fixtures/bem/hydrostatics.json', import.meta.url), 'utf8')) as { rho: number; g: number; cases: CapytaineCase[] };
  it('has the reference cases', () => {
    expect(data.cases.length).toBeGreaterThanOrEqual(4);
  });
  for (const c of data.cases) {
    it(`${c.name}: volume, centre of buoyancy, waterplane and the restoring matrix within 1 %`, () => {
      const mesh = createPanelMesh(Float64Array.from(c.vertices.flat()), Uint32Array.from(c.faces.flat()), c.name);
      validatePanelMesh(mesh);
      const h = meshHydrostatics(mesh, { rotationCenter: c.rotation_center, rho: data.rho, g: data.g });
      const size = Math.cbrt(c.volume);
      // Flat panels: both codes integrate exactly. The hull mesh has non-planar quadrilaterals (bilinear patches of
      // the offsets surface), which vessel-hydro splits into two triangles and Capytaine integrates as one flat
      // panel: within 1 % there.
      const tight = c.name.includes('meshFromHull') ? 0.01 : 1e-6;
      expect(Math.abs(h.volume / c.volume - 1)).toBeLessThan(tight);
      for (let k = 0; k < 3; k++) expect(Math.abs(h.centerOfBuoyancy[k]! - c.center_of_buoyancy[k]!) / size).toBeLessThan(tight);
      expect(Math.abs(h.waterplaneArea / c.waterplane_area - 1)).toBeLessThan(tight);
      for (let k = 0; k < 2; k++) expect(Math.abs(h.waterplaneCenter[k]! - c.waterplane_center[k]!) / size).toBeLessThan(tight);
      const C = restoringMatrix(mesh, { rotationCenter: c.rotation_center, centerOfGravity: c.center_of_mass, mass: c.mass, rho: data.rho, g: data.g });
      // Capytaine's Gauss–Legendre 2 quadrature is exact for the waterplane integrands on these flat panels.
      expect(relativeMatrixError(C, c.hydrostatic_stiffness_gauss2)).toBeLessThan(tight);
      // Its default one-point rule misses each panel's own second moment of area: within 1 % on the fine analytic
      // meshes, 2.4 % on the 2 m hull mesh (its 18 m breadth in 9 bottom panels).
      expect(relativeMatrixError(C, c.hydrostatic_stiffness_centroid)).toBeLessThan(c.name.includes('meshFromHull') ? 0.03 : 0.01);
    });
  }
});

/** Wigley hull y = ±(B/2)(1 − (2x/L)²)(1 − (z/T)²), nx × nz panels per side: warped quads, symmetric about x = 0 and y = 0. */
function wigleyMesh(L: number, B: number, T: number, nx: number, nz: number): PanelMesh {
  const side = (sign: number) => ({
    ni: nx,
    nj: nz,
    at: (i: number, j: number): [number, number, number] => {
      const x = -L / 2 + (L * i) / nx;
      const z = -T + (T * j) / nz;
      return [x, sign * (B / 2) * (1 - (2 * x / L) ** 2) * (1 - (z / T) ** 2), z];
    },
  });
  return gridMesh([side(1), side(-1)], [0, 0, -T / 2], 'wigley');
}

describe('meshHydrostatics of warped quads: no triangulation diagonal (issue 24)', () => {
  const L = 100, B = 10, T = 6.25;

  it('a Wigley hull symmetric about x = 0 and y = 0: x_B = y_B = 0, C45 = C46 = C56 = 0 to round-off', () => {
    const mesh = wigleyMesh(L, B, T, 20, 8);
    const h = meshHydrostatics(mesh);
    expect(Math.abs(h.centerOfBuoyancy[0])).toBeLessThan(1e-12 * L);
    expect(Math.abs(h.centerOfBuoyancy[1])).toBeLessThan(1e-12 * B);
    const scale = rg * h.volume * L;
    expect(Math.abs(h.restoring[3]![4]!) / scale).toBeLessThan(1e-12);
    expect(Math.abs(h.restoring[3]![5]!) / scale).toBeLessThan(1e-12);
    expect(Math.abs(h.restoring[4]![5]!) / scale).toBeLessThan(1e-12);
    expect(Math.abs(h.waterplaneCenter[0])).toBeLessThan(1e-12 * L);
  });

  it('the same panels listed from another corner, or mirrored with their order reversed, give the same integrals', () => {
    const mesh = wigleyMesh(L, B, T, 12, 5);
    const h = meshHydrostatics(mesh);
    const rotated = new Uint32Array(mesh.panels.length);
    for (let p = 0; p < mesh.panelCount; p++) {
      const ids = Array.from(mesh.panels.subarray(4 * p, 4 * p + 4));
      rotated.set(ids[3] === ids[2] ? [ids[1]!, ids[2]!, ids[0]!, ids[0]!] : [ids[1]!, ids[2]!, ids[3]!, ids[0]!], 4 * p);
    }
    const r = meshHydrostatics(createPanelMesh(mesh.vertices.slice(), rotated));
    expect(Math.abs(r.volume / h.volume - 1)).toBeLessThan(1e-13);
    for (let k = 0; k < 3; k++) expect(Math.abs(r.centerOfBuoyancy[k]! - h.centerOfBuoyancy[k]!)).toBeLessThan(1e-12 * L);
    expect(Math.abs(r.waterplaneMoments.iyy / h.waterplaneMoments.iyy - 1)).toBeLessThan(1e-13);
    // Mirrored in x = 0 (x → −x, order reversed to keep the normals out): x_B changes sign, the rest is equal.
    const mirrored = mesh.vertices.slice();
    for (let k = 0; k < mesh.vertexCount; k++) mirrored[3 * k] = -mirrored[3 * k]!;
    const reversed = new Uint32Array(mesh.panels.length);
    for (let p = 0; p < mesh.panelCount; p++) {
      const [a, b, c, d] = Array.from(mesh.panels.subarray(4 * p, 4 * p + 4));
      reversed.set(d === c ? [a!, c!, b!, b!] : [a!, d!, c!, b!], 4 * p);
    }
    const m = meshHydrostatics(createPanelMesh(mirrored, reversed));
    expect(Math.abs(m.volume / h.volume - 1)).toBeLessThan(1e-13);
    expect(Math.abs(m.centerOfBuoyancy[2] - h.centerOfBuoyancy[2])).toBeLessThan(1e-12 * T);
  });

  it('converges to the analytic Wigley hull: V = (4/9) L B T, z_B = −3T/8', () => {
    const errors = [8, 16, 32].map((n) => {
      const h = meshHydrostatics(wigleyMesh(L, B, T, 2 * n, n));
      return Math.abs(h.volume / ((4 / 9) * L * B * T) - 1) + Math.abs(h.centerOfBuoyancy[2] / (-3 * T / 8) - 1);
    });
    expect(errors[1]!).toBeLessThan(errors[0]! / 3);
    expect(errors[2]!).toBeLessThan(errors[1]! / 3);
    expect(errors[2]!).toBeLessThan(2e-3);
  });
});
