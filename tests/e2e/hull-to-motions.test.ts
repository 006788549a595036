// Browser test of examples/hull-to-motions.html (issue 14): the page loads under the site's CSP and draws the
// panelled hull; a small case solves in the Web Workers with a progress bar while the main thread keeps rendering;
// Cancel stops a run, ends every worker and keeps the previous results; the plots appear; the downloaded WAMIT
// files read back (readWamit) to the plotted numbers; the 1,000-panel PSV at 20 periods completes on the worker pool
// (its time is a benchmark: bench/hull-to-motions-page.bench.ts); a bad upload shows a message and keeps the mesh.
import { describe, it, expect, beforeAll, afterAll } from 'vitest';
import { mkdirSync, readdirSync, readFileSync, writeFileSync } from 'node:fs';
import { resolve } from 'node:path';
import type { BrowserContext, Page } from 'playwright-core';
import { readWamit } from '../../src/index.js';
import { findChromium, launchChromium, INSTALL_HINT, builtSite, watchPageProblems } from './browser.js';
import { serveStatic, SITE_CSP, type StaticServer } from './server.js';
import { pixelStats, thumbnail } from './images.js';
import type {} from '../../examples/shared/hook.js';

const root = resolve(import.meta.dirname, '../..');
const shotsDir = resolve(root, 'test-results/screenshots');
const browser = findChromium();
/** Panel size [m] that gives about 1,000 panels on the PSV at its design draft (meshFromHull). */
const PSV_PANEL_SIZE = 2.5;

/** The page's hook extensions (examples/hull-to-motions.ts). */
interface HullHook {
  solve(): Promise<{ elapsedMs: number; workerMs: number[]; workers: number; panelCount: number; periods: number }>;
  cancel(): void;
  progress(): number;
  solving(): boolean;
  workers(): number;
  mesh(): { name: string; panelCount: number; drawnPanels: number } | null;
  charts(): { periods: number[]; addedMass: number[]; damping: number[]; excitation: number[]; raoAmplitude: number[]; raoPhaseDeg: number[]; jensenAmplitude: number[] | null } | null;
  wamitFiles(): Record<string, string> | null;
  frames(): number;
}

