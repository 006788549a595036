/**
 * The hull-to-motions page's solve speed (issue 14: "the page's Web Worker solve of a 1,000-panel PSV at 20
 * periods finishes in under 30 s on this machine, with progress"). Builds the example site (vite build --mode
 * site, as the browser tests do), serves it under the site's CSP, opens examples/hull-to-motions.html in headless
 * Chromium (/usr/bin/chromium through playwright-core) with specs/psv.json meshed by meshFromHull at 2.5 m panels
 * (1,010 panels + the default lid), 20 periods 4 … 25 s and 3 headings, solves with the page's hook
 * (`vesselHydro.solve()`: the page's worker pool) and prints the wall time from the start of the workers to the
 * merged database, each worker's time, the CPU time of the browser's processes during the solve (from /proc, less
 * affected by other jobs than the wall time) and the load average, against the 30 s goal.
 *
 *     nice npx vitest bench --run --project unit bench/hull-to-motions-page.bench.ts
 *
 * Results on the project machine are recorded in bench/README.md ("Page: worker solve of the 1,000-panel PSV").
 */
import { mkdirSync, readdirSync, readFileSync, writeFileSync } from 'node:fs';
import { loadavg } from 'node:os';
import { resolve } from 'node:path';
import { bench, describe } from 'vitest';
import { builtSite, findChromium, INSTALL_HINT, launchChromium, watchPageProblems } from '../tests/e2e/browser.js';
import { serveStatic, SITE_CSP } from '../tests/e2e/server.js';
import type {} from '../examples/shared/hook.js';

const root = resolve(import.meta.dirname, '..');
const GOAL_S = 30;
const PANEL_SIZE = 2.5;
const PERIOD_COUNT = 20;
const URL_QUERY = `hull=psv&panelSize=${PANEL_SIZE}&periodMin=4&periodMax=25&periodCount=${PERIOD_COUNT}&headings=90%2C%20135%2C%20180`;

/** The page's hook extensions used here (examples/hull-to-motions.ts). */
interface HullHook {
  ready: boolean;
  solve(): Promise<{ elapsedMs: number; workerMs: number[]; workers: number; panelCount: number; periods: number }>;
  progress(): number;
  mesh(): { panelCount: number } | null;
}

/** CPU time [s] (user + system, children included) of every process below this one: the browser and its renderers. */
function descendantCpuSeconds(): number {
  const parent = new Map<number, number>();
  const ticks = new Map<number, number>();
  for (const entry of readdirSync('/proc')) {
    if (!/^\d+$/.test(entry)) continue;
    try {
      const stat = readFileSync(`/proc/${entry}/stat`, 'utf8');
      // fields after the ")" of the command: state ppid … utime(14) stime(15) cutime(16) cstime(17)
      const f = stat.slice(stat.lastIndexOf(')') + 2).split(' ');
      parent.set(Number(entry), Number(f[1]));
      ticks.set(Number(entry), Number(f[11]) + Number(f[12]) + Number(f[13]) + Number(f[14]));
    } catch {
      // the process ended while listing
    }
  }
  let sum = 0;
  for (const [pid, t] of ticks) {
    for (let p = parent.get(pid); p !== undefined && p > 1; p = parent.get(p)) {
      if (p === process.pid) {
        sum += t;
        break;
      }
    }
  }
  return sum / 100; // USER_HZ = 100 on Linux
}

describe(`hull-to-motions.html: PSV ${PANEL_SIZE} m panels, ${PERIOD_COUNT} periods × 3 headings, Chromium workers`, () => {
  bench('page solve (vesselHydro.solve)', async () => {
    const chromium = findChromium();
    if (!chromium) throw new Error(INSTALL_HINT);
    const server = await serveStatic(builtSite(), { csp: SITE_CSP });
    const { context, close } = await launchChromium(chromium.path);
    try {
      const page = await context.newPage();
      const problems = watchPageProblems(page, []);
      await page.goto(`${server.url}hull-to-motions.html?${URL_QUERY}`);
      await page.waitForFunction(() => window.vesselHydro?.ready === true, undefined, { timeout: 60_000 });
      const panels = (await page.evaluate(() => (window.vesselHydro as unknown as HullHook).mesh()))!.panelCount;
      const cores = await page.evaluate(() => navigator.hardwareConcurrency);
      const loadBefore = loadavg();
      const cpuBefore = descendantCpuSeconds();
      const r = await page.evaluate(() => (window.vesselHydro as unknown as HullHook).solve());
      const cpu = descendantCpuSeconds() - cpuBefore;
      const loadAfter = loadavg();
      if (problems.length > 0) throw new Error(problems.join(' | '));
      const seconds = r.elapsedMs / 1000;
      const line = `hull-to-motions page: PSV ${panels} panels (+ lid), ${r.periods} periods × 3 headings on ${r.workers} worker(s) (hardwareConcurrency ${cores}): ` +
        `${seconds.toFixed(1)} s wall (workers ${r.workerMs.map((ms) => (ms / 1000).toFixed(1)).join(', ')} s), browser CPU ${cpu.toFixed(1)} s, ` +
        `load average ${loadBefore.map((l) => l.toFixed(2)).join(' ')} → ${loadAfter.map((l) => l.toFixed(2)).join(' ')}; ` +
        `goal ${GOAL_S} s: ${seconds < GOAL_S ? 'met' : 'NOT met'}`;
      console.log(line);
      mkdirSync(resolve(root, 'test-results'), { recursive: true });
      writeFileSync(resolve(root, 'test-results/hull-to-motions-page-bench.json'), `${JSON.stringify({ date: new Date().toISOString(), panels, periods: r.periods, headings: 3, workers: r.workers, hardwareConcurrency: cores, wallSeconds: seconds, workerSeconds: r.workerMs.map((ms) => ms / 1000), browserCpuSeconds: cpu, loadBefore, loadAfter, goalSeconds: GOAL_S })}\n`);
    } finally {
      await close();
      await server.close();
    }
  }, { iterations: 1, warmupIterations: 0, time: 0, warmupTime: 0 });
});
