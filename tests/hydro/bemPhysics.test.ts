/**
 * solveBem against closed forms and identities: a deeply submerged sphere (A = ½ρ(4/3)πa³), a floating hemisphere
 * in surge at the low-frequency limit (rigid-lid double body: A11 = ½ ρ (2/3)πa³), the Haskind–Newman relation
 * between damping and exciting force (axisymmetric body: B33 = kω|X3|²/(2ρg²), B11 = kω|X1(0)|²/(4ρg²)),
 * reciprocity A_ij = A_ji, B_ij = B_ji, B positive semidefinite, restoring of a box against its closed form, and
 * convergence of the cylinder coefficients under 2× refinement twice.
 */
import { describe, expect, it } from 'vitest';
import { dampingNearAndFar } from '../../src/hydro/bem/farFieldDamping.js';
import { usesMirrorSymmetry } from '../../src/hydro/bem/panels.js';
import { solveBem, type BemBody } from '../../src/hydro/bem/solver.js';
import { createPanelMesh, type PanelMesh } from '../../src/hydro/mesh/panelMesh.js';
import { loadCase, caseBodies } from './bemHelpers.js';
import { readFileSync } from 'node:fs';
import { resolve } from 'node:path';
import { meshFromHull, parseShipSpec, Ship, type HydroDatabase } from '../../src/index.js';

const RHO = 1025;
const G = 9.81;

/**
 * Cubed-sphere mesh of radius a centred at (0, 0, zc): each cube face cut n×n and projected on the sphere (good panel
 * shapes, unlike a latitude–longitude mesh); `lowerHalf` keeps only z ≤ zc (a hemisphere cut at the equator).
 */
function sphereMesh(a: number, zc: number, n: number, lowerHalf = false): PanelMesh {
  const vertices: number[] = [];
  const panels: number[] = [];
  const faces: [number[], number[], number[]][] = [
    [[1, 0, 0], [0, 1, 0], [0, 0, 1]], [[-1, 0, 0], [0, 0, 1], [0, 1, 0]],
    [[0, 1, 0], [0, 0, 1], [1, 0, 0]], [[0, -1, 0], [1, 0, 0], [0, 0, 1]],
    [[0, 0, 1], [1, 0, 0], [0, 1, 0]], [[0, 0, -1], [0, 1, 0], [1, 0, 0]],
  ];
  const point = (f: [number[], number[], number[]], u: number, v: number): number[] => {
    const p = [0, 1, 2].map((k) => f[0][k]! + u * f[1][k]! + v * f[2][k]!);
    const r = Math.hypot(p[0]!, p[1]!, p[2]!);
    return [(a * p[0]!) / r, (a * p[1]!) / r, zc + (a * p[2]!) / r];
  };
  for (const f of faces) {
    for (let i = 0; i < n; i++) {
      for (let j = 0; j < n; j++) {
        const u0 = -1 + (2 * i) / n, u1 = -1 + (2 * (i + 1)) / n, v0 = -1 + (2 * j) / n, v1 = -1 + (2 * (j + 1)) / n;
        const q = [point(f, u0, v0), point(f, u1, v0), point(f, u1, v1), point(f, u0, v1)];
        const cz = (q[0]![2]! + q[1]![2]! + q[2]![2]! + q[3]![2]!) / 4;
        if (lowerHalf && cz > zc) continue;
        // orient outwards: (q2 − q0) × (q3 − q1) along the radius
        const d1 = [0, 1, 2].map((k) => q[2]![k]! - q[0]![k]!), d2 = [0, 1, 2].map((k) => q[3]![k]! - q[1]![k]!);
        const nrm = [d1[1]! * d2[2]! - d1[2]! * d2[1]!, d1[2]! * d2[0]! - d1[0]! * d2[2]!, d1[0]! * d2[1]! - d1[1]! * d2[0]!];
        const c = [0, 1, 2].map((k) => (q[0]![k]! + q[1]![k]! + q[2]![k]! + q[3]![k]!) / 4 - (k === 2 ? zc : 0));
        if (nrm[0]! * c[0]! + nrm[1]! * c[1]! + nrm[2]! * c[2]! < 0) q.reverse();
        const base = vertices.length / 3;
        for (const p of q) vertices.push(p[0]!, p[1]!, Math.min(p[2]!, lowerHalf ? zc : Infinity));
        panels.push(base, base + 1, base + 2, base + 3);
      }
    }
  }
  return createPanelMesh(Float64Array.from(vertices), Uint32Array.from(panels), lowerHalf ? 'hemisphere' : 'sphere');
}

