/**
 * The one public matrix type of the library. Every matrix a user passes in or gets back (mass, added mass,
 * damping, restoring, stiffness, inertia) is `number[][]`: rows of columns, `m[i][j]` the entry in row i and
 * column j, in the SI units of the quantity (kg, kg·m, kg·m² for mass; N/m, N, N·m/rad for restoring …) and, for
 * 6N×6N matrices, in the DOF order of CONVENTIONS.md. Row-major `Float64Array` views exist only inside the solvers.
 * The helpers below assemble such matrices (solvers are in `linear.ts`).
 */
import { VesselHydroError } from '../errors.js';

/** A dense matrix as rows of columns (`m[i][j]`: row i, column j), SI units; see the module notes. */
export type Matrix = number[][];

/** A {@link Matrix} that the receiving function only reads (accepts `number[][]` and readonly arrays alike). */
export type ReadonlyMatrix = readonly (readonly number[])[];

/** A new `rows`×`columns` matrix of zeros (default square); sizes are non-negative integers. */
export function zeroMatrix(rows: number, columns: number = rows): number[][] {
  for (const [field, v] of [['rows', rows], ['columns', columns]] as const) {
    if (!Number.isInteger(v) || v < 0) throw new VesselHydroError('matrix.invalid-size', `zeroMatrix: ${field} must be a non-negative integer, got ${v}`, { field });
  }
  return Array.from({ length: rows }, () => new Array<number>(columns).fill(0));
}

/** Adds `source` into `target` element by element (same shape, else a `matrix.shape-mismatch` error); returns `target`. */
export function addMatrix(target: number[][], source: readonly (readonly number[])[]): number[][] {
  if (source.length !== target.length || source.some((row, i) => row.length !== target[i]!.length)) {
    throw new VesselHydroError('matrix.shape-mismatch', `addMatrix: source is ${shape(source)} but target is ${shape(target)}`, { field: 'source' });
  }
  for (let i = 0; i < target.length; i++) {
    const t = target[i]!;
    const s = source[i]!;
    for (let j = 0; j < t.length; j++) t[j]! += s[j]!;
  }
  return target;
}

/**
 * Adds `block` into `target` with its top-left corner at (`row`, `column`) (default `column = row`: a diagonal
 * block, e.g. body n's 6×6 block at DOF 6n); returns `target`. The block must fit (`matrix.shape-mismatch`).
 */
export function addBlock(target: number[][], block: readonly (readonly number[])[], row: number, column: number = row): number[][] {
  const columns = block[0]?.length ?? 0;
  if (!Number.isInteger(row) || !Number.isInteger(column) || row < 0 || column < 0 || row + block.length > target.length
    || block.some((r, i) => r.length !== columns || column + columns > target[row + i]!.length)) {
    throw new VesselHydroError('matrix.shape-mismatch', `addBlock: a ${shape(block)} block at (${row}, ${column}) does not fit a ${shape(target)} matrix`, { field: 'block' });
  }
  for (let i = 0; i < block.length; i++) {
    const t = target[row + i]!;
    const b = block[i]!;
    for (let j = 0; j < columns; j++) t[column + j]! += b[j]!;
  }
  return target;
}

function shape(m: readonly (readonly number[])[]): string {
  return `${m.length}×${m[0]?.length ?? 0}`;
}
