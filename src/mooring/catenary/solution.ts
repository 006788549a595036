/**
 * Quasi-static elastic catenary of a single mooring line between an anchor on a flat seabed (end A) and a
 * fairlead (end B) `verticalSpan` above it and `horizontalSpan` away from it, with optional Coulomb seabed
 * friction on the part that rests on the seabed.
 *
 * Equations: Jonkman (2007), "Dynamics modeling and loads analysis of an offshore floating wind turbine",
 * NREL/TP-500-41958, Sect. 2 eqs. 2-1/2-2 (fully suspended) and 2-3/2-4 (seabed contact with friction);
 * the same equations as FAST v7, MAP++ and MoorPy (`moorpy.Catenary.catenary`), which the tests compare
 * against. With `ea = Infinity` they reduce to the inextensible touchdown equation of CONVENTIONS.md.
 *
 * Newton iterations run on the fairlead tensions (H, V) with the analytic Jacobian
 * J = ∂(x, z)/∂(H, V); the 2×2 fairlead stiffness [[∂H/∂x, ∂H/∂z], [∂V/∂x, ∂V/∂z]] is J⁻¹ at the solution.
 */
import { MooringError } from '../errors.js';
import { formatNumber as fmt } from '../format.js';
import { CatenaryEquations } from './equations.js';
import {
  checkPointCount,
  DEFAULT_MAX_ITERATIONS,
  DEFAULT_TOLERANCE,
  validateCatenaryInput,
  type CatenaryInput,
  type CatenaryPoint,
  type CatenaryProfile,
  type CatenaryStiffness,
} from './input.js';
import { catenaryXAt, catenaryZAt } from './shape.js';

/** Below this horizontal/vertical span ratio a fully suspended line is treated as vertical (first order in x). */
const VERTICAL_RATIO = 1e-7;

/**
 * Solution of one catenary line. Also a reusable solver: `solution.solve(input, true)` re-solves in place,
 * warm-started from the current tensions, and allocates nothing (the per-frame path of the 3-D lines).
 * Tensions are positive magnitudes in N: the line pulls the fairlead towards the anchor with
 * `fairleadHorizontal` and down with `fairleadVertical`, and pulls the anchor towards the fairlead with
 * `anchorHorizontal` and up with `anchorVertical`.
 */
export class CatenarySolution {
  /** Horizontal tension at the fairlead H [N]. */
  fairleadHorizontal = 0;
  /** Vertical tension at the fairlead V [N] (downward pull on the fairlead). */
  fairleadVertical = 0;
  /** Horizontal tension at the anchor [N] (reduced from H by seabed friction). */
  anchorHorizontal = 0;
  /** Vertical tension at the anchor [N] (upward pull; 0 when the line touches down). */
  anchorVertical = 0;
  /** Unstretched length resting on the seabed [m]. */
  lengthOnSeabed = 0;
  /** Shape of the line, see {@link CatenaryProfile}. */
  profileType: CatenaryProfile = 'slack';
  /** Fairlead stiffness [[∂H/∂x, ∂H/∂z], [∂V/∂x, ∂V/∂z]] [N/m]: the inverse of the Newton Jacobian. */
  readonly stiffness: CatenaryStiffness = [
    [0, 0],
    [0, 0],
  ];
  /** Newton iterations used by the last solve (0 for closed-form profiles). */
  iterations = 0;

  /** Horizontal anchor–fairlead distance of the last solve [m]. */
  horizontalSpan = 0;
  /** Fairlead height above the anchor of the last solve [m]. */
  verticalSpan = 0;
  /** Unstretched line length of the last solve [m]. */
  length = 0;
  /** Axial stiffness of the last solve [N] (Infinity: inextensible). */
  ea = Infinity;
  /** Weight in water per metre of the last solve [N/m]. */
  weight = 0;
  /** Seabed friction coefficient of the last solve [-]. */
  seabedFriction = 0;

  /** An unsolved line (all tensions 0, `slack`) for {@link CatenarySolution.solve}; keep one per line to solve in place. */
  constructor() {}

  /** The equations and Newton state of the solves (one per solution, reused). */
  private readonly equations = new CatenaryEquations(this);
  /** 1/EA of the last solve [1/N] (0: inextensible). */
  private invEa = 0;
  private pointBuffer: CatenaryPoint[] = [];

