/** Lookup by value and by DOF name on HydroDatabase and RaoTable, and the one definition of the DOF names. */
import { describe, expect, it } from 'vitest';
import { DOF_NAMES, DOF_UNITS, dofIndex, dofLabel, dofName, HydroDatabase, RaoTable, VesselHydroError, dofChannel } from '../../src/index.js';
import { dofFromName, dofUnit } from '../../src/hydro/dofs.js';
import { thrown } from '../helpers/thrown.js';

const n = 12; // two bodies
const periods = Float64Array.from([4, 8, 12]);
const headings = Float64Array.from([0, Math.PI / 2, Math.PI]);
/** A(T)_ij = 1000·T + 10·i + j, B = −A, X(T, β)_d = (T + β, d), C_ij = 100·i + j: every entry says where it is. */
function database(): HydroDatabase {
  const matrix = (T: number, sign: number) => Float64Array.from({ length: n * n }, (_, k) => sign * (1000 * T + 10 * Math.floor(k / n) + (k % n)));
  const excitation = new Float64Array(periods.length * headings.length * n * 2);
  periods.forEach((T, ip) => headings.forEach((beta, ih) => {
    for (let d = 0; d < n; d++) {
      excitation[2 * ((ip * headings.length + ih) * n + d)] = T + beta;
      excitation[2 * ((ip * headings.length + ih) * n + d) + 1] = d;
    }
  }));
  return new HydroDatabase({
    periods, headings, dofCount: n,
    addedMass: Array.from(periods, (T) => matrix(T, 1)),
    damping: Array.from(periods, (T) => matrix(T, -1)),
    excitation,
    restoring: Float64Array.from({ length: n * n }, (_, k) => 100 * Math.floor(k / n) + (k % n)),
  });
}

describe('DOF names, defined once', () => {
  it('names, units, indices of several bodies and file spellings', () => {
    expect(DOF_NAMES).toEqual(['surge', 'sway', 'heave', 'roll', 'pitch', 'yaw']);
    expect(DOF_UNITS).toEqual(['m', 'm', 'm', 'rad', 'rad', 'rad']);
    expect([dofIndex('heave'), dofIndex('roll', 1), dofIndex('yaw', 2)]).toEqual([2, 9, 17]);
    expect([dofName(9), dofUnit(9), dofUnit(2)]).toEqual(['roll', 'rad', 'm']);
    expect([dofFromName('heave'), dofFromName('Heave2'), dofFromName('heave0'), dofFromName('hull')]).toEqual([2, 8, undefined, undefined]);
    expect([dofLabel(2, 6), dofLabel(9, 12)]).toEqual(['heave', 'body 1 roll']);
    // The response channels take their names from the same list.
    expect([dofChannel(4, 6).name, dofChannel(9, 12).name]).toEqual(['pitch', 'body 1 roll']);
    const bad = thrown(() => dofIndex('heave', 2, 2));
    expect([bad.code, bad.field, bad.message]).toEqual(['dof.invalid-body', 'body', 'dofIndex: body must be 0 … 1, got 2.']);
    expect(thrown(() => dofIndex('heav' as 'heave')).message).toBe("dofIndex: 'heav' is not a DOF; use one of surge, sway, heave, roll, pitch, yaw.");
  });
});

describe('HydroDatabase lookup by value and named DOF', () => {
  const db = database();

  it('says which axis is which and finds periods, frequencies and headings by value', () => {
    expect(db.axes).toEqual({ excitation: ['period', 'heading', 'dof'], matrices: ['period', 'dof', 'dof'] });
    expect([db.periodIndex(8), db.periodIndex(8.000001), db.periodIndex(12, { tolerance: 0 })]).toEqual([1, 1, 2]);
    expect(db.omegaIndex((2 * Math.PI) / 4)).toBe(0);
    expect(db.omegas[2]).toBeCloseTo((2 * Math.PI) / 12, 15);
    // Headings compare on the circle: −π is π, 2π is 0.
    expect([db.headingIndex(Math.PI / 2), db.headingIndex(-Math.PI), db.headingIndex(2 * Math.PI)]).toEqual([1, 2, 0]);
  });

  it('throws naming the nearest grid values when a value is absent', () => {
    const period = thrown(() => db.periodIndex(9));
    expect([period.code, period.field]).toEqual(['hydro.value-not-found', 'period']);
    expect(period.message).toBe('HydroDatabase.periodIndex: period 9 s is not on the grid; the nearest are 8 s (index 1) and 12 s (index 2). Interpolate, or pick a grid value.');
    expect(thrown(() => db.headingIndex((100 * Math.PI) / 180)).message).toBe('HydroDatabase.headingIndex: heading 100 ° is not on the grid; the nearest are 90 ° (index 1) and 180 ° (index 2). Interpolate, or pick a grid value.');
    expect(thrown(() => db.periodIndex(8.1, { tolerance: 1e-3 })).field).toBe('period');
  });

  it('reads entries by period value and DOF names, equal to the index access', () => {
    expect(db.dofIndex('pitch', 1)).toBe(10);
    expect(db.addedMassAt(8, 'heave', 'pitch')).toBe(8000 + 20 + 4);
    expect(db.addedMassAt(8, 'heave', 'pitch')).toBe(db.addedMass(1)[2]![4]);
    expect(db.dampingAt(12, { name: 'roll', body: 1 }, 'sway')).toBe(-(12000 + 90 + 1));
    expect(db.restoringAt('heave', { name: 'heave', body: 1 })).toBe(208);
    expect(db.excitationAt(4, Math.PI, { name: 'yaw', body: 1 })).toEqual({ re: 4 + Math.PI, im: 11 });
    expect(db.excitationAt(4, Math.PI, 11)).toEqual(db.excitation(0, 2)[11]);
    const dof = thrown(() => db.addedMassAt(8, 12, 0));
    expect([dof.code, dof.message]).toEqual(['hydro.index-out-of-range', 'HydroDatabase: dof 12 outside 0..11.']);
    expect(thrown(() => db.addedMass(3)).message).toBe('HydroDatabase: period index 3 outside 0..2.');
  });
});

describe('RaoTable lookup by value and named DOF', () => {
  const values = new Float64Array(periods.length * headings.length * 6 * 2);
  for (let k = 0; k < values.length; k += 2) values[k] = k / 2;
  const table = new RaoTable({ periods, headings, dofCount: 6, values });

  it('valueAt equals value at the grid indices; omegas and axes are stated', () => {
    expect(table.axes).toEqual(['period', 'heading', 'dof']);
    expect(Array.from(table.omegas)).toEqual([2 * Math.PI / 4, 2 * Math.PI / 8, 2 * Math.PI / 12]);
    expect(table.valueAt(8, Math.PI / 2, 'heave')).toEqual({ re: (1 * 3 + 1) * 6 + 2, im: 0 });
    expect(table.valueAt(8, Math.PI / 2, 'heave')).toEqual(table.value(1, 1, 2));
    expect([table.periodIndex(12), table.omegaIndex(2 * Math.PI / 12), table.headingIndex(3 * Math.PI), table.dofIndex('yaw')]).toEqual([2, 2, 2, 5]);
    expect(thrown(() => table.periodIndex(5)).message).toBe('RaoTable.periodIndex: period 5 s is not on the grid; the nearest are 4 s (index 0) and 8 s (index 1). Interpolate, or pick a grid value.');
    expect(thrown(() => table.dofIndex('heave', 1)).code).toBe('dof.invalid-body');
  });
});
