/**
 * Zeros of a rational function given in pole–residue (partial-fraction) form, without forming its polynomials: the
 * step of vector fitting that turns the weight function's residues into the next poles (Gustavsen & Semlyen 1999).
 */
import type { Complex } from './complex.js';

/**
 * The n zeros of σ(s) = 1 + Σ_j ρ_j/(s − q_j) (n distinct poles q_j with residues ρ_j, complex), i.e. of the degree-n
 * polynomial D(s)σ(s) with D(s) = Π (s − q_j), by Aberth–Ehrlich simultaneous iteration (Aberth 1973, Math. Comp. 27;
 * Ehrlich 1967, Comm. ACM 10), started next to the poles; at most 300 sweeps, until no zero moves by more than 10⁻¹³
 * of its magnitude. Returns new Complex values (a conjugate-symmetric σ gives conjugate-symmetric zeros).
 */
export function partialFractionZeros(q: readonly Complex[], rho: readonly Complex[]): Complex[] {
  const n = q.length;
  const z: Complex[] = q.map((p, k) => {
    const size = Math.hypot(p.re, p.im) || 1;
    const angle = 0.7 + 2.3 * k;
    return { re: p.re + 0.05 * size * Math.cos(angle), im: p.im + 0.05 * size * Math.sin(angle) };
  });
  for (let iteration = 0; iteration < 300; iteration++) {
    let moved = 0;
    for (let k = 0; k < n; k++) {
      const zk = z[k]!;
      // g = Σ 1/(z − q) + σ'/σ
      let gr = 0, gi = 0, sr = 1, si = 0, dr = 0, di = 0;
      for (let j = 0; j < n; j++) {
        const xr = zk.re - q[j]!.re;
        const xi = zk.im - q[j]!.im;
        const d = xr * xr + xi * xi;
        const ir = xr / d;
        const ii = -xi / d; // 1/(z − q)
        gr += ir;
        gi += ii;
        // ρ/(z − q) and −ρ/(z − q)²
        const tr = rho[j]!.re * ir - rho[j]!.im * ii;
        const ti = rho[j]!.re * ii + rho[j]!.im * ir;
        sr += tr;
        si += ti;
        dr -= tr * ir - ti * ii;
        di -= tr * ii + ti * ir;
      }
      const sd = sr * sr + si * si;
      gr += (dr * sr + di * si) / sd;
      gi += (di * sr - dr * si) / sd;
      // Aberth correction: subtract Σ_{j≠k} 1/(z_k − z_j)
      for (let j = 0; j < n; j++) {
        if (j === k) continue;
        const xr = zk.re - z[j]!.re;
        const xi = zk.im - z[j]!.im;
        const d = xr * xr + xi * xi;
        if (d === 0) continue;
        gr -= xr / d;
        gi -= -xi / d;
      }
      const gd = gr * gr + gi * gi;
      if (!(gd > 0) || !Number.isFinite(gd)) continue;
      const stepRe = gr / gd;
      const stepIm = -gi / gd;
      zk.re -= stepRe;
      zk.im -= stepIm;
      moved = Math.max(moved, Math.hypot(stepRe, stepIm) / (Math.hypot(zk.re, zk.im) || 1));
    }
    if (moved < 1e-13) break;
  }
  return z;
}
