/**
 * Rigid-body mass matrices about the body origin (CONVENTIONS.md: origin on the calm waterplane, x forward, y to
 * port, z up), as the frequency-domain equation of motion needs them. Fossen (2011), Handbook of Marine Craft
 * Hydrodynamics and Motion Control, eq. 3.44: M_RB = [[m I₃, −m S(r_G)], [m S(r_G), I_O]] with
 * I_O = I_G − m S(r_G)² (parallel-axis theorem, eq. 3.37) and S(r) the cross-product matrix.
 */
import type { Matrix, ReadonlyMatrix } from '../math/matrix.js';
import { VesselHydroError } from '../errors.js';

/** Mass properties of one rigid body. Give either `radiiOfGyration` or `inertia`. */
export interface RigidBodyProperties {
  /** Mass m [kg]. */
  mass: number;
  /** Centre of gravity (x_G, y_G, z_G) [m] in the body frame, relative to the body origin (z_G < 0 below the waterplane). */
  cog: readonly [number, number, number];
  /** Radii of gyration (k_xx, k_yy, k_zz) [m] about axes through the COG parallel to the body axes: I = m k². */
  radiiOfGyration?: readonly [number, number, number];
  /**
   * Inertia tensor about the COG [kg·m²], 3×3 (products of inertia as the off-diagonal tensor entries, i.e. −I_xy),
   * e.g. from a ship specification's weight model. Used when `radiiOfGyration` is absent.
   */
  inertia?: ReadonlyMatrix;
}

/**
 * 6×6 rigid-body mass matrix [kg, kg·m, kg·m²] about the body origin, including the m·z_G coupling between surge
 * and pitch and between sway and roll (Fossen 2011, eq. 3.44).
 * @throws VesselHydroError (`hydro.invalid-option`) on a non-positive mass or missing/invalid inertia
 */
export function rigidBodyMassMatrix(body: RigidBodyProperties): Matrix {
  const { mass: m, cog } = body;
  if (!(m > 0) || !Number.isFinite(m)) throw new VesselHydroError('hydro.invalid-option', `rigidBodyMassMatrix: mass must be a positive number of kg, got ${m}.`, { field: 'mass' });
  if (cog.length !== 3 || !cog.every(Number.isFinite)) throw new VesselHydroError('hydro.invalid-option', 'rigidBodyMassMatrix: cog must be three finite coordinates [m].', { field: 'cog' });
  let inertiaAtCog: Matrix;
  if (body.radiiOfGyration !== undefined) {
    const k = body.radiiOfGyration;
    if (k.length !== 3 || !k.every((value) => value >= 0 && Number.isFinite(value))) throw new VesselHydroError('hydro.invalid-option', 'rigidBodyMassMatrix: radiiOfGyration must be three non-negative lengths [m].', { field: 'radiiOfGyration' });
    inertiaAtCog = [
      [m * k[0] * k[0], 0, 0],
      [0, m * k[1] * k[1], 0],
      [0, 0, m * k[2] * k[2]],
    ];
  } else if (body.inertia !== undefined) {
    const inertia = body.inertia;
    if (inertia.length !== 3 || inertia.some((row) => row.length !== 3 || !row.every(Number.isFinite))) throw new VesselHydroError('hydro.invalid-option', 'rigidBodyMassMatrix: inertia must be a 3×3 array of finite kg·m².', { field: 'inertia' });
    inertiaAtCog = inertia.map((row) => [...row]);
  } else {
    throw new VesselHydroError('hydro.invalid-option', 'rigidBodyMassMatrix: give radiiOfGyration [m] or inertia [kg·m²] about the COG.', { field: 'radiiOfGyration' });
  }
  const [x, y, z] = cog;
  // S(r) = [[0, −z, y], [z, 0, −x], [−y, x, 0]], so S(r)·v = r × v.
  const s = [
    [0, -z, y],
    [z, 0, -x],
    [-y, x, 0],
  ];
  const out: Matrix = Array.from({ length: 6 }, () => new Array<number>(6).fill(0));
  for (let i = 0; i < 3; i++) {
    out[i]![i] = m;
    for (let j = 0; j < 3; j++) {
      out[i]![3 + j] = -m * s[i]![j]!;
      out[3 + i]![j] = m * s[i]![j]!;
      // I_O = I_G − m S(r)² (parallel-axis theorem)
      let s2 = 0;
      for (let k = 0; k < 3; k++) s2 += s[i]![k]! * s[k]![j]!;
      out[3 + i]![3 + j] = inertiaAtCog[i]![j]! - m * s2;
    }
  }
  return out;
}

/**
 * Block-diagonal 6N×6N matrix from N 6×6 blocks (body n's block at rows/columns 6n..6n+5), e.g. the mass matrix
 * of a multibody set. Coupling between bodies (hawsers) is added separately as a 6N×6N external stiffness.
 */
export function blockDiagonal(blocks: readonly ReadonlyMatrix[]): Matrix {
  const sizes = blocks.map((block) => block.length);
  const n = sizes.reduce((a, b) => a + b, 0);
  const out: Matrix = Array.from({ length: n }, () => new Array<number>(n).fill(0));
  let offset = 0;
  blocks.forEach((block, index) => {
    if (block.some((row) => row.length !== block.length)) throw new VesselHydroError('hydro.invalid-matrix', `blockDiagonal: block ${index} is not square.`, { field: `blocks[${index}]` });
    for (let i = 0; i < block.length; i++) for (let j = 0; j < block.length; j++) out[offset + i]![offset + j] = block[i]![j]!;
    offset += block.length;
  });
  return out;
}
