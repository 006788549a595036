// @ts-check
/**
 * TypeDoc plugin of the API reference (typedoc.json loads it; so do `npm run docs` and the site build):
 * - names the two entry modules as users import them, `vessel-hydro` and `vessel-hydro/three`, instead of their
 *   file names (`index`, `three`);
 * - makes the pages run under the site's Content-Security-Policy (`default-src 'self'`, no inline script or
 *   style): the theme's one inline `<script>` in each page's body goes to a file, `assets/theme.js`, and the
 *   `<style>` element that the theme's main.js creates for its member filters ("Inherited", "External") becomes
 *   a constructed stylesheet (`document.adoptedStyleSheets`), which the CSP does not block. The patch is an exact
 *   text replacement in TypeDoc's bundled main.js and fails loudly when a TypeDoc update changes that text.
 * - leaves out the members our scene classes inherit from three.js (`Object3D`, `Group`, `BufferGeometry` …): they are
 *   three.js's API, documented at threejs.org (typedoc.json maps those names there), and their @types/three comments
 *   carry links TypeDoc cannot resolve, which gave some 600 warnings on every build; the few warnings TypeDoc still
 *   raises about @types/three's own comments (duplicate @returns in BufferGeometry.d.ts) are counted in one line
 *   instead of printed, so that a warning in the build is always about this library's comments.
 * Plain JavaScript because TypeDoc imports its plugins with Node, which does not run TypeScript.
 */
import { readFileSync, writeFileSync } from 'node:fs';
import { join } from 'node:path';
import { Converter, LogLevel, PageEvent, RendererEvent, ReflectionKind } from 'typedoc';

/** Module file name (as TypeDoc derives it) → the import path users write. */
export const MODULE_NAMES = { index: 'vessel-hydro', three: 'vessel-hydro/three' };

const INLINE_SCRIPT = /<script>([^<]*)<\/script>/g;

/** What main.js does to make its filter stylesheet, and the CSP-safe equivalent (an object with `innerHTML`). */
const FILTER_STYLE = 'document.head.appendChild(document.createElement("style"))';
const FILTER_SHEET =
  '(()=>{const sheet=new CSSStyleSheet();document.adoptedStyleSheets=[...document.adoptedStyleSheets,sheet];let css="";' +
  'return{dataset:{},get innerHTML(){return css},set innerHTML(v){css=v;sheet.replaceSync(v)}}})()';

/**
 * main.js with the filter stylesheet constructed instead of inserted as a `<style>` element.
 * @param {string} source
 * @returns {string}
 */
export function cspSafeMainJs(source) {
  const count = source.split(FILTER_STYLE).length - 1;
  if (count !== 1) throw new Error(`typedoc-plugin: expected one filter <style> element in TypeDoc's main.js, found ${count}; update the CSP patch for this TypeDoc version`);
  return source.replace(FILTER_STYLE, FILTER_SHEET);
}

/**
 * Members inherited from a class of @types/three (their `inheritedFrom` names that package), also through our own
 * classes (`BoxObject` extends `ShipObject` extends three's `Group`).
 * @param {import('typedoc').ProjectReflection} project
 * @returns {import('typedoc').DeclarationReflection[]}
 */
export function inheritedFromThree(project) {
  const members = /** @type {import('typedoc').DeclarationReflection[]} */ (project.getReflectionsByKind(ReflectionKind.ClassMember));
  // inherited from outside the project (no reflection to point to) by a class of the scene module, or named as three's
  const inScene = (/** @type {import('typedoc').Reflection | undefined} */ r) => {
    for (let p = r; p; p = p.parent) if (p.kindOf(ReflectionKind.Module) && (p.name === 'vessel-hydro/three' || p.name === 'three')) return true;
    return false;
  };
  const external = (/** @type {import('typedoc').DeclarationReflection} */ r) => r.inheritedFrom !== undefined && r.inheritedFrom.reflection === undefined && inScene(r);
  const found = new Set(members.filter((r) => r.inheritedFrom?.package === '@types/three' || external(r)));
  for (let grew = true; grew; ) {
    grew = false;
    for (const r of members) {
      const from = r.inheritedFrom?.reflection;
      if (!found.has(r) && from && found.has(/** @type {import('typedoc').DeclarationReflection} */ (from))) {
        found.add(r);
        grew = true;
      }
    }
  }
  return [...found];
}

/** @param {import('typedoc').Application} app */
export function load(app) {
  let inline = '';
  let threeWarnings = 0;
  const log = app.logger.log.bind(app.logger);
  app.logger.log = (message, level) => {
    if (level === LogLevel.Warn && message.includes('node_modules/@types/three/')) threeWarnings++;
    else log(message, level);
  };
  app.converter.on(Converter.EVENT_END, () => {
    if (threeWarnings > 0) log(`typedoc-plugin: ${threeWarnings} warnings about comments inside @types/three not shown (three.js's own documentation)`, LogLevel.Info);
  });
  app.converter.on(Converter.EVENT_RESOLVE_BEGIN, (context) => {
    for (const module of context.project.getReflectionsByKind(ReflectionKind.Module)) {
      const name = /** @type {Record<string, string>} */ (MODULE_NAMES)[module.name];
      if (name) module.name = name;
    }
    for (const reflection of inheritedFromThree(context.project)) context.project.removeReflection(reflection);
  });
  app.renderer.on(PageEvent.END, (page) => {
    if (!page.contents) return;
    const depth = page.url.split('/').length - 1;
    page.contents = page.contents.replace(INLINE_SCRIPT, (_m, body) => {
      if (inline && inline !== body) throw new Error(`typedoc-plugin: two different inline scripts in ${page.url}; extend the CSP rewrite`);
      inline = body;
      return `<script src="${'../'.repeat(depth)}assets/theme.js"></script>`;
    });
  });
  app.renderer.on(RendererEvent.END, (event) => {
    writeFileSync(join(event.outputDirectory, 'assets', 'theme.js'), `${inline}\n`);
    const main = join(event.outputDirectory, 'assets', 'main.js');
    writeFileSync(main, cspSafeMainJs(readFileSync(main, 'utf8')));
  });
}
