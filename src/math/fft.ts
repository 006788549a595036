/**
 * The discrete Fourier transform of any length: iterative radix-2 (Cooley & Tukey 1965) for powers of two,
 * Bluestein's chirp-z (Bluestein 1970) through a radix-2 convolution otherwise; O(N log N) both.
 * One algorithm, one file (STYLE.md rule 11).
 */
import { VesselHydroError } from '../errors.js';

function isPowerOfTwo(n: number): boolean {
  return n > 0 && (n & (n - 1)) === 0;
}

/** Smallest power of two ≥ n. */
export function nextPowerOfTwo(n: number): number {
  let p = 1;
  while (p < n) p *= 2;
  return p;
}

/** In-place iterative radix-2 transform of a power-of-two length (bit reversal, then butterflies); `sign` −1 forward, +1 unscaled inverse. */
function radix2(re: Float64Array, im: Float64Array, sign: number): void {
  const n = re.length;
  for (let i = 1, j = 0; i < n; i++) {
    let bit = n >> 1;
    for (; j & bit; bit >>= 1) j ^= bit;
    j ^= bit;
    if (i < j) {
      let t = re[i]!;
      re[i] = re[j]!;
      re[j] = t;
      t = im[i]!;
      im[i] = im[j]!;
      im[j] = t;
    }
  }
  for (let len = 2; len <= n; len <<= 1) {
    const angle = (sign * 2 * Math.PI) / len;
    const wr = Math.cos(angle);
    const wi = Math.sin(angle);
    const half = len >> 1;
    for (let start = 0; start < n; start += len) {
      let cr = 1;
      let ci = 0;
      for (let k = 0; k < half; k++) {
        const a = start + k;
        const b = a + half;
        const xr = re[b]! * cr - im[b]! * ci;
        const xi = re[b]! * ci + im[b]! * cr;
        re[b] = re[a]! - xr;
        im[b] = im[a]! - xi;
        re[a] = re[a]! + xr;
        im[a] = im[a]! + xi;
        const next = cr * wr - ci * wi;
        ci = cr * wi + ci * wr;
        cr = next;
      }
    }
  }
}

/** In-place transform of any length as a chirp-weighted circular convolution of power-of-two length ≥ 2N − 1 (Bluestein 1970). */
function bluestein(re: Float64Array, im: Float64Array, sign: number): void {
  const n = re.length;
  const m = nextPowerOfTwo(2 * n - 1);
  // chirp w_k = e^{sign·iπk²/n}; k² taken modulo 2n to keep the angle accurate for large k.
  const cr = new Float64Array(n);
  const ci = new Float64Array(n);
  for (let k = 0; k < n; k++) {
    const k2 = (k * k) % (2 * n);
    const a = (sign * Math.PI * k2) / n;
    cr[k] = Math.cos(a);
    ci[k] = Math.sin(a);
  }
  const ar = new Float64Array(m);
  const ai = new Float64Array(m);
  const br = new Float64Array(m);
  const bi = new Float64Array(m);
  for (let k = 0; k < n; k++) {
    // a_k = x_k · w_k ; b_k = conj(w_k)
    ar[k] = re[k]! * cr[k]! - im[k]! * ci[k]!;
    ai[k] = re[k]! * ci[k]! + im[k]! * cr[k]!;
  }
  br[0] = cr[0]!;
  bi[0] = -ci[0]!;
  for (let k = 1; k < n; k++) {
    br[k] = br[m - k] = cr[k]!;
    bi[k] = bi[m - k] = -ci[k]!;
  }
  radix2(ar, ai, -1);
  radix2(br, bi, -1);
  for (let k = 0; k < m; k++) {
    const r = ar[k]! * br[k]! - ai[k]! * bi[k]!;
    ai[k] = ar[k]! * bi[k]! + ai[k]! * br[k]!;
    ar[k] = r;
  }
  radix2(ar, ai, 1);
  for (let k = 0; k < n; k++) {
    const r = ar[k]! / m;
    const i = ai[k]! / m;
    re[k] = r * cr[k]! - i * ci[k]!;
    im[k] = r * ci[k]! + i * cr[k]!;
  }
}

/**
 * Discrete Fourier transform in place, X_k = Σₙ xₙ e^{−2πikn/N} (forward) or xₙ = (1/N) Σ_k X_k e^{+2πikn/N}
 * (`inverse`), of any length N ≥ 1: radix-2 for powers of two, Bluestein's chirp-z otherwise (O(N log N) both).
 * @param re real parts (overwritten with the transform)
 * @param im imaginary parts, same length (overwritten)
 * @throws VesselHydroError `fft.size-mismatch` when the lengths differ
 */
export function fft(re: Float64Array, im: Float64Array, inverse = false): void {
  const n = re.length;
  if (im.length !== n) throw new VesselHydroError('fft.size-mismatch', `fft: re has ${n} entries but im has ${im.length}; give both parts the same length.`, { field: 'im' });
  if (n <= 1) return;
  const sign = inverse ? 1 : -1;
  if (isPowerOfTwo(n)) radix2(re, im, sign);
  else bluestein(re, im, sign);
  if (inverse) {
    for (let k = 0; k < n; k++) {
      re[k] = re[k]! / n;
      im[k] = im[k]! / n;
    }
  }
}