describe('hull-to-motions.html in Chromium', () => {
  let server: StaticServer;
  let context: BrowserContext;
  let closeBrowser: () => Promise<void>;
  let page: Page;
  const problems: string[] = [];
  const hook = (): HullHook => window.vesselHydro as unknown as HullHook;

  beforeAll(async () => {
    if (!browser) throw new Error(INSTALL_HINT); // a missing browser fails the run, never skips it
    const site = builtSite();
    expect(readdirSync(site)).toContain('hull-to-motions.html');
    server = await serveStatic(site, { csp: SITE_CSP });
    ({ context, close: closeBrowser } = await launchChromium(browser.path));
    mkdirSync(shotsDir, { recursive: true });
    page = await context.newPage();
    watchPageProblems(page, problems);
    // The 42 m barge with 2 m panels, 6 periods, head seas: a case that solves in seconds.
    await page.goto(`${server.url}hull-to-motions.html?hull=barge&panelSize=2&periodMin=4&periodMax=14&periodCount=6&headings=180&dof=heave`);
    try {
      await page.waitForFunction(() => window.vesselHydro?.ready === true, undefined, { timeout: 30_000 });
    } catch (e) {
      const shown = await page.locator('[data-testid="page-error"]').textContent().catch(() => '');
      throw new Error(`hull-to-motions.html never became ready: ${[...problems, shown].join(' | ')}`, { cause: e });
    }
  });

  afterAll(async () => {
    await page?.close();
    await closeBrowser?.();
    await server?.close();
  });

  it('draws the panelled hull', async () => {
    const mesh = await page.evaluate(() => (window.vesselHydro as unknown as HullHook).mesh());
    expect(mesh!.panelCount).toBeGreaterThan(50);
    expect(mesh!.drawnPanels).toBe(mesh!.panelCount);
    await page.evaluate(() => new Promise((ok) => requestAnimationFrame(() => requestAnimationFrame(ok))));
    const canvas = await page.locator('canvas').first().screenshot();
    const stats = await pixelStats(context, canvas);
    expect(stats.foregroundFraction, JSON.stringify(stats)).toBeGreaterThan(0.02);
    expect(await page.locator('[data-testid="mesh-info"]').textContent()).toMatch(/panels/);
    expect(problems).toEqual([]);
  });

  it('solves in the worker with progress while the page keeps rendering, then plots', async () => {
    const before = await page.evaluate(() => (window.vesselHydro as unknown as HullHook).frames());
    await page.locator('[data-testid="solve"]').click();
    // Sample the progress bar and the frame counter while the worker runs.
    const samples: { progress: number; frames: number; solving: boolean }[] = [];
    const started = Date.now();
    for (;;) {
      const s = await page.evaluate(() => {
        const h = window.vesselHydro as unknown as HullHook;
        return { progress: h.progress(), frames: h.frames(), solving: h.solving() };
      });
      samples.push(s);
      if (!s.solving) break;
      if (Date.now() - started > 120_000) throw new Error('solve took over 2 minutes');
      await page.waitForTimeout(100);
    }
    const status = await page.locator('[data-testid="solve-status"]').textContent();
    expect(status, status ?? '').toMatch(/^Solved /);
    const during = samples.filter((s) => s.solving);
    expect(during.length, 'the solve was sampled while running').toBeGreaterThan(1);
    // Progress rose monotonically to 1 and showed intermediate values.
    for (let i = 1; i < during.length; i++) expect(during[i]!.progress).toBeGreaterThanOrEqual(during[i - 1]!.progress);
    expect(during.some((s) => s.progress > 0 && s.progress < 1)).toBe(true);
    expect(await page.locator('[data-testid="solve-progress"]').evaluate((el) => (el as HTMLProgressElement).value)).toBe(1);
    // The main thread drew frames during the solve (about 60 per second; at least 5 per second here).
    const seconds = (Date.now() - started) / 1000;
    const frames = samples[samples.length - 1]!.frames - before;
    expect(frames, `${frames} frames in ${seconds.toFixed(1)} s`).toBeGreaterThan(5 * seconds);
    const charts = await page.evaluate(() => (window.vesselHydro as unknown as HullHook).charts());
    expect(charts!.periods).toHaveLength(6);
    for (const series of [charts!.addedMass, charts!.damping, charts!.excitation, charts!.raoAmplitude]) {
      expect(series.every(Number.isFinite)).toBe(true);
      expect(Math.max(...series)).toBeGreaterThan(0);
    }
    // Heave RAO tends to 1 m/m at long periods; the closed form is drawn beside it.
    expect(charts!.raoAmplitude[5]).toBeGreaterThan(0.8);
    expect(charts!.jensenAmplitude).toHaveLength(6);
    for (const id of ['added-mass', 'damping', 'excitation', 'rao-amplitude', 'rao-phase']) {
      await expect.poll(() => page.locator(`[data-testid="chart-${id}"] canvas`).count()).toBeGreaterThan(0);
    }
    writeFileSync(resolve(shotsDir, 'hull-to-motions.png'), await page.screenshot());
    expect(problems).toEqual([]);
  });

  it('Cancel stops a run and keeps the previous results', async () => {
    const previous = await page.evaluate(() => (window.vesselHydro as unknown as HullHook).charts());
    await page.evaluate(() => window.vesselHydro!.setParams({ periodCount: 40, headings: '0, 45, 90, 135, 180' }));
    await page.locator('[data-testid="solve"]').click();
    await page.waitForFunction(() => (window.vesselHydro as unknown as HullHook).solving());
    const pool = await page.evaluate(() => (window.vesselHydro as unknown as HullHook).workers());
    await expect.poll(() => page.workers().length).toBe(pool);
    await page.locator('[data-testid="cancel"]').click();
    expect(await page.evaluate(() => (window.vesselHydro as unknown as HullHook).solving())).toBe(false);
    // Cancel terminates every worker of the pool (Chromium reports a busy worker closed a second or two later).
    await expect.poll(() => page.workers().length, { timeout: 30_000 }).toBe(0);
    expect(await page.locator('[data-testid="solve-status"]').textContent()).toMatch(/Cancelled/);
    expect(await page.locator('[data-testid="solve"]').isDisabled()).toBe(false);
    // Nothing of the cancelled run arrives later.
    await page.waitForTimeout(1500);
    const after = await page.evaluate(() => (window.vesselHydro as unknown as HullHook).charts());
    expect(after).toEqual(previous);
    await page.evaluate(() => window.vesselHydro!.setParams({ periodCount: 6, headings: '180' }));
    expect(problems).toEqual([]);
  });

  it('the downloaded WAMIT files read back to the plotted numbers', async () => {
    const files: Record<string, string> = {};
    for (const ext of ['1', '3', 'hst', 'gdf']) {
      const link = page.locator(`[data-testid="download-${ext}"]`);
      const [download] = await Promise.all([page.waitForEvent('download'), link.click()]);
      expect(download.suggestedFilename()).toBe(`barge.${ext}`);
      files[ext] = readFileSync((await download.path())!, 'utf8');
    }
    const db = readWamit({ '1': files['1'], '3': files['3'], hst: files.hst }, { baseName: 'barge' });
    const charts = await page.evaluate(() => (window.vesselHydro as unknown as HullHook).charts());
    expect(Array.from(db.periods)).toHaveLength(6);
    charts!.periods.forEach((period, i) => {
      expect(db.periods[i]).toBeCloseTo(period, 4);
      expect(db.addedMassAt(period, 'heave', 'heave') / charts!.addedMass[i]! - 1).toBeCloseTo(0, 4);
      expect(db.dampingAt(period, 'heave', 'heave') / charts!.damping[i]! - 1).toBeCloseTo(0, 4);
      const x = db.excitationAt(period, Math.PI, 'heave');
      expect(Math.hypot(x.re, x.im) / charts!.excitation[i]! - 1).toBeCloseTo(0, 4);
    });
    expect(files.gdf!.split('\n')[3]!.trim()).toMatch(/^\d+/);
    expect(problems).toEqual([]);
  });

  // The page's speed goal (issue 14: the 1,000-panel PSV at 20 periods in under 30 s) is timed in bench/
  // (bench/hull-to-motions-page.bench.ts, results in bench/README.md), not here: this test has no time limit but
  // the test timeout, and checks that the big case completes on the worker pool with the bar moving period by period.
  it('the 1,000-panel PSV at 20 periods solves on the worker pool, the bar moving period by period', async () => {
    const psv = await context.newPage();
    const psvProblems: string[] = [];
    watchPageProblems(psv, psvProblems);
    try {
      await psv.goto(`${server.url}hull-to-motions.html?hull=psv&panelSize=${PSV_PANEL_SIZE}&periodMin=4&periodMax=25&periodCount=20&headings=90%2C%20135%2C%20180`);
      await psv.waitForFunction(() => window.vesselHydro?.ready === true, undefined, { timeout: 30_000 });
      const mesh = await psv.evaluate(() => (window.vesselHydro as unknown as HullHook).mesh());
      expect(mesh!.panelCount).toBeGreaterThanOrEqual(950);
      expect(mesh!.panelCount).toBeLessThanOrEqual(1100);
      const cores = await psv.evaluate(() => navigator.hardwareConcurrency);
      const solved = psv.evaluate(() => (window.vesselHydro as unknown as HullHook).solve());
      const progress: number[] = [];
      let workersSeen = 0;
      for (;;) {
        const s = await psv.evaluate(() => {
          const h = window.vesselHydro as unknown as HullHook;
          return { p: h.progress(), solving: h.solving() };
        });
        if (!s.solving) break;
        progress.push(s.p);
        workersSeen = Math.max(workersSeen, psv.workers().length);
        await psv.waitForTimeout(250);
      }
      const r = await solved;
      expect(r.periods).toBe(20);
      expect(r.workers).toBe(Math.min(4, Math.max(1, cores)));
      expect(workersSeen, 'Web Workers alive during the solve').toBe(r.workers);
      expect(r.workerMs).toHaveLength(r.workers);
      // The bar rose monotonically through several intermediate values (one step per period of each worker).
      for (let i = 1; i < progress.length; i++) expect(progress[i]!).toBeGreaterThanOrEqual(progress[i - 1]!);
      const steps = new Set(progress.filter((p) => p > 0 && p < 1));
      expect(steps.size, JSON.stringify(progress)).toBeGreaterThanOrEqual(5);
      expect(await psv.locator('[data-testid="solve-status"]').textContent()).toMatch(/^Solved .* on \d workers?\.$/);
      // The merged database plots all 20 periods, ascending, finite.
      const charts = await psv.evaluate(() => (window.vesselHydro as unknown as HullHook).charts());
      expect(charts!.periods).toHaveLength(20);
      for (let i = 1; i < 20; i++) expect(charts!.periods[i]!).toBeGreaterThan(charts!.periods[i - 1]!);
      for (const series of [charts!.addedMass, charts!.damping, charts!.excitation, charts!.raoAmplitude]) expect(series.every(Number.isFinite)).toBe(true);
      writeFileSync(resolve(shotsDir, 'hull-to-motions-psv.json'), JSON.stringify({ panels: mesh!.panelCount, periods: 20, headings: 3, workers: r.workers, elapsedMs: r.elapsedMs, workerMs: r.workerMs }));
      expect(psvProblems).toEqual([]);
    } finally {
      await psv.close();
    }
  }, 600_000);

  it('a bad upload shows a message and keeps the mesh', async () => {
    const mesh = await page.evaluate(() => (window.vesselHydro as unknown as HullHook).mesh());
    await page.locator('[data-testid="hull-upload"]').setInputFiles({ name: 'broken.gdf', mimeType: 'text/plain', buffer: Buffer.from('title\n1 9.81\n0 0\n2\n0 0 -1 1 0 -1 1 1 -1\n') });
    await expect.poll(() => page.locator('[data-testid="hull-upload-message"]').textContent()).toMatch(/broken\.gdf/);
    expect(await page.locator('[data-testid="hull-upload-message"]').getAttribute('class')).toMatch(/vh-error/);
    expect(await page.evaluate(() => (window.vesselHydro as unknown as HullHook).mesh())).toEqual(mesh);
    expect(await page.evaluate(() => window.vesselHydro!.params.hull)).toBe('barge');
    expect(problems).toEqual([]);
  });
});
