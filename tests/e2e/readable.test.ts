// Browser test (issue 25, "Results must be readable"): on every example page, at 1280×800 and 1400×900 (one page
// load, the window resized), every chart's axes carry at least two distinct tick labels and a whole unit label that
// fits beside the plot (uPlot draws on a canvas: examples/shared/axes.ts records what each axis drew in the chart's
// `data-axes`, the test measures those texts itself with the axis font); every panel of the left column can be
// scrolled into the window with the mouse wheel; the lil-gui number boxes are not cut. On hull-to-motions the roll
// RAO of a barge in head seas (numerical zero) is drawn as zero and says so, while pitch is drawn as computed.
import { describe, it, expect, beforeAll, afterAll } from 'vitest';
import { mkdirSync, readdirSync, writeFileSync } from 'node:fs';
import { resolve } from 'node:path';
import type { BrowserContext, Page } from 'playwright-core';
import { findChromium, launchChromium, INSTALL_HINT, builtSite, watchPageProblems } from './browser.js';
import { serveStatic, SITE_CSP, type StaticServer } from './server.js';
import type {} from '../../examples/shared/hook.js';
import type { AxisReport, SeriesReport } from '../../examples/shared/axes.js';

const root = resolve(import.meta.dirname, '../..');
const shotsDir = resolve(root, 'test-results/screenshots');
const browser = findChromium();
/** Screenshots of each page at each size into test-results/screenshots/ (slow on a loaded machine: opt in). */
const SHOTS = process.env.READABLE_SHOTS === '1';
const SIZES = [{ width: 1280, height: 800 }, { width: 1400, height: 900 }] as const;

/** The pages with their query (a faster clock so the live plots have data soon) and the simulation time to wait. */
const PAGES: Record<string, { query: string; time: number }> = {
  'single-vessel.html': { query: '?timeScale=4', time: 3 },
  'many-vessels.html': { query: '?timeScale=4&vessels=6', time: 3 },
  'barge-decay.html': { query: '?timeScale=2', time: 2 },
  'moored-barge.html': { query: '?timeScale=2', time: 2 },
  'operations.html': { query: '?timeScale=4', time: 3 },
  'side-by-side.html': { query: '?timeScale=4', time: 3 },
  'fpso.html': { query: '?timeScale=4', time: 3 },
  'rao-explorer.html': { query: '?timeScale=4&mooring=1', time: 2 },
  'irregular-sea.html': { query: '?timeScale=4', time: 3 },
  'twin.html': { query: '', time: 1 },
};

/** One chart's axes as drawn, with the geometry and text widths measured in the page. */
interface MeasuredChart {
  title: string;
  axes: (AxisReport & { valueWidth: number; labelWidth: number })[];
  series: SeriesReport[];
  canvas: { top: number; bottom: number; left: number; right: number };
  plot: { top: number; bottom: number; left: number; right: number };
}

/** Reads `data-axes` / `data-series` of every visible uPlot chart and measures its texts with the axes' fonts. */
async function measureCharts(page: Page): Promise<MeasuredChart[]> {
  return page.evaluate(() => {
    const ctx = document.createElement('canvas').getContext('2d')!;
    const width = (texts: string[], font: string): number => {
      ctx.font = font;
      return Math.max(0, ...texts.map((t) => ctx.measureText(t).width));
    };
    const box = (el: Element): { top: number; bottom: number; left: number; right: number } => {
      const r = el.getBoundingClientRect();
      return { top: r.top, bottom: r.bottom, left: r.left, right: r.right };
    };
    return [...document.querySelectorAll<HTMLElement>('.uplot')]
      .filter((u) => u.getClientRects().length > 0 && u.offsetParent !== null)
      .map((u) => {
        const axes = JSON.parse(u.dataset.axes ?? '[]') as AxisReport[];
        const panel = u.closest('.vh-panel');
        return {
          title: panel?.querySelector('.vh-panel-title')?.textContent ?? u.parentElement?.previousElementSibling?.textContent ?? '?',
          axes: axes.map((a) => ({ ...a, valueWidth: width(a.values, a.font), labelWidth: width([a.label], a.labelFont) })),
          series: JSON.parse(u.dataset.series ?? '[]') as SeriesReport[],
          canvas: box(u.querySelector('canvas')!),
          plot: box(u.querySelector('.u-over')!),
        };
      });
  });
}

