/**
 * Seeded mutations of a panel-method study (`kind: bem`): case fields set to odd values, deleted or misspelt, hull
 * blocks with missing, corrupt or swapped files, axes with odd drafts, periods and hull names. Each outcome is a
 * `study.invalid` error naming a field (from `check`, or from `load` for what needs the files), or a study whose
 * every hull and draft loads to a mesh with a positive, finite displacement; a few of those run a cell, whose values
 * are finite and whose payload holds its period.
 */
import { describe, expect, it } from 'vitest';
import { bemStudy } from '../../src/simulation/study/bem.js';
import { decodeDatabaseData } from '../../src/simulation/study/bemPayload.js';
import { VesselHydroError } from '../../src/errors.js';
import type { Study } from '../../src/simulation/study/kind.js';
import { bemStudyOf, cellsOf, fileContext } from '../simulation/study/bemHelpers.js';
import { seeded } from '../helpers/fuzz.js';

/** Uniform numbers in [0, 1) from the shared seeded PRNG (mulberry32). */
function rng(seed: number): () => number {
  const next = seeded(seed);
  return () => next(2 ** 32) / 2 ** 32;
}

const ODD: unknown[] = [-1, 0, 0.3, 1, 2.5, 3.9, 4, 4.5, 7, 180, 1e300, Number.NaN, Infinity, -Infinity, 'infinite', 'x', '', null, true, false, [], [1, 2, 3], [0, 90], {}, { a: 1 }];
const FILES = ['specs/barge.json', 'tests/fixtures/study-bem/box.gdf', 'missing.gdf', 'bad.gdf', 'bad.json', 'tests/fixtures/study-bem/README.md', 'x.stl'];
const FIXTURES = { 'bad.gdf': 'title\n1 9.81\n0 0\n1\n0 0 -1\n1 0 -1\n1 1 -1\nnot a number\n', 'bad.json': '{"structure": ', 'x.stl': 'solid x\nendsolid x\n' };
const CASE_KEYS = ['hulls', 'headings', 'depth', 'rho', 'g', 'irregularFrequencyRemoval', 'meanDrift', 'frequencyLimits', 'periods'];
const HULL_KEYS = ['spec', 'mesh', 'panelSize', 'meshDraft', 'kg', 'gyration', 'draft'];

type Mutable = { axes: Record<string, unknown[]>; case: Record<string, unknown> };

function base(): Mutable {
  return {
    axes: { hull: ['barge', 'box'], draft: [1, 2.5], period: [4, 8] },
    case: { hulls: { barge: { spec: 'specs/barge.json', panelSize: 6 }, box: { mesh: 'tests/fixtures/study-bem/box.gdf', kg: 1, gyration: [1.5, 3, 3] } }, headings: [180, 90], depth: 50 },
  };
}

function mutate(s: Mutable, random: () => number): void {
  const pick = <T>(list: readonly T[]): T => list[Math.floor(random() * list.length)]!;
  const hulls = (typeof s.case.hulls === 'object' && s.case.hulls !== null ? s.case.hulls : {}) as Record<string, Record<string, unknown>>;
  const names = Object.keys(hulls);
  const op = Math.floor(random() * 8);
  if (op === 0) s.case[pick(CASE_KEYS)] = pick(ODD);
  else if (op === 1) delete s.case[pick(CASE_KEYS)];
  else if (op === 2 && names.length > 0) {
    const h = hulls[pick(names)];
    if (typeof h === 'object' && h !== null) h[pick(HULL_KEYS)] = random() < 0.5 ? pick(FILES) : pick(ODD);
  } else if (op === 3 && names.length > 0) {
    const h = hulls[pick(names)];
    if (typeof h === 'object' && h !== null) delete h[pick(HULL_KEYS)];
  } else if (op === 4) s.axes.draft = Array.from({ length: 1 + Math.floor(random() * 3) }, () => (random() < 0.8 ? Math.round(random() * 60) / 10 : pick(ODD)));
  else if (op === 5) s.axes.period = Array.from({ length: 1 + Math.floor(random() * 3) }, () => (random() < 0.8 ? Math.round(random() * 200) / 10 : pick(ODD)));
  else if (op === 6) s.axes.hull = random() < 0.5 ? [pick(['barge', 'box', 'tanker', '', '../x'])] : [...names].reverse();
  else {
    const axis = pick(['hull', 'draft', 'period', 'heading']);
    if (random() < 0.5) delete s.axes[axis];
    else s.axes[axis] = [pick(ODD)];
  }
}

function studyOf(s: Mutable): Study {
  return bemStudyOf(s.axes as Record<string, (number | string)[]>, s.case);
}

describe('bem study fuzz', () => {
  it('gives a field-named study.invalid error or a loadable study for 400 mutated studies (seeded)', async () => {
    const random = rng(20261226);
    const context = fileContext(FIXTURES);
    const tally = { check: 0, load: 0, loaded: 0, ran: 0 };
    for (let trial = 0; trial < 400; trial++) {
      const s = base();
      for (let k = 1 + Math.floor(random() * 3); k > 0; k--) mutate(s, random);
      const study = studyOf(s);
      const outcome = await (async () => {
        try {
          bemStudy.check(study);
        } catch (e) {
          return { stage: 'check' as const, e };
        }
        try {
          return { stage: 'loaded' as const, c: await bemStudy.load(study, context) };
        } catch (e) {
          return { stage: 'load' as const, e };
        }
      })();
      if (outcome.stage !== 'loaded') {
        tally[outcome.stage]++;
        const e = outcome.e;
        expect(e, `trial ${trial}: ${String(e)}`).toBeInstanceOf(VesselHydroError);
        expect((e as VesselHydroError).code, `trial ${trial}: ${String(e)}`).toBe('study.invalid');
        expect((e as VesselHydroError).field, `trial ${trial}`).toMatch(/^(case|axes|statistics|criteria)/);
        continue;
      }
      tally.loaded++;
      expect(outcome.c.conditions.size).toBeGreaterThan(0);
      for (const condition of outcome.c.conditions.values()) {
        expect(condition.displacement > 0 && Number.isFinite(condition.displacement), `trial ${trial}`).toBe(true);
        expect(condition.body.mesh.panelCount).toBeGreaterThan(0);
      }
      expect(bemStudy.columns(study).length).toBe(8);
      const [cell] = cellsOf(study);
      const condition = [...outcome.c.conditions.values()][0]!;
      if (tally.ran < 6 && cell && condition.body.mesh.panelCount <= 120) {
        tally.ran++;
        const out = await bemStudy.run(outcome.c, cell, study);
        for (const v of Object.values(out.values)) expect(Number.isFinite(v), `trial ${trial}`).toBe(true);
        expect(Array.from(decodeDatabaseData(out.payload!).periods)).toEqual([cell.values.period]);
      }
    }
    // the mutations reach every stage
    expect(tally.check).toBeGreaterThan(50);
    expect(tally.load).toBeGreaterThan(5);
    expect(tally.loaded).toBeGreaterThan(20);
    expect(tally.ran).toBeGreaterThan(0);
  }, 60_000);
});
