// The panel-method study kind (src/simulation/study/bem.ts): cells of hulls × drafts × periods merged back into one
// database per hull and draft equal to one serial solveBem bit for bit; a cell's payload does not depend on the
// order of the runs or on the worker (separate loads); the payload round trip is exact; the draft moves the hull
// (displacement ρ∇ against the offsets table's hydrostatics, the box mesh's L·B·T); bad case blocks are field-named
// study.invalid errors.
import { describe, expect, it } from 'vitest';
import { readFileSync } from 'node:fs';
import { join, resolve } from 'node:path';
import { bemDatabaseStem, bemStudy, mergeBemCells } from '../../../src/simulation/study/bem.js';
import { bemConditionKey, type BemCase } from '../../../src/simulation/study/bemCase.js';
import { decodeDatabaseData, encodeDatabaseData } from '../../../src/simulation/study/bemPayload.js';
import type { CellOutput, Study, StudyCell } from '../../../src/simulation/study/kind.js';
import { bemStudyOf, cellsOf, fileContext } from './bemHelpers.js';
import { databaseData, type DatabaseData } from '../../../src/hydro/databaseParts.js';
import { solveBem } from '../../../src/hydro/bem/solver.js';
import { meshFromHull } from '../../../src/hydro/mesh/fromHull.js';
import { bodiesExtent, deepWaterDepth } from '../../../src/hydro/bem/deepWater.js';
import { hullHydrostatics } from '../../../src/ship/hydrostatics.js';
import { Ship } from '../../../src/ship/Ship.js';
import { Environment } from '../../../src/environment/environment.js';
import { parseShipSpec } from '../../../src/io/shipSpec.js';
import { writeWamit } from '../../../src/io/wamitWrite.js';
import { parseGdf } from '../../../src/io/mesh.js';
import { readCapytaineDataset } from '../../../src/io/capytaine.js';
import { VesselHydroError } from '../../../src/errors.js';

const root = resolve(import.meta.dirname, '../../..');
const BARGE = 'specs/barge.json';
const BOX = 'tests/fixtures/study-bem/box.gdf';

async function runAll(study: Study, c: BemCase, cells: readonly StudyCell[]): Promise<Map<number, CellOutput>> {
  const out = new Map<number, CellOutput>();
  for (const cell of cells) out.set(cell.index, await bemStudy.run(c, cell, study));
  return out;
}

function inIndexOrder(cells: readonly StudyCell[], outputs: Map<number, CellOutput>): { cell: StudyCell; output: CellOutput }[] {
  return cells.map((cell) => ({ cell, output: outputs.get(cell.index)! }));
}

const bytesOf = (data: DatabaseData): Buffer => Buffer.from(encodeDatabaseData(data));

// the barge at one draft, periods given unsorted, mean drift and the ω = 0 / ∞ limits: every part of a database
const serialStudy = bemStudyOf({ draft: [2], period: [6, 3.5, 9] }, {
  hulls: { barge: { spec: BARGE, panelSize: 4 } },
  headings: [180, 135],
  meanDrift: true,
  frequencyLimits: true,
});

