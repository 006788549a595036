// Browser test of the operations page's "Open study results…" (issue 26): operations.html, served from dist-site/
// under the site's CSP, opens a merged study table written here with writeStudyParquet (with a go column and two
// cells missing) and with writeStudyCsv (no go column: a value and a limit), and draws the go / no-go table whose
// cells this test recomputes by brute force over the rows it wrote; a truncated Parquet file is refused with a
// message naming it and the previous table stays, as after a hostile name and content, a text named .parquet and
// a file of another type. Screenshots at 1400×900 and 1280×800.
import { describe, it, expect, beforeAll, afterAll } from 'vitest';
import { mkdirSync, writeFileSync } from 'node:fs';
import { resolve } from 'node:path';
import type { BrowserContext, Page } from 'playwright-core';
import { findChromium, launchChromium, INSTALL_HINT, builtSite, watchPageProblems } from './browser.js';
import { serveStatic, SITE_CSP, type StaticServer } from './server.js';
import type {} from '../../examples/shared/hook.js';
import { writeStudyCsv, writeStudyParquet, type StudyTable } from '../../src/index.js';
import type { StudyFileState } from '../../examples/operations/studyFilePanel.js';
import { formatNumber } from '../../examples/shared/format.js';

const root = resolve(import.meta.dirname, '../..');
const shotsDir = resolve(root, 'test-results/screenshots');
const browser = findChromium();

const HS = [1, 2, 3, 4];
const TP = [6, 8, 10, 12];
const HEADINGS = [150, 180, 210];
const REPLICATIONS = [1, 2];
const LIMIT = 1.1e6;
/** Grid cells left out of the Parquet file: (heading, hs, tp, replication) = (150, 1, 6, 1) and (210, 4, 12, 2). */
const DROPPED = new Set([0, 95]);

interface Row { heading: number; hs: number; tp: number; rep: number; tension: number }

/** The grid, heading slowest: a hawser tension growing with Hs and towards Tp = 10 s, worse at 150° and 210°. */
function gridRows(): Row[] {
  const rows: Row[] = [];
  for (const heading of HEADINGS) for (const hs of HS) for (const tp of TP) for (const rep of REPLICATIONS) {
    rows.push({ heading, hs, tp, rep, tension: 3e5 * hs * (1 - Math.abs(tp - 10) / 12) + (heading === 180 ? 0 : 2e5) + 1e4 * rep });
  }
  return rows;
}

function studyTable(rows: Row[], withGo: boolean): StudyTable {
  const column = (f: (r: Row, i: number) => number) => Float64Array.from(rows, f);
  const columns: StudyTable['columns'] = [
    { name: 'cell', role: 'axis', type: 'number' },
    { name: 'hs [m]', role: 'axis', type: 'number' },
    { name: 'tp [s]', role: 'axis', type: 'number' },
    { name: 'heading [deg]', role: 'axis', type: 'number' },
    { name: 'replication', role: 'axis', type: 'number' },
    { name: 'seed', role: 'axis', type: 'number' },
    { name: 'hawser max [N]', role: 'value', type: 'number' },
    ...(withGo ? [{ name: 'go', role: 'go', type: 'number' } as const] : []),
  ];
  const data = [column((r) => 24 * HEADINGS.indexOf(r.heading) + 8 * HS.indexOf(r.hs) + 2 * TP.indexOf(r.tp) + r.rep - 1), column((r) => r.hs), column((r) => r.tp), column((r) => r.heading), column((r) => r.rep), column((_, i) => 1000 + i), column((r) => r.tension)];
  if (withGo) data.push(column((r) => (r.tension <= LIMIT ? 1 : 0)));
  return { columns, data, rows: rows.length };
}

/** Brute force: state of every (row value, column value) over `rows`, the other axes at `held` or all their values. */
function expectedStates(rows: Row[], rowKey: keyof Row, columnKey: keyof Row, limit: number, held: Partial<Record<keyof Row, number>> = {}): Record<string, string> {
  const all: Record<string, number[]> = { hs: HS, tp: TP, heading: HEADINGS, rep: REPLICATIONS };
  const others = (['hs', 'tp', 'heading', 'rep'] as const).filter((k) => k !== rowKey && k !== columnKey);
  const covered = others.reduce((n, k) => n * (held[k] === undefined ? all[k]!.length : 1), 1);
  const out: Record<string, string> = {};
  for (const a of all[rowKey as string]!) {
    for (const b of all[columnKey as string]!) {
      const mine = rows.filter((r) => r[rowKey] === a && r[columnKey] === b && others.every((k) => held[k] === undefined || r[k] === held[k]));
      out[`${a}/${b}`] = mine.some((r) => !(r.tension <= limit)) ? 'no-go' : mine.length < covered ? 'missing' : 'go';
    }
  }
  return out;
}