/** Every y axis: ≥ 2 distinct ticks, a `[unit]` label that fits the canvas height, tick texts within the axis width. */
function checkCharts(charts: MeasuredChart[], where: string): void {
  expect(charts.length, `${where}: no chart found`).toBeGreaterThan(0);
  for (const c of charts) {
    const at = `${where}, chart "${c.title}"`;
    expect(c.axes.length, `${at}: axes not recorded (chart not made with shared/axes.ts createChart)`).toBeGreaterThanOrEqual(2);
    for (const a of c.axes) {
      const distinct = new Set(a.values);
      expect(distinct.size, `${at}, axis "${a.label}": tick labels ${JSON.stringify(a.values)}`).toBeGreaterThanOrEqual(2);
      expect(a.label, `${at}: the axis label names a unit in brackets`).toMatch(/\[[^[\]]+\]$/);
      const vertical = a.side === 1 || a.side === 3;
      if (!vertical) continue;
      // The rotated label is centred on the plot area: it must lie within the canvas, top to bottom.
      const centre = (c.plot.top + c.plot.bottom) / 2;
      expect(centre - a.labelWidth / 2, `${at}: label "${a.label}" (${a.labelWidth.toFixed(0)} px) clipped at the top`).toBeGreaterThanOrEqual(c.canvas.top - 0.5);
      expect(centre + a.labelWidth / 2, `${at}: label "${a.label}" clipped at the bottom`).toBeLessThanOrEqual(c.canvas.bottom + 0.5);
      // Tick texts, tick marks (10 px) and the gap fit in the axis strip, which with the label strip fits beside the plot.
      expect(a.valueWidth + 10, `${at}, axis "${a.label}": tick texts ${JSON.stringify(a.values)} wider than the axis (${a.size} px)`).toBeLessThanOrEqual(a.size + 0.5);
      const room = a.side === 3 ? c.plot.left - c.canvas.left : c.canvas.right - c.plot.right;
      expect(room, `${at}, axis "${a.label}": no room beside the plot`).toBeGreaterThanOrEqual(a.size + a.labelSize - 1);
    }
  }
}

/**
 * Scrolls the left column with the mouse wheel (over one of its panels) until each panel is inside the window;
 * fails if a panel cannot be brought fully into view. One page round trip per step (the renderer is busy drawing).
 */
async function checkColumnReachable(page: Page, where: string): Promise<void> {
  const viewport = page.viewportSize()!;
  const state = (i: number): Promise<{ count: number; top: number; bottom: number; title: string; point: { x: number; y: number } | null }> =>
    page.evaluate((index) => {
      const column = document.querySelector('.vh-left')!;
      const panels = [...column.querySelectorAll<HTMLElement>(':scope > .vh-panel')].filter((p) => p.getClientRects().length > 0 && getComputedStyle(p).display !== 'none');
      const r = panels[index]?.getBoundingClientRect();
      // A point over the column that hits a panel (the gaps between panels let events through to the 3-D view).
      const col = column.getBoundingClientRect();
      let point: { x: number; y: number } | null = null;
      for (let y = 20; y < innerHeight - 20 && !point; y += 10) {
        const el = document.elementFromPoint(col.left + 30, y);
        if (el && el.closest('.vh-left') && el.closest('.vh-panel')) point = { x: col.left + 30, y };
      }
      return { count: panels.length, top: r?.top ?? 0, bottom: r?.bottom ?? 0, title: panels[index]?.querySelector('.vh-panel-title, h1')?.textContent ?? '', point };
    }, i);
  const first = await state(0);
  expect(first.count, `${where}: panels in the left column`).toBeGreaterThan(0);
  for (let i = 0; i < first.count; i++) {
    let s = await state(i);
    for (let step = 0; step < 30 && !(s.top >= -0.5 && s.bottom <= viewport.height + 0.5); step++) {
      expect(s.point, `${where}: no panel of the left column under the mouse`).not.toBeNull();
      await page.mouse.move(s.point!.x, s.point!.y);
      await page.mouse.wheel(0, s.top < 0 ? Math.max(-300, s.top - 10) : Math.min(300, s.bottom - viewport.height + 10));
      await page.waitForTimeout(50);
      s = await state(i);
    }
    expect(s.top, `${where}: left-column panel ${i} "${s.title}" cannot be scrolled into view (top ${s.top})`).toBeGreaterThanOrEqual(-0.5);
    expect(s.bottom, `${where}: left-column panel ${i} "${s.title}" cut off at the bottom (${s.bottom} > ${viewport.height})`).toBeLessThanOrEqual(viewport.height + 0.5);
  }
}

