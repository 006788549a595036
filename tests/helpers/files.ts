// The repository's files for tests that scan source text (lint-like checks): one recursive walk.
import { readdirSync, statSync } from 'node:fs';
import { join, relative, resolve } from 'node:path';

/** The repository root (this file is tests/helpers/files.ts). */
export const repoRoot = resolve(import.meta.dirname, '../..');

/** Every file under `dir` (a path relative to the repository root), recursively, as root-relative paths with forward slashes. */
export function filesUnder(dir: string): string[] {
  const out: string[] = [];
  for (const name of readdirSync(resolve(repoRoot, dir))) {
    const full = resolve(repoRoot, dir, name);
    const path = relative(repoRoot, full).split('\\').join('/');
    if (statSync(full).isDirectory()) out.push(...filesUnder(path));
    else out.push(path);
  }
  return out;
}
