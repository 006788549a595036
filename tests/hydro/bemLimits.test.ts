/**
 * The ω = 0 and ω = ∞ added mass of solveBem (`frequencyLimits: true`, src/hydro/bem/limits.ts) against Capytaine
 * on the same panels (tests/fixtures/bem/limits.json, tools/capytaine/limits.py), against the closed forms of the
 * floating hemisphere (A₁₁(0) = A₃₃(∞) = ½ρ·(2/3)πa³: at those limits the hemisphere and its image are a whole sphere
 * in unbounded fluid, ½ρV_sphere, half of it on the wetted half) and the deeply submerged sphere (½ρV), and the
 * invariance A(ω) → A(∞) as ω grows, A(ω) → A(0) as ω → 0; the limits go through writeWamit / readWamit as the
 * PER = −1 and PER = 0 rows, and CumminsModel takes A∞ from them.
 */
import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { CumminsModel, readWamit, rigidBodyMassMatrix, solveBem, writeWamit } from '../../src/index.js';
import { addedMassLimits } from '../../src/hydro/bem/limits.js';
import { createPanelMesh, type PanelMesh } from '../../src/hydro/mesh/panelMesh.js';
import { gridMesh, hemisphereMesh } from '../helpers/meshes.js';

interface LimitCase {
  vertices: number[][];
  panels: number[][];
  rotation_center: [number, number, number];
  depth: number | null;
  added_mass_zero: number[][] | null;
  added_mass_infinite: number[][] | null;
}
const reference = JSON.parse(readFileSync(new URL('../fixtures/bem/limits.json', import.meta.url), 'utf8')) as { rho: number; cases: Record<string, LimitCase> };
const RHO = 1025;

function meshOf(c: LimitCase, name: string): PanelMesh {
  return createPanelMesh(Float64Array.from(c.vertices.flat()), Uint32Array.from(c.panels.flat()), name);
}

/**
 * Largest |A_ij − R_ij| / √(s_i s_j), s_i = |R_ii| floored at 1 % of the largest diagonal entry of its kind (translation or
 * rotation: the yaw of an axisymmetric body has no added mass).
 */
function worstError(ours: ArrayLike<number>, ref: number[][]): number {
  const floor = (k: number): number => Math.max(Math.abs(ref[k]![k]!), 1e-2 * Math.max(...[0, 1, 2].map((m) => Math.abs(ref[m + (k < 3 ? 0 : 3)]![m + (k < 3 ? 0 : 3)]!))));
  let worst = 0;
  for (let i = 0; i < 6; i++) for (let j = 0; j < 6; j++) worst = Math.max(worst, Math.abs(ours[i * 6 + j]! - ref[i]![j]!) / Math.sqrt(floor(i) * floor(j)));
  return worst;
}

/** A closed sphere of radius 1 m centred at depth `depth` (normals out of the sphere). */
function sphere(depth: number, nTheta: number, nPhi: number): PanelMesh {
  return gridMesh([{ ni: nTheta, nj: nPhi, at: (i, j) => {
    const theta = (2 * Math.PI * i) / nTheta, phi = (Math.PI * j) / nPhi;
    return [Math.sin(phi) * Math.cos(theta), Math.sin(phi) * Math.sin(theta), -depth - Math.cos(phi)];
  } }], [0, 0, -depth], 'sphere');
}

