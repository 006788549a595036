// Browser test of examples/hull-to-motions.html (issue 14): the page loads under the site's CSP and draws the
// panelled hull; a small case solves in the Web Workers with a progress bar while the main thread keeps rendering;
// Cancel stops a run, ends every worker and keeps the previous results; the plots appear; the downloaded WAMIT
// files read back (readWamit) to the plotted numbers; the 1,000-panel PSV at 20 periods completes on the worker pool
// (its time is a benchmark: bench/hull-to-motions-page.bench.ts); a bad upload shows a message and keeps the mesh.
// Issue 25: an uploaded spar with the assumed mass properties (G on the waterplane) is flagged statically unstable
// on the page, with its GM against the analytic cylinder's; the mass inputs change the RAOs and the .hst; the draft
// and panel-size controls are disabled for a .gdf and left out of the URL, and the page says what a link restores;
// a second uploaded body is solved with the first, with one curve per body (equal by symmetry in head seas).
import { describe, it, expect, beforeAll, afterAll } from 'vitest';
import { mkdirSync, readdirSync, readFileSync, writeFileSync } from 'node:fs';
import { resolve } from 'node:path';
import type { BrowserContext, Page } from 'playwright-core';
import { parseWamit4, parseWamitMmx, readWamit } from '../../src/index.js';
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
  floating(): { name: string; volume: number; gmt: number; gml: number; c44: number; c55: number; massRatio: number; warnings: { code: string; message: string }[] }[];
  charts(): {
    periods: number[]; addedMass: number[]; damping: number[]; excitation: number[]; raoAmplitude: number[]; raoPhaseDeg: number[]; jensenAmplitude: number[] | null;
    bodies: { name: string; raoAmplitude: number[]; addedMass: number[] }[];
  } | null;
  wamitFiles(): Record<string, string> | null;
  frames(): number;
}

/**
 * WAMIT .gdf of a vertical cylinder (a spar) of radius R and draft T: n sides, nz rows on the side, nr rings on the
 * bottom, vertices counter-clockwise seen from the water (normals out of the body).
 */
