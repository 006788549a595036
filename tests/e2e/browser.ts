// Finds a Chromium for the browser tests: CHROMIUM_PATH, then `chromium` / `google-chrome` on the PATH, then a
// browser installed for Playwright. Launches it headless with the project's fixed flags and a fresh profile.
import { existsSync, mkdtempSync, rmSync, statSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { delimiter, join, resolve } from 'node:path';
import { execFileSync } from 'node:child_process';
import { inject } from 'vitest';
import { chromium, type BrowserContext, type Page } from 'playwright-core';

export const CHROMIUM_FLAGS = [
  '--headless',
  '--no-sandbox',
  '--disable-gpu',
  '--disable-background-networking',
  '--disable-component-update',
  '--disable-sync',
  '--no-first-run',
];

export const INSTALL_HINT =
  'No Chromium found for the browser tests. Install one (Debian/Ubuntu: `sudo apt-get install chromium`), ' +
  'or set CHROMIUM_PATH=/path/to/chrome, or run `npx playwright-core install chromium`.';

function onPath(name: string): string | undefined {
  for (const dir of (process.env.PATH ?? '').split(delimiter)) {
    if (!dir) continue;
    const p = join(dir, name);
    try {
      if (statSync(p).isFile()) return p;
    } catch {
      // not here
    }
  }
  return undefined;
}

/**
 * Path of the browser to use, and where it was found; undefined when there is none — the browser test files then
 * fail with INSTALL_HINT (everywhere, not only under CI: a run without a browser must not look green).
 */
export function findChromium(): { path: string; source: string } | undefined {
  const env = process.env.CHROMIUM_PATH;
  if (env) {
    if (existsSync(env)) return { path: env, source: 'CHROMIUM_PATH' };
    throw new Error(`CHROMIUM_PATH=${env} does not exist; fix the path or unset it`);
  }
  for (const name of ['chromium', 'google-chrome', 'chromium-browser', 'google-chrome-stable']) {
    const p = onPath(name);
    if (p) return { path: p, source: 'PATH' };
  }
  try {
    const p = chromium.executablePath();
    if (p && existsSync(p)) return { path: p, source: 'playwright' };
  } catch {
    // no Playwright-managed browser
  }
  return undefined;
}

/** A launched browser context with a fresh user-data dir; `close()` removes the dir. */
export async function launchChromium(executablePath: string): Promise<{ context: BrowserContext; close(): Promise<void> }> {
  const profile = mkdtempSync(join(tmpdir(), 'vessel-hydro-chromium-'));
  const context = await chromium.launchPersistentContext(profile, {
    executablePath,
    headless: true,
    args: CHROMIUM_FLAGS,
    viewport: { width: 1280, height: 800 },
  });
  return {
    context,
    async close() {
      await context.close();
      rmSync(profile, { recursive: true, force: true });
    },
  };
}

/**
 * The built site to serve: the folder the vitest globalSetup built, or — when a test file runs outside it (an
 * editor plugin, a filtered run) — a fresh `vite build --mode site` into dist-site/.
 */
export function builtSite(): string {
  let site = '';
  try {
    site = inject('siteDir');
  } catch {
    site = '';
  }
  if (site) return site;
  const root = resolve(import.meta.dirname, '../..');
  execFileSync(process.execPath, [resolve(root, 'node_modules/vite/bin/vite.js'), 'build', '--mode', 'site', '--logLevel', 'warn'], { cwd: root, stdio: 'inherit' });
  return resolve(root, 'dist-site');
}

/**
 * Records into `problems` what makes a page fail the browser tests: uncaught page errors, failed requests,
 * HTTP errors and (unless `console: false`, for callers with their own console filter) console errors.
 */
export function watchPageProblems(page: Page, problems: string[], options: { console?: boolean } = {}): string[] {
  if (options.console !== false) {
    page.on('console', (m) => {
      if (m.type() === 'error') problems.push(`console error: ${m.text()}${m.location().url ? ` (${m.location().url})` : ''}`);
    });
  }
  page.on('pageerror', (e) => problems.push(`page error: ${e.message}`));
  page.on('requestfailed', (r) => problems.push(`failed request: ${r.url()} (${r.failure()?.errorText ?? ''})`));
  page.on('response', (r) => {
    if (r.status() >= 400) problems.push(`HTTP ${r.status()}: ${r.url()}`);
  });
  return problems;
}
