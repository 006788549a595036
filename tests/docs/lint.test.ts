// The lint rule that protects users (issue 10): ESLint, run by `npm test`, forbids HTML injection, eval-like
// calls and console output in src/ and examples/ (and console output in tests/). Each construct is linted through ESLint's Node API as if it
// were a file in those folders, and must be reported; clean code must not be.
import { describe, expect, it } from 'vitest';
import { readFileSync } from 'node:fs';
import { resolve } from 'node:path';
import { ESLint } from 'eslint';

const root = resolve(import.meta.dirname, '../..');
const eslint = new ESLint({ cwd: root });

async function messages(code: string, file: string): Promise<{ ruleId: string | null; message: string }[]> {
  const [result] = await eslint.lintText(code, { filePath: resolve(root, file) });
  return (result?.messages ?? []).filter((m) => m.severity === 2).map((m) => ({ ruleId: m.ruleId, message: m.message }));
}

const FORBIDDEN: [string, string][] = [
  ['innerHTML assignment', "export function f(el: HTMLElement, s: string): void { el.innerHTML = s; }"],
  ['innerHTML read', "export function f(el: HTMLElement): string { return el.innerHTML; }"],
  ['computed innerHTML', "export function f(el: HTMLElement, s: string): void { el['innerHTML'] = s; }"],
  ['outerHTML', "export function f(el: HTMLElement, s: string): void { el.outerHTML = s; }"],
  ['insertAdjacentHTML', "export function f(el: HTMLElement, s: string): void { el.insertAdjacentHTML('beforeend', s); }"],
  ['document.write', "export function f(s: string): void { document.write(s); }"],
  ['createContextualFragment', "export function f(s: string): DocumentFragment { return document.createRange().createContextualFragment(s); }"],
  ['eval', "export function f(s: string): unknown { return eval(s); }"],
  ['window.eval', "export function f(s: string): unknown { return window.eval(s); }"],
  ['indirect eval', "export function f(s: string): unknown { return (0, eval)(s); }"],
  ['new Function', "export const g = new Function('x', 'return x');"],
  ['Function()', "export const g = Function('x', 'return x');"],
  ['new globalThis.Function', "export const g = new globalThis.Function('x', 'return x');"],
  ['setTimeout with a string', "export function f(): void { setTimeout('alert(1)', 10); }"],
  ['console.log', "export function f(): void { console.log('x'); }"],
  ['console.warn', "export function f(): void { console.warn('x'); }"],
  ['console via window', "export function f(): void { window.console.error('x'); }"],
];

describe('lint rules in src/ and examples/ (eslint.config.js)', () => {
  for (const folder of ['src/math/__lint_probe__.ts', 'examples/__lint_probe__.ts', 'examples/shared/__lint_probe__.js']) {
    for (const [what, code] of FORBIDDEN) {
      it(`${folder.split('/')[0]}: reports ${what}`, async () => {
        const found = await messages(code, folder);
        expect(found.length, `${what} in ${folder} was not reported`).toBeGreaterThan(0);
      });
    }
    it(`${folder.split('/')[0]}: accepts textContent, createElement and onWarning`, async () => {
      const code = folder.startsWith('src/')
        ? "export function f(onWarning: (w: { code: string; message: string }) => void): number { onWarning({ code: 'x', message: 'y' }); return 1; }"
        : "export function f(el: HTMLElement, s: string): void { const p = document.createElement('p'); p.textContent = s; el.append(p); setTimeout(() => el.remove(), 10); }";
      expect(await messages(code, folder)).toEqual([]);
    });
  }

  it('names the fix in its messages', async () => {
    const [m] = await messages("export function f(el: HTMLElement, s: string): void { el.innerHTML = s; }", 'examples/__lint_probe__.ts');
    expect(m?.message).toMatch(/textContent/);
    const [c] = await messages("export function f(): void { console.log('x'); }", 'src/__lint_probe__.ts');
    expect(c?.message).toMatch(/onWarning|console/);
  });

  it('tests print nothing (no console), while bench/ and tools/ may print their results', async () => {
    const code = "export function f(): void { console.log('x'); }";
    expect((await messages(code, 'tests/__lint_probe__.test.ts')).map((m) => m.ruleId)).toContain('no-console');
    expect(await messages(code, 'bench/__lint_probe__.bench.ts')).toEqual([]);
    expect(await messages(code, 'tools/docs/__lint_probe__.ts')).toEqual([]);
  });

  it('runs in npm test over src and examples', () => {
    const pkg = JSON.parse(readFileSync(resolve(root, 'package.json'), 'utf8')) as { scripts: Record<string, string> };
    expect(pkg.scripts.test).toMatch(/npm run lint/);
    expect(pkg.scripts.lint).toMatch(/eslint\b.*\bsrc\b/);
    expect(pkg.scripts.lint).toMatch(/\bexamples\b/);
  });
});
