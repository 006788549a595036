/** HTML of the validation page from a {@link ValidationReport} (build time, all text escaped). */
import { table, tag, text } from './html.js';
import { svgPlot } from './svgPlot.js';
import type { Comparison, ValidationReport } from './validation.js';

/** Formats an error or tolerance in the comparison's unit. */
export function formatError(value: number, unit: Comparison['unit']): string {
  if (!Number.isFinite(value)) return 'not found';
  if (unit === 'deg') return `${value < 0.01 ? value.toExponential(1) : value.toPrecision(2)}°`;
  if (value === 0) return '0 (exact)';
  return value >= 1e-4 ? `${(value * 100).toPrecision(2)} %` : value.toExponential(1);
}

/** Whether a comparison is within its (found) tolerance. */
export function passes(c: Comparison): boolean {
  return Number.isFinite(c.tolerance.value) && c.worst < c.tolerance.value;
}

function comparisonRows(comparisons: readonly Comparison[]): string[][] {
  return comparisons.map((c) => [
    text(c.name),
    text(String(c.count)),
    tag('strong', {}, text(formatError(c.worst, c.unit))),
    text(c.where),
    Number.isFinite(c.tolerance.value)
      ? `${text(formatError(c.tolerance.value, c.unit))} ${tag('span', { class: 'source' }, text(`(${c.tolerance.name}, asserted by ${c.tolerance.test})`))}`
      : tag('span', { class: 'fail' }, text(`${c.tolerance.name} is not a number in ${c.tolerance.module}`)),
    passes(c) ? tag('span', { class: 'pass' }, 'pass') : tag('span', { class: 'fail' }, 'FAIL'),
  ]);
}

const HEAD = ['comparison', 'values', 'worst error', 'where', 'tolerance the test enforces', ''];

/** The summary table of every comparison (top of the page). */
export function renderValidationSummary(report: ValidationReport): string {
  const rows: string[][] = [];
  for (const s of report.sections) {
    for (const r of comparisonRows(s.comparisons)) rows.push([tag('a', { href: `#${s.id}` }, text(s.title)), ...r]);
  }
  return table(['section', ...HEAD], rows, { class: 'summary', 'data-testid': 'validation-summary' });
}

/** Every section with its comparison table, plots and data tables. */
export function renderValidationSections(report: ValidationReport): string {
  return report.sections
    .map((s) => {
      const parts = [tag('h2', { id: s.id }, text(s.title)), ...s.intro.map((p) => tag('p', {}, text(p)))];
      parts.push(table(HEAD, comparisonRows(s.comparisons), { class: 'comparisons', 'data-section': s.id }));
      if (s.plots.length) parts.push(tag('div', { class: 'plots' }, ...s.plots.map(svgPlot)));
      for (const g of s.plotGroups ?? []) {
        parts.push(tag('details', { class: 'plot-group', open: true }, tag('summary', {}, text(g.heading)), tag('div', { class: 'plots' }, ...g.plots.map(svgPlot))));
      }
      for (const t of s.tables) {
        parts.push(tag('details', { class: 'data-table' }, tag('summary', {}, text(t.caption)), table(t.head, t.rows.map((r) => r.map(text)))));
      }
      return tag('section', { class: 'validation', 'data-testid': `validation-${s.id}` }, ...parts);
    })
    .join('\n');
}
