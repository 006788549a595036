// Every repository path the documents name exists: docs/*.md (but STYLE.md, whose paths are other projects'), README.md and bench/README.md mention files and
// folders under src/, tests/, tools/, examples/, data/, specs/ and bench/ (with or without backticks); a path
// that was moved or removed fails here with its document, line and path. Globs (`tests/mooring/couplings*.test.ts`,
// `tests/**`) and braces (`src/hydro/bem/{influence,assembly}.ts`) must match at least one path; placeholders
// (`tests/<dir>`, `src/…`) and struck-out paths (`~~src/old.ts~~`, a correction in a copied design text) are not
// checked.
import { existsSync, readdirSync, readFileSync } from 'node:fs';
import { join, relative, resolve } from 'node:path';
import { describe, expect, it } from 'vitest';
import { documentedPaths, expandBraces } from './paths.js';

const root = resolve(import.meta.dirname, '../..');

function documents(): string[] {
  // docs/STYLE.md names files of other projects (three.js's src/math/Vector3.js, gl-matrix's src/vec3.ts): not ours.
  const docs = readdirSync(join(root, 'docs')).filter((f) => f.endsWith('.md') && f !== 'STYLE.md').map((f) => `docs/${f}`);
  return [...docs.sort(), 'README.md', 'bench/README.md'];
}

/** Every file and folder of the repository below `dir` (relative to the root), without node_modules and dot folders. */
function walk(dir: string, out: string[] = []): string[] {
  for (const entry of readdirSync(join(root, dir), { withFileTypes: true })) {
    if (entry.name.startsWith('.') || entry.name === 'node_modules') continue;
    const path = `${dir}/${entry.name}`;
    out.push(entry.isDirectory() ? `${path}/` : path);
    if (entry.isDirectory()) walk(path, out);
  }
  return out;
}

function globRegExp(pattern: string): RegExp {
  let source = '';
  for (let i = 0; i < pattern.length; i++) {
    const c = pattern[i]!;
    if (c === '*' && pattern[i + 1] === '*') {
      source += '.*';
      i++;
    } else if (c === '*') source += '[^/]*';
    else source += c.replace(/[.+?^${}()|[\]\\]/g, '\\$&');
  }
  return new RegExp(`^${source}/?$`);
}

const trees = new Map<string, string[]>();
function exists(path: string): boolean {
  return expandBraces(path).some((p) => {
    if (!p.includes('*')) return existsSync(join(root, p));
    const top = p.split('/')[0]!;
    if (!trees.has(top)) trees.set(top, existsSync(join(root, top)) ? walk(top) : []);
    const re = globRegExp(p);
    return trees.get(top)!.some((f) => re.test(f));
  });
}

describe('documented paths', () => {
  it('finds paths with and without backticks, globs and braces, and skips placeholders, URLs and struck-out paths', () => {
    const text = [
      'See `src/hydro/frequency.ts` and tests/docs/paths.test.ts, then src/math/ (folders too).',
      'Globs tests/mooring/couplings*.test.ts; braces `src/hydro/{database,raoTable}.ts`: line refs src/index.ts:12.',
      'Not these: tests/<dir>, src/…, https://github.com/x/y/blob/main/src/a.ts, ~~`src/motion/frequency.ts`~~, vessel-hydro/three.',
    ].join('\n');
    expect(documentedPaths(text)).toEqual([
      { line: 1, path: 'src/hydro/frequency.ts' },
      { line: 1, path: 'tests/docs/paths.test.ts' },
      { line: 1, path: 'src/math/' },
      { line: 2, path: 'tests/mooring/couplings*.test.ts' },
      { line: 2, path: 'src/hydro/{database,raoTable}.ts' },
      { line: 2, path: 'src/index.ts' },
    ]);
    expect(expandBraces('src/hydro/bem/{influence,assembly}.ts')).toEqual(['src/hydro/bem/influence.ts', 'src/hydro/bem/assembly.ts']);
    expect(exists('tests/mooring/couplings*.test.ts')).toBe(true);
    expect(exists('tests/**/paths.test.ts')).toBe(true);
    expect(exists('src/hydro/{database,raoTable}.ts')).toBe(true);
    expect(exists('src/motion/frequency.ts')).toBe(false);
    expect(exists('src/hydro/{database,nothing}.ts')).toBe(true); // one of the expansions is enough
  });

  it('every path named in docs/*.md, README.md and bench/README.md exists', () => {
    const missing: string[] = [];
    let checked = 0;
    for (const doc of documents()) {
      for (const { line, path } of documentedPaths(readFileSync(join(root, doc), 'utf8'))) {
        checked++;
        if (!exists(path)) missing.push(`${relative(root, join(root, doc))}:${line}: ${path}`);
      }
    }
    expect(checked).toBeGreaterThan(100);
    expect(missing, `documented paths that do not exist (document:line: path):\n  ${missing.join('\n  ')}\n`).toEqual([]);
  });
});
