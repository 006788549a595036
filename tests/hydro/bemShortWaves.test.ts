/**
 * Short waves on coarse panels (issue 24 "the interior lid breaks the solve at short waves", issue 25 "Mesh
 * resolution"): HAMS's certification cylinder (radius 1 m, draft 0.5 m, 0.2 m panels, its own waterplane lid;
 * tests/fixtures/external/hams-cylinder/, Apache-2.0) in deep water at T = 0.709 s and 0.580 s (kR = 8 and 12,
 * 2.7 and 1.9 panels per wavelength). The lid's rows went wrong first: its panels lie in z ≈ 0, where the wave part
 * of the Green function is largest, and its one-point (centroid) rule cannot follow J0(kR), Y0(kR) turning through
 * k × 2 × radius ≈ 2–3.5 rad across a panel: B33 = +423 / −422 with the lid against 0.4 / −7.5 without. With 4×4
 * Gauss points wherever k × panel radius > 1 near the free surface (influence.ts), the lid's answer stays next to
 * the hull's; and the mesh gets the `bem.coarse-mesh` warning naming its panels per wavelength, and any negative
 * diagonal damping its `bem.negative-damping` warning: nothing negative is returned silently.
 */
import { describe, expect, it } from 'vitest';
import { readFileSync } from 'node:fs';
import { resolve } from 'node:path';
import { createPanelMesh, meshFromHull, parseShipSpec, Ship, solveBem, type HydroWarning, type PanelMesh } from '../../src/index.js';
import { NEGATIVE_DAMPING_TOLERANCE, PANELS_PER_WAVELENGTH } from '../../src/hydro/bem/diagnostics.js';
import { caseBodies, loadCase } from './bemHelpers.js';

const root = resolve(import.meta.dirname, '../..');

/** A HAMS `.pnl` mesh (nodes `id x y z`, panels `id n v1 … vn`, 1-based). */
function readPnl(name: string): PanelMesh {
  const lines = readFileSync(resolve(root, 'tests/fixtures/external/hams-cylinder', name), 'utf8').split('\n');
  const header = lines.findIndex((l) => l.includes('Number of Panels'));
  const [panelCount, nodeCount] = lines[header + 1]!.trim().split(/\s+/).map(Number) as [number, number];
  const nodes = lines.findIndex((l) => l.includes('#Start Definition of Node Coordinates'));
  const vertices: number[] = [];
  for (let k = 1; k <= nodeCount; k++) vertices.push(...lines[nodes + k]!.trim().split(/\s+/).slice(1, 4).map(Number));
  const relations = lines.findIndex((l) => l.includes('#Start Definition of Node Relations'));
  const panels: number[] = [];
  for (let k = 1; k <= panelCount; k++) {
    const t = lines[relations + k]!.trim().split(/\s+/).map(Number);
    const ids = t.slice(2, 2 + t[1]!).map((id) => id - 1);
    panels.push(...ids, ...(ids.length === 3 ? [ids[2]!] : []));
  }
  return createPanelMesh(Float64Array.from(vertices), Uint32Array.from(panels), name);
}

describe('solveBem at short waves on coarse panels (HAMS cylinder with its waterplane lid)', () => {
  const hull = readPnl('HullMesh.pnl');
  const lid = readPnl('WaterplaneMesh.pnl');
  const periods = [0.58, 0.709];
  const warnings: HydroWarning[] = [];
  const withLid = solveBem([{ mesh: hull, rotationCenter: [0, 0, 0], lid, name: 'cylinder' }], { periods, headings: [], onWarning: (w) => warnings.push(w) });
  const without = solveBem([{ mesh: hull, rotationCenter: [0, 0, 0] }], { periods, headings: [], irregularFrequencyRemoval: false });

  it('heave damping with the lid stays next to the hull-alone answer (|B33| < 20 kg/s, within 10 kg/s of it; it was +423 and −422)', () => {
    expect(hull.panelCount).toBe(276);
    expect(lid.panelCount).toBe(132);
    for (let ip = 0; ip < periods.length; ip++) {
      const b = withLid.damping(ip)[2]![2]!;
      expect(Math.abs(b)).toBeLessThan(20);
      expect(Math.abs(b - without.damping(ip)[2]![2]!)).toBeLessThan(10);
    }
  });

  it('warns bem.coarse-mesh naming the panels per wavelength and the panel size to use', () => {
    const coarse = warnings.filter((w) => w.code === 'bem.coarse-mesh');
    expect(coarse).toHaveLength(1);
    const lambda = (9.81 * 0.58 ** 2) / (2 * Math.PI);
    expect(coarse[0]!.message).toMatch(/at the shortest period 0\.580 s the wavelength is 0\.525 m/);
    expect(coarse[0]!.message).toMatch(/\d\.\d+ panels per wavelength/);
    expect(coarse[0]!.message).toContain(`at most ${(lambda / PANELS_PER_WAVELENGTH).toPrecision(3)} m`);
  });

  it('every diagonal damping below the tolerance has a bem.negative-damping warning naming its period and DOF', () => {
    const rhoOmegaL3 = (ip: number): number => 1025 * ((2 * Math.PI) / periods[ip]!) * Math.hypot(2, 2, 0.5) ** 3;
    let negatives = 0;
    for (let ip = 0; ip < periods.length; ip++) {
      for (let i = 0; i < 6; i++) {
        const b = withLid.damping(ip)[i]![i]!;
        const scale = rhoOmegaL3(ip) * (i < 3 ? 1 : Math.hypot(2, 2, 0.5) ** 2);
        if (b >= -NEGATIVE_DAMPING_TOLERANCE * scale) continue;
        negatives++;
        const name = ['surge', 'sway', 'heave', 'roll', 'pitch', 'yaw'][i]!;
        expect(warnings.some((w) => w.code === 'bem.negative-damping' && w.message.includes(`period ${periods[ip]} s`) && w.message.includes(`cylinder ${name} B${i + 1}${i + 1}`))).toBe(true);
      }
    }
    // the cylinder at 0.58 s does give negative (near-zero) heave damping: the check above is not vacuous
    expect(negatives).toBeGreaterThan(0);
  });
});

