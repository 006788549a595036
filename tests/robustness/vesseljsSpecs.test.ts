/**
 * Minimal synthetic specifications reproducing what failed when the example specs of the Vessel.js repository
 * (shiplab/vesseljs, examples/ship_specs/*.json, not copied here) were read through parseShipSpec → Ship → toSpec →
 * weight → floatingCondition:
 * - barge.json, feedBarge.json, mississipiBarge.json: `waterlines: [0, 0, 1]` with rows [0, 0], [1, 1], [1, 1] — a
 *   repeated waterline (flat bottom, vertical sides) was rejected as "not strictly increasing";
 * - Cruise.json: decks with `xAft: 115` (= LOA) and `xFwd: 0` — the ends swapped — were rejected.
 * Expected numbers come from closed forms (box volumes and areas), not from the code under test.
 */
import { describe, expect, it } from 'vitest';
import { parseShipSpec } from '../../src/io/shipSpec.js';
import { SpecError } from '../../src/ship/spec.js';
import { Ship } from '../../src/ship/Ship.js';
import { Hull } from '../../src/ship/Hull.js';
import { hullHydrostatics } from '../../src/ship/hydrostatics.js';
import type { HydroWarning } from '../../src/warnings.js';

/** The barge layout of Vessel.js's barge.json (LOA 22.5, BOA 10, Depth 2.5) with one box object of mass `mass`. */
function barge(mass: number, decks: Record<string, unknown> = {}): Record<string, any> {
  return {
    attributes: {},
    designState: { calculationParameters: {}, objectOverrides: { common: { fullness: 0 } } },
    structure: {
      hull: {
        attributes: { LOA: 22.5, BOA: 10, Depth: 2.5, APP: 0 },
        halfBreadths: { waterlines: [0, 0, 1], stations: [0, 1], table: [[0, 0], [1, 1], [1, 1]] },
      },
      decks,
      bulkheads: {},
    },
    baseObjects: [{ id: 'Box', boxDimensions: { length: 2, breadth: 2, height: 1 }, weightInformation: { lightweight: mass, cg: [0, 0, 0.5] } }],
    derivedObjects: [{ id: 'B1', baseObject: 'Box', referenceState: { xCentre: 11.25, yCentre: 0, zBase: 1 } }],
  };
}

