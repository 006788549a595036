// Issue 24: CumminsModel validates its database and options at construction. Non-finite damping or added mass was
// dropped from the convolution memory (heave after 30 s −0.637 m instead of 0.028 m) or turned the fit into a NaN
// model reported as `cummins.diverged … reduce timeStep`; all-zero damping fitted for seconds into a NaN model;
// damping negated at every period was accepted (the decay's energy grew 57-fold); timeStep 1e-300 and
// kernelDuration 1e9 were bare RangeErrors. Each case here is the regression of one of those, on a small database
// with a known memory (tests/motion/radiation/smallDatabase.ts).
import { describe, expect, it } from 'vitest';
import { CumminsModel, fitRadiationStateSpace, radiationKernels, type HydroWarning } from '../../src/index.js';
import { thrown } from '../helpers/thrown.js';
import { smallDatabase, smallDatabaseData } from './radiation/smallDatabase.js';

const MEMORIES = ['state-space', 'convolution'] as const;

describe('CumminsModel refuses a database with non-finite coefficients, naming the period and the entry', () => {
  for (const memory of MEMORIES) {
    it(`NaN damping and Infinity added mass (${memory} memory): cummins.invalid-database, not a silently dropped entry or a NaN model`, () => {
      const data = smallDatabaseData();
      data.damping[5]![2 * 6 + 2] = NaN;
      const e = thrown(() => new CumminsModel({ database: smallDatabase(data), mass: data.mass, memory }));
      expect([e.code, e.field]).toEqual(['cummins.invalid-database', 'database.damping[5][2][2]']);
      expect(e.message).toBe(`CumminsModel: damping heave – heave at period ${data.periods[5]!.toPrecision(6)} s (period index 5) is NaN; every added-mass and damping entry must be a finite number (check the file or the solver run the database came from).`);
      const other = smallDatabaseData();
      other.addedMass[3]![1] = Infinity;
      const a = thrown(() => new CumminsModel({ database: smallDatabase(other), mass: other.mass, memory }));
      expect([a.code, a.field]).toEqual(['cummins.invalid-database', 'database.addedMass[3][0][1]']);
    });
  }
  it('radiationKernels and fitRadiationStateSpace refuse them the same way (one check for every path), and a NaN A∞, restoring or excitation too', () => {
    const data = smallDatabaseData();
    data.damping[0]![0] = -Infinity;
    const db = smallDatabase(data);
    expect(thrown(() => radiationKernels(db)).field).toBe('database.damping[0][0][0]');
    expect(thrown(() => fitRadiationStateSpace(db)).field).toBe('database.damping[0][0][0]');
    const inf = smallDatabaseData();
    inf.infinity[14] = NaN;
    expect(thrown(() => new CumminsModel({ database: smallDatabase(inf), mass: inf.mass })).field).toBe('database.addedMassInfiniteFrequency[2][2]');
    const restoring = smallDatabaseData();
    restoring.restoring[21] = NaN;
    expect(thrown(() => new CumminsModel({ database: smallDatabase(restoring), mass: restoring.mass })).field).toBe('database.restoring[3][3]');
    const excitation = smallDatabaseData();
    excitation.excitation[7 * 12 + 5] = Infinity;
    const x = thrown(() => new CumminsModel({ database: smallDatabase(excitation), mass: excitation.mass }));
    expect([x.code, x.field]).toEqual(['cummins.invalid-database', 'database.excitation[7][0][2]']);
  });
});

describe('zero damping is handled exactly: no memory, no fit', () => {
  for (const memory of MEMORIES) {
    it(`all-zero damping (${memory} memory): no memory states or kernel entries, and the decay is the undamped oscillator x = v₀/ω sin ωt`, () => {
      const data = smallDatabaseData();
      for (const b of data.damping) b.fill(0);
      for (const a of data.addedMass) a.set(data.infinity);
      const started = performance.now();
      const model = new CumminsModel({ database: smallDatabase(data), mass: data.mass, memory });
      expect(performance.now() - started).toBeLessThan(2000);
      if (memory === 'state-space') {
        expect(model.radiation!.entries.length + model.radiation!.sections.length).toBe(0);
        expect(model.radiation!.diagnostics.dampingError).toBe(0);
      } else {
        expect(model.kernels!.values.every((v) => v === 0)).toBe(true);
      }
      const v0 = [0, 0, 0.5, 0.02, 0.01, 0];
      model.setState({ pose: [0, 0, 0, 0, 0, 0], velocity: v0 });
      model.advance(30);
      for (const d of [2, 3, 4]) {
        const omega = Math.sqrt(data.restoring[7 * d]! / (data.mass[d]![d]! + data.infinity[7 * d]!));
        const exact = (v0[d]! / omega) * Math.sin(omega * 30);
        expect(Math.abs(model.pose[d]! - exact), `dof ${d}`).toBeLessThan(1e-6 * (v0[d]! / omega));
      }
    });
  }
});

