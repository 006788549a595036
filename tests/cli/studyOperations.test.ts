// The operations page's case as a study kind (examples/operations/studyKind.ts, bundled into one file by
// `node tools/operability.mjs --write-kind`): a study of it run by the built `vessel-hydro study` command in two shards
// gives, per cell, the largest hawser tension and fender load of the page's own run of that cell (runStudyCell with
// the cell's seed) bit for bit, and go against MBL / 2; a bad case block is refused naming the field.
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { spawnSync } from 'node:child_process';
import { readFileSync, rmSync, writeFileSync } from 'node:fs';
import { join, resolve } from 'node:path';
import { cellSeed } from '../../src/index.js';
import { operationCase } from '../../examples/operations/case.js';
import { runStudyCell } from '../../examples/operations/studyRun.js';
import { allowedTension } from '../../examples/operations/study.js';
import { HAWSER_BREAKING_LOAD } from '../../examples/imported/offloadingState.js';
import { DEFAULT_SETTINGS, SAFETY_FACTOR } from '../../examples/operations/settings.js';
import { operationTexts } from '../examples/helpers.js';
import { buildCommand, runBuilt } from './builtCommand.js';

const root = resolve(import.meta.dirname, '../..');
let scratch = '';

describe('the operations study kind', () => {
  beforeAll(() => {
    scratch = buildCommand('vessel-hydro-study-ops-');
    const r = spawnSync(process.execPath, ['tools/operability.mjs', '--write-kind', join(scratch, 'operations-kind.mjs')], { cwd: root, encoding: 'utf8' });
    if (r.status !== 0) throw new Error(r.stderr);
  }, 300_000);

  afterAll(() => {
    if (scratch) rmSync(scratch, { recursive: true, force: true });
  });

  it('runs the page\'s cells in two shards to the page\'s own numbers', () => {
    writeFileSync(join(scratch, 'ops.yaml'), 'kind: ./operations-kind.mjs\nseed: 3\naxes:\n  hs: [1.5, 3]\n  tp: [9]\n  heading: [180]\ncase:\n  memory: convolution\n  duration: 30\n');
    for (const shard of ['0/2', '1/2']) {
      const r = runBuilt(scratch, ['study', 'run', 'ops.yaml', '--shard', shard, '--out', 'ops', '--workers', '1']);
      expect(r.status, r.stderr).toBe(0);
    }
    const m = runBuilt(scratch, ['study', 'merge', 'ops', '--out', 'ops.csv']);
    expect(m.status, m.stderr).toBe(0);
    const rows = readFileSync(join(scratch, 'ops.csv'), 'utf8').trim().split('\n');
    expect(rows[0]).toBe('cell,hs [m],tp [s],heading [deg],seed,max hawser tension [N],max fender load [N],go');
    const t = operationTexts();
    const c = operationCase(t.sideBySide, t.drift, t.lid);
    [1.5, 3].forEach((hs, i) => {
      const page = runStudyCell(c, { hs: [], tp: [], headingsDeg: [], duration: 30, base: { ...DEFAULT_SETTINGS, memory: 'convolution', seed: cellSeed(3, i) } }, { index: i, hs, tp: 9, headingDeg: 180 });
      const row = rows[i + 1]!.split(',').map(Number);
      expect(row.slice(0, 5)).toEqual([i, hs, 9, 180, cellSeed(3, i)]);
      expect(row[5]).toBe(page.maxHawserTension);
      expect(row[6]).toBe(page.maxFenderLoad);
      expect(row[7]).toBe(page.maxHawserTension <= allowedTension(HAWSER_BREAKING_LOAD, SAFETY_FACTOR) ? 1 : 0);
      expect(page.maxHawserTension).toBeGreaterThan(0);
    });
  }, 300_000);

  it('refuses a setting the page does not have, naming it', () => {
    writeFileSync(join(scratch, 'bad.yaml'), 'kind: ./operations-kind.mjs\naxes: { hs: [1] }\ncase: { rolDamping: 3 }\n');
    const r = runBuilt(scratch, ['study', 'run', 'bad.yaml', '--out', 'bad']);
    expect(r.status).toBe(1);
    expect(r.stderr).toMatch(/case\.rolDamping is not a setting of the operations study/);
  }, 60_000);
});
