// docs/studies/bem.md says what it shows: its example study file passes the kind's check and loads, its table of
// panel counts and displacements is the loaded case's, its column list is the kind's, and its merge writes the files
// the document lists (run here at one period of the example's three, which leaves the file names as they are).
import { describe, expect, it } from 'vitest';
import { readFileSync } from 'node:fs';
import { resolve } from 'node:path';
import { parse } from 'yaml';
import { bemStudy } from '../../../src/simulation/study/bem.js';
import { bemConditionKey } from '../../../src/simulation/study/bemCase.js';
import { bemStudyOf, cellsOf, fileContext } from './bemHelpers.js';

const text = readFileSync(resolve(import.meta.dirname, '../../../docs/studies/bem.md'), 'utf8');
const file = parse(/```yaml\n([\s\S]*?)```/.exec(text)![1]!) as { kind: string; axes: Record<string, (number | string)[]>; case: Record<string, unknown> };
const study = bemStudyOf(file.axes, file.case);

describe('docs/studies/bem.md', () => {
  it('example study: checks, loads, and has the document\'s panel counts and displacements', async () => {
    expect(file.kind).toBe('bem');
    bemStudy.check(study);
    const c = await bemStudy.load(study, fileContext());
    const rows = [...text.matchAll(/^\| (\w+) +\| ([\d.]+) +\| (\d+) +\| (\d+) +\|$/gm)];
    expect(rows.length).toBe(4);
    for (const [, hull, draft, panels, displacement] of rows) {
      const condition = c.conditions.get(bemConditionKey(hull!, Number(draft)))!;
      expect(condition.body.mesh.panelCount).toBe(Number(panels));
      expect(Math.abs(condition.displacement - Number(displacement))).toBeLessThan(1e-9 * Number(displacement));
    }
    expect(cellsOf(study).length).toBe(12); // "Twelve cells"
    expect(text).toContain('Twelve cells (2 hulls × 2 drafts × 3 periods)');
  });

  it('lists the kind\'s columns and the files its merge writes', async () => {
    const listed = /Every cell gives these columns[^\n]*\n\n([\s\S]*?)\n\n/.exec(text)![1]!;
    const names = [...listed.matchAll(/`([^`]+)`/g)].map((m) => m[1]!.replace('<heading>', '180'));
    expect(names).toEqual(bemStudy.columns(study).map((col) => col.name));
    const one = bemStudyOf({ ...file.axes, period: [8] }, file.case);
    const c = await bemStudy.load(one, fileContext());
    const cells = cellsOf(one);
    const outputs = [];
    for (const cell of cells) outputs.push({ cell, output: await bemStudy.run(c, cell, one) });
    const files = await bemStudy.merge!(one, outputs);
    const sentence = /The merge writes, for each of ([\s\S]*?)\.\n?$/.exec(text.trimEnd())![1]!;
    const [stems, exts] = sentence.split(', the files');
    const expected = [...stems!.matchAll(/`([^`]+)`/g)].flatMap((s) => [...exts!.matchAll(/`([^`]+)`/g)].map((e) => `${s[1]}${e[1]}`));
    expect(expected.length).toBe(28);
    expect(Object.keys(files).sort()).toEqual(expected.sort());
  }, 30_000);
});
