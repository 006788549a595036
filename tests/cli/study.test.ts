// `vessel-hydro study run / merge` end to end, the built command as `npm pack` ships it, on a kind module of the
// tests' own (tests/fixtures/study/hash-kind.mjs: cells whose values are a function of their seed, with a settable run
// time): one shard and four concurrent shard processes merge to the same Parquet and CSV bytes; a run killed mid-way
// and rerun completes with no cell lost or run twice; the Slurm, Kubernetes and CI-matrix recipes of docs/STUDIES.md
// run with their variables set and split the cells as documented; and the bad inputs of the issue.
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { spawn } from 'node:child_process';
import { copyFileSync, existsSync, mkdirSync, readdirSync, readFileSync, rmSync, statSync, utimesSync, writeFileSync } from 'node:fs';
import { join, resolve } from 'node:path';
import { parse as parseYaml } from 'yaml';
import { cellSeed, shardOf } from '../../src/index.js';
import { buildCommand, runBuilt } from './builtCommand.js';

const root = resolve(import.meta.dirname, '../..');
let scratch = '';

/** Runs the built command asynchronously (for concurrent shards), with extra environment variables. */
function runAsync(args: string[], env: Record<string, string> = {}): Promise<{ status: number | null; stdout: string; stderr: string }> {
  return new Promise((ok) => {
    const child = spawn(process.execPath, [join(scratch, 'bin', 'vessel-hydro.mjs'), ...args], { cwd: scratch, env: { ...cleanEnv(), ...env } });
    let stdout = '';
    let stderr = '';
    child.stdout.on('data', (d: Buffer) => (stdout += d.toString()));
    child.stderr.on('data', (d: Buffer) => (stderr += d.toString()));
    child.on('close', (status) => ok({ status, stdout, stderr }));
  });
}

/** The environment without any scheduler's shard variables (the machine running the tests might be a CI node). */
function cleanEnv(): Record<string, string> {
  const env: Record<string, string> = {};
  for (const [k, v] of Object.entries(process.env)) if (v !== undefined && !/^(SLURM_|JOB_COMPLETION_INDEX|VESSEL_HYDRO_|CI_NODE_)/.test(k)) env[k] = v;
  return env;
}

function study(name: string, body: string): string {
  writeFileSync(join(scratch, name), `kind: ./hash-kind.mjs\n${body}`);
  return name;
}

function cellFiles(dir: string): string[] {
  return readdirSync(join(scratch, dir, 'cells')).filter((f) => /^c\d+\.json$/.test(f)).sort();
}

const GRID = 'name: grid\nseed: 5\naxes:\n  x: [1, 2, 3]\n  label: [a, "b, c"]\n  replication: 4\ncase: { workMs: 20 }\n';

