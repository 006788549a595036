// Browser tests of the documentation pages (dist-site/docs/): every page loads cleanly under the site's CSP,
// every internal link and anchor resolves, the validation page shows its tables and plots with no failure,
// the API reference (TypeDoc, docs/api/) lists the exports and searches under the CSP, and the first
// scene-builder page draws a moving barge.
import { describe, it, expect, beforeAll, afterAll } from 'vitest';
import { cpSync, existsSync, mkdtempSync, readdirSync, readFileSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join, posix, resolve } from 'node:path';
import type { BrowserContext, Page } from 'playwright-core';
import { findChromium, launchChromium, INSTALL_HINT, builtSite, watchPageProblems } from './browser.js';
import { serveStatic, SITE_CSP, type StaticServer } from './server.js';
import { pixelStats } from './images.js';

const root = resolve(import.meta.dirname, '../..');
const browser = findChromium();

describe('documentation pages in Chromium', () => {
  let site = '';
  let scratch = '';
  let server: StaticServer;
  let context: BrowserContext;
  let closeBrowser: () => Promise<void>;
  let docs: string[] = [];

  beforeAll(async () => {
    if (!browser) throw new Error(INSTALL_HINT); // a missing browser fails the run, never skips it
    site = builtSite();
    // Snapshot: another test file may rebuild dist-site/ meanwhile.
    scratch = mkdtempSync(join(tmpdir(), 'vessel-hydro-docs-'));
    cpSync(site, join(scratch, 'site'), { recursive: true });
    site = join(scratch, 'site');
    docs = readdirSync(join(site, 'docs')).filter((f) => f.endsWith('.html')).sort();
    server = await serveStatic(site, { csp: SITE_CSP });
    ({ context, close: closeBrowser } = await launchChromium(browser.path));
  });

  afterAll(async () => {
    await closeBrowser?.();
    await server?.close();
    if (scratch) rmSync(scratch, { recursive: true, force: true });
  });

  async function open(file: string): Promise<{ page: Page; problems: string[] }> {
    const page = await context.newPage();
    const problems: string[] = [];
    watchPageProblems(page, problems);
    await page.goto(`${server.url}docs/${file}`, { waitUntil: 'load' });
    return { page, problems };
  }

  it('every internal link of the docs points to a built page and an existing anchor', () => {
    const broken: string[] = [];
    const idsOf = new Map<string, Set<string>>();
    const ids = (page: string): Set<string> => {
      let s = idsOf.get(page);
      if (!s) {
        s = new Set([...readFileSync(join(site, page), 'utf8').matchAll(/\sid="([^"]+)"/g)].map((m) => m[1]!));
        idsOf.set(page, s);
      }
      return s;
    };
    for (const file of docs) {
      const page = `docs/${file}`;
      const html = readFileSync(join(site, page), 'utf8');
      for (const m of html.matchAll(/<a\s[^>]*href="([^"]+)"/g)) {
        const href = m[1]!.replace(/&amp;/g, '&');
        if (/^(https?:|mailto:)/.test(href)) continue;
        const [path, hash] = href.split('#') as [string, string | undefined];
        const target = path ? posix.normalize(posix.join('docs', path)) : page;
        if (!existsSync(join(site, target))) {
          broken.push(`${page}: ${href} (no ${target})`);
          continue;
        }
        if (hash && target.endsWith('.html') && !ids(target).has(hash)) broken.push(`${page}: ${href} (no id "${hash}" in ${target})`);
      }
    }
    expect(broken).toEqual([]);
    expect(docs).toEqual(expect.arrayContaining(['index.html', 'getting-started.html', 'conventions.html', 'file-formats.html', 'api.html', 'validation.html', 'security.html', 'first-page.html']));
  });

  it('the example index links to the documentation', () => {
    expect(readFileSync(join(site, 'index.html'), 'utf8')).toMatch(/href="\.\/docs\/index\.html"/);
  });

  it('every documentation page loads with no console error or failed request', async () => {
    const report: string[] = [];
    for (const file of docs) {
      const { page, problems } = await open(file);
      if (file === 'first-page.html') await page.waitForFunction(() => document.body.dataset.ready === 'true', undefined, { timeout: 30_000 });
      report.push(...problems.map((p) => `${file}: ${p}`));
      // The shared stylesheet applied (no inline styles needed): the navigation bar is laid out as flex.
      if (file !== 'first-page.html') expect(await page.$eval('nav.docs-nav', (n) => getComputedStyle(n).display)).toBe('flex');
      await page.close();
    }
    expect(report).toEqual([]);
  }, 300_000);

  it('validation page: every comparison passes, states its tolerance, and the plots are drawn', async () => {
    const { page, problems } = await open('validation.html');
    const rows = await page.$$eval('[data-testid="validation-summary"] tbody tr', (trs) => trs.map((tr) => Array.from(tr.querySelectorAll('td'), (td) => td.textContent ?? '')));
    expect(rows.length).toBeGreaterThanOrEqual(20);
    for (const r of rows) {
      expect(r[6], r.join(' | ')).toBe('pass');
      // The tolerance, its constant's name and the test that asserts it (tools/docs/tolerances.ts).
      expect(r[5], `${r[1]}: tolerance with its constant and test file`).toMatch(/^\S.* \([\w.]+, asserted by tests\/\S+\.test\.ts\)$/);
    }
    for (const id of ['raos', 'catenary', 'hydrostatics', 'decay', 'spectra']) expect(await page.locator(`[data-testid="validation-${id}"]`).count()).toBe(1);
    const svgs = await page.$$eval('svg.plot', (s) => s.map((svg) => ({ paths: svg.querySelectorAll('path').length, marks: svg.querySelectorAll('circle').length, w: svg.getBoundingClientRect().width })));
    expect(svgs.length).toBeGreaterThan(40);
    for (const s of svgs) {
      expect(s.paths + s.marks).toBeGreaterThan(0);
      expect(s.w).toBeGreaterThan(100);
    }
    expect(problems).toEqual([]);
    await page.close();
  });

  it('API page links the TypeDoc reference, which lists the exports of both entries under the CSP', async () => {
    const api = readFileSync(join(site, 'docs/api.html'), 'utf8');
    expect(api).toMatch(/href="\.\/api\/index\.html"/);
    expect(readFileSync(join(site, 'docs/index.html'), 'utf8')).toMatch(/href="\.\/api\/index\.html"/);
    const { page, problems } = await open('api/modules/vessel-hydro.html');
    const links = await page.$$eval('.col-content a', (as) => as.map((a) => a.getAttribute('href') ?? ''));
    for (const target of ['../functions/vessel-hydro.solveRaos.html', '../functions/vessel-hydro.readWamit.html', '../functions/vessel-hydro.solveCatenary.html', '../classes/vessel-hydro.FossenModel.html', '../functions/vessel-hydro.parseShipSpec.html']) {
      expect(links).toContain(target);
    }
    expect(links.filter((h) => /^\.\.\/(functions|classes|interfaces|types|variables)\//.test(h)).length).toBeGreaterThan(250);
    // The theme script moved out of the page (CSP): the page is shown, not left hidden.
    await page.waitForFunction(() => document.body.style.display !== 'none', undefined, { timeout: 10_000 });
    expect(problems).toEqual([]);
    await page.close();
    const three = await open('api/modules/vessel-hydro_three.html');
    expect(await three.page.$$eval('.col-content a', (as) => as.map((a) => a.getAttribute('href')))).toContain('../classes/vessel-hydro_three.SceneSync.html');
    expect(three.problems).toEqual([]);
    await three.page.close();
  });

  it('API reference: a class page shows its TSDoc, and the search finds a name', async () => {
    const { page, problems } = await open('api/classes/vessel-hydro.FossenModel.html');
    expect(await page.locator('h1').textContent()).toMatch(/FossenModel/);
    expect(await page.locator('#advance').count()).toBe(1);
    await page.locator('#tsd-search-trigger').click();
    await page.locator('#tsd-search-input').fill('solveCaten');
    await page.waitForFunction(() => document.querySelectorAll('#tsd-search-results li').length > 0, undefined, { timeout: 20_000 });
    const results = await page.$$eval('#tsd-search-results li a', (as) => as.map((a) => a.getAttribute('href') ?? ''));
    expect(results.some((h) => h.endsWith('functions/vessel-hydro.solveCatenary.html'))).toBe(true);
    expect(problems).toEqual([]);
    await page.close();
  });

  it('first-page.html draws the barge and its motion changes with time', async () => {
    const { page, problems } = await open('first-page.html');
    await page.waitForFunction(() => document.body.dataset.ready === 'true', undefined, { timeout: 30_000 });
    const stats = await pixelStats(context, await page.locator('#viewport canvas').screenshot());
    expect(stats.foregroundFraction, JSON.stringify(stats)).toBeGreaterThan(0.05);
    expect(stats.distinctColours).toBeGreaterThan(20);
    const heave = async (): Promise<number> => Number(/heave (-?[\d.]+) m/.exec((await page.locator('#status').textContent()) ?? '')?.[1]);
    const samples: number[] = [];
    for (let i = 0; i < 8; i++) {
      samples.push(await heave());
      await page.waitForTimeout(450);
    }
    expect(samples.every(Number.isFinite)).toBe(true);
    expect(Math.max(...samples) - Math.min(...samples)).toBeGreaterThan(0.02);
    // Heave amplitude ≤ wave amplitude × |ξ| ≤ 0.5 × 1.2
    expect(Math.max(...samples.map(Math.abs))).toBeLessThan(0.6);
    expect(problems).toEqual([]);
    await page.close();
  });
});
