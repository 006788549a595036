// The study file and its grid (src/simulation/study/grid.ts): JSON and YAML read alike; axes as lists, single values,
// ranges and replication counts; the cells row-major (first axis slowest) with every combination once; seeds that
// depend on the study seed and the cell index only (not on the shards); shards that partition the cells; a
// scheduler's shard from its environment variables; and the bad inputs of the issue, each a coded error naming the field.
import { describe, expect, it } from 'vitest';
import { cellCount, cellSeed, parseShard, parseStudy, shardCells, shardFromEnvironment, studyCell, studyCells, VesselHydroError, type StudyKind } from '../../../src/index.js';

const kind: StudyKind<null> = {
  name: 'test',
  axes: {
    hs: { description: 'significant wave height', unit: 'm', type: 'number' },
    tp: { description: 'peak period', unit: 's', type: 'number' },
    hull: { description: 'hull', unit: '', type: 'name' },
    replication: { description: 'replication', unit: '', type: 'number' },
  },
  check: () => undefined,
  columns: () => [],
  load: () => Promise.resolve(null),
  run: () => ({ values: {} }),
};
const kinds = { test: kind };
const parse = (text: string) => parseStudy(text, { fileName: 'dir/s.yaml', kinds });

function codeOf(f: () => unknown): { code: string; field: string | undefined; message: string } {
  try {
    f();
  } catch (e) {
    if (e instanceof VesselHydroError) return { code: e.code, field: e.field, message: e.message };
    throw e;
  }
  throw new Error('did not throw');
}

describe('parseStudy', () => {
  it('reads JSON and YAML to the same study and digest', () => {
    const yaml = parse('kind: test\nseed: 7\naxes:\n  hs: [1, 2]\n  tp: { from: 6, to: 10, step: 2 }\n  replication: 3\ncase: { a: 1, b: [1, 2] }\n');
    const json = parse(JSON.stringify({ kind: 'test', seed: 7, axes: { hs: [1, 2], tp: { from: 6, to: 10, step: 2 }, replication: 3 }, case: { b: [1, 2], a: 1 } }));
    expect(yaml.axes).toEqual([{ name: 'hs', values: [1, 2] }, { name: 'tp', values: [6, 8, 10] }, { name: 'replication', values: [1, 2, 3] }]);
    expect(json.axes).toEqual(yaml.axes);
    expect(json.digest).toBe(yaml.digest);
    expect(yaml.name).toBe('s');
    expect(cellCount(yaml)).toBe(18);
  });

  it('changes the digest with anything that changes a cell, not with the name', () => {
    const base = parse('kind: test\naxes: { hs: [1, 2] }\ncase: { a: 1 }\n');
    expect(parse('name: other\nkind: test\naxes: { hs: [1, 2] }\ncase: { a: 1 }\n').digest).toBe(base.digest);
    for (const changed of ['kind: test\nseed: 2\naxes: { hs: [1, 2] }\ncase: { a: 1 }\n', 'kind: test\naxes: { hs: [1, 3] }\ncase: { a: 1 }\n', 'kind: test\naxes: { hs: [1, 2] }\ncase: { a: 2 }\n', 'kind: test\naxes: { hs: [2, 1] }\ncase: { a: 1 }\n']) {
      expect(parse(changed).digest).not.toBe(base.digest);
    }
  });

  it('gives ranges by count with both ends, and one value as a one-value axis', () => {
    const s = parse('kind: test\naxes: { hs: { from: 1, to: 2, count: 5 }, tp: 9, hull: [a, b] }\n');
    expect(s.axes[0]!.values).toEqual([1, 1.25, 1.5, 1.75, 2]);
    expect(s.axes[1]!.values).toEqual([9]);
    expect(s.axes[2]!.values).toEqual(['a', 'b']);
  });

  it.each([
    ['an unknown axis', 'kind: test\naxes: { hs: [1], wind: [3] }\n', 'study.unknown-axis', 'axes.wind'],
    ['a grid with zero cells (empty list)', 'kind: test\naxes: { hs: [], tp: [1] }\n', 'study.empty-grid', 'axes.hs'],
    ['a grid with zero cells (0 replications)', 'kind: test\naxes: { hs: [1], replication: 0 }\n', 'study.empty-grid', 'axes.replication'],
    ['no axes', 'kind: test\ncase: {}\n', 'study.invalid', 'axes'],
    ['an unknown kind', 'kind: other\naxes: { hs: [1] }\n', 'study.unknown-kind', 'kind'],
    ['a text value on a number axis', 'kind: test\naxes: { hs: [1, two] }\n', 'study.invalid', 'axes.hs[1]'],
    ['a repeated value', 'kind: test\naxes: { hs: [1, 2, 1] }\n', 'study.invalid', 'axes.hs[2]'],
    ['a range downwards', 'kind: test\naxes: { hs: { from: 3, to: 1, step: 1 } }\n', 'study.invalid', 'axes.hs'],
    ['a range with step and count', 'kind: test\naxes: { hs: { from: 1, to: 3, step: 1, count: 3 } }\n', 'study.invalid', 'axes.hs'],
    ['a negative seed', 'kind: test\nseed: -1\naxes: { hs: [1] }\n', 'study.invalid', 'seed'],
    ['a misspelt top-level field', 'kind: test\naxis: { hs: [1] }\n', 'study.invalid', 'axis'],
    ['a YAML syntax error', 'kind: test\naxes: { hs: [1, 2\n', 'study.invalid', undefined],
    ['a JSON syntax error', '{ "kind": "test", }', 'study.invalid', undefined],
  ])('rejects %s', (_what, text, code, field) => {
    const e = codeOf(() => parse(text));
    expect(e.code).toBe(code);
    expect(e.field).toBe(field);
    expect(e.message).toMatch(/^dir\/s\.yaml/);
  });

  it('lists the kind\'s axes with their units when an axis is unknown', () => {
    expect(codeOf(() => parse('kind: test\naxes: { wind: [3] }\n')).message).toMatch(/hs \[m\] \(significant wave height\), tp \[s\]/);
  });

  it('names the YAML line of a syntax error', () => {
    const e = codeOf(() => parse('kind: test\naxes:\n  hs: [1, 2]\n  hs: [3]\n'));
    expect(e.message).toMatch(/line 4/);
  });
});

