// The API reference is TypeDoc's (typedoc.json, tools/docs/apiReference.ts). The public-name list equals the
// reference: the names src/index.ts and src/three/index.ts export (by the TypeScript checker, so this holds for
// `export *` barrels and for an explicit list alike) are exactly the names TypeDoc documents; every name of the
// contract in docs/API.md is among them; every exported function, class and member has its TSDoc (STYLE.md
// rule 2); and the HTML pages run under the site's CSP (no inline script or style) with a search index.
import { describe, expect, it, beforeAll, afterAll } from 'vitest';
import { existsSync, mkdtempSync, readdirSync, readFileSync, rmSync, statSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join, resolve } from 'node:path';
import type { Comment, DeclarationReflection, ProjectReflection } from 'typedoc';
import * as core from '../../src/index.js';
import * as three from '../../src/three/index.js';
import { API_ENTRIES, apiModule, convertApi, documentedNames, exportedNames, type ApiProject } from '../../tools/docs/apiReference.js';

const root = resolve(import.meta.dirname, '../..');
let api: ApiProject;
let project: ProjectReflection;
let html = '';

beforeAll(async () => {
  api = await convertApi(root);
  project = api.project;
  html = mkdtempSync(join(tmpdir(), 'vessel-hydro-api-'));
  await api.app.generateDocs(project, html);
}, 300_000);

afterAll(() => {
  if (html) rmSync(html, { recursive: true, force: true });
});

const CORE = 'vessel-hydro';
const THREE = 'vessel-hydro/three';
const child = (module: string, name: string): DeclarationReflection => {
  const found = apiModule(project, module).children?.find((c) => c.name === name);
  if (!found) throw new Error(`${name} is not in the ${module} reference`);
  return found;
};

/** The TSDoc of a reflection wherever TypeDoc keeps it (declaration, first call signature, accessor). */
function commentOf(r: DeclarationReflection): Comment | undefined {
  return r.comment ?? r.signatures?.[0]?.comment ?? r.getSignature?.comment ?? r.setSignature?.comment;
}
const hasSummary = (r: DeclarationReflection): boolean => !!commentOf(r)?.summary.some((part) => part.text.trim() !== '');

/**
 * The public names docs/API.md promises, by section. A section about a feature of a later issue (heading
 * `… (…, issue "…")`) is not yet in the code and is skipped; the example-page section is about pages, not the
 * library. A name is the leading identifier of a code span: a PascalCase type or class, or a function written
 * as a call at the start of a list item.
 */
const JS_GLOBALS = new Set(['Infinity', 'NaN', 'Promise', 'Array', 'Float64Array', 'Record', 'Readonly']);

function contractNames(markdown: string): { required: string[]; calls: string[]; planned: string[] } {
  const required = new Set<string>();
  const calls = new Set<string>();
  const planned = new Set<string>();
  for (const section of markdown.split(/^## /m).slice(1)) {
    const heading = section.split('\n', 1)[0]!;
    if (/^Example pages/.test(heading)) continue;
    const later = /issue "/.test(heading);
    // List items with their continuation lines joined (a code span may run over a line break).
    const items = section.split('\n').slice(1).join('\n').split(/\n(?=- )/).map((item) => item.replace(/\s*\n\s*/g, ' '));
    for (const line of items) {
      const spans = [...line.matchAll(/`([^`]+)`/g)];
      for (const [i, span] of spans.entries()) {
        const m = /^(?:new )?([A-Za-z_]\w*)(\(?)/.exec(span[1]!);
        if (!m) continue;
        const name = m[1]!;
        const call = m[2] === '(';
        const atItemStart = i === 0 && line.startsWith('- `');
        if ((/^[A-Z][a-z]/.test(name) && !JS_GLOBALS.has(name)) || (call && atItemStart)) (later ? planned : required).add(name);
        else if (call) calls.add(name);
        // Types named inside a signature (`readWamit(files, opts?): HydroDatabase`, `lines: MooringLineSpec[]`).
        for (const t of span[1]!.matchAll(/\b([A-Z][a-z]\w*)\b/g)) if (!JS_GLOBALS.has(t[1]!)) (later ? planned : required).add(t[1]!);
      }
    }
  }
  return { required: [...required].sort(), calls: [...calls].sort(), planned: [...planned].sort() };
}

