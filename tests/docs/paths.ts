/**
 * Repository paths named in a Markdown document (for tests/docs/paths.test.ts): `src/…`, `tests/…`, `tools/…`,
 * `examples/…`, `data/…`, `specs/…`, `bench/…`, with or without backticks.
 */

/** One path mention: the 1-based line and the path as written (globs and braces kept). */
export interface PathMention {
  line: number;
  path: string;
}

// A path starts a word (not inside a URL or another path) with one of the repository's top folders, and runs on
// through path characters, globs and {a,b} braces; a line reference (`:12`) or punctuation ends it.
const PATH = /(?<![\w./~:@-])(?:src|tests|tools|examples|data|specs|bench)\/(?:[\w.*…<>-]|\/|\{[^}\s]*\})*/g;

/** Every repository path mentioned in `text`, in order; placeholders (`<dir>`, `…`) and `~~struck-out~~` spans are skipped. */
export function documentedPaths(text: string): PathMention[] {
  const out: PathMention[] = [];
  text.split('\n').forEach((raw, i) => {
    const line = raw.replace(/~~.*?~~/g, '');
    for (const match of line.matchAll(PATH)) {
      const path = match[0].replace(/[.-]+$/, '');
      if (/[<>…]/.test(path)) continue;
      out.push({ line: i + 1, path });
    }
  });
  return out;
}

/** `a/{b,c}.ts` → `a/b.ts`, `a/c.ts` (nested and repeated braces expanded). */
export function expandBraces(path: string): string[] {
  const match = /\{([^{}]*)\}/.exec(path);
  if (!match) return [path];
  const head = path.slice(0, match.index);
  const tail = path.slice(match.index + match[0].length);
  return match[1]!.split(',').flatMap((part) => expandBraces(`${head}${part}${tail}`));
}
