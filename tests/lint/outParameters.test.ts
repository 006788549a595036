// The out-parameter rule (docs/STYLE.md, project note to rule 13): a parameter named `out` is the last one, only
// an optional `offset` may follow it (several outputs, `outTime`, `outSeries` …, all come after the inputs). Checked over every function, method, constructor and function type in src/
// with the TypeScript parser, so a new breach fails here with its file, line and signature.
import { describe, expect, it } from 'vitest';
import { readFileSync } from 'node:fs';
import { resolve } from 'node:path';
import ts from 'typescript';
import { filesUnder, repoRoot } from '../helpers/files.js';

/** `file:line name(params)` of every signature in `text` whose `out` parameter is followed by anything but `offset`. */
export function outParameterBreaches(fileName: string, text: string): string[] {
  const source = ts.createSourceFile(fileName, text, ts.ScriptTarget.Latest, true);
  const breaches: string[] = [];
  const visit = (node: ts.Node): void => {
    if (ts.isFunctionLike(node)) {
      const names = node.parameters.map((p) => p.name.getText(source));
      // `out`, or `outTime`, `outSeries` … where a method fills several arrays: all of them after the inputs.
      const isOut = (name: string): boolean => /^out([A-Z]\w*)?$/.test(name);
      const at = names.findIndex(isOut);
      if (at >= 0) {
        const after = names.slice(at + 1).filter((name) => !isOut(name));
        if (after.length > 1 || (after.length === 1 && after[0] !== 'offset')) {
          const line = source.getLineAndCharacterOfPosition(node.getStart(source)).line + 1;
          const name = node.name ? node.name.getText(source) : '(anonymous)';
          breaches.push(`${fileName}:${line} ${name}(${names.join(', ')})`);
        }
      }
    }
    ts.forEachChild(node, visit);
  };
  visit(source);
  return breaches;
}

describe('out-parameter rule', () => {
  it('finds a breach in a probe (out before another parameter) and accepts out last or before offset', () => {
    const probe = [
      'export function bad(out: Float64Array, x: number): Float64Array { return out; }',
      'class A { middle(pose: number[], out: number[], body = 0): number[] { return out; } }',
      'export function good(x: number, out: Float64Array, offset = 0): Float64Array { return out; }',
      'export type Load = (t: number, out: Float64Array) => void;',
      'export function two(channels: number[], outTime: number[], outSeries: number[][]): number { return 0; }',
      'export function early(outTime: number[], channels: number[], outSeries: number[][]): number { return 0; }',
    ].join('\n');
    const found = outParameterBreaches('probe.ts', probe);
    expect(found).toEqual(['probe.ts:1 bad(out, x)', 'probe.ts:2 middle(pose, out, body)', 'probe.ts:6 early(outTime, channels, outSeries)']);
  });

  it('holds over src/', () => {
    const breaches = filesUnder('src')
      .filter((file) => file.endsWith('.ts'))
      .flatMap((file) => outParameterBreaches(file, readFileSync(resolve(repoRoot, file), 'utf8')));
    expect(breaches).toEqual([]);
  });
});