describe('bem study: cells merged against one serial solve', () => {
  it('merges the cells of one hull and draft into the serial solveBem database bit for bit (limits, mean drift, WAMIT text), each cell\'s progress rising to 1', async () => {
    const c = await bemStudy.load(serialStudy, fileContext());
    const cells = cellsOf(serialStudy);
    const outputs = new Map<number, CellOutput>();
    for (const cell of cells) {
      const fractions: number[] = [];
      outputs.set(cell.index, await bemStudy.run(c, cell, serialStudy, (f) => fractions.push(f)));
      // progress rises to 1 over the cell's steps (setup, its period, the limits on the shortest period's cell)
      expect(fractions.length).toBe(cell.values.period === 3.5 ? 3 : 2);
      expect(fractions.at(-1)).toBe(1);
      expect(fractions.every((f, i) => i === 0 || f > fractions[i - 1]!)).toBe(true);
    }
    const merged = mergeBemCells(serialStudy, inIndexOrder(cells, outputs));
    expect([...merged.keys()]).toEqual(['barge_T2']);
    const db = merged.get('barge_T2')!;
    const body = c.conditions.get(bemConditionKey('barge', 2))!.body;
    const serial = solveBem([body], { periods: [3.5, 6, 9], headings: [Math.PI, (135 * Math.PI) / 180], meanDrift: true, frequencyLimits: true });
    expect(db.addedMassZeroFrequencyFlat).not.toBeNull();
    expect(db.meanDriftData).not.toBeNull();
    expect(bytesOf(databaseData(db)).equals(bytesOf(databaseData(serial)))).toBe(true);
    expect(writeWamit(db)).toEqual(writeWamit(serial));
  }, 60_000);

  it('gives each cell the same payload bytes in any run order and split over separate loads (shards)', async () => {
    const cells = cellsOf(serialStudy);
    const one = await runAll(serialStudy, await bemStudy.load(serialStudy, fileContext()), cells);
    // two "shards", each with its own load, running their cells backwards
    const shards = [cells.filter((cell) => cell.index % 2 === 0).reverse(), cells.filter((cell) => cell.index % 2 === 1).reverse()];
    for (const shard of shards) {
      const other = await runAll(serialStudy, await bemStudy.load(serialStudy, fileContext()), shard);
      for (const cell of shard) {
        expect(Buffer.from(other.get(cell.index)!.payload!).equals(Buffer.from(one.get(cell.index)!.payload!))).toBe(true);
        expect(other.get(cell.index)!.values).toEqual(one.get(cell.index)!.values);
      }
    }
  }, 60_000);

  it('solves each cell with the study\'s whole period range, so finite depth switches to deep water as the serial solve does', async () => {
    // 500 m is deep water for the box at 3 s alone (deepWaterDepth 379 m) but not with 5 s in the run (749 m)
    const study = bemStudyOf({ period: [5, 3] }, { hulls: { box: { mesh: BOX } }, headings: [180], depth: 500 });
    const c = await bemStudy.load(study, fileContext());
    const cells = cellsOf(study);
    const db = mergeBemCells(study, inIndexOrder(cells, await runAll(study, c, cells))).get('box')!;
    const body = c.conditions.get(bemConditionKey('box', null))!.body;
    const extent = bodiesExtent([body.mesh]);
    expect([deepWaterDepth(3, 9.81, extent), deepWaterDepth(5, 9.81, extent)].map(Math.round)).toEqual([379, 749]);
    const options = { headings: [Math.PI], depth: 500 };
    const serial = solveBem([body], { ...options, periods: [3, 5] });
    expect(bytesOf(databaseData(db)).equals(bytesOf(databaseData(serial)))).toBe(true);
    const alone = solveBem([body], { ...options, periods: [3] });
    expect(alone.addedMassAt(3, 'heave', 'heave')).not.toBe(db.addedMassAt(3, 'heave', 'heave'));
  }, 30_000);

  it('reports the cell values from its part of the database (panel count, ρ∇, A33, B33, |X3| at the first heading)', async () => {
    const study = bemStudyOf({ period: [5] }, { hulls: { box: { mesh: BOX } }, headings: [90, 0] });
    const c = await bemStudy.load(study, fileContext());
    const [cell] = cellsOf(study);
    const out = await bemStudy.run(c, cell!, study);
    const db = mergeBemCells(study, [{ cell: cell!, output: out }]).get('box')!;
    expect(bemStudy.columns(study).map((col) => col.name)).toEqual(['panels', 'displacement [kg]', 'A33 [kg]', 'B33 [kg/s]', '|X3| at 90 deg [N/m]', 'A55 [kg·m²]', 'B55 [kg·m²/s]', '|X5| at 90 deg [N·m/m]']);
    expect(out.values.panels).toBe(38); // the box.gdf's 62 panels less the 10 of its top and the 14 of its 1 m freeboard
    expect(out.values['displacement [kg]']).toBeCloseTo(1025 * 10 * 4 * 2, 6);
    expect(out.values['A33 [kg]']).toBe(db.addedMassAt(5, 'heave', 'heave'));
    expect(out.values['B33 [kg/s]']).toBe(db.dampingAt(5, 'heave', 'heave'));
    const x = db.excitationAt(5, Math.PI / 2, 'heave');
    expect(out.values['|X3| at 90 deg [N/m]']).toBe(Math.hypot(x.re, x.im));
    expect(out.values['|X3| at 90 deg [N/m]']).not.toBe(Math.hypot(db.excitationAt(5, 0, 'heave').re, db.excitationAt(5, 0, 'heave').im));
  }, 30_000);
});

