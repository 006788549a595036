// Hostile and unusual study files of the `time-domain` kind (issue 26): seeded mutations of the case, statistics and
// criteria blocks of a barge study. Every outcome is either a `study.invalid` error naming a field of the file (or
// another typed VesselHydroError of the library, with its code) or, for the mutants that pass, a run whose every value
// is finite. Most mutants are refused by `check` (instant); a bounded number of the ones that pass are loaded and run
// for a short time on data/barge, so the whole set stays within a few seconds.
import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { readWamit, runTimeDomainCell, timeDomainStudy, VesselHydroError } from '../../src/index.js';
import type { Study, StudyLoadContext } from '../../src/simulation/study/kind.js';
import { seeded } from '../helpers/fuzz.js';

const files: Record<string, string> = Object.fromEntries(['1', '3', 'hst', '8'].map((ext) => [ext, readFileSync(`data/barge/barge.${ext}`, 'utf8')]));
const context: StudyLoadContext = {
  readText: async () => '',
  readBytes: async () => new Uint8Array(),
  readDatabase: async () => readWamit(files, { baseName: 'barge', rho: 1025, g: 9.81 }),
  onWarning: () => undefined,
};

const hostile: unknown[] = [Number.NaN, Infinity, -Infinity, -1, 0, -0, 1e-300, 1e300, 'x', '', null, [], {}, true, [1, 2], [0, 0, Number.NaN]];

/** The mutable fields, as paths into the study: case fields, nested ones, and the statistics / criteria blocks. */
const FIELDS = [
  'case.timeStep', 'case.ramp', 'case.transient', 'case.duration', 'case.waterDepth', 'case.g', 'case.memory', 'case.drift', 'case.database',
  'case.damping.roll', 'case.damping.surge', 'case.damping.heave', 'case.mass.mass', 'case.mass.cog', 'case.mass.radiiOfGyration', 'case.mass',
  'case.sea.spectrum', 'case.sea.gamma', 'case.sea.components', 'case.sea.spreading', 'case.sea.heading', 'case.sea', 'case.mooring',
  'line.fairlead', 'line.anchor', 'line.length', 'line.weight', 'line.stiffness', 'line.breakingLoad', 'line.body', 'line.name',
  'statistics.of', 'statistics.channels', 'statistics', 'criteria.column', 'criteria.max', 'criteria.min', 'criteria', 'case.unknown',
] as const;

function baseStudy(): Study {
  return {
    name: 'fuzz',
    kind: 'time-domain',
    seed: 1,
    axes: [{ name: 'hs', values: [2] }, { name: 'tp', values: [8] }],
    case: {
      database: 'barge.1',
      mass: { mass: 10250000, cog: [0, 0, 1], radiiOfGyration: [7, 26, 27] },
      timeStep: 0.1,
      ramp: 5,
      transient: 10,
      duration: 20,
      sea: { components: 50 },
      damping: { roll: 0.05 },
      mooring: { lines: [{ fairlead: [40, 8, -5], anchor: [171, 139, -50], length: 200, weight: 1000, stiffness: 1e9 }] },
    },
    statistics: { of: ['max', 'std'] },
    criteria: [{ column: 'body 1.heave max [m]', max: 2 }],
    fileName: 'fuzz.json',
    digest: '0',
  };
}

/** Sets the field at `path` of a deep copy of the study to `value`. */
function mutate(study: Study, path: (typeof FIELDS)[number], value: unknown): Study {
  const s = structuredClone({ ...study, case: study.case as Record<string, unknown> }) as Study & { case: Record<string, unknown> };
  const c = s.case as Record<string, Record<string, unknown>>;
  const [head, key] = path.split('.') as [string, string | undefined];
  if (head === 'line') {
    const line = (c.mooring as { lines?: unknown } | undefined)?.lines;
    if (Array.isArray(line) && typeof line[0] === 'object' && line[0] !== null) (line[0] as Record<string, unknown>)[key!] = value;
  }
  else if (head === 'statistics') s.statistics = key ? { ...(s.statistics as object), [key]: value } : value;
  else if (head === 'criteria') s.criteria = key ? [{ ...(s.criteria as object[])[0], [key]: value }] : value;
  else if (path.split('.').length === 3) c[key!] = { ...c[key!], [path.split('.')[2]!]: value };
  else s.case[key!] = value;
  return s;
}

/** Whether a study that passed check is short enough to run here (the fuzz must stay bounded). */
function runnable(study: Study): boolean {
  const c = study.case as Record<string, unknown>;
  const seconds = (v: unknown, fallback: number): number => (typeof v === 'number' ? v : fallback);
  return seconds(c.transient, 100) + seconds(c.duration, 10800) <= 200 && seconds(c.timeStep, 0.05) >= 0.05;
}

describe('time-domain study files, mutated', () => {
  it('200 seeded mutants (1–3 fields each): study.invalid naming a field, another typed error, or finite values', async () => {
    const pick = seeded(26);
    const counts = { refused: 0, ran: 0, skipped: 0 };
    let runs = 0;
    for (let k = 0; k < 200; k++) {
      let study = baseStudy();
      for (let m = 1 + pick(3); m > 0; m--) {
        const valid = [0.5, 3, 180, 'convolution', 'pierson-moskowitz', false, 'line 2', ['mean'], ['mpm', 'max'], 'body 1.heave std [m]'];
        study = mutate(study, FIELDS[pick(FIELDS.length)]!, pick(3) === 0 ? valid[pick(valid.length)] : hostile[pick(hostile.length)]);
      }
      try {
        timeDomainStudy.check(study);
        if (!runnable(study) || runs >= 6) {
          counts.skipped++;
          continue;
        }
        runs++;
        const c = await timeDomainStudy.load(study, context);
        const { values } = runTimeDomainCell(c, { index: 0, values: { hs: 2, tp: 8 }, seed: 9 }, study);
        for (const [name, v] of Object.entries(values)) expect([k, name, Number.isFinite(v)]).toEqual([k, name, true]);
        counts.ran++;
      } catch (error) {
        expect(error).toBeInstanceOf(VesselHydroError);
        const e = error as VesselHydroError;
        expect(e.code).toMatch(/^[a-z]+\.[a-z-]+$/);
        if (e.code === 'study.invalid') expect(e.field).toMatch(/^(case|statistics|criteria|axes)\b/);
        counts.refused++;
      }
    }
    expect(counts.refused).toBeGreaterThan(100);
    expect(counts.ran).toBeGreaterThan(0);
  }, 60000);
});
