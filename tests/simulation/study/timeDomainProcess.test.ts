// The time-domain kind is deterministic across processes (issue 26: "the result of a cell never depends on the
// sharding"): cells of a moored barge study run in another Node process (the library bundled by Vite, the cells in
// the reverse order, its own load of the case) give the same bits as in this process.
import { spawnSync } from 'node:child_process';
import { mkdirSync, mkdtempSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { join, resolve } from 'node:path';
import { describe, expect, it } from 'vitest';
import { readWamit, runTimeDomainCell, timeDomainStudy } from '../../../src/index.js';
import type { Study, StudyCell } from '../../../src/simulation/study/kind.js';

const root = resolve(import.meta.dirname, '../../..');

/** The runner of the other process: loads the study of argv[2] and runs its cells in argv[3]'s order. */
const RUNNER = `
import { readFileSync } from 'node:fs';
import { readWamit, runTimeDomainCell, timeDomainStudy } from ${JSON.stringify(join(root, 'src/index.ts'))};
const { study, cells } = JSON.parse(readFileSync(process.argv[2], 'utf8'));
const files = Object.fromEntries(['1', '3', 'hst', '8'].map((e) => [e, readFileSync(${JSON.stringify(join(root, 'data/barge/barge.'))} + e, 'utf8')]));
const context = { readText: async () => '', readBytes: async () => new Uint8Array(), readDatabase: async () => readWamit(files, { baseName: 'barge', rho: 1025, g: 9.81 }), onWarning: () => undefined };
const c = await timeDomainStudy.load(study, context);
const out = {};
for (const cell of cells) out[cell.index] = runTimeDomainCell(c, cell, study).values;
process.stdout.write(JSON.stringify(out));
`;

describe('timeDomainStudy in another process', () => {
  it('gives every cell the bits it has here, with the cells in the reverse order', async () => {
    const study: Study = {
      name: 'process',
      kind: 'time-domain',
      seed: 1,
      axes: [{ name: 'hs', values: [1.5, 3] }, { name: 'tp', values: [9] }],
      case: {
        database: 'barge.1',
        mass: { mass: 10250000, cog: [0, 0, 1], radiiOfGyration: [7, 26, 27] },
        timeStep: 0.1,
        ramp: 20,
        transient: 40,
        duration: 80,
        damping: { surge: 0.2 },
        mooring: { lines: [[40, 8, 1, 1], [-40, 8, -1, 1], [-40, -8, -1, -1], [40, -8, 1, -1]].map(([x, y, cx, cy]) => ({ fairlead: [x, y, -5], anchor: [x! + 130.8 * cx!, y! + 130.8 * cy!, -50], length: 200, weight: 1000, stiffness: 1e9 })) },
      },
      statistics: { of: ['max', 'min', 'mean', 'std', 'mpm'] },
      criteria: undefined,
      fileName: 'process.json',
      digest: '0',
    };
    const cells: StudyCell[] = [
      { index: 0, values: { hs: 1.5, tp: 9 }, seed: 2654435769 },
      { index: 1, values: { hs: 3, tp: 9 }, seed: 40503 },
    ];
    const files = Object.fromEntries(['1', '3', 'hst', '8'].map((e) => [e, readFileSync(join(root, `data/barge/barge.${e}`), 'utf8')]));
    const c = await timeDomainStudy.load(study, { readText: async () => '', readBytes: async () => new Uint8Array(), readDatabase: async () => readWamit(files, { baseName: 'barge', rho: 1025, g: 9.81 }), onWarning: () => undefined });
    const here = cells.map((x) => runTimeDomainCell(c, x, study).values);

    mkdirSync(join(root, 'test-results'), { recursive: true });
    const dir = mkdtempSync(join(root, 'test-results', 'time-domain-process-'));
    try {
      writeFileSync(join(dir, 'runner.ts'), RUNNER);
      writeFileSync(join(dir, 'input.json'), JSON.stringify({ study, cells: [...cells].reverse() }));
      const { build } = await import('vite');
      await build({ configFile: false, root, logLevel: 'silent', build: { ssr: join(dir, 'runner.ts'), outDir: join(dir, 'out'), emptyOutDir: false, minify: false, rollupOptions: { output: { format: 'es', entryFileNames: 'runner.mjs' } } } });
      const r = spawnSync(process.execPath, [join(dir, 'out', 'runner.mjs'), join(dir, 'input.json')], { cwd: root, encoding: 'utf8' });
      expect(r.status, r.stderr).toBe(0);
      const there = JSON.parse(r.stdout) as Record<string, Record<string, number>>;
      for (const [i, values] of here.entries()) {
        expect(Object.keys(there[i]!)).toEqual(Object.keys(values));
        // JSON writes each double in its shortest round-trip form, so parsing it back gives the same bits.
        for (const [name, v] of Object.entries(values)) expect([i, name, Object.is(v, there[i]![name])]).toEqual([i, name, true]);
      }
      expect(here[0]!['line 1 tension max [N]']).not.toBe(here[1]!['line 1 tension max [N]']);
    } finally {
      rmSync(dir, { recursive: true, force: true });
    }
  }, 120_000);
});
