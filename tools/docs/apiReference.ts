/**
 * The API reference of the site is TypeDoc's (typedoc.json: entry points `src/index.ts` and
 * `src/three/index.ts`, HTML with search, made CSP-clean by tools/docs/typedoc-plugin.mjs). This module runs
 * TypeDoc from Node — for the site build (written into `dist-site/docs/api/`) and for the tests, which compare
 * the names TypeDoc documents with the names the two entry modules export according to the TypeScript checker
 * (this works the same for `export *` barrels and for an explicit export list).
 */
import { resolve } from 'node:path';
import type ts from 'typescript';
import type { Application, DeclarationReflection, ProjectReflection } from 'typedoc';

/** The two public entry points: source file and the module name TypeDoc gives it (the import path users write). */
export const API_ENTRIES: readonly { file: string; module: string }[] = [
  { file: 'src/index.ts', module: 'vessel-hydro' },
  { file: 'src/three/index.ts', module: 'vessel-hydro/three' },
];

/** A converted reference: TypeDoc's project and the TypeScript program it was made from. */
export interface ApiProject {
  app: Application;
  project: ProjectReflection;
  program: ts.Program;
}

/** Runs TypeDoc's conversion with the repository's typedoc.json (about 15–30 s: a full type-checked program). */
export async function convertApi(root: string, overrides: { out?: string } = {}): Promise<ApiProject> {
  const { Application, Converter } = await import('typedoc');
  const app = await Application.bootstrapWithPlugins({ options: resolve(root, 'typedoc.json'), ...overrides });
  let program: ts.Program | undefined;
  app.converter.on(Converter.EVENT_BEGIN, (context) => {
    program = context.programs[0];
  });
  const project = await app.convert();
  if (!project || !program || app.logger.hasErrors()) throw new Error('TypeDoc could not convert src/index.ts and src/three/index.ts; run `npm run docs` for its messages.');
  return { app, project, program };
}

/** Writes the HTML reference (with its search index) into `out`, e.g. `dist-site/docs/api`. */
export async function generateApiReference(root: string, out: string): Promise<void> {
  const { app, project } = await convertApi(root, { out });
  await app.generateDocs(project, out);
  if (app.logger.hasErrors()) throw new Error(`TypeDoc failed to write the API reference to ${out}.`);
}

/** TypeDoc's module reflection of one entry (by its module name). */
export function apiModule(project: ProjectReflection, module: string): DeclarationReflection {
  const found = project.children?.find((c) => c.name === module);
  if (!found) throw new Error(`The API reference has no module ${module}; it has ${(project.children ?? []).map((c) => c.name).join(', ')}.`);
  return found;
}

/** The names TypeDoc documents for one entry module, sorted. */
export function documentedNames(project: ProjectReflection, module: string): string[] {
  return (apiModule(project, module).children ?? []).map((c) => c.name).sort();
}

/** The names an entry file exports (values and types), by the TypeScript checker, sorted. */
export function exportedNames(program: ts.Program, root: string, file: string): string[] {
  const source = program.getSourceFile(resolve(root, file));
  if (!source) throw new Error(`${file} is not part of TypeDoc's program.`);
  const checker = program.getTypeChecker();
  const symbol = checker.getSymbolAtLocation(source);
  if (!symbol) return [];
  return checker.getExportsOfModule(symbol).map((s) => s.name).sort();
}
