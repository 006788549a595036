import { describe, expect, it } from 'vitest';
import { parseShipSpec } from '../../src/io/shipSpec.js';
import { SpecError, type ShipSpec } from '../../src/ship/spec.js';
import { Ship } from '../../src/ship/Ship.js';
import { Hull } from '../../src/ship/Hull.js';
import type { HydroWarning } from '../../src/warnings.js';
import { thrown } from '../helpers/thrown.js';

/** A small valid specification, rebuilt for every test so that each can break one field. */
function valid(): Record<string, any> {
  return {
    attributes: {},
    designState: {
      calculationParameters: { LWL_design: 20, Draft_design: 2, Cb_design: 0.6, speed: 8, K: 0.032 },
      objectOverrides: { common: { fullness: 0.5 }, derivedByID: { T1: { fullness: 0.25 } } },
    },
    structure: {
      hull: {
        attributes: { LOA: 20, BOA: 6, Depth: 4, APP: 0 },
        halfBreadths: {
          waterlines: [0, 0.25, 0.5, 0.75, 1],
          stations: [0, 0.5, 1],
          table: [
            [0.2, 0.8, 0],
            [0.5, 0.9, 0.1],
            [0.7, 1, 0.2],
            [0.8, 1, 0.3],
            [0.8, 1, 0.35],
          ],
        },
      },
      decks: { Main: { zFloor: 3.99, thickness: 0.01, xAft: 0, xFwd: 20, yCentre: 0, breadth: 6, density: 7850 } },
      bulkheads: { B1: { xAft: 10, thickness: 0.01, density: 7850 } },
    },
    baseObjects: [
      {
        id: 'Tank',
        boxDimensions: { length: 2, breadth: 2, height: 1 },
        baseState: { fullness: 0 },
        weightInformation: {
          lightweight: 500,
          contentDensity: 1000,
          volumeCapacity: 4,
          fullnessCGMapping: { fullnesses: [0, 1], cgs: [[0, 0, 0.5], [0, 0, 0.5]] },
        },
      },
    ],
    derivedObjects: [{ id: 'T1', baseObject: 'Tank', referenceState: { xCentre: 10, yCentre: 0, zBase: 0.5 } }],
  };
}


describe('parseShipSpec: valid input', () => {
  it('returns an equal deep copy', () => {
    const spec = valid();
    const parsed = parseShipSpec(spec);
    expect(parsed).toEqual(spec);
    expect(parsed).not.toBe(spec);
    expect(parsed.structure.hull.halfBreadths.table).not.toBe(spec.structure.hull.halfBreadths.table);
  });
  it('accepts JSON text', () => {
    expect(parseShipSpec(JSON.stringify(valid()))).toEqual(valid());
  });
  it('accepts the absence of optional fields (prismaticLengthRatio, bulb, decks, bulkheads, designState, boxDimensions)', () => {
    const spec = valid();
    delete spec.designState;
    delete spec.attributes;
    delete spec.structure.decks;
    delete spec.structure.bulkheads;
    delete spec.baseObjects[0].boxDimensions;
    delete spec.baseObjects[0].baseState;
    const ship = new Ship(parseShipSpec(spec));
    expect(ship.toSpec()).toEqual(spec);
    // No K in the design state: the hull steel is 0, only the tank counts (lightweight, no fullness in its state).
    expect(ship.weight().mass).toBe(500);
  });
  it('keeps unknown keys (header, style, capabilities) through the round trip', () => {
    const spec = valid();
    spec.header = { author: ['someone'] };
    spec.structure.hull.style = { opacity: 0.5 };
    spec.baseObjects[0].capabilities = { pump: true };
    expect(new Ship(parseShipSpec(spec)).toSpec()).toEqual(spec);
  });
  it('accepts blank "" numbers as Vessel.js files write them', () => {
    const spec = valid();
    spec.designState.calculationParameters.speed = '';
    spec.designState.objectOverrides.common.fullness = '';
    delete spec.designState.objectOverrides.derivedByID; // let the blank common fullness reach the tank
    const parsed = parseShipSpec(spec);
    // Kept as written (round trip), and read as 0, which is what Vessel.js's arithmetic makes of "".
    expect(parsed.designState!.calculationParameters!.speed).toBe('');
    const ship = new Ship(parsed);
    expect(ship.designState.parameter('speed', 99)).toBe(99); // blank is "not given": the caller's fallback
    expect(ship.designState.parameter('speed')).toBe(0);
    const steelAt = (speed: number | ''): { mass: number; cg: { x: number } } => {
      const s = valid();
      s.designState.calculationParameters.speed = speed;
      const sh = new Ship(parseShipSpec(s));
      return sh.structure.hullSteel(sh.designState)!;
    };
    // Hull steel (Watson–Gilfillan): the speed only moves its LCG; Fn = 0 gives LCG = 0.516 L − 0.15 L/100 from
    // the aft end, 0.5145 × 20 m = 10.29 m, and blank speed gives exactly that, not the value at 8 kn.
    expect(steelAt('').cg.x).toBeCloseTo(0.5145 * 20, 12);
    expect(steelAt('')).toEqual(steelAt(0));
    const fn8 = (8 * 1852) / 3600 / Math.sqrt(9.81 * 20);
    expect(steelAt(8).cg.x).toBeCloseTo(0.5 * 20 + ((9.7 - 45 * fn8) * 20) / 100 - 0.15 * 0.2, 12);
    // Blank common fullness: the tank (4 m³ of 1000 kg/m³ content) is empty, so the ship weighs as at fullness 0
    // and 4000 kg less than full.
    const massAt = (fullness: number | ''): number => {
      const s = valid();
      s.designState.objectOverrides = { common: { fullness } };
      const sh = new Ship(parseShipSpec(s));
      return sh.weight(sh.designState).mass;
    };
    expect(ship.weight(ship.designState).mass).toBe(massAt(0));
    expect(massAt(1) - massAt('')).toBeCloseTo(1000 * 4, 6);
  });
  it('accepts an inline base object in a derived object, as Vessel.js', () => {
    const spec = valid();
    spec.derivedObjects.push({
      id: 'Crane',
      baseObject: { id: 'CraneBase', boxDimensions: { length: 1, breadth: 1, height: 6 }, weightInformation: { lightweight: 8000 } },
      referenceState: { xCentre: 5, yCentre: 0, zBase: 4 },
    });
    const ship = new Ship(parseShipSpec(spec));
    expect(ship.toSpec()).toEqual(spec);
    const crane = ship.weightComponents().find((c) => c.name === 'Crane')!;
    expect(crane.mass).toBe(8000);
    expect(crane.cg).toEqual({ x: 5, y: 0, z: 7 }); // no cg given: the box centre
  });

  it('warns about a repeated derived object id and lets the later entry win, as Vessel.js', () => {
    const spec = valid();
    spec.derivedObjects.push({ id: 'T1', baseObject: 'Tank', referenceState: { xCentre: 4, yCentre: 0, zBase: 0.5 } });
    const warnings: HydroWarning[] = [];
    const ship = new Ship(spec as ShipSpec, { onWarning: (w) => warnings.push(w) });
    expect(warnings.map((w) => w.code)).toContain('spec.duplicate-id');
    expect(warnings.find((w) => w.code === 'spec.duplicate-id')!.message).toBe(
      'derivedObjects[1].id: derived object id "T1" is used before; as in Vessel.js this entry replaces the earlier one in weights and overrides. Give it a unique id.',
    );
    expect(ship.derivedObjects.length).toBe(2);
    expect(ship.weighedObjects.map((o) => o.referenceState.xCentre)).toEqual([4]);
    expect(ship.toSpec()).toEqual(spec);
  });
});

