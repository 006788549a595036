/**
 * One entry of the entrywise fit in pole–residue form, K̂_ij(s) = Σ r/(s − p) over real poles and complex-conjugate
 * pairs: its transfer function K̂(iω) and its impulse response, the retardation kernel K̂(t) = Σ r e^{pt}.
 */
import type { Complex } from '../../math/complex.js';

/** One fitted entry K̂_ij(s) = Σ r/(s − p) over real poles and complex pairs (each pair counted once, its conjugate implied). */
export interface RadiationFitEntry {
  /** Row i: the DOF that feels the force. */
  readonly row: number;
  /** Column j: the DOF whose velocity drives it. */
  readonly col: number;
  /** Number of states (real poles + 2 × pairs). */
  readonly order: number;
  /** Real poles [1/s], negative. */
  readonly realPoles: Float64Array;
  /** Their residues [kg/s²…]. */
  readonly realResidues: Float64Array;
  /** Complex poles with positive imaginary part, interleaved (re, im) [1/s]; the conjugates are implied. */
  readonly pairPoles: Float64Array;
  /** Their residues, interleaved (re, im) [kg/s²…]; the conjugate pole has the conjugate residue. */
  readonly pairResidues: Float64Array;
  /**
   * Correction d [kg, kg·m, kg·m²] of A∞_ij found with the fit (the direct term d·s of K̂; Perez & Fossen 2009 estimate
   * A∞ with the fit when the database value does not go with the tabulated damping); zero when A∞ is taken as given.
   * It is included in {@link RadiationStateSpace.addedMassInfinity}.
   */
  readonly addedMassCorrection: number;
  /** Whether Re K̂(iω) ≥ 0 held on the check grid (always true for off-diagonal entries, which need not be passive alone). */
  readonly passive: boolean;
  /** Root-mean-square error of B̂ over the table, relative to s_B (module comment of fit.ts): the measure the order is chosen by. */
  readonly dampingError: number;
  /** Root-mean-square error of Â over the table, relative to s_A. */
  readonly addedMassError: number;
  /** Largest error of B̂ over the table, relative to s_B (for information: single noisy table points dominate it). */
  readonly dampingMaxError: number;
  /** Largest error of Â over the table, relative to s_A. */
  readonly addedMassMaxError: number;
}

/** An entry before its errors are known. */
export type FitEntryCore = Omit<RadiationFitEntry, 'passive' | 'dampingError' | 'addedMassError' | 'dampingMaxError' | 'addedMassMaxError'>;

/** K̂(iω) of the entry's poles and residues, without the direct term [kg/s …] at ω [rad/s], a new Complex. */
export function entryTransfer(e: FitEntryCore, omega: number): Complex {
  let re = 0;
  let im = 0;
  for (let k = 0; k < e.realPoles.length; k++) {
    // r / (iω − a)
    const a = e.realPoles[k]!;
    const d = a * a + omega * omega;
    re += (-a * e.realResidues[k]!) / d;
    im += (-omega * e.realResidues[k]!) / d;
  }
  for (let k = 0; k < e.pairPoles.length; k += 2) {
    const pr = e.pairPoles[k]!;
    const pi = e.pairPoles[k + 1]!;
    const rr = e.pairResidues[k]!;
    const ri = e.pairResidues[k + 1]!;
    for (const sign of [1, -1]) {
      // (rr + i·sign·ri) / (iω − (pr + i·sign·pi))
      const dr = -pr;
      const di = omega - sign * pi;
      const d = dr * dr + di * di;
      const nr = rr;
      const ni = sign * ri;
      re += (nr * dr + ni * di) / d;
      im += (ni * dr - nr * di) / d;
    }
  }
  return { re, im };
}

/** K̂ without the direct term, plus the direct term: what the table's K = B + iω(A − A∞) is compared with. */
export function entryTransferWithDirect(e: FitEntryCore, omega: number): Complex {
  const value = entryTransfer(e, omega);
  return { re: value.re, im: value.im + omega * e.addedMassCorrection };
}

/** The entry's impulse response K̂(t) = Σ r e^{pt} (conjugate pairs as 2 Re(r e^{pt})) [kg/s² …] at t ≥ 0 [s]. */
export function entryKernel(e: FitEntryCore, t: number): number {
  let value = 0;
  for (let k = 0; k < e.realPoles.length; k++) value += e.realResidues[k]! * Math.exp(e.realPoles[k]! * t);
  for (let k = 0; k < e.pairPoles.length; k += 2) {
    const decay = Math.exp(e.pairPoles[k]! * t);
    const wt = e.pairPoles[k + 1]! * t;
    value += 2 * decay * (e.pairResidues[k]! * Math.cos(wt) - e.pairResidues[k + 1]! * Math.sin(wt));
  }
  return value;
}
