// Browser acceptance tests of the BEM pages (issue 9; seed paper Sect. 5.6–5.8): the RAO explorer, the FPSO in
// regular waves and the side-by-side offloading page, served from dist-site/ under the site's CSP. References
// are computed here in Node from the data/ files (the `.4` RAO at 10 s interpolated by hand, linearly in ω on
// (Re, Im), from the two neighbouring BEM periods). Screenshots go to test-results/screenshots/bem-*.png.
import { describe, it, expect, beforeAll, afterAll } from 'vitest';
import { mkdirSync, readFileSync, writeFileSync } from 'node:fs';
import { resolve } from 'node:path';
import type { BrowserContext, Page } from 'playwright-core';
import { findChromium, launchChromium, INSTALL_HINT, builtSite, watchPageProblems } from './browser.js';
import { serveStatic, SITE_CSP, type StaticServer } from './server.js';
import { pixelStats } from './images.js';

const root = resolve(import.meta.dirname, '../..');
const shotsDir = resolve(root, 'test-results/screenshots');
const browser = findChromium();

/** One row of the verification table of the pages (plotted units). */
interface AmplitudeRow {
  dof: string;
  rao: number;
  expected: number;
  measured: number;
}
type Hook = NonNullable<Window['vesselHydro']> & {
  amplitudes?: () => AmplitudeRow[];
  curves?: () => { label: string; moored: boolean; curves: Record<string, { periods: number[]; amplitude: number[] }> }[];
  model?: () => { description: string; dofCount: number; moored: boolean; hawsers: boolean };
  sceneCounts?: () => { bodies: number; lines: number; hawsers: number };
  lines?: () => { mooring: { fairlead: number[] }[]; hawsers: { a: number[]; b: number[] }[] };
};

/** Rows of a WAMIT `.4` file: period, heading [deg], DOF (1-based), Re, Im. */
function read4(text: string): { period: number; heading: number; dof: number; re: number; im: number }[] {
  return text
    .split('\n')
    .map((l) => l.trim().split(/\s+/).map(Number))
    .filter((v) => v.length === 7 && v.every(Number.isFinite))
    .map((v) => ({ period: v[0]!, heading: v[1]!, dof: v[2]!, re: v[5]!, im: v[6]! }));
}

/** |ξ| of a .4 file at `period` and `headingDeg` (on file), linear in ω on (Re, Im) between neighbouring periods. */
function rao4At(text: string, period: number, headingDeg: number, dof: number): number {
  const rows = read4(text).filter((r) => Math.abs(r.heading - headingDeg) < 1e-6 && r.dof === dof).sort((a, b) => a.period - b.period);
  const above = rows.findIndex((r) => r.period >= period);
  const hi = rows[above]!;
  if (Math.abs(hi.period - period) < 1e-9) return Math.hypot(hi.re, hi.im);
  const lo = rows[above - 1]!;
  const w = (2 * Math.PI) / period;
  const wLo = (2 * Math.PI) / lo.period;
  const wHi = (2 * Math.PI) / hi.period;
  const t = (w - wLo) / (wHi - wLo);
  return Math.hypot(lo.re + t * (hi.re - lo.re), lo.im + t * (hi.im - lo.im));
}

