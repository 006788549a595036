import fs from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { describe, expect, it } from 'vitest';
import { parseShipSpec } from '../../src/io/shipSpec.js';
import { Ship } from '../../src/ship/Ship.js';
import type { HydroWarning } from '../../src/warnings.js';

const here = path.dirname(fileURLToPath(import.meta.url));
const specsDir = path.resolve(here, '../../specs');
const bemDir = path.resolve(here, '../../data'); // the BEM results shipped with the repository (data/README)

function load(name: string): unknown {
  return JSON.parse(fs.readFileSync(path.join(specsDir, name), 'utf8')) as unknown;
}

describe('specs/ round trip', () => {
  const files = fs.readdirSync(specsDir).filter((f) => f.endsWith('.json'));
  it('holds the four project specifications', () => {
    expect(files.sort()).toEqual(expect.arrayContaining(['barge.json', 'fpso.json', 'psv.json', 'suezmax.json']));
  });
  for (const file of files) {
    it(`${file}: new Ship(parseShipSpec(x)).toSpec() equals x, and it floats without warnings`, () => {
      const raw = load(file);
      const warnings: HydroWarning[] = [];
      const ship = new Ship(parseShipSpec(raw), { onWarning: (w) => warnings.push(w) });
      expect(ship.toSpec()).toEqual(raw);
      const fc = ship.floatingCondition();
      expect(fc.draft).toBeGreaterThan(0);
      expect(fc.draft).toBeLessThan(ship.structure.hull.depth);
      expect(fc.gmt).toBeGreaterThan(0);
      expect(Math.abs(fc.trim)).toBeLessThan((1 * Math.PI) / 180);
      expect(Math.abs(fc.heel)).toBeLessThan(1e-9);
      expect(warnings).toEqual([]);
    });
  }
});

describe('barge.json and psv.json', () => {
  it('barge: 42 × 8 × 4 m box with one cargo tank', () => {
    const ship = new Ship(parseShipSpec(load('barge.json')));
    const hull = ship.structure.hull;
    expect([hull.loa, hull.boa, hull.depth]).toEqual([42, 8, 4]);
    const tanks = ship.derivedObjects.filter((o) => (o.baseObject.weightInformation.volumeCapacity ?? 0) > 0);
    expect(tanks.map((t) => t.id)).toEqual(['CargoTank1']);
    // Box: the draft is the mass over ρLB.
    const fc = ship.floatingCondition();
    expect(fc.draft).toBeCloseTo(fc.mass / (1025 * 42 * 8), 10);
  });
  it('psv: 80 × 18 × 8 m with at least 100 derived objects, tanks and deck equipment, and a shaped hull', () => {
    const ship = new Ship(parseShipSpec(load('psv.json')));
    const hull = ship.structure.hull;
    expect([hull.loa, hull.boa, hull.depth]).toEqual([80, 18, 8]);
    expect(ship.derivedObjects.length).toBeGreaterThanOrEqual(100);
    const tanks = ship.derivedObjects.filter((o) => (o.baseObject.weightInformation.volumeCapacity ?? 0) > 0);
    const deck = ship.derivedObjects.filter((o) => o.referenceState.zBase >= hull.depth);
    expect(tanks.length).toBeGreaterThanOrEqual(40);
    expect(deck.length).toBeGreaterThanOrEqual(40);
    expect(hull.halfBreadths.table.flat()).toContain(null); // transom and forefoot
    const fc = ship.floatingCondition();
    expect(fc.cb).toBeGreaterThan(0.6);
    expect(fc.cb).toBeLessThan(0.85);
    expect(fc.draft).toBeGreaterThan(4.5);
    expect(fc.draft).toBeLessThan(7);
  });
});

// Seed paper Table 1: FPSO ballast 316.5 × 56 × 23 m, T = 10 m, KG = 9.9 m; Suezmax loaded 264.8 × 48 × 18 m,
// T = 16.4 m, KG = 10 m. Box hulls as the BEM models, whose mass is the mass of the displaced water.
const table1 = [
  { file: 'fpso.json', bem: 'fpso', L: 316.5, B: 56, D: 23, T: 10, KG: 9.9 },
  { file: 'suezmax.json', bem: 'suezmax', L: 264.8, B: 48, D: 18, T: 16.4, KG: 10 },
];

describe('fpso.json and suezmax.json reproduce Table 1', () => {
  for (const c of table1) {
    it(`${c.file}: draft ${c.T} m and KG ${c.KG} m at the design load state, even keel`, () => {
      const ship = new Ship(parseShipSpec(load(c.file)));
      const hull = ship.structure.hull;
      expect([hull.loa, hull.boa, hull.depth]).toEqual([c.L, c.B, c.D]);
      const fc = ship.floatingCondition();
      expect(fc.draft).toBeCloseTo(c.T, 6);
      expect(fc.kg).toBeCloseTo(c.KG, 6);
      expect(fc.mass).toBeCloseTo(1025 * c.L * c.B * c.T, -1);
      expect(Math.abs(fc.trim)).toBeLessThan(1e-6);
      // Box: GMt = T/2 + B²/(12T) − KG.
      expect(fc.gmt).toBeCloseTo(c.T / 2 + (c.B * c.B) / (12 * c.T) - c.KG, 9);
    });

    it(`${c.file}: mass and radii of gyration agree with the BEM model`, () => {
      const bem = JSON.parse(fs.readFileSync(path.join(bemDir, c.bem, `${c.bem}.json`), 'utf8')) as {
        bodies: { mass: number; KG: number; radii_of_gyration: number[] }[];
      };
      const body = bem.bodies[0]!;
      const ship = new Ship(parseShipSpec(load(c.file)));
      const mp = ship.massProperties();
      expect(mp.inertiaSource).toBe('radiiOfGyration');
      expect(mp.mass / body.mass - 1).toBeLessThan(1e-6);
      expect(mp.cg.z).toBeCloseTo(body.KG, 6);
      const [kxx, kyy, kzz] = body.radii_of_gyration as [number, number, number];
      expect(Math.sqrt(mp.inertia.ixx / mp.mass)).toBeCloseTo(kxx, 3);
      expect(Math.sqrt(mp.inertia.iyy / mp.mass)).toBeCloseTo(kyy, 3);
      expect(Math.sqrt(mp.inertia.izz / mp.mass)).toBeCloseTo(kzz, 3);
      // The estimate from the objects' distribution (no radii given) is within 15 % of Table 1's radii.
      const spec = ship.toSpec();
      delete spec.attributes!.radiiOfGyration;
      const estimate = new Ship(spec).massProperties();
      expect(estimate.inertiaSource).toBe('components');
      const radii = [estimate.inertia.ixx, estimate.inertia.iyy, estimate.inertia.izz].map((i) => Math.sqrt(i / estimate.mass));
      [kxx, kyy, kzz].forEach((k, n) => expect(Math.abs(radii[n]! / k - 1)).toBeLessThan(0.15));
    });
  }
});