/** lil-gui number boxes show their whole value and the sliders keep a usable width. */
async function checkGui(page: Page, where: string): Promise<void> {
  const cut = await page.evaluate(() =>
    [...document.querySelectorAll<HTMLElement>('.lil-controller.lil-number.lil-has-slider')]
      .filter((c) => c.offsetParent !== null)
      .map((c) => {
        const input = c.querySelector('input')!;
        const slider = c.querySelector<HTMLElement>('.lil-slider')!;
        const ctx = document.createElement('canvas').getContext('2d')!;
        ctx.font = getComputedStyle(input).font;
        return { name: c.querySelector('.lil-name')?.textContent ?? '', text: ctx.measureText(input.value).width, box: input.clientWidth, slider: slider.clientWidth };
      })
      .filter((c) => c.text + 4 > c.box || c.slider < 40));
  expect(cut, `${where}: GUI rows with a cut number box or a squeezed slider`).toEqual([]);
}

describe('readable results on every page (axes, numerical zero, scrolling)', () => {
  let server: StaticServer;
  let context: BrowserContext;
  let closeBrowser: () => Promise<void>;
  let built: string[] = [];

  beforeAll(async () => {
    if (!browser) throw new Error(INSTALL_HINT); // a missing browser fails the run, never skips it
    const site = builtSite();
    built = readdirSync(site);
    server = await serveStatic(site, { csp: SITE_CSP });
    ({ context, close: closeBrowser } = await launchChromium(browser.path));
    mkdirSync(shotsDir, { recursive: true });
  });

  afterAll(async () => {
    await closeBrowser?.();
    await server?.close();
  });

  async function open(file: string, query: string): Promise<{ page: Page; problems: string[] }> {
    expect(built, `dist-site/${file} was not built`).toContain(file);
    const page = await context.newPage();
    const problems = watchPageProblems(page, []);
    page.setDefaultTimeout(60_000);
    await page.setViewportSize(SIZES[0]);
    await page.goto(`${server.url}${file}${query}`);
    await page.waitForFunction(() => window.vesselHydro?.ready === true, undefined, { timeout: 60_000 });
    return { page, problems };
  }

  for (const [file, { query, time }] of Object.entries(PAGES)) {
    it(`${file}: every axis has numbered ticks and a whole unit label; every left panel scrolls into view; GUI boxes whole`, async () => {
      const { page, problems } = await open(file, query);
      await page.waitForFunction((t) => window.vesselHydro!.time() > t, time, { timeout: 60_000 });
      if (file === 'twin.html') await page.waitForSelector('.uplot[data-axes]', { timeout: 60_000 });
      for (const size of SIZES) {
        const where = `${file} at ${size.width}×${size.height}`;
        await page.setViewportSize(size);
        await page.evaluate(() => new Promise((ok) => requestAnimationFrame(() => requestAnimationFrame(ok))));
        checkCharts(await measureCharts(page), where);
        await checkColumnReachable(page, where);
        await checkGui(page, where);
        if (SHOTS) writeFileSync(resolve(shotsDir, `readable-${file.replace(/\.html$/, '')}-${size.width}.png`), await page.screenshot());
      }
      const text = await page.evaluate(() => document.body.innerText);
      expect(text, `${file}: a doubled word in a label`).not.toMatch(/\bfender fender\b|\bline line\b|\bhawser hawser\b/);
      if (file === 'rao-explorer.html') {
        // Dashed curves (side by side without Cᴱ) get a dashed legend line, solid ones a solid line.
        const styles = await page.evaluate(() => [...document.querySelectorAll<HTMLElement>('.uplot .u-legend .u-marker')].map((m) => getComputedStyle(m).borderBottomStyle));
        expect(styles).toContain('dashed');
        expect(styles).toContain('solid');
      }
      if (file === 'moored-barge.html') {
        // Curves that lie on another one say so in the legend; the others are told apart by the data.
        const { legend, values } = await page.evaluate(() => ({
          legend: [...document.querySelectorAll('.uplot .u-legend .u-label')].map((l) => l.textContent ?? ''),
          values: window.vesselHydro!.series!().values,
        }));
        const names = Object.keys(values);
        for (let k = 1; k < names.length; k++) {
          const same = names.slice(0, k).find((n) => {
            const a = values[n]!, b = values[names[k]!]!;
            const scale = Math.max(...a.map(Math.abs), ...b.map(Math.abs));
            return a.every((v, i) => Math.abs(v - b[i]!) <= 1e-3 * scale);
          });
          const row = legend.find((l) => l.startsWith(`${names[k]} [`))!;
          if (same) expect(row, `legend of ${names[k]}`).toContain(`= ${same} (same curve)`);
          else expect(row).not.toContain('same curve');
        }
      }
      expect(problems, `${file}: console errors or failed requests`).toEqual([]);
      await page.close();
    }, 240_000);
  }

  it('hull-to-motions.html: the numerical-zero roll RAO of a barge in head seas is drawn as zero and says so; pitch is drawn as computed; axes readable', async () => {
    const { page, problems } = await open('hull-to-motions.html', '?hull=barge&panelSize=2&periodMin=4&periodMax=14&periodCount=6&headings=180&dof=roll');
    type Charts = { raoAmplitude: number[]; excitation: number[]; raoZero: boolean; excitationZero: boolean };
    await page.evaluate(() => (window.vesselHydro as unknown as { solve(): Promise<unknown> }).solve());
    await page.waitForFunction(() => (window.vesselHydro as unknown as { charts(): unknown }).charts() !== null);
    const computed = (await page.evaluate(() => (window.vesselHydro as unknown as { charts(): Charts }).charts()))!;
    const drawn = async (testid: string): Promise<SeriesReport[]> =>
      page.locator(`[data-testid="${testid}"] .uplot`).evaluate((u) => JSON.parse((u as HTMLElement).dataset.series ?? '[]') as SeriesReport[]);
    // Roll of a port–starboard symmetric hull in head seas: the solver's values are round-off, far below pitch.
    expect(computed.raoZero).toBe(true);
    expect(Math.max(...computed.raoAmplitude.map(Math.abs))).toBeLessThan(1e-4);
    const roll = await drawn('chart-rao-amplitude');
    expect(roll[0]!.label).toMatch(/≈ 0/);
    expect(roll[0]!.count).toBe(6);
    expect(roll[0]!.maxAbs).toBe(0);
    const rollExcitation = await drawn('chart-excitation');
    expect(computed.excitationZero).toBe(true);
    expect(rollExcitation[0]!.maxAbs).toBe(0);
    for (const size of SIZES) {
      await page.setViewportSize(size);
      await page.evaluate(() => new Promise((ok) => requestAnimationFrame(() => requestAnimationFrame(ok))));
      checkCharts(await measureCharts(page), `hull-to-motions (roll) at ${size.width}×${size.height}`);
      await checkColumnReachable(page, `hull-to-motions at ${size.width}×${size.height}`);
      if (SHOTS) writeFileSync(resolve(shotsDir, `readable-hull-to-motions-roll-${size.width}.png`), await page.screenshot());
    }
    // Pitch in the same solve is a real response: drawn as computed, no zero note.
    await page.evaluate(() => window.vesselHydro!.setParams({ dof: 'pitch' }));
    const pitchComputed = (await page.evaluate(() => (window.vesselHydro as unknown as { charts(): Charts }).charts()))!;
    const pitch = await drawn('chart-rao-amplitude');
    expect(pitchComputed.raoZero).toBe(false);
    expect(pitch[0]!.label).not.toMatch(/≈ 0/);
    expect(pitch[0]!.maxAbs).toBeCloseTo(Math.max(...pitchComputed.raoAmplitude), 9);
    expect(pitch[0]!.maxAbs).toBeGreaterThan(0.1); // deg/m
    checkCharts(await measureCharts(page), 'hull-to-motions (pitch) at 1400×900');
    if (SHOTS) writeFileSync(resolve(shotsDir, 'readable-hull-to-motions-pitch-1400.png'), await page.screenshot());
    expect(problems).toEqual([]);
    await page.close();
  }, 240_000);
});