  /** Fairlead tension magnitude √(H² + V²) [N]. */
  get fairleadTension(): number {
    return Math.sqrt(this.fairleadHorizontal ** 2 + this.fairleadVertical ** 2);
  }

  /** Anchor tension magnitude [N]. */
  get anchorTension(): number {
    return Math.sqrt(this.anchorHorizontal ** 2 + this.anchorVertical ** 2);
  }

  /**
   * Solves the line for `input` in place and returns `this`.
   * @param warmStart start the Newton iterations from the current tensions (ignored when they are zero or
   *   when `input.initialGuess` is given).
   * @throws MooringError for an invalid or impossible configuration (`mooring.not-converged` when no start converges).
   */
  solve(input: Readonly<CatenaryInput>, warmStart = false): this {
    const xf = input.horizontalSpan;
    let zf = input.verticalSpan;
    const length = input.length;
    const ea = input.ea;
    const w = input.weight;
    const cb = input.seabedFriction ?? 0;
    // The checks of validateCatenaryInput inline (no call per solve); it runs only to throw its message.
    const valid = length > 0 && length < Infinity && xf >= 0 && xf < Infinity && ea > 0 && w >= 0 && w < Infinity && cb >= 0 && cb < Infinity && zf >= -1e-9 * length && zf < Infinity;
    if (!valid) validateCatenaryInput(xf, zf, length, ea, w, cb);
    if (zf < 0) zf = 0; // within the round-off band accepted by validate
    this.horizontalSpan = xf;
    this.verticalSpan = zf;
    this.length = length;
    this.ea = ea;
    this.weight = w;
    this.seabedFriction = cb;
    this.invEa = ea === Infinity ? 0 : 1 / ea;
    this.iterations = 0;
    const distance = Math.sqrt(xf * xf + zf * zf);

    if (w === 0) {
      this.solveWeightless(distance);
      return this;
    }
    // Unstretched length hanging vertically to the seabed when the line is slack: z = s + w s²/(2 EA).
    const hanging = (2 * zf) / (1 + Math.sqrt(1 + 2 * w * zf * this.invEa));
    if (hanging <= length && xf <= length - hanging) {
      this.setSlack(hanging);
      return this;
    }
    if (ea === Infinity && distance >= length) {
      throw new MooringError(
        'mooring.impossible',
        `anchor–fairlead distance ${fmt(distance)} m ${distance > length ? 'exceeds' : 'equals'} the stretched line ` +
          `length ${fmt(length)} m under any tension (inextensible line, ea = Infinity); ` +
          'lengthen the line, move the anchor closer or give a finite ea.',
        { field: 'length' },
      );
    }
    if (zf === 0) {
      this.solveOnSeabed(xf);
      return this;
    }
    if (xf <= VERTICAL_RATIO * zf) {
      this.solveVertical(xf, zf);
      return this;
    }
    // The general profiles (suspended, taut, touchdown): Newton iterations on (H, V) from the given guess, the current
    // tensions (warm start) or the cold guess, then from the cold guess, then from the bracketing fallback. Inline in
    // solve (not a method of its own): the call cost ~3 % of a mooring system's loads (bench/mooring.bench.ts).
    const tol = (input.tolerance ?? DEFAULT_TOLERANCE) * distance;
    const maxIterations = input.maxIterations ?? DEFAULT_MAX_ITERATIONS;
    const equations = this.equations;
    equations.start();
    let h0: number;
    let v0: number;
    const guess = input.initialGuess;
    if (guess && guess.fairleadHorizontal > 0 && guess.fairleadVertical > 0) {
      h0 = guess.fairleadHorizontal;
      v0 = guess.fairleadVertical;
    } else if (warmStart && this.fairleadHorizontal > 0 && this.fairleadVertical > 0) {
      h0 = this.fairleadHorizontal;
      v0 = this.fairleadVertical;
    } else {
      equations.coldGuess(distance);
      h0 = equations.guessHorizontal;
      v0 = equations.guessVertical;
    }
    let converged = equations.iterate(h0, v0, tol, maxIterations);
    if (!converged && (guess || warmStart)) {
      equations.coldGuess(distance);
      converged = equations.iterate(equations.guessHorizontal, equations.guessVertical, tol, maxIterations);
    }
    if (!converged) {
      const [hb, vb] = equations.bracket();
      converged = equations.iterate(hb, vb, tol, maxIterations);
    }
    this.iterations = equations.iterations;
    if (!converged) throw this.notConverged();
    this.fairleadHorizontal = equations.horizontal;
    this.fairleadVertical = equations.vertical;
    this.finishNewton(distance);
    return this;
  }

