/**
 * Vector fitting (Gustavsen & Semlyen 1999, "Rational approximation of frequency domain responses by vector fitting",
 * IEEE Trans. Power Delivery 14(3)) of one entry, in the normalised frequency ω' = ω/ω_max with values normalised by
 * s_B: iterated linear least squares with a weight function σ(s) = 1 + Σ ρ/(s − q) whose zeros become the next poles,
 * forced stable by reflecting any pole of the right half-plane. The real pole–residue basis is shared with the
 * residue fits (residues.ts, passivity.ts).
 */
import type { Complex } from '../../math/complex.js';
import { leastSquares } from '../../math/leastSquares.js';
import { partialFractionZeros } from '../../math/partialFractionZeros.js';

/** A pole set: real poles and complex pairs (Im > 0). */
export interface Poles {
  real: number[];
  pairs: { re: number; im: number }[];
  /** With a direct term d·s (a correction of A∞ by d) as the last basis function. */
  direct?: boolean;
}

export function basisSize(poles: Poles): number {
  return poles.real.length + 2 * poles.pairs.length + (poles.direct ? 1 : 0);
}

/** φ_m(iw) of the real basis into (re, im) arrays: 1/(s − a); 1/(s − p) + 1/(s − p̄); i/(s − p) − i/(s − p̄). */
export function basis(poles: Poles, w: number, re: Float64Array, im: Float64Array): void {
  let m = 0;
  for (const a of poles.real) {
    const d = a * a + w * w;
    re[m] = -a / d;
    im[m] = -w / d;
    m++;
  }
  for (const p of poles.pairs) {
    // 1/(iw − p) = (−pr − i(w − pi)) / (pr² + (w − pi)²)
    const d1 = p.re * p.re + (w - p.im) * (w - p.im);
    const d2 = p.re * p.re + (w + p.im) * (w + p.im);
    const ar = -p.re / d1;
    const ai = -(w - p.im) / d1;
    const br = -p.re / d2;
    const bi = -(w + p.im) / d2;
    re[m] = ar + br;
    im[m] = ai + bi;
    // i·a − i·b = (−ai + bi) + i(ar − br)
    re[m + 1] = -ai + bi;
    im[m + 1] = ar - br;
    m += 2;
  }
  if (poles.direct) {
    re[m] = 0;
    im[m] = w;
  }
}

/** Stable poles from zeros: reflect the right half-plane, split into real poles and pairs. */
function polesFromZeros(zeros: Complex[]): Poles {
  const out: Poles = { real: [], pairs: [] };
  for (const z of zeros) {
    const size = Math.hypot(z.re, z.im);
    const re = -Math.max(Math.abs(z.re), 1e-6 * size);
    if (Math.abs(z.im) <= 1e-7 * size) out.real.push(re);
    else if (z.im > 0) out.pairs.push({ re, im: z.im });
  }
  return out;
}

/** Data of one entry in normalised units, with the row weights of the real and imaginary equations. */
export interface FitData {
  w: Float64Array;
  fre: Float64Array;
  fim: Float64Array;
  weightRe: Float64Array;
  weightIm: Float64Array;
}

/** One vector-fitting pass: new poles from the current ones. */
function relocate(data: FitData, poles: Poles): Poles {
  const size = basisSize({ ...poles, direct: false });
  const numerator = basisSize(poles);
  const rows = 2 * data.w.length;
  const cols = numerator + size;
  const a = new Float64Array(rows * cols);
  const b = new Float64Array(rows);
  const re = new Float64Array(numerator);
  const im = new Float64Array(numerator);
  for (let k = 0; k < data.w.length; k++) {
    basis(poles, data.w[k]!, re, im);
    const fr = data.fre[k]!;
    const fi = data.fim[k]!;
    const wr = data.weightRe[k]!;
    const wi = data.weightIm[k]!;
    for (let m = 0; m < numerator; m++) {
      a[(2 * k) * cols + m] = wr * re[m]!;
      a[(2 * k + 1) * cols + m] = wi * im[m]!;
    }
    for (let m = 0; m < size; m++) {
      // c·φ − f·c̃·φ = f
      a[(2 * k) * cols + numerator + m] = -wr * (fr * re[m]! - fi * im[m]!);
      a[(2 * k + 1) * cols + numerator + m] = -wi * (fr * im[m]! + fi * re[m]!);
    }
    b[2 * k] = wr * fr;
    b[2 * k + 1] = wi * fi;
  }
  const x = leastSquares(a, b, rows, cols, new Float64Array(cols));
  // σ residues per complex pole.
  const q: Complex[] = [];
  const rho: Complex[] = [];
  let m = numerator;
  for (const p of poles.real) {
    q.push({ re: p, im: 0 });
    rho.push({ re: x[m]!, im: 0 });
    m++;
  }
  for (const p of poles.pairs) {
    q.push({ re: p.re, im: p.im }, { re: p.re, im: -p.im });
    rho.push({ re: x[m]!, im: x[m + 1]! }, { re: x[m]!, im: -x[m + 1]! });
    m += 2;
  }
  return { ...polesFromZeros(partialFractionZeros(q, rho)), direct: poles.direct ?? false };
}

/** Vector-fitting passes from the starting poles to the last relocation. */
const RELOCATIONS = 12;

/**
 * Stable poles of `order` states (order/2 complex pairs) for the entry `data`: starting pairs −0.1β ± iβ spread over
 * the normalised band (one pair at its middle for order 2), relocated {@link RELOCATIONS} times (a relocation that loses
 * every pole is not taken).
 */
export function vectorFit(data: FitData, order: number): Poles {
  let poles: Poles = { real: [], pairs: [], direct: false };
  const lowest = data.w[0]!;
  for (let m = 0; m < order / 2; m++) {
    const im = order === 2 ? 0.5 * (lowest + 1) : lowest + ((1.2 - lowest) * m) / (order / 2 - 1);
    poles.pairs.push({ re: -0.1 * im, im });
  }
  for (let iteration = 0; iteration < RELOCATIONS; iteration++) {
    const next = relocate(data, poles);
    if (basisSize(next) === 0) break;
    poles = next;
  }
  return poles;
}
