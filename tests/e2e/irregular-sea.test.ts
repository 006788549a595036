// Browser test of examples/irregular-sea.html (issue 6): loads cleanly under the site's CSP and draws; the
// drawn ocean is the sea the statistics describe (vertex heights = ζ of the same components); a seed gives
// the same sea; motions and statistics scale linearly with Hs; the operability table runs in a Web Worker
// with a progress bar and is consistent (go cells below the limiting Hs); the side-by-side case has two
// bodies and a hawser criterion.
import { describe, it, expect, beforeAll, afterAll } from 'vitest';
import { mkdirSync, readdirSync, writeFileSync } from 'node:fs';
import { resolve } from 'node:path';
import type { BrowserContext, Page } from 'playwright-core';
import { findChromium, launchChromium, INSTALL_HINT, builtSite, watchPageProblems } from './browser.js';
import { serveStatic, SITE_CSP, type StaticServer } from './server.js';
import { pixelStats } from './images.js';
import type {} from '../../examples/shared/hook.js';

const root = resolve(import.meta.dirname, '../..');
const shotsDir = resolve(root, 'test-results/screenshots');
const browser = findChromium();

/** The page's hook extensions (examples/irregular-sea.ts). */
interface IrregularHook {
  statistics(): { channel: string; unit: string; significant: number; tz: number; mpm3h: number; significantSea: number }[];
  sea(): { count: number; seed: number; hs: number; phases: number[]; omega: number[] } | null;
  oceanCheck(row: number, column: number): { drawn: number; expected: number; time: number } | null;
  operability(): Promise<void>;
  lastOperability(): { hs: number[]; tp: number[]; headingsDeg: number[]; criteria: string[]; go: number[]; utilisation: number[]; elapsedMs: number; progress: number } | null;
  criteria(): string[];
}