describe('the public-name list equals the API reference', () => {
  it('the entries list their public names explicitly (no `export *`, so no helper leaks out)', () => {
    for (const { file } of API_ENTRIES) {
      const text = readFileSync(resolve(root, file), 'utf8');
      expect(text.match(/^export \*.*$/gm) ?? [], file).toEqual([]);
      expect(text).toMatch(/^export \{/m);
    }
    // Internal helpers that once leaked through `export *` stay internal.
    for (const helper of ['jsonPathKey', 'flatToMatrix', 'trapezoidWeights', 'jensenPoseInto', 'complexLuFactor', 'FLEET_POSE_STRIDE']) {
      expect(helper in core, helper).toBe(false);
    }
  });

  for (const { file, module } of API_ENTRIES) {
    it(`${module}: TypeDoc documents exactly the names ${file} exports`, () => {
      const exported = exportedNames(api.program, root, file);
      expect(exported.length).toBeGreaterThan(module === CORE ? 200 : 10);
      expect(documentedNames(project, module)).toEqual(exported);
    });
  }

  it('every runtime export is in the reference, and every documented value exists at runtime', () => {
    const names = new Set(documentedNames(project, CORE));
    const names3 = new Set(documentedNames(project, THREE));
    expect(Object.keys(core).filter((k) => !names.has(k))).toEqual([]);
    expect(Object.keys(three).filter((k) => !names3.has(k))).toEqual([]);
    const { ReflectionKind } = { ReflectionKind: { Function: 64, Class: 128, Variable: 32, Enum: 8 } };
    const valueKinds = new Set(Object.values(ReflectionKind));
    const values = (apiModule(project, CORE).children ?? []).filter((c) => valueKinds.has(c.kind)).map((c) => c.name);
    expect(values.length).toBeGreaterThan(100);
    expect(values.filter((n) => !(n in core))).toEqual([]);
  });

  it('has every name of the contract in docs/API.md', () => {
    const { required, calls, planned } = contractNames(readFileSync(resolve(root, 'docs/API.md'), 'utf8'));
    // The parse finds the contract (a change of API.md's layout must not make this pass empty).
    expect(required).toEqual(expect.arrayContaining(['parseShipSpec', 'Ship', 'Hull', 'hullHydrostatics', 'waveNumber', 'jonswap', 'jensenMotions', 'parseWamit1', 'readWamit', 'solveRaos', 'RaoTable', 'solveCatenary', 'mooringStiffness', 'hawserStiffness', 'FossenModel', 'SpecError', 'WamitParseError', 'MooringError', 'HydroDatabase', 'CatenarySolution', 'MooringLineSpec']));
    expect(planned).toEqual(expect.arrayContaining(['parseGdf', 'solveBem', 'CumminsModel', 'estimateSeaState']));
    const exported = new Set(exportedNames(api.program, root, 'src/index.ts'));
    expect(required.filter((n) => !exported.has(n))).toEqual([]);
    // Calls written inside an item (`parseWamit3(text, opts?)`, `raoTableFromWamit4(parsed)`, `addedMass(iPeriod)`)
    // are exports or members of a documented class or interface.
    const members = new Set<string>();
    for (const c of apiModule(project, CORE).children ?? []) for (const m of c.children ?? []) members.add(m.name);
    expect(calls.filter((n) => !exported.has(n) && !members.has(n))).toEqual([]);
    expect(calls).toEqual(expect.arrayContaining(['parseWamit3', 'raoTableFromWamit4', 'addedMass', 'interpolate']));
  });

  it('keeps the contract signatures of API.md', () => {
    const wave = child(CORE, 'waveNumber').signatures![0]!;
    expect(wave.parameters!.map((p) => [p.name, p.defaultValue])).toEqual([['omega', undefined], ['depth', 'Infinity'], ['g', '9.81']]);
    expect(wave.type?.toString()).toBe('number');
    const fossen = child(CORE, 'FossenModel');
    expect(fossen.children!.map((m) => m.name)).toEqual(expect.arrayContaining(['constructor', 'setState', 'advance', 'time', 'pose', 'velocity']));
    expect(fossen.children!.every((m) => !m.flags.isPrivate && !m.name.startsWith('#'))).toBe(true);
    expect(child(CORE, 'solveCatenary').signatures![0]!.type?.toString()).toBe('CatenarySolution');
    expect(child(THREE, 'SceneSync').children!.map((m) => m.name)).toEqual(expect.arrayContaining(['root', 'update']));
  });
});

describe('TSDoc of the public surface (STYLE.md rule 2)', () => {
  const FUNCTION = 64;
  const CLASS = 128;
  const INTERFACE = 256;
  it('every exported function and class has a TSDoc summary', () => {
    const missing = API_ENTRIES.flatMap(({ module }) => (apiModule(project, module).children ?? [])
      .filter((c) => (c.kind === FUNCTION || c.kind === CLASS) && !hasSummary(c))
      .map((c) => `${module}: ${c.name} (${c.sources?.[0]?.fileName ?? '?'}:${c.sources?.[0]?.line ?? '?'})`));
    expect(missing).toEqual([]);
  });

  it('every own public member of an exported class or interface has a TSDoc summary', () => {
    const missing: string[] = [];
    for (const { module } of API_ENTRIES) {
      for (const c of apiModule(project, module).children ?? []) {
        if (c.kind !== CLASS && c.kind !== INTERFACE) continue;
        for (const m of c.children ?? []) {
          if (m.inheritedFrom || m.flags.isExternal || m.flags.isPrivate || m.flags.isProtected) continue;
          if (!hasSummary(m)) missing.push(`${c.name}.${m.name} (${m.sources?.[0]?.fileName ?? c.sources?.[0]?.fileName ?? '?'})`);
        }
      }
    }
    expect(missing).toEqual([]);
  });
});

describe('the HTML reference', () => {
  const pages = (): string[] => {
    const out: string[] = [];
    const walk = (dir: string): void => {
      for (const f of readdirSync(dir)) {
        const p = join(dir, f);
        if (statSync(p).isDirectory()) walk(p);
        else if (f.endsWith('.html')) out.push(p);
      }
    };
    walk(html);
    return out;
  };

  it('builds without a warning; the scene classes document their own members and link three.js\'s base classes to threejs.org', () => {
    // typedoc.json and tools/docs/typedoc-plugin.mjs: members inherited from three.js are left out (some 600 warnings
    // about @types/three's comments before), our own comments link only documented names
    expect(api.app.logger.warningCount).toBe(0);
    expect(api.app.logger.errorCount).toBe(0);
    const ship = child(THREE, 'ShipObject');
    const members = (ship.children ?? []).map((c) => c.name);
    expect(members).toContain('dispose');
    for (const inherited of ['add', 'remove', 'traverse', 'quaternion', 'DEFAULT_UP']) expect(members).not.toContain(inherited);
    const page = readFileSync(join(html, 'classes', 'vessel-hydro_three.ShipObject.html'), 'utf8');
    expect(page).toMatch(/href="https:\/\/threejs\.org\/docs\/[^"]*"[^>]*>Group</);
  });

  it('has a page per module, a search index, and one page or anchor for every documented name', () => {
    expect(existsSync(join(html, 'index.html'))).toBe(true);
    expect(existsSync(join(html, 'modules', 'vessel-hydro.html'))).toBe(true);
    expect(existsSync(join(html, 'modules', 'vessel-hydro_three.html'))).toBe(true);
    expect(readFileSync(join(html, 'assets', 'search.js'), 'utf8')).toMatch(/^window\.searchData = "/);
    const moduleIndex = readFileSync(join(html, 'modules', 'vessel-hydro.html'), 'utf8');
    for (const name of documentedNames(project, CORE)) expect(moduleIndex, name).toContain(`>${name}</`);
    expect(readFileSync(join(html, 'functions', 'vessel-hydro.solveCatenary.html'), 'utf8')).toMatch(/solveCatenary/);
    expect(readFileSync(join(html, 'classes', 'vessel-hydro_three.SceneSync.html'), 'utf8')).toMatch(/SceneSync/);
  });

  it('runs under the site CSP: no inline script, no inline style, no remote resource', () => {
    const bad: string[] = [];
    const all = pages();
    expect(all.length).toBeGreaterThan(200);
    for (const p of all) {
      const text = readFileSync(p, 'utf8');
      if (/<script(?![^>]*\ssrc=)[^>]*>/.test(text)) bad.push(`${p}: inline <script>`);
      if (/\sstyle="/.test(text) || /<style[\s>]/.test(text)) bad.push(`${p}: inline style`);
      if (/\ssrc="(?:https?:)?\/\//.test(text) || /<link\s[^>]*href="(?:https?:)?\/\//.test(text)) bad.push(`${p}: remote resource`);
      if (/\son[a-z]+="/.test(text)) bad.push(`${p}: inline event handler`);
    }
    expect(bad.slice(0, 10)).toEqual([]);
    expect(readFileSync(join(html, 'assets', 'theme.js'), 'utf8')).toMatch(/tsd-theme/);
    // The theme's script makes no <style> element (its filter rules go to a constructed stylesheet).
    const main = readFileSync(join(html, 'assets', 'main.js'), 'utf8');
    expect(main).not.toContain('createElement("style")');
    expect(main).toContain('adoptedStyleSheets');
  });
});
