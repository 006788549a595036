// Browser test of examples/twin.html (issue 16): the bundled recording loads at start and gives a sea-state
// estimate; the REAL replay script (tools/twin-replay.mjs, a child process on a free port, ×20) drives the page
// over a WebSocket and every sample arrives once, in order, at the requested rate (arrival times against sample
// times); a bad CSV upload, a bad JSON line and a dropped socket each give a clear message while the twin keeps its
// last good state. Screenshots go to test-results/screenshots/.
import { describe, it, expect, beforeAll, afterAll } from 'vitest';
import { spawn, type ChildProcess } from 'node:child_process';
import { mkdirSync, mkdtempSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join, resolve } from 'node:path';
import type { BrowserContext, Page } from 'playwright-core';
import { WebSocketServer } from 'ws';
import { findChromium, launchChromium, INSTALL_HINT, builtSite, watchPageProblems } from './browser.js';
import { downloaded } from './downloads.js';
import { serveStatic, SITE_CSP, type StaticServer } from './server.js';
import { pixelStats, thumbnail } from './images.js';
import type {} from '../../examples/shared/hook.js';

const root = resolve(import.meta.dirname, '../..');
const shotsDir = resolve(root, 'test-results/screenshots');
const browser = findChromium();
const SPEED = 20;

/** The page's hook extension (examples/twin.ts). */
interface TwinHook {
  twin: {
    mode(): 'file' | 'stream';
    label(): string;
    state(): string;
    connect(url: string): void;
    disconnect(): void;
    arrivals(): { t: number; wall: number }[];
    counts(): { messages: number; samples: number; dropped: number; gaps: number; missing: number };
    recordLength(): number;
    span(): { start: number; end: number };
    messages(): { level: string; text: string }[];
    estimate(): { hs: number; tp: number; heading: number; gamma: number; from: number; to: number } | null;
    comparison(): { channel: string; measuredRms: number; modelRms: number; ratio: number }[];
    alarms(): { level: string; text: string }[];
  };
}

/** Starts tools/twin-replay.mjs on a free port; resolves with its URL once it listens. */
function startReplay(args: string[], children: ChildProcess[]): Promise<string> {
  const child = spawn(process.execPath, [resolve(root, 'tools/twin-replay.mjs'), ...args, '--port', '0'], { stdio: ['ignore', 'pipe', 'pipe'] });
  children.push(child);
  let output = '';
  return new Promise((ok, fail) => {
    child.stdout!.on('data', (d: Buffer) => {
      output += d.toString();
      const m = /listening on (ws:\/\/[\d.]+:\d+)/.exec(output);
      if (m) ok(m[1]!);
    });
    child.stderr!.on('data', (d: Buffer) => (output += d.toString()));
    child.on('exit', (code) => fail(new Error(`twin-replay exited with ${code}: ${output}`)));
  });
}