describe('repeated waterline (Vessel.js barge.json, feedBarge.json, mississipiBarge.json)', () => {
  it('loads unchanged, round-trips, and floats a box at T = m / (ρ L B)', () => {
    const raw = barge(200_000);
    const spec = parseShipSpec(raw);
    expect(spec).toEqual(raw);
    const ship = new Ship(spec);
    expect(ship.toSpec()).toEqual(raw);
    const fc = ship.floatingCondition();
    expect(fc.draft).toBeCloseTo(200_000 / (1025 * 22.5 * 10), 9);
  });

  it('hydrostatics of the step hull equal the box: V = LBT, KB = T/2, BMt = B²/12T, wetted area = LB + 2(L + B)T', () => {
    const hull = new Hull(barge(1).structure.hull);
    const [L, B, T] = [22.5, 10, 1.2];
    const h = hullHydrostatics(hull, T);
    expect(h.volume).toBeCloseTo(L * B * T, 9);
    expect(h.kb).toBeCloseTo(T / 2, 9);
    expect(h.bmt).toBeCloseTo((B * B) / (12 * T), 9);
    expect(h.cb).toBeCloseTo(1, 9);
    expect(h.wettedArea).toBeCloseTo(L * B + 2 * (L + B) * T, 6);
    expect(Number.isFinite(hull.halfBreadthAt(5, 0))).toBe(true);
  });

  it('a step between two different rows: a narrow keel box under a wide hull has V = L(b·h + B·(T − h))', () => {
    // waterlines [0, 0.25, 0.25, 1] of Depth 4: keel of half-breadth 1 up to 1 m, then half-breadth 3.
    const hull = new Hull({ attributes: { LOA: 10, BOA: 6, Depth: 4, APP: 0 }, halfBreadths: { waterlines: [0, 0.25, 0.25, 1], stations: [0, 1], table: [[1 / 3, 1 / 3], [1 / 3, 1 / 3], [1, 1], [1, 1]] } });
    const h = hullHydrostatics(hull, 3);
    expect(h.volume).toBeCloseTo(10 * (2 * 1 + 6 * 2), 9);
    expect(h.kb).toBeCloseTo((10 * 2 * 1 * 0.5 + 10 * 6 * 2 * 2) / h.volume, 9);
    // Wetted: bottom 10·2, keel sides 2·10·1, step face 10·(6 − 2), hull sides 2·10·2, ends 2·(2·1 + 6·2).
    expect(h.wettedArea).toBeCloseTo(20 + 20 + 40 + 40 + 28, 6);
  });

  it('a repeated station (vertical step in the plan) integrates as two boxes; three equal entries are refused', () => {
    const hull = new Hull({ attributes: { LOA: 20, BOA: 8, Depth: 4, APP: 0 }, halfBreadths: { waterlines: [0, 1], stations: [0, 0.5, 0.5, 1], table: [[0.5, 0.5, 1, 1], [0.5, 0.5, 1, 1]] } });
    const h = hullHydrostatics(hull, 2);
    expect(h.volume).toBeCloseTo(10 * 4 * 2 + 10 * 8 * 2, 9);
    expect(h.lcb).toBeCloseTo((10 * 4 * 2 * 5 + 10 * 8 * 2 * 15) / h.volume, 9);
    expect(h.waterplaneArea).toBeCloseTo(10 * 4 + 10 * 8, 9);
    expect(hull.halfBreadthAt(9.5, 1)).toBe(2);
    expect(hull.halfBreadthAt(10.5, 1)).toBe(4);
    const raw = barge(1);
    raw.structure.hull.halfBreadths = { waterlines: [0, 0, 0, 1], stations: [0, 1], table: [[0, 0], [1, 1], [1, 1], [1, 1]] };
    expect(() => parseShipSpec(raw)).toThrow(SpecError);
    expect(() => parseShipSpec(raw)).toThrow(/waterlines\[2\]/);
  });

  it('still refuses a waterline below its predecessor and a table spanning nothing', () => {
    const raw = barge(1);
    raw.structure.hull.halfBreadths.waterlines = [0, 0.5, 0.4];
    expect(() => parseShipSpec(raw)).toThrow(/waterlines\[2\]: must not be less than the previous entry 0.5/);
    raw.structure.hull.halfBreadths.waterlines = [0.5, 0.5, 0.5];
    expect(() => parseShipSpec(raw)).toThrow(SpecError);
    raw.structure.hull.halfBreadths = { waterlines: [0.5, 0.5], stations: [0, 1], table: [[1, 1], [1, 1]] };
    expect(() => parseShipSpec(raw)).toThrow(/span nothing/);
  });
});

describe('deck with its ends swapped (Vessel.js Cruise.json: xAft = LOA, xFwd = 0)', () => {
  const deck = (xAft: number, xFwd: number) => ({ Main: { zFloor: 2, thickness: 0.02, xAft, xFwd, yCentre: 0, breadth: 10, density: 7850 } });

  it('loads with a spec.deck-reversed warning and weighs what the same deck weighs the right way round: L·B·t·ρ', () => {
    const warnings: HydroWarning[] = [];
    const raw = barge(100_000, deck(22.5, 0));
    const spec = parseShipSpec(raw, { onWarning: (w) => warnings.push(w) });
    expect(warnings.map((w) => w.code)).toEqual(['spec.deck-reversed']);
    expect(warnings[0]!.message).toMatch(/structure\.decks\.Main\.xFwd/);
    const reversed = new Ship(spec);
    expect(reversed.toSpec()).toEqual(raw);
    const upright = new Ship(parseShipSpec(barge(100_000, deck(0, 22.5))));
    const expectedDeck = 22.5 * 10 * 0.02 * 7850;
    expect(reversed.weight().mass).toBeCloseTo(100_000 + expectedDeck, 6);
    expect(reversed.weight().mass).toBeCloseTo(upright.weight().mass, 9);
    expect(reversed.weight().cg.x).toBeCloseTo(upright.weight().cg.x, 9);
  });

  it('an end outside the hull (xFwd = −1) is still an error naming the path', () => {
    expect(() => parseShipSpec(barge(1, deck(0, -1)))).toThrow(/structure\.decks\.Main\.xFwd: must be ≥ xAft \(0\)/);
  });
});

describe('specification text saved with a byte-order mark', () => {
  it('parses the same as without it (JSON.parse alone refuses the BOM)', () => {
    const text = JSON.stringify(barge(1000));
    expect(() => JSON.parse(`\uFEFF${text}`)).toThrow();
    expect(parseShipSpec(`\uFEFF${text}`)).toEqual(parseShipSpec(text));
  });
});