describe('parseShipSpec: bad input names the JSON path and the rule', () => {
  const cases: { name: string; edit: (s: Record<string, any>) => void; path: string; message: string }[] = [
    {
      name: 'missing required hull length',
      edit: (s) => delete s.structure.hull.attributes.LOA,
      path: 'structure.hull.attributes.LOA',
      message: 'structure.hull.attributes.LOA: is required and missing; it must be a finite number > 0.',
    },
    {
      name: 'missing hull',
      edit: (s) => delete s.structure.hull,
      path: 'structure.hull',
      message: 'structure.hull: is required and missing. Add the hull with attributes and halfBreadths.',
    },
    {
      name: 'missing derivedObjects',
      edit: (s) => delete s.derivedObjects,
      path: 'derivedObjects',
      message: 'derivedObjects: is required and missing; it must be an array (possibly empty).',
    },
    {
      name: 'non-numeric offset',
      edit: (s) => (s.structure.hull.halfBreadths.table[3][2] = 'abc'),
      path: 'structure.hull.halfBreadths.table[3][2]',
      message: 'structure.hull.halfBreadths.table[3][2]: must be a half-breadth ≥ 0 (fraction of BOA/2) or null for "no hull" (found "abc").',
    },
    {
      name: 'negative offset',
      edit: (s) => (s.structure.hull.halfBreadths.table[1][0] = -0.1),
      path: 'structure.hull.halfBreadths.table[1][0]',
      message: 'structure.hull.halfBreadths.table[1][0]: must be a half-breadth ≥ 0 (fraction of BOA/2) or null for "no hull" (found -0.1).',
    },
    {
      name: 'negative beam',
      edit: (s) => (s.structure.hull.attributes.BOA = -6),
      path: 'structure.hull.attributes.BOA',
      message: 'structure.hull.attributes.BOA: must be a finite number > 0 (found -6).',
    },
    {
      name: 'negative box dimension',
      edit: (s) => (s.baseObjects[0].boxDimensions.length = -2),
      path: 'baseObjects[0].boxDimensions.length',
      message: 'baseObjects[0].boxDimensions.length: must be a finite number ≥ 0 (found -2).',
    },
    {
      name: 'empty table',
      edit: (s) => (s.structure.hull.halfBreadths.table = []),
      path: 'structure.hull.halfBreadths.table',
      message:
        'structure.hull.halfBreadths.table: must have one row per waterline (5 rows) (found "0 rows"). Each row lists the half-breadths of one waterline at every station.',
    },
    {
      name: 'table of nulls only',
      edit: (s) => (s.structure.hull.halfBreadths.table = s.structure.hull.halfBreadths.table.map((row: unknown[]) => row.map(() => null))),
      path: 'structure.hull.halfBreadths.table',
      message: 'structure.hull.halfBreadths.table: must contain at least one half-breadth that is not null (found [[null,null,null],[null,null,null],[null,null,null],[null...).',
    },
    {
      name: 'short table row',
      edit: (s) => s.structure.hull.halfBreadths.table[2].pop(),
      path: 'structure.hull.halfBreadths.table[2]',
      message: 'structure.hull.halfBreadths.table[2]: must have one entry per station (3 entries) (found "2 entries").',
    },
    {
      name: 'waterlines not increasing',
      edit: (s) => (s.structure.hull.halfBreadths.waterlines[2] = 0.2),
      path: 'structure.hull.halfBreadths.waterlines[2]',
      message: 'structure.hull.halfBreadths.waterlines[2]: must not be less than the previous entry 0.25 (waterline heights (fractions of Depth) increase; two equal entries make a step) (found 0.2).',
    },
    {
      name: 'unknown base object',
      edit: (s) => (s.derivedObjects[0].baseObject = 'Nope'),
      path: 'derivedObjects[0].baseObject',
      message: 'derivedObjects[0].baseObject: must name an existing base object (found "Nope"). Add a base object with that id to baseObjects or correct the id.',
    },
    {
      name: 'bad radius of gyration',
      edit: (s) => (s.attributes.radiiOfGyration = { kxx: 3, kyy: -1, kzz: 4 }),
      path: 'attributes.radiiOfGyration.kyy',
      message: 'attributes.radiiOfGyration.kyy: must be a finite number > 0 (found -1).',
    },
    {
      name: 'missing lightweight',
      edit: (s) => delete s.baseObjects[0].weightInformation.lightweight,
      path: 'baseObjects[0].weightInformation.lightweight',
      message: 'baseObjects[0].weightInformation.lightweight: is required and missing; it must be a finite number ≥ 0.',
    },
    {
      name: 'fullness above 1 in an override',
      edit: (s) => (s.designState.objectOverrides.derivedByID.T1.fullness = 1.5),
      path: 'designState.objectOverrides.derivedByID.T1.fullness',
      message: 'designState.objectOverrides.derivedByID.T1.fullness: must be a finite number ≥ 0 ≤ 1 (or "") (found 1.5).',
    },
    {
      name: 'deck ending aft of its start',
      edit: (s) => (s.structure.decks.Main.xFwd = -1),
      path: 'structure.decks.Main.xFwd',
      message: 'structure.decks.Main.xFwd: must be ≥ xAft (0) (found -1).',
    },
    {
      name: 'reference state with a string',
      edit: (s) => (s.derivedObjects[0].referenceState.zBase = '0.5'),
      path: 'derivedObjects[0].referenceState.zBase',
      message: 'derivedObjects[0].referenceState.zBase: must be a finite number (found "0.5").',
    },
  ];
  for (const c of cases) {
    it(c.name, () => {
      const spec = valid();
      c.edit(spec);
      const error = thrown(() => parseShipSpec(spec), SpecError);
      expect(error.path).toBe(c.path);
      expect(error.message).toBe(c.message);
      expect(error.rule.length).toBeGreaterThan(0);
      // The same check runs when a Ship is built from unvalidated JSON.
      expect(() => new Ship(spec as ShipSpec)).toThrow(SpecError);
    });
  }
  it('puts the file name first when given', () => {
    const spec = valid();
    spec.structure.hull.attributes.Depth = 0;
    const error = thrown(() => parseShipSpec(spec, { fileName: 'ship.json' }), SpecError);
    expect(error.message).toBe('ship.json: structure.hull.attributes.Depth: must be a finite number > 0 (found 0).');
    expect(error.fileName).toBe('ship.json');
  });
  it('rejects bad JSON text and non-objects at the root', () => {
    expect(thrown(() => parseShipSpec('{ "structure": '), SpecError).path).toBe('');
    expect(thrown(() => parseShipSpec([1, 2]), SpecError).message).toBe('(root): must be a JSON object with structure, baseObjects and derivedObjects (found [1,2]).');
  });
  it('quotes keys that are not identifiers in the path', () => {
    const spec = valid();
    spec.designState.objectOverrides.derivedByID = { 'Tank 1': { fullness: 'full' } };
    expect(thrown(() => parseShipSpec(spec), SpecError).path).toBe('designState.objectOverrides.derivedByID["Tank 1"].fullness');
  });
  it('validates a hull given directly to new Hull', () => {
    const spec = valid();
    spec.structure.hull.halfBreadths.stations = [0];
    const error = thrown(() => new Hull(spec.structure.hull), SpecError);
    expect(error.path).toBe('structure.hull.halfBreadths.stations');
  });
});
