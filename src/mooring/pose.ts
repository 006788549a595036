/**
 * Rigid-body kinematics shared by mooring lines, hawsers and fenders.
 *
 * A pose is (x, y, z, roll φ, pitch θ, yaw ψ): the earth-frame position of the body origin (CONVENTIONS.md:
 * on the calm waterplane) and exact zyx Euler angles, R = Rz(ψ)·Ry(θ)·Rx(φ) (Fossen 2011, eq. 2.18), so a
 * body-frame point f is at r + R f in the earth frame. Loads are returned as earth-axis forces and moments
 * about the body origin; linearised matrices are derivatives with respect to these six pose components, which
 * at zero rotation are the usual small-angle rotations (δp = δr + δθ × a).
 */

import { rotationMatrixZyx } from '../math/rotation.js';

/** Writes R = Rz(ψ) Ry(θ) Rx(φ) (row-major 3×3) for a pose into `out` and returns it. */
export function rotationZyx(pose: ArrayLike<number>, out: Float64Array): Float64Array {
  return rotationMatrixZyx(pose[3] ?? 0, pose[4] ?? 0, pose[5] ?? 0, out);
}

/**
 * Writes the lever-arm Jacobian A = ∂(R f)/∂(φ, θ, ψ) (row-major 3×3, column j = ∂R/∂angle_j · f) for the
 * body-frame point f at `pose` into `out` and returns it. At zero rotation A = −[f]×.
 */
export function leverJacobian(pose: ArrayLike<number>, f: ArrayLike<number>, out: Float64Array): Float64Array {
  const cf = Math.cos(pose[3] ?? 0);
  const sf = Math.sin(pose[3] ?? 0);
  const ct = Math.cos(pose[4] ?? 0);
  const st = Math.sin(pose[4] ?? 0);
  const cp = Math.cos(pose[5] ?? 0);
  const sp = Math.sin(pose[5] ?? 0);
  const fx = f[0]!;
  const fy = f[1]!;
  const fz = f[2]!;
  // ∂R/∂φ: the columns of R that multiply f_y and f_z, differentiated in φ.
  out[0] = (sp * sf + cp * st * cf) * fy + (sp * cf - cp * sf * st) * fz;
  out[3] = (-cp * sf + cf * st * sp) * fy + (-cp * cf - st * sp * sf) * fz;
  out[6] = ct * cf * fy - ct * sf * fz;
  // ∂R/∂θ
  out[1] = -cp * st * fx + cp * ct * sf * fy + cp * cf * ct * fz;
  out[4] = -sp * st * fx + sf * ct * sp * fy + ct * sp * cf * fz;
  out[7] = -ct * fx - st * sf * fy - st * cf * fz;
  // ∂R/∂ψ
  out[2] = -sp * ct * fx + (-cp * cf - sp * st * sf) * fy + (cp * sf - sp * cf * st) * fz;
  out[5] = cp * ct * fx + (-sp * cf + sf * st * cp) * fy + (sp * sf + st * cp * cf) * fz;
  out[8] = 0;
  return out;
}

/** Writes the earth-frame lever arm a = R f of body point f (R row-major) into `out` and returns it. */
export function rotatePoint(rotation: Float64Array, f: ArrayLike<number>, out: Float64Array): Float64Array {
  const fx = f[0]!;
  const fy = f[1]!;
  const fz = f[2]!;
  out[0] = rotation[0]! * fx + rotation[1]! * fy + rotation[2]! * fz;
  out[1] = rotation[3]! * fx + rotation[4]! * fy + rotation[5]! * fz;
  out[2] = rotation[6]! * fx + rotation[7]! * fy + rotation[8]! * fz;
  return out;
}

/**
 * Adds the stiffness block of a point load into the 6N×6N matrix `out` (force = −K·q convention):
 * K_XY += [I; [a_X]×] · T · [I | A_Y] (+ [0 0; 0 [F_X]× A_X] on the diagonal block X = Y when `force` is given, the
 * geometric term of the moment arm, A_X = A_Y there), where T = −∂F_X/∂p_Y (3×3 row-major) is the translational
 * stiffness of the load on point X with respect to point Y, a_X the lever arm of X, A_Y the lever Jacobian of Y.
 * Bodies < 0 are earth-fixed (skipped).
 */
export function addPointStiffness(
  bodyX: number,
  bodyY: number,
  t: ArrayLike<number>,
  leverX: ArrayLike<number>,
  jacobianY: ArrayLike<number>,
  force: ArrayLike<number> | null,
  out: number[][],
): void {
  if (bodyX < 0 || bodyY < 0) return;
  const ax = leverX[0]!;
  const ay = leverX[1]!;
  const az = leverX[2]!;
  // Row block [I; [a]×] · T: rows 0–2 are T, rows 3–5 are a × (columns of T).
  const rows = [0, 0, 0, 0, 0, 0];
  const ox = 6 * bodyX;
  const oy = 6 * bodyY;
  for (let c = 0; c < 3; c++) {
    const t0 = t[c]!;
    const t1 = t[3 + c]!;
    const t2 = t[6 + c]!;
    rows[0] = t0;
    rows[1] = t1;
    rows[2] = t2;
    rows[3] = ay * t2 - az * t1;
    rows[4] = az * t0 - ax * t2;
    rows[5] = ax * t1 - ay * t0;
    for (let r = 0; r < 6; r++) {
      const value = rows[r]!;
      const row = out[ox + r]!;
      // [I | A_Y]: translation column c, rotation columns j weighted by A_Y[c][j].
      row[oy + c] = row[oy + c]! + value;
      for (let j = 0; j < 3; j++) row[oy + 3 + j] = row[oy + 3 + j]! + value * jacobianY[3 * c + j]!;
    }
  }
  if (force !== null && bodyX === bodyY) {
    const jacobianX = jacobianY;
    // [F]× A: column j is F × A[:, j].
    const fx = force[0]!;
    const fy = force[1]!;
    const fz = force[2]!;
    for (let j = 0; j < 3; j++) {
      const a0 = jacobianX[j]!;
      const a1 = jacobianX[3 + j]!;
      const a2 = jacobianX[6 + j]!;
      out[ox + 3]![ox + 3 + j]! += fy * a2 - fz * a1;
      out[ox + 4]![ox + 3 + j]! += fz * a0 - fx * a2;
      out[ox + 5]![ox + 3 + j]! += fx * a1 - fy * a0;
    }
  }
}
