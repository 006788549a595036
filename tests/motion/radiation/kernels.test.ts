/**
 * Retardation kernels: the kernel's cosine transform gives the table damping back, and A(ω) follows from A∞ and the
 * kernel (Ogilvie's relations) on a consistent (analytic) case.
 */
import { describe, expect, it } from 'vitest';
import { radiationKernels } from '../../../src/index.js';
import { cases } from '../cumminsCases.js';
import { analyticDatabase } from './analyticDatabase.js';

describe('radiation kernels', () => {
  it('FPSO: B(ω) recovered from K(t) = (2/π)∫B cos ωt dω within 1 % of each entry\'s peak', () => {
    const { db } = cases().fpso;
    const kernels = radiationKernels(db, { duration: 200 });
    let worst = 0;
    for (let i = 0; i < 6; i++) {
      for (let j = 0; j < 6; j++) {
        let peak = 0;
        for (let p = 0; p < db.periods.length; p++) peak = Math.max(peak, Math.abs(db.dampingRowMajor(p)[6 * i + j]!));
        if (peak < 1e-3 * Math.abs(db.dampingRowMajor(10)[6 * i + i]!)) continue;
        for (let p = 0; p < db.periods.length; p++) worst = Math.max(worst, Math.abs(kernels.dampingFromKernel(db.omegas[p]!, i, j) - db.dampingRowMajor(p)[6 * i + j]!) / peak);
      }
    }
    expect(worst).toBeLessThan(0.01);
  });

  it('analytic kernel: B within 1 %, A from A∞ and K within 2 %, Ogilvie A∞ within 2 % of the true one', () => {
    const { db, infinity } = analyticDatabase();
    const kernels = radiationKernels(db, { duration: 200 });
    const ogilvie = radiationKernels(db, { duration: 200, addedMassInfinity: 'ogilvie' });
    let peakB = 0;
    let peakA = 0;
    for (let p = 0; p < db.periods.length; p++) {
      peakB = Math.max(peakB, db.dampingRowMajor(p)[0]!);
      peakA = Math.max(peakA, Math.abs(db.addedMassRowMajor(p)[0]!));
    }
    for (let p = 0; p < db.periods.length; p++) {
      const w = db.omegas[p]!;
      expect(Math.abs(kernels.dampingFromKernel(w, 0, 0) - db.dampingRowMajor(p)[0]!) / peakB).toBeLessThan(0.01);
      expect(Math.abs(kernels.addedMassFromKernel(w, 0, 0) - db.addedMassRowMajor(p)[0]!) / peakA).toBeLessThan(0.02);
    }
    expect(Math.abs(ogilvie.addedMassInfinity[0]! / infinity - 1)).toBeLessThan(0.02);
  });
});