/** The drawn table's cells as `row/column` → state, and → text. */
async function drawn(page: Page): Promise<{ states: Record<string, string>; texts: Record<string, string> }> {
  return page.evaluate(() => {
    const states: Record<string, string> = {};
    const texts: Record<string, string> = {};
    for (const td of document.querySelectorAll<HTMLTableCellElement>('[data-testid="study-go-table"] td')) {
      states[`${td.dataset.row}/${td.dataset.column}`] = td.dataset.state ?? '';
      texts[`${td.dataset.row}/${td.dataset.column}`] = td.textContent ?? '';
    }
    return { states, texts };
  });
}

function studyFile(page: Page): Promise<StudyFileState> {
  return page.evaluate(() => (window.vesselHydro as unknown as { studyFile(): StudyFileState }).studyFile());
}

async function upload(page: Page, name: string, bytes: Uint8Array): Promise<StudyFileState> {
  const before = (await studyFile(page)).loads;
  await page.locator('[data-testid="study-file"]').setInputFiles({ name, mimeType: 'application/octet-stream', buffer: Buffer.from(bytes) });
  await page.waitForFunction((n) => (window.vesselHydro as unknown as { studyFile(): StudyFileState }).studyFile().loads > n, before, { timeout: 30_000 });
  return studyFile(page);
}