describe('bem study: hulls × drafts', () => {
  const study = bemStudyOf({ hull: ['barge', 'box'], draft: [1, 1.5], period: [4, 7] }, {
    hulls: { barge: { spec: BARGE, panelSize: 4 }, box: { mesh: BOX } },
    headings: [180],
    depth: 40,
    rho: 1000,
  });
  let merged: Record<string, string | Uint8Array> = {};
  let outputs = new Map<number, CellOutput>();

  it('gives four databases named after hull and draft, with .4 / .mmx where the mass is known', async () => {
    const cells = cellsOf(study);
    outputs = await runAll(study, await bemStudy.load(study, fileContext()), cells);
    merged = await bemStudy.merge!(study, inIndexOrder(cells, outputs));
    const stems = ['barge/barge_T1', 'barge/barge_T1p5', 'box/box_T1', 'box/box_T1p5'];
    const expected = stems.flatMap((s) => [`${s}.1`, `${s}.3`, `${s}.hst`, `${s}.nc`, ...(s.startsWith('barge') ? [`${s}.4`, `${s}.mmx`] : [])]);
    expect(Object.keys(merged).sort()).toEqual(expected.sort());
    expect(bemDatabaseStem('barge', 1.5)).toBe('barge_T1p5');
    const nc = await readCapytaineDataset(merged['box/box_T1p5.nc'] as Uint8Array);
    expect(Array.from(nc.periods)).toEqual([4, 7]);
    expect(nc.bodies[0]!.name).toBe('box');
  }, 60_000);

  it('moves each hull to the cell\'s draft: ρ∇ is the offsets table\'s displacement (spec) and ρ·L·B·T (box mesh), m = ρ∇, z_G = KG − T', async () => {
    const ship = new Ship(parseShipSpec(readFileSync(join(root, BARGE), 'utf8')));
    const kg = ship.floatingCondition().kg;
    const databases = mergeBemCells(study, inIndexOrder(cellsOf(study), outputs));
    for (const cell of cellsOf(study)) {
      const draft = cell.values.draft as number;
      const value = outputs.get(cell.index)!.values['displacement [kg]'] as number;
      if (cell.values.hull === 'barge') {
        expect(Math.abs(value / hullHydrostatics(ship.structure.hull, draft, new Environment({ rho: 1000 })).displacement - 1)).toBeLessThan(1e-12);
        const m = databases.get(bemDatabaseStem('barge', draft))!.bodies[0]!.massMatrix!;
        expect(m[0]![0]!).toBe(value);
        expect(m[0]![4]! / m[0]![0]!).toBeCloseTo(kg - draft, 10);
      } else {
        expect(Math.abs(value / (1000 * 10 * 4 * draft) - 1)).toBeLessThan(1e-12);
        expect(databases.get(bemDatabaseStem('box', draft))!.bodies[0]!.massMatrix).toBeNull();
      }
    }
    // heave restoring ρ g A_wp does not change with the draft of a wall-sided hull; the .hst says so
    const c33 = (stem: string): number => databases.get(stem)!.restoringAt('heave', 'heave');
    expect(c33('box_T1')).toBeCloseTo(1000 * 9.81 * 40, 4);
    expect(c33('box_T1p5')).toBeCloseTo(1000 * 9.81 * 40, 4);
    expect(c33('barge_T1')).toBeCloseTo(1000 * 9.81 * 42 * 8, 3);
    expect(merged['box/box_T1.hst']).not.toEqual(merged['box/box_T1p5.hst']); // C44, C55 change with the draft
  });
});