describe('one DOF without damping (the others with)', () => {
  for (const form of ['entrywise', 'matrix'] as const) {
    it(`${form} fit: finite, and the undamped DOF (yaw) moves as x = v₀/ω sin ωt`, () => {
      const data = smallDatabaseData();
      for (const b of data.damping) b[35] = 0;
      for (const a of data.addedMass) a[35] = data.infinity[35]!;
      const db = smallDatabase(data);
      const model = new CumminsModel({ database: db, mass: data.mass, radiation: fitRadiationStateSpace(db, { form }) });
      model.setState({ pose: [0, 0, 0, 0, 0, 0], velocity: [0.1, 0, 0.5, 0.02, 0.01, 0.01] });
      model.advance(20);
      expect(Array.from(model.pose).every(Number.isFinite)).toBe(true);
      const omega = Math.sqrt(data.restoring[35]! / (data.mass[5]![5]! + data.infinity[35]!));
      expect(Math.abs(model.pose[5]! - (0.01 / omega) * Math.sin(omega * 20))).toBeLessThan(1e-8);
    });
  }
});

describe('negative diagonal damping', () => {
  it('negated at every period: cummins.negative-damping for both memories and the public fits (it was accepted and the decay gained energy)', () => {
    const data = smallDatabaseData();
    for (const b of data.damping) for (let k = 0; k < 36; k++) b[k] = -b[k]!;
    const db = smallDatabase(data);
    for (const memory of MEMORIES) {
      const e = thrown(() => new CumminsModel({ database: db, mass: data.mass, memory }));
      expect([e.code, e.field]).toEqual(['cummins.negative-damping', 'database.damping[0][0]']);
      expect(e.message).toMatch(/^CumminsModel: the radiation damping of surge is negative at 16 of the database's 16 periods \(down to -[0-9.]+e\+[0-9]+, at most 0\.000e\+0 above zero\); radiation damping is not negative over the band: check the sign convention/);
    }
    expect(thrown(() => radiationKernels(db)).code).toBe('cummins.negative-damping');
    expect(thrown(() => fitRadiationStateSpace(db)).code).toBe('cummins.negative-damping');
  });
  it('negative at one period (a BEM artefact): a cummins.negative-damping warning naming the DOF, the count and the period, and a model', () => {
    const data = smallDatabaseData();
    data.damping[15]![2 * 7] = -0.05 * data.damping[15]![2 * 7]! - 1e3;
    for (const memory of MEMORIES) {
      const warnings: HydroWarning[] = [];
      const model = new CumminsModel({ database: smallDatabase(data), mass: data.mass, memory, onWarning: (w) => warnings.push(w) });
      expect(model.dofCount).toBe(6);
      expect(warnings.map((w) => w.code)).toEqual(['cummins.negative-damping']);
      expect(warnings[0]!.message).toMatch(new RegExp(`^CumminsModel: the radiation damping of heave is negative at 1 of 16 periods \\(down to -[0-9.]+e\\+[0-9]+ at 40\\.00 s\\), usually a BEM artefact`));
      expect(warnings[0]!.message).toContain(memory === 'state-space' ? 'the state-space fit takes it as zero there' : 'the convolution kernel uses it as it is');
    }
  });
});

describe('step and kernel bounds (documented in docs/TIME_DOMAIN.md)', () => {
  const data = smallDatabaseData();
  const db = smallDatabase(data);
  it('timeStep 1e-300 is cummins.invalid-option below the 1e-6 s bound (it was a bare RangeError or a run that never ends)', () => {
    for (const memory of MEMORIES) {
      const e = thrown(() => new CumminsModel({ database: db, mass: data.mass, memory, timeStep: 1e-300 }));
      expect([e.code, e.field, e.message]).toEqual(['cummins.invalid-option', 'timeStep', 'CumminsModel: timeStep 1e-300 s is below the smallest step of 0.000001 s (wave and body periods are tenths of a second and more); use a step of about a twentieth of the shortest period.']);
    }
  });
  it('kernelDuration 1e9 s is cummins.invalid-option with the memory estimate (it was a bare RangeError), as is a duration beyond 2e7 kernel values in radiationKernels', () => {
    const e = thrown(() => new CumminsModel({ database: db, mass: data.mass, memory: 'convolution', kernelDuration: 1e9 }));
    expect([e.code, e.field]).toEqual(['cummins.invalid-option', 'kernelDuration']);
    expect(e.message).toBe('CumminsModel: kernelDuration 1000000000 s at timeStep 0.05 s needs 2.00e+10 kernel samples × 36 entries = 7.20e+11 values (5.76e+6 MB), above the bound of 2e+7 values (160 MB); shorten kernelDuration (the radiation memory of a hull dies out within minutes), lengthen timeStep, or use the state-space memory.');
    // 2e7 / 36 = 555 555 samples: 27 777 s at 0.05 s is the last duration accepted.
    expect(thrown(() => radiationKernels(db, { duration: 27_800 })).field).toBe('duration');
    for (const kernelDuration of [NaN, -1, Infinity]) expect(thrown(() => new CumminsModel({ database: db, mass: data.mass, memory: 'convolution', kernelDuration })).field).toBe('kernelDuration');
  });
});
