/**
 * Far-field mean drift force and moment (Maruo 1960; Newman 1967) from the Kochin function of the total scattered
 * source distribution (diffraction + radiation by the free-floating motions), deep water, e^{−iωt}, unit wave
 * amplitude. With the scattered wave elevation far away η_S ≈ S(θ) e^{ikR}/√R and the incident wave travelling
 * towards β, conservation of the mean momentum and angular momentum flux through a large cylinder (stationary phase
 * at θ = β) gives
 *
 *   F_x = −(ρg/4) ∫ |S|² cos θ dθ − (ρg/2) √(2π/k) cos β Re{S(β) e^{iπ/4}},  F_y likewise with sin,
 *   M_z = −(ρg/4k) ∫ Im{S′ S*} dθ − (ρg/2k) √(2π/k) Im{S′(β) e^{iπ/4}},
 *
 * about the earth z axis. The sources σ of the panel method radiate φ_S ≈ 2πik e^{kz} √(2/(πkR)) e^{i(kR − π/4)} H(θ),
 * H(θ) = Σ_p σ_p A_p e^{k z_p} e^{−ik(x_p cos θ + y_p sin θ)}, so S = (iω/g) 2πik √(2/(πk)) e^{−iπ/4} H.
 * @internal
 */
import type { PanelSet } from './rankine.js';

const N_THETA = 360;

/** Mean drift (F_x, F_y [N/m²], M_z [N·m/m²] about the earth origin) of the total sources `sigma` (interleaved). */
export function farFieldDrift(set: PanelSet, sigma: Float64Array, k: number, omega: number, beta: number, rho: number, g: number): { fx: number; fy: number; mz: number } {
  // S = c H with c = (iω/g) 2πik √(2/(πk)) e^{−iπ/4} = −(2πωk/g) √(2/(πk)) e^{−iπ/4}
  const cMod = -((2 * Math.PI * omega * k) / g) * Math.sqrt(2 / (Math.PI * k));
  const cRe = cMod * Math.cos(-Math.PI / 4);
  const cIm = cMod * Math.sin(-Math.PI / 4);
  const h = new Float64Array(4);
  // S and S′ = c H and c H′ into out
  const kochin = (theta: number, out: Float64Array): void => {
    kochinInto(set, sigma, k, theta, h);
    out[0] = cRe * h[0]! - cIm * h[1]!;
    out[1] = cRe * h[1]! + cIm * h[0]!;
    out[2] = cRe * h[2]! - cIm * h[3]!;
    out[3] = cRe * h[3]! + cIm * h[2]!;
  };
  const s = new Float64Array(4);
  let ix = 0, iy = 0, iz = 0;
  for (let t = 0; t < N_THETA; t++) {
    const th = (2 * Math.PI * t) / N_THETA;
    kochin(th, s);
    const mod2 = s[0]! * s[0]! + s[1]! * s[1]!;
    ix += mod2 * Math.cos(th);
    iy += mod2 * Math.sin(th);
    // Im{S′ S*} = Im{(a + ib)(c − id)} = b c − a d with S′ = a + ib, S = c + id
    iz += s[3]! * s[0]! - s[2]! * s[1]!;
  }
  const dTheta = (2 * Math.PI) / N_THETA;
  ix *= dTheta;
  iy *= dTheta;
  iz *= dTheta;
  kochin(beta, s);
  const e = Math.SQRT1_2;
  // S(β) e^{iπ/4} and S′(β) e^{iπ/4}
  const reS = e * (s[0]! - s[1]!);
  const imSp = e * (s[2]! + s[3]!);
  const root = Math.sqrt((2 * Math.PI) / k);
  const fx = -(rho * g / 4) * ix - (rho * g / 2) * root * Math.cos(beta) * reS;
  const fy = -(rho * g / 4) * iy - (rho * g / 2) * root * Math.sin(beta) * reS;
  const mz = -(rho * g / (4 * k)) * iz - (rho * g / (2 * k)) * root * imSp;
  return { fx, fy, mz };
}

/**
 * Kochin function H(θ) = Σ_p σ_p A_p e^{k z_p} e^{−ik(x_p cos θ + y_p sin θ)} of the sources `sigma` (interleaved, all
 * panels of `set`) at direction `theta` [rad] and its derivative dH/dθ, deep water, wavenumber `k` [1/m], into `out`
 * as (Re H, Im H, Re H′, Im H′); returns `out`.
 */
export function kochinInto(set: PanelSet, sigma: Float64Array, k: number, theta: number, out: Float64Array): Float64Array {
  const n = set.count;
  const ct = Math.cos(theta), st = Math.sin(theta);
  let hr = 0, hi = 0, dr = 0, di = 0;
  for (let p = 0; p < n; p++) {
    const x = set.centroids[3 * p]!, y = set.centroids[3 * p + 1]!;
    const w = set.areas[p]! * Math.exp(k * set.centroids[3 * p + 2]!);
    const ph = -k * (x * ct + y * st);
    const er = Math.cos(ph), ei = Math.sin(ph);
    const sr = w * (sigma[2 * p]! * er - sigma[2 * p + 1]! * ei);
    const si = w * (sigma[2 * p]! * ei + sigma[2 * p + 1]! * er);
    hr += sr;
    hi += si;
    // dH/dθ: factor −ik(−x sin θ + y cos θ)
    const f = -k * (-x * st + y * ct);
    dr -= f * si;
    di += f * sr;
  }
  out[0] = hr;
  out[1] = hi;
  out[2] = dr;
  out[3] = di;
  return out;
}
