// The validation page's numbers (tools/docs/validation.ts): every comparison found its tolerance in the test
// that enforces it, is within it, and compared a real set of values; the tolerance reader reads what is
// written; the rendered page says FAIL when a comparison is out of bounds.
import { describe, expect, it, beforeAll } from 'vitest';
import { mkdtempSync, mkdirSync, rmSync, writeFileSync, readFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join, resolve } from 'node:path';
import { computeValidation, type ValidationReport } from '../../tools/docs/validation.js';
import { readTolerance } from '../../tools/docs/tolerances.js';
import { passes, renderValidationSections, renderValidationSummary } from '../../tools/docs/renderValidation.js';

const root = resolve(import.meta.dirname, '../..');
let report: ValidationReport;

beforeAll(() => {
  report = computeValidation(root);
}, 120_000);

describe('validation report', () => {
  it('covers the five checks of the issue and the panel method', () => {
    expect(report.sections.map((s) => s.id)).toEqual(['raos', 'catenary', 'hydrostatics', 'decay', 'spectra', 'bem']);
  });

  it('compares the panel method with Capytaine on the spec hull: A, B, X, phases, RAOs and restoring', () => {
    const bem = report.sections.find((s) => s.id === 'bem')!;
    expect(bem.comparisons).toHaveLength(6);
    // 36 entries per period for A and B; 6 DOFs per period and heading for X and ξ.
    expect(bem.comparisons.find((c) => c.name.includes('added mass'))!.count).toBeGreaterThanOrEqual(36 * 8);
    expect(bem.comparisons.find((c) => c.name.includes('radiation damping'))!.count).toBeGreaterThanOrEqual(36 * 8);
    expect(bem.comparisons.find((c) => c.name.includes('exciting force X'))!.count).toBeGreaterThanOrEqual(6 * 8 * 3);
    expect(bem.comparisons.find((c) => c.name.includes('RAOs'))!.count).toBeGreaterThanOrEqual(6 * 8 * 3);
    expect(bem.plots.length).toBeGreaterThanOrEqual(12);
    for (const p of bem.plots) expect(Array.from(p.series[0]!.y).every(Number.isFinite)).toBe(true);
  });

  it('reads every tolerance from its test and stays within it', () => {
    for (const s of report.sections) {
      for (const c of s.comparisons) {
        expect(c.tolerance.value, `${c.name}: no tolerance found in ${c.tolerance.file}`).toBeGreaterThan(0);
        expect(c.tolerance.line).toBeGreaterThan(0);
        // The assertion text is really at that line of the test file.
        const lines = readFileSync(resolve(root, c.tolerance.file), 'utf8').split('\n');
        expect(lines.slice(c.tolerance.line - 1, c.tolerance.line + 2).join('\n')).toContain(c.tolerance.assertion.split('\n')[0]!.trim().slice(0, 30));
        expect(c.worst, `${c.name}: worst ${c.worst} at ${c.where}`).toBeLessThan(c.tolerance.value);
        expect(c.worst).toBeGreaterThanOrEqual(0);
        expect(c.count).toBeGreaterThan(0);
        expect(passes(c)).toBe(true);
      }
    }
  });

  it('compares the three BEM cases at both headings of the seed paper, with amplitude and phase plots', () => {
    const raos = report.sections.find((s) => s.id === 'raos')!;
    expect(raos.comparisons.map((c) => c.name)).toEqual(expect.arrayContaining([expect.stringMatching(/FPSO alone: \|ξ\|/), expect.stringMatching(/Suezmax alone: phase/), expect.stringMatching(/side by side.*\|ξ\|/)]));
    const groups = raos.plotGroups!.map((g) => g.heading);
    for (const c of ['FPSO alone', 'Suezmax alone', 'side by side']) for (const h of ['150°', '210°']) expect(groups.some((g) => g.includes(c) && g.includes(h)), `${c} ${h}`).toBe(true);
    const sbs = raos.plotGroups!.find((g) => g.heading.includes('side by side') && g.heading.includes('150°'))!;
    // heave, roll, pitch of both bodies, amplitude and phase each
    expect(sbs.plots).toHaveLength(12);
    for (const p of sbs.plots) {
      expect(p.series).toHaveLength(2);
      expect(p.series[0]!.x.length).toBeGreaterThan(10);
      expect(Array.from(p.series[0]!.y).every(Number.isFinite)).toBe(true);
    }
    // Thousands of compared entries for the single bodies (all periods × headings × DOFs above 1 % of max).
    expect(raos.comparisons[0]!.count).toBeGreaterThan(1000);
  });

  it('compares every MoorPy configuration and the stiffness entries', () => {
    const cat = report.sections.find((s) => s.id === 'catenary')!;
    const doc = JSON.parse(readFileSync(resolve(root, 'tests/fixtures/moorpy/catenary.json'), 'utf8')) as { cases: unknown[] };
    expect(cat.comparisons.find((c) => c.name.includes('vertical'))!.count).toBe(doc.cases.length);
    expect(cat.comparisons.find((c) => c.name.includes('stiffness'))!.count).toBeGreaterThan(doc.cases.length);
  });
});

describe('readTolerance', () => {
  const dir = mkdtempSync(join(tmpdir(), 'vh-tolerance-'));
  mkdirSync(join(dir, 'tests'));
  writeFileSync(join(dir, 'tests/x.test.ts'), "a\nexpect(err).toBeLessThan(2.5e-3);\nexpect(r).toBeCloseTo(1, 4);\n");
  it('reads toBeLessThan bounds and toBeCloseTo digits (|x − v| < 10^−d / 2) with their line', () => {
    const a = readTolerance(dir, { file: 'tests/x.test.ts', pattern: /expect\(err\)\.toBeLessThan\(([^)]+)\)/, kind: 'lessThan' });
    expect(a).toMatchObject({ value: 2.5e-3, line: 2 });
    const b = readTolerance(dir, { file: 'tests/x.test.ts', pattern: /toBeCloseTo\(1, (\d+)\)/, kind: 'closeTo' });
    expect(b.value).toBeCloseTo(5e-5, 15);
    expect(b.line).toBe(3);
  });
  it('gives NaN when the assertion or the file is gone (the page then says so)', () => {
    expect(readTolerance(dir, { file: 'tests/x.test.ts', pattern: /toBeLessThan\((9)\)/, kind: 'lessThan' }).value).toBeNaN();
    expect(readTolerance(dir, { file: 'tests/none.test.ts', pattern: /(1)/, kind: 'lessThan' }).value).toBeNaN();
    rmSync(dir, { recursive: true, force: true });
  });
});

describe('rendered validation page', () => {
  it('states each worst error and tolerance, and marks a failing comparison', () => {
    const html = renderValidationSummary(report) + renderValidationSections(report);
    const count = report.sections.reduce((n, s) => n + s.comparisons.length, 0);
    expect(html.match(/class="pass"/g)?.length).toBe(2 * count); // summary + section tables
    expect(html).not.toMatch(/FAIL/);
    expect(html.match(/<svg /g)!.length).toBeGreaterThan(40);
    const broken: ValidationReport = structuredClone(report);
    broken.sections[0]!.comparisons[0]!.worst = 1;
    expect(renderValidationSummary(broken)).toMatch(/FAIL/);
  });
});