describe('bem study: defaults', () => {
  it('takes a spec whose weight model sinks it when the case gives its kg', async () => {
    const study = bemStudyOf({ draft: [2], period: [6] }, { hulls: { barge: { spec: 'heavy.json', kg: 2 } }, headings: [180] });
    const c = await bemStudy.load(study, fileContext({ 'heavy.json': heavyBarge() }));
    expect(c.conditions.get(bemConditionKey('barge', 2))!.body.centerOfGravity![2]).toBe(0);
  });

  it('meshes a spec hull without a draft axis at its design draft (ρ∇ = the ship\'s mass) with panels of LOA / 20', async () => {
    const study = bemStudyOf({ period: [6] }, { hulls: { barge: { spec: BARGE } }, headings: [180] });
    const c = await bemStudy.load(study, fileContext());
    const condition = c.conditions.get(bemConditionKey('barge', null))!;
    const ship = new Ship(parseShipSpec(readFileSync(join(root, BARGE), 'utf8')));
    const fc = ship.floatingCondition();
    expect(condition.draft).toBe(fc.draft);
    expect(Math.abs(condition.displacement / fc.mass - 1)).toBeLessThan(1e-9);
    expect(condition.body.mesh.panelCount).toBe(meshFromHull(ship, { draft: fc.draft, panelSize: 2.1 }).panelCount); // 42 m / 20
    expect(condition.body.mesh.panelCount).not.toBe(meshFromHull(ship, { draft: fc.draft, panelSize: 2.5 }).panelCount);
    expect(bemDatabaseStem('barge', null)).toBe('barge');
  });
});

/** The box of box.gdf as an ASCII STL (two triangles per panel), whole: 1 m above the waterline too. */
function boxStl(): string {
  const mesh = parseGdf(readFileSync(join(root, BOX), 'utf8'), { offset: [0, 0, -1] }); // read wholly under water, then put back
  const v = (i: number): string => `vertex ${mesh.vertices[3 * i]} ${mesh.vertices[3 * i + 1]} ${mesh.vertices[3 * i + 2]! + 1}`;
  const facets: string[] = [];
  for (let p = 0; p < mesh.panelCount; p++) {
    const [a, b, c, d] = Array.from(mesh.panels.subarray(4 * p, 4 * p + 4));
    for (const tri of [[a, b, c], [a, c, d]]) facets.push(`facet normal 0 0 0\nouter loop\n${tri.map((i) => v(i!)).join('\n')}\nendloop\nendfacet`);
  }
  return `solid box\n${facets.join('\n')}\nendsolid box\n`;
}

describe('bem study: other hulls and mesh formats', () => {
  it('takes a curved spec hull (the PSV) and an STL of the whole box to each draft: ρ∇ from the offsets table and ρ·L·B·T', async () => {
    const drafts = [2.5, 5, 6.2];
    const study = bemStudyOf({ draft: drafts, period: [8] }, { hulls: { psv: { spec: 'specs/psv.json', panelSize: 2 } }, headings: [180] });
    const c = await bemStudy.load(study, fileContext());
    const psv = new Ship(parseShipSpec(readFileSync(join(root, 'specs/psv.json'), 'utf8')));
    for (const draft of drafts) {
      const ship = c.conditions.get(bemConditionKey('psv', draft))!;
      expect(Math.abs(ship.displacement / hullHydrostatics(psv.structure.hull, draft).displacement - 1)).toBeLessThan(1e-6);
    }
    const boxStudy = bemStudyOf({ draft: [1.5, 2.5], period: [8] }, { hulls: { box: { mesh: 'box.stl' } }, headings: [180] });
    const box = await bemStudy.load(boxStudy, fileContext({ 'box.stl': boxStl() }));
    for (const draft of [1.5, 2.5]) {
      const condition = box.conditions.get(bemConditionKey('box', draft))!;
      expect(Math.abs(condition.displacement / (1025 * 40 * draft) - 1)).toBeLessThan(1e-12);
      expect(condition.body.mesh.panelCount).toBe(2 * (draft === 1.5 ? 38 : 52)); // two triangles per panel of the .gdf's
    }
  });
});

describe('bem study: merge of incomplete or corrupt cells', () => {
  it('names a hull and draft that lacks a period (study.incomplete) and a cell without a part (study.corrupt-payload)', async () => {
    const study = bemStudyOf({ draft: [1.5], period: [4, 6] }, { hulls: { box: { mesh: BOX } }, headings: [180] });
    const cells = cellsOf(study);
    const outputs = await runAll(study, await bemStudy.load(study, fileContext()), cells);
    const all = inIndexOrder(cells, outputs);
    expect([...mergeBemCells(study, all).keys()]).toEqual(['box_T1p5']);
    const missing = await errorOf(() => mergeBemCells(study, all.slice(1)));
    expect([missing.code, missing.field]).toEqual(['study.incomplete', 'cells']);
    expect(missing.message).toContain('period 4 s');
    const bare = await errorOf(() => mergeBemCells(study, [all[0]!, { cell: all[1]!.cell, output: { values: all[1]!.output.values } }]));
    expect(bare.code).toBe('study.corrupt-payload');
    const cut = await errorOf(() => mergeBemCells(study, [all[0]!, { cell: all[1]!.cell, output: { ...all[1]!.output, payload: all[1]!.output.payload!.subarray(0, 100) } }]));
    expect(cut.code).toBe('study.corrupt-payload');
  }, 30_000);
});

