// Hardening of the built site (issue 10): every page of dist-site/ (examples and docs/) runs under the site's
// Content-Security-Policy with zero violations; `numeric` (whose module builds operators with Function/eval and
// so needs 'unsafe-eval') is pulled in only by pages that integrate in time, and every other page runs under
// the stricter `script-src 'self'`; upload controls parse files without executing them, show names and
// messages as text, reject unknown types and files over the size limit, and keep the running case.
import { describe, it, expect, beforeAll, afterAll } from 'vitest';
import { closeSync, cpSync, mkdtempSync, openSync, readdirSync, readFileSync, rmSync, statSync, ftruncateSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join, posix, relative, resolve } from 'node:path';
import type { BrowserContext, Page } from 'playwright-core';
import { findChromium, launchChromium, INSTALL_HINT, builtSite, watchPageProblems } from './browser.js';
import { serveStatic, SITE_CSP, type StaticServer } from './server.js';
// Brings in the global `window.vesselHydro` type.
import type {} from '../../examples/shared/hook.js';

const root = resolve(import.meta.dirname, '../..');
const STRICT_CSP = "default-src 'self'; script-src 'self'";

/** Pages that integrate in time (FossenModel / the ODE integrator) and may therefore load numeric. */
const TIME_INTEGRATION_PAGES = ['barge-decay.html', 'moored-barge.html'];

/** A chunk is numeric's when it holds the operator table numeric builds with Function on load. */
const NUMERIC_MARKER = /numeric\.ops2\s*=/;

/**
 * The pages a browser visits: every page of the site, but of TypeDoc's generated reference (docs/api/, one page per
 * documented name, all from one template and one script) only its index, hierarchy and the first page of each
 * folder (module, class, interface, function, type, variable). Every built page, generated or not, still gets the
 * static checks below (no inline script or style, no remote resource).
 */
function browserPages(pages: readonly string[]): string[] {
  const seenFolder = new Set<string>();
  return pages.filter((p) => {
    const m = /^docs\/api\/(?:([^/]+)\/)?[^/]+\.html$/.exec(p);
    if (!m) return true;
    if (!m[1]) return true; // docs/api/index.html, hierarchy.html
    if (seenFolder.has(m[1])) return false;
    seenFolder.add(m[1]);
    return true;
  });
}

/** Every .html file under `dir`, relative, with forward slashes. */
function htmlPages(dir: string): string[] {
  const out: string[] = [];
  const walk = (d: string): void => {
    for (const name of readdirSync(d)) {
      const p = join(d, name);
      if (statSync(p).isDirectory()) {
        if (name !== 'assets') walk(p);
      } else if (name.endsWith('.html')) out.push(relative(dir, p).split('\\').join('/'));
    }
  };
  walk(dir);
  return out.sort();
}

/** Import graph of the built site's JavaScript: chunk → statically and dynamically imported chunks. */
interface ChunkGraph {
  /** Entry chunks of a page (its module scripts) and its modulepreload links, site-relative. */
  entries(page: string): string[];
  staticImports(chunk: string): string[];
  dynamicImports(chunk: string): string[];
  isNumeric(chunk: string): boolean;
}

function chunkGraph(site: string): ChunkGraph {
  const cache = new Map<string, { statics: string[]; dynamics: string[]; numeric: boolean }>();
  const read = (chunk: string) => {
    let c = cache.get(chunk);
    if (c) return c;
    const text = readFileSync(join(site, chunk), 'utf8');
    const base = posix.dirname(chunk);
    const norm = (spec: string): string => posix.normalize(posix.join(base, spec));
    const statics = [...text.matchAll(/(?:\bfrom|\bimport)\s*["'](\.{1,2}\/[^"']+\.js)["']/g)].map((m) => norm(m[1]!));
    // Vite writes dynamic imports as import("./x.js") or through its preload helper with a list of deps.
    const dynamics = [...text.matchAll(/import\(\s*["'](\.{1,2}\/[^"']+\.js)["']\s*\)/g)].map((m) => norm(m[1]!));
    for (const m of text.matchAll(/["'](?:\.{1,2}\/)?(assets\/[^"']+\.js)["']/g)) dynamics.push(posix.normalize(m[1]!));
    c = { statics: [...new Set(statics)], dynamics: [...new Set(dynamics)].filter((d) => !statics.includes(d)), numeric: NUMERIC_MARKER.test(text) };
    cache.set(chunk, c);
    return c;
  };
  return {
    entries(page) {
      const html = readFileSync(join(site, page), 'utf8');
      const base = posix.dirname(page);
      const refs = [...html.matchAll(/<script[^>]*\bsrc="([^"]+\.js)"/g), ...html.matchAll(/<link[^>]*rel="modulepreload"[^>]*href="([^"]+\.js)"/g)];
      return [...new Set(refs.map((m) => posix.normalize(posix.join(base, m[1]!))))];
    },
    staticImports: (chunk) => read(chunk).statics,
    dynamicImports: (chunk) => read(chunk).dynamics,
    isNumeric: (chunk) => read(chunk).numeric,
  };
}

