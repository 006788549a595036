// Pages import only the public entries (issue 13): eslint.config.js forbids `src/` paths in examples/**. The rule
// is checked through ESLint's Node API with the repository's config, on snippets linted as if they were pages.
import { describe, expect, it } from 'vitest';
import { resolve } from 'node:path';
import { ESLint } from 'eslint';

const root = resolve(import.meta.dirname, '../..');
const eslint = new ESLint({ cwd: root });

async function errors(code: string, file: string): Promise<{ ruleId: string | null; message: string }[]> {
  const [result] = await eslint.lintText(code, { filePath: resolve(root, file) });
  return (result?.messages ?? []).filter((m) => m.severity === 2).map((m) => ({ ruleId: m.ruleId, message: m.message }));
}

describe('examples import only vessel-hydro and vessel-hydro/three (eslint.config.js)', () => {
  it('reports an import of a src/ module from a page', async () => {
    const found = await errors("import { x } from '../src/motion/jensen/motions.js';\nexport const y = x;\n", 'examples/x.ts');
    expect(found).toHaveLength(1);
    expect(found[0]!.ruleId).toBe('no-restricted-imports');
    expect(found[0]!.message).toContain("'../src/motion/jensen/motions.js' import is restricted");
    expect(found[0]!.message).toContain("Pages import only the public entries 'vessel-hydro' and 'vessel-hydro/three'");
  });

  it('reports deeper paths, type-only imports and the src/ barrels too', async () => {
    for (const [code, file] of [
      ["import type { RaoTable } from '../../src/hydro/raoTable.js';\nexport type T = RaoTable;\n", 'examples/imported/x.ts'],
      ["import { Ship } from '../../src/index.js';\nexport const s = Ship;\n", 'examples/shared/x.ts'],
      ["import { SceneSync } from '../src/three/index.js';\nexport const s = SceneSync;\n", 'examples/x.js'],
    ] as const) {
      const found = await errors(code, file);
      expect(found.map((m) => m.ruleId), `${code} in ${file}`).toEqual(['no-restricted-imports']);
    }
  });

  it('accepts the public entries and local page modules', async () => {
    const code = "import { Ship } from 'vessel-hydro';\nimport { SceneSync } from 'vessel-hydro/three';\nimport { createCasePage } from './shared/casePage.js';\nexport const all = [Ship, SceneSync, createCasePage];\n";
    expect(await errors(code, 'examples/x.ts')).toEqual([]);
    expect(await errors("import { Ship } from 'vessel-hydro';\nexport const s = Ship;\n", 'examples/x.ts')).toEqual([]);
  });
});