function sparGdf(R: number, T: number, n: number, nz: number, nr: number): string {
  const at = (r: number, i: number, z: number): string => [r * Math.cos((2 * Math.PI * i) / n), r * Math.sin((2 * Math.PI * i) / n), z].map((c) => c.toFixed(6)).join(' ');
  const panels: string[][] = [];
  for (let i = 0; i < n; i++) {
    for (let k = 0; k < nz; k++) {
      const z0 = -T + (T * k) / nz, z1 = -T + (T * (k + 1)) / nz;
      panels.push([at(R, i, z1), at(R, i + 1, z1), at(R, i + 1, z0), at(R, i, z0)]);
    }
    for (let r = 0; r < nr; r++) panels.push([at((R * r) / nr, i, -T), at((R * r) / nr, i + 1, -T), at((R * (r + 1)) / nr, i + 1, -T), at((R * (r + 1)) / nr, i, -T)]);
  }
  return ['spar', '1 9.81', '0 0', String(panels.length), ...panels.flat()].join('\n') + '\n';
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

  it('the downloaded WAMIT files read back to the plotted numbers; .1 has the ω = 0 / ∞ rows, .4 the RAOs plotted, .mmx the mass', async () => {
    const files: Record<string, string> = {};
    for (const ext of ['1', '3', 'hst', '4', 'mmx', 'gdf']) {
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
    // A(0) and A(∞) (PER = −1, 0): heave added mass at the limits brackets the finite periods' (deep water, a barge)
    const a0 = db.addedMassZeroFrequency![2]![2]!;
    const aInf = db.addedMassInfiniteFrequency![2]![2]!;
    expect(a0).toBeGreaterThan(0);
    expect(aInf).toBeGreaterThan(0);
    // .4: the RAO amplitude plotted (heave, the plotted heading) at every period; .mmx: the mass solveRaos used
    const four = parseWamit4(files['4']!);
    const ih = Array.from(four.headings).findIndex((h) => Math.abs(h - Math.PI) < 1e-6);
    expect(ih).toBeGreaterThanOrEqual(0);
    charts!.periods.forEach((period, i) => {
      const at = 2 * ((i * four.headings.length + ih) * four.dofCount + 2);
      expect(four.periods[i]).toBeCloseTo(period, 4);
      expect(Math.hypot(four.values[at]!, four.values[at + 1]!) / charts!.raoAmplitude[i]! - 1).toBeCloseTo(0, 4);
    });
    // .mmx: the body's mass as the page shows it (m/ρ∇ × ρ∇)
    const mmx = parseWamitMmx(files.mmx!);
    const floating = await page.evaluate(() => (window.vesselHydro as unknown as HullHook).floating());
    expect(mmx.mass![0]![0]! / (floating[0]!.massRatio * 1025 * floating[0]!.volume) - 1).toBeCloseTo(0, 6);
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

  it('a real third-party .gdf with a trailing zero line (HAMS marin_semi_low.gdf) is accepted with the warning shown (issue 25)', async () => {
    const hams = readFileSync(resolve(root, 'tests/fixtures/external/hams-marin-semi/marin_semi_low.gdf'));
    const other = await context.newPage();
    try {
      await other.goto(`${server.url}hull-to-motions.html`);
      await other.locator('[data-testid="hull-upload"]').setInputFiles({ name: 'marin_semi_low.gdf', mimeType: 'text/plain', buffer: hams });
      const message = other.locator('[data-testid="hull-upload-message"]');
      await expect.poll(() => message.textContent(), { timeout: 60_000 }).toMatch(/^marin_semi_low\.gdf: \d+ panels\./);
      expect(await message.getAttribute('class')).toMatch(/vh-warn/);
      expect(await message.textContent()).toMatch(/Warning: marin_semi_low\.gdf, .*zeros after the \d+ panels NPAN announces .*are ignored/);
      expect(await other.evaluate(() => window.vesselHydro!.params.hull)).toBe('uploaded');
    } finally {
      await other.close();
    }
  }, 120_000);

  describe('an uploaded .gdf: mass properties, floating condition, link, several bodies (issue 25)', () => {
    // A spar R = 5 m, T = 20 m (24 sides: 96 panels). With the assumed G on the waterplane it is statically
    // unstable: GM = z_B + BM − z_G = −T/2 + R²/(4T) = −9.69 m for the circle; with G at z = −15 m, GM = +5.31 m.
    const R = 5, T = 20;
    const gdf = Buffer.from(sparGdf(R, T, 24, 3, 1));
    const gmAt = (zg: number): number => -T / 2 + R ** 2 / (4 * T) - zg;
    let spar: Page;
    const sparProblems: string[] = [];
    const h = (): HullHook => window.vesselHydro as unknown as HullHook;

    beforeAll(async () => {
      spar = await context.newPage();
      watchPageProblems(spar, sparProblems);
      await spar.goto(`${server.url}hull-to-motions.html?hull=barge&draft=1.5&panelSize=2&periodMin=4&periodMax=24&periodCount=4&headings=180&dof=pitch`);
      await spar.waitForFunction(() => window.vesselHydro?.ready === true, undefined, { timeout: 30_000 });
    });
    afterAll(async () => {
      await spar?.close();
    });

    it('an unstable upload shows the warning and what it means; draft and panel size are disabled and left out of the URL', async () => {
      expect(await spar.locator('[data-testid="floating-banner"]').isHidden()).toBe(true); // the barge floats
      await spar.locator('[data-testid="hull-upload"]').setInputFiles({ name: 'spar.gdf', mimeType: 'text/plain', buffer: gdf });
      await expect.poll(() => spar.locator('[data-testid="hull-upload-message"]').textContent()).toMatch(/^spar\.gdf: 96 panels/);
      const banner = spar.locator('[data-testid="floating-banner"]');
      expect(await banner.isVisible()).toBe(true);
      const text = (await banner.textContent())!;
      expect(text).toMatch(/spar: statically unstable in pitch: GM_L = -9\.\d+ m < 0, C55 = -\d\.\d+e\+8 N·m\/rad ≤ 0 .*the RAOs are not physical/);
      expect(text).toMatch(/spar: statically unstable in roll: GM_T = -9\.\d+ m < 0/);
      // The same in the body's card, and the assumption said as such.
      expect(await spar.locator('[data-testid="body-0-warnings"] [data-code="floating.unstable-pitch"]').count()).toBe(1);
      expect(await spar.locator('[data-testid="body-0"]').textContent()).toMatch(/Assumed: the file carries no mass properties: assumed m = ρ∇, centre of gravity on the waterplane/);
      const [f] = await spar.evaluate(() => (window.vesselHydro as unknown as HullHook).floating());
      // GM against the analytic cylinder (the 24-gon's waterplane inertia is 2.3 % below the circle's: BM within 3 %).
      expect(Math.abs(f!.gml - gmAt(0))).toBeLessThan(0.03 * (R ** 2 / (4 * T)));
      expect(Math.abs(f!.gmt - gmAt(0))).toBeLessThan(0.03 * (R ** 2 / (4 * T)));
      expect(Math.abs(f!.volume / (Math.PI * R * R * T) - 1)).toBeLessThan(0.012);
      expect(f!.warnings.map((w) => w.code)).toEqual(['floating.unstable-roll', 'floating.unstable-pitch']);
      // Draft and panel size do not apply to a .gdf: disabled, and not in the URL any more (the link had both).
      for (const label of ['Draft [m] (0 = design)', 'Panel size [m] (0 = auto)']) {
        const controller = spar.locator('.lil-controller', { hasText: label });
        expect(await controller.getAttribute('class'), label).toMatch(/\blil-disabled\b/);
      }
      const query = new URL(spar.url()).searchParams;
      expect(query.get('hull')).toBe('uploaded');
      expect(query.has('draft')).toBe(false);
      expect(query.has('panelSize')).toBe(false);
      expect(query.get('periodCount')).toBe('4');
      expect(await spar.locator('[data-testid="url-note"]').textContent()).toMatch(/cannot restore uploaded files .*the mass properties, positions and external matrices entered under Bodies, or results .*Draft and panel size apply to ship specs only: for a \.gdf they are disabled and left out of the link\./);
      for (const [w, hgt] of [[1400, 900], [1280, 800]] as const) {
        await spar.setViewportSize({ width: w, height: hgt });
        writeFileSync(resolve(shotsDir, `hull-to-motions-unstable-${w}x${hgt}.png`), await spar.screenshot());
      }
      expect(sparProblems).toEqual([]);
    });

    it('the mass inputs change the result: G at z = −15 m makes the spar stable, the pitch RAO and the .hst follow', async () => {
      await spar.evaluate(() => (window.vesselHydro as unknown as HullHook).solve());
      const before = (await spar.evaluate(() => (window.vesselHydro as unknown as HullHook).charts()))!;
      const cogZ = spar.locator('[data-testid="body-0-cog-z"]');
      await cogZ.fill('-15');
      await cogZ.press('Enter');
      await cogZ.blur();
      await expect.poll(() => spar.locator('[data-testid="floating-banner"]').isHidden()).toBe(true);
      const [f] = await spar.evaluate(() => (window.vesselHydro as unknown as HullHook).floating());
      expect(f!.warnings).toEqual([]);
      expect(Math.abs(f!.gml - gmAt(-15))).toBeLessThan(0.03 * (R ** 2 / (4 * T)));
      const after = (await spar.evaluate(() => (window.vesselHydro as unknown as HullHook).charts()))!;
      expect(after.periods).toEqual(before.periods);
      // Same hydrodynamic coefficients (no new solve), other RAOs.
      expect(after.addedMass).toEqual(before.addedMass);
      const change = Math.max(...after.raoAmplitude.map((v, i) => Math.abs(v - before.raoAmplitude[i]!) / Math.max(v, before.raoAmplitude[i]!)));
      expect(change).toBeGreaterThan(0.1);
      // The .hst offered has the restoring of the entered centre of gravity: C55 = ρ g ∇ GM_L > 0.
      const files = (await spar.evaluate(() => (window.vesselHydro as unknown as HullHook).wamitFiles()))!;
      const db = readWamit({ '1': files['spar.1'], '3': files['spar.3'], hst: files['spar.hst'] }, { baseName: 'spar' });
      expect(db.restoring[4]![4]! / (1025 * 9.81 * f!.volume * f!.gml)).toBeCloseTo(1, 3);
      // A mass 10 % above ρ∇: floating.mass-mismatch, on the page.
      const mass = spar.locator('[data-testid="body-0-mass"]');
      const rhoV = (1025 * f!.volume) / 1e3;
      await mass.fill((1.1 * rhoV).toFixed(1));
      await mass.blur();
      await expect.poll(() => spar.locator('[data-testid="floating-banner"]').textContent()).toMatch(/spar: mass \d+ t is 10 % off the displaced mass ρ∇ = \d+ t \(tolerance 2 %\)/);
      expect(sparProblems).toEqual([]);
    });

    it('a reloaded link after an upload says that files are not in it, and keeps draft and panel size disabled', async () => {
      const reloaded = await context.newPage();
      const reloadProblems: string[] = [];
      watchPageProblems(reloaded, reloadProblems);
      try {
        await reloaded.goto(spar.url());
        await reloaded.waitForFunction(() => window.vesselHydro?.ready === true, undefined, { timeout: 30_000 });
        expect(await reloaded.locator('[data-testid="mesh-info"]').textContent()).toBe('This link was made after an upload, and a link cannot carry files: upload the hull again (.json or .gdf) to go on. The link\'s other settings are applied.');
        expect(await reloaded.locator('[data-testid="page-error"]').isVisible()).toBe(false);
        expect(await reloaded.evaluate(() => window.vesselHydro!.params.periodCount)).toBe(4);
        expect(await reloaded.locator('.lil-controller', { hasText: 'Draft [m]' }).getAttribute('class')).toMatch(/\blil-disabled\b/);
        // Back to a bundled spec: the controls apply again and go back into the URL.
        await reloaded.evaluate(() => window.vesselHydro!.setParams({ hull: 'barge', draft: 1.5 }));
        expect(await reloaded.locator('.lil-controller', { hasText: 'Draft [m]' }).getAttribute('class')).not.toMatch(/\blil-disabled\b/);
        expect(new URL(reloaded.url()).searchParams.get('draft')).toBe('1.5');
        expect(reloadProblems).toEqual([]);
      } finally {
        await reloaded.close();
      }
    });

    it('a second uploaded body is solved with the first: one curve per body, equal by symmetry in head seas', async () => {
      const single = (await spar.evaluate(() => (window.vesselHydro as unknown as HullHook).charts()))!;
      await spar.evaluate(() => window.vesselHydro!.setParams({ dof: 'heave' }));
      const alone = (await spar.evaluate(() => (window.vesselHydro as unknown as HullHook).charts()))!;
      expect(alone.bodies).toHaveLength(1);
      expect(single.bodies).toHaveLength(1);
      await spar.locator('[data-testid="body-upload"]').setInputFiles({ name: 'spar.gdf', mimeType: 'text/plain', buffer: gdf });
      await expect.poll(() => spar.locator('[data-testid="body-upload-message"]').textContent()).toMatch(/^spar\.gdf: 96 panels, body 2 "spar 2" at y = 15\.0 m/);
      expect(await spar.locator('[data-testid="result-note"]').textContent()).toMatch(/^The bodies changed since this result/);
      const cogZ = spar.locator('[data-testid="body-1-cog-z"]');
      await cogZ.fill('-15');
      await cogZ.blur();
      // Both bodies with the same mass, ρ∇ (the previous test made body 1 10 % heavier).
      const [f] = await spar.evaluate(() => (window.vesselHydro as unknown as HullHook).floating());
      for (const id of ['body-0-mass', 'body-1-mass']) {
        await spar.locator(`[data-testid="${id}"]`).fill(((1025 * f!.volume) / 1e3).toFixed(3));
        await spar.locator(`[data-testid="${id}"]`).blur();
      }
      await expect.poll(() => spar.locator('[data-testid="floating-banner"]').isHidden()).toBe(true);
      const r = await spar.evaluate(() => (window.vesselHydro as unknown as HullHook).solve());
      expect(r.panelCount).toBe(192);
      const both = (await spar.evaluate(() => (window.vesselHydro as unknown as HullHook).charts()))!;
      expect(both.bodies.map((b) => b.name)).toEqual(['spar', 'spar 2']);
      const [a, b] = both.bodies;
      for (const s of [a!.raoAmplitude, b!.raoAmplitude, a!.addedMass]) expect(s.every(Number.isFinite)).toBe(true);
      // Mirror symmetry about y = 7.5 m in head seas: the two identical spars move alike (to the solver's round-off
      // on mirrored panels, 1e-5) …
      a!.raoAmplitude.forEach((v, i) => expect(Math.abs(v - b!.raoAmplitude[i]!)).toBeLessThan(1e-4 * Math.max(...a!.raoAmplitude)));
      // … and not as one spar alone (interaction, ten times the symmetry tolerance at least).
      const interaction = Math.max(...a!.addedMass.map((v, i) => Math.abs(v / alone.addedMass[i]! - 1)));
      expect(interaction).toBeGreaterThan(1e-3);
      expect(await spar.locator('[data-testid="chart-rao-amplitude"]').textContent()).toMatch(/panel method, spar 2/);
      const files = (await spar.evaluate(() => (window.vesselHydro as unknown as HullHook).wamitFiles()))!;
      expect(Object.keys(files).sort()).toEqual(['spar 2.gdf', 'spar.1', 'spar.3', 'spar.4', 'spar.gdf', 'spar.hst', 'spar.mmx']);
      expect(readWamit({ '1': files['spar.1'], '3': files['spar.3'], hst: files['spar.hst'] }).dofCount).toBe(12);
      writeFileSync(resolve(shotsDir, 'hull-to-motions-two-bodies.png'), await spar.screenshot());
      expect(sparProblems).toEqual([]);
    });
  });
});
