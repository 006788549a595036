// The validation page's numbers (tools/docs/validation.ts): every comparison carries a tolerance that its test
// asserts (imported from the test's tolerances module, and that test really compares against it), is within it,
// and compared a real set of values; the rendered page shows each tolerance and says FAIL when a comparison is out
// of bounds.
import { describe, expect, it, beforeAll } from 'vitest';
import { readFileSync } from 'node:fs';
import { resolve } from 'node:path';
import { computeValidation, type ValidationReport } from '../../tools/docs/validation.js';
import { TOLERANCE_GROUPS } from '../../tools/docs/tolerances.js';
import { formatError, passes, renderValidationSections, renderValidationSummary } from '../../tools/docs/renderValidation.js';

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

  it('takes every tolerance from the module its test asserts it from, and stays within it', () => {
    for (const s of report.sections) {
      for (const c of s.comparisons) {
        const [group, key] = c.tolerance.name.split('.') as [keyof typeof TOLERANCE_GROUPS, string];
        expect(c.tolerance.value, `${c.name}: ${c.tolerance.name}`).toBe((TOLERANCE_GROUPS[group].values as Record<string, number>)[key]);
        expect(c.tolerance.value).toBeGreaterThan(0);
        // The test imports that module and bounds a comparison by that very name.
        const test = readFileSync(resolve(root, c.tolerance.test), 'utf8');
        expect(test, `${c.tolerance.test} imports ${c.tolerance.module}`).toMatch(/from '\.\/tolerances\.js'/);
        expect(test, `${c.tolerance.test} asserts ${c.tolerance.name}`).toContain(`toBeLessThan(${c.tolerance.name}`);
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

describe('tolerance modules', () => {
  it('every tolerance group is a module of tests/ next to the test that asserts each of its values', () => {
    for (const [group, g] of Object.entries(TOLERANCE_GROUPS)) {
      expect(g.module, group).toMatch(/^tests\/[a-z]+\/tolerances\.ts$/);
      expect(g.test.startsWith(g.module.replace('tolerances.ts', '')), `${group}: ${g.test}`).toBe(true);
      const test = readFileSync(resolve(root, g.test), 'utf8');
      for (const key of Object.keys(g.values)) expect(test, `${g.test} asserts ${group}.${key}`).toContain(`${group}.${key}`);
    }
  });
});

describe('rendered validation page', () => {
  it('states each worst error and tolerance, and marks a failing comparison', () => {
    const html = renderValidationSummary(report) + renderValidationSections(report);
    const count = report.sections.reduce((n, s) => n + s.comparisons.length, 0);
    expect(html.match(/class="pass"/g)?.length).toBe(2 * count); // summary + section tables
    expect(html).not.toMatch(/FAIL/);
    // Each tolerance is on the page as the tests assert it, with its name and the asserting test.
    for (const s of report.sections) {
      for (const c of s.comparisons) expect(html).toContain(`${formatError(c.tolerance.value, c.unit)} <span class="source">(${c.tolerance.name}, asserted by ${c.tolerance.test})</span>`);
    }
    expect(html.match(/<svg /g)!.length).toBeGreaterThan(40);
    const broken: ValidationReport = structuredClone(report);
    broken.sections[0]!.comparisons[0]!.worst = 1;
    expect(renderValidationSummary(broken)).toMatch(/FAIL/);
  });
});
