/**
 * The one public matrix type of the library. Every matrix a user passes in or gets back (mass, added mass,
 * damping, restoring, stiffness, inertia) is `number[][]`: rows of columns, `m[i][j]` the entry in row i and
 * column j, in the SI units of the quantity (kg, kg·m, kg·m² for mass; N/m, N, N·m/rad for restoring …) and, for
 * 6N×6N matrices, in the DOF order of CONVENTIONS.md. Row-major `Float64Array` views exist only inside the solvers.
 */

/** A dense matrix as rows of columns (`m[i][j]`: row i, column j), SI units; see the module notes. */
export type Matrix = number[][];

/** A {@link Matrix} that the receiving function only reads (accepts `number[][]` and readonly arrays alike). */
export type ReadonlyMatrix = readonly (readonly number[])[];
