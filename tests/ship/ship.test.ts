import fs from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { describe, expect, it } from 'vitest';
import type { ShipSpec } from '../../src/ship/spec.js';
import { Ship } from '../../src/ship/Ship.js';
import { ShipState } from '../../src/ship/ShipState.js';
import { hullSteelWeight } from '../../src/ship/hullSteelWeight.js';
import { bodyToSpec, midshipBodyOrigin, specToBody } from '../../src/ship/frames.js';
import { scaleShip } from '../../src/ship/scale.js';
import { hullHydrostatics } from '../../src/ship/hydrostatics.js';
import type { HydroWarning } from '../../src/warnings.js';

const here = path.dirname(fileURLToPath(import.meta.url));

/** Box 40 × 10 × 5 m, no hull steel (no K), no plates, with the objects given. */
function boxShip(objects: { id: string; base: string; x: number; y: number; z: number; group?: string }[], extra: Partial<ShipSpec> = {}): ShipSpec {
  return {
    attributes: {},
    designState: { calculationParameters: {}, objectOverrides: {} },
    structure: {
      hull: { attributes: { LOA: 40, BOA: 10, Depth: 5 }, halfBreadths: { waterlines: [0, 1], stations: [0, 1], table: [[1, 1], [1, 1]] } },
      decks: {},
      bulkheads: {},
    },
    baseObjects: [
      { id: 'Block', boxDimensions: { length: 4, breadth: 2, height: 3 }, weightInformation: { lightweight: 100000, cg: [0, 0, 1.5] } },
      {
        id: 'Tank',
        boxDimensions: { length: 10, breadth: 8, height: 2 },
        baseState: { fullness: 0 },
        weightInformation: {
          lightweight: 10000,
          contentDensity: 1000,
          volumeCapacity: 160,
          fullnessCGMapping: { fullnesses: [0, 0.5, 1], cgs: [[0, 0, 1], [0, 0, 0.6], [0, 0, 1]] },
        },
      },
    ],
    derivedObjects: objects.map((o) => ({
      id: o.id,
      baseObject: o.base,
      referenceState: { xCentre: o.x, yCentre: o.y, zBase: o.z },
      affiliations: o.group ? { group: o.group } : {},
    })),
    ...extra,
  };
}

describe('ShipState', () => {
  const spec = boxShip([
    { id: 'A', base: 'Tank', x: 10, y: 0, z: 0, group: 'ballast' },
    { id: 'B', base: 'Tank', x: 30, y: 0, z: 0, group: 'ballast' },
    { id: 'C', base: 'Tank', x: 20, y: 0, z: 0 },
    { id: 'K', base: 'Block', x: 20, y: 0, z: 2 },
  ]);
  const ship = new Ship(spec);
  const byId = (id: string) => ship.derivedObjects.find((o) => o.id === id)!;

  it('applies common < baseByID < derivedByGroup < derivedByID, to existing keys only', () => {
    const state = new ShipState({
      objectOverrides: {
        common: { fullness: 0.1 },
        baseByID: { Tank: { fullness: 0.2 } },
        derivedByGroup: { ballast: { fullness: 0.3 } },
        derivedByID: { B: { fullness: 0.4, xCentre: 31 }, K: { fullness: 0.9 } },
      },
    });
    expect(state.objectState(byId('A')).fullness).toBe(0.3);
    expect(state.objectState(byId('B'))).toEqual({ xCentre: 31, yCentre: 0, zBase: 0, fullness: 0.4, exists: true });
    expect(state.objectState(byId('C')).fullness).toBe(0.2);
    // The block has no fullness in its base state, so the override does not create one.
    expect(state.objectState(byId('K')).fullness).toBe(0);
  });

  it('moves content mass and its centre with fullness through fullnessCGMapping', () => {
    const full = new ShipState().setFullness({ id: 'A' }, 0.75);
    const w0 = ship.weight();
    const w1 = ship.weight(full);
    expect(w1.mass - w0.mass).toBeCloseTo(1000 * 160 * 0.75, 6);
    // Tank A alone: mass 10 t + 120 t, centre z = lerp(0.6, 1, 0.5) = 0.8 above its base.
    const parts = ship.weightComponents(full);
    const a = parts.find((p) => p.name === 'A')!;
    expect(a.mass).toBeCloseTo(130000, 6);
    expect(a.cg).toEqual({ x: 10, y: 0, z: 0.8 });
  });

  it('removes objects with exists: false and reads a blank fullness as 0, as Vessel.js', () => {
    const gone = new ShipState().setOverride({ id: 'K' }, { exists: false });
    expect(ship.weight().mass - ship.weight(gone).mass).toBeCloseTo(100000, 9);
    const blank = new ShipState({ objectOverrides: { common: { fullness: '' } } });
    expect(blank.objectState(byId('A')).fullness).toBe(0);
  });

  it('round-trips its specification and clones independently', () => {
    const s = new ShipState({ calculationParameters: { K: 0.03 }, objectOverrides: { common: { fullness: 0.5 } } });
    const c = s.clone().setFullness({ group: 'ballast' }, 1);
    expect(s.toSpec()).toEqual({ calculationParameters: { K: 0.03 }, objectOverrides: { common: { fullness: 0.5 } } });
    expect(c.toSpec().objectOverrides!.derivedByGroup).toEqual({ ballast: { fullness: 1 } });
    expect(() => c.setFullness({ all: true }, 2)).toThrow(/fullness: must be a finite number ≥ 0 ≤ 1/);
  });
});

