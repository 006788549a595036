// Seeded mutations of small Cummins databases and options (issue 24): one damping, added-mass, A∞, restoring or
// excitation value replaced by NaN, ±Infinity, 1e300, 0 or its negative, whole tables zeroed, negated or scaled by
// 10^±100, and hostile time steps and kernel durations, for both memories. Every outcome is either a
// VesselHydroError with a cummins.* code and the field, or a model whose 20 s free decay stays finite — never a bare
// RangeError, a silently dropped entry (a NaN entry of the convolution memory) or a NaN model reported as
// "diverged … reduce timeStep".
import { describe, expect, it } from 'vitest';
import { CumminsModel, SeededRandom, VesselHydroError } from '../../src/index.js';
import { smallDatabase, smallDatabaseData, type SmallDatabase } from '../motion/radiation/smallDatabase.js';
import { report } from '../helpers/report.js';

const VALUES = [NaN, Infinity, -Infinity, 1e300, 0, -1];
const STEPS = [0.05, 0.02, 0.1, 1e-300, 1e-7, 0, -0.05, NaN, Infinity, 1e9];
const DURATIONS = [120, 60, 1e9, 3e4, 0, -1, NaN, Infinity, 1e-3];

/** One mutation of the database arrays (see the module comment); returns what it did. */
function mutate(data: SmallDatabase, random: SeededRandom): string {
  const pick = <T>(list: readonly T[]): T => list[Math.floor(random.next() * list.length)]!;
  const period = Math.floor(random.next() * data.periods.length);
  const entry = Math.floor(random.next() * 36);
  const value = pick(VALUES);
  switch (Math.floor(random.next() * 8)) {
    case 0: data.damping[period]![entry] = value === -1 ? -data.damping[period]![entry]! : value; return `damping[${period}][${entry}] = ${value}`;
    case 1: data.addedMass[period]![entry] = value === -1 ? -data.addedMass[period]![entry]! : value; return `addedMass[${period}][${entry}] = ${value}`;
    case 2: data.infinity[entry] = value; return `infinity[${entry}] = ${value}`;
    case 3: data.restoring[entry] = value; return `restoring[${entry}] = ${value}`;
    case 4: data.excitation[Math.floor(random.next() * data.excitation.length)] = value; return `excitation = ${value}`;
    case 5: { const factor = pick([0, -1, 1e100, 1e-100]); for (const b of data.damping) for (let k = 0; k < 36; k++) b[k] = b[k]! * factor; return `damping × ${factor}`; }
    case 6: data.damping[period]![7 * (entry % 6)] = -Math.abs(data.damping[period]![7 * (entry % 6)]!) - 1; return `one negative diagonal damping at ${period}`;
    default: return 'none';
  }
}

describe('CumminsModel on mutated small databases', () => {
  it('100 seeded mutations: a cummins.* VesselHydroError naming the field, or a finite 20 s decay', () => {
    const random = new SeededRandom(20_262_024);
    const started = performance.now();
    const tally = { ran: 0, refused: 0 };
    for (let k = 0; k < 100; k++) {
      const data = smallDatabaseData(10 + Math.floor(random.next() * 7));
      const what = mutate(data, random);
      // The state-space fit costs ~0.1 s; the cheap convolution memory gets most cases.
      const memory = random.next() < 0.3 ? 'state-space' : 'convolution';
      const timeStep = random.next() < 0.8 ? 0.05 : STEPS[Math.floor(random.next() * STEPS.length)]!;
      const kernelDuration = random.next() < 0.8 ? 60 : DURATIONS[Math.floor(random.next() * DURATIONS.length)]!;
      const withInfinity = random.next() < 0.8;
      const label = `case ${k}: ${what}, ${memory}, timeStep ${timeStep}, kernelDuration ${kernelDuration}, A∞ ${withInfinity ? 'given' : 'Ogilvie'}`;
      try {
        const model = new CumminsModel({ database: smallDatabase(data, withInfinity), mass: data.mass, memory, timeStep, kernelDuration, onWarning: () => undefined });
        model.setState({ pose: [0, 0, 0, 0, 0, 0], velocity: [0.1, 0, 0.5, 0.02, 0.01, 0] });
        try {
          model.advance(20);
          expect(Array.from(model.pose).every(Number.isFinite), label).toBe(true);
        } catch (error) {
          // Only a run whose database kept its values (a negative but finite restoring) may diverge; the model then keeps a finite state.
          expect(error, label).toBeInstanceOf(VesselHydroError);
          expect((error as VesselHydroError).code, label).toBe('cummins.diverged');
          expect(what, label).toMatch(/^restoring\[\d+\] = (-Infinity|-1|1e\+300)$|^damping|^addedMass|^infinity/);
          expect(Array.from(model.pose).every(Number.isFinite), label).toBe(true);
        }
        tally.ran++;
      } catch (error) {
        if (!(error instanceof VesselHydroError)) throw new Error(`${label}: ${String(error)}`);
        expect(error.code, label).toMatch(/^cummins\./);
        expect(error.code, label).not.toBe('cummins.diverged');
        expect(error.field, label).toBeTruthy();
        tally.refused++;
      }
    }
    expect(tally.ran).toBeGreaterThan(20);
    expect(tally.refused).toBeGreaterThan(20);
    report(`CumminsModel fuzz: ${tally.ran} ran, ${tally.refused} refused in ${((performance.now() - started) / 1000).toFixed(1)} s`);
    expect(performance.now() - started).toBeLessThan(30_000);
  }, 120_000);
});
