// The twin's one error class (src/twin/errors.ts): a TwinError is a VesselHydroError with code `twin.<what>` and
// where it was found — a field, or a measurement file's name, line and column.
import { describe, expect, it } from 'vitest';
import { VesselHydroError } from '../../src/errors.js';
import { TwinError } from '../../src/twin/errors.js';
import { readFileSync } from 'node:fs';
import { resolve } from 'node:path';
import { filesUnder, repoRoot } from '../helpers/files.js';

describe('TwinError', () => {
  it('carries code twin.<what>, its message and the field; its name is TwinError; it is a VesselHydroError', () => {
    const e = new TwinError('invalid-option', 'f: x must be positive, got -1.', 'x');
    expect(e).toBeInstanceOf(VesselHydroError);
    expect(e).toBeInstanceOf(Error);
    expect([e.name, e.code, e.message, e.field, e.fileName, e.line, e.column]).toEqual(['TwinError', 'twin.invalid-option', 'f: x must be positive, got -1.', 'x', undefined, undefined, undefined]);
    expect(new TwinError('no-channels', 'none.').field).toBeUndefined();
  });

  it('inFile: "<file>, line <n>: <reason>" with file, line and column; "<file>: <reason>" for line 0', () => {
    const e = TwinError.inFile('csv-number', 'ship.csv', 3, "column 3 is 'x', not a number.", 7);
    expect(e).toBeInstanceOf(VesselHydroError);
    expect([e.code, e.message, e.fileName, e.line, e.column, e.field]).toEqual(['twin.csv-number', "ship.csv, line 3: column 3 is 'x', not a number.", 'ship.csv', 3, 7, undefined]);
    const whole = TwinError.inFile('csv-empty', 'ship.csv', 0, 'no header line.');
    expect([whole.message, whole.line, whole.column]).toEqual(['ship.csv: no header line.', 0, undefined]);
  });
});

describe('every twin.* error is a TwinError', () => {
  it('records, streams and the twin readers throw no other class for a twin.* code (source scan)', () => {
    const other = filesUnder('src/twin').flatMap((path) => readFileSync(resolve(repoRoot, path), 'utf8').split('\n').map((line, i) => ({ path, line, i })))
      .filter(({ line }) => /new (?!TwinError)\w*Error\(\s*['`]twin\./.test(line))
      .map(({ path, i }) => `${path}:${i + 1}`);
    expect(other).toEqual([]);
  });

});
