import { readdirSync, readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { Hull, hullHydrostatics, MESH_FROM_HULL_MAX_PANELS, meshFromHull, meshHydrostatics, Ship, validatePanelMesh, VesselHydroError, writeGdf, type HullSpec, type PanelMesh, type ShipSpec } from '../../src/index.js';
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

/** Every ship specification in the repository: specs/, the Vessel.js fixtures and the documentation examples. */
function allSpecFiles(): string[] {
  const out: string[] = [];
  for (const dir of ['specs', 'tests/fixtures/vesseljs', 'docs/examples']) {
    for (const name of readdirSync(new URL(`../../${dir}`, import.meta.url)).sort()) {
      if (!name.endsWith('.json')) continue;
      const text = readFileSync(new URL(`../../${dir}/${name}`, import.meta.url), 'utf8');
      if (text.includes('"halfBreadths"') && text.includes('"structure"')) out.push(`${dir}/${name}`);
    }
  }
  return out;
}

/** A hull of LOA 60, BOA 12, Depth 6 with the given table of offsets. */
const hullOf = (halfBreadths: HullSpec['halfBreadths']): Hull => new Hull({ attributes: { LOA: 60, BOA: 12, Depth: 6 }, halfBreadths });

/** The mesh, validated, with the warnings of its validation. */
function meshed(hull: Hull, options: { draft: number; panelSize: number; trim?: number }): { mesh: PanelMesh; warnings: string[] } {
  const warnings: string[] = [];
  const mesh = meshFromHull(hull, { ...options, onWarning: (w) => warnings.push(w.code) });
  return { mesh, warnings };
}

describe('meshFromHull follows the offsets table, steps included (issue 24)', () => {
  it('every spec and Vessel.js fixture: volume, LCB, KB and waterplane area equal the offsets\' hydrostatics (well within 0.5 %) at the page\'s automatic panel size, LOA/40 and 4 m', () => {
    const files = allSpecFiles();
    expect(files.length).toBeGreaterThanOrEqual(8);
    for (const file of files) {
      const ship = load(file);
      const hull = ship.structure.hull;
      const draft = ship.floatingCondition().draft;
      const ref = hullHydrostatics(hull, draft);
      const auto = Math.max(0.2, Math.round((hull.loa / 20) * 10) / 10); // examples/hullToMotions/hullCase.ts autoPanelSize
      for (const panelSize of [auto, hull.loa / 40, 4]) {
        const { mesh, warnings } = meshed(hull, { draft, panelSize });
        expect(warnings, `${file} at ${panelSize} m`).toEqual([]);
        const h = meshHydrostatics(mesh);
        expect(Math.abs(h.volume / ref.volume - 1), `${file} at ${panelSize} m`).toBeLessThan(1e-9);
        expect(Math.abs(h.waterplaneArea / ref.waterplaneArea - 1), file).toBeLessThan(1e-9);
        expect(Math.abs(h.centerOfBuoyancy[0] + hull.loa / 2 - ref.lcb) / hull.loa, file).toBeLessThan(1e-9);
        expect(Math.abs(h.centerOfBuoyancy[2] + draft - ref.kb) / draft, file).toBeLessThan(1e-9);
      }
    }
  });

  it('a repeated waterline (LOA 60, BOA 12, Depth 6, waterlines [0, 0, 1], rows [.5, .5], [1, 1], [1, 1]; draft 3, panel 3 m): 2,160 m³ = L·B·T, the step panelled as bottom', () => {
    const hull = hullOf({ waterlines: [0, 0, 1], stations: [0, 1], table: [[0.5, 0.5], [1, 1], [1, 1]] });
    const { mesh, warnings } = meshed(hull, { draft: 3, panelSize: 3 });
    expect(warnings).toEqual([]);
    const h = meshHydrostatics(mesh);
    expect(h.volume).toBeCloseTo(60 * 12 * 3, 9);
    expect(hullHydrostatics(hull, 3).volume).toBeCloseTo(60 * 12 * 3, 9);
    expect(h.waterplaneArea).toBeCloseTo(60 * 12, 9);
    expect(h.centerOfBuoyancy[2]).toBeCloseTo(-1.5, 12);
    // The bottom (3 m wide inner part and the step faces out to 6 m) faces down over the whole 60 × 12 m.
    let down = 0;
    for (let p = 0; p < mesh.panelCount; p++) if (mesh.normals[3 * p + 2]! < -0.999) down += mesh.areas[p]!;
    expect(down).toBeCloseTo(720, 9);
    let longest = 0;
    for (let p = 0; p < mesh.panelCount; p++) {
      for (let k = 0; k < 4; k++) {
        const a = mesh.panels[4 * p + k]!, b = mesh.panels[4 * p + ((k + 1) % 4)]!;
        longest = Math.max(longest, Math.hypot(...[0, 1, 2].map((c) => mesh.vertices[3 * a + c]! - mesh.vertices[3 * b + c]!)));
      }
    }
    expect(longest).toBeLessThanOrEqual(3 * Math.SQRT2 + 1e-9); // edges ≤ 3 m along each direction (diagonals of a step panel)
  });

  it('a repeated station (a transom step, half-breadth 3 m aft of x = 12 m, 6 m forward): a valid closed mesh, no zero-area panels, V = 2T(12·3 + 48·6)', () => {
    const hull = hullOf({ waterlines: [0, 1], stations: [0, 0.2, 0.2, 1], table: [[0.5, 0.5, 1, 1], [0.5, 0.5, 1, 1]] });
    for (const panelSize of [3, 1.3]) {
      const { mesh, warnings } = meshed(hull, { draft: 3, panelSize });
      expect(warnings).toEqual([]); // the bottom meets the step faces vertex to vertex
      const h = meshHydrostatics(mesh);
      expect(h.volume).toBeCloseTo(2 * 3 * (12 * 3 + 48 * 6), 9);
      expect(h.volume).toBeCloseTo(hullHydrostatics(hull, 3).volume, 9);
      expect(h.waterplaneArea).toBeCloseTo(2 * (12 * 3 + 48 * 6), 9);
      // The step faces aft (−x) over 2 × 3 m × 3 m.
      let aft = 0;
      for (let p = 0; p < mesh.panelCount; p++) if (mesh.normals[3 * p]! < -0.999 && Math.abs(mesh.centroids[3 * p]! + 18) < 1e-9) aft += mesh.areas[p]!;
      expect(aft).toBeCloseTo(2 * 3 * 3, 9);
    }
  });

  it('a ship-like hull with a Vessel.js keel row (the psv with a zero row at a repeated bottom waterline): the volume of the table at 4, 2, 1 and 0.5 m panels (a mesh sampling rows by height alone lost the flat bottom)', () => {
    const psv = load('specs/psv.json').structure.hull;
    const spec = psv.toSpec();
    // The table with its nulls resolved (fractions of BOA/2), so that the zero row below changes no column.
    const rows = Array.from({ length: psv.waterlineCount }, (_, i) => Array.from(psv.halfBreadth.subarray(i * psv.stationCount, (i + 1) * psv.stationCount), (b) => b / (psv.boa / 2)));
    const stepped = new Hull({ ...spec, halfBreadths: { waterlines: [0, ...spec.halfBreadths.waterlines], stations: spec.halfBreadths.stations, table: [rows[0]!.map(() => 0), ...rows] } });
    const ref = hullHydrostatics(stepped, 5.8);
    expect(ref.volume).toBeCloseTo(hullHydrostatics(psv, 5.8).volume, 6); // the keel row adds no volume
    for (const panelSize of [4, 2, 1, 0.5]) {
      const { mesh, warnings } = meshed(stepped, { draft: 5.8, panelSize });
      expect(warnings).toEqual([]);
      const h = meshHydrostatics(mesh);
      expect(Math.abs(h.volume / ref.volume - 1)).toBeLessThan(1e-9);
      expect(Math.abs(h.centerOfBuoyancy[2] + 5.8 - ref.kb)).toBeLessThan(1e-9 * 5.8);
    }
  });

  it('steps that change sign along the hull (a repeated waterline and a repeated station whose faces cross): closed, valid, volume exact', () => {
    const crossing = hullOf({ waterlines: [0, 0.4, 0.4, 1], stations: [0, 0.5, 0.5, 1], table: [[0.2, 0.4, 0.9, 0.3], [0.3, 0.8, 0.5, 0.4], [0.8, 0.5, 0.6, 0.6], [0.9, 0.9, 0.9, 0.8]] });
    for (const draft of [1.5, 4]) {
      const { mesh } = meshed(crossing, { draft, panelSize: 2 });
      expect(Math.abs(meshHydrostatics(mesh).volume / hullHydrostatics(crossing, draft).volume - 1)).toBeLessThan(1e-12);
    }
    // The station step alone (no repeated waterline): every edge shared.
    const station = hullOf({ waterlines: [0, 0.5, 1], stations: [0, 0.5, 0.5, 1], table: [[0.2, 0.4, 0.9, 0.3], [0.3, 0.8, 0.5, 0.4], [0.9, 0.9, 0.9, 0.8]] });
    const { mesh, warnings } = meshed(station, { draft: 4, panelSize: 2 });
    expect(warnings).toEqual([]);
    expect(Math.abs(meshHydrostatics(mesh).volume / hullHydrostatics(station, 4).volume - 1)).toBeLessThan(1e-12);
  });

  it('a draft at a repeated waterline keeps its lower row; one within rounding of a waterline is taken as it (no sliver rows)', () => {
    const hull = hullOf({ waterlines: [0, 0.3, 0.3, 1], stations: [0, 1], table: [[0.5, 0.5], [0.5, 0.5], [1, 1], [1, 1]] });
    const { mesh } = meshed(hull, { draft: 1.8, panelSize: 1 }); // 0.3 × 6 = 1.7999999999999998 in the table
    expect(meshHydrostatics(mesh).volume).toBeCloseTo(60 * 6 * 1.8, 9);
    expect(meshHydrostatics(mesh).waterplaneArea).toBeCloseTo(60 * 6, 9); // the lower row: 6 m wide
  });
});

describe('meshFromHull refuses what it cannot build (issue 24)', () => {
  it(`estimates the panel count first: LOA 1e7 m at 4 m panels, panelSize 0.001 m on the psv are mesh.too-many-panels at once; maxPanels raises the limit (default ${MESH_FROM_HULL_MAX_PANELS})`, () => {
    const long = new Hull({ attributes: { LOA: 1e7, BOA: 12, Depth: 6 }, halfBreadths: { waterlines: [0, 1], stations: [0, 1], table: [[1, 1], [1, 1]] } });
    const t0 = performance.now();
    expect(thrown(() => meshFromHull(long, { draft: 3, panelSize: 4 }), VesselHydroError).code).toBe('mesh.too-many-panels');
    const psv = load('specs/psv.json');
    const error = thrown(() => meshFromHull(psv, { panelSize: 0.001 }), VesselHydroError);
    expect(error.code).toBe('mesh.too-many-panels');
    expect(error.field).toBe('panelSize');
    expect(performance.now() - t0).toBeLessThan(500);
    // The psv at 1 m: about 2,900 panels; maxPanels 1,000 refuses it, the default builds it.
    expect(thrown(() => meshFromHull(psv, { panelSize: 1, maxPanels: 1000 }), VesselHydroError).code).toBe('mesh.too-many-panels');
    const mesh = meshFromHull(psv, { panelSize: 1 });
    expect(mesh.panelCount).toBeGreaterThan(1000);
    expect(meshFromHull(psv, { panelSize: 1, maxPanels: mesh.panelCount * 2 }).panelCount).toBe(mesh.panelCount);
    expect(thrown(() => meshFromHull(psv, { panelSize: 1, maxPanels: Number.NaN }), VesselHydroError).code).toBe('mesh.invalid-option');
  });

  it('degenerate tables are MeshErrors, not returned meshes: no breadth anywhere or a beam of 1e-300 m (mesh.empty); origins beyond 1e6 LOA and drafts within 1e-6 LOA of the keel are mesh.invalid-option', () => {
    const flat = hullOf({ waterlines: [0, 1], stations: [0, 1], table: [[0, 0], [0, 0]] });
    expect(thrown(() => meshFromHull(flat, { draft: 3, panelSize: 1 }), VesselHydroError).code).toBe('mesh.empty');
    const box = hullOf({ waterlines: [0, 1], stations: [0, 1], table: [[1, 1], [1, 1]] });
    expect(thrown(() => meshFromHull(box, { draft: 3, panelSize: 1, originX: Number.NaN }), VesselHydroError).code).toBe('mesh.invalid-option');
    // originX farther than 1e6 LOA from the hull; a draft within 1e-6 LOA of the keel.
    expect(thrown(() => meshFromHull(box, { draft: 3, panelSize: 1, originX: 30 + 1.01e6 * 60 }), VesselHydroError).field).toBe('originX');
    expect(meshFromHull(box, { draft: 3, panelSize: 1, originX: 30 + 0.99e6 * 60 }).panelCount).toBeGreaterThan(0);
    expect(thrown(() => meshFromHull(box, { draft: 0.99e-6 * 60, panelSize: 1 }), VesselHydroError).field).toBe('draft');
    expect(meshHydrostatics(meshFromHull(box, { draft: 1.01e-6 * 60 * 100, panelSize: 1 })).volume).toBeCloseTo(60 * 12 * 1.01e-4 * 60, 9);
    // A beam of 1e-300 m (below 1e-8 of the hull's size): no hull, not two sides merged into duplicate panels.
    const thin = new Hull({ attributes: { LOA: 60, BOA: 1e-300, Depth: 6 }, halfBreadths: { waterlines: [0, 1], stations: [0, 1], table: [[1, 1], [1, 1]] } });
    expect(thrown(() => meshFromHull(thin, { draft: 3, panelSize: 1 }), VesselHydroError).code).toBe('mesh.empty');
    expect(MESH_FROM_HULL_MAX_PANELS).toBe(200_000); // the default docs/MESHES.md gives
  });
});
