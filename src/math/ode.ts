/**
 * Ordinary differential equations: the one module that wraps `numeric`'s Dormand–Prince 5(4) integrator
 * (`numeric.dopri`, Dormand & Prince 1980, with Shampine's 4th-order dense output). Everything else in the
 * library integrates through {@link DormandPrinceStepper} and never imports `numeric` itself.
 *
 * `numeric.dopri(x0, x1, y0, f, tol, maxit)` adapts its step inside [x0, x1] so that the absolute
 * infinity-norm of the embedded error estimate stays below `tol`; it starts each call with the step
 * (x1 − x0)/10. Callers therefore integrate over fixed intervals (the model's fixed step) and get the
 * state at the interval end plus a continuous interpolant inside it.
 */
import { VesselHydroError } from '../errors.js';
import numeric from 'numeric';
import { bracketIndex } from './interpolate.js';

/**
 * numeric builds some of its operators at run time with generated code that looks `numeric` up as a global.
 * Node's CommonJS loader defines that global; an ESM browser bundle does not. The first stepper created makes
 * the module reachable under that name (idempotent, never replaces an existing value), so every browser user
 * of the library works without a shim.
 */
function ensureNumericGlobal(): void {
  const scope = globalThis as { numeric?: unknown };
  if (scope.numeric === undefined) scope.numeric = numeric;
}

/**
 * Right-hand side of dy/dt = f(t, y): writes f(t, y) into `dydt` (same length as `y`).
 * Must not keep references to `y` or `dydt`.
 */
export type OdeRightHandSide = (t: number, y: ArrayLike<number>, dydt: Float64Array) => void;

/** Options of a {@link DormandPrinceStepper}. */
export interface DormandPrinceOptions {
  /**
   * Absolute tolerance on the infinity norm of the local error estimate per accepted step, in the units of
   * the state (m, rad, m/s, rad/s for a rigid body); default 1e-7. Scale states of very different size
   * before integrating.
   */
  tolerance?: number;
  /** Most trial steps (accepted + rejected) per {@link DormandPrinceStepper.integrate} call; default 10 000. */
  maxIterations?: number;
}

/** The integrator could not reach the end of an interval (step size collapsed, iteration limit, NaN). */
export class OdeError extends VesselHydroError {
  /** Start of the interval [s]. */
  readonly t0: number;
  /** Requested end of the interval [s]. */
  readonly t1: number;
  /** Last time actually reached [s]. */
  readonly reached: number;

  /** Records the interval asked for, t0 … t1 [s], and the last time reached [s]. */
  constructor(message: string, t0: number, t1: number, reached: number) {
    super('ode.not-converged', message);
    this.name = 'OdeError';
    this.t0 = t0;
    this.t1 = t1;
    this.reached = reached;
  }
}

/** What numeric.dopri returns (its published types mistype some fields). */
interface DopriSolution {
  x: number[];
  y: number[][];
  /** Right-hand side at each accepted point (numeric calls it `f`). */
  f: number[][];
  /** State at the midpoint of each accepted step. */
  ymid: number[][];
  iterations: number;
  msg?: string;
  message?: string;
}

type DopriFunction = (
  x0: number,
  x1: number,
  y0: number[],
  f: (t: number, y: number[]) => number[],
  tol: number,
  maxit: number,
) => DopriSolution;

const dopri = numeric.dopri as unknown as DopriFunction;

function sq(v: number): number {
  return v * v;
}

/**
 * Integrates a fixed-dimension ODE over successive intervals with `numeric.dopri` and keeps the dense output
 * of the last interval, so that the state between interval ends is available without extra right-hand-side
 * evaluations.
 *
 * numeric works on plain arrays and allocates them at every stage; this wrapper converts once per right-hand
 * side call and once per interval, and writes results into the caller's typed arrays.
 */
export class DormandPrinceStepper {
  /** Number of state variables. */
  readonly dimension: number;
  /** Absolute tolerance per step (see {@link DormandPrinceOptions.tolerance}). */
  readonly tolerance: number;
  /** Most trial steps per interval. */
  readonly maxIterations: number;
  /** Right-hand-side evaluations since construction (for benchmarks and tests). */
  evaluations = 0;
  private readonly rhs: OdeRightHandSide;
  private readonly dydt: Float64Array;
  private readonly f: (t: number, y: number[]) => number[];
  private last: DopriSolution | null = null;
  private lastT0 = 0;
  private lastT1 = 0;

  /** A stepper for `dimension` states with derivative `rhs`; throws VesselHydroError (`ode.invalid-option`) for a non-integer dimension or a non-positive tolerance or iteration limit. */
  constructor(dimension: number, rhs: OdeRightHandSide, options: DormandPrinceOptions = {}) {
    ensureNumericGlobal();
    const { tolerance = 1e-7, maxIterations = 10_000 } = options;
    if (!Number.isInteger(dimension) || dimension < 1) {
      throw new VesselHydroError('ode.invalid-option', `DormandPrinceStepper: dimension must be a positive integer, got ${dimension}`, { field: 'dimension' });
    }
    if (!(tolerance > 0) || !Number.isFinite(tolerance)) {
      throw new VesselHydroError('ode.invalid-option', `DormandPrinceStepper: tolerance must be a positive number, got ${tolerance}`, { field: 'tolerance' });
    }
    if (!Number.isInteger(maxIterations) || maxIterations < 1) {
      throw new VesselHydroError('ode.invalid-option', `DormandPrinceStepper: maxIterations must be a positive integer, got ${maxIterations}`, { field: 'maxIterations' });
    }
    this.dimension = dimension;
    this.tolerance = tolerance;
    this.maxIterations = maxIterations;
    this.rhs = rhs;
    this.dydt = new Float64Array(dimension);
    const n = dimension;
    this.f = (t: number, y: number[]): number[] => {
      this.evaluations++;
      this.rhs(t, y, this.dydt);
      const out = new Array<number>(n);
      for (let i = 0; i < n; i++) out[i] = this.dydt[i]!;
      return out;
    };
  }

