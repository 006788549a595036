/** The kinds of study the `study` command knows by name (a study file can also name a kind module of its own). */
import type { StudyKind } from './kind.js';

/** Built-in kinds by their name in the study file (`kind: time-domain`). */
export const STUDY_KINDS: Readonly<Record<string, StudyKind<unknown>>> = Object.freeze({});
