// Packs the library as the registry would ship it, installs the tarball into a scratch folder the way the README says
// (`npm pack`, then `npm install <path>/vessel-hydro-<version>.tgz`; offline, from npm's cache) and imports it from
// plain Node (ESM) and from TypeScript (NodeNext resolution), so users get what the tests exercise.
import { describe, it, expect, beforeAll, afterAll } from 'vitest';
import { execFileSync } from 'node:child_process';
import { mkdtempSync, writeFileSync, rmSync, readdirSync, readFileSync, mkdirSync, copyFileSync } from 'node:fs';
import * as sourceEntry from '../../src/index.js';
import { Ship, cabs, jensenMotions, jensenParamsFromFloatingCondition, parseShipSpec, solveCatenary } from '../../src/index.js';
import { tmpdir } from 'node:os';
import { join, resolve } from 'node:path';

const root = resolve(import.meta.dirname, '../..');
let scratch = '';
let tarballName = '';

function run(cmd: string, args: string[], cwd: string): string {
  return execFileSync(cmd, args, { cwd, encoding: 'utf8', stdio: ['ignore', 'pipe', 'pipe'], env: { ...process.env, npm_config_audit: 'false', npm_config_fund: 'false' } });
}

describe('npm package', () => {
  beforeAll(() => {
    scratch = mkdtempSync(join(tmpdir(), 'vessel-hydro-pack-'));
    run('npm', ['pack', '--pack-destination', scratch], root); // prepack builds dist/
    const tarball = readdirSync(scratch).find((f) => f.endsWith('.tgz'));
    if (!tarball) throw new Error('npm pack produced no tarball');
    tarballName = tarball;
    writeFileSync(join(scratch, 'package.json'), JSON.stringify({ name: 'scratch', version: '1.0.0', type: 'module', private: true }));
    const threeVersion = (JSON.parse(readFileSync(join(root, 'node_modules', 'three', 'package.json'), 'utf8')) as { version: string }).version;
    // the README's command, from the folder that holds the tarball: npm install ./vessel-hydro-<version>.tgz
    run('npm', ['install', '--offline', '--no-package-lock', `./${tarball}`, `three@${threeVersion}`], scratch);
  }, 300_000);

  afterAll(() => {
    if (scratch) rmSync(scratch, { recursive: true, force: true });
  });

  it('the README\'s install commands name the tarball npm pack writes', () => {
    const readme = readFileSync(join(root, 'README.md'), 'utf8');
    const section = readme.split('## Use it as a library')[1] ?? '';
    const sh = /```sh\n([\s\S]*?)```/.exec(section)?.[1] ?? '';
    const pkg = JSON.parse(readFileSync(join(root, 'package.json'), 'utf8')) as { name: string; version: string };
    expect(tarballName).toBe(`${pkg.name}-${pkg.version}.tgz`);
    expect(sh).toMatch(/npm install && npm pack/);
    expect(sh).toContain(`npm install ../vessel-hydro/${tarballName}`);
    expect(readme).toMatch(/not on the npm registry yet/);
    expect(readdirSync(join(scratch, 'node_modules', 'vessel-hydro')).sort()).toEqual(['LICENSE', 'README.md', 'bin', 'dist', 'package.json']);
  });

  it('imports from plain Node ESM, core and ./three', () => {
    writeFileSync(
      join(scratch, 'use.mjs'),
      [
        "import * as core from 'vessel-hydro';",
        "import * as scene from 'vessel-hydro/three';",
        'const env = new core.Environment({ depth: 50 });',
        "console.log(JSON.stringify({ rho: env.rho, exports: Object.keys(core).sort(), three: typeof scene }));",
      ].join('\n'),
    );
    const out = JSON.parse(run('node', ['use.mjs'], scratch));
    expect(out.rho).toBe(1025);
    // The tarball's entry exports exactly the names of the source entry (nothing lost or added by the build).
    expect(out.exports).toEqual(Object.keys(sourceEntry).sort());
    expect(out.three).toBe('object');
  });

  it('runs the README "use it as a library" example against the tarball', () => {
    const readme = readFileSync(join(root, 'README.md'), 'utf8');
    const section = readme.split('## Use it as a library')[1] ?? '';
    const code = /```js\n([\s\S]*?)```/.exec(section)?.[1];
    expect(code, 'README has a js block under "Use it as a library"').toBeTruthy();
    expect(code!.trim().split('\n').length).toBeLessThanOrEqual(10);
    mkdirSync(join(scratch, 'specs'), { recursive: true });
    copyFileSync(join(root, 'specs', 'psv.json'), join(scratch, 'specs', 'psv.json'));
    writeFileSync(join(scratch, 'first.mjs'), code!);
    const out = run('node', ['first.mjs'], scratch);
    // The printed numbers, each against the same quantity computed here from the source tree, to the printed
    // precision (toFixed rounding): draft, GMt, heave RAO, fairlead tension and length on the seabed.
    const printed = /PSV draft (\S+) m, GMt (\S+) m, heave RAO at 9 s head seas (\S+) m\/m\nmooring line: fairlead tension (\S+) kN, (\S+) m on the seabed \((\S+)\)/.exec(out);
    expect(printed, out).not.toBeNull();
    const fc = new Ship(parseShipSpec(JSON.parse(readFileSync(join(root, 'specs', 'psv.json'), 'utf8')))).floatingCondition();
    const rao = jensenMotions(jensenParamsFromFloatingCondition(fc), { omega: (2 * Math.PI) / 9, heading: Math.PI });
    const line = solveCatenary({ horizontalSpan: 800, verticalSpan: 200, length: 900, ea: 5e8, weight: 1200 });
    expect(printed!.slice(1)).toEqual([
      fc.draft.toFixed(2),
      fc.gmt.toFixed(2),
      cabs(rao.heave).toFixed(3),
      (line.fairleadTension / 1e3).toFixed(0),
      line.lengthOnSeabed.toFixed(0),
      'touchdown',
    ]);
    // specs/README gives the PSV's design condition: T = 5.84 m, GMt = 2.11 m.
    expect(fc.draft).toBeCloseTo(5.84, 2);
    expect(fc.gmt).toBeCloseTo(2.11, 2);
    // The line (inextensible within 0.1 %) against the closed-form touchdown catenary: with a = H/w,
    // suspended length s = √(h(h + 2a)) and horizontal span x = L − s + a·acosh(1 + h/a) = 800 m.
    const a = line.fairleadHorizontal / 1200;
    const s = Math.sqrt(200 * (200 + 2 * a));
    expect(900 - s + a * Math.acosh(1 + 200 / a)).toBeCloseTo(800, -1);
    expect(line.lengthOnSeabed).toBeCloseTo(900 - s, -1);
    expect(line.fairleadTension).toBeCloseTo(line.fairleadHorizontal + 1200 * 200, -4); // T = H + w h on a catenary
  });

  it('installs the vessel-hydro command (package.json bin) and runs it', () => {
    const usage = run('npx', ['--no-install', 'vessel-hydro', 'bem', '--help'], scratch);
    expect(usage).toMatch(/^Usage: vessel-hydro bem <mesh\.gdf/);
    const pkg = JSON.parse(readFileSync(join(root, 'package.json'), 'utf8')) as { version: string };
    expect(run('npx', ['--no-install', 'vessel-hydro', '--version'], scratch)).toBe(`${pkg.version}\n`);
  });

  it('type-checks a TypeScript consumer against the shipped declarations', () => {
    writeFileSync(
      join(scratch, 'use.ts'),
      [
        "import { Environment, type Complex } from 'vessel-hydro';",
        'const env: Environment = new Environment({ g: 9.80665 });',
        'const z: Complex = { re: env.g, im: 0 };',
        'export const value: number = z.re;',
      ].join('\n'),
    );
    writeFileSync(
      join(scratch, 'tsconfig.json'),
      JSON.stringify({ compilerOptions: { module: 'NodeNext', moduleResolution: 'NodeNext', target: 'ES2022', strict: true, noEmit: true, skipLibCheck: false, types: [] }, files: ['use.ts'] }),
    );
    const tsc = join(root, 'node_modules', 'typescript', 'bin', 'tsc');
    expect(() => run('node', [tsc, '-p', 'tsconfig.json'], scratch)).not.toThrow();
  });
});
