/**
 * A database whose radiation memory is known exactly: the positive-real kernel K(s) = Σ c s / (s² + 2ζω₀ s + ω₀²) of two
 * sections on every diagonal DOF, on 60 periods 2 … 61 s, with A∞ = 5·10⁶ kg.
 */
import { HydroDatabase } from '../../../src/index.js';

/** A database from the analytic positive-real kernel K(s) = Σ c s / (s² + 2ζω₀ s + ω₀²) on every diagonal DOF. */
export function analyticDatabase(): { db: HydroDatabase; infinity: number; transfer: (w: number) => { re: number; im: number } } {
  const sections = [{ c: 2e6, w: 0.6, z: 0.4 }, { c: 5e5, w: 1.1, z: 0.2 }];
  const transfer = (w: number): { re: number; im: number } => {
    let re = 0;
    let im = 0;
    for (const s of sections) {
      const dr = s.w * s.w - w * w;
      const di = 2 * s.z * s.w * w;
      const d = dr * dr + di * di;
      re += (s.c * w * di) / d;
      im += (s.c * w * dr) / d;
    }
    return { re, im };
  };
  const periods = Float64Array.from({ length: 60 }, (_, k) => 2 + k);
  const infinity = 5e6;
  const addedMass = [];
  const damping = [];
  for (const period of periods) {
    const w = (2 * Math.PI) / period;
    const k = transfer(w);
    const a = new Float64Array(36);
    const b = new Float64Array(36);
    for (let d = 0; d < 6; d++) {
      a[7 * d] = infinity + k.im / w;
      b[7 * d] = k.re;
    }
    addedMass.push(a);
    damping.push(b);
  }
  const inf = new Float64Array(36);
  for (let d = 0; d < 6; d++) inf[7 * d] = infinity;
  return { db: new HydroDatabase({ periods, headings: new Float64Array([0]), dofCount: 6, addedMass, damping, excitation: new Float64Array(60 * 12), restoring: new Float64Array(36), addedMassInfiniteFrequency: inf }), infinity, transfer };
}