  /** The `mooring.not-converged` error of a general profile that no start reached (cold path, out of {@link solve}). */
  private notConverged(): MooringError {
    const equations = this.equations;
    return new MooringError(
      'mooring.not-converged',
      `catenary did not converge for horizontalSpan ${fmt(this.horizontalSpan)} m, verticalSpan ${fmt(this.verticalSpan)} m, length ` +
        `${fmt(this.length)} m, ea ${fmt(this.ea)} N, weight ${fmt(this.weight)} N/m (residual ${fmt(Math.hypot(equations.ex, equations.ez))} m); ` +
        'please report this configuration.',
    );
  }


  /**
   * Line shape as `n` points from the anchor to the fairlead at equal unstretched arc-length steps, in the
   * line plane (x from the anchor, z up from the anchor) [m]. The array and its point objects are reused by
   * the next call on this solution: copy them to keep them.
   */
  points(n: number): CatenaryPoint[] {
    const count = checkPointCount(n);
    const buffer = this.pointBuffer;
    while (buffer.length < count) buffer.push({ x: 0, z: 0 });
    buffer.length = count;
    for (let i = 0; i < count; i++) {
      const s = count === 1 ? this.length : (this.length * i) / (count - 1);
      const p = buffer[i]!;
      p.x = catenaryXAt(this, s);
      p.z = catenaryZAt(this, s);
    }
    return buffer;
  }

  /**
   * Line shape into an interleaved buffer `[x0, z0, x1, z1, …]` of at least 2n entries (for drawing without
   * allocation). Returns `out`.
   */
  pointsInto(n: number, out: Float64Array | number[]): Float64Array | number[] {
    const count = checkPointCount(n);
    if (out.length < 2 * count) {
      throw new MooringError('mooring.buffer-too-small', `pointsInto needs a buffer of ${2 * count} numbers for ${count} points, got ${out.length}.`, { field: 'out' });
    }
    for (let i = 0; i < count; i++) {
      const s = count === 1 ? this.length : (this.length * i) / (count - 1);
      out[2 * i] = catenaryXAt(this, s);
      out[2 * i + 1] = catenaryZAt(this, s);
    }
    return out;
  }


  /** Position along the line plane of the point at unstretched arc length s from the anchor [m]. */
  xAt(s: number): number {
    return catenaryXAt(this, s);
  }

  /** Height above the anchor of the point at unstretched arc length s from the anchor [m]. */
  zAt(s: number): number {
    return catenaryZAt(this, s);
  }


  private setStiffness(hx: number, hz: number, vx: number, vz: number): void {
    this.stiffness[0][0] = hx;
    this.stiffness[0][1] = hz;
    this.stiffness[1][0] = vx;
    this.stiffness[1][1] = vz;
  }

  private setSlack(hanging: number): void {
    const w = this.weight;
    this.fairleadHorizontal = 0;
    this.fairleadVertical = w * hanging;
    this.anchorHorizontal = 0;
    this.anchorVertical = 0;
    this.lengthOnSeabed = this.length - hanging;
    this.profileType = 'slack';
    // V = w s with z = s + w s²/(2 EA): ∂V/∂z = w / (1 + w s / EA). No horizontal stiffness while slack.
    this.setStiffness(0, 0, 0, w / (1 + w * hanging * this.invEa));
  }