describe('Ship weights and floating condition on a box', () => {
  it('weight and centre are the mass-weighted sums (no structure)', () => {
    const ship = new Ship(boxShip([
      { id: 'K1', base: 'Block', x: 10, y: 2, z: 1 },
      { id: 'K2', base: 'Block', x: 30, y: -1, z: 2 },
    ]));
    expect(ship.weight()).toEqual({ mass: 200000, cg: { x: 20, y: 0.5, z: 3 } });
  });

  it('gives the box draft, GM, small-angle heel and trim in closed form', () => {
    const warnings: HydroWarning[] = [];
    // Two blocks of 100 t: centre at x = 22, y = 0.5, z = 1 + 1.5 = 2.5.
    const ship = new Ship(boxShip([
      { id: 'K1', base: 'Block', x: 20, y: 1, z: 1 },
      { id: 'K2', base: 'Block', x: 24, y: 0, z: 1 },
    ]), { onWarning: (w) => warnings.push(w) });
    const fc = ship.floatingCondition();
    const L = 40, B = 10, m = 200000;
    const T = m / (1025 * L * B);
    expect(fc.draft).toBeCloseTo(T, 12);
    expect(fc.kg).toBeCloseTo(2.5, 12);
    const gmt = T / 2 + (B * B) / (12 * T) - 2.5;
    const gml = T / 2 + (L * L) / (12 * T) - 2.5;
    expect(fc.gmt).toBeCloseTo(gmt, 10);
    expect(fc.gml).toBeCloseTo(gml, 10);
    expect(fc.heel).toBeCloseTo(-Math.atan(0.5 / gmt), 12); // centre to port → port down → negative roll
    expect(fc.trim).toBeCloseTo(Math.atan((22 - 20) / gml), 12); // centre forward → bow down → positive
    expect(fc.draftFore - fc.draftAft).toBeCloseTo(L * Math.tan(fc.trim), 10);
    expect(fc.displacement).toBeCloseTo(m, 6);
    expect(warnings.map((w) => w.code)).toEqual(['ship.no-hull-steel']);
  });

  it('reports an unstable upright ship through onWarning and gives no heel', () => {
    const warnings: HydroWarning[] = [];
    // 100 t block at z = 40 m on a light box: KG far above KM.
    const ship = new Ship(boxShip([{ id: 'K1', base: 'Block', x: 20, y: 0, z: 40 }]), { onWarning: (w) => warnings.push(w) });
    const fc = ship.floatingCondition();
    expect(fc.gmt).toBeLessThan(0);
    expect(fc.heel).toBeNaN();
    expect(warnings.map((w) => w.code)).toContain('ship.negative-gm');
  });
});

