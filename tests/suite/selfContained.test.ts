// The test suite runs from any copy of the repository and runs all of itself: no test reads a file outside the
// repository (a sibling folder or an absolute machine path), and no test file skips, restricts or postpones tests
// (skip, skipIf, runIf, todo, only), so a missing fixture or browser fails instead of quietly passing.
// The patterns below are assembled from pieces so that this file does not match itself.
import { readFileSync } from 'node:fs';
import { resolve } from 'node:path';
import { describe, expect, it } from 'vitest';
import { filesUnder, repoRoot } from '../helpers/files.js';

/** Text of a file, or undefined for binary files (a NUL byte in the first 8 kB). */
function textOf(path: string): string | undefined {
  const bytes = readFileSync(resolve(repoRoot, path));
  if (bytes.subarray(0, 8192).includes(0)) return undefined;
  return bytes.toString('utf8');
}

const allFiles = filesUnder('tests');
/** Fixture provenance notes may name where a file came from; everything else may not point outside the copy. */
const provenance = /^tests\/fixtures\/.*\/(README|SOURCE)\.md$|^tests\/fixtures\/(README|SOURCE)\.md$/;
const scanned = allFiles.filter((f) => !provenance.test(f));
const testFiles = allFiles.filter((f) => /\.(test|spec|bench)\.[cm]?[jt]s$/.test(f));

const sibling = '..' + '/shared';
const machineRoots = ['work', 'home', 'tmp', 'usr', 'Users', 'mnt', 'opt', 'root', 'var', 'srv', 'private', 'Volumes'];
/** A quoted string, URL or template starting with an absolute POSIX path under a machine folder, or a drive path. */
const absolutePath = new RegExp(`(?:['"\`(=]|file://|^|\\s)/(?:${machineRoots.join('|')})/|\\b[A-Za-z]:[\\\\/](?:Users|work|home)`, 'm');
const modifiers = ['skip', 'skipIf', 'runIf', 'todo', 'only'];
const runners = ['it', 'test', 'describe', 'suite', 'bench'];
/** A runner (it, test, describe …) with a skipping or restricting modifier, also after concurrent/each. */
const skipCall = new RegExp(`\\b(?:${runners.join('|')})(?:\\s*\\.\\s*(?:concurrent|sequential|each|fails))*\\s*\\.\\s*(?:${modifiers.join('|')})\\b`);
/** Skipping from the test context, and an early return when a file does not exist. */
const contextSkip = new RegExp(`\\b(?:ctx|context|task)\\s*\\.\\s*${modifiers[0]}\\s*\\(`);
const existsGuard = new RegExp(`if\\s*\\(\\s*!\\s*(?:fs\\.)?${'exists'}Sync\\([^)]*\\)\\s*\\)\\s*(?:\\{\\s*)?return\\b`);

describe('the test suite is self-contained', () => {
  it('finds the test files it checks', () => {
    expect(testFiles).toContain('tests/suite/selfContained.test.ts');
    expect(testFiles.length).toBeGreaterThan(50);
  });

  it(`no file under tests/ reads ${sibling} or an absolute machine path`, () => {
    const offenders: string[] = [];
    for (const file of scanned) {
      const text = textOf(file);
      if (text === undefined) continue;
      text.split('\n').forEach((line, i) => {
        if (line.includes(sibling) || absolutePath.test(line)) offenders.push(`${file}:${i + 1}: ${line.trim()}`);
      });
    }
    expect(offenders).toEqual([]);
  });

  it('no test file skips, restricts or postpones tests (skip, skipIf, runIf, todo, only, ctx.skip, existsSync guards)', () => {
    const offenders: string[] = [];
    for (const file of testFiles) {
      textOf(file)!
        .split('\n')
        .forEach((line, i) => {
          if (skipCall.test(line) || contextSkip.test(line) || existsGuard.test(line)) offenders.push(`${file}:${i + 1}: ${line.trim()}`);
        });
    }
    expect(offenders).toEqual([]);
  });

  it('the patterns catch what they are meant to catch', () => {
    const bad = [
      ['it', 'skipIf(!found)'].join('.'),
      ['describe', 'skip("x"'].join('.'),
      ['test', 'concurrent', 'only('].join('.'),
      ['it', 'todo("later")'].join('.'),
      ['describe', 'runIf(ci)('].join('.'),
    ];
    for (const line of bad) expect(skipCall.test(line), line).toBe(true);
    expect(contextSkip.test(['ctx', 'skip()'].join('.'))).toBe(true);
    expect(existsGuard.test(`if (!${'exists'}Sync(file)) return;`)).toBe(true);
    expect(absolutePath.test(`const p = '/${'work'}/shared/x.json';`)).toBe(true);
    expect(absolutePath.test(`new URL('file:///${'home'}/me/x.json')`)).toBe(true);
    expect(absolutePath.test(`'C:\\${'Users'}\\me'`)).toBe(true);
    // Not offences: site routes, URLs, relative fixture paths, words such as "skipped".
    for (const ok of ["page.goto(`${base}/docs/index.html`)", "new URL('../fixtures/vesseljs/PX121.json', import.meta.url)", 'the skipped rows', "'https://github.com/shiplab/vesseljs'"]) {
      expect(skipCall.test(ok) || absolutePath.test(ok) || ok.includes(sibling), ok).toBe(false);
    }
  });
});