  /** Weightless line: a straight elastic bar, T = EA (d − L)/L when d > L, otherwise slack. */
  private solveWeightless(distance: number): void {
    const { length, ea } = this;
    this.lengthOnSeabed = 0;
    if (ea === Infinity) {
      throw new MooringError(
        'mooring.impossible',
        'a weightless inextensible line (weight 0, ea = Infinity) has no defined tension; give a finite ea or a weight.',
        { field: 'ea' },
      );
    }
    if (distance <= length || distance === 0) {
      this.fairleadHorizontal = this.fairleadVertical = this.anchorHorizontal = this.anchorVertical = 0;
      this.profileType = 'slack';
      this.setStiffness(0, 0, 0, 0);
      return;
    }
    const tension = (ea * (distance - length)) / length;
    const nx = this.horizontalSpan / distance;
    const nz = this.verticalSpan / distance;
    this.fairleadHorizontal = this.anchorHorizontal = tension * nx;
    this.fairleadVertical = this.anchorVertical = tension * nz;
    this.profileType = 'taut';
    // Bar stiffness: EA/L along the line, T/d across it.
    const axial = ea / length;
    const lateral = tension / distance;
    this.setStiffness(
      axial * nx * nx + lateral * nz * nz,
      (axial - lateral) * nx * nz,
      (axial - lateral) * nx * nz,
      axial * nz * nz + lateral * nx * nx,
    );
  }

  /** Fairlead on the seabed, line stretched along it (Jonkman eq. 2-3 with V = 0). */
  private solveOnSeabed(xf: number): void {
    const { length, weight: w, seabedFriction: cb, ea } = this;
    const cbw = cb * w;
    // Without friction, or when the tension survives to the anchor: x = L + H L/EA − cb w L²/(2 EA).
    let h = ((xf - length) * ea) / length + 0.5 * cbw * length;
    let dxdh = length / ea;
    if (cbw > 0 && h < cbw * length) {
      // Friction takes the tension to zero before the anchor: x = L + H²/(2 EA cb w).
      h = Math.sqrt(2 * ea * cbw * (xf - length));
      dxdh = h / (ea * cbw);
    }
    this.fairleadHorizontal = h;
    this.fairleadVertical = 0;
    this.anchorHorizontal = Math.max(h - cbw * length, 0);
    this.anchorVertical = 0;
    this.lengthOnSeabed = length;
    this.profileType = 'seabed';
    // ∂V/∂z is unbounded for a stretched line lifting off; like MoorPy use the slack-line value w.
    this.setStiffness(1 / dxdh, 0, 0, w);
  }

  /**
   * Fairlead (almost) straight above the anchor, line fully suspended: z = L + (V L − w L²/2)/EA, and to first
   * order in x, x = H [ln(V/V_A)/w + L/EA] (the h → 0 limit of Jonkman eq. 2-1).
   */
  private solveVertical(xf: number, zf: number): void {
    const { length, weight: w, ea, invEa } = this;
    const v = ((zf - length) * ea) / length + 0.5 * w * length;
    const va = Math.max(v - w * length, 0);
    const dxdh = va > 0 ? Math.log(v / va) / w + length * invEa : Infinity;
    const kx = 1 / dxdh;
    this.fairleadHorizontal = this.anchorHorizontal = kx * xf;
    this.fairleadVertical = v;
    this.anchorVertical = va;
    this.lengthOnSeabed = 0;
    this.profileType = 'vertical';
    this.setStiffness(kx, 0, 0, ea / length);
  }

  /** Anchor tensions, seabed length, profile and stiffness from the converged (H, V). */
  private finishNewton(distance: number): void {
    const h = this.fairleadHorizontal;
    const v = this.fairleadVertical;
    const { length, weight: w, seabedFriction: cb } = this;
    const { jxh, jxv, jzh, jzv } = this.equations;
    const det = jxh * jzv - jxv * jzh;
    this.setStiffness(jzv / det, -jxv / det, -jzh / det, jxh / det);
    if (v >= w * length) {
      this.anchorHorizontal = h;
      this.anchorVertical = v - w * length;
      this.lengthOnSeabed = 0;
      this.profileType = distance >= length ? 'taut' : 'suspended';
    } else {
      const lb = length - v / w;
      this.lengthOnSeabed = lb;
      this.anchorVertical = 0;
      this.anchorHorizontal = Math.max(h - cb * w * lb, 0);
      this.profileType = this.anchorHorizontal > 0 ? 'touchdown' : 'touchdown-friction';
    }
  }
}

/**
 * Solves a quasi-static elastic catenary (API.md). Returns a new {@link CatenarySolution}; for per-frame use
 * keep the solution and call `solution.solve(input, true)` to re-solve in place with a warm start.
 * @throws MooringError when the configuration is invalid or cannot exist.
 */
export function solveCatenary(input: Readonly<CatenaryInput>): CatenarySolution {
  return new CatenarySolution().solve(input);
}
