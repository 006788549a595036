// Helpers of the panel-method study tests: a load context over the repository's files, a Study as parseStudy gives
// it, and the cells of its grid.
import { readFileSync } from 'node:fs';
import { join, resolve } from 'node:path';
import type { Study, StudyCell, StudyLoadContext } from '../../../src/simulation/study/kind.js';
import type { HydroWarning } from '../../../src/warnings.js';

const root = resolve(import.meta.dirname, '../../..');

/** A load context over the repository's files (paths relative to its root, as a study file at the root sees them). */
export function fileContext(files: Record<string, string> = {}, warnings: HydroWarning[] = []): StudyLoadContext {
  const read = (path: string): Buffer => (path in files ? Buffer.from(files[path]!) : readFileSync(join(root, path)));
  return {
    readText: async (path) => read(path).toString('utf8'),
    readBytes: async (path) => new Uint8Array(read(path)),
    readDatabase: async () => {
      throw new Error('not used');
    },
    onWarning: (w) => warnings.push(w),
  };
}

/** A study as parseStudy gives it. */
export function bemStudyOf(axes: Record<string, (number | string)[]>, caseBlock: Record<string, unknown>): Study {
  return { name: 'bem-test', kind: 'bem', seed: 1, axes: Object.entries(axes).map(([name, values]) => ({ name, values })), case: caseBlock, statistics: undefined, criteria: undefined, fileName: 'study.json', digest: 'test' };
}

/** The cells of a study, row-major over its axes (the first axis slowest). */
export function cellsOf(study: Study): StudyCell[] {
  const cells: StudyCell[] = [];
  const total = study.axes.reduce((n, a) => n * a.values.length, 1);
  for (let index = 0; index < total; index++) {
    const values: Record<string, number | string> = {};
    let rest = index;
    for (let k = study.axes.length - 1; k >= 0; k--) {
      const axis = study.axes[k]!;
      values[axis.name] = axis.values[rest % axis.values.length]!;
      rest = Math.floor(rest / axis.values.length);
    }
    cells.push({ index, values, seed: 1000 + index });
  }
  return cells;
}