describe('cells and seeds', () => {
  const study = parse('kind: test\nseed: 11\naxes: { hull: [a, b], hs: [1, 2, 3], replication: 4 }\n');
  const cells = studyCells(study);

  it('lists every combination once, row-major with the first axis slowest', () => {
    expect(cells).toHaveLength(24);
    expect(new Set(cells.map((c) => JSON.stringify(c.values))).size).toBe(24);
    expect(cells[0]!.values).toEqual({ hull: 'a', hs: 1, replication: 1 });
    expect(cells[1]!.values).toEqual({ hull: 'a', hs: 1, replication: 2 });
    expect(cells[4]!.values).toEqual({ hull: 'a', hs: 2, replication: 1 });
    expect(cells[12]!.values).toEqual({ hull: 'b', hs: 1, replication: 1 });
    expect(cells[23]!.values).toEqual({ hull: 'b', hs: 3, replication: 4 });
    cells.forEach((c, i) => expect(c.index).toBe(i));
  });

  it('seeds each cell from the study seed and its index alone: distinct, 32-bit, the same in any shard', () => {
    expect(new Set(cells.map((c) => c.seed)).size).toBe(24);
    for (const c of cells) {
      expect(Number.isInteger(c.seed) && c.seed >= 0 && c.seed < 2 ** 32).toBe(true);
      expect(c.seed).toBe(cellSeed(11, c.index));
      expect(studyCell(study, c.index)).toEqual(c);
    }
    for (const n of [1, 2, 3, 4, 7, 24, 30]) {
      const seen = Array.from({ length: n }, (_, i) => shardCells(cells, { index: i, count: n })).flat();
      expect(seen.map((c) => c.index).sort((a, b) => a - b)).toEqual(cells.map((c) => c.index));
      for (const c of seen) expect(c).toEqual(cells[c.index]);
    }
    expect(cellSeed(12, 0)).not.toBe(cellSeed(11, 0));
  });

  it('mixes the seeds: over 10 000 cells each output bit is set about half the time', () => {
    const counts = new Array<number>(32).fill(0);
    for (let i = 0; i < 10_000; i++) {
      const s = cellSeed(1, i);
      for (let b = 0; b < 32; b++) counts[b]! += (s >>> b) & 1;
    }
    for (const c of counts) expect(Math.abs(c - 5000)).toBeLessThan(250);
  });
});

