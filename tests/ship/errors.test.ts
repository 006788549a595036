/** Ship-layer errors are VesselHydroErrors: SpecError keeps its JSON path and puts it into `field` too. */
import { describe, expect, it } from 'vitest';
import { SpecError, VesselHydroError } from '../../src/index.js';
import { validateShipSpec } from '../../src/ship/specValidation.js';

describe('SpecError', () => {
  it('is a VesselHydroError with code spec.invalid and field = path', () => {
    let caught: unknown;
    try {
      validateShipSpec({ structure: { hull: { attributes: { LOA: -1, BOA: 10, Depth: 5 } } } }, { fileName: 'bad.json' });
    } catch (error) {
      caught = error;
    }
    expect(caught).toBeInstanceOf(SpecError);
    expect(caught).toBeInstanceOf(VesselHydroError);
    const error = caught as SpecError;
    expect(error.field).toBe(error.path);
    expect([error.code, error.fileName, error.line]).toEqual(['spec.invalid', 'bad.json', undefined]);
    expect(error.message.startsWith(`bad.json: ${error.path}: `)).toBe(true);
  });

  it('validateShipSpec takes values: a JSON string is not a spec object', () => {
    expect(() => validateShipSpec('{"structure": {}}')).toThrow('(root): must be a JSON object with structure, baseObjects and derivedObjects (found "{\\"structure\\": {}}").');
  });
});