describe('BEM pages in Chromium', () => {
  let server: StaticServer;
  let context: BrowserContext;
  let closeBrowser: () => Promise<void>;

  beforeAll(async () => {
    if (!browser) throw new Error(INSTALL_HINT); // a missing browser fails the run, never skips it
    const site = builtSite();
    server = await serveStatic(site, { csp: SITE_CSP });
    ({ context, close: closeBrowser } = await launchChromium(browser.path));
    mkdirSync(shotsDir, { recursive: true });
  });

  afterAll(async () => {
    await closeBrowser?.();
    await server?.close();
  });

  async function open(file: string, query = ''): Promise<{ page: Page; problems: string[] }> {
    const page = await context.newPage();
    const problems: string[] = [];
    watchPageProblems(page, problems);
    await page.goto(`${server.url}${file}${query}`);
    await page.waitForFunction(() => window.vesselHydro?.ready === true, undefined, { timeout: 60_000 });
    return { page, problems };
  }

  const hook = (page: Page): Promise<void> => page.waitForFunction(() => window.vesselHydro !== undefined).then(() => undefined);

  /** Waits until simulation time passes `t` [s]. */
  const until = (page: Page, t: number): Promise<unknown> => page.waitForFunction((t) => window.vesselHydro!.time() > t, t, { timeout: 120_000 });

  /** Half the peak-to-peak of plotted curve `label` over plotted times in [t0, t1]. */
  const plottedAmplitude = (page: Page, label: string, t0: number, t1: number): Promise<number> =>
    page.evaluate(({ label, t0, t1 }) => {
      const s = window.vesselHydro!.series!();
      const v = s.values[label];
      if (!v) throw new Error(`no curve ${label}: ${Object.keys(s.values).join(', ')}`);
      const picked = v.filter((_, i) => s.time[i]! >= t0 && s.time[i]! <= t1);
      if (picked.length < 20) throw new Error(`only ${picked.length} samples of ${label} in [${t0}, ${t1}]`);
      return (Math.max(...picked) - Math.min(...picked)) / 2;
    }, { label, t0, t1 });

  it('fpso.html: the plotted heave at 150°, 10 s, 1 m equals the .4 RAO within 1 %, and the page shows RAO × A next to it', async () => {
    const { page, problems } = await open('fpso.html', '?timeScale=8');
    await hook(page);
    await page.evaluate(() => window.vesselHydro!.setParams({ waveHeadingDeg: 150, wavePeriod: 10, waveAmplitude: 1 }));
    const t0 = await page.evaluate(() => window.vesselHydro!.time());
    await until(page, t0 + 22);
    const reference = rao4At(readFileSync(resolve(root, 'data/fpso/fpso.4'), 'utf8'), 10, 150, 3);
    const plotted = await plottedAmplitude(page, 'heave', t0 + 1, t0 + 21);
    expect(Math.abs(plotted / reference - 1), `plotted ${plotted} m vs .4 RAO ${reference} m/m`).toBeLessThan(0.01);
    const rows = await page.evaluate(() => (window.vesselHydro as unknown as { amplitudes(): AmplitudeRow[] }).amplitudes());
    const heave = rows.find((r) => r.dof === 'heave')!;
    expect(Math.abs(heave.expected / reference - 1)).toBeLessThan(0.01);
    expect(Math.abs(heave.measured / heave.expected - 1)).toBeLessThan(0.01);
    const cell = await page.locator('[data-testid="amp-heave-expected"]').textContent();
    expect(Number(cell)).toBeCloseTo(heave.expected, 3);
    const canvas = await page.locator('canvas').first().screenshot();
    expect((await pixelStats(context, canvas)).foregroundFraction).toBeGreaterThan(0.05);
    writeFileSync(resolve(shotsDir, 'bem-fpso.png'), await page.screenshot());
    expect(problems).toEqual([]);
    await page.close();
  }, 240_000);

  it('fpso.html: a good .4 upload changes the motions; a corrupted one names the line and keeps the data', async () => {
    const { page, problems } = await open('fpso.html', '?timeScale=8&wavePeriod=10&waveHeadingDeg=150');
    const input = page.locator('[data-testid="bem-upload"]');
    const message = page.locator('[data-testid="bem-upload-message"]');
    const heaveRao = (): Promise<number> => page.evaluate(() => (window.vesselHydro as unknown as { amplitudes(): AmplitudeRow[] }).amplitudes().find((r) => r.dof === 'heave')!.rao);
    const before = await heaveRao();
    // A valid .4 in which every heave RAO is doubled (Re, Im and |ξ| columns).
    const text = readFileSync(resolve(root, 'data/fpso/fpso.4'), 'utf8');
    const doubled = text
      .split('\n')
      .map((line) => {
        const v = line.trim().split(/\s+/);
        if (v.length !== 7 || v[2] !== '3') return line;
        return [v[0], v[1], v[2], (2 * Number(v[3])).toExponential(6), v[4], (2 * Number(v[5])).toExponential(6), (2 * Number(v[6])).toExponential(6)].join('  ');
      })
      .join('\n');
    await input.setInputFiles({ name: 'doubled.4', mimeType: 'text/plain', buffer: Buffer.from(doubled) });
    await page.waitForFunction(() => document.querySelector('[data-testid="bem-upload-message"]')?.classList.contains('vh-ok'));
    expect(await message.textContent()).toMatch(/^doubled\.4: 1 body, 6 DOFs, 30 periods \(4\.00–30\.00 s\), 25 headings/);
    expect((await heaveRao()) / before).toBeCloseTo(2, 6);
    const t0 = await page.evaluate(() => window.vesselHydro!.time());
    await until(page, t0 + 14);
    const plotted = await plottedAmplitude(page, 'heave', t0 + 1, t0 + 13);
    expect(plotted / before).toBeCloseTo(2, 1);
    // A corrupted file: one number replaced by text on line 120.
    const lines = text.split('\n');
    lines[119] = lines[119]!.replace(/\S+$/, '4.1O2E-03');
    await input.setInputFiles({ name: 'corrupt.4', mimeType: 'text/plain', buffer: Buffer.from(lines.join('\n')) });
    await page.waitForFunction(() => document.querySelector('[data-testid="bem-upload-message"]')?.classList.contains('vh-error'));
    expect(await message.textContent()).toMatch(/^corrupt\.4, line 120: column 7 .* is '4\.1O2E-03', not a finite number/);
    expect((await heaveRao()) / before).toBeCloseTo(2, 6); // the previous (uploaded) data keeps running
    await input.setInputFiles({ name: 'hull.gdf', mimeType: 'text/plain', buffer: Buffer.from('x') });
    await page.waitForFunction(() => /unknown file type|not an accepted file type/.test(document.querySelector('[data-testid="bem-upload-message"]')?.textContent ?? ''));
    writeFileSync(resolve(shotsDir, 'bem-fpso-upload.png'), await page.screenshot());
    expect(problems).toEqual([]);
    await page.close();
  }, 240_000);

  it('fpso.html: truncated, mismatched and other-body WAMIT uploads are refused naming what is missing; a 0°-only .4 at 150° is warned', async () => {
    const { page, problems } = await open('fpso.html', '?wavePeriod=10&waveHeadingDeg=150');
    const input = page.locator('[data-testid="bem-upload"]');
    const message = page.locator('[data-testid="bem-upload-message"]');
    const data = (name: string, ext: string): string => readFileSync(resolve(root, `data/${name}/${name}.${ext}`), 'utf8');
    const rows3 = data('fpso', '3').split('\n').filter((l) => l.trim() !== '');
    const upload = async (files: [string, string][]): Promise<string> => {
      await page.evaluate(() => document.querySelector('[data-testid="bem-upload-message"]')?.classList.remove('vh-error', 'vh-ok'));
      await input.setInputFiles(files.map(([name, text]) => ({ name, mimeType: 'text/plain', buffer: Buffer.from(text) })));
      await page.waitForFunction(() => /vh-(error|ok)/.test(document.querySelector('[data-testid="bem-upload-message"]')?.className ?? ''));
      return (await message.getAttribute('class'))!.includes('vh-error') ? `error: ${await message.textContent()}` : `ok: ${await message.textContent()}`;
    };
    const run = (three: string, name = 'fpso'): [string, string][] => [[`${name}.1`, data(name, '1')], [`${name}.3`, three], [`${name}.hst`, data(name, 'hst')]];
    // A .3 cut at a row boundary in its third period, and a 10-period .3 with the 30-period .1.
    expect(await upload(run(rows3.slice(0, 308).join('\n')))).toMatch(/^error: fpso\.3: 24 of 75 \(period, heading\) pairs lack rows .*period 5\.793103 s, heading 15°: no rows for I = 3, 4, 5, 6/);
    await page.screenshot({ path: resolve(shotsDir, 'bem-fpso-truncated.png') });
    expect(await upload(run(rows3.slice(0, 1500).join('\n')))).toMatch(/^error: fpso\.3: fpso\.3 has 10 periods and fpso\.1 has 30: no rows for period\(s\) 12\.96552, 13\.86207, .* and 14 more s of fpso\.1/);
    // The Suezmax's coefficients without a mass file: not run with the FPSO's mass.
    expect(await upload(run(data('suezmax', '3'), 'suezmax'))).toMatch(/^error: suezmax\.hst: these coefficients are of another body than fpso\.json \(C33 /);
    expect(await page.evaluate(() => (window.vesselHydro as unknown as { geometry(): string }).geometry())).toBe('case'); // still the bundled data
    // A .4 with the 0° heading only, shown at 150°: accepted, with a loud heading warning and a stand-in hull.
    const only0 = data('fpso', '4').split('\n').filter((l) => { const v = l.trim().split(/\s+/); return v.length !== 7 || Number(v[1]) === 0; }).join('\n');
    expect(await upload([['zero.4', only0]])).toMatch(/^ok: zero\.4: 1 body, 6 DOFs, 30 periods \(4\.00–30\.00 s\), 1 headings \(0°\)/);
    const warnings = await page.evaluate(() => (window.vesselHydro as unknown as { dataWarnings(): string[] }).dataWarnings());
    expect(warnings[0]).toBe('RAO table: the table has a single heading 0.0°, so its RAO is used for the requested 150.0°. Run the BEM code for that heading.');
    expect(warnings[1]).toMatch(/^Geometry: the uploaded files carry none/);
    expect(await page.locator('.vh-status', { hasText: 'single heading' }).textContent()).toMatch(/^⚠ RAO table: the table has a single heading 0\.0°/);
    await page.evaluate(() => window.vesselHydro!.setParams({ waveHeadingDeg: 0 }));
    expect(await page.evaluate(() => (window.vesselHydro as unknown as { dataWarnings(): string[] }).dataWarnings())).toEqual([warnings[1]]);
    for (const [w, h] of [[1400, 900], [1280, 800]] as const) {
      await page.setViewportSize({ width: w, height: h });
      await page.evaluate(() => window.vesselHydro!.setParams({ waveHeadingDeg: 150 }));
      await page.screenshot({ path: resolve(shotsDir, `bem-fpso-warnings-${w}x${h}.png`) });
    }
    expect(problems).toEqual([]);
    await page.close();
  }, 180_000);

  it('rao-explorer.html: toggling mooring changes the roll RAO curve; a mooring slider updates it', async () => {
    const { page, problems } = await open('rao-explorer.html');
    const roll = (label: string): Promise<number[]> =>
      page.evaluate((label) => {
        const c = (window.vesselHydro as unknown as { curves(): { label: string; curves: Record<string, { amplitude: number[] }> }[] }).curves();
        const s = c.find((x) => x.label === label);
        if (!s) throw new Error(`no series ${label}: ${c.map((x) => x.label).join(', ')}`);
        return s.curves.roll!.amplitude;
      }, label);
    await page.evaluate(() => window.vesselHydro!.setParams({ mooring: false, vessel: 'FPSO' }));
    const free = await roll('side by side 150°');
    await page.evaluate(() => window.vesselHydro!.setParams({ mooring: true }));
    const moored = await roll('side by side 150°, with Cᴱ');
    expect(moored).toHaveLength(free.length);
    const change = Math.max(...moored.map((m, i) => Math.abs(m - free[i]!) / Math.max(...free)));
    expect(change, 'largest change of the roll RAO relative to its peak').toBeGreaterThan(0.05);
    await page.evaluate(() => window.vesselHydro!.setParams({ lineCount: 32, pretensionKN: 3000 }));
    const stiffer = await roll('side by side 150°, with Cᴱ');
    expect(stiffer.some((v, i) => Math.abs(v - moored[i]!) > 1e-6 * Math.max(...moored))).toBe(true);
    await page.evaluate(() => window.vesselHydro!.setParams({ lineCount: 16, pretensionKN: 1500, waveAmplitude: 1, timeScale: 4 }));
    // The preview in a regular wave is linear: twice the wave amplitude, twice the plotted heave.
    let t = await page.evaluate(() => window.vesselHydro!.time());
    await until(page, t + 12);
    const one = await plottedAmplitude(page, 'heave', t + 1, t + 11);
    await page.evaluate(() => window.vesselHydro!.setParams({ waveAmplitude: 2 }));
    t = await page.evaluate(() => window.vesselHydro!.time());
    await until(page, t + 12);
    expect((await plottedAmplitude(page, 'heave', t + 1, t + 11)) / one).toBeCloseTo(2, 1);
    writeFileSync(resolve(shotsDir, 'bem-rao-explorer.png'), await page.screenshot());
    expect(problems).toEqual([]);
    await page.close();
  }, 120_000);

  it('side-by-side.html: the Suezmax toggle adds a second hull and its plots; lines and hawsers follow the fairleads', async () => {
    const { page, problems } = await open('side-by-side.html', '?timeScale=4');
    const h = (): Promise<{ bodies: number; names: string[]; dof: number; curves: string[]; scene: { bodies: number; lines: number; hawsers: number }; hidden: boolean }> =>
      page.evaluate(() => {
        const v = window.vesselHydro as unknown as Hook;
        return {
          bodies: v.bodies().length,
          names: v.bodies().map((b) => b.name),
          dof: v.model!().dofCount,
          curves: Object.keys(v.series!().values),
          scene: v.sceneCounts!(),
          hidden: document.querySelector('[data-testid="plot-suezmax"]')!.classList.contains('bem-hidden'),
        };
      });
    await page.evaluate(() => window.vesselHydro!.setParams({ suezmaxPresent: false }));
    const alone = await h();
    expect(alone).toMatchObject({ bodies: 1, names: ['FPSO'], dof: 6, hidden: true, scene: { bodies: 1, lines: 16, hawsers: 0 } });
    expect(alone.curves.some((c) => c.startsWith('Suezmax'))).toBe(false);
    await page.evaluate(() => window.vesselHydro!.setParams({ suezmaxPresent: true }));
    await until(page, (await page.evaluate(() => window.vesselHydro!.time())) + 2);
    const both = await h();
    expect(both).toMatchObject({ bodies: 2, names: ['FPSO', 'Suezmax'], dof: 12, hidden: false, scene: { bodies: 2, lines: 16, hawsers: 4 } });
    expect(both.curves).toEqual(expect.arrayContaining(['FPSO heave', 'Suezmax heave', 'Suezmax roll', 'hawser fwd breast', 'line bow port']));
    // The drawn fairlead of line 1 and hawser ends sit on the moving hulls: r + R·f at the same instant.
    const geometry = await page.evaluate(() => {
      const v = window.vesselHydro as unknown as Hook;
      return { poses: v.bodies().map((b) => b.pose), lines: v.lines!() };
    });
    const place = (pose: number[], f: number[]): number[] => {
      const [x, y, z, r, p, w] = pose as [number, number, number, number, number, number];
      const [cr, sr, cp, sp, cw, sw] = [Math.cos(r), Math.sin(r), Math.cos(p), Math.sin(p), Math.cos(w), Math.sin(w)];
      const R = [
        [cw * cp, -sw * cr + cw * sp * sr, sw * sr + cw * cr * sp],
        [sw * cp, cw * cr + sr * sp * sw, -cw * sr + sp * sw * cr],
        [-sp, cp * sr, cp * cr],
      ];
      return [x + R[0]![0]! * f[0]! + R[0]![1]! * f[1]! + R[0]![2]! * f[2]!, y + R[1]![0]! * f[0]! + R[1]![1]! * f[1]! + R[1]![2]! * f[2]!, z + R[2]![0]! * f[0]! + R[2]![1]! * f[1]! + R[2]![2]! * f[2]!];
    };
    const fairlead = place(geometry.poses[0]!, [316.5 / 2 - 20, 28, -8]);
    geometry.lines.mooring[0]!.fairlead.forEach((v, k) => expect(v).toBeCloseTo(fairlead[k]!, 6));
    const hawserA = place(geometry.poses[0]!, [110, -26, 13]);
    const hawserB = place(geometry.poses[1]!, [110, -38 + 56, 1.6]);
    geometry.lines.hawsers[0]!.a.forEach((v, k) => expect(v).toBeCloseTo(hawserA[k]!, 6));
    geometry.lines.hawsers[0]!.b.forEach((v, k) => expect(v).toBeCloseTo(hawserB[k]!, 6));
    // Linear model: twice the wave amplitude gives twice the plotted FPSO heave.
    let t = await page.evaluate(() => window.vesselHydro!.time());
    await until(page, t + 11);
    const one = await plottedAmplitude(page, 'FPSO heave', t + 0.5, t + 10.5);
    await page.evaluate(() => window.vesselHydro!.setParams({ waveAmplitude: 2 }));
    t = await page.evaluate(() => window.vesselHydro!.time());
    await until(page, t + 11);
    expect((await plottedAmplitude(page, 'FPSO heave', t + 0.5, t + 10.5)) / one).toBeCloseTo(2, 1);
    await page.evaluate(() => window.vesselHydro!.setParams({ waveAmplitude: 1 }));
    // Mooring off: 12 DOF without the mooring block, no lines drawn.
    await page.evaluate(() => window.vesselHydro!.setParams({ fpsoMoored: false }));
    expect(await page.evaluate(() => (window.vesselHydro as unknown as Hook).model!())).toMatchObject({ dofCount: 12, moored: false, hawsers: true });
    await page.evaluate(() => window.vesselHydro!.setParams({ fpsoMoored: true }));
    await until(page, (await page.evaluate(() => window.vesselHydro!.time())) + 2);
    writeFileSync(resolve(shotsDir, 'bem-side-by-side.png'), await page.screenshot());
    await page.evaluate(() => window.vesselHydro!.setParams({ view: 'mooring spread' }));
    await until(page, (await page.evaluate(() => window.vesselHydro!.time())) + 1);
    writeFileSync(resolve(shotsDir, 'bem-side-by-side-mooring.png'), await page.screenshot());
    expect(problems).toEqual([]);
    await page.close();
  }, 180_000);

  it('side-by-side.html: a 12-DOF .4 upload is animated; a corrupted one names the line and keeps the model', async () => {
    const { page, problems } = await open('side-by-side.html', '?timeScale=4');
    const input = page.locator('[data-testid="bem-upload"]');
    const message = page.locator('[data-testid="bem-upload-message"]');
    const text = readFileSync(resolve(root, 'data/side-by-side/side-by-side.4'), 'utf8');
    const lines = text.split('\n');
    lines[56] = lines[56]!.split(/\s+/).filter(Boolean).slice(0, 5).join('  ');
    await input.setInputFiles({ name: 'sbs-bad.4', mimeType: 'text/plain', buffer: Buffer.from(lines.join('\n')) });
    await page.waitForFunction(() => document.querySelector('[data-testid="bem-upload-message"]')?.classList.contains('vh-error'));
    expect(await message.textContent()).toMatch(/^sbs-bad\.4, line 57: found 5 columns, expected 7/);
    expect(await page.evaluate(() => (window.vesselHydro as unknown as Hook).model!().description)).toMatch(/^FPSO \+ Suezmax \(12 DOF\), FPSO moored/);
    await input.setInputFiles({ name: 'side-by-side.4', mimeType: 'text/plain', buffer: Buffer.from(text) });
    await page.waitForFunction(() => document.querySelector('[data-testid="bem-upload-message"]')?.classList.contains('vh-ok'));
    expect(await message.textContent()).toMatch(/^side-by-side\.4: 2 bodies, 12 DOFs, 27 periods \(4\.00–30\.00 s\), 3 headings \(150, 180, 210°\)/);
    expect(await page.evaluate(() => (window.vesselHydro as unknown as Hook).model!())).toMatchObject({ dofCount: 12, moored: false, hawsers: false });
    expect(await page.evaluate(() => window.vesselHydro!.bodies().length)).toBe(2);
    expect(problems).toEqual([]);
    await page.close();
  }, 180_000);
});
