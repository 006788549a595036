/**
 * Residues of one entry with its poles fixed: weighted linear least squares over the table, K̂(0) = 0 imposed as a
 * heavily weighted equation, and (diagonal entries) passivity equations added where the fit violates it. The row
 * weights are updated by Lawson's rule (w ← w·|error|, renormalised; Lawson 1961, see Rice & Usow 1968, Math. Comp. 22),
 * which drives the least-squares solution towards the smallest largest error, the measure of the fit; the best of the
 * rounds is kept.
 */
import { leastSquares } from '../../math/leastSquares.js';
import { checkPassivity, passivityGrid, type PassivityGrid } from './passivity.js';
import { basis, basisSize, type FitData, type Poles } from './vectorFitting.js';

/** Rounds of Lawson's reweighting. */
const LAWSON_ROUNDS = 30;
/** Weight of the equation K̂(0) = 0 beside the largest data weight. */
const ZERO_WEIGHT = 1e4;
/** Weight of a passivity equation Re K̂(iω_g) = 0⁺ beside the largest data weight, and the small positive target 0⁺. */
const PASSIVITY_WEIGHT = 10;
const PASSIVITY_TARGET = 1e-3;

/** The real basis of the entry's poles at the table's frequencies and at ω = 0. */
interface BasisTable {
  readonly size: number;
  /** Re φ_m(iω_k) at k·size + m, and Im φ_m. */
  readonly re: Float64Array;
  readonly im: Float64Array;
  /** Re φ_m(0). */
  readonly zeroRe: Float64Array;
}

function basisTable(data: FitData, poles: Poles): BasisTable {
  const size = basisSize(poles);
  const count = data.w.length;
  const re = new Float64Array(size);
  const im = new Float64Array(size);
  const tableRe = new Float64Array(count * size);
  const tableIm = new Float64Array(count * size);
  for (let k = 0; k < count; k++) {
    basis(poles, data.w[k]!, re, im);
    tableRe.set(re, k * size);
    tableIm.set(im, k * size);
  }
  const zeroRe = new Float64Array(size);
  basis(poles, 0, zeroRe, im);
  return { size, re: tableRe, im: tableIm, zeroRe };
}

/** Lawson's factors of the real and imaginary data rows. */
interface Lawson {
  readonly re: Float64Array;
  readonly im: Float64Array;
}

/** The weighted least-squares solution of one round: data rows, K̂(0) = 0, and the passivity rows at `violations`. */
function solveRound(data: FitData, table: BasisTable, lawson: Lawson, grid: PassivityGrid | null, violations: readonly number[]): Float64Array {
  const { size } = table;
  const count = data.w.length;
  let largestWeight = 0;
  for (let k = 0; k < count; k++) largestWeight = Math.max(largestWeight, data.weightRe[k]! * lawson.re[k]!, data.weightIm[k]! * lawson.im[k]!);
  const rows = 2 * count + 1 + violations.length;
  const a = new Float64Array(rows * size);
  const b = new Float64Array(rows);
  for (let k = 0; k < count; k++) {
    const wr = data.weightRe[k]! * lawson.re[k]!;
    const wi = data.weightIm[k]! * lawson.im[k]!;
    for (let m = 0; m < size; m++) {
      a[(2 * k) * size + m] = wr * table.re[k * size + m]!;
      a[(2 * k + 1) * size + m] = wi * table.im[k * size + m]!;
    }
    b[2 * k] = wr * data.fre[k]!;
    b[2 * k + 1] = wi * data.fim[k]!;
  }
  let row = 2 * count;
  for (let m = 0; m < size; m++) a[row * size + m] = ZERO_WEIGHT * largestWeight * table.zeroRe[m]!;
  row++;
  for (const g of violations) {
    for (let m = 0; m < size; m++) a[row * size + m] = PASSIVITY_WEIGHT * largestWeight * grid!.basisRe[g * size + m]!;
    b[row] = PASSIVITY_WEIGHT * largestWeight * PASSIVITY_TARGET;
    row++;
  }
  return leastSquares(a, b, rows, size, new Float64Array(size));
}

/** Weighted errors of `x` per table point (without Lawson's factors) and their largest; returns the largest. */
function roundErrors(x: Float64Array, data: FitData, table: BasisTable, errRe: Float64Array, errIm: Float64Array): number {
  const { size } = table;
  let error = 0;
  for (let k = 0; k < data.w.length; k++) {
    let vr = 0;
    let vi = 0;
    for (let m = 0; m < size; m++) {
      vr += x[m]! * table.re[k * size + m]!;
      vi += x[m]! * table.im[k * size + m]!;
    }
    errRe[k] = Math.abs(vr - data.fre[k]!) * data.weightRe[k]!;
    errIm[k] = Math.abs(vi - data.fim[k]!) * data.weightIm[k]!;
    error = Math.max(error, errRe[k]!, errIm[k]!);
  }
  return error;
}

/** Lawson's update w ← max(10⁻³, count · w·|e| / Σ w·|e|) of the real and the imaginary rows, in place. */
function updateLawson(lawson: Lawson, errRe: Float64Array, errIm: Float64Array): void {
  const count = errRe.length;
  let sumRe = 0;
  let sumIm = 0;
  for (let k = 0; k < count; k++) {
    sumRe += lawson.re[k]! * errRe[k]!;
    sumIm += lawson.im[k]! * errIm[k]!;
  }
  for (let k = 0; k < count; k++) {
    lawson.re[k] = Math.max(1e-3, (count * lawson.re[k]! * errRe[k]!) / (sumRe || 1));
    lawson.im[k] = Math.max(1e-3, (count * lawson.im[k]! * errIm[k]!) / (sumIm || 1));
  }
}

/**
 * Residues (real coefficients of the basis of `poles`) of the entry `data` (module comment); with `passive`, passivity
 * of Re K̂ is checked and enforced. Returns the best round: passive before not, then the smallest largest error.
 */
export function residues(data: FitData, poles: Poles, passive: boolean): { x: Float64Array; passive: boolean; error: number } {
  const table = basisTable(data, poles);
  const count = data.w.length;
  const grid = passive ? passivityGrid(poles, table.size) : null;
  const lawson: Lawson = { re: new Float64Array(count).fill(1), im: new Float64Array(count).fill(1) };
  const violations: number[] = []; // grid indices of passivity rows
  const errRe = new Float64Array(count);
  const errIm = new Float64Array(count);
  let best: { x: Float64Array; passive: boolean; error: number } | null = null;
  for (let round = 0; round < LAWSON_ROUNDS; round++) {
    const x = solveRound(data, table, lawson, grid, violations);
    const isPassive = grid ? checkPassivity(x, grid, table.size, violations) : true;
    const error = roundErrors(x, data, table, errRe, errIm);
    if (isPassive && (!best || !best.passive || error < best.error)) best = { x, passive: true, error };
    else if (!best) best = { x, passive: false, error };
    if (!isPassive) continue;
    updateLawson(lawson, errRe, errIm);
  }
  return best!;
}
