// The layer rule (issue 13, docs/ARCHITECTURE.md): math < environment < ship < hydro < mooring < io < motion <
// simulation < twin < three, each folder of src/ importing only from itself and the layers below. ESLint
// (eslint.config.js, import-x/no-restricted-paths) enforces it; here it is run through its Node API on probe
// files placed in the layers, and on the real src/ tree.
import { describe, expect, it } from 'vitest';
import { readFileSync } from 'node:fs';
import { resolve } from 'node:path';
import { ESLint } from 'eslint';

const root = resolve(import.meta.dirname, '../..');
const eslint = new ESLint({ cwd: root });
const RULE = 'import-x/no-restricted-paths';

async function layerErrors(code: string, file: string): Promise<string[]> {
  const [result] = await eslint.lintText(code, { filePath: resolve(root, file) });
  return (result?.messages ?? []).filter((m) => m.severity === 2 && m.ruleId === RULE).map((m) => m.message);
}

describe('layer rule', () => {
  const UPWARD: [string, string, string][] = [
    ['math imports ship', 'src/math/__layer_probe__.ts', "import { Ship } from '../ship/Ship.js';\nexport const x = Ship;"],
    ['ship imports hydro', 'src/ship/__layer_probe__.ts', "import { HydroDatabase } from '../hydro/database.js';\nexport const x = HydroDatabase;"],
    ['motion imports three', 'src/motion/__layer_probe__.ts', "import { SceneSync } from '../three/sync.js';\nexport const x = SceneSync;"],
    ['a type-only import counts', 'src/environment/__layer_probe__.ts', "import type { ShipState } from '../ship/ShipState.js';\nexport type X = ShipState;"],
    ['a re-export counts', 'src/hydro/__layer_probe__.ts', "export { solveCatenary } from '../mooring/catenary/solution.js';"],
    ['mooring imports io', 'src/mooring/__layer_probe__.ts', "import { readWamit } from '../io/wamit.js';\nexport const x = readWamit;"],
    ['io imports simulation', 'src/io/__layer_probe__.ts', "import { SimulationClock } from '../simulation/clock.js';\nexport const x = SimulationClock;"],
    ['the base imports a layer', 'src/errors.ts', "import { Ship } from './ship/Ship.js';\nexport const x = Ship;"],
    ['the core entry imports three', 'src/index.ts', "export * from './three/index.js';"],
  ];
  for (const [what, file, code] of UPWARD) {
    it(`reports an upward import: ${what}`, async () => {
      const errors = await layerErrors(code, file);
      expect(errors.length, `${what} (${file}) was not reported`).toBe(1);
      expect(errors[0]).toMatch(/Layer rule/);
    });
  }

  const DOWNWARD: [string, string, string][] = [
    ['ship imports math and environment', 'src/ship/__layer_probe__.ts', "import { cmul } from '../math/complex.js';\nimport { waveNumber } from '../environment/waves.js';\nexport const x = [cmul, waveNumber];"],
    ['io imports ship (the reader over the spec types)', 'src/io/__layer_probe__.ts', "import { validateShipSpec } from '../ship/specValidation.js';\nexport const x = validateShipSpec;"],
    ['three imports the core', 'src/three/__layer_probe__.ts', "import { FossenModel } from '../motion/fossen/model.js';\nimport { RaoTable } from '../hydro/raoTable.js';\nexport const x = [FossenModel, RaoTable];"],
    ['a layer imports itself and the base', 'src/mooring/__layer_probe__.ts', "import { solveCatenary } from './catenary/solution.js';\nimport { VesselHydroError } from '../errors.js';\nimport { ignoreWarnings } from '../warnings.js';\nexport const x = [solveCatenary, VesselHydroError, ignoreWarnings];"],
    ['the entries import their package', 'src/three/index.ts', "export * from '../index.js';\nexport * from './sync.js';"],
  ];
  for (const [what, file, code] of DOWNWARD) {
    it(`accepts a downward import: ${what}`, async () => {
      expect(await layerErrors(code, file)).toEqual([]);
    });
  }

  // The integrator's gate: the real tree has no upward import.
  it('the src/ tree has no layer error', async () => {
    const results = await eslint.lintFiles(['src']);
    const found = results.flatMap((r) => r.messages.filter((m) => m.ruleId === RULE).map((m) => `${r.filePath.slice(root.length + 1)}:${m.line} ${m.message}`));
    expect(results.length).toBeGreaterThan(50);
    expect(found).toEqual([]);
  }, 120_000);

  it('is the layer order that docs/ARCHITECTURE.md draws', async () => {
    // The diagram lists the core folders top (twin/) to bottom (math/); three/ sits above the core.
    const diagram = readFileSync(resolve(root, 'docs/ARCHITECTURE.md'), 'utf8');
    const drawn = [...diagram.matchAll(/[├└]─ (\w+)\//g)].map((m) => m[1]!).reverse();
    expect(drawn).toEqual(['math', 'environment', 'ship', 'hydro', 'mooring', 'io', 'motion', 'simulation', 'twin']);
    const order = [...drawn, 'three'];
    // Each layer's zone forbids exactly the layers above it.
    const config = (await eslint.calculateConfigForFile(resolve(root, 'src/math/x.ts'))) as { rules: Record<string, unknown[]> };
    const zones = (config.rules[RULE]![1] as { zones: { target: string | string[]; from: string | string[] }[] }).zones;
    for (const [i, layer] of order.slice(0, -1).entries()) {
      const zone = zones.find((z) => z.target === `./src/${layer}`);
      expect(zone, layer).toBeDefined();
      expect([zone!.from].flat(), layer).toEqual(order.slice(i + 1).map((l) => `./src/${l}`));
    }
  });
});
