/**
 * The tolerances the validation page states, imported from the modules the tests assert them from
 * (tests/<area>/tolerances.ts): the page shows the number a test checks, and rewording a test changes nothing here.
 */
import { FREE_DECAY, RAO_VS_BEM } from '../../tests/motion/tolerances.js';
import { MOORPY } from '../../tests/mooring/tolerances.js';
import { HYDROSTATICS } from '../../tests/ship/tolerances.js';
import { SPECTRA } from '../../tests/environment/tolerances.js';
import { BEM_SPEC_HULL } from '../../tests/hydro/tolerances.js';

/** Each group of tolerances with the module that holds it and the test that asserts it (paths from the repository root). */
export const TOLERANCE_GROUPS = {
  RAO_VS_BEM: { values: RAO_VS_BEM, module: 'tests/motion/tolerances.ts', test: 'tests/motion/frequency.test.ts' },
  FREE_DECAY: { values: FREE_DECAY, module: 'tests/motion/tolerances.ts', test: 'tests/motion/fossen.test.ts' },
  MOORPY: { values: MOORPY, module: 'tests/mooring/tolerances.ts', test: 'tests/mooring/moorpy.test.ts' },
  HYDROSTATICS: { values: HYDROSTATICS, module: 'tests/ship/tolerances.ts', test: 'tests/ship/hydrostatics.test.ts' },
  SPECTRA: { values: SPECTRA, module: 'tests/environment/tolerances.ts', test: 'tests/environment/spectra.test.ts' },
  BEM_SPEC_HULL: { values: BEM_SPEC_HULL, module: 'tests/hydro/tolerances.ts', test: 'tests/hydro/bemSpecHull.test.ts' },
} as const;

type Groups = typeof TOLERANCE_GROUPS;

/** A tolerance with where it comes from. */
export interface Tolerance {
  /** The bound (relative, or degrees for a phase). */
  value: number;
  /** Its name in the test's module, e.g. `RAO_VS_BEM.amplitude`. */
  name: string;
  /** The module that exports it, e.g. `tests/motion/tolerances.ts`. */
  module: string;
  /** The test that asserts it, e.g. `tests/motion/frequency.test.ts`. */
  test: string;
}

/** The tolerance `group.key` as the tests assert it. */
export function tolerance<G extends keyof Groups>(group: G, key: keyof Groups[G]['values'] & string): Tolerance {
  const g = TOLERANCE_GROUPS[group];
  return { value: (g.values as Record<string, number>)[key]!, name: `${group}.${key}`, module: g.module, test: g.test };
}
