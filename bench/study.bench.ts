/**
 * Overhead of sharding a study (issue "Studies that outgrow one machine": start-up and merge under 2 % of a 100-cell
 * study's run time). The built `vessel-hydro` command runs a 100-cell time-domain study of the moored barge
 * (data/barge, 4 catenary lines, state-space radiation memory, 5 Hs × 5 Tp × 4 replications, each cell 3 h of
 * simulated time at Δt = 0.05 s) once as one shard and once as four shards one after the other, each with one worker
 * thread, the two sequences side by side (one core each on this 2-core machine), and merges each to Parquet.
 *
 * The cells' run time is the sum of their own times (each cell file records it). The overhead of a run is its wall
 * time plus the merge's minus the cells' time: process start, reading the study and the folder, starting the workers,
 * each worker's load (reading the database, fitting the radiation memory), the messages and the cell files. Printed:
 * the overhead as a fraction of the cells' run time, for one shard and for four.
 */
import { afterAll, bench, describe } from 'vitest';
import { spawn, spawnSync } from 'node:child_process';
import { readdirSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { join, resolve } from 'node:path';
import { buildCommand } from '../tests/cli/builtCommand.js';

const root = resolve(import.meta.dirname, '..');
const DURATION = 3 * 3600;
const results: string[] = [];

/** The study: the barge of docs/studies/time-domain.md's example, its database copied next to the study file. */
function writeStudy(scratch: string): void {
  for (const ext of ['1', '3', 'hst']) writeFileSync(join(scratch, `barge.${ext}`), readFileSync(join(root, 'data/barge', `barge.${ext}`)));
  const line = (name: string, x: number, y: number) => ({ name, fairlead: [x * 40, y * 8, -5], anchor: [x * 170.8, y * 138.8, -50], length: 200, weight: 1000, stiffness: 1e9 });
  writeFileSync(join(scratch, 'study.json'), JSON.stringify({
    name: 'bench',
    kind: 'time-domain',
    seed: 1,
    axes: { hs: [1, 1.5, 2, 2.5, 3], tp: [6, 8, 10, 12, 14], heading: [180], replication: 4 },
    case: {
      database: 'barge.1',
      mass: { mass: 10250000, cog: [0, 0, 1], radiiOfGyration: [7, 26, 27] },
      timeStep: 0.05,
      transient: 300,
      duration: DURATION - 300,
      mooring: { lines: [line('bow port', 1, 1), line('stern port', -1, 1), line('stern starboard', -1, -1), line('bow starboard', 1, -1)] },
    },
  }));
}

/** Wall time [s] of the built command with `args` in `scratch`; throws when it fails. */
function timed(scratch: string, args: string[]): number {
  const t0 = performance.now();
  const r = spawnSync(process.execPath, [join(scratch, 'bin', 'vessel-hydro.mjs'), ...args], { cwd: scratch, encoding: 'utf8' });
  if (r.status !== 0) throw new Error(r.stderr);
  return (performance.now() - t0) / 1000;
}

/** Wall time [s] of the built command with `args` in `scratch`, asynchronously; rejects when it fails. */
function timedAsync(scratch: string, args: string[]): Promise<number> {
  const t0 = performance.now();
  return new Promise((ok, fail) => {
    const child = spawn(process.execPath, [join(scratch, 'bin', 'vessel-hydro.mjs'), ...args], { cwd: scratch });
    let stderr = '';
    child.stderr.on('data', (d: Buffer) => (stderr += d.toString()));
    child.on('close', (status) => (status === 0 ? ok((performance.now() - t0) / 1000) : fail(new Error(stderr))));
  });
}

/** Sum of the cells' own run times [s] in a study folder. */
function cellSeconds(dir: string): number {
  return readdirSync(join(dir, 'cells')).filter((f) => f.endsWith('.json')).reduce((s, f) => s + (JSON.parse(readFileSync(join(dir, 'cells', f), 'utf8')) as { elapsedMs: number }).elapsedMs / 1000, 0);
}

describe('study sharding overhead (100 cells of 3 h, built command)', () => {
  bench(
    '1 shard and 4 shards of the same study, merged',
    async () => {
      const scratch = buildCommand('vessel-hydro-study-bench-');
      try {
        writeStudy(scratch);
        const shards = async (): Promise<number> => {
          let four = 0;
          for (let i = 0; i < 4; i++) four += await timedAsync(scratch, ['study', 'run', 'study.json', '--shard', `${i}/4`, '--out', 'four', '--workers', '1']);
          return four;
        };
        const [one, four] = await Promise.all([timedAsync(scratch, ['study', 'run', 'study.json', '--out', 'one', '--workers', '1']), shards()]);
        const oneMerge = timed(scratch, ['study', 'merge', 'one', '--out', 'one.parquet']);
        const fourMerge = timed(scratch, ['study', 'merge', 'four', '--out', 'four.parquet']);
        const same = readFileSync(join(scratch, 'one.parquet')).equals(readFileSync(join(scratch, 'four.parquet')));
        for (const [label, wall, merge, dir] of [['1 shard', one, oneMerge, 'one'], ['4 shards', four, fourMerge, 'four']] as const) {
          const cells = cellSeconds(join(scratch, dir));
          const overhead = wall + merge - cells;
          results.push(`${label}: cells ${cells.toFixed(1)} s, run ${wall.toFixed(1)} s + merge ${merge.toFixed(2)} s, overhead ${overhead.toFixed(2)} s = ${((100 * overhead) / cells).toFixed(2)} % of the cells' run time (target < 2 %)`);
        }
        results.push(`merged tables of 1 and 4 shards ${same ? 'identical' : 'DIFFER'}`);
      } finally {
        rmSync(scratch, { recursive: true, force: true });
      }
    },
    { iterations: 1, warmupIterations: 0, time: 0, warmupTime: 0 },
  );
});

afterAll(() => {
  // Bench output, not library code: the numbers the acceptance asks for.
  for (const r of results) console.log(`study: ${r}`);
});
