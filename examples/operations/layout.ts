/**
 * The couplings of the side-by-side operation as the time domain takes them (seed paper Sect. 5.8): the FPSO's
 * spread mooring (`../imported/spreadMooring.ts`, Table 2's polyester), four polyester hawsers with pretension and a
 * nonlinear load–elongation curve, and four pneumatic fenders with a nonlinear load–deflection curve, placed where
 * the frequency-domain pages put their linear springs (`../imported/design.ts`). Plain data (points in each body's
 * frame, loads in N): the page, its Web Worker and the Node study build the library's objects from it.
 */
import { fenderLoadDeflection, PNEUMATIC_FENDER_CURVE, ROPE_CURVES, ropeLoadElongation, type LoadDeflectionTable, type LoadElongationTable } from 'vessel-hydro';
import { COUPLINGS, SUEZMAX_ALONGSIDE_ORIGIN } from '../imported/design.js';
import { HAWSER_BREAKING_LOAD } from '../imported/offloadingState.js';

/** Body origins of FPSO and Suezmax in the earth frame at rest [m]. */
export const ORIGINS: readonly (readonly [number, number, number])[] = [[0, 0, 0], SUEZMAX_ALONGSIDE_ORIGIN];

/** A hawser from the FPSO (body 0) to the Suezmax (body 1). */
export interface HawserLayout {
  name: string;
  /** Fairlead on the FPSO, FPSO body frame [m]. */
  pointA: [number, number, number];
  /** Bitt on the Suezmax, Suezmax body frame [m]. */
  pointB: [number, number, number];
  /** Tension at rest [N]. */
  pretension: number;
  /** Minimum breaking load [N]. */
  breakingLoad: number;
  /** Load–elongation law of the rope. */
  loadElongation: LoadElongationTable;
}

/** A fender between the FPSO's starboard side (body 0) and the Suezmax's port side (body 1). */
export interface FenderLayout {
  name: string;
  pointA: [number, number, number];
  pointB: [number, number, number];
  /** Contact length [m]: the fender touches both hulls when the points are this far apart. */
  contactLength: number;
  /** Compression at rest [N] (balances the hawsers' transverse pull). */
  precompression: number;
  /** Reaction at the rated deflection [N]. */
  ratedReaction: number;
  /** Load–deflection law. */
  loadDeflection: LoadDeflectionTable;
}

/** Effective hawser length from winch to bitt [m] (the rope the curve stretches). */
export const HAWSER_ROPE_LENGTH = 40;
/** Pneumatic fender: diameter [m] and rated reaction at 60 % deflection [N] (a 3.3 m × 6.5 m STS fender). */
export const FENDER_DIAMETER = 3.3;
export const FENDER_RATED_REACTION = 2.5e6;

/** The deflection [m] at which `table` carries `load` [N] (linear between its points). */
export function deflectionAt(table: LoadDeflectionTable, load: number): number {
  const { deflection: x, load: y } = table;
  for (let i = 1; i < x.length; i++) {
    if (load <= y[i]! || i === x.length - 1) return x[i - 1]! + ((load - y[i - 1]!) * (x[i]! - x[i - 1]!)) / (y[i]! - y[i - 1]!);
  }
  return 0;
}

const sub = (p: readonly number[], o: readonly number[]): [number, number, number] => [p[0]! - o[0]!, p[1]! - o[1]!, p[2]! - o[2]!];

/** The four hawsers of `design.ts` with the polyester curve of {@link ROPE_CURVES} (MBL 3 MN, 10 % pretension). */
export function hawserLayouts(): HawserLayout[] {
  const loadElongation = ropeLoadElongation(ROPE_CURVES.polyester, { breakingLoad: HAWSER_BREAKING_LOAD, length: HAWSER_ROPE_LENGTH });
  return COUPLINGS.filter((c) => c.kind === 'hawser').map((c) => ({
    name: c.name,
    pointA: sub(c.pointFpso, ORIGINS[0]!),
    pointB: sub(c.pointSuezmax, ORIGINS[1]!),
    pretension: c.preload,
    breakingLoad: HAWSER_BREAKING_LOAD,
    loadElongation,
  }));
}

/** The four fenders of `design.ts` with the pneumatic curve, precompressed to balance the hawsers' pull. */
export function fenderLayouts(): FenderLayout[] {
  const loadDeflection = fenderLoadDeflection(PNEUMATIC_FENDER_CURVE, { diameter: FENDER_DIAMETER, ratedReaction: FENDER_RATED_REACTION });
  return COUPLINGS.filter((c) => c.kind === 'fender').map((c) => {
    const gap = Math.hypot(c.pointSuezmax[0] - c.pointFpso[0], c.pointSuezmax[1] - c.pointFpso[1], c.pointSuezmax[2] - c.pointFpso[2]);
    return {
      name: c.name,
      pointA: sub(c.pointFpso, ORIGINS[0]!),
      pointB: sub(c.pointSuezmax, ORIGINS[1]!),
      contactLength: gap + deflectionAt(loadDeflection, c.preload),
      precompression: c.preload,
      ratedReaction: FENDER_RATED_REACTION,
      loadDeflection,
    };
  });
}
