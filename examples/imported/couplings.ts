/**
 * External stiffness Cᴱ of the side-by-side case (seed paper Sect. 4.6, Eq. 5): the FPSO's spread mooring on
 * the FPSO's DOFs, plus the hawsers and fenders between the two hulls as a fully coupled 12×12 matrix — each
 * spring from the library's `hawserStiffness` (the displacement of the attachment point on one vessel against
 * that of the other).
 */
import { addMatrix, hawserStiffness, zeroMatrix } from 'vessel-hydro';
import { COUPLINGS, SUEZMAX_ALONGSIDE_ORIGIN, type CouplingSpring } from './design.js';

/** Body origins of the side-by-side case in the earth frame [m]: FPSO at the origin, Suezmax alongside. */
export const SIDE_BY_SIDE_ORIGINS: readonly (readonly [number, number, number])[] = [[0, 0, 0], SUEZMAX_ALONGSIDE_ORIGIN];

/**
 * 12×12 stiffness of the given springs between the FPSO (body `fpsoBody`) and the Suezmax (`suezmaxBody`) about
 * the reference pose, the sum of each spring's `hawserStiffness`.
 * @param springs hawsers and fenders (default: the case's {@link COUPLINGS})
 * @param origins earth-frame body origins [m], indexed by body
 */
export function couplingStiffness(
  springs: readonly CouplingSpring[] = COUPLINGS,
  origins: readonly (readonly [number, number, number])[] = SIDE_BY_SIDE_ORIGINS,
  fpsoBody = 0,
  suezmaxBody = 1,
): number[][] {
  const size = 6 * origins.length;
  const total = zeroMatrix(size);
  for (const spring of springs) {
    const k = hawserStiffness({
      pointA: [...spring.pointFpso],
      pointB: [...spring.pointSuezmax],
      originA: [...origins[fpsoBody]!],
      originB: [...origins[suezmaxBody]!],
      stiffness: spring.stiffness,
      bodyA: fpsoBody,
      bodyB: suezmaxBody,
      bodyCount: origins.length,
    });
    addMatrix(total, k);
  }
  return total;
}
