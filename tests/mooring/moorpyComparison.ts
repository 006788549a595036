/**
 * The measures of solveCatenary against MoorPy (tests/fixtures/moorpy/catenary.json), shared by
 * tests/mooring/moorpy.test.ts and the validation page (tools/docs/validation.ts).
 */
import type { CatenaryInput } from '../../src/mooring/catenary/input.js';
import type { CatenarySolution } from '../../src/mooring/catenary/solution.js';

/** One configuration of the fixture with MoorPy's answer (ProfileType code, tensions [N], stiffness [N/m]). */
export interface MoorPyFixture {
  input: CatenaryInput;
  moorpy: {
    profileCode: number;
    fairleadHorizontal: number;
    fairleadVertical: number;
    anchorHorizontal: number;
    anchorVertical: number;
    lengthOnSeabed: number;
    stiffness: number[][];
  };
}

/** Fairlead H and V errors relative to MoorPy's, with a floor of 10⁻³ of the fairlead tension (near-zero components). */
export function tensionErrors(sol: CatenarySolution, { input, moorpy }: MoorPyFixture): { h: number; v: number } {
  const scale = Math.hypot(moorpy.fairleadHorizontal, moorpy.fairleadVertical) + 1e-9 * input.weight * input.length;
  return {
    h: Math.abs(sol.fairleadHorizontal - moorpy.fairleadHorizontal) / Math.max(Math.abs(moorpy.fairleadHorizontal), 1e-3 * scale),
    v: Math.abs(sol.fairleadVertical - moorpy.fairleadVertical) / Math.max(Math.abs(moorpy.fairleadVertical), 1e-3 * scale),
  };
}

/**
 * The stiffness entries (i, j) of [[dH/dx, dH/dz], [dV/dx, dV/dz]] where both codes solve the same equations: all four
 * for suspended and touchdown lines (the inverse of the same Jacobian); dV/dz for slack and vertical lines (MoorPy adds
 * an artificial 0.01·w to dH/dx of a slack line and approximates dH/dx by V/z on a vertical one); dH/dx for a line on
 * the seabed without friction (both EA/L; MoorPy keeps EA/L when friction stops the tension early).
 */
export function comparedStiffnessEntries({ input, moorpy }: MoorPyFixture): [number, number][] {
  if ([1, 2, 3].includes(moorpy.profileCode)) return [[0, 0], [0, 1], [1, 0], [1, 1]];
  if (moorpy.profileCode === 4 || moorpy.profileCode === 6) return [[1, 1]];
  if (moorpy.profileCode === 0 && input.seabedFriction === 0 && moorpy.fairleadHorizontal > 0) return [[0, 0]];
  return [];
}

/** Error of stiffness entry (i, j) relative to MoorPy's, with a floor of 10⁻³ of the larger diagonal entry. */
export function stiffnessError(sol: CatenarySolution, { moorpy }: MoorPyFixture, i: number, j: number): number {
  const m = moorpy.stiffness;
  const scale = Math.max(Math.abs(m[0]![0]!), Math.abs(m[1]![1]!));
  const theirs = m[i]![j]!;
  return Math.abs(sol.stiffness[i]![j]! - theirs) / Math.max(Math.abs(theirs), 1e-3 * scale);
}