  /**
   * Integrates from `t0` to `t1` (> t0) [s], starting from `y` and overwriting `y` with the state at `t1`.
   * Throws {@link OdeError} when the interval cannot be completed or the state is not finite.
   */
  integrate(t0: number, t1: number, y: Float64Array): void {
    if (y.length !== this.dimension) {
      throw new VesselHydroError('ode.invalid-argument', `DormandPrinceStepper.integrate: state has ${y.length} entries, expected ${this.dimension}`, { field: 'y' });
    }
    if (!(t1 > t0)) throw new VesselHydroError('ode.invalid-argument', `DormandPrinceStepper.integrate: need t1 > t0, got [${t0}, ${t1}]`, { field: 't1' });
    const y0 = Array.from(y);
    const solution = dopri(t0, t1, y0, this.f, this.tolerance, this.maxIterations);
    const xs = solution.x;
    const reached = xs[xs.length - 1]!;
    const end = solution.y[solution.y.length - 1]!;
    if (!(Math.abs(reached - t1) <= 1e-9 * Math.max(1, Math.abs(t1)))) {
      const why = solution.msg || solution.message || `iteration limit ${this.maxIterations} reached`;
      throw new OdeError(
        `Dormand–Prince integration stopped at t = ${reached} s before t1 = ${t1} s (${why}); ` +
          'reduce the fixed step, loosen the tolerance, or check the forces for discontinuities or NaN',
        t0,
        t1,
        reached,
      );
    }
    for (let i = 0; i < this.dimension; i++) {
      const v = end[i]!;
      if (!Number.isFinite(v)) {
        throw new OdeError(
          `Dormand–Prince integration produced a non-finite state component ${i} at t = ${t1} s; ` +
            'check the right-hand side (forces) for NaN or Infinity',
          t0,
          t1,
          t1,
        );
      }
      y[i] = v;
    }
    this.last = solution;
    this.lastT0 = t0;
    this.lastT1 = t1;
  }

  /**
   * Writes the dense-output state at `t` [s] into `out`; `t` must lie in the last integrated interval
   * (4th-order continuous extension of Dormand–Prince, as numeric implements it).
   */
  interpolate(t: number, out: Float64Array): void {
    const last = this.last;
    if (last === null) throw new VesselHydroError('ode.no-interval', 'DormandPrinceStepper.interpolate: nothing has been integrated yet');
    const span = this.lastT1 - this.lastT0;
    const slack = 1e-9 * Math.max(1, span);
    if (t < this.lastT0 - slack || t > this.lastT1 + slack) {
      throw new VesselHydroError(
        'ode.out-of-interval',
        `DormandPrinceStepper.interpolate: t = ${t} s is outside the last interval [${this.lastT0}, ${this.lastT1}] s`,
        { field: 't' },
      );
    }
    const tc = Math.min(this.lastT1, Math.max(this.lastT0, t));
    // numeric's Dopri.prototype._at, evaluated in place: quartic through y0, y_mid, y1 with the end slopes
    // (the interpolant numeric documents for dopri), without its temporary arrays.
    const xs = last.x;
    const lo = bracketIndex(xs, tc);
    const x0 = xs[lo]!, x1 = xs[lo + 1]!;
    const xh = x0 + 0.5 * (x1 - x0);
    const y0 = last.y[lo]!, y1 = last.y[lo + 1]!, yh = last.ymid[lo]!;
    const f0 = last.f[lo]!, f1 = last.f[lo + 1]!;
    const w0 = (sq(tc - x1) * (tc - xh)) / sq(x0 - x1) / (x0 - xh);
    const w1 = (sq(tc - x0) * sq(tc - x1)) / sq(x0 - xh) / sq(x1 - xh);
    const w2 = (sq(tc - x0) * (tc - xh)) / sq(x1 - x0) / (x1 - xh);
    const w3 = ((tc - x0) * sq(tc - x1) * (tc - xh)) / sq(x0 - x1) / (x0 - xh);
    const w4 = ((tc - x1) * sq(tc - x0) * (tc - xh)) / sq(x0 - x1) / (x1 - xh);
    const c0 = 1 / (x0 - xh) + 2 / (x0 - x1);
    const c1 = 1 / (x1 - xh) + 2 / (x1 - x0);
    for (let i = 0; i < this.dimension; i++) {
      const p = f0[i]! - y0[i]! * c0;
      const q = f1[i]! - y1[i]! * c1;
      out[i] = y0[i]! * w0 + yh[i]! * w1 + y1[i]! * w2 + p * w3 + q * w4;
    }
  }

  /** Forgets the dense output (after the state was set from outside). */
  clear(): void {
    this.last = null;
  }
}
