// A file a person can hold in their head (docs/STYLE.md rule 12): no source file in src/ over 600 lines.
import { describe, expect, it } from 'vitest';
import { readFileSync } from 'node:fs';
import { resolve } from 'node:path';
import { filesUnder, repoRoot } from '../helpers/files.js';

const MAX_LINES = 600;

describe('file size', () => {
  it(`no file in src/ has more than ${MAX_LINES} lines`, () => {
    const long = filesUnder('src')
      .filter((file) => file.endsWith('.ts'))
      .map((file) => ({ file, lines: readFileSync(resolve(repoRoot, file), 'utf8').split('\n').length - 1 }))
      .filter((entry) => entry.lines > MAX_LINES)
      .map((entry) => `${entry.file}: ${entry.lines} lines`);
    expect(long).toEqual([]);
  });
});