describe('irregular-sea.html in Chromium', () => {
  let server: StaticServer;
  let context: BrowserContext;
  let closeBrowser: () => Promise<void>;
  let page: Page;
  const problems: string[] = [];

  beforeAll(async () => {
    if (!browser) throw new Error(INSTALL_HINT); // a missing browser fails the run, never skips it
    const site = builtSite();
    expect(readdirSync(site)).toContain('irregular-sea.html');
    server = await serveStatic(site, { csp: SITE_CSP });
    ({ context, close: closeBrowser } = await launchChromium(browser.path));
    mkdirSync(shotsDir, { recursive: true });
    page = await context.newPage();
    watchPageProblems(page, problems);
    await page.goto(`${server.url}irregular-sea.html?timeScale=2`);
    try {
      await page.waitForFunction(() => window.vesselHydro?.ready === true, undefined, { timeout: 30_000 });
    } catch (e) {
      const shown = await page.locator('[data-testid="page-error"]').textContent().catch(() => '');
      throw new Error(`irregular-sea.html never became ready: ${[...problems, shown].join(' | ')}`, { cause: e });
    }
  });

  afterAll(async () => {
    await page?.close();
    await closeBrowser?.();
    await server?.close();
  });

  it('loads cleanly, advances its clock and draws the ocean and the vessel', async () => {
    await page.waitForFunction(() => window.vesselHydro!.time() > 1);
    const canvas = await page.locator('canvas').first().screenshot();
    const stats = await pixelStats(context, canvas);
    expect(stats.foregroundFraction, JSON.stringify(stats)).toBeGreaterThan(0.05);
    expect(stats.distinctColours).toBeGreaterThan(20);
    const sea = await page.evaluate(() => (window.vesselHydro as unknown as IrregularHook).sea());
    expect(sea!.count).toBe(200);
    expect(Math.abs(sea!.hs / 3 - 1)).toBeLessThan(0.01);
    expect(problems).toEqual([]);
  });

  it('draws the sea the motions see: ocean vertex heights equal ζ of the same components', async () => {
    await page.evaluate(() => window.vesselHydro!.setParams({ paused: true }));
    // Two frames so the ocean is redrawn at the paused time.
    await page.evaluate(() => new Promise((ok) => requestAnimationFrame(() => requestAnimationFrame(ok))));
    for (const [row, column] of [[64, 64], [10, 100], [120, 3]] as const) {
      const check = await page.evaluate(({ row, column }) => (window.vesselHydro as unknown as IrregularHook).oceanCheck(row, column), { row, column });
      expect(Math.abs(check!.drawn - check!.expected), JSON.stringify(check)).toBeLessThan(1e-3);
    }
    const z = await page.evaluate(() => [32, 64, 96].map((c) => (window.vesselHydro as unknown as IrregularHook).oceanCheck(64, c)!.drawn));
    expect(Math.max(...z.map(Math.abs))).toBeGreaterThan(0.01);
    await page.evaluate(() => window.vesselHydro!.setParams({ paused: false }));
  });

  it('gives the same sea for the same seed and another for another seed', async () => {
    const first = await page.evaluate(() => (window.vesselHydro as unknown as IrregularHook).sea()!.phases);
    await page.evaluate(() => window.vesselHydro!.setParams({ seed: 2 }));
    const other = await page.evaluate(() => (window.vesselHydro as unknown as IrregularHook).sea()!.phases);
    await page.evaluate(() => window.vesselHydro!.setParams({ seed: 1 }));
    const again = await page.evaluate(() => (window.vesselHydro as unknown as IrregularHook).sea()!.phases);
    expect(again).toEqual(first);
    expect(other).not.toEqual(first);
  });

  it('shows statistics that scale with Hs and agree between spectrum and synthesised sea', async () => {
    const at3 = await page.evaluate(() => (window.vesselHydro as unknown as IrregularHook).statistics());
    await page.evaluate(() => window.vesselHydro!.setParams({ hs: 6 }));
    const at6 = await page.evaluate(() => (window.vesselHydro as unknown as IrregularHook).statistics());
    await page.evaluate(() => window.vesselHydro!.setParams({ hs: 3 }));
    const heave3 = at3.find((s) => s.channel === 'heave')!;
    const heave6 = at6.find((s) => s.channel === 'heave')!;
    expect(heave6.significant / heave3.significant).toBeCloseTo(2, 6);
    expect(heave6.tz).toBeCloseTo(heave3.tz, 6);
    for (const name of ['heave', 'pitch', 'crane tip vertical acceleration']) {
      const s = at3.find((r) => r.channel === name)!;
      expect(Math.abs(s.significantSea / s.significant - 1), name).toBeLessThan(0.1);
    }
    expect(await page.locator('[data-testid="statistics"] tbody tr').count()).toBe(at3.length);
  });

  it('computes the operability table in a worker with a progress bar; go cells lie below the limiting Hs', async () => {
    await page.locator('[data-testid="operability-run"]').click();
    await page.waitForFunction(() => (window.vesselHydro as unknown as IrregularHook).lastOperability() !== null, undefined, { timeout: 30_000 });
    const result = await page.evaluate(() => (window.vesselHydro as unknown as IrregularHook).lastOperability()!);
    expect(result.progress).toBe(1);
    expect(result.go.length).toBe(result.hs.length * result.tp.length * result.headingsDeg.length);
    expect(result.elapsedMs).toBeLessThan(5000);
    expect(result.go.some((g) => g === 1)).toBe(true);
    expect(result.go.some((g) => g === 0)).toBe(true);
    // Linear responses: utilisation ∝ Hs, so along Hs a cell never turns from no-go back to go.
    const nTp = result.tp.length;
    const nh = result.headingsDeg.length;
    for (let j = 0; j < nTp; j++) {
      for (let h = 0; h < nh; h++) {
        for (let i = 1; i < result.hs.length; i++) {
          const u0 = result.utilisation[((i - 1) * nTp + j) * nh + h]!;
          const u1 = result.utilisation[(i * nTp + j) * nh + h]!;
          expect(u1).toBeGreaterThanOrEqual(u0);
        }
      }
    }
    expect(await page.locator('[data-testid="operability-table"] td').count()).toBe(result.hs.length * nTp);
    writeFileSync(resolve(shotsDir, 'irregular-sea.png'), await page.screenshot());
    expect(problems).toEqual([]);
  });

  it('switches to the side-by-side case: two bodies, a hawser criterion, the same worker', async () => {
    await page.evaluate(() => window.vesselHydro!.setParams({ caseName: 'side-by-side (BEM)', waveHeadingDeg: 180 }));
    expect(await page.evaluate(() => window.vesselHydro!.bodies().map((b) => b.name))).toEqual(['vessel', 'suezmax']);
    const names = await page.evaluate(() => (window.vesselHydro as unknown as IrregularHook).statistics().map((s) => s.channel));
    expect(names).toContain('hawser dynamic tension');
    expect(names).toContain('body 1 heave');
    expect(await page.evaluate(() => (window.vesselHydro as unknown as IrregularHook).criteria())).toContain('hawser tension < MBL/1.67');
    await page.evaluate(() => (window.vesselHydro as unknown as IrregularHook).operability());
    const result = await page.evaluate(() => (window.vesselHydro as unknown as IrregularHook).lastOperability()!);
    expect(result.headingsDeg).toEqual([150, 165, 180, 195, 210]);
    expect(result.criteria.at(-1)).toBe('hawser tension < MBL/1.67');
    await page.evaluate(() => window.vesselHydro!.setParams({ caseName: 'single vessel (closed form)' }));
    expect(await page.evaluate(() => window.vesselHydro!.bodies().length)).toBe(1);
    await page.waitForFunction((t) => window.vesselHydro!.time() > t, await page.evaluate(() => window.vesselHydro!.time() + 0.5));
    expect(problems).toEqual([]);
  });
});
