/**
 * Exact Fourier integrals of a piecewise-linear function (Filon's idea with linear pieces): ∫ f(x) cos(w x) dx and
 * ∫ f(x) sin(w x) dx over the polyline through (x_k, f_k), with no aliasing however coarse the pieces are against
 * the period 2π/w (Filon 1928, "On a quadrature formula for trigonometric integrals", Proc. R. Soc. Edinburgh 49).
 */

/**
 * ∫ f(x) cos(w x) dx and ∫ f(x) sin(w x) dx of the piecewise-linear f through (x_k, f_k), k < `count`, exact, written to
 * out[0] and out[1] (returns `out`). Uses precomputed c_k = cos(w x_k), s_k = sin(w x_k); pieces with x_{k+1} ≤ x_k are
 * skipped. Units: those of f times x.
 */
export function linearFourierIntegrals(x: ArrayLike<number>, f: ArrayLike<number>, c: ArrayLike<number>, s: ArrayLike<number>, w: number, count: number, out: Float64Array): Float64Array {
  let cosine = 0;
  let sine = 0;
  for (let k = 0; k + 1 < count; k++) {
    const h = x[k + 1]! - x[k]!;
    if (!(h > 0)) continue;
    const f0 = f[k]!;
    const f1 = f[k + 1]!;
    const wh = w * h;
    if (Math.abs(wh) < 1e-2) {
      // Simpson's rule on f·cos and f·sin (the closed form below loses digits to cancellation when wh is small).
      const half = 0.5 * wh;
      const ch = Math.cos(half);
      const sh = Math.sin(half);
      const cm = c[k]! * ch - s[k]! * sh;
      const sm = s[k]! * ch + c[k]! * sh;
      const fm = 0.5 * (f0 + f1);
      cosine += (h / 6) * (f0 * c[k]! + 4 * fm * cm + f1 * c[k + 1]!);
      sine += (h / 6) * (f0 * s[k]! + 4 * fm * sm + f1 * s[k + 1]!);
      continue;
    }
    const slope = (f1 - f0) / h;
    // ∫ f cos = [f sin/w + f' cos/w²], ∫ f sin = [−f cos/w + f' sin/w²]
    cosine += (f1 * s[k + 1]! - f0 * s[k]!) / w + (slope * (c[k + 1]! - c[k]!)) / (w * w);
    sine += (-f1 * c[k + 1]! + f0 * c[k]!) / w + (slope * (s[k + 1]! - s[k]!)) / (w * w);
  }
  out[0] = cosine;
  out[1] = sine;
  return out;
}
