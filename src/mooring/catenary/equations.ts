/**
 * The equations of a catenary with a Newton solve on the fairlead tensions (H, V): span residuals and the analytic
 * Jacobian J = ∂(x, z)/∂(H, V) of Jonkman (2007) eqs. 2-1/2-2 (fully suspended) and 2-3/2-4 (seabed contact with
 * friction), the cold initial guess of Peyrot & Goulois (1979), damped Newton iterations and the bracketing fallback.
 * Internal to `CatenarySolution`: one instance per solution, reused by every solve, so a solve allocates nothing.
 */
import type { CatenaryShape } from './shape.js';

/**
 * asinh(a/h) − asinh(b/h) for a ≥ b ≥ 0 without cancellation: asinh((a − b)(a + b)/(a√(h²+b²) + b√(h²+a²))),
 * with a − b = `difference` passed exactly (w·s) rather than recomputed from rounded a and b.
 */
export function asinhDifference(a: number, b: number, h: number, difference: number): number {
  const sa = Math.sqrt(h * h + a * a);
  const sb = Math.sqrt(h * h + b * b);
  return Math.asinh((difference * (a + b)) / (a * sb + b * sa));
}

/**
 * The span residuals of a line and their Jacobian at the last (H, V) evaluated, and the Newton result. The line (spans,
 * length, EA, weight > 0, friction) is read from `line`, the solution being solved, as {@link start} found it.
 */
export class CatenaryEquations {
  /** 1/EA of the line [1/N] (0: inextensible). */
  private invEa = 0;
  /** Span residuals x(H, V) − xf, z(H, V) − zf of the last evaluation [m]. */
  ex = 0;
  ez = 0;
  /** Jacobian ∂(x, z)/∂(H, V) of the last evaluation [m/N]. */
  jxh = 0;
  jxv = 0;
  jzh = 0;
  jzv = 0;
  /** Converged fairlead tensions H, V of the last successful {@link iterate} [N]. */
  horizontal = 0;
  vertical = 0;
  /** Newton iterations used since {@link setLine}. */
  iterations = 0;
  /** Starting H and V of the cold initial guess [N] (written by {@link coldGuess}). */
  guessHorizontal = 0;
  guessVertical = 0;

  /** Equations of `line` (read at every evaluation; {@link start} before each solve). */
  constructor(private readonly line: Readonly<CatenaryShape>) {}

  /** Starts a solve of the line as it now is: takes its 1/EA and clears the iteration count. */
  start(): void {
    const ea = this.line.ea;
    this.invEa = ea === Infinity ? 0 : 1 / ea;
    this.iterations = 0;
  }

  /**
   * Evaluates the span residuals (x(H, V) − xf, z(H, V) − zf) and the Jacobian ∂(x, z)/∂(H, V) of
   * Jonkman eqs. 2-1/2-2 (suspended) or 2-3/2-4 (seabed contact), written with cancellation-free
   * differences so that taut, nearly weightless lines keep full precision.
   */
  evaluate(h: number, v: number): void {
    const { length, weight: w, seabedFriction: cb, horizontalSpan, verticalSpan } = this.line;
    const invEa = this.invEa;
    const wl = w * length;
    const va = v - wl;
    const sa = Math.sqrt(h * h + v * v);
    if (va >= 0) {
      const sb = Math.sqrt(h * h + va * va);
      const asinhDiff = asinhDifference(v, va, h, wl);
      const sqrtDiff = (wl * (v + va)) / (sa + sb); // √(h²+v²) − √(h²+va²)
      const ratioDiff = (h * h * wl * (v + va)) / ((v * sb + va * sa) * sa * sb); // v/sa − va/sb
      this.ex = (h / w) * asinhDiff + h * length * invEa - horizontalSpan;
      this.ez = sqrtDiff / w + 0.5 * length * (v + va) * invEa - verticalSpan;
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
    this.ex = lb + (h / w) * Math.asinh(v / h) + h * length * invEa + fx - horizontalSpan;
    this.ez = (v * riseRatio) / w + 0.5 * v * v * invEa / w - verticalSpan;
    this.jxh = (Math.asinh(v / h) - v / sa) / w + length * invEa + fxh;
    this.jxv = -(v * riseRatio) / (w * sa) + fxv;
    this.jzh = -(v * riseRatio) / (w * sa);
    this.jzv = v / (w * sa) + v * invEa / w;
  }

  /** Damped Newton iterations on (H, V) from (h, v); true when both spans converged to `tol` [m] (then (H, V) is in `horizontal`, `vertical`). */
  iterate(h: number, v: number, tol: number, maxIterations: number): boolean {
    this.evaluate(h, v);
    let residual = this.ex * this.ex + this.ez * this.ez;
    for (let it = 0; it <= maxIterations; it++) {
      if (Math.abs(this.ex) <= tol && Math.abs(this.ez) <= tol) {
        this.horizontal = h;
        this.vertical = v;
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
  bracket(): [number, number] {
    const scale = Math.max(this.line.weight * this.line.length, 1e-300);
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

  /** Cold initial guess for the line into `guessHorizontal`, `guessVertical`. */
  coldGuess(distance: number): void {
    const line = this.line;
    coldGuess(line.horizontalSpan, line.verticalSpan, line.length, line.weight, this.invEa, distance, this);
  }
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
