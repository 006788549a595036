// The built-in kinds through the built `vessel-hydro study` command: a time-domain study of the moored barge
// (data/barge, docs/studies/time-domain.md) run as one shard and as four concurrent shard processes merges to the same
// Parquet bytes, each cell's values those of the kind run in this process (runTimeDomainCell of the same cell); a
// panel-method batch (a box at two drafts × three periods) run in three shards merges into one database per draft
// whose WAMIT files equal the serial solveBem of that draft (the kind's own mergeBemCells, in this process, of the
// same cells solved here).
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { spawn } from 'node:child_process';
import { copyFileSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { join, resolve } from 'node:path';
import { bemStudy, parseStudy, readStudyTable, runTimeDomainCell, STUDY_KINDS, studyCells, timeDomainStudy, type StudyLoadContext } from '../../src/index.js';
import { readWamit } from '../../src/index.js';
import { buildCommand, runBuilt } from './builtCommand.js';

const root = resolve(import.meta.dirname, '../..');
let scratch = '';

function runAsync(args: string[]): Promise<{ status: number | null; stderr: string }> {
  return new Promise((ok) => {
    const child = spawn(process.execPath, [join(scratch, 'bin', 'vessel-hydro.mjs'), ...args], { cwd: scratch });
    let stderr = '';
    child.stderr.on('data', (d: Buffer) => (stderr += d.toString()));
    child.on('close', (status) => ok({ status, stderr }));
  });
}

/** A load context over the scratch folder (files relative to the study file there), databases as WAMIT stems. */
function context(): StudyLoadContext {
  const at = (p: string) => join(scratch, p);
  return {
    readText: async (p) => readFileSync(at(p), 'utf8'),
    readBytes: async (p) => new Uint8Array(readFileSync(at(p))),
    readDatabase: async (p) => {
      const stem = at(p).replace(/\.1$/, '');
      return readWamit({ '1': readFileSync(`${stem}.1`, 'utf8'), '3': readFileSync(`${stem}.3`, 'utf8'), hst: readFileSync(`${stem}.hst`, 'utf8') });
    },
    onWarning: () => undefined,
  };
}

const TIME_DOMAIN = {
  kind: 'time-domain',
  seed: 9,
  axes: { hs: [1, 3], tp: [8, 11], replication: 2 },
  case: {
    database: 'barge.1',
    mass: { mass: 10250000, cog: [0, 0, 1], radiiOfGyration: [7, 26, 27] },
    timeStep: 0.1,
    transient: 40,
    duration: 60,
    mooring: { lines: [{ name: 'bow', fairlead: [40, 0, -5], anchor: [240, 0, -50], length: 220, weight: 1000, stiffness: 1e9 }, { name: 'stern', fairlead: [-40, 0, -5], anchor: [-240, 0, -50], length: 220, weight: 1000, stiffness: 1e9 }] },
  },
  statistics: { channels: ['body 1.surge', 'body 1.heave', 'bow tension'], of: ['max', 'std'] },
  criteria: [{ column: 'body 1.heave max [m]', max: 1 }],
};

describe('the built-in study kinds (built command)', () => {
  beforeAll(() => {
    scratch = buildCommand('vessel-hydro-study-kinds-');
    for (const ext of ['1', '3', 'hst']) copyFileSync(join(root, 'data/barge', `barge.${ext}`), join(scratch, `barge.${ext}`));
    copyFileSync(join(root, 'tests/fixtures/study-bem/box.gdf'), join(scratch, 'box.gdf'));
  }, 300_000);

  afterAll(() => {
    if (scratch) rmSync(scratch, { recursive: true, force: true });
  });

  it('time-domain: 1 shard and 4 concurrent shards merge to the same bytes, each cell the kind\'s own run', async () => {
    const text = JSON.stringify(TIME_DOMAIN);
    writeFileSync(join(scratch, 'td.json'), text);
    expect(runBuilt(scratch, ['study', 'run', 'td.json', '--out', 'td1', '--workers', '2']).status).toBe(0);
    const four = await Promise.all([0, 1, 2, 3].map((i) => runAsync(['study', 'run', 'td.json', '--shard', `${i}/4`, '--out', 'td4', '--workers', '1'])));
    for (const r of four) expect(r.status, r.stderr).toBe(0);
    for (const dir of ['td1', 'td4']) expect(runBuilt(scratch, ['study', 'merge', dir, '--out', `${dir}.parquet`]).status).toBe(0);
    const bytes = readFileSync(join(scratch, 'td1.parquet'));
    expect(readFileSync(join(scratch, 'td4.parquet')).equals(bytes)).toBe(true);
    const table = await readStudyTable(new Uint8Array(bytes), 'td1.parquet');
    expect(table.rows).toBe(8);
    expect(table.columns.map((c) => c.name)).toEqual(['cell', 'hs [m]', 'tp [s]', 'replication', 'seed', 'body 1.surge max [m]', 'body 1.surge std [m]', 'body 1.heave max [m]', 'body 1.heave std [m]', 'bow tension max [N]', 'bow tension std [N]', 'go']);
    // the cells of this process's own load of the same study give the same bits
    const study = parseStudy(text, { fileName: join(scratch, 'td.json'), kinds: STUDY_KINDS });
    const c = await timeDomainStudy.load(study, context());
    for (const cell of studyCells(study).filter((x) => x.index % 3 === 0)) {
      const own = runTimeDomainCell(c, cell, study).values;
      table.columns.forEach((col, k) => {
        if (col.role === 'axis') return;
        expect([col.name, (table.data[k] as Float64Array)[cell.index]]).toEqual([col.name, own[col.name]]);
      });
    }
  }, 300_000);

  it('bem: a box at two drafts in three shards merges into one database per draft, equal to the serial solve', async () => {
    const study = { kind: 'bem', axes: { draft: [1.5, 2], period: [3, 5, 8] }, case: { hulls: { box: { mesh: 'box.gdf', meshDraft: 2, kg: 1, gyration: [1.2, 2.9, 3] } }, headings: [180, 135], frequencyLimits: true } };
    const text = JSON.stringify(study);
    writeFileSync(join(scratch, 'bem.json'), text);
    const shards = await Promise.all([0, 1, 2].map((i) => runAsync(['study', 'run', 'bem.json', '--shard', `${i}/3`, '--out', 'bem', '--workers', '1'])));
    for (const r of shards) expect(r.status, r.stderr).toBe(0);
    const m = runBuilt(scratch, ['study', 'merge', 'bem', '--out', 'bem-out/table.csv']);
    expect(m.status, m.stderr).toBe(0);
    expect(m.stdout).toMatch(/bem-out\/box\/box_T1p5\.1/);
    expect(m.stdout).toMatch(/bem-out\/box\/box_T2\.1/);
    // the kind's merge of the same cells solved in this process, all periods at once per draft
    const parsed = parseStudy(text, { fileName: join(scratch, 'bem.json'), kinds: STUDY_KINDS });
    const c = await bemStudy.load(parsed, context());
    const cells = await Promise.all(studyCells(parsed).map(async (cell) => ({ cell, output: await bemStudy.run(c, cell, parsed) })));
    const files = await bemStudy.merge!(parsed, cells);
    for (const name of ['box/box_T1p5.1', 'box/box_T1p5.3', 'box/box_T1p5.hst', 'box/box_T2.1', 'box/box_T2.3', 'box/box_T2.4']) {
      expect([name, readFileSync(join(scratch, 'bem-out', name), 'utf8')]).toEqual([name, files[name]]);
    }
  }, 300_000);
});
