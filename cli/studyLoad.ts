/**
 * A study file read for the command line, the same way in the main thread and in every worker: its kind (a built-in
 * one, or a kind module of the user's: `kind: ./my-kind.mjs`, whose default export is a `StudyKind`), the parsed and
 * checked study, and the load context that reads the case's files relative to the study file.
 */
import { basename, dirname, isAbsolute, resolve } from 'node:path';
import { pathToFileURL } from 'node:url';
import { parse as parseYaml } from 'yaml';
import { parseStudy, STUDY_KINDS, VesselHydroError, type Study, type StudyKind, type StudyLoadContext, type WarningHandler } from '../src/index.js';
import { readInput } from './bodies.js';
import { formatOf, READERS } from './convert.js';

/** A loaded study: the study, its kind, and the kind module's absolute path for a user kind (else undefined). */
export interface LoadedStudy {
  study: Study;
  kind: StudyKind<unknown>;
  kindModule: string | undefined;
}

/** Whether a study's `kind` names a module file rather than a built-in kind. */
function isModulePath(kind: string): boolean {
  return /^\.{0,2}\//.test(kind) || /\.[cm]?js$/.test(kind);
}

/**
 * Imports a user's kind module (its default export, or its `kind` export).
 * @throws VesselHydroError `study.bad-kind-module` when it does not load or exports no kind
 */
export async function importKind(path: string, name: string): Promise<StudyKind<unknown>> {
  let module: Record<string, unknown>;
  try {
    module = (await import(pathToFileURL(path).href)) as Record<string, unknown>;
  } catch (e) {
    throw new VesselHydroError('study.bad-kind-module', `cannot import the kind module (${e instanceof Error ? e.message : String(e)}).`, { fileName: path, cause: e });
  }
  const kind = (module['default'] ?? module['kind']) as Partial<StudyKind<unknown>> | undefined;
  if (!kind || typeof kind.run !== 'function' || typeof kind.load !== 'function' || typeof kind.columns !== 'function' || typeof kind.check !== 'function' || typeof kind.axes !== 'object') {
    throw new VesselHydroError('study.bad-kind-module', 'the module\'s default export is not a study kind (an object with axes, check, columns, load and run).', { fileName: path });
  }
  return { ...(kind as StudyKind<unknown>), name };
}

/**
 * Reads and checks the study file `path`.
 * @throws VesselHydroError `cli.file` (unreadable), the study's own errors (`study.invalid`, …)
 */
export async function loadStudy(path: string): Promise<LoadedStudy> {
  const text = readInput(path, 'study file').toString('utf8');
  const kinds: Record<string, StudyKind<unknown>> = { ...STUDY_KINDS };
  let kindModule: string | undefined;
  let raw: unknown;
  try {
    raw = parseYaml(text);
  } catch {
    raw = undefined; // parseStudy reports the syntax error with its line
  }
  const name = typeof raw === 'object' && raw !== null ? (raw as Record<string, unknown>)['kind'] : undefined;
  if (typeof name === 'string' && isModulePath(name)) {
    kindModule = isAbsolute(name) ? name : resolve(dirname(path), name);
    kinds[name] = await importKind(kindModule, name);
  }
  const study = parseStudy(text, { fileName: path, kinds });
  return { study, kind: kinds[study.kind]!, kindModule };
}

/** The load context of a study file `path`: files relative to its folder, databases through `convert`'s readers. */
export function loadContext(path: string, onWarning: WarningHandler): StudyLoadContext {
  const folder = dirname(path);
  const at = (file: string): string => (isAbsolute(file) ? file : resolve(folder, file));
  const options = { rho: 1025, g: 9.81, onWarning };
  const read = (file: string): Buffer => readInput(at(file), `file ${file} the study names`);
  return {
    readText: async (file) => read(file).toString('utf8'),
    readBytes: async (file) => new Uint8Array(read(file)),
    readDatabase: async (file) => {
      const reader = READERS[formatOf(file)];
      if (!reader) throw new VesselHydroError('study.invalid', `cannot read the database "${basename(file)}": the formats are ${Object.keys(READERS).map((k) => `.${k}`).join(' ')}.`, { fileName: at(file) });
      return reader(at(file), options);
    },
    onWarning,
  };
}