describe('massProperties', () => {
  it('sums box inertias with the parallel-axis theorem', () => {
    const ship = new Ship(boxShip([
      { id: 'K1', base: 'Block', x: 10, y: 0, z: 0 },
      { id: 'K2', base: 'Block', x: 30, y: 0, z: 0 },
    ]));
    const mp = ship.massProperties();
    const m = 100000;
    const [l, b, h] = [4, 2, 3];
    expect(mp.mass).toBe(2 * m);
    expect(mp.cg).toEqual({ x: 20, y: 0, z: 1.5 });
    expect(mp.inertiaSource).toBe('components');
    expect(mp.inertia.ixx).toBeCloseTo((2 * m * (b * b + h * h)) / 12, 6);
    expect(mp.inertia.iyy).toBeCloseTo((2 * m * (l * l + h * h)) / 12 + 2 * m * 100, 6);
    expect(mp.inertia.izz).toBeCloseTo((2 * m * (l * l + b * b)) / 12 + 2 * m * 100, 6);
  });
  it('uses attributes.radiiOfGyration when the spec gives them', () => {
    const ship = new Ship(boxShip([{ id: 'K1', base: 'Block', x: 10, y: 0, z: 0 }], { attributes: { radiiOfGyration: { kxx: 3, kyy: 10, kzz: 11 } } }));
    const mp = ship.massProperties();
    expect(mp.inertiaSource).toBe('radiiOfGyration');
    expect(mp.inertia).toEqual({ ixx: 100000 * 9, iyy: 100000 * 100, izz: 100000 * 121 });
  });
});

describe('hull steel weight (Watson–Gilfillan) against Vessel.js', () => {
  const reference = JSON.parse(fs.readFileSync(path.join(here, 'fixtures/vesseljs-reference.json'), 'utf8')) as {
    specs: Record<string, { hullSteel: { mass: number; cg: { x: number; y: number; z: number } }; states: { design: { state: { calculationParameters: Record<string, number | ''> } } } }>;
  };
  const dims: Record<string, { B: number; D: number }> = { 'PX121.json': { B: 18, D: 8 }, 'blockCase.json': { B: 10, D: 4 } };
  for (const [file, { B, D }] of Object.entries(dims)) {
    it(`${file}: mass and centre equal Vessel.js parametricWeightHull`, () => {
      const ref = reference.specs[file]!;
      const cp = ref.states.design.state.calculationParameters;
      const L = cp.LWL_design as number;
      const w = hullSteelWeight({
        k: cp.K as number,
        length: L,
        beam: B,
        draft: cp.Draft_design as number,
        depth: D,
        blockCoefficient: cp.Cb_design as number,
        froudeNumber: ((cp.speed as number) * 0.514444) / Math.sqrt(9.81 * L),
      });
      expect(w.mass / ref.hullSteel.mass - 1).toBeLessThan(1e-9);
      expect(w.cg.z).toBeCloseTo(ref.hullSteel.cg.z, 9);
      expect(w.cg.x).toBeCloseTo(ref.hullSteel.cg.x, 3); // Vessel.js uses 0.514444 m/s per knot, here 1852/3600
    });
  }
});

describe('specToBody / bodyToSpec', () => {
  it('puts the body origin on the waterplane at midship and inverts exactly', () => {
    const origin = midshipBodyOrigin({ loa: 80 }, 6.5);
    expect(specToBody({ x: 40, y: 0, z: 6.5 }, origin)).toEqual({ x: 0, y: 0, z: 0 });
    expect(specToBody({ x: 0, y: 9, z: 0 }, origin)).toEqual({ x: -40, y: 9, z: -6.5 });
    const p = { x: 12.25, y: -3.5, z: 1.75 };
    expect(bodyToSpec(specToBody(p, origin), origin)).toEqual(p);
  });
  it('writes into out, returns out, and is safe when out aliases the input', () => {
    const origin = { originX: 10, originY: 1, draft: 2 };
    const out = { x: 0, y: 0, z: 0 };
    expect(specToBody({ x: 11, y: 1, z: 2 }, origin, out)).toBe(out);
    const p = { x: 5, y: 6, z: 7 };
    bodyToSpec(p, origin, p);
    expect(p).toEqual({ x: 15, y: 7, z: 9 });
  });
  it('keeps the centre of buoyancy of a box at (0, 0, −T/2) in the body frame', () => {
    const ship = new Ship(boxShip([{ id: 'K1', base: 'Block', x: 20, y: 0, z: 0 }]));
    const fc = ship.floatingCondition();
    const b = specToBody({ x: fc.lcb, y: fc.tcb, z: fc.kb }, midshipBodyOrigin(ship.structure.hull, fc.draft));
    expect(b.x).toBeCloseTo(0, 12);
    expect(b.z).toBeCloseTo(-fc.draft / 2, 12);
  });
});

