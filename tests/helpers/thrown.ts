// What a call throws, for tests that check an error's class, code, field and message (not only that it throws).
import { expect } from 'vitest';
import { VesselHydroError } from '../../src/errors.js';

/** Runs `run`, expects it to throw a VesselHydroError and returns it; fails the test when nothing is thrown. */
export function thrown(run: () => unknown): VesselHydroError {
  try {
    run();
  } catch (error) {
    expect(error).toBeInstanceOf(VesselHydroError);
    return error as VesselHydroError;
  }
  throw new Error('expected an error');
}
