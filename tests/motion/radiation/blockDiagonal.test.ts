/**
 * RadiationStateSpace.blockDiagonal: fits of separate bodies combined into one system — each body's own memory on its
 * diagonal block, nothing between the bodies — and a CumminsModel with it moving like the separate models.
 */
import { describe, expect, it } from 'vitest';
import { CumminsModel, HydroDatabase, RadiationStateSpace, fitRadiationStateSpace } from '../../../src/index.js';
import { thrown } from '../../helpers/thrown.js';
import { cases } from '../cumminsCases.js';
import { analyticDatabase } from './analyticDatabase.js';

/** The n×n row-major matrices `blocks` on the diagonal of one (Σ n)×(Σ n) matrix. */
function blockDiagonalOf(blocks: readonly Float64Array[], n: number): Float64Array {
  const total = blocks.length * n;
  const out = new Float64Array(total * total);
  blocks.forEach((block, b) => {
    for (let i = 0; i < n; i++) for (let j = 0; j < n; j++) out[(b * n + i) * total + b * n + j] = block[i * n + j]!;
  });
  return out;
}

/** Two copies of a 6-DOF database as one 12-DOF database of two bodies that do not interact (no waves: zero excitation). */
function twoBodies(db: HydroDatabase): HydroDatabase {
  const periods = Float64Array.from(db.periods);
  return new HydroDatabase({
    periods,
    headings: Float64Array.from(db.headings),
    dofCount: 12,
    addedMass: Array.from(periods, (_, p) => blockDiagonalOf([db.addedMassRowMajor(p), db.addedMassRowMajor(p)], 6)),
    damping: Array.from(periods, (_, p) => blockDiagonalOf([db.dampingRowMajor(p), db.dampingRowMajor(p)], 6)),
    excitation: new Float64Array(periods.length * db.headings.length * 12 * 2),
    restoring: blockDiagonalOf([db.restoringRowMajor(), db.restoringRowMajor()], 6),
    addedMassInfiniteFrequency: blockDiagonalOf([db.addedMassInfiniteFrequencyFlat!, db.addedMassInfiniteFrequencyFlat!], 6),
  });
}