describe('scaleShip', () => {
  const barge = JSON.parse(fs.readFileSync(path.resolve(here, '../../specs/barge.json'), 'utf8')) as ShipSpec;
  const f = { length: 2, beam: 1.5, depth: 1.25 };
  const scaled = scaleShip(barge, f);

  it('returns a new consistent spec and leaves the input alone', () => {
    const before = JSON.stringify(barge);
    scaleShip(barge, f);
    expect(JSON.stringify(barge)).toBe(before);
    const ship = new Ship(scaled);
    expect(ship.toSpec()).toEqual(scaled);
    const h = ship.structure.hull;
    expect([h.loa, h.boa, h.depth]).toEqual([84, 12, 5]);
  });

  it('scales the hydrostatics geometrically: ∇ ∝ L·B·T, BMt ∝ B²/T', () => {
    const a = hullHydrostatics(new Ship(barge).structure.hull, 2);
    const b = hullHydrostatics(new Ship(scaled).structure.hull, 2 * f.depth);
    expect(b.volume / a.volume).toBeCloseTo(f.length * f.beam * f.depth, 10);
    expect(b.bmt / a.bmt).toBeCloseTo((f.beam * f.beam) / f.depth, 10);
    expect(b.lcb / a.lcb).toBeCloseTo(f.length, 10);
  });

  it('scales positions and capacities, keeps lightweights, recomputes plate weights from the new areas', () => {
    const a = new Ship(barge);
    const b = new Ship(scaled);
    const tankA = a.baseObjects.get('CargoTank')!;
    const tankB = b.baseObjects.get('CargoTank')!;
    expect(tankB.weightInformation.volumeCapacity! / tankA.weightInformation.volumeCapacity!).toBeCloseTo(3.75, 12);
    expect(tankB.weightInformation.lightweight).toBe(tankA.weightInformation.lightweight);
    expect(b.derivedObjects[0]!.referenceState.xCentre).toBeCloseTo(2 * a.derivedObjects[0]!.referenceState.xCentre, 12);
    const deckA = a.structure.deckWeight('MainDeck', a.structure.decks.MainDeck!);
    const deckB = b.structure.deckWeight('MainDeck', b.structure.decks.MainDeck!);
    expect(deckB.mass / deckA.mass).toBeCloseTo(f.length * f.beam, 10);
    expect(deckB.cg.z / deckA.cg.z).toBeCloseTo(f.depth, 2); // thickness is not scaled
    const bhA = a.structure.bulkheadWeight('AftPeak', a.structure.bulkheads.AftPeak!);
    const bhB = b.structure.bulkheadWeight('AftPeak', b.structure.bulkheads.AftPeak!);
    expect(bhB.mass / bhA.mass).toBeCloseTo(f.beam * f.depth, 10);
    // The scaled barge floats on its new box: draft = mass / (ρ L B).
    const fc = b.floatingCondition();
    expect(fc.draft).toBeCloseTo(fc.mass / (1025 * 84 * 12), 10);
  });

  it("with lightweight: 'volume' scales object masses with their boxes, so the PSV keeps floating over 0.5–2", () => {
    const psv = JSON.parse(fs.readFileSync(path.resolve(here, '../../specs/psv.json'), 'utf8')) as ShipSpec;
    const base = new Ship(psv);
    const crane = (s: Ship) => s.baseObjects.get('DeckCrane')!.weightInformation.lightweight;
    for (const g of [0.5, 2]) {
      const ship = new Ship(scaleShip(psv, { length: g, beam: g, depth: g }, { lightweight: 'volume' }));
      expect(crane(ship)).toBeCloseTo(crane(base) * g ** 3, 6);
      const fc = ship.floatingCondition();
      expect(fc.draft / ship.structure.hull.depth).toBeGreaterThan(0.5);
      expect(fc.draft / ship.structure.hull.depth).toBeLessThan(0.9);
    }
    // Default (Vessel.js): equipment keeps its mass; the half-size PSV cannot carry it and sinks.
    expect(() => new Ship(scaleShip(psv, { length: 0.5, beam: 0.5, depth: 0.5 })).floatingCondition()).toThrow(/sinks/);
  });

  it('rejects non-positive factors', () => {
    expect(() => scaleShip(barge, { length: 0 })).toThrow(/length factor must be a positive number/);
  });
});
