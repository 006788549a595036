/** The kinds of study the `study` command knows by name (a study file can also name a kind module of its own). */
import { bemStudy } from './bem.js';
import type { StudyKind } from './kind.js';
import { timeDomainStudy } from './timeDomain.js';

/** Built-in kinds by their name in the study file (`kind: time-domain`, `kind: bem`). */
export const STUDY_KINDS: Readonly<Record<string, StudyKind<unknown>>> = Object.freeze({
  [timeDomainStudy.name]: timeDomainStudy as StudyKind<unknown>,
  [bemStudy.name]: bemStudy as StudyKind<unknown>,
});