describe('shards', () => {
  it('parses I/N (0-based) and rejects the rest', () => {
    expect(parseShard('3/4')).toEqual({ index: 3, count: 4 });
    expect(parseShard(' 0 / 1 ')).toEqual({ index: 0, count: 1 });
    for (const bad of ['5/4', '4/4', '1/0', '-1/4', 'a/4', '1', '1/2/3', '']) {
      const e = codeOf(() => parseShard(bad));
      expect(e.code).toBe('study.bad-shard');
      expect(e.field).toBe('--shard');
    }
    expect(codeOf(() => parseShard('5/4')).message).toMatch(/numbered 0 … 3/);
  });

  it('reads Slurm, Kubernetes, GitLab and its own variable', () => {
    expect(shardFromEnvironment({})).toBeNull();
    expect(shardFromEnvironment({ SLURM_ARRAY_TASK_ID: '2', SLURM_ARRAY_TASK_COUNT: '4' })).toMatchObject({ index: 2, count: 4 });
    expect(shardFromEnvironment({ SLURM_ARRAY_TASK_ID: '4', SLURM_ARRAY_TASK_MIN: '1', SLURM_ARRAY_TASK_COUNT: '4' })).toMatchObject({ index: 3, count: 4 });
    expect(shardFromEnvironment({ JOB_COMPLETION_INDEX: '0', VESSEL_HYDRO_SHARD_COUNT: '3' })).toMatchObject({ index: 0, count: 3 });
    expect(shardFromEnvironment({ CI_NODE_INDEX: '1', CI_NODE_TOTAL: '2' })).toMatchObject({ index: 0, count: 2 });
    expect(shardFromEnvironment({ VESSEL_HYDRO_SHARD: '1/2', SLURM_ARRAY_TASK_ID: '0', SLURM_ARRAY_TASK_COUNT: '4' })).toMatchObject({ index: 1, count: 2 });
    expect(shardFromEnvironment({ SLURM_ARRAY_TASK_ID: '2', SLURM_ARRAY_TASK_COUNT: '4' })!.source).toMatch(/SLURM_ARRAY_TASK_ID=2/);
  });

  it.each([
    [{ SLURM_ARRAY_TASK_ID: '1' }, 'SLURM_ARRAY_TASK_COUNT'],
    [{ SLURM_ARRAY_TASK_ID: '4', SLURM_ARRAY_TASK_COUNT: '4' }, 'SLURM_ARRAY_TASK_ID'],
    [{ SLURM_ARRAY_TASK_ID: 'x', SLURM_ARRAY_TASK_COUNT: '4' }, 'SLURM_ARRAY_TASK_ID'],
    [{ JOB_COMPLETION_INDEX: '1' }, 'VESSEL_HYDRO_SHARD_COUNT'],
    [{ CI_NODE_INDEX: '0', CI_NODE_TOTAL: '2' }, 'CI_NODE_INDEX'],
    [{ VESSEL_HYDRO_SHARD: '5/4' }, 'VESSEL_HYDRO_SHARD'],
  ])('rejects the environment %j naming %s', (env, field) => {
    const e = codeOf(() => shardFromEnvironment(env));
    expect(e.code).toBe('study.bad-shard');
    expect(e.field).toBe(field);
  });
});
