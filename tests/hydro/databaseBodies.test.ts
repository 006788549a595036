import { describe, expect, it } from 'vitest';
import { HydroDatabase } from '../../src/hydro/database.js';
import { VesselHydroError } from '../../src/errors.js';

function database(bodyCount: number, extra: Partial<ConstructorParameters<typeof HydroDatabase>[0]> = {}): HydroDatabase {
  const n = 6 * bodyCount;
  return new HydroDatabase({
    periods: Float64Array.of(5, 10),
    headings: Float64Array.of(0),
    dofCount: n,
    addedMass: [new Float64Array(n * n), new Float64Array(n * n)],
    damping: [new Float64Array(n * n), new Float64Array(n * n)],
    excitation: new Float64Array(2 * 1 * n * 2),
    restoring: new Float64Array(n * n),
    ...extra,
  });
}

describe('HydroDatabase bodies', () => {
  it('defaults to one body per six DOFs, named body 1 …, at the earth origin, without mass', () => {
    const db = database(2);
    expect(db.bodies.map((b) => b.name)).toEqual(['body 1', 'body 2']);
    expect(db.bodies[1]!.origin).toEqual([0, 0, 0]);
    expect(db.bodies[0]!.massMatrix).toBeNull();
  });

  it('keeps the names, origins and mass matrices it is given, with the defaults for what is not given', () => {
    const mass = Array.from({ length: 6 }, (_, i) => Array.from({ length: 6 }, (__, j) => (i === j ? 1e6 : 0)));
    const db = database(2, { bodies: [{ name: 'fpso', origin: [0, 40, 0], massMatrix: mass }, { name: 'shuttle' }] });
    expect(db.bodies[0]).toEqual({ name: 'fpso', origin: [0, 40, 0], massMatrix: mass });
    expect(db.bodies[1]!.origin).toEqual([0, 0, 0]);
    expect(db.bodies[1]!.massMatrix).toBeNull();
  });

  it('withBodies: the same coefficients (shared) with names, origins and masses replaced where given', () => {
    const mass = Array.from({ length: 6 }, (_, i) => Array.from({ length: 6 }, (__, j) => (i === j ? 2e6 : 0)));
    const db = database(2, { bodies: [{ name: 'a', massMatrix: mass }, { name: 'b' }] });
    const moved = db.withBodies([{ origin: [10, 0, 0] }, { name: 'c', origin: [0, -50, 0] }]);
    expect(moved.bodies).toEqual([{ name: 'a', origin: [10, 0, 0], massMatrix: mass }, { name: 'c', origin: [0, -50, 0], massMatrix: null }]);
    expect(moved.excitationInterleaved()).toBe(db.excitationInterleaved());
    expect(db.bodies[0]!.origin).toEqual([0, 0, 0]);
    expect(() => db.withBodies([{}])).toThrow('HydroDatabase.withBodies: 1 bodies given for 2 (dofCount / 6).');
  });

  it('refuses a wrong body count, a repeated name, a bad origin or a mass matrix that is not 6×6, naming the field', () => {
    const bad = (extra: Partial<ConstructorParameters<typeof HydroDatabase>[0]>): VesselHydroError => {
      try {
        database(2, extra);
      } catch (error) {
        return error as VesselHydroError;
      }
      throw new Error('no error');
    };
    expect(bad({ bodies: [{}] }).field).toBe('bodies');
    expect(bad({ bodies: [{ name: 'a' }, { name: 'a' }] }).field).toBe('bodies[1].name');
    expect(bad({ bodies: [{ origin: [0, Number.NaN, 0] }, {}] }).field).toBe('bodies[0].origin');
    expect(bad({ bodies: [{}, { massMatrix: [[1]] }] }).field).toBe('bodies[1].massMatrix');
    expect(bad({ bodies: [{}, {}] , dofCount: 7 } as never).code).toBe('hydro.invalid-data');
  });
});
