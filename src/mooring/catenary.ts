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
import { MooringError } from './errors.js';
import { formatNumber as fmt } from './format.js';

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

const DEFAULT_TOLERANCE = 1e-9;
const DEFAULT_MAX_ITERATIONS = 50;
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

  // Residuals and Jacobian of the last evaluation (kept as fields so that a solve allocates nothing).
  private ex = 0;
  private ez = 0;
  private jxh = 0;
  private jxv = 0;
  private jzh = 0;
  private jzv = 0;
  private invEa = 0;
  /**
   * Starting H of the Newton iterations (written by the cold initial guess) [N].
   * @internal
   */
  guessHorizontal = 0;
  /**
   * Starting V of the Newton iterations [N].
   * @internal
   */
  guessVertical = 0;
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
   * @throws MooringError for an invalid or impossible configuration.
   */
  solve(input: Readonly<CatenaryInput>, warmStart = false): this {
    const xf = input.horizontalSpan;
    let zf = input.verticalSpan;
    const length = input.length;
    const ea = input.ea;
    const w = input.weight;
    const cb = input.seabedFriction ?? 0;
    // The checks of validate inline (no call per solve); validate itself runs only to throw its message.
    const valid = length > 0 && length < Infinity && xf >= 0 && xf < Infinity && ea > 0 && w >= 0 && w < Infinity && cb >= 0 && cb < Infinity && zf >= -1e-9 * length && zf < Infinity;
    if (!valid) validate(xf, zf, length, ea, w, cb);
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

    const tol = (input.tolerance ?? DEFAULT_TOLERANCE) * distance;
    const maxIterations = input.maxIterations ?? DEFAULT_MAX_ITERATIONS;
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
      coldGuess(xf, zf, length, w, this.invEa, distance, this);
      h0 = this.guessHorizontal;
      v0 = this.guessVertical;
    }
    let converged = this.newton(h0, v0, tol, maxIterations);
    if (!converged && (guess || warmStart)) {
      coldGuess(xf, zf, length, w, this.invEa, distance, this);
      converged = this.newton(this.guessHorizontal, this.guessVertical, tol, maxIterations);
    }
    if (!converged) {
      const [hb, vb] = this.bracket();
      converged = this.newton(hb, vb, tol, maxIterations);
    }
    if (!converged) {
      throw new MooringError(
        'mooring.not-converged',
        `catenary did not converge for horizontalSpan ${fmt(xf)} m, verticalSpan ${fmt(zf)} m, length ` +
          `${fmt(length)} m, ea ${fmt(ea)} N, weight ${fmt(w)} N/m (residual ${fmt(Math.hypot(this.ex, this.ez))} m); ` +
          'please report this configuration.',
      );
    }
    this.finishNewton(distance);
    return this;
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
      p.x = this.xAt(s);
      p.z = this.zAt(s);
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
      out[2 * i] = this.xAt(s);
      out[2 * i + 1] = this.zAt(s);
    }
    return out;
  }

  /** Position along the line plane of the point at unstretched arc length s from the anchor [m]. */
  xAt(s: number): number {
    const { fairleadHorizontal: h, weight: w, invEa } = this;
    switch (this.profileType) {
      case 'slack':
        if (w === 0) return (this.horizontalSpan * s) / this.length;
        if (s <= this.lengthOnSeabed) return this.lengthOnSeabed > 0 ? (this.horizontalSpan * s) / this.lengthOnSeabed : 0;
        return this.horizontalSpan;
      case 'vertical':
        return (this.horizontalSpan * s) / this.length;
      case 'seabed':
        return s + this.seabedStretch(s);
      case 'touchdown':
      case 'touchdown-friction': {
        const lb = this.lengthOnSeabed;
        if (s <= lb) return s + this.seabedStretch(s);
        const sigma = s - lb;
        return lb + this.seabedStretch(lb) + (h / w) * Math.asinh((w * sigma) / h) + h * sigma * invEa;
      }
      case 'suspended':
      case 'taut': {
        if (w === 0) return (this.horizontalSpan * s) / this.length;
        const va = this.anchorVertical;
        return (h / w) * asinhDifference(va + w * s, va, h, w * s) + h * s * invEa;
      }
    }
  }

  /** Height above the anchor of the point at unstretched arc length s from the anchor [m]. */
  zAt(s: number): number {
    const { fairleadHorizontal: h, weight: w, invEa } = this;
    switch (this.profileType) {
      case 'slack': {
        if (w === 0) return (this.verticalSpan * s) / this.length;
        const sigma = s - this.lengthOnSeabed;
        return sigma <= 0 ? 0 : sigma + 0.5 * w * sigma * sigma * invEa;
      }
      case 'seabed':
        return 0;
      case 'vertical':
        return s + (this.anchorVertical * s + 0.5 * w * s * s) * invEa;
      case 'touchdown':
      case 'touchdown-friction': {
        const sigma = s - this.lengthOnSeabed;
        if (sigma <= 0) return 0;
        const v = w * sigma;
        return (v * v) / (w * (Math.sqrt(h * h + v * v) + h)) + 0.5 * w * sigma * sigma * invEa;
      }
      case 'suspended':
      case 'taut': {
        if (w === 0) return (this.verticalSpan * s) / this.length;
        const va = this.anchorVertical;
        const vs = va + w * s;
        const sa = Math.sqrt(h * h + vs * vs);
        const sb = Math.sqrt(h * h + va * va);
        return (w * s * (vs + va)) / (w * (sa + sb)) + (va * s + 0.5 * w * s * s) * invEa;
      }
    }
  }

  /** Elastic stretch ∫₀ˢ T/EA of the seabed part up to unstretched arc length s, with friction [m]. */
  private seabedStretch(s: number): number {
    if (this.invEa === 0) return 0;
    const h = this.fairleadHorizontal;
    const cbw = this.seabedFriction * this.weight;
    const lb = this.lengthOnSeabed;
    if (cbw === 0) return h * s * this.invEa;
    // Tension T(t) = max(H − cb w (lb − t), 0): zero up to t0, then rising linearly to H at the touchdown point.
    const t0 = Math.max(lb - h / cbw, 0);
    if (s <= t0) return 0;
    return ((h - cbw * lb) * (s - t0) + 0.5 * cbw * (s * s - t0 * t0)) * this.invEa;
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

  /**
   * Evaluates the span residuals (x(H, V) − xf, z(H, V) − zf) and the Jacobian ∂(x, z)/∂(H, V) of
   * Jonkman eqs. 2-1/2-2 (suspended) or 2-3/2-4 (seabed contact), written with cancellation-free
   * differences so that taut, nearly weightless lines keep full precision.
   */
  private evaluate(h: number, v: number): void {
    const { length, weight: w, invEa, seabedFriction: cb } = this;
    const wl = w * length;
    const va = v - wl;
    const sa = Math.sqrt(h * h + v * v);
    if (va >= 0) {
      const sb = Math.sqrt(h * h + va * va);
      const asinhDiff = asinhDifference(v, va, h, wl);
      const sqrtDiff = (wl * (v + va)) / (sa + sb); // √(h²+v²) − √(h²+va²)
      const ratioDiff = (h * h * wl * (v + va)) / ((v * sb + va * sa) * sa * sb); // v/sa − va/sb
      this.ex = (h / w) * asinhDiff + h * length * invEa - this.horizontalSpan;
      this.ez = sqrtDiff / w + 0.5 * length * (v + va) * invEa - this.verticalSpan;
      this.jxh = (asinhDiff - ratioDiff) / w + length * invEa;
      this.jxv = -(h * sqrtDiff) / (w * sa * sb);
      this.jzh = this.jxv;
      this.jzv = ratioDiff / w + length * invEa;
      return;
    }
    const lb = length - v / w;
    const riseRatio = v / (sa + h); // (√(h²+v²) − h)/v, stable
    let fx = 0;
    let fxh = 0;
    let fxv = 0;
    const cbw = cb * w;
    if (cbw > 0 && invEa > 0) {
      if (cbw * lb <= h) {
        fx = -0.5 * cbw * lb * lb * invEa;
        fxv = cb * lb * invEa;
      } else {
        const xb = lb - h / cbw;
        fx = -0.5 * cbw * (lb * lb - xb * xb) * invEa;
        fxh = -xb * invEa;
        fxv = (h / w) * invEa;
      }
    }
    this.ex = lb + (h / w) * Math.asinh(v / h) + h * length * invEa + fx - this.horizontalSpan;
    this.ez = (v * riseRatio) / w + 0.5 * v * v * invEa / w - this.verticalSpan;
    this.jxh = (Math.asinh(v / h) - v / sa) / w + length * invEa + fxh;
    this.jxv = -(v * riseRatio) / (w * sa) + fxv;
    this.jzh = -(v * riseRatio) / (w * sa);
    this.jzv = v / (w * sa) + v * invEa / w;
  }

  /** Damped Newton iterations on (H, V) from (h, v); true when both spans converged to `tol` [m]. */
  private newton(h: number, v: number, tol: number, maxIterations: number): boolean {
    this.evaluate(h, v);
    let residual = this.ex * this.ex + this.ez * this.ez;
    for (let it = 0; it <= maxIterations; it++) {
      if (Math.abs(this.ex) <= tol && Math.abs(this.ez) <= tol) {
        this.fairleadHorizontal = h;
        this.fairleadVertical = v;
        this.iterations += it;
        return true;
      }
      if (it === maxIterations) break;
      const det = this.jxh * this.jzv - this.jxv * this.jzh;
      if (!(Math.abs(det) > 0) || !Number.isFinite(det)) break;
      const dh = -(this.jzv * this.ex - this.jxv * this.ez) / det;
      const dv = -(this.jxh * this.ez - this.jzh * this.ex) / det;
      let step = 1;
      let hn = h;
      let vn = v;
      for (let search = 0; search < 30; search++) {
        hn = h + step * dh;
        vn = v + step * dv;
        // Tensions stay positive: a step through zero is cut to a tenth of the current value.
        if (!(hn > 0)) hn = 0.1 * h;
        if (!(vn > 0)) vn = 0.1 * v;
        this.evaluate(hn, vn);
        const trial = this.ex * this.ex + this.ez * this.ez;
        if (trial < residual || !Number.isFinite(residual)) {
          residual = trial;
          break;
        }
        step *= 0.5;
        if (search === 29) residual = trial;
      }
      if (!Number.isFinite(residual)) break;
      h = hn;
      v = vn;
    }
    this.iterations += maxIterations;
    return false;
  }

  /**
   * Robust fallback: nested bracketing. For fixed H, z(H, V) increases monotonically with V, so V(H) is found
   * by bisection; then x(H, V(H)) increases with H (the line stiffness is positive), so H is found by bisection
   * on log H. Returns (H, V) for a final Newton polish.
   */
  private bracket(): [number, number] {
    const scale = Math.max(this.weight * this.length, 1e-300);
    const vFor = (h: number): number => {
      let lo = 0;
      let hi = Math.max(scale, h);
      for (let k = 0; k < 2000; k++) {
        this.evaluate(h, hi);
        if (this.ez > 0) break;
        lo = hi;
        hi *= 2;
      }
      for (let k = 0; k < 200 && hi - lo > 1e-15 * hi; k++) {
        const mid = 0.5 * (lo + hi);
        this.evaluate(h, mid);
        if (this.ez > 0) hi = mid;
        else lo = mid;
      }
      return 0.5 * (lo + hi);
    };
    let hLo = 1e-12 * scale;
    let hHi = scale;
    for (let k = 0; k < 2000; k++) {
      this.evaluate(hHi, vFor(hHi));
      if (this.ex > 0) break;
      hLo = hHi;
      hHi *= 2;
    }
    for (let k = 0; k < 200 && hHi - hLo > 1e-13 * hHi; k++) {
      const mid = Math.sqrt(hLo * hHi);
      this.evaluate(mid, vFor(mid));
      if (this.ex > 0) hHi = mid;
      else hLo = mid;
    }
    const h = 0.5 * (hLo + hHi);
    return [h, vFor(h)];
  }

  /** Anchor tensions, seabed length, profile and stiffness from the converged (H, V). */
  private finishNewton(distance: number): void {
    const h = this.fairleadHorizontal;
    const v = this.fairleadVertical;
    const { length, weight: w, seabedFriction: cb } = this;
    const det = this.jxh * this.jzv - this.jxv * this.jzh;
    this.setStiffness(this.jzv / det, -this.jxv / det, -this.jzh / det, this.jxh / det);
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

/**
 * asinh(a/h) − asinh(b/h) for a ≥ b ≥ 0 without cancellation: asinh((a − b)(a + b)/(a√(h²+b²) + b√(h²+a²))),
 * with a − b = `difference` passed exactly (w·s) rather than recomputed from rounded a and b.
 */
function asinhDifference(a: number, b: number, h: number, difference: number): number {
  const sa = Math.sqrt(h * h + a * a);
  const sb = Math.sqrt(h * h + b * b);
  return Math.asinh((difference * (a + b)) / (a * sb + b * sa));
}

/**
 * Initial guess of Peyrot & Goulois (1979), as used by FAST v7 and MoorPy: λ0 from the chord, H0 = |w x/(2 λ0)|,
 * V0 = w/2 (z / tanh λ0 + L); for a line that must stretch, the straight elastic bar tension instead.
 */
function coldGuess(
  xf: number,
  zf: number,
  length: number,
  w: number,
  invEa: number,
  distance: number,
  out: { guessHorizontal: number; guessVertical: number },
): void {
  if (distance >= length) {
    const tension = invEa > 0 ? (distance - length) / (length * invEa) : 0;
    const lambda = 0.2;
    const hCat = Math.abs((0.5 * w * xf) / lambda);
    out.guessHorizontal = Math.max(hCat, (tension * xf) / distance);
    out.guessVertical = Math.max(0.5 * w * (zf / Math.tanh(lambda) + length), (tension * zf) / distance + w * length);
    return;
  }
  const lambda = Math.sqrt(3 * ((length * length - zf * zf) / (xf * xf) - 1));
  out.guessHorizontal = Math.max(Math.abs((0.5 * w * xf) / lambda), 1e-9 * w * length);
  out.guessVertical = 0.5 * w * (zf / Math.tanh(lambda) + length);
}

function check(value: number, field: string, unit: string, rule: string, ok: boolean): void {
  if (!ok) throw new MooringError('mooring.invalid-input', `catenary ${field} must be ${rule}, got ${fmt(value)}${unit}.`, { field });
}

/** Input validation without allocation (it runs on every per-frame solve). */
function validate(xf: number, zf: number, length: number, ea: number, w: number, cb: number): void {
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

function checkPointCount(n: number): number {
  if (!Number.isInteger(n) || n < 1) {
    throw new MooringError('mooring.invalid-input', `points(n) needs a whole number of points ≥ 1, got ${fmt(n)}.`, { field: 'n' });
  }
  return n;
}
