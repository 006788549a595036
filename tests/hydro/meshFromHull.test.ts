import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { Hull, hullHydrostatics, meshFromHull, meshHydrostatics, Ship, validatePanelMesh, VesselHydroError, writeGdf, type ShipSpec } from '../../src/index.js';
import { thrown } from '../helpers/thrown.js';

const files = ['specs/barge.json', 'specs/fpso.json', 'specs/psv.json', 'specs/suezmax.json', 'tests/fixtures/vesseljs/PX121.json', 'tests/fixtures/vesseljs/blockCase.json', 'tests/fixtures/vesseljs/gunnerus.json'];
const load = (file: string) => new Ship(JSON.parse(readFileSync(new URL(`../../${file}`, import.meta.url), 'utf8')) as ShipSpec);

describe('meshFromHull against the library hydrostatics of the same offsets', () => {
  for (const file of files) {
    it(`${file}: volume, centre of buoyancy and waterplane area within 1 %, a valid symmetric mesh`, () => {
      const ship = load(file);
      const hull = ship.structure.hull;
      const draft = ship.floatingCondition().draft;
      const panelSize = hull.loa / 40;
      const mesh = meshFromHull(ship, { panelSize });
      const warnings: string[] = [];
      validatePanelMesh(mesh, { onWarning: (w) => warnings.push(w.message) });
      expect(warnings).toEqual([]); // closed: every edge below the waterline shared by two panels
      const h = meshHydrostatics(mesh);
      const ref = hullHydrostatics(hull, draft);
      expect(Math.abs(h.volume / ref.volume - 1)).toBeLessThan(0.01);
      expect(Math.abs(h.waterplaneArea / ref.waterplaneArea - 1)).toBeLessThan(0.01);
      // LCB in the spec frame (x from the aft end) to 1 % of the length; KB above the baseline to 1 % of the draft.
      expect(Math.abs(h.centerOfBuoyancy[0] + hull.loa / 2 - ref.lcb) / hull.loa).toBeLessThan(0.01);
      expect(Math.abs(h.centerOfBuoyancy[2] + draft - ref.kb) / draft).toBeLessThan(0.01);
      expect(Math.abs(h.centerOfBuoyancy[1]) / hull.boa).toBeLessThan(1e-9);
      expect(Math.abs(h.bmt / ref.bmt - 1)).toBeLessThan(0.01);
      // Port and starboard are mirror images: every vertex has its mirror (within 1e-9 m).
      const v = mesh.vertices;
      for (let k = 0; k < mesh.vertexCount; k++) {
        let found = false;
        for (let m = 0; m < mesh.vertexCount && !found; m++) found = Math.abs(v[3 * k]! - v[3 * m]!) + Math.abs(v[3 * k + 1]! + v[3 * m + 1]!) + Math.abs(v[3 * k + 2]! - v[3 * m + 2]!) < 1e-9;
        expect(found).toBe(true);
      }
      // No panel twice (the two sides never double up where the hull has no breadth).
      const seen = new Set<string>();
      for (let p = 0; p < mesh.panelCount; p++) {
        const key = Array.from(new Set(mesh.panels.subarray(4 * p, 4 * p + 4))).sort((a, b) => a - b).join(',');
        expect(seen.has(key)).toBe(false);
        seen.add(key);
      }
      // The mesh ends exactly at the waterline z = 0.
      let maxTop = -Infinity;
      for (let k = 0; k < mesh.vertexCount; k++) maxTop = Math.max(maxTop, mesh.vertices[3 * k + 2]!);
      expect(maxTop).toBe(0);
    });
  }

  it('spans the offsets\' bilinear surface exactly at every panel size (psv: volume, waterplane area and moment to round-off)', () => {
    const ship = load('specs/psv.json');
    const hull = ship.structure.hull;
    const draft = 6;
    const ref = hullHydrostatics(hull, draft);
    for (const panelSize of [8, 4, 2, 1, 0.5]) {
      const h = meshHydrostatics(meshFromHull(hull, { draft, panelSize }));
      expect(Math.abs(h.volume / ref.volume - 1)).toBeLessThan(1e-12);
      expect(Math.abs(h.waterplaneArea / ref.waterplaneArea - 1)).toBeLessThan(1e-12);
      expect(Math.abs(h.waterplaneMoments.ixx / (ref.bmt * ref.volume) - 1)).toBeLessThan(1e-12);
      expect(Math.abs(h.centerOfBuoyancy[0] + hull.loa / 2 - ref.lcb)).toBeLessThan(1e-9 * hull.loa);
      expect(Math.abs(h.centerOfBuoyancy[2] + draft - ref.kb)).toBeLessThan(1e-9 * draft);
    }
  });

  it('panels at about panelSize and puts the body origin midships on the waterline', () => {
    const hull = load('specs/barge.json').structure.hull; // 42 × 8 × 4 m box
    const mesh = meshFromHull(hull, { draft: 2.5, panelSize: 1 });
    const h = meshHydrostatics(mesh);
    expect(h.volume).toBeCloseTo(42 * 8 * 2.5, 8);
    h.centerOfBuoyancy.forEach((c, k) => expect(c).toBeCloseTo([0, 0, -1.25][k]!, 10));
    // 42 × 3 panels per side, 42 × 8 on the bottom, 8 × 3 per end.
    expect(mesh.panelCount).toBe(2 * 42 * 3 + 42 * 8 + 2 * 8 * 3);
    let longest = 0;
    for (let p = 0; p < mesh.panelCount; p++) longest = Math.max(longest, Math.sqrt(mesh.areas[p]!));
    expect(longest).toBeLessThanOrEqual(1 + 1e-9);
  });

  it('trims the ship: the waterline cut follows the trim; volume equals the sections integrated below the inclined waterline', () => {
    const hull = load('specs/psv.json').structure.hull;
    const draft = 5.5;
    const trim = 0.02; // bow down
    const originX = 40;
    const mesh = meshFromHull(hull, { draft, trim, panelSize: 1, originX });
    validatePanelMesh(mesh);
    const h = meshHydrostatics(mesh);
    // Independent: ∫ section area below z = draft + (x − x0) tan θ, measured normal to the waterplane (× cos θ for the
    // inclined frame does not change a volume). Simpson on 2000 strips of Hull.section.
    const n = 2000;
    const x0 = hull.stationX[0]!;
    const x1 = hull.stationX[hull.stationCount - 1]!;
    let volume = 0;
    let moment = 0;
    for (let k = 0; k <= n; k++) {
      const x = x0 + ((x1 - x0) * k) / n;
      const w = k === 0 || k === n ? 1 : k % 2 === 1 ? 4 : 2;
      const area = hull.section(x, draft + (x - originX) * Math.tan(trim)).area;
      volume += w * area;
      moment += w * area * x;
    }
    volume *= (x1 - x0) / (3 * n);
    moment *= (x1 - x0) / (3 * n);
    expect(Math.abs(h.volume / volume - 1)).toBeLessThan(0.01);
    // The longitudinal centre of buoyancy moves forward with bow-down trim, in the rotated frame by about its x.
    const lcbSpec = moment / volume;
    const xb = h.centerOfBuoyancy[0] * Math.cos(trim) - h.centerOfBuoyancy[2] * Math.sin(trim) + originX;
    expect(Math.abs(xb - lcbSpec) / hull.loa).toBeLessThan(0.01);
    const upright = meshHydrostatics(meshFromHull(hull, { draft, panelSize: 1, originX }));
    expect(h.centerOfBuoyancy[0]).toBeGreaterThan(upright.centerOfBuoyancy[0]);
  });

  it('is what tests/fixtures/bem/psv-hull.gdf holds (the mesh Capytaine checked; tools/capytaine/psv-hull.mjs)', () => {
    const mesh = meshFromHull(load('specs/psv.json'), { panelSize: 2, name: 'psv' });
    const text = readFileSync(new URL('../fixtures/bem/psv-hull.gdf', import.meta.url), 'utf8');
    expect(writeGdf(mesh, { title: text.split('\n')[0]! })).toBe(text);
  });

  it('rejects bad options', () => {
    const hull = new Hull(load('specs/barge.json').structure.hull.toSpec());
    expect(thrown(() => meshFromHull(hull, { draft: 2, panelSize: 0 }), VesselHydroError).message).toBe('meshFromHull: panelSize must be a positive number of metres, got 0.');
    expect(thrown(() => meshFromHull(hull, { panelSize: 1 })).message).toBe('meshFromHull: draft must be a finite number of metres above the baseline (required for a Hull), got undefined.');
    expect(thrown(() => meshFromHull(hull, { draft: 0, panelSize: 1 })).message).toBe('meshFromHull: draft 0 m is at or below the lowest waterline of the offsets table (0 m): nothing is wetted.');
    expect(thrown(() => meshFromHull(hull, { draft: 5, panelSize: 1 })).message).toBe('meshFromHull: draft 5 m is above the highest waterline of the offsets table (4 m): the hull is unknown there.');
    expect(thrown(() => meshFromHull(hull, { draft: 0.5, trim: 0.1, panelSize: 1 })).message).toBe('meshFromHull: at trim 0.1 rad the waterline is -1.607 m above the baseline at x = 0 m, at or below the keel (0 m); the mesher needs the whole length wetted.');
  });
});