describe('the same cylinder and lid against Capytaine (tools/capytaine/hams_cylinder_short_waves.py: Gauss-Legendre 2, exact 2k/r₁)', () => {
  const c = loadCase('hams_cylinder_short');
  const db = solveBem(caseBodies(c), { periods: c.periods, headings: [] });

  it('is the HAMS mesh and lid of the fixture folder', () => {
    expect(c.bodies[0]!.panels).toHaveLength(readPnl('HullMesh.pnl').panelCount);
    expect(c.bodies[0]!.lidPanels).toHaveLength(readPnl('WaterplaneMesh.pnl').panelCount);
  });

  // worst difference over T = 0.58, 0.709, 1, 2 s, in % of the DOF's largest |coefficient| over those periods
  // (one-point wave term before: heave B 30.5 %, roll/pitch B 140 %, heave A 3.1 %)
  const limits: [string, 'addedMass' | 'damping', number, number][] = [
    ['surge A', 'addedMass', 0, 2], ['heave A', 'addedMass', 2, 2], ['roll A', 'addedMass', 3, 2],
    ['surge B', 'damping', 0, 5], ['heave B', 'damping', 2, 2], ['roll B', 'damping', 3, 10],
  ];
  for (const [what, key, i, limit] of limits) {
    it(`${what}: within ${limit} % of its scale`, () => {
      const ours = (ip: number): number => (key === 'addedMass' ? db.addedMass(ip) : db.damping(ip))[i]![i]!;
      const ref = (ip: number): number => c[key][ip]![i]![i]!;
      const scale = Math.max(...c.periods.map((_, ip) => Math.abs(ref(ip))));
      const worst = Math.max(...c.periods.map((_, ip) => Math.abs(ours(ip) - ref(ip))));
      expect((100 * worst) / scale).toBeLessThan(limit);
    });
  }
});

describe('solveBem: mesh resolution against the shortest wave (issue 25)', () => {
  it('the FPSO spec at 15.8 m panels for T = 4 s (λ ≈ 25 m) warns bem.coarse-mesh suggesting panels of at most λ/6; at 8 m panels and T = 12 s it does not', () => {
    const ship = new Ship(parseShipSpec(JSON.parse(readFileSync(resolve(root, 'specs/fpso.json'), 'utf8')), { fileName: 'fpso.json' }));
    const draft = ship.floatingCondition().draft;
    const coarse = meshFromHull(ship, { draft, panelSize: 15.8, name: 'fpso' });
    const warnings: HydroWarning[] = [];
    solveBem([{ mesh: coarse, rotationCenter: [0, 0, 0] }], { periods: [4, 8], headings: [], onWarning: (w) => warnings.push(w) });
    const found = warnings.filter((w) => w.code === 'bem.coarse-mesh');
    expect(found).toHaveLength(1);
    const lambda = (9.81 * 16) / (2 * Math.PI);
    expect(found[0]!.message).toContain(`wavelength is ${lambda.toPrecision(3)} m`);
    expect(found[0]!.message).toContain(`at most ${(lambda / 6).toPrecision(3)} m`);
    // 15.8 m panels resolve waves of 6 × 15.8 m ≈ 95 m: T ≈ 7.8 s, so 8 s is fine and one period is named
    expect(found[0]!.message).toMatch(/the 1 period\(s\) below/);
    const fine: HydroWarning[] = [];
    solveBem([{ mesh: meshFromHull(ship, { draft, panelSize: 8, name: 'fpso' }), rotationCenter: [0, 0, 0] }], { periods: [12], headings: [], irregularFrequencyRemoval: false, onWarning: (w) => fine.push(w) });
    expect(fine.filter((w) => w.code === 'bem.coarse-mesh')).toEqual([]);
  });
});