describe('RadiationStateSpace.blockDiagonal', () => {
  it('FPSO (entrywise) + analytic body (matrix fit): kernel, K̂(iω), B̂, Â and A∞ are each body\'s own on its block, exactly, and zero between them', () => {
    const fpso = fitRadiationStateSpace(cases().fpso.db);
    const analytic = fitRadiationStateSpace(analyticDatabase().db, { form: 'matrix', tolerance: 0.05 });
    expect(fpso.diagnostics.form).toBe('entrywise');
    expect(analytic.sections.length).toBeGreaterThan(0);
    const both = RadiationStateSpace.blockDiagonal([fpso, analytic]);
    expect(both.dofCount).toBe(12);
    expect(both.stateCount).toBe(fpso.stateCount + analytic.stateCount);
    expect(both.maxPoleMagnitude).toBe(Math.max(fpso.maxPoleMagnitude, analytic.maxPoleMagnitude));
    expect(both.tolerance).toBe(0.05);
    expect(Array.from(both.omega)).toEqual([...new Set([...fpso.omega, ...analytic.omega])].sort((a, b) => a - b));
    const times = [0, 0.3, 2, 9, 40];
    const omegas = [0.05, 0.4, 0.9, 1.7, 4];
    for (let i = 0; i < 12; i++) {
      for (let j = 0; j < 12; j++) {
        const bi = Math.floor(i / 6);
        const own = bi === Math.floor(j / 6) ? [fpso, analytic][bi]! : null;
        const [oi, oj] = [i % 6, j % 6];
        expect(both.addedMassInfinity[i * 12 + j]).toBe(own ? own.addedMassInfinity[oi * 6 + oj] : 0);
        for (const t of times) expect(both.kernel(t, i, j)).toBe(own ? own.kernel(t, oi, oj) : 0);
        for (const w of omegas) {
          const k = both.transfer(w, i, j);
          const reference = own ? own.transfer(w, oi, oj) : { re: 0, im: 0 };
          expect([k.re, k.im]).toEqual([reference.re, reference.im]);
          expect(both.damping(w, i, j)).toBe(own ? own.damping(w, oi, oj) : 0);
          expect(both.addedMass(w, i, j)).toBe(own ? own.addedMass(w, oi, oj) : 0);
        }
      }
    }
    // The diagnostics are the worst of the two bodies'.
    expect(both.diagnostics.form).toBe('matrix');
    expect(both.diagnostics.dampingError).toBe(Math.max(fpso.diagnostics.dampingError, analytic.diagnostics.dampingError));
    expect(both.diagnostics.diagonalAddedMassError).toBe(Math.max(fpso.diagnostics.diagonalAddedMassError, analytic.diagnostics.diagonalAddedMassError));
    // A block-diagonal matrix is passive when its blocks are.
    expect(both.matrixPassivity().margin).toBeGreaterThan(-1e-3);
  });

  it('a CumminsModel of two non-interacting FPSOs with the combined fit moves each hull as its own model does (free decay, 10 min, 1e-9 of the amplitude)', () => {
    const { db, mass, stiffness, damping } = cases().fpso;
    const fit = fitRadiationStateSpace(db);
    const flat = (rows: number[][]): Float64Array => Float64Array.from(rows.flat());
    const asRows = (m: Float64Array, n: number): number[][] => Array.from({ length: n }, (_, i) => Array.from(m.subarray(i * n, (i + 1) * n)));
    const double = (rows: number[][]): number[][] => asRows(blockDiagonalOf([flat(rows), flat(rows)], 6), 12);
    const start = [[0.4, -0.2, 0.8, 0.03, -0.01, 0.004], [-0.3, 0.5, -0.6, -0.02, 0.015, -0.006]];
    const together = new CumminsModel({ database: twoBodies(db), mass: double(mass), externalStiffness: double(stiffness), externalDamping: double(damping), radiation: RadiationStateSpace.blockDiagonal([fit, fit]) });
    together.setState({ pose: [...start[0]!, ...start[1]!] });
    const alone = start.map((pose) => {
      const model = new CumminsModel({ database: db, mass, externalStiffness: stiffness, externalDamping: damping, radiation: fit });
      model.setState({ pose });
      return model;
    });
    let worst = 0;
    for (let second = 0; second < 600; second++) {
      together.advance(1);
      for (const model of alone) model.advance(1);
      for (let d = 0; d < 12; d++) worst = Math.max(worst, Math.abs(together.pose[d]! - alone[Math.floor(d / 6)]!.pose[d % 6]!) / 0.8);
    }
    expect(worst).toBeLessThan(1e-9);
    // …and they moved: the memory and the springs act.
    expect(Math.abs(together.pose[2]!)).toBeLessThan(0.8);
  });

  it('rejects an empty list and fits with A∞ from different sources', () => {
    expect(thrown(() => RadiationStateSpace.blockDiagonal([]))).toMatchObject({ code: 'cummins.invalid-option', field: 'fits' });
    const { db } = analyticDatabase();
    const database = fitRadiationStateSpace(db, { form: 'entrywise', tolerance: 1e-3 });
    const ogilvie = fitRadiationStateSpace(db, { form: 'entrywise', tolerance: 0.05, addedMassInfinity: 'ogilvie' });
    const error = thrown(() => RadiationStateSpace.blockDiagonal([database, ogilvie]));
    expect(error).toMatchObject({ code: 'cummins.invalid-option', field: 'fits[1].addedMassInfinitySource' });
    expect(error.message).toBe("RadiationStateSpace.blockDiagonal: fit 1 takes A∞ from 'ogilvie', fit 0 from 'database'; fit all bodies with the same addedMassInfinity option.");
  });
});