describe('solveBem frequency limits', () => {
  it('match Capytaine on the same panels: hemisphere, box, cylinder, submerged sphere (deep water, both limits) within 0.1 %', () => {
    expect(reference.rho).toBe(RHO);
    for (const name of ['hemisphere', 'box', 'cylinder', 'sphere_submerged']) {
      const c = reference.cases[name]!;
      const limits = addedMassLimits([{ mesh: meshOf(c, name), rotationCenter: c.rotation_center }], RHO);
      expect(worstError(limits.zero!, c.added_mass_zero!), `${name} ω = 0`).toBeLessThan(1e-3);
      expect(worstError(limits.infinite, c.added_mass_infinite!), `${name} ω = ∞`).toBeLessThan(1e-3);
    }
  });

  it('at finite depth give A(∞) (seabed images) within 1 % of Capytaine, and no A(0)', () => {
    const c = reference.cases['cylinder_depth']!;
    const limits = addedMassLimits([{ mesh: meshOf(c, 'cylinder'), rotationCenter: c.rotation_center }], RHO, c.depth!);
    expect(limits.zero).toBeNull();
    expect(worstError(limits.infinite, c.added_mass_infinite!)).toBeLessThan(0.01);
    // and the seabed matters: the deep-water A33(∞) of the same cylinder is more than 10 % lower
    const deep = reference.cases['cylinder']!.added_mass_infinite!;
    expect(limits.infinite[14]! / deep[2]![2]!).toBeGreaterThan(1.1);
    // the lattice of seabed images tends to the deep-water result as the depth grows
    const far = addedMassLimits([{ mesh: meshOf(c, 'cylinder'), rotationCenter: c.rotation_center }], RHO, 200);
    expect(worstError(far.infinite, deep)).toBeLessThan(2e-3);
  });

  it('tend to the closed forms with finer panels: floating hemisphere A11(0) = A33(∞) = ½ρ(2/3)πa³, deep sphere A = ½ρV', () => {
    const half = 0.5 * RHO * (2 / 3) * Math.PI; // a = 1 m
    const errors = [[24, 8], [48, 16]].map(([nt, np]) => {
      const l = addedMassLimits([{ mesh: hemisphereMesh(1, nt!, np!), rotationCenter: [0, 0, 0] }], RHO);
      return [l.zero![0]! / half - 1, l.infinite[14]! / half - 1];
    });
    for (let k = 0; k < 2; k++) {
      expect(errors[1]![k]!).toBeGreaterThan(0); // polyhedral panels over-estimate (as Capytaine on the same panels)
      expect(errors[1]![k]!).toBeLessThan(0.75 * errors[0]![k]!); // halving the panel size cuts the error by a quarter or more
      expect(errors[1]![k]!).toBeLessThan(0.035);
    }
    // a unit sphere 10 m down: the free surface's image changes ½ρV by (3/8)(a/2d)³·… < 0.01 %; both limits alike
    const deep = addedMassLimits([{ mesh: sphere(10, 32, 16), rotationCenter: [0, 0, -10] }], RHO);
    const sphereHalf = 0.5 * RHO * (4 / 3) * Math.PI;
    for (const a of [deep.zero!, deep.infinite]) for (const d of [0, 7, 14]) expect(Math.abs(a[d]! / sphereHalf - 1)).toBeLessThan(0.06);
    expect(Math.abs(deep.zero![14]! - deep.infinite[14]!) / sphereHalf).toBeLessThan(1e-3);
  });

  it('are where A(ω) goes: short periods approach A(∞), long periods A(0), monotonically', () => {
    const mesh = hemisphereMesh(1, 24, 8);
    const db = solveBem([{ mesh, rotationCenter: [0, 0, 0] }], { periods: [0.25, 0.4, 0.6, 30, 60, 120], headings: [], frequencyLimits: true });
    const inf = db.addedMassInfiniteFrequency!;
    const zero = db.addedMassZeroFrequency!;
    for (const [i, j] of [[0, 0], [2, 2], [4, 4]] as const) {
      const gapShort = [0, 1, 2].map((ip) => Math.abs(db.addedMass(ip)[i]![j]! - inf[i]![j]!));
      const gapLong = [5, 4, 3].map((ip) => Math.abs(db.addedMass(ip)[i]![j]! - zero[i]![j]!));
      expect(gapShort[0]!).toBeLessThan(gapShort[1]!);
      expect(gapShort[1]!).toBeLessThan(gapShort[2]!);
      expect(gapLong[0]!).toBeLessThan(gapLong[1]!);
      expect(gapLong[1]!).toBeLessThan(gapLong[2]!);
      expect(gapShort[0]! / inf[i]![i]!).toBeLessThan(0.04);
      expect(gapLong[0]! / zero[i]![i]!).toBeLessThan(0.01);
    }
  });

  it('go through writeWamit / readWamit as the PER = −1 (ω = 0) and PER = 0 (ω = ∞) rows, Ā only', () => {
    const mesh = hemisphereMesh(1, 16, 6);
    const db = solveBem([{ mesh, rotationCenter: [0, 0, 0] }], { periods: [2, 4], headings: [0], frequencyLimits: true });
    const files = writeWamit(db);
    const rows = files['1'].trim().split('\n').map((l) => l.trim().split(/\s+/).map(Number));
    expect(rows.filter((r) => r[0] === -1 && r.length === 4)).toHaveLength(36);
    expect(rows.filter((r) => r[0] === 0 && r.length === 4)).toHaveLength(36);
    const back = readWamit({ '1': files['1'], '3': files['3'], hst: files.hst });
    const scale = db.addedMassInfiniteFrequency![2]![2]!;
    for (let i = 0; i < 6; i++) {
      for (let j = 0; j < 6; j++) {
        expect(Math.abs(back.addedMassZeroFrequency![i]![j]! - db.addedMassZeroFrequency![i]![j]!)).toBeLessThan(1e-6 * scale);
        expect(Math.abs(back.addedMassInfiniteFrequency![i]![j]! - db.addedMassInfiniteFrequency![i]![j]!)).toBeLessThan(1e-6 * scale);
      }
    }
    // without the option the database has no limits (and the files no such rows)
    const plain = solveBem([{ mesh, rotationCenter: [0, 0, 0] }], { periods: [2, 4], headings: [0] });
    expect(plain.addedMassInfiniteFrequency).toBeNull();
    expect(writeWamit(plain)['1'].split('\n').filter((l) => /^\s*-1\.0+E\+00\s/.test(l) || /^\s*0\.0+E\+00\s/.test(l))).toHaveLength(0);
  });

  it('give CumminsModel its A∞ (the database row, not Ogilvie\'s estimate)', () => {
    const mesh = hemisphereMesh(1, 16, 6);
    const periods = Array.from({ length: 24 }, (_, i) => 0.5 * 1.17 ** i);
    const db = solveBem([{ mesh, rotationCenter: [0, 0, 0], mass: RHO * (2 / 3) * Math.PI, centerOfGravity: [0, 0, -0.2] }], { periods, headings: [0], frequencyLimits: true });
    const mass = rigidBodyMassMatrix({ mass: RHO * (2 / 3) * Math.PI, cog: [0, 0, -0.2], radiiOfGyration: [0.5, 0.5, 0.5] });
    const model = new CumminsModel({ database: db, mass, memory: 'convolution' });
    expect(model.kernels!.addedMassInfinitySource).toBe('database');
    expect(Array.from(model.kernels!.addedMassInfinity)).toEqual(Array.from(db.addedMassInfiniteFrequencyFlat!));
  });
});
