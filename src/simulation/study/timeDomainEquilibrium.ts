/**
 * The static equilibrium the bodies of a moored time-domain study start from: the poses at which the lines' loads
 * balance the linear restoring (hydrostatics and weight, plus the database's external stiffness), so that a calm sea
 * stays calm and the statistics do not carry the swing of a body released from rest with its lines pulling at it.
 */
import type { Matrix, ReadonlyMatrix } from '../../math/matrix.js';
import { solveRealSystem } from '../../math/lu.js';
import type { CouplingLoads } from '../../mooring/couplings.js';

/** Newton iterations before the search gives up (at MAX_STEP each, enough to walk a body 1 km to where a single line hangs slack). */
const MAX_ITERATIONS = 500;
/** Largest step of a Newton iteration: translations [m], rotations [rad] (a far guess must not throw a line out of reach). */
const MAX_STEP = { translation: 2, rotation: 0.02 };
/** A Newton step below this ends the search: translations [m], rotations [rad] × 100 (the catenary solves, to about 1e-7 m, set the floor). */
const SETTLED = 1e-6;

/**
 * The earth-frame poses (6N) where `coupling`'s loads balance `restoring`·x (x the motions from `rest`, database axes
 * = earth axes), by Newton's method on the tangent stiffness restoring + `coupling.stiffness(pose)` with steps
 * limited to {@link MAX_STEP}. DOFs without stiffness (a body without lines in surge, sway and yaw) stay at rest.
 * Returns null when the iteration does not settle (lines that cannot hold the body) or leaves finite numbers.
 */
export function mooredEquilibrium(restoring: ReadonlyMatrix, coupling: CouplingLoads, rest: Float64Array): Float64Array | null {
  const n = rest.length;
  const x = new Float64Array(n);
  const pose = new Float64Array(n);
  const loads = new Float64Array(n);
  const still = new Float64Array(n);
  for (let iteration = 0; iteration < MAX_ITERATIONS; iteration++) {
    for (let k = 0; k < n; k++) pose[k] = rest[k]! + x[k]!;
    loads.fill(0);
    coupling.addLoads(0, pose, still, loads);
    const tangent = addMatrices(restoring, coupling.stiffness(pose));
    const active = activeDofs(tangent);
    const step = solveRealSystem(
      active.map((i) => active.map((j) => tangent[i]![j]!)),
      active.map((i) => loads[i]! - restoring[i]!.reduce((sum, c, j) => sum + c * x[j]!, 0)),
    );
    const scale = stepScale(active, step);
    let largest = 0;
    active.forEach((dof, a) => {
      x[dof] = x[dof]! + scale * step[a]!;
      largest = Math.max(largest, Math.abs(scale * step[a]!) / (dof % 6 < 3 ? 1 : 0.01));
    });
    if (!x.every(Number.isFinite)) return null;
    if (largest < SETTLED) return pose.map((_, k) => rest[k]! + x[k]!);
  }
  return null;
}

function addMatrices(a: ReadonlyMatrix, b: ReadonlyMatrix): Matrix {
  return a.map((row, i) => row.map((v, j) => v + b[i]![j]!));
}

/** The DOFs with stiffness of their own (diagonal above 1e-9 of the largest of its kind: forces or moments). */
function activeDofs(k: Matrix): number[] {
  const largest = [0, 0];
  k.forEach((row, i) => (largest[i % 6 < 3 ? 0 : 1] = Math.max(largest[i % 6 < 3 ? 0 : 1]!, Math.abs(row[i]!))));
  return k.map((_, i) => i).filter((i) => Math.abs(k[i]![i]!) > 1e-9 * largest[i % 6 < 3 ? 0 : 1]!);
}

/** The factor (≤ 1) that keeps a Newton step within {@link MAX_STEP}. */
function stepScale(active: readonly number[], step: readonly number[]): number {
  let scale = 1;
  active.forEach((dof, a) => {
    const limit = dof % 6 < 3 ? MAX_STEP.translation : MAX_STEP.rotation;
    if (Math.abs(step[a]!) * scale > limit) scale = limit / Math.abs(step[a]!);
  });
  return scale;
}
