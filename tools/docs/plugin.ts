/**
 * Vite plugin of the documentation pages (examples/docs/*.html). At build time every `<!--vh:NAME ARGS-->`
 * marker is replaced by HTML generated from the project itself — the validation results (computed with src/ on
 * the test data), source listings, file-format examples and Markdown documents (markdown-it). After the bundle
 * is written it runs TypeDoc (typedoc.json) into `<outDir>/docs/api/`: the API reference with search. The output
 * is static HTML and runs under the site's CSP.
 */
import { existsSync, readFileSync, statSync } from 'node:fs';
import { extname, resolve, sep } from 'node:path';
import type { Plugin } from 'vite';
import { codeBlock, escapeHtml, tag, text } from './html.js';
import { computeValidation, type ValidationReport } from './validation.js';
import { renderValidationSections, renderValidationSummary } from './renderValidation.js';
import { generateApiReference } from './apiReference.js';
import { excerpt, nemohExample } from './formats.js';
import { markdownToHtml } from './markdown.js';

/** The documentation pages in navigation order: file name and title. */
export const DOC_PAGES: readonly { file: string; title: string }[] = [
  { file: 'index.html', title: 'Documentation' },
  { file: 'getting-started.html', title: 'Getting started' },
  { file: 'conventions.html', title: 'Conventions' },
  { file: 'file-formats.html', title: 'File formats' },
  { file: 'api.html', title: 'API reference' },
  { file: 'validation.html', title: 'Validation' },
  { file: 'security.html', title: 'Security and CSP' },
];

/** Rewrites the repository-relative imports of an example to the package names a user writes. */
export function asUserCode(source: string): string {
  return source
    .replace(/from '(?:\.\.\/)+src\/three\/index\.js'/g, "from 'vessel-hydro/three'")
    .replace(/from '(?:\.\.\/)+src\/index\.js'/g, "from 'vessel-hydro'");
}

/** Generates the HTML for one marker; unknown markers are an error (a typo must not ship an empty page). */
export function createGenerators(root: string): (name: string, args: string[], page: string) => string {
  let validation: ValidationReport | undefined;
  let nemoh: { radiation: string; excitation: string } | undefined;
  const report = (): ValidationReport => (validation ??= computeValidation(root));
  return (name, args, page) => {
    switch (name) {
      case 'nav':
        return tag('nav', { class: 'docs-nav', 'aria-label': 'Documentation' },
          tag('a', { href: '../index.html', class: 'home' }, 'vessel-hydro examples'),
          ...DOC_PAGES.map((p) => tag('a', { href: `./${p.file}`, 'aria-current': p.file === page ? 'page' : undefined }, text(p.title))));
      case 'validation-summary':
        return renderValidationSummary(report());
      case 'validation':
        return renderValidationSections(report());
      case 'source': {
        const path = args[0]!;
        return codeBlock(asUserCode(readFileSync(resolve(root, path), 'utf8')), path.split('.').pop());
      }
      case 'excerpt': {
        const [path, range] = args as [string, string];
        const [from, to] = range.split('-').map(Number) as [number, number];
        return tag('p', { class: 'file-name' }, tag('code', {}, text(path))) + codeBlock(excerpt(root, path, from, to));
      }
      case 'markdown':
        return markdownToHtml(readFileSync(resolve(root, args[0]!), 'utf8'));
      case 'nemoh-radiation':
      case 'nemoh-excitation': {
        nemoh ??= nemohExample(root);
        const body = name === 'nemoh-radiation' ? nemoh.radiation.split('\n').slice(0, 11).join('\n') + '\n… (5 more zones, one per radiating DOF)' : nemoh.excitation;
        return codeBlock(body);
      }
      default:
        throw new Error(`docs plugin: unknown marker <!--vh:${escapeHtml(name)}--> in ${page}; known: nav, markdown, validation-summary, validation, source, excerpt, nemoh-radiation, nemoh-excitation`);
    }
  };
}

/** Where the site build writes the TypeDoc reference, relative to the site's output folder. */
export const API_REFERENCE_DIR = 'docs/api';

const CONTENT_TYPES: Record<string, string> = {
  '.html': 'text/html; charset=utf-8',
  '.js': 'text/javascript; charset=utf-8',
  '.css': 'text/css; charset=utf-8',
  '.svg': 'image/svg+xml',
  '.png': 'image/png',
};

/**
 * The plugin: fills markers in pages under `examples/docs/`, and writes the TypeDoc reference after a build.
 * The dev server generates the reference on the first request under `/docs/api/` (into
 * `node_modules/.cache/vessel-hydro-api/`, once per server start) and serves it from there.
 */
export function docsPlugin(root: string): Plugin {
  const generate = createGenerators(root);
  let outDir = '';
  let building = false;
  return {
    name: 'vessel-hydro-docs',
    configResolved(config) {
      outDir = resolve(config.root, config.build.outDir);
      building = config.command === 'build';
    },
    configureServer(server) {
      let ready: Promise<string> | undefined;
      server.middlewares.use(`/${API_REFERENCE_DIR}`, (req, res, next) => {
        ready ??= (async () => {
          const dir = resolve(root, 'node_modules/.cache/vessel-hydro-api');
          await generateApiReference(root, dir);
          return dir;
        })();
        ready.then((dir) => {
          const path = decodeURIComponent((req.url ?? '/').split(/[?#]/)[0]!);
          const file = resolve(dir, `.${path.endsWith('/') ? `${path}index.html` : path}`);
          if (!file.startsWith(dir + sep) || !existsSync(file) || !statSync(file).isFile()) {
            next();
            return;
          }
          res.setHeader('Content-Type', CONTENT_TYPES[extname(file)] ?? 'application/octet-stream');
          res.end(readFileSync(file));
        }, next);
      });
    },
    async closeBundle() {
      if (building) await generateApiReference(root, resolve(outDir, API_REFERENCE_DIR));
    },
    transformIndexHtml: {
      order: 'pre',
      handler(html, ctx) {
        if (!/[\\/]docs[\\/][^\\/]+\.html$/.test(ctx.filename)) return html;
        const page = ctx.filename.split(/[\\/]/).pop()!;
        return html.replace(/<!--vh:([\w-]+)((?:\s+[^\s>]+)*)\s*-->/g, (_m, name: string, rest: string) => generate(name, rest.trim() ? rest.trim().split(/\s+/) : [], page));
      },
    },
  };
}