function volume(mesh: PanelMesh): number {
  let v = 0;
  for (let p = 0; p < mesh.panelCount; p++) v += mesh.centroids[3 * p + 2]! * mesh.normals[3 * p + 2]! * mesh.areas[p]!;
  return v;
}

/** The mesh with every vertex at y > 0.1 m moved by 1e-5 m: above the mirror-detection tolerance, far below any effect on the answer. */
function unmirrored(mesh: PanelMesh, name: string): PanelMesh {
  const v = Float64Array.from(mesh.vertices);
  for (let i = 0; i < mesh.vertexCount; i++) if (v[3 * i + 1]! > 0.1) v[3 * i + 1] = v[3 * i + 1]! + 1e-5;
  return createPanelMesh(v, mesh.panels, name);
}

/** The symmetric-split solve equals the full one: A, B within 1e-3 of the larger diagonal, X within 1e-3 of its peak (one period, two headings). */
function expectSameAnswers(sym: HydroDatabase, full: HydroDatabase): void {
  const A = sym.addedMass(0), Af = full.addedMass(0), B = sym.damping(0), Bf = full.damping(0);
  for (let i = 0; i < 6; i++) {
    for (let j = 0; j < 6; j++) {
      const sA = Math.max(Math.abs(A[i]![i]!), Math.abs(A[j]![j]!));
      const sB = Math.max(Math.abs(B[i]![i]!), Math.abs(B[j]![j]!));
      expect(Math.abs(A[i]![j]! - Af[i]![j]!) / sA).toBeLessThan(1e-3);
      expect(Math.abs(B[i]![j]! - Bf[i]![j]!) / sB).toBeLessThan(1e-3);
    }
  }
  for (let ih = 0; ih < 2; ih++) {
    const X = sym.excitation(0, ih), Xf = full.excitation(0, ih);
    const peak = Math.max(...X.map((x) => Math.hypot(x.re, x.im)));
    for (let i = 0; i < 6; i++) expect(Math.hypot(X[i]!.re - Xf[i]!.re, X[i]!.im - Xf[i]!.im) / peak).toBeLessThan(1e-3);
  }
}

