/**
 * The strip integrals of a waterplane between stations (Hull.waterplane): the break points where a linear
 * half-breadth crosses the bounds, Simpson strips of area and moments, and the properties from their sums.
 * Internal to ship/.
 */
import type { WaterplaneProperties } from './Hull.js';

/**
 * Running integrals of a waterplane: area [m²], first moments Σx·w, Σ(u² − l²)/2 [m³], second moments Σx²·w,
 * Σ(u³ − l³)/3 [m⁴], the x extent of the non-empty strips [m] and the widest half-breadth [m].
 */
export interface WaterplaneSums {
  area: number;
  sx: number;
  sy: number;
  sxx: number;
  syy: number;
  xMin: number;
  xMax: number;
  bMax: number;
}

/**
 * Break points [m] of [xa, xb] where the half-breadth b(x) = b0 + slope·(x − x0) crosses ±maxY or ±minY: the clipped
 * width min(b, maxY) − max(−b, minY), floored at 0, has its kinks there. Written sorted into `out` (room for 6),
 * from xa to xb; returns their count.
 */
export function clippedBreakPoints(xa: number, xb: number, x0: number, b0: number, slope: number, minY: number, maxY: number, out: Float64Array): number {
  let nCuts = 0;
  out[nCuts++] = xa;
  if (slope !== 0) {
    for (let c = 0; c < 4; c++) {
      const level = c === 0 ? maxY : c === 1 ? -minY : c === 2 ? minY : -maxY;
      if (!Number.isFinite(level)) continue;
      const xc = x0 + (level - b0) / slope;
      if (!(xc > xa && xc < xb)) continue;
      let k = nCuts++;
      while (k > 1 && out[k - 1]! > xc) {
        out[k] = out[k - 1]!;
        k--;
      }
      out[k] = xc;
    }
  }
  out[nCuts++] = xb;
  return nCuts;
}

/**
 * Adds to the running integrals `out` the strip [p, q] of the clipped waterplane, whose half-breadth
 * is linear there: Simpson on [p, q] of w, x·w, (u² − l²)/2, (u³ − l³)/3 and x²·w (exact for these cubics).
 */
export function addSimpsonStrip(p: number, q: number, x0: number, b0: number, slope: number, minY: number, maxY: number, out: WaterplaneSums): void {
  const h = q - p;
  if (!(h > 0)) return;
  let aw = 0;
  let ax = 0;
  let ay = 0;
  let axx = 0;
  let ayy = 0;
  let bMax = out.bMax;
  for (let s = 0; s < 3; s++) {
    const x = p + 0.5 * s * h;
    const ws = s === 1 ? 4 : 1;
    const b = b0 + slope * (x - x0);
    const upper = Math.min(b, maxY);
    const lower = Math.max(-b, minY);
    const width = upper > lower ? upper - lower : 0;
    const u = width > 0 ? upper : 0;
    const l = width > 0 ? lower : 0;
    aw += ws * width;
    ax += ws * x * width;
    ay += (ws * (u * u - l * l)) / 2;
    axx += ws * x * x * width;
    ayy += (ws * (u * u * u - l * l * l)) / 3;
    if (width > 0) bMax = Math.max(bMax, u, -l);
  }
  out.bMax = bMax;
  const f = h / 6;
  if (aw * f > 0) {
    out.xMin = Math.min(out.xMin, p);
    out.xMax = Math.max(out.xMax, q);
  }
  out.area += aw * f;
  out.sx += ax * f;
  out.sy += ay * f;
  out.sxx += axx * f;
  out.syy += ayy * f;
}

/** The waterplane properties at height z [m] from its integrals `sums`. */
export function waterplaneFromSums(z: number, sums: WaterplaneSums): WaterplaneProperties {
  const area = sums.area;
  const xc = area > 0 ? sums.sx / area : NaN;
  const yc = area > 0 ? sums.sy / area : NaN;
  return {
    z,
    area,
    xc,
    yc,
    ixx: area > 0 ? sums.syy - area * yc * yc : 0,
    iyy: area > 0 ? sums.sxx - area * xc * xc : 0,
    minX: area > 0 ? sums.xMin : NaN,
    maxX: area > 0 ? sums.xMax : NaN,
    maxHalfBreadth: sums.bMax,
  };
}