describe('bem study: payload', () => {
  it('round-trips every bit (−0, NaN, subnormals, ±∞, two bodies, field points) and refuses corrupt bytes', () => {
    const odd = [-0, Number.NaN, 5e-324, Infinity, -Infinity, 1 / 3, -1e300];
    const f = (n: number, k = 0): Float64Array => Float64Array.from({ length: n }, (_, i) => odd[(i + k) % odd.length]! * (i + 1));
    const n = 12;
    const data: DatabaseData = {
      periods: Float64Array.of(3, 7), headings: Float64Array.of(0, -0, 1), dofCount: n,
      addedMass: [f(n * n), f(n * n, 1)], damping: [f(n * n, 2), f(n * n, 3)], excitation: f(2 * 3 * n * 2), restoring: f(n * n, 4),
      addedMassZeroFrequency: null, addedMassInfiniteFrequency: f(n * n, 5),
      meanDrift: { values: f(2 * 3 * n), method: 'far-field', momentReference: 'earth-origin' },
      bodies: [{ name: 'a', origin: [-0, 1, Number.NaN], massMatrix: Array.from({ length: 6 }, (_, i) => Array.from(f(6, i))) }, { name: 'b ∞', origin: [0, 0, 0], massMatrix: null }],
      fieldPoints: { points: f(6), rho: 1025, g: -0, diffraction: f(2 * 3 * 2 * 2), radiation: f(2 * n * 2 * 2), lidEpsilon: f(2) },
    };
    const bytes = encodeDatabaseData(data);
    const back = decodeDatabaseData(bytes);
    expect(Buffer.from(encodeDatabaseData(back)).equals(Buffer.from(bytes))).toBe(true);
    const bits = (a: ArrayLike<number>): string => Buffer.from(Float64Array.from(a).buffer).toString('hex');
    expect(bits(back.addedMass[1]!)).toBe(bits(data.addedMass[1]!));
    expect(bits(back.fieldPoints!.lidEpsilon!)).toBe(bits(data.fieldPoints!.lidEpsilon!));
    expect(bits(back.bodies[0]!.origin)).toBe(bits(data.bodies[0]!.origin));
    expect(Object.is(back.fieldPoints!.g, -0)).toBe(true);
    expect(back.bodies[1]).toEqual({ name: 'b ∞', origin: [0, 0, 0], massMatrix: null });
    expect(back.addedMassZeroFrequency).toBeNull();
    expect(back.meanDrift!.momentReference).toBe('earth-origin');
    const bad = [bytes.subarray(0, bytes.length - 1), Uint8Array.from([...bytes, 0]), Uint8Array.from(bytes, (b, i) => (i === 0 ? 0 : b)), Uint8Array.from(bytes, (b, i) => (i === 4 ? 2 : b)), Uint8Array.from(bytes, (b, i) => (i === 12 ? 0x20 : b)), new Uint8Array(5)];
    for (const b of bad) expect(() => decodeDatabaseData(b)).toThrow(expect.objectContaining({ code: 'study.corrupt-payload' }));
  });
});

/** The barge with a main deck 1000 times too dense: its weight model sinks it (no design floating condition). */
function heavyBarge(): string {
  const spec = JSON.parse(readFileSync(join(root, BARGE), 'utf8')) as { structure: { decks: { MainDeck: { density: number } } } };
  spec.structure.decks.MainDeck.density *= 1000;
  return JSON.stringify(spec);
}

/** The error `fn` throws (awaited). */
async function errorOf(fn: () => unknown): Promise<VesselHydroError> {
  try {
    await fn();
  } catch (e) {
    if (e instanceof VesselHydroError) return e;
    throw e;
  }
  throw new Error('no error');
}