describe('solveBem: closed forms', () => {
  it('deeply submerged sphere: surge and heave added mass ½ρV at low and high frequency, little damping', () => {
    const mesh = sphereMesh(1, -8, 8);
    const v = (4 / 3) * Math.PI;
    expect(Math.abs(volume(mesh) - v) / v).toBeLessThan(0.05);
    const db = solveBem([{ mesh, rotationCenter: [0, 0, -8] }], { periods: [40, 1.2], headings: [], irregularFrequencyRemoval: false });
    // constant panels converge like the panel size: Capytaine's own sphere meshes give 1.6 % (100 panels) and 2.5 %
    // (400 panels) on this case; 384 cubed-sphere panels here, 5 %
    const half = 0.5 * RHO * v;
    for (let ip = 0; ip < 2; ip++) {
      const A = db.addedMass(ip);
      expect(Math.abs(A[0]![0]! - half) / half, `A11 at T = ${db.periods[ip]}`).toBeLessThan(0.05);
      expect(Math.abs(A[2]![2]! - half) / half, `A33 at T = ${db.periods[ip]}`).toBeLessThan(0.05);
      const B = db.damping(ip);
      expect(B[2]![2]! / (db.omegas[ip]! * half)).toBeLessThan(0.01);
    }
  });

  it('floating hemisphere, surge at the low-frequency limit: A11 → ½ρ(2/3)πa³ (rigid-lid double body)', () => {
    const mesh = sphereMesh(1, 0, 8, true);
    const db = solveBem([{ mesh, rotationCenter: [0, 0, 0] }], { periods: [200], headings: [0], irregularFrequencyRemoval: false });
    expect(Math.abs(volume(mesh) - (2 / 3) * Math.PI) / ((2 / 3) * Math.PI)).toBeLessThan(0.05);
    const expected = 0.5 * RHO * ((2 / 3) * Math.PI);
    expect(Math.abs(db.addedMass(0)[0]![0]! - expected) / expected).toBeLessThan(0.05); // O(panel size), as the sphere above
  });

  it('Haskind–Newman: the damping of the cylinder equals the far-field energy of its exciting force', () => {
    const c = loadCase('cylinder_refine1');
    const db = solveBem(caseBodies(c, false), { periods: [3, 4, 8], headings: [0], irregularFrequencyRemoval: false });
    let peak33 = 0, peak11 = 0;
    for (let ip = 0; ip < db.periods.length; ip++) {
      peak33 = Math.max(peak33, db.damping(ip)[2]![2]!);
      peak11 = Math.max(peak11, db.damping(ip)[0]![0]!);
    }
    for (let ip = 0; ip < db.periods.length; ip++) {
      const w = db.omegas[ip]!;
      const k = (w * w) / G;
      const X = db.excitation(ip, 0);
      const B = db.damping(ip);
      const b33 = (k * w * (X[2]!.re ** 2 + X[2]!.im ** 2)) / (2 * RHO * G * G);
      const b11 = (k * w * (X[0]!.re ** 2 + X[0]!.im ** 2)) / (4 * RHO * G * G);
      // relative to the largest damping of the range (heave damping is small at the shortest period)
      // a discrete identity on 240 panels: 5 %
      expect(Math.abs(B[2]![2]! - b33) / peak33, `heave at T = ${db.periods[ip]}`).toBeLessThan(0.05);
      expect(Math.abs(B[0]![0]! - b11) / peak11, `surge at T = ${db.periods[ip]}`).toBeLessThan(0.05);
    }
  });

  it('reciprocity A_ij = A_ji, B_ij = B_ji and B ≥ 0 for two boxes side by side (12 DOF)', () => {
    const c = loadCase('boxes');
    const db = solveBem(caseBodies(c), { periods: [4.5, 9], headings: [], rho: RHO, g: G });
    for (let ip = 0; ip < 2; ip++) {
      const A = db.addedMass(ip);
      const B = db.damping(ip);
      const n = db.dofCount;
      for (let i = 0; i < n; i++) {
        expect(B[i]![i]!).toBeGreaterThan(0);
        for (let j = 0; j < n; j++) {
          const sA = Math.max(Math.abs(A[i]![i]!), Math.abs(A[j]![j]!));
          const sB = Math.max(Math.abs(B[i]![i]!), Math.abs(B[j]![j]!));
          expect(Math.abs(A[i]![j]! - A[j]![i]!) / sA, `A ${i},${j}`).toBeLessThan(0.03);
          expect(Math.abs(B[i]![j]! - B[j]![i]!) / sB, `B ${i},${j}`).toBeLessThan(0.03);
          // 2×2 principal minors of a positive semidefinite matrix are ≥ 0
          const bij = 0.5 * (B[i]![j]! + B[j]![i]!);
          expect(bij * bij).toBeLessThanOrEqual(B[i]![i]! * B[j]![j]! * 1.02 + 1e-9 * sB * sB);
        }
      }
    }
  });

  it('restoring of a box about its waterplane centre: the closed form, weight terms included (1 %)', () => {
    const c = loadCase('boxes');
    const body = caseBodies(c)[0]!;
    const L = 12, B = 4, T = 2, zg = -0.5;
    const m = RHO * L * B * T;
    const db = solveBem([{ ...body, mass: m, centerOfGravity: [0, -4, zg] }], { periods: [6], headings: [] });
    const C = db.restoring;
    const V = L * B * T;
    const expect33 = RHO * G * L * B;
    const expect44 = RHO * G * ((L * B ** 3) / 12 + V * (-T / 2)) - m * G * zg;
    const expect55 = RHO * G * ((B * L ** 3) / 12 + V * (-T / 2)) - m * G * zg;
    expect(Math.abs(C[2]![2]! - expect33) / expect33).toBeLessThan(0.01);
    expect(Math.abs(C[3]![3]! - expect44) / expect44).toBeLessThan(0.01);
    expect(Math.abs(C[4]![4]! - expect55) / expect55).toBeLessThan(0.01);
    expect(Math.abs(C[2]![3]!) + Math.abs(C[2]![4]!)).toBeLessThan(1e-6 * expect33);
  });

  it('restoring with the centre of gravity off the rotation centre: C46 = −ρgV x_B + m g x_G, C56 = −ρgV y_B + m g y_G', () => {
    const c = loadCase('boxes');
    const body: BemBody = { ...caseBodies(c)[0]!, rotationCenter: [1, -3, 0], mass: 1e5, centerOfGravity: [0.5, -4.2, -0.4] };
    const db = solveBem([body], { periods: [6], headings: [] });
    const V = 96;
    expect(db.restoring[3]![5]!).toBeCloseTo(-RHO * G * V * (0 - 1) + 1e5 * G * (0.5 - 1), 3);
    expect(db.restoring[4]![5]!).toBeCloseTo(-RHO * G * V * (-4 + 3) + 1e5 * G * (-4.2 + 3), 3);
  });
});

