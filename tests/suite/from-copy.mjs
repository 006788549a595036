// Runs the test suite from a copy of the repository in a temporary folder of another name, to show that it needs
// nothing outside the repository and skips nothing:
//   node tests/suite/from-copy.mjs                 # the unit project (vitest --project unit)
//   node tests/suite/from-copy.mjs e2e tests/e2e/pages.test.ts   # a vitest project and optional file filters
// Copies the files git knows (tracked and untracked-but-not-ignored; so no node_modules, dist, dist-site,
// test-results, .git), links node_modules, runs vitest with the verbose reporter and fails unless every test
// file and test passed and none was skipped or marked todo. The copy is removed afterwards.
import { execFileSync, spawnSync } from 'node:child_process';
import { cpSync, mkdirSync, mkdtempSync, rmSync, symlinkSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { dirname, join, resolve } from 'node:path';

const root = resolve(import.meta.dirname, '../..');
const [project = 'unit', ...filters] = process.argv.slice(2);
const scratch = mkdtempSync(join(tmpdir(), 'vessel-hydro-copy-'));
const copy = join(scratch, 'elsewhere');
try {
  const files = execFileSync('git', ['ls-files', '-z', '--cached', '--others', '--exclude-standard'], { cwd: root, encoding: 'utf8' })
    .split('\0')
    .filter((f) => f && f !== 'node_modules' && !f.startsWith('node_modules/'));
  for (const f of files) {
    mkdirSync(dirname(join(copy, f)), { recursive: true });
    try {
      cpSync(join(root, f), join(copy, f));
    } catch (error) {
      if (error.code !== 'ENOENT') throw error; // deleted in the work tree but not yet committed
    }
  }
  symlinkSync(resolve(root, 'node_modules'), join(copy, 'node_modules'), 'dir');
  const vitest = resolve(root, 'node_modules/vitest/vitest.mjs');
  const run = spawnSync(process.execPath, [vitest, 'run', '--project', project, '--reporter=verbose', ...filters], { cwd: copy, encoding: 'utf8', env: { ...process.env, NO_COLOR: '1' } });
  const out = `${run.stdout}\n${run.stderr}`.replace(/\u001b\[[0-9;]*m/g, '');
  const summary = out.split('\n').filter((l) => /^\s*(Test Files|Tests)\s/.test(l));
  process.stdout.write(`${files.length} files copied to ${copy}\n${summary.join('\n')}\n`);
  const problems = [];
  if (run.status !== 0) problems.push(`vitest exited with ${run.status}`);
  if (summary.length < 2) problems.push('no vitest summary found');
  if (summary.some((l) => /skipped|todo|failed/.test(l))) problems.push('some tests were skipped, todo or failed');
  if (problems.length > 0) {
    process.stdout.write(out);
    process.stderr.write(`from-copy: ${problems.join('; ')}\n`);
    process.exitCode = 1;
  }
} finally {
  rmSync(scratch, { recursive: true, force: true });
}
