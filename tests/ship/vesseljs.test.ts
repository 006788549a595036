import fs from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { describe, expect, it } from 'vitest';
import { parseShipSpec } from '../../src/io/shipSpec.js';
import type { ShipStateSpec } from '../../src/ship/spec.js';
import { Ship } from '../../src/ship/Ship.js';
import { ShipState } from '../../src/ship/ShipState.js';
import { HydrostaticsError, hullHydrostatics } from '../../src/ship/hydrostatics.js';

// Real Vessel.js specification files, copied into tests/fixtures/vesseljs (MIT, see its README); a missing file fails.
const here = path.dirname(fileURLToPath(import.meta.url));
const specDir = path.resolve(here, '../fixtures/vesseljs');
// Reference numbers from the real Vessel.js run in Node (tools/vesseljs-reference/reference.mjs).
const reference = JSON.parse(fs.readFileSync(path.join(here, 'fixtures/vesseljs-reference.json'), 'utf8')) as {
  specs: Record<string, { structure: { mass: number }; states: Record<string, { state: ShipStateSpec; mass: number; cg: { x: number; y: number; z: number }; draft: number; hydrostatics: Record<string, number> }> }>;
};

function rel(a: number, b: number): number {
  return Math.abs(a - b) / Math.abs(b);
}

describe('real Vessel.js specifications', () => {
  for (const file of Object.keys(reference.specs)) {
    const text = fs.readFileSync(path.join(specDir, file), 'utf8');
    const raw = JSON.parse(text) as unknown;
    const ref = reference.specs[file]!;

    it(`${file}: loads unchanged and round-trips through toSpec()`, () => {
      const spec = parseShipSpec(raw);
      expect(spec).toEqual(raw);
      const ship = new Ship(spec);
      expect(ship.toSpec()).toEqual(raw);
      expect(JSON.parse(JSON.stringify(ship.toSpec()))).toEqual(JSON.parse(text));
    });

    it(`${file}: structure weight within 1 % of Vessel.js`, () => {
      const ship = new Ship(parseShipSpec(raw));
      const w = ship.structure.weight(ship.designState);
      expect(rel(w.mass, ref.structure.mass)).toBeLessThan(0.01);
    });

    for (const [name, r] of Object.entries(ref.states)) {
      it(`${file} (${name} state): weight, centre of gravity and draft within 1 % of Vessel.js`, () => {
        const ship = new Ship(parseShipSpec(raw));
        const state = new ShipState(r.state);
        const w = ship.weight(state);
        expect(rel(w.mass, r.mass)).toBeLessThan(0.01);
        expect(rel(w.cg.x, r.cg.x)).toBeLessThan(0.01);
        expect(rel(w.cg.z, r.cg.z)).toBeLessThan(0.01);
        expect(Math.abs(w.cg.y - r.cg.y)).toBeLessThan(0.01 * ship.structure.hull.boa);
        if (r.draft >= ship.structure.hull.depth) {
          // Vessel.js clamps the draft to the depth when the ship needs more; this library says it sinks.
          expect(() => ship.floatingCondition(state)).toThrow(HydrostaticsError);
          expect(() => ship.floatingCondition(state)).toThrow(/sinks/);
          return;
        }
        const fc = ship.floatingCondition(state);
        expect(rel(fc.draft, r.draft)).toBeLessThan(0.01);
        // Hydrostatics at Vessel.js's own draft: the same bilinear surface, so volume and centres agree closely.
        // BMt and BMl are not compared: Vessel.js's trapezoid decomposition gets the transverse waterplane inertia
        // wrong wherever the half-breadth varies along x (a triangular waterplane gives it ≈ 0), and its trapezoid
        // centroid formula is mirrored, which shifts the longitudinal inertia (2.3 % on PX121). Both are tested
        // analytically on the Wigley hull instead (hydrostatics.test.ts).
        // Volume, LCB, KB and waterplane area are the same integrals of the same surface (nulls resolved alike):
        // equal to rounding. LCF differs slightly (Vessel.js's mirrored trapezoid centroid; LCF is tested
        // analytically on an asymmetric waterplane instead).
        const h = hullHydrostatics(ship.structure.hull, r.draft);
        for (const key of ['volume', 'lcb', 'kb', 'waterplaneArea', 'bwl'] as const) {
          expect(rel(h[key], r.hydrostatics[key]!), key).toBeLessThan(1e-9);
        }
        expect(rel(h.lcf, r.hydrostatics.lcf!)).toBeLessThan(0.01);
      });
    }
  }
});