describe('vessel-hydro study (built command)', () => {
  beforeAll(() => {
    scratch = buildCommand('vessel-hydro-study-');
    copyFileSync(join(root, 'tests/fixtures/study/hash-kind.mjs'), join(scratch, 'hash-kind.mjs'));
  }, 300_000);

  afterAll(() => {
    if (scratch) rmSync(scratch, { recursive: true, force: true });
  });

  it('merges one shard and four concurrent shards to the same Parquet and CSV bytes', async () => {
    study('grid.yaml', GRID);
    const one = runBuilt(scratch, ['study', 'run', 'grid.yaml', '--out', 'one', '--workers', '2']);
    expect(one.status, one.stderr).toBe(0);
    expect(one.stderr).toMatch(/24 cells; shard 0\/1 has 24, 0 done already, 24 to run on 2 worker threads/);
    const four = await Promise.all([0, 1, 2, 3].map((i) => runAsync(['study', 'run', 'grid.yaml', '--shard', `${i}/4`, '--out', 'four', '--workers', '1'])));
    for (const r of four) expect(r.status, r.stderr).toBe(0);
    expect(four[1]!.stderr).toMatch(/shard 1\/4 has 6, 0 done already, 6 to run/);
    for (const dir of ['one', 'four']) {
      const m = runBuilt(scratch, ['study', 'merge', dir, '--out', `${dir}.parquet`, '--out', `${dir}.csv`]);
      expect(m.status, m.stderr).toBe(0);
      // the kind's own merged file next to the first table
      expect(m.stdout.trim().split('\n')).toEqual([`${dir}.parquet`, `${dir}.csv`, 'grid/sum.txt']);
    }
    expect(readFileSync(join(scratch, 'four.parquet')).equals(readFileSync(join(scratch, 'one.parquet')))).toBe(true);
    const csv = readFileSync(join(scratch, 'one.csv'), 'utf8');
    expect(readFileSync(join(scratch, 'four.csv'), 'utf8')).toBe(csv);
    // each cell was run by the shard the round-robin split gives it, with its own seed
    for (const f of cellFiles('four')) {
      const cell = JSON.parse(readFileSync(join(scratch, 'four', 'cells', f), 'utf8')) as { index: number; seed: number; shard: string };
      expect(cell.shard).toBe(`${shardOf(cell.index, 4)}/4`);
      expect(cell.seed).toBe(cellSeed(5, cell.index));
    }
    const lines = csv.trim().split('\n');
    expect(lines[0]).toBe('cell,x [m],label,replication,seed,u max [m],v std [N],go');
    expect(lines).toHaveLength(25);
    // row 9: x 2, label a, replication 2 (row-major, first axis slowest), its value the kind's function of its seed
    expect(lines[10]!.split(',').slice(0, 5)).toEqual(['9', '2', '"a"', '2', String(cellSeed(5, 9))]);
    // names are always quoted (studies/table.md), so a name never reads as a number
    expect(lines[5]).toMatch(/^4,1,"b, c",1,/);
  }, 120_000);

  it('completes a killed run on rerun with no cell lost or run twice', async () => {
    study('long.yaml', 'axes:\n  x: { from: 1, to: 40, step: 1 }\ncase: { workMs: 120 }\n');
    const child = spawn(process.execPath, [join(scratch, 'bin', 'vessel-hydro.mjs'), 'study', 'run', 'long.yaml', '--out', 'killed', '--workers', '2'], { cwd: scratch, env: cleanEnv() });
    const cells = join(scratch, 'killed', 'cells');
    await new Promise<void>((ok) => {
      const poll = setInterval(() => {
        if (existsSync(cells) && readdirSync(cells).filter((f) => f.endsWith('.json')).length >= 6) {
          clearInterval(poll);
          child.kill('SIGKILL');
          ok();
        }
      }, 20);
    });
    await new Promise((ok) => child.on('close', ok));
    const survivors = cellFiles('killed');
    expect(survivors.length).toBeGreaterThanOrEqual(6);
    expect(survivors.length).toBeLessThan(40);
    const before = new Map(survivors.map((f) => [f, readFileSync(join(cells, f), 'utf8')]));
    const partial = runBuilt(scratch, ['study', 'merge', 'killed', '--out', 'killed.csv']);
    expect(partial.status).toBe(1);
    expect(partial.stderr).toMatch(new RegExp(`${40 - survivors.length} of 40 cells are missing`));
    const rerun = runBuilt(scratch, ['study', 'run', 'long.yaml', '--out', 'killed', '--workers', '2']);
    expect(rerun.status, rerun.stderr).toBe(0);
    expect(rerun.stderr).toMatch(new RegExp(`${survivors.length} done already, ${40 - survivors.length} to run`));
    expect(cellFiles('killed')).toHaveLength(40);
    // the cells finished before the kill were not run again: their files are untouched
    for (const [f, text] of before) expect(readFileSync(join(cells, f), 'utf8')).toBe(text);
    const again = runBuilt(scratch, ['study', 'run', 'long.yaml', '--out', 'killed']);
    expect(again.stderr).toMatch(/40 done already, 0 to run/);
    // and the table equals an uninterrupted run's
    expect(runBuilt(scratch, ['study', 'run', 'long.yaml', '--out', 'whole', '--workers', '2']).status).toBe(0);
    for (const dir of ['killed', 'whole']) expect(runBuilt(scratch, ['study', 'merge', dir, '--out', `${dir}.csv`]).status).toBe(0);
    expect(readFileSync(join(scratch, 'killed.csv'), 'utf8')).toBe(readFileSync(join(scratch, 'whole.csv'), 'utf8'));
  }, 120_000);

  /** The fenced blocks of `lang` in docs/STUDIES.md. */
  function recipeBlocks(lang: string): string[] {
    const text = readFileSync(join(root, 'docs/STUDIES.md'), 'utf8');
    return [...text.matchAll(new RegExp('```' + lang + '\\n([\\s\\S]*?)```', 'g'))].map((m) => m[1]!);
  }

  /** Runs a recipe's `npx vessel-hydro …` line with the built command and `env` (shell variables expanded from it). */
  function runRecipeLine(line: string, env: Record<string, string>): Promise<{ status: number | null; stdout: string; stderr: string }> {
    const expanded = line.replace(/\$(\w+)/g, (_, k: string) => env[k] ?? '').replace(/\$\{\{\s*matrix\.shard\s*\}\}/g, env['MATRIX_SHARD'] ?? '');
    const args = expanded.trim().split(/\s+/);
    expect(args.slice(0, 2)).toEqual(['npx', 'vessel-hydro']);
    return runAsync(args.slice(2), env);
  }

  /** Checks that every cell of `dir` was run by shard index % 4 of 4, and that the merge of the recipe is complete. */
  function expectSplit(dir: string, cells: number): void {
    const files = cellFiles(dir);
    expect(files).toHaveLength(cells);
    for (const f of files) {
      const cell = JSON.parse(readFileSync(join(scratch, dir, 'cells', f), 'utf8')) as { index: number; shard: string };
      expect(cell.shard).toBe(`${cell.index % 4}/4`);
    }
  }

  it('runs the Slurm recipe with the array variables set, and its merge', async () => {
    study('study.yaml', GRID);
    const [run, merge] = recipeBlocks('sh').filter((b) => b.includes('#SBATCH'));
    const line = run!.split('\n').find((l) => l.startsWith('npx vessel-hydro study run'))!;
    const results = await Promise.all([0, 1, 2, 3].map((id) => runRecipeLine(line, { SLURM_ARRAY_TASK_ID: String(id), SLURM_ARRAY_TASK_COUNT: '4', SLURM_ARRAY_TASK_MIN: '0', SLURM_CPUS_PER_TASK: '1' })));
    for (const r of results) expect(r.status, r.stderr).toBe(0);
    expectSplit('runs/operability', 24);
    // without --shard the same variables give the same split (SLURM_ARRAY_TASK_MIN 1 with ids 1 … 4)
    const auto = await Promise.all([1, 2, 3, 4].map((id) => runAsync(['study', 'run', 'study.yaml', '--out', 'slurm-auto', '--workers', '1'], { SLURM_ARRAY_TASK_ID: String(id), SLURM_ARRAY_TASK_COUNT: '4', SLURM_ARRAY_TASK_MIN: '1' })));
    for (const r of auto) expect(r.stderr).toMatch(/from SLURM_ARRAY_TASK_ID=/);
    expectSplit('slurm-auto', 24);
    const mergeLine = merge!.split('\n').find((l) => l.startsWith('npx vessel-hydro study merge'))!;
    const m = await runRecipeLine(mergeLine, {});
    expect(m.status, m.stderr).toBe(0);
    expect(existsSync(join(scratch, 'results.parquet'))).toBe(true);
    rmSync(join(scratch, 'runs'), { recursive: true });
  }, 120_000);

  it('runs the Kubernetes Indexed Job\'s container command with JOB_COMPLETION_INDEX set', async () => {
    const job = parseYaml(recipeBlocks('yaml').find((b) => b.includes('kind: Job'))!) as {
      spec: { completions: number; completionMode: string; template: { spec: { containers: { command: string[]; env: { name: string; value: string }[] }[] } } };
    };
    expect(job.spec.completionMode).toBe('Indexed');
    const container = job.spec.template.spec.containers[0]!;
    const env = Object.fromEntries(container.env.map((e) => [e.name, e.value]));
    expect(Number(env['VESSEL_HYDRO_SHARD_COUNT'])).toBe(job.spec.completions);
    const results = await Promise.all(Array.from({ length: job.spec.completions }, (_, i) => runRecipeLine(container.command.join(' '), { ...env, JOB_COMPLETION_INDEX: String(i) })));
    for (const r of results) {
      expect(r.status, r.stderr).toBe(0);
      expect(r.stderr).toMatch(/from JOB_COMPLETION_INDEX=\d, VESSEL_HYDRO_SHARD_COUNT=4/);
    }
    expectSplit('runs/operability', 24);
    rmSync(join(scratch, 'runs'), { recursive: true });
  }, 120_000);

  it('runs the CI matrix\'s shard command for each matrix value', async () => {
    const workflow = parseYaml(recipeBlocks('yaml').find((b) => b.includes('matrix'))!) as { jobs: { shard: { strategy: { matrix: { shard: number[] } }; steps: { run?: string }[] }; merge: { steps: { run?: string }[] } } };
    const line = workflow.jobs.shard.steps.find((s) => s.run?.startsWith('npx vessel-hydro study run'))!.run!;
    const results = await Promise.all(workflow.jobs.shard.strategy.matrix.shard.map((s) => runRecipeLine(line, { MATRIX_SHARD: String(s) })));
    for (const r of results) expect(r.status, r.stderr).toBe(0);
    expectSplit('runs/operability', 24);
    const m = await runRecipeLine(workflow.jobs.merge.steps.find((s) => s.run?.startsWith('npx vessel-hydro study merge'))!.run!, {});
    expect(m.status, m.stderr).toBe(0);
    rmSync(join(scratch, 'runs'), { recursive: true });
  }, 120_000);

  it('reports a corrupt cell file, moves it aside and runs the cell again', () => {
    study('small.yaml', 'axes: { x: [1, 2, 3, 4] }\n');
    expect(runBuilt(scratch, ['study', 'run', 'small.yaml', '--out', 'corrupt']).status).toBe(0);
    const cells = join(scratch, 'corrupt', 'cells');
    const good = readFileSync(join(cells, 'c000002.json'), 'utf8');
    writeFileSync(join(cells, 'c000002.json'), good.slice(0, 40));
    writeFileSync(join(cells, 'c000003.json'), good); // cell 2's file under cell 3's name
    const merge = runBuilt(scratch, ['study', 'merge', 'corrupt', '--out', 'corrupt.csv']);
    expect(merge.status).toBe(1);
    expect(merge.stderr).toMatch(/cell 2 \(x 3\): c000002\.json is corrupt \(not valid JSON/);
    expect(merge.stderr).toMatch(/cell 3 \(x 4\): c000003\.json is corrupt \(its index, seed or axis values are not the cell's\)/);
    const rerun = runBuilt(scratch, ['study', 'run', 'small.yaml', '--out', 'corrupt']);
    expect(rerun.status, rerun.stderr).toBe(0);
    expect(rerun.stderr).toMatch(/warning: c000002\.json \(cell 2\) is corrupt \(not valid JSON \([^)]*\)\); moved aside to c000002\.json\.\d+\.corrupt, the cell runs again/);
    expect(rerun.stderr).toMatch(/2 done already, 2 to run/);
    expect(readdirSync(cells).filter((f) => f.endsWith('.corrupt'))).toHaveLength(2);
    expect(readFileSync(join(cells, 'c000002.json'), 'utf8').replace(/"elapsedMs":[^,]*,/, '')).toBe(good.replace(/"elapsedMs":[^,]*,/, ''));
    expect(runBuilt(scratch, ['study', 'merge', 'corrupt', '--out', 'corrupt.csv']).status).toBe(0);
  }, 60_000);

  it('removes temporary files a killed run left, once they are ten minutes old', () => {
    study('tmp.yaml', 'axes: { x: [1] }\n');
    mkdirSync(join(scratch, 'tmpdir', 'cells'), { recursive: true });
    const old = join(scratch, 'tmpdir', 'cells', 'c000000.json.123.abc.tmp');
    const fresh = join(scratch, 'tmpdir', 'cells', 'c000001.json.124.abd.tmp');
    writeFileSync(old, '{');
    writeFileSync(fresh, '{');
    const past = (Date.now() - 11 * 60 * 1000) / 1000;
    utimesSync(old, past, past);
    expect(runBuilt(scratch, ['study', 'run', 'tmp.yaml', '--out', 'tmpdir']).status).toBe(0);
    expect(existsSync(old)).toBe(false);
    expect(existsSync(fresh)).toBe(true);
    expect(statSync(join(scratch, 'tmpdir', 'cells', 'c000000.json')).isFile()).toBe(true);
  }, 60_000);

  it('records a cell whose case fails with its error, and writes the kind\'s merged files', () => {
    study('fails.yaml', 'axes: { x: [1, 2, 3] }\ncase: { failAt: 2, payload: true }\n');
    const r = runBuilt(scratch, ['study', 'run', 'fails.yaml', '--out', 'fails']);
    expect(r.status, r.stderr).toBe(0);
    expect(r.stderr).toMatch(/cell 1 \(x 2\) failed: the model diverged at x = 2; recorded with its error/);
    const m = runBuilt(scratch, ['study', 'merge', 'fails', '--out', 'fails/table.csv']);
    expect(m.status, m.stderr).toBe(0);
    const rows = readFileSync(join(scratch, 'fails/table.csv'), 'utf8').trim().split('\n');
    expect(rows[0]).toBe('cell,x [m],seed,u max [m],v std [N],go,error');
    expect(rows[2]).toMatch(/^1,2,\d+,NaN,NaN,0,"the model diverged at x = 2"$/);
    expect(rows[1]).toMatch(/,""$/);
    expect(readFileSync(join(scratch, 'fails/fails/sum.txt'), 'utf8')).toMatch(/^3 cells, sum of u NaN/);
  }, 60_000);

  it.each([
    ['an unknown axis', 'axes: { x: [1], wind: [3] }\n', /axes\.wind is not an axis of a \.\/hash-kind\.mjs study; its axes are x \[m\]/],
    ['a grid with zero cells', 'axes: { x: [] }\n', /axes\.x has no values, so the grid has zero cells/],
  ])('refuses %s before running anything', (_what, body, message) => {
    study('bad.yaml', body);
    const r = runBuilt(scratch, ['study', 'run', 'bad.yaml', '--out', 'bad']);
    expect(r.status).toBe(1);
    expect(r.stderr).toMatch(message);
    expect(existsSync(join(scratch, 'bad'))).toBe(false);
  });

  it('refuses --shard 5/4, a missing --out and another study\'s folder', () => {
    study('s1.yaml', 'axes: { x: [1, 2] }\n');
    const shard = runBuilt(scratch, ['study', 'run', 's1.yaml', '--shard', '5/4', '--out', 'other']);
    expect(shard.status).toBe(2);
    expect(shard.stderr).toMatch(/--shard 5\/4: shards are numbered 0 … 3 for N = 4, so I must be below 4/);
    expect(runBuilt(scratch, ['study', 'run', 's1.yaml']).stderr).toMatch(/--out DIR/);
    expect(runBuilt(scratch, ['study', 'run', 's1.yaml', '--out', 'other']).status).toBe(0);
    study('s2.yaml', 'axes: { x: [1, 3] }\n');
    const other = runBuilt(scratch, ['study', 'run', 's2.yaml', '--out', 'other']);
    expect(other.status).toBe(1);
    expect(other.stderr).toMatch(/is study "s1" \(digest [0-9a-f]{16}\), not this study "s2"/);
    expect(runBuilt(scratch, ['study', 'merge', 'nowhere', '--out', 'x.csv']).stderr).toMatch(/nowhere is not the output folder of a study run/);
    expect(runBuilt(scratch, ['study', 'merge', 'other', '--out', 'x.xlsx']).status).toBe(2);
    expect(runBuilt(scratch, ['study', '--help']).stdout).toMatch(/vessel-hydro study run <study\.json\|yaml> \[--shard I\/N\] --out DIR/);
  });
});
