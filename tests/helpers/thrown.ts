// What a call throws, for tests that check an error's class, code, field and message (not only that it throws).
import { expect } from 'vitest';
import { VesselHydroError } from '../../src/errors.js';

/**
 * Runs `run`, expects it to throw an instance of `kind` (default VesselHydroError) and returns it; fails the test
 * when nothing is thrown.
 */
export function thrown<E extends Error = VesselHydroError>(run: () => unknown, kind: abstract new (...args: never[]) => E = VesselHydroError as unknown as abstract new (...args: never[]) => E): E {
  try {
    run();
  } catch (error) {
    expect(error).toBeInstanceOf(kind);
    return error as E;
  }
  throw new Error(`expected a ${kind.name}`);
}