describe('solveBem: convergence', () => {
  it('cylinder refined 2× twice (60, 240, 960 panels): coefficients change monotonically, and as Capytaine does on the same meshes', () => {
    const values: number[][] = [];
    for (let level = 0; level < 3; level++) {
      const c = loadCase(`cylinder_refine${level}`);
      const db = solveBem(caseBodies(c, false), { periods: [4], headings: [0], irregularFrequencyRemoval: false });
      const A = db.addedMass(0), B = db.damping(0), X = db.excitation(0, 0);
      values.push([A[0]![0]!, A[2]![2]!, B[0]![0]!, B[2]![2]!, Math.hypot(X[0]!.re, X[0]!.im), Math.hypot(X[2]!.re, X[2]!.im)]);
      const ref = c.noLid;
      const expected = [ref.addedMass[0]![0]![0]!, ref.addedMass[0]![2]![2]!, ref.damping[0]![0]![0]!, ref.damping[0]![2]![2]!];
      expected.forEach((e, q) => expect(Math.abs(values[level]![q]! - e) / Math.abs(e), `level ${level} quantity ${q}`).toBeLessThan(0.01));
    }
    for (let q = 0; q < values[0]!.length; q++) {
      const d1 = values[1]![q]! - values[0]![q]!;
      const d2 = values[2]![q]! - values[1]![q]!;
      expect(Math.sign(d1), `quantity ${q} moves the same way`).toBe(Math.sign(d2));
      // added masses, heave damping and heave force contract; surge damping and surge force change by similar or
      // larger steps between 240 and 960 panels on these meshes (in Capytaine as here, checked above)
      if (q === 0 || q === 1 || q === 3 || q === 5) expect(Math.abs(d2), `quantity ${q} converges`).toBeLessThan(Math.abs(d1));
    }
  }, 120000);
});

describe('solveBem: y = 0 symmetry', () => {
  it('a mesh symmetric about y = 0 is solved as two half systems with the same answer as the full system', () => {
    const c = loadCase('wigley');
    const bodies = caseBodies(c);
    // break the mirror symmetry by 1e-5 m (above the detection tolerance, far below any effect on the answer)
    const broken = [{ ...bodies[0]!, mesh: unmirrored(bodies[0]!.mesh, 'wigley, not symmetric') }];
    expect(usesMirrorSymmetry(bodies)).toBe(true);
    expect(usesMirrorSymmetry(broken)).toBe(false);
    expect(usesMirrorSymmetry(caseBodies(loadCase('boxes')))).toBe(true); // the two boxes mirror each other
    const options = { periods: [3.5], headings: [Math.PI, (3 * Math.PI) / 4] };
    const sym = solveBem(bodies, options);
    const full = solveBem(broken, options);
    expectSameAnswers(sym, full);
  });
});

describe('solveBem: symmetry with panels on the centreplane', () => {
  it('a meshFromHull hull (keel panels across y = 0, lid cells on it) is solved as two half systems with the same answer as the full system', () => {
    const ship = new Ship(parseShipSpec(JSON.parse(readFileSync(resolve(import.meta.dirname, '../../specs/barge.json'), 'utf8')), { fileName: 'barge.json' }));
    const mesh = meshFromHull(ship, { draft: ship.floatingCondition().draft, panelSize: 8, name: 'barge' });
    let onPlane = 0;
    for (let p = 0; p < mesh.panelCount; p++) if (Math.abs(mesh.centroids[3 * p + 1]!) < 1e-9) onPlane++;
    expect(onPlane).toBeGreaterThan(0);
    const bodies: BemBody[] = [{ mesh, rotationCenter: [0, 0, 0] }];
    const broken: BemBody[] = [{ mesh: unmirrored(mesh, 'barge, not symmetric'), rotationCenter: [0, 0, 0] }];
    expect(usesMirrorSymmetry(bodies)).toBe(true);
    expect(usesMirrorSymmetry(bodies, false)).toBe(true);
    expect(usesMirrorSymmetry(broken)).toBe(false);
    const options = { periods: [6], headings: [Math.PI, (3 * Math.PI) / 4] };
    const sym = solveBem(bodies, options);
    const full = solveBem(broken, options);
    expectSameAnswers(sym, full);
  });
});

describe('solveBem: far-field damping', () => {
  it('the damping from the radiated wave energy (Kochin functions) equals the near-field damping as the mesh is refined', () => {
    const gaps: number[][] = [];
    for (const level of [1, 2]) {
      const c = loadCase(`cylinder_refine${level}`);
      const { near, far } = dampingNearAndFar(caseBodies(c, false), 4, { irregularFrequencyRemoval: false });
      gaps.push([0, 2, 4].map((i) => Math.abs(far[i]! - near[i]!) / near[i]!));
    }
    for (let q = 0; q < 3; q++) {
      expect(gaps[1]![q]!, `DOF ${[0, 2, 4][q]} at 960 panels`).toBeLessThan(0.06);
      expect(gaps[1]![q]!, `DOF ${[0, 2, 4][q]} closes with refinement`).toBeLessThan(gaps[0]![q]!);
    }
  }, 120000);
});