describe('bem study: bad case blocks', () => {
  const base = (): { axes: Record<string, (number | string)[]>; case: Record<string, unknown> } => ({
    axes: { hull: ['barge', 'box'], draft: [1.5], period: [5] },
    case: { hulls: { barge: { spec: BARGE, panelSize: 4 }, box: { mesh: BOX } }, headings: [180] },
  });
  const cases: [string, (s: ReturnType<typeof base>) => void, string][] = [
    ['an unknown hull on the axis', (s) => (s.axes.hull = ['barge', 'tanker']), 'axes.hull[1]'],
    ['a negative draft', (s) => (s.axes.draft = [-1]), 'axes.draft[0]'],
    ['a draft at the seabed', (s) => { s.case.depth = 1.5; }, 'axes.draft[0]'],
    ['a repeated period', (s) => (s.axes.period = [5, 6, 5]), 'axes.period'],
    ['no period axis', (s) => delete s.axes.period, 'axes.period'],
    ['an axis the kind does not have', (s) => (s.axes.heading = [0, 90]), 'axes.heading'],
    ['two hulls and no hull axis', (s) => delete s.axes.hull, 'axes.hull'],
    ['an unknown case field', (s) => (s.case.periods = [5]), 'case.periods'],
    ['a hull with spec and mesh', (s) => ((s.case.hulls as Record<string, unknown>).barge = { spec: BARGE, mesh: BOX }), 'case.hulls.barge'],
    ['a negative panel size', (s) => ((s.case.hulls as Record<string, Record<string, unknown>>).barge!.panelSize = -2), 'case.hulls.barge.panelSize'],
    ['a hull name that is no file name', (s) => ((s.case.hulls as Record<string, unknown>)['../x'] = { mesh: BOX }), 'case.hulls.../x'],
    ['no headings', (s) => (s.case.headings = []), 'case.headings'],
    ['a depth that is a word', (s) => (s.case.depth = 'shallow'), 'case.depth'],
    ['mean drift without the mesh hull\'s mass', (s) => (s.case.meanDrift = true), 'case.hulls.box'],
  ];
  for (const [what, mutate, field] of cases) {
    it(`refuses ${what} before any file is read (${field})`, async () => {
      const s = base();
      mutate(s);
      const study = bemStudyOf(s.axes, s.case);
      const e = await errorOf(() => bemStudy.check(study));
      expect([e.code, e.field]).toEqual(['study.invalid', field]);
      expect(e.message).toContain(field);
    });
  }
  const loadCases: [string, (s: ReturnType<typeof base>) => void, string, Record<string, string>][] = [
    ['a missing spec file', (s) => ((s.case.hulls as Record<string, Record<string, unknown>>).barge!.spec = 'nowhere.json'), 'case.hulls.barge.spec', {}],
    ['a draft above the hull\'s depth (4 m)', (s) => (s.axes.draft = [4.5]), 'axes.draft[0]', {}],
    ['a draft above the top of the mesh (3 m)', (s) => (s.axes = { hull: ['box'], draft: [3.5], period: [5] }), 'axes.draft[0]', {}],
    ['a mesh hull at its own draft (2 m) below the seabed', (s) => { s.axes = { period: [5] }; s.case.hulls = { box: { mesh: BOX } }; s.case.depth = 1.8; }, 'case.hulls.box', {}],
    ['a spec that sinks by its weight model, without kg', (s) => ((s.case.hulls as Record<string, Record<string, unknown>>).barge!.spec = 'heavy.json'), 'case.hulls.barge.kg', { 'heavy.json': heavyBarge() }],
    ['a corrupt mesh file', (s) => ((s.case.hulls as Record<string, Record<string, unknown>>).box!.mesh = 'bad.gdf'), 'case.hulls.box.mesh', { 'bad.gdf': 'title\n1 9.81\n0 0\n2\n0 0 -1\n1 0 -1\n' }],
  ];
  for (const [what, mutate, field, files] of loadCases) {
    it(`refuses ${what} when loading (${field})`, async () => {
      const s = base();
      mutate(s);
      const study = bemStudyOf(s.axes, s.case);
      bemStudy.check(study);
      const e = await errorOf(() => bemStudy.load(study, fileContext(files)));
      expect([e.code, e.field]).toEqual(['study.invalid', field]);
    });
  }
});