describe('twin.html in Chromium', () => {
  let server: StaticServer;
  let context: BrowserContext;
  let closeBrowser: () => Promise<void>;
  let page: Page;
  const problems: string[] = [];
  const children: ChildProcess[] = [];
  const dir = mkdtempSync(join(tmpdir(), 'vessel-hydro-twin-e2e-'));
  // The first 2 minutes of the bundled recording: 481 samples at 4 Hz, 6 s at ×20.
  const lines = readFileSync(resolve(root, 'data/twin/psv-recording.csv'), 'utf8').split('\n').filter((l) => l !== '' && !l.startsWith('#'));
  const shortFile = join(dir, 'short.csv');
  writeFileSync(shortFile, `${lines.slice(0, 482).join('\n')}\n`);
  const sampleTimes = lines.slice(1, 482).map((l) => Number(l.split(',')[0]));

  beforeAll(async () => {
    if (!browser) throw new Error(INSTALL_HINT); // a missing browser fails the run, never skips it
    const site = builtSite();
    // The site's CSP plus the one thing a twin needs: connecting to the ship's WebSocket (a deployment allows its own
    // source; without it the browser refuses the connection and the page says so).
    server = await serveStatic(site, { csp: `${SITE_CSP}; connect-src 'self' ws://127.0.0.1:*` });
    ({ context, close: closeBrowser } = await launchChromium(browser.path));
    mkdirSync(shotsDir, { recursive: true });
    page = await context.newPage();
    watchPageProblems(page, problems, { console: false });
    page.on('console', (m) => {
      // A refused WebSocket connection is logged by Chromium itself; anything else is a problem.
      if (m.type() === 'error' && !/WebSocket connection to .* failed/.test(m.text())) problems.push(`console error: ${m.text()}`);
    });
    await page.goto(`${server.url}twin.html`);
    try {
      await page.waitForFunction(() => window.vesselHydro?.ready === true, undefined, { timeout: 60_000 });
    } catch (e) {
      const shown = await page.locator('[data-testid="page-error"]').textContent().catch(() => '');
      throw new Error(`twin.html never became ready: ${[...problems, shown].join(' | ')}`, { cause: e });
    }
  });

  afterAll(async () => {
    for (const c of children) c.kill('SIGTERM');
    await page?.close();
    await closeBrowser?.();
    await server?.close();
    rmSync(dir, { recursive: true, force: true });
  });

  it('loads the bundled recording at once, estimates its sea state and draws both vessels', async () => {
    expect(await page.evaluate(() => [(window.vesselHydro as unknown as TwinHook).twin.mode(), (window.vesselHydro as unknown as TwinHook).twin.label(), (window.vesselHydro as unknown as TwinHook).twin.recordLength()])).toEqual(['file', 'psv-recording.csv', 6001]);
    // The estimate runs in a Web Worker (seconds of work): wait for it.
    await page.waitForFunction(() => (window.vesselHydro as unknown as TwinHook).twin.estimate() !== null, undefined, { timeout: 90_000 });
    await page.screenshot({ path: resolve(shotsDir, 'twin.png') });
    const estimate = await page.evaluate(() => (window.vesselHydro as unknown as TwinHook).twin.estimate());
    // The bundled sea (data/twin/README.md): Hs 2.5 m, Tp 9 s, heading 150°; a 10-minute window.
    expect(Math.abs(estimate!.hs / 2.5 - 1), JSON.stringify(estimate)).toBeLessThan(0.1);
    expect(Math.abs(estimate!.tp / 9 - 1), JSON.stringify(estimate)).toBeLessThan(0.1);
    const headingError = Math.abs(((estimate!.heading * 180) / Math.PI - 150 + 540) % 360 - 180);
    expect(headingError, JSON.stringify(estimate)).toBeLessThan(15);
    const shown = (await page.locator('[data-testid="twin-estimate"]').textContent())!;
    expect(shown).toMatch(/Hs\s+2\.\d+ ± /);
    // Tp with its standard error to two significant digits (not "9.0 ± 0.0 s"), the value to the same decimals.
    const tp = /Tp\s+(\d+\.?\d*) ± (\d+\.?\d*) s/.exec(shown);
    expect(tp, shown).not.toBeNull();
    expect(Number(tp![2]), shown).toBeGreaterThan(0);
    expect(tp![2]!.replace('.', '').replace(/^0+/, '').length, shown).toBe(2);
    expect(tp![1]!.split('.')[1]?.length ?? 0).toBe(tp![2]!.split('.')[1]?.length ?? 0);
    // The estimates download as JSON and CSV with the numbers of the hook (and of the panel).
    const json = JSON.parse(await downloaded(page, 'twin-estimates-json', 'twin-estimates-psv-recording.json')) as { source: string; estimates: { from: number; to: number; hs: number; tp: number; tpSigma: number }[] };
    expect(json.source).toBe('psv-recording.csv');
    expect(json.estimates.some((e) => e.hs === estimate!.hs && e.tp === estimate!.tp && e.from === estimate!.from && e.to === estimate!.to), JSON.stringify(json.estimates)).toBe(true);
    const csv = (await downloaded(page, 'twin-estimates-csv', 'twin-estimates-psv-recording.csv')).trimEnd().split('\n').map((l) => l.split(','));
    expect(csv[0]!.slice(0, 6)).toEqual(['from [s]', 'to [s]', 'Hs [m]', 'Hs sigma [m]', 'Tp [s]', 'Tp sigma [s]']);
    expect(csv[1]!.slice(0, 6).map(Number)).toEqual([json.estimates[0]!.from, json.estimates[0]!.to, json.estimates[0]!.hs, expect.any(Number), json.estimates[0]!.tp, json.estimates[0]!.tpSigma]);
    const bodies = await page.evaluate(() => window.vesselHydro!.bodies());
    expect(bodies.map((b) => b.name)).toEqual(['measured', 'model']);
    await page.waitForFunction(() => window.vesselHydro!.time() > 602);
    const canvas = await page.locator('canvas').first().screenshot();
    const stats = await pixelStats(context, canvas);
    expect(stats.foregroundFraction, JSON.stringify(stats)).toBeGreaterThan(0.05);
    const rows = await page.evaluate(() => (window.vesselHydro as unknown as TwinHook).twin.comparison());
    expect(rows.map((r) => r.channel)).toEqual(['heave', 'roll', 'pitch']);
    for (const r of rows) expect(r.ratio, JSON.stringify(r)).toBeGreaterThan(0.6);
    const shot = await page.screenshot({ path: resolve(shotsDir, 'twin-running.png') });
    if (process.env.UPDATE_SCREENSHOTS === '1') writeFileSync(resolve(root, 'examples/screenshots/twin.png'), await thumbnail(context, shot, 360));
    expect(problems).toEqual([]);
  }, 120_000);

  it('refuses a bad CSV upload with its file, line and reason, and keeps the recording and the estimate', async () => {
    const before = await page.evaluate(() => ({ label: (window.vesselHydro as unknown as TwinHook).twin.label(), length: (window.vesselHydro as unknown as TwinHook).twin.recordLength(), estimate: (window.vesselHydro as unknown as TwinHook).twin.estimate() }));
    const input = page.locator('[data-testid="twin-upload"]');
    const message = page.locator('[data-testid="twin-upload-message"]');
    await input.setInputFiles({ name: 'bad-units.csv', mimeType: 'text/csv', buffer: Buffer.from('time [s],psv.heave [m],psv.roll [grad]\n0,1,2\n') });
    await page.waitForFunction(() => document.querySelector('[data-testid="twin-upload-message"]')?.classList.contains('vh-error'));
    expect(await message.textContent()).toMatch(/^bad-units\.csv, line 1: column 3: channel 'psv\.roll' has the unknown unit 'grad'; use one of /);
    await input.setInputFiles({ name: 'short-row.csv', mimeType: 'text/csv', buffer: Buffer.from('time [s],psv.heave [m]\n0,1\n0.25\n0.5,1\n') });
    await page.waitForFunction(() => /short-row\.csv, line 3: found 1 cells, expected 2/.test(document.querySelector('[data-testid="twin-upload-message"]')?.textContent ?? ''));
    const after = await page.evaluate(() => ({ label: (window.vesselHydro as unknown as TwinHook).twin.label(), length: (window.vesselHydro as unknown as TwinHook).twin.recordLength(), estimate: (window.vesselHydro as unknown as TwinHook).twin.estimate() }));
    expect(after).toEqual(before);
    await page.screenshot({ path: resolve(shotsDir, 'twin-bad-csv.png') });
    // A file with a gap dropped on the page: accepted, the gap reported and the record split (never interpolated).
    const rows = ['time [s],psv.heave [m],psv.roll [deg]'];
    for (let i = 0; i < 20; i++) rows.push(`${0.5 * i},0.1,1`);
    for (let i = 0; i < 20; i++) rows.push(`${20 + 0.5 * i},0.2,2`);
    await page.evaluate((text) => {
      const data = new DataTransfer();
      data.items.add(new File([text], 'gap.csv', { type: 'text/csv' }));
      document.body.dispatchEvent(new DragEvent('drop', { dataTransfer: data, bubbles: true, cancelable: true }));
    }, rows.join('\n'));
    await page.waitForFunction(() => (window.vesselHydro as unknown as TwinHook).twin.label() === 'gap.csv');
    expect(await message.textContent()).toBe('gap.csv: 40 samples, 30 s at 2.00 Hz, 2 segments, 1 warnings.');
    const gap = await page.evaluate(() => (window.vesselHydro as unknown as TwinHook).twin.messages().map((m) => m.text));
    expect(gap).toContain('gap.csv, line 22: gap of 10.5 s after 9.5 s (line 21), 21.0 × the nominal step 0.5 s; the record is split into segments there, nothing is interpolated.');
    // An accepted file too short to estimate from: the previous file's estimate is gone, not shown as this one's.
    expect(await page.evaluate(() => (window.vesselHydro as unknown as TwinHook).twin.estimate())).toBeNull();
    await page.waitForFunction(() => /Waiting for 300 s of data \(have 30 s\)\.$/.test(document.querySelector('[data-testid="twin-estimate-status"]')?.textContent ?? ''));
    expect(await page.locator('[data-testid="twin-estimate"]').textContent()).toBe('Hs –\nTp –\nheading –');
    expect(problems).toEqual([]);
  }, 60_000);

  it('a recording with a dead sensor (roll all zero) is estimated from the other channels, and the page says which was left out (issue 24)', async () => {
    const text = readFileSync(resolve(root, 'data/twin/psv-recording.csv'), 'utf8').split('\n').filter((l) => l !== '' && !l.startsWith('#'));
    const dead = [text[0]!, ...text.slice(1).map((l) => { const c = l.split(','); c[2] = '0'; return c.join(','); })].join('\n');
    await page.locator('[data-testid="twin-upload"]').setInputFiles({ name: 'dead-roll.csv', mimeType: 'text/csv', buffer: Buffer.from(dead) });
    await page.waitForFunction(() => /Left out: channel roll is constant \(all zero\): a dead sensor/.test(document.querySelector('[data-testid="twin-estimate-status"]')?.textContent ?? ''), undefined, { timeout: 90_000 });
    const status = (await page.locator('[data-testid="twin-estimate-status"]').textContent())!;
    expect(status).toMatch(/heave \+ pitch/);
    const estimate = await page.evaluate(() => (window.vesselHydro as unknown as TwinHook).twin.estimate());
    expect(Number.isFinite(estimate!.hs) && estimate!.hs > 0).toBe(true);
  }, 120_000);

  it('reads a header without units (t,heave,roll,pitch) in the units chosen on the page, and again when they change', async () => {
    const bare = ['t,heave,roll,pitch', ...Array.from({ length: 40 }, (_, i) => `${0.5 * i},0.5,0.02,-0.01`)].join('\n');
    await page.locator('[data-testid="twin-upload"]').setInputFiles({ name: 'sensor.csv', mimeType: 'text/csv', buffer: Buffer.from(bare) });
    await page.waitForFunction(() => (window.vesselHydro as unknown as TwinHook).twin.label() === 'sensor.csv');
    expect(await page.locator('[data-testid="twin-upload-message"]').textContent()).toBe('sensor.csv: 40 samples, 20 s at 2.00 Hz, 1 segment, 4 warnings (4 columns without units read as time s, length m, angle deg).');
    const texts = await page.evaluate(() => (window.vesselHydro as unknown as TwinHook).twin.messages().map((m) => m.text));
    expect(texts).toContain("sensor.csv, line 1, column 9: 'roll' has no unit; read as vessel.roll [deg] (the units option).");
    const roll = (): Promise<number> => page.evaluate(() => window.vesselHydro!.bodies()[0]!.pose[3]!);
    await page.waitForFunction((want) => Math.abs(window.vesselHydro!.bodies()[0]!.pose[3]! - want) < 1e-12, (0.02 * Math.PI) / 180);
    await page.selectOption('[data-testid="twin-unit-angle"]', 'rad');
    await page.waitForFunction(() => Math.abs(window.vesselHydro!.bodies()[0]!.pose[3]! - 0.02) < 1e-12);
    expect(await roll()).toBeCloseTo(0.02, 12);
    expect(await page.locator('[data-testid="twin-upload-message"]').textContent()).toMatch(/read as time s, length m, angle rad\)\.$/);
    for (const [w, h] of [[1400, 900], [1280, 800]] as const) {
      await page.setViewportSize({ width: w, height: h });
      await page.screenshot({ path: resolve(shotsDir, `twin-units-${w}x${h}.png`) });
    }
    expect(problems).toEqual([]);
  }, 60_000);

  it('receives the real replay script: every sample once, in order, at ×20 of the sample times', async () => {
    const url = await startReplay([shortFile, '--speed', String(SPEED)], children);
    await page.fill('[data-testid="twin-url"]', url);
    await page.click('[data-testid="twin-connect"]');
    await page.waitForFunction((n) => (window.vesselHydro as unknown as TwinHook).twin.counts().samples >= n, sampleTimes.length, { timeout: 60_000 });
    const arrivals = await page.evaluate(() => (window.vesselHydro as unknown as TwinHook).twin.arrivals());
    expect(arrivals.map((a) => a.t)).toEqual(sampleTimes);
    expect(await page.evaluate(() => [(window.vesselHydro as unknown as TwinHook).twin.mode(), (window.vesselHydro as unknown as TwinHook).twin.counts().dropped, (window.vesselHydro as unknown as TwinHook).twin.counts().gaps])).toEqual(['stream', 0, 0]);
    // Arrival (page clock) against the time the sample is due, (t − t0)/20 after the first.
    const x = arrivals.map((a) => (a.t - arrivals[0]!.t) / SPEED);
    const y = arrivals.map((a) => (a.wall - arrivals[0]!.wall) / 1000);
    const n = x.length;
    const offset = y.map((v, i) => v - x[i]!);
    const median = (v: number[]): number => [...v].sort((a, b) => a - b)[v.length >> 1]!;
    // Rate: the median offset of the last tenth of the samples against that of the first tenth, over the 6 s
    // the transfer lasts (robust to a stall in between, which delays a few samples and is then caught up).
    const tenth = Math.floor(n / 10);
    const drift = median(offset.slice(n - tenth)) - median(offset.slice(0, tenth));
    const rateError = drift / x[n - 1]!;
    // Lateness of each sample after its due time, the earliest one (smallest transport delay) taken as on time.
    const earliest = Math.min(...offset);
    const sorted = offset.map((v) => v - earliest).sort((a, b) => a - b);
    const summary = `rate error ${(100 * rateError).toFixed(2)} %, lateness median ${sorted[n >> 1]!.toFixed(3)} s, 90 % ${sorted[Math.floor(0.9 * n)]!.toFixed(3)} s, max ${sorted[n - 1]!.toFixed(3)} s; first sample ${(offset[0]! - earliest).toFixed(3)} s late`;
    // The page receives 20 s of samples per wall second (within 3 %) …
    expect(Math.abs(rateError), summary).toBeLessThan(0.03);
    // … each close to its due time: arrivals are stamped in the worker that holds the socket (stream.worker.ts),
    // so a slow frame of the software-rendered page does not batch them. The tail allows for a stall of the
    // machine (the replay script and the browser share two cores with other work): up to 1.5 s, for few samples.
    expect(sorted[n >> 1]!, summary).toBeLessThan(0.1);
    expect(sorted[Math.floor(0.9 * n)]!, summary).toBeLessThan(0.3);
    expect(sorted[n - 1]!, summary).toBeLessThan(1.5);
    // The page follows the stream: its time is the last sample's.
    await page.waitForFunction((t) => Math.abs(window.vesselHydro!.time() - t) < 0.06, sampleTimes.at(-1)!);
    await page.screenshot({ path: resolve(shotsDir, 'twin-stream.png') });
    expect(problems).toEqual([]);
  }, 120_000);

  it('reports a bad JSON line and a dropped socket, and keeps the last good state', async () => {
    // A source that sends a header, 10 samples, a broken line, 10 more, then drops the connection.
    const wss = new WebSocketServer({ host: '127.0.0.1', port: 0 });
    await new Promise<void>((ok) => wss.once('listening', () => ok()));
    const port = (wss.address() as { port: number }).port;
    wss.on('connection', (socket) => {
      socket.send(JSON.stringify({ type: 'header', channels: ['time [s]', 'psv.heave [m]', 'psv.roll [deg]', 'psv.pitch [deg]'], nominalStep: 0.25 }));
      for (let i = 0; i < 10; i++) socket.send(JSON.stringify({ t: 0.25 * i, values: [0.5, 2, 1] }));
      socket.send('{"t": 2.5, "values": [0.5, 2');
      for (let i = 11; i < 21; i++) socket.send(JSON.stringify({ t: 0.25 * i, values: [0.5, 2, 1] }));
      setTimeout(() => socket.terminate(), 300);
    });
    await page.evaluate((url) => (window.vesselHydro as unknown as TwinHook).twin.connect(url), `ws://127.0.0.1:${port}`);
    await page.waitForFunction(() => (window.vesselHydro as unknown as TwinHook).twin.counts().samples >= 20);
    wss.close(); // no reconnection possible now
    await page.waitForFunction(() => (window.vesselHydro as unknown as TwinHook).twin.messages().some((m) => /connection closed/.test(m.text)), undefined, { timeout: 20_000 });
    await page.screenshot({ path: resolve(shotsDir, 'twin-dropped.png') });
    const counts = await page.evaluate(() => (window.vesselHydro as unknown as TwinHook).twin.counts());
    const messages = await page.evaluate(() => (window.vesselHydro as unknown as TwinHook).twin.messages().map((m) => `${m.level}: ${m.text}`));
    messages.push(JSON.stringify(counts));
    expect(messages.some((m) => new RegExp(`^warning: ws://127\\.0\\.0\\.1:${port}, message 12, column \\d+: not JSON \\(.+\\); the line is skipped\\.$`).test(m)), messages.join('\n')).toBe(true);
    expect(messages.some((m) => /connection closed \(code 1006\); reconnecting in 0\.5 s\./.test(m)), messages.join('\n')).toBe(true);
    expect(await page.locator('[data-testid="twin-messages"]').textContent()).toMatch(/reconnecting|could not connect/);
    // The last good state: the 20 samples stay, the pose is the last sample's; no estimate (20 samples are too few,
    // and a previous source's estimate is not shown as the stream's).
    expect(await page.evaluate(() => (window.vesselHydro as unknown as TwinHook).twin.recordLength())).toBe(20);
    const pose = await page.evaluate(() => window.vesselHydro!.bodies()[0]!.pose);
    expect(pose[2]).toBeCloseTo(0.5, 12);
    expect(pose[3]).toBeCloseTo((2 * Math.PI) / 180, 12);
    expect(await page.evaluate(() => (window.vesselHydro as unknown as TwinHook).twin.estimate())).toBeNull();
    await page.evaluate(() => (window.vesselHydro as unknown as TwinHook).twin.disconnect());
    expect(problems).toEqual([]);
  }, 60_000);
});