/** Shortest chain of chunks from a page's entries to numeric, following static imports only (or only dynamic ones too). */
function numericChain(graph: ChunkGraph, page: string, withDynamic: boolean): string[] | undefined {
  const queue: string[][] = graph.entries(page).map((e) => [e]);
  const seen = new Set(queue.map((q) => q[0]!));
  while (queue.length) {
    const path = queue.shift()!;
    const last = path[path.length - 1]!;
    if (graph.isNumeric(last)) return path;
    for (const next of [...graph.staticImports(last), ...(withDynamic ? graph.dynamicImports(last) : [])]) {
      if (seen.has(next)) continue;
      seen.add(next);
      queue.push([...path, next]);
    }
  }
  return undefined;
}

const browser = findChromium();

describe('hardened site: CSP, numeric only where needed, safe uploads', () => {
  let site = '';
  let server: StaticServer;
  let strictServer: StaticServer;
  let context: BrowserContext;
  let closeBrowser: () => Promise<void>;
  let pages: string[] = [];
  let scratch = '';
  const notes = new Set<string>();

  beforeAll(async () => {
    if (!browser) throw new Error(INSTALL_HINT); // a missing browser fails the run, never skips it
    site = builtSite();
    // Snapshot the build: other test files (or a developer) may rebuild dist-site/ while these tests run.
    scratch = mkdtempSync(join(tmpdir(), 'vessel-hydro-csp-'));
    cpSync(site, join(scratch, 'site'), { recursive: true });
    site = join(scratch, 'site');
    pages = htmlPages(site);
    server = await serveStatic(site, { csp: SITE_CSP });
    strictServer = await serveStatic(site, { csp: STRICT_CSP });
    ({ context, close: closeBrowser } = await launchChromium(browser.path));
    // Every page records CSP violations from its first instruction on (init scripts are not subject to the CSP).
    await context.addInitScript(() => {
      const w = window as unknown as { __cspViolations: string[] };
      w.__cspViolations = [];
      document.addEventListener('securitypolicyviolation', (e) => {
        w.__cspViolations.push(`${e.violatedDirective} blocked ${e.blockedURI || '(inline)'} at ${e.sourceFile}:${e.lineNumber}`);
      });
    });
  });

  afterAll(async () => {
    if (notes.size) process.stdout.write(`[csp] notes:\n  ${[...notes].join('\n  ')}\n`);
    await closeBrowser?.();
    await server?.close();
    await strictServer?.close();
    if (scratch) rmSync(scratch, { recursive: true, force: true });
  });

  it('builds the documentation pages with the examples', () => {
    for (const p of ['docs/index.html', 'docs/getting-started.html', 'docs/conventions.html', 'docs/file-formats.html', 'docs/api.html', 'docs/validation.html', 'docs/security.html', 'docs/first-page.html']) {
      expect(pages, `dist-site/${p} was not built`).toContain(p);
    }
  });

  it('has no inline scripts, inline styles, style attributes or remote resources in any built page', () => {
    for (const p of pages) {
      const html = readFileSync(join(site, p), 'utf8');
      expect(html, `${p}: inline <script>`).not.toMatch(/<script(?![^>]*\bsrc=)[^>]*>/i);
      expect(html, `${p}: <style> element`).not.toMatch(/<style[\s>]/i);
      expect(html, `${p}: style="…" attribute`).not.toMatch(/\sstyle\s*=/i);
      expect(html, `${p}: inline event handler`).not.toMatch(/<[^>]+\son[a-z]+\s*=/i);
      expect(html, `${p}: remote script/style/font`).not.toMatch(/<(?:script|link)[^>]+(?:src|href)="(?:https?:)?\/\//i);
    }
  });

  it('loads numeric only on pages that integrate in time (static imports), and reports the chain otherwise', () => {
    const graph = chunkGraph(site);
    const offenders: string[] = [];
    for (const p of pages) {
      const chain = numericChain(graph, p, false);
      if (chain && !TIME_INTEGRATION_PAGES.includes(p)) offenders.push(`${p}: ${chain.join(' → ')}`);
    }
    expect(offenders, 'pages that pull numeric without integrating in time (import chain of built chunks)').toEqual([]);
    // The check can fail: the time-domain pages that exist do reach numeric.
    const timePages = TIME_INTEGRATION_PAGES.filter((p) => pages.includes(p));
    expect(timePages.length).toBeGreaterThan(0);
    for (const p of timePages) expect(numericChain(graph, p, true), `${p} should reach numeric`).toBeDefined();
  });

  /** Opens a page, waits until it is running (hook ready) or settled, and returns what went wrong. */
  async function visit(base: string, file: string): Promise<{ page: Page; problems: string[] }> {
    const page = await context.newPage();
    const problems: string[] = [];
    page.on('console', (m) => {
      // The browser's automatic /favicon.ico request (a page without <link rel="icon">) is not the page's doing.
      if (/\/favicon\.ico$/.test(m.location().url)) {
        notes.add(`${file}: no <link rel="icon"> (browser asked for /favicon.ico)`);
        return;
      }
      if (m.type() === 'error' || /Content.Security.Policy|Refused to/i.test(m.text())) problems.push(`console ${m.type()}: ${m.text()}${m.location().url ? ` (${m.location().url})` : ''}`);
    });
    watchPageProblems(page, problems, { console: false });
    await page.goto(`${base}${file}`, { waitUntil: 'load' });
    const hasScript = await page.evaluate(() => document.querySelector('script[type="module"]') !== null);
    if (hasScript) {
      // Case pages install window.vesselHydro (API.md) and set ready after their first build; pages without the
      // hook (the index, the docs' first page) just get time to run their script.
      await page.waitForLoadState('networkidle', { timeout: 15_000 }).catch(() => undefined);
      const hooked = await page.evaluate(() => window.vesselHydro !== undefined);
      if (hooked) {
        await page
          .waitForFunction(() => window.vesselHydro?.ready === true, undefined, { timeout: 30_000 })
          .catch(() => problems.push('window.vesselHydro.ready did not become true within 30 s'));
      }
      await page.waitForTimeout(700);
    }
    const violations = await page.evaluate(() => (window as unknown as { __cspViolations?: string[] }).__cspViolations ?? ['(violation listener missing)']);
    problems.push(...violations.map((v) => `CSP violation: ${v}`));
    return { page, problems };
  }

  it("every page runs under default-src 'self'; script-src 'self' 'unsafe-eval' with zero violations, uploads included", async () => {
    const report: string[] = [];
    const uploadPages: string[] = [];
    const visited = browserPages(pages);
    // The reference is sampled, not skipped: its pages are there and some of each kind are visited.
    expect(visited.filter((p) => p.startsWith('docs/api/')).length).toBeGreaterThanOrEqual(5);
    for (const p of visited) {
      const { page, problems } = await visit(server.url, p);
      // Pages with upload controls: the upload rules, under the same policy (a violation while handling a file counts).
      if (!p.startsWith('docs/') && (await page.$('input[type="file"]')) && (await page.evaluate(() => window.vesselHydro?.ready === true))) {
        await checkUploads(page, p);
        uploadPages.push(p);
        const late = await page.evaluate(() => (window as unknown as { __cspViolations?: string[] }).__cspViolations ?? []);
        problems.push(...late.map((v) => `CSP violation during uploads: ${v}`));
      }
      report.push(...[...new Set(problems)].map((x) => `${p}: ${x}`));
      await page.close();
    }
    expect(report).toEqual([]);
    // The upload rules ran on the pages that have uploads (fpso, side-by-side, many-vessels when built).
    expect(uploadPages.length, 'no page with an upload control was found').toBeGreaterThan(0);
    process.stdout.write(`[csp] upload rules checked on: ${uploadPages.join(', ')}\n`);
  }, 900_000);

  it("pages that never load numeric also run under script-src 'self' (no 'unsafe-eval')", async () => {
    const graph = chunkGraph(site);
    const strictPages = browserPages(pages).filter((p) => !numericChain(graph, p, true));
    expect(strictPages.length).toBeGreaterThan(5);
    const report: string[] = [];
    for (const p of strictPages) {
      const { page, problems } = await visit(strictServer.url, p);
      report.push(...problems.map((x) => `${p}: ${x}`));
      await page.close();
    }
    expect(report).toEqual([]);
  }, 600_000);

  it('a time-domain page fails without unsafe-eval (so the strict check above can fail)', async () => {
    const p = TIME_INTEGRATION_PAGES.find((q) => pages.includes(q));
    expect(p).toBeDefined();
    const { page, problems } = await visit(strictServer.url, p!);
    expect(problems.some((x) => /CSP violation|unsafe-eval|Refused|EvalError/i.test(x)), problems.join('\n')).toBe(true);
    await page.close();
  });

  /**
   * Upload rules on one page (issue 10): a hostile name and content are parsed and rejected, never executed or
   * inserted as HTML; an unknown type and a file over the limit get a clear message; the running case is kept.
   */
  async function checkUploads(page: Page, p: string): Promise<void> {
    const inputs = await page.$$eval('input[type="file"]', (els) => els.map((e) => ({ testid: (e as HTMLInputElement).dataset.testid ?? '', accept: (e as HTMLInputElement).accept })));
    for (const { testid, accept } of inputs) {
      const input = page.locator(`input[type="file"][data-testid="${testid}"]`);
      const message = page.locator(`[data-testid="${testid}-message"]`);
      expect(await message.count(), `${p}: the upload ${testid} has no ${testid}-message element`).toBe(1);
      const extensions = accept.split(',').map((s) => s.trim()).filter((s) => s.startsWith('.'));
      const ext = extensions.includes('.4') ? '.4' : extensions.includes('.json') ? '.json' : extensions[0]!;
      const state = async () => page.evaluate(() => ({ bodies: window.vesselHydro!.bodies().map((b) => b.name), time: window.vesselHydro!.time() }));
      const before = await state();
      const settle = async (name: string) => {
        await page.waitForFunction(
          ({ id, name }) => (document.querySelector(`[data-testid="${id}-message"]`)?.textContent ?? '').includes(name),
          { id: testid, name },
          { timeout: 20_000 },
        ).catch(() => undefined);
        return (await message.textContent()) ?? '';
      };

      // 1. A hostile name and content: parsed (and rejected), never executed or inserted as HTML.
      const evilName = `<img src=x onerror="window.__xss=1">${ext}`;
      await input.setInputFiles({ name: evilName, mimeType: 'text/plain', buffer: Buffer.from('<script>window.__xss = 2</script>\n<img src=x onerror="window.__xss=3">\n') });
      const text1 = await settle(evilName);
      expect(text1, `${p}: the message names the file as text`).toContain(evilName);
      expect(await page.evaluate(() => (window as unknown as { __xss?: number }).__xss), `${p}: file content or name was executed`).toBeUndefined();
      expect(await page.locator('img[src="x"]').count(), `${p}: file name inserted as HTML`).toBe(0);
      expect(await message.evaluate((el) => el.children.length), `${p}: the message holds elements, not text`).toBe(0);
      expect(await message.getAttribute('class'), `${p}: a rejected file is shown as an error`).toMatch(/error/);

      // 2. An unknown type.
      await input.setInputFiles({ name: 'payload.exe', mimeType: 'application/octet-stream', buffer: Buffer.from('MZ\u0090\u0000') });
      const text2 = await settle('payload.exe');
      expect(text2, `${p}: unknown type message`).toMatch(/payload\.exe.*(not an accepted file type|unknown file type)/i);

      // 3. Over the size limit (a sparse 51 MB file, so nothing large is written or sent).
      const big = join(scratch, `large${ext}`);
      const fd = openSync(big, 'w');
      ftruncateSync(fd, 51 * 1024 * 1024);
      closeSync(fd);
      await input.setInputFiles(big);
      const text3 = await settle(`large${ext}`);
      expect(text3, `${p}: size limit message`).toMatch(/large.*51(\.0)? MB.*50 MB limit/i);

      // The running case is kept: same bodies, and the clock still runs.
      const after = await state();
      expect(after.bodies, `${p}: bodies changed after rejected uploads`).toEqual(before.bodies);
      const paused = await page.evaluate(() => (window.vesselHydro!.params as Record<string, unknown>).paused === true);
      if (!paused) await page.waitForFunction((t) => window.vesselHydro!.time() > t, after.time, { timeout: 20_000 });
    }
  }
});

