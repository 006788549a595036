/**
 * Deep enough (src/hydro/bem/deepWater.ts, docs/BEM.md): past the depth where the finite-depth Green function adds
 * nothing above the stated tolerance, `solveBem` uses the deep-water one. Checked: the seabed term's 1/(K²h³) law
 * the criterion rests on (from the finite-depth function itself), huge depths give the deep answer bit for bit and
 * quickly, a depth just below the switch agrees with deep water within the tolerance, a depth ten times smaller does
 * not (so the comparison can fail), and the residue a₀ stays finite at k₀h beyond cosh's overflow.
 */
import { describe, expect, it } from 'vitest';
import { solveBem } from '../../src/index.js';
import { DEEP_KH, DEEP_SEABED_TOLERANCE, deepWaterDepth, solverDepth } from '../../src/hydro/bem/deepWater.js';
import { DeepGreenTable } from '../../src/hydro/bem/greenDeep.js';
import { FiniteDepthGreen, type FiniteDepthValues } from '../../src/hydro/bem/greenFinite.js';
import { waveNumber } from '../../src/environment/waves.js';
import { boxMesh } from '../helpers/meshes.js';

const table = new DeepGreenTable();
const fresh = (): FiniteDepthValues => ({ re: 0, im: 0, reR: 0, imR: 0, reZ: 0, imZ: 0 });
const mesh = boxMesh(4, 4, 1, 1);
const bodies = [{ mesh, rotationCenter: [0, 0, 0] }];
const options = { periods: [4], headings: [Math.PI] };
// extent of the box's panel centroids (as solveBem measures it): 3 × 3 × 0.5 m
const extent = Math.hypot(3, 3, 0.5);

/** Largest relative difference of the diagonal added mass and damping of `a` against `b`. */
function worstDiagonal(a: ReturnType<typeof solveBem>, b: ReturnType<typeof solveBem>): number {
  let worst = 0;
  for (let i = 0; i < 6; i++) {
    for (const m of [(d: typeof a) => d.addedMass(0)[i]![i]!, (d: typeof a) => d.damping(0)[i]![i]!]) {
      if (Math.abs(m(b)) > 1e-6 * Math.abs(b.addedMass(0)[2]![2]!)) worst = Math.max(worst, Math.abs(m(a) / m(b) - 1));
    }
  }
  return worst;
}