describe('operations.html: Open study results…', () => {
  let server: StaticServer;
  let context: BrowserContext;
  let closeBrowser: () => Promise<void>;
  let page: Page;
  const problems: string[] = [];
  const rows = gridRows();
  const kept = rows.filter((_, i) => !DROPPED.has(i));

  beforeAll(async () => {
    if (!browser) throw new Error(INSTALL_HINT); // a missing browser fails the run, never skips it
    server = await serveStatic(builtSite(), { csp: SITE_CSP });
    ({ context, close: closeBrowser } = await launchChromium(browser.path));
    mkdirSync(shotsDir, { recursive: true });
    page = await context.newPage();
    watchPageProblems(page, problems);
    await page.goto(`${server.url}operations.html?paused=true`); // paused: the live run would only slow the test
    await page.waitForFunction(() => window.vesselHydro?.ready === true, undefined, { timeout: 90_000 });
  }, 120_000);

  afterAll(async () => {
    await page?.close();
    await closeBrowser?.();
    await server?.close();
  });

  it('a Parquet file with a go column: Hs rows × Tp columns, heading and replication at their worst case, the two missing cells said', async () => {
    const state = await upload(page, 'study.parquet', writeStudyParquet(studyTable(kept, true)));
    expect(state.error).toBe('');
    expect([state.fileName, state.rows, state.total, state.missing, state.rowAxis, state.columnAxis]).toEqual(['study.parquet', 94, 96, 2, 'hs [m]', 'tp [s]']);
    const message = await page.locator('[data-testid="study-file-message"]').textContent();
    expect(message).toContain('study.parquet: 94 rows, 96 cells over hs (4) × tp (4) × heading (3) × replication (2).');
    expect(message).toContain('Incomplete: 2 of 96 cells missing (hs 1 m, tp 6 s, heading 150 deg, replication 1; hs 4 m, tp 12 s, heading 210 deg, replication 2)');
    const { states, texts } = await drawn(page);
    const want = expectedStates(kept, 'hs', 'tp', LIMIT);
    expect(states).toEqual(want);
    expect(new Set(Object.values(want))).toEqual(new Set(['go', 'no-go', 'missing']));
    for (const key of Object.keys(want)) expect(texts[key]).toBe(want[key] === 'go' ? 'go' : want[key] === 'no-go' ? 'no go' : '?');
    for (const [w, h] of [[1400, 900], [1280, 800]] as const) {
      await page.setViewportSize({ width: w, height: h });
      await page.locator('[data-testid="study-file-panel"]').scrollIntoViewIfNeeded();
      writeFileSync(resolve(shotsDir, `operations-study-file-${w}x${h}.png`), await page.screenshot());
    }
  }, 60_000);

  it('holding heading at 180° and then spanning heading × Hs redraws the table from the same rows', async () => {
    await page.locator('[data-testid="study-hold-heading"]').selectOption('180');
    expect((await drawn(page)).states).toEqual(expectedStates(kept, 'hs', 'tp', LIMIT, { heading: 180 }));
    await page.locator('[data-testid="study-rows"]').selectOption('heading [deg]');
    await page.locator('[data-testid="study-columns"]').selectOption('hs [m]');
    const state = await studyFile(page);
    expect([state.rowAxis, state.columnAxis]).toEqual(['heading [deg]', 'hs [m]']);
    expect((await drawn(page)).states).toEqual(expectedStates(kept, 'heading', 'hs', LIMIT));
    await page.locator('[data-testid="study-hold-tp"]').selectOption('10');
    expect((await drawn(page)).states).toEqual(expectedStates(kept, 'heading', 'hs', LIMIT, { tp: 10 }));
  });

  it('a CSV file without a go column: go = hawser max ≤ the limit typed (unit N shown), the largest value in each cell', async () => {
    const state = await upload(page, 'study.csv', new TextEncoder().encode(writeStudyCsv(studyTable(rows, false))));
    expect([state.error, state.missing, state.criterion?.kind]).toEqual(['', 0, 'limit']);
    expect(await page.locator('[data-testid="study-limit-unit"]').textContent()).toBe('N');
    await page.locator('[data-testid="study-limit"]').fill('900000');
    expect((await studyFile(page)).criterion).toEqual({ kind: 'limit', column: 'hawser max [N]', limit: 900000 });
    const { states, texts } = await drawn(page);
    expect(states).toEqual(expectedStates(rows, 'hs', 'tp', 900000));
    for (const hs of HS) for (const tp of TP) expect(texts[`${hs}/${tp}`]).toBe(formatNumber(Math.max(...rows.filter((r) => r.hs === hs && r.tp === tp).map((r) => r.tension)), 3));
  });

  it('a truncated Parquet file is refused with a message naming it; the CSV\'s table stays', async () => {
    const before = await drawn(page);
    const bytes = writeStudyParquet(studyTable(rows, true));
    const state = await upload(page, 'cut.parquet', bytes.subarray(0, bytes.length - 20));
    expect(state.error).toMatch(/^cut\.parquet: /);
    const message = page.locator('[data-testid="study-file-message"]');
    expect(await message.getAttribute('class')).toContain('vh-error');
    expect(await message.textContent()).toMatch(/^cut\.parquet: .*The table of study\.csv stays shown\.$/);
    expect(state.fileName).toBe('study.csv');
    expect(await drawn(page)).toEqual(before);
    writeFileSync(resolve(shotsDir, 'operations-study-file-error.png'), await page.screenshot());
  });

  it('a hostile file name and content are shown as text and refused; a .parquet that is text is refused', async () => {
    const before = await drawn(page);
    const evil = '<img src=x onerror="window.__xss=1">.csv';
    const state = await upload(page, evil, new TextEncoder().encode('<script>window.__xss = 2</script>\n<img src=x onerror="window.__xss=3">\n'));
    expect(state.error.startsWith(`${evil}, line 2: a quote inside an unquoted field`)).toBe(true);
    const message = page.locator('[data-testid="study-file-message"]');
    expect(await message.evaluate((el) => el.children.length)).toBe(0);
    expect(await page.locator('img[src="x"]').count()).toBe(0);
    expect(await page.evaluate(() => (window as unknown as { __xss?: number }).__xss)).toBeUndefined();
    expect((await upload(page, 'text.parquet', new TextEncoder().encode('hs [m],go\n1,1\n'))).error).toMatch(/^text\.parquet: not a Parquet file/);
    expect((await upload(page, 'payload.exe', new Uint8Array([0x4d, 0x5a]))).error).toMatch(/^payload\.exe: not an accepted file type/);
    expect(await drawn(page)).toEqual(before);
    expect(problems).toEqual([]);
  });
});
