/**
 * What a catenary solve takes and gives besides the solution itself: the input, the profile names, the 2×2 stiffness
 * and shape-point types, and the input checks (they run only to throw their message; the solve checks inline).
 */
import { MooringError } from '../errors.js';
import { formatNumber as fmt } from '../format.js';


/**
 * Shape of the solved line.
 * - `suspended`: no seabed contact, the anchor carries a vertical (uplift) load, anchor–fairlead distance
 *   shorter than the unstretched length.
 * - `taut`: no seabed contact and the anchor–fairlead distance is at least the unstretched length, so the line
 *   only reaches by stretching (also a weightless line in tension).
 * - `touchdown`: part of the line rests on the seabed and the anchor tension is positive.
 * - `touchdown-friction`: part rests on the seabed and seabed friction takes the anchor tension to zero.
 * - `slack`: zero horizontal tension; the line hangs vertically under the fairlead and the excess lies on the
 *   seabed (also a weightless line shorter than the distance, and a line lying loosely on the seabed).
 * - `vertical`: the fairlead is directly above the anchor and the line is fully suspended.
 * - `seabed`: the fairlead is on the seabed and the line is stretched along it.
 */
export type CatenaryProfile =
  | 'suspended'
  | 'taut'
  | 'touchdown'
  | 'touchdown-friction'
  | 'slack'
  | 'vertical'
  | 'seabed';

/** Fairlead tensions to start the Newton iterations from (e.g. the previous frame's solution) [N]. */
export interface CatenaryInitialGuess {
  /** Horizontal fairlead tension H [N] (magnitude). */
  fairleadHorizontal: number;
  /** Vertical fairlead tension V [N] (magnitude of the downward pull on the fairlead). */
  fairleadVertical: number;
}

/** Input of {@link solveCatenary}. Lengths in m, forces in N. */
export interface CatenaryInput {
  /** Horizontal distance anchor → fairlead [m], ≥ 0. */
  horizontalSpan: number;
  /** Height of the fairlead above the anchor (the anchor is on the seabed) [m], ≥ 0. */
  verticalSpan: number;
  /** Unstretched line length [m], > 0. */
  length: number;
  /** Axial stiffness EA [N], > 0; `Infinity` for an inextensible line. */
  ea: number;
  /** Weight in water per unit length w [N/m], ≥ 0 (0: weightless straight elastic line). */
  weight: number;
  /** Coulomb seabed friction coefficient on the resting part [-], ≥ 0. Default 0. */
  seabedFriction?: number;
  /** Start of the Newton iterations; a previous solution can be passed as is. */
  initialGuess?: CatenaryInitialGuess;
  /** Convergence tolerance on the spans relative to the anchor–fairlead distance. Default 1e-9. */
  tolerance?: number;
  /** Newton iteration limit before the bracketing fallback takes over. Default 50. */
  maxIterations?: number;
}

/** 2×2 fairlead stiffness [[∂H/∂x, ∂H/∂z], [∂V/∂x, ∂V/∂z]] [N/m]. */
export type CatenaryStiffness = [[number, number], [number, number]];

/** A point of the line shape in the line plane: x from the anchor towards the fairlead, z up from the anchor [m]. */
export interface CatenaryPoint {
  /** Distance from the anchor towards the fairlead, horizontal [m]. */
  x: number;
  /** Height above the anchor [m]. */
  z: number;
}

/** Default convergence tolerance on the spans, relative to the anchor–fairlead distance. */
export const DEFAULT_TOLERANCE = 1e-9;
/** Default Newton iteration limit before the bracketing fallback takes over. */
export const DEFAULT_MAX_ITERATIONS = 50;

function check(value: number, field: string, unit: string, rule: string, ok: boolean): void {
  if (!ok) throw new MooringError('mooring.invalid-input', `catenary ${field} must be ${rule}, got ${fmt(value)}${unit}.`, { field });
}

/** Input validation without allocation (it runs on every per-frame solve). */
export function validateCatenaryInput(xf: number, zf: number, length: number, ea: number, w: number, cb: number): void {
  check(length, 'length', ' m', 'a finite number > 0 (unstretched line length in m)', Number.isFinite(length) && length > 0);
  check(xf, 'horizontalSpan', ' m', 'a finite number ≥ 0 (horizontal anchor–fairlead distance in m)', Number.isFinite(xf) && xf >= 0);
  check(ea, 'ea', ' N', 'a number > 0 (axial stiffness in N; Infinity for an inextensible line)', ea > 0);
  check(w, 'weight', ' N/m', 'a finite number ≥ 0 (weight in water per metre in N/m; buoyant lines are not supported)', Number.isFinite(w) && w >= 0);
  check(cb, 'seabedFriction', '', 'a finite number ≥ 0 (Coulomb friction coefficient)', Number.isFinite(cb) && cb >= 0);
  check(zf, 'verticalSpan', ' m', 'a finite number ≥ 0', Number.isFinite(zf));
  if (zf < -1e-9 * length) {
    throw new MooringError(
      'mooring.impossible',
      `catenary verticalSpan is ${fmt(zf)} m: the fairlead is below the anchor, but the anchor is on the seabed; ` +
        'give the fairlead height above the anchor (≥ 0).',
      { field: 'verticalSpan' },
    );
  }
}

/** The point count n of `points(n)`, checked: a whole number ≥ 1. */
export function checkPointCount(n: number): number {
  if (!Number.isInteger(n) || n < 1) {
    throw new MooringError('mooring.invalid-input', `points(n) needs a whole number of points ≥ 1, got ${fmt(n)}.`, { field: 'n' });
  }
  return n;
}