describe('solveBem: deep enough water uses the deep-water Green function', () => {
  it('the seabed term the criterion rests on: |G_h − G_∞| ≤ c/(K²h³) with c < 3 once kh ≥ 19, and c > 0.3 somewhere (the bound is attained)', () => {
    for (const K of [0.05, 0.5]) {
      const omega = Math.sqrt(K * 9.81);
      for (const h of [DEEP_KH / K, (2 * DEEP_KH) / K, (4 * DEEP_KH) / K]) {
        const fg = new FiniteDepthGreen(K, waveNumber(omega, h, 9.81), h, table);
        let largest = 0;
        for (const [R, z, zeta] of [[1, -1, -2], [5, -0.5, -5], [10, -3, -3]] as const) {
          const e = fg.correction(R, z, zeta, fresh());
          // G_h − G_∞ = E + 1/r₂ (greenFinite.ts writes G_h = G_∞ + 1/r₂ + E)
          largest = Math.max(largest, Math.abs(e.re + 1 / Math.hypot(R, z + zeta + 2 * h)) * K * K * h ** 3);
          // the wave terms are e^{−2kh}: round-off
          expect(Math.abs(e.im)).toBeLessThan(1e-12);
        }
        expect(largest).toBeLessThan(3);
        expect(largest).toBeGreaterThan(0.3);
      }
    }
  });

  it('the switch depth: kh ≥ 19 and L/(K²h³) ≤ 1e-6 at the longest period', () => {
    const K = (2 * Math.PI / 10) ** 2 / 9.81;
    const h = deepWaterDepth(10, 9.81, extent);
    expect(h).toBeCloseTo(Math.max(DEEP_KH / K, Math.cbrt(extent / (K * K * DEEP_SEABED_TOLERANCE))), 9);
    expect(solverDepth(h, 10, 9.81, extent)).toBe(Infinity);
    expect(solverDepth(0.999 * h, 10, 9.81, extent)).toBe(0.999 * h);
    // a short period alone does not make it deep: kh is taken at the longest one
    expect(solverDepth(h, 20, 9.81, extent)).toBe(h);
  });

  const deep = solveBem(bodies, options);
  for (const depth of [1e4, 1e5, 1e300]) {
    it(`depth ${depth} m gives the deep-water answer (bit for bit) within 15 s`, () => {
      const start = Date.now();
      const db = solveBem(bodies, { ...options, depth });
      expect(Date.now() - start).toBeLessThan(15_000);
      expect(db.addedMass(0)).toEqual(deep.addedMass(0));
      expect(db.damping(0)).toEqual(deep.damping(0));
      expect(db.excitation(0, 0)).toEqual(deep.excitation(0, 0));
    });
  }

  it('just below the switch the finite-depth solve agrees with deep water within the 1e-6 tolerance; ten times shallower it differs by more', () => {
    const h = deepWaterDepth(4, 9.81, extent);
    expect(h).toBeGreaterThan(406.5); // docs/BEM.md: 407 m for this box at T = 4 s
    expect(h).toBeLessThan(407.5);
    const below = solveBem(bodies, { ...options, depth: 0.999 * h });
    expect(below.addedMass(0)).not.toEqual(deep.addedMass(0));
    expect(worstDiagonal(below, deep)).toBeLessThan(DEEP_SEABED_TOLERANCE);
    const shallower = solveBem(bodies, { ...options, depth: 0.1 * h });
    expect(worstDiagonal(shallower, deep)).toBeGreaterThan(DEEP_SEABED_TOLERANCE);
  });

  it('a₀ stays finite at k₀h = 1,100 (cosh k₀h overflows beyond 710) and equals its deep-water limit 2K e^{K(z+ζ)}', () => {
    const K = 2.75, h = 400;
    const fg = new FiniteDepthGreen(K, K, h, table);
    for (const form of ['integralForm', 'seriesForm'] as const) {
      const e = fg[form](form === 'seriesForm' ? 250 : 3, -0.5, -1, fresh());
      for (const v of Object.values(e)) expect(Number.isFinite(v)).toBe(true);
    }
    // Im E = π a₀ J0(k₀R) − 2πK e^{K(z+ζ)} J0(KR) = 0 when a₀ is its deep limit and k₀ = K
    expect(Math.abs(fg.correction(3, -0.5, -1, fresh()).im)).toBeLessThan(1e-12);
  });
});

describe('finite-depth Green function at large k₀h (below the switch: a body large against the depth)', () => {
  for (const kh of [25, 60, 1100]) {
    it(`k₀h = ${kh}: integral form (nodes up to μ = 40/h) = eigenfunction series at R = h/2 … h, and built quickly`, () => {
      const h = 50;
      const K = kh / h;
      const start = Date.now();
      const fg = new FiniteDepthGreen(K, waveNumber(Math.sqrt(K * 9.81), h, 9.81), h, table);
      let worst = 0;
      let worstD = 0;
      for (const R of [0.5 * h, 0.8 * h, h]) {
        for (const [z, zeta] of [[-0.05 * h, -0.3 * h], [-0.9 * h, -0.6 * h], [-0.5 * h, -0.5 * h]] as const) {
          const a = fg.integralForm(R, z, zeta, fresh());
          const b = fg.seriesForm(R, z, zeta, fresh());
          for (const key of ['re', 'im'] as const) worst = Math.max(worst, Math.abs(a[key] - b[key]) * h);
          for (const key of ['reR', 'imR', 'reZ', 'imZ'] as const) worstD = Math.max(worstD, Math.abs(a[key] - b[key]) * h * h);
        }
      }
      // the same tolerances as the moderate-depth comparison of tests/hydro/bemFiniteDepth.test.ts (1e-3 of 1/h, 1e-2 of 1/h²)
      expect(worst).toBeLessThan(1e-3);
      expect(worstD).toBeLessThan(1e-2);
      expect(Date.now() - start).toBeLessThan(2000);
    });
  }
});
