/**
 * Linear limit of the CumminsModel: with linear springs (horizontal springs and a linear hawser, externalStiffness)
 * and linear damping, the steady state in a regular wave equals the frequency-domain RAO of solveRaos (an independent
 * solve of Eq. 5 at the table's frequency), for the FPSO at five periods including the resonances.
 */
import { describe, expect, it } from 'vitest';
import { naturalPeriod } from '../../src/index.js';
import { cases, linearLimitErrors, type Case } from './cumminsCases.js';
import { report } from '../helpers/report.js';

/**
 * The bound: 1 % in amplitude and 2° in phase. The response at a lightly damped resonance is as accurate as the
 * fitted damping there, so the linear-limit run fits the memory to 0.6 % (up to 40 states per entry): 0.79 % and
 * 0.83° reached. With the default 2 % fit the same run reaches 1.45 % and 2.01° (roll at its resonance follows the
 * 2 % error of B44 there), checked below against 2 % and 2.5° so that a worse default fit shows. The 12-DOF
 * side-by-side linear limit (with the passive matrix fit) is in cummins.matrix.test.ts.
 */
const LINEAR_AMPLITUDE = 0.01;
const LINEAR_PHASE_DEG = 2;
const DEFAULT_FIT_AMPLITUDE = 0.02;
const DEFAULT_FIT_PHASE_DEG = 2.5;

function check(c: Case, periodsToTest: number[], headingDeg: number, memory: 'state-space' | 'convolution', fit: { tolerance: number; maxOrder?: number }, bounds: { amplitude: number; phaseDeg: number }): void {
  const worst = [0, 0];
  for (const { period, dof, ratio, phaseDeg } of linearLimitErrors(c, periodsToTest, headingDeg, { memory, fit })) {
    worst[0] = Math.max(worst[0]!, Math.abs(ratio - 1));
    worst[1] = Math.max(worst[1]!, Math.abs(phaseDeg));
    expect(Math.abs(ratio - 1), `${c.name} T = ${period} s DOF ${dof} amplitude ratio ${ratio}`).toBeLessThan(bounds.amplitude);
    expect(Math.abs(phaseDeg), `${c.name} T = ${period} s DOF ${dof} phase`).toBeLessThan(bounds.phaseDeg);
  }
  report(`${c.name} (${memory}): largest amplitude error ${(100 * worst[0]!).toFixed(3)} %, phase ${worst[1]!.toFixed(3)}°`);
}

function fpsoPeriods(): number[] {
  const { fpso } = cases();
  const table = Array.from(fpso.db.periods);
  const nearest = (t: number): number => table.reduce((a, b) => (Math.abs(b - t) < Math.abs(a - t) ? b : a));
  const resonances = [2, 3, 4].map((d) => nearest(naturalPeriod(fpso.db, fpso.mass, d)));
  return [...new Set([nearest(7), ...resonances, nearest(14), nearest(20)])];
}

describe('CumminsModel linear limit equals solveRaos', () => {
  it('FPSO, 150°: five periods including the heave, roll and pitch resonances within 1 % and 2° (memory fitted to 0.6 %)', () => {
    const periods = fpsoPeriods();
    report(`FPSO periods ${periods.join(', ')}`);
    check(cases().fpso, periods, 150, 'state-space', { tolerance: 0.006, maxOrder: 40 }, { amplitude: LINEAR_AMPLITUDE, phaseDeg: LINEAR_PHASE_DEG });
  });

  it('FPSO, 150°: the same with the default 2 % fit stays within 2 % and 2.5°', () => {
    check(cases().fpso, fpsoPeriods(), 150, 'state-space', { tolerance: 0.02 }, { amplitude: DEFAULT_FIT_AMPLITUDE, phaseDeg: DEFAULT_FIT_PHASE_DEG });
  });
});
