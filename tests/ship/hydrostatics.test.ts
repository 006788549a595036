import { describe, expect, it } from 'vitest';
import { Hull } from '../../src/ship/Hull.js';
import { draftAtMass, hullHydrostatics, HydrostaticsError } from '../../src/ship/hydrostatics.js';
import { Environment } from '../../src/environment/environment.js';
import type { HullSpec } from '../../src/ship/spec.js';
import { boxClosedForms, boxHull, prismClosedForms, prismHull, wigleyClosedForms, wigleyHull } from './analyticHulls.js';
import { HYDROSTATICS } from './tolerances.js';
import { VesselHydroError } from '../../src/errors.js';

/** Relative error helper: |a − b| / |b|. */
function rel(a: number, b: number): number {
  return Math.abs(a - b) / Math.abs(b);
}

describe('hullHydrostatics: box', () => {
  const L = 42;
  const B = 8;
  const D = 4;
  const hull = new Hull(boxHull(L, B, D));
  for (const T of [0.5, 2, 3.7, 4]) {
    it(`matches V = LBT, KB = T/2, BMt = B²/12T, BMl = L²/12T at T = ${T} m`, () => {
      const h = hullHydrostatics(hull, T);
      // V, KB, BMt, BMl, Awp, LCB, LCF, wetted area, Cb (the closed forms the validation page shows too)
      for (const [key, formula, exact] of boxClosedForms(L, B, T)) expect(rel(h[key], exact), `${key} = ${formula}`).toBeLessThan(HYDROSTATICS.exactTable);
      expect(rel(h.displacement, 1025 * L * B * T)).toBeLessThan(HYDROSTATICS.exactTable);
      expect(h.tcb).toBe(0);
      expect(h.lwl).toBeCloseTo(L, 12);
      expect(h.bwl).toBeCloseTo(B, 12);
      for (const c of [h.cb, h.cp, h.cm, h.cwp]) expect(c).toBeCloseTo(1, 12);
    });
  }
  it('gives documented defaults for optional attributes', () => {
    expect(hull.prismaticLengthRatio).toBe(0.6);
    expect(hull.hasBulb).toBe(false);
    expect(new Hull({ ...boxHull(L, B, D), attributes: { LOA: L, BOA: B, Depth: D, prismaticLengthRatio: 0.7, bulb: true } }).prismaticLengthRatio).toBe(0.7);
  });
  it('returns exactly the API.md fields', () => {
    expect(Object.keys(hullHydrostatics(hull, 1)).sort()).toEqual(
      ['volume', 'displacement', 'waterplaneArea', 'lwl', 'bwl', 'lcb', 'tcb', 'kb', 'bmt', 'bml', 'lcf', 'cb', 'cp', 'cm', 'cwp', 'wettedArea'].sort(),
    );
  });
  it('scales the displacement with the water density', () => {
    const fresh = new Environment({ rho: 1000 });
    expect(hullHydrostatics(hull, 2, fresh).displacement).toBeCloseTo(1000 * L * B * 2, 6);
  });
});

describe('hullHydrostatics: triangular prism (V section)', () => {
  // Half-breadth grows linearly from 0 at the keel to B/2 at the depth: b(z) = (B/2) z / D.
  const L = 20;
  const B = 10;
  const D = 4;
  const hull = new Hull(prismHull(L, B, D));
  for (const T of [1, 2.5, 3.3]) {
    it(`matches the analytic prism at T = ${T} m`, () => {
      const h = hullHydrostatics(hull, T);
      // V, KB, BMt, BMl, Bwl, Cb, Cm and the wetted area: two slanted sides of length √(T² + w²), two triangular ends w·T
      for (const [key, formula, exact] of prismClosedForms(L, B, D, T)) expect(rel(h[key], exact), `${key} = ${formula}`).toBeLessThan(HYDROSTATICS.exactTable);
      expect(h.cb).toBeCloseTo(0.5, 12);
      expect(h.cm).toBeCloseTo(0.5, 12);
      expect(h.cp).toBeCloseTo(1, 12);
      expect(h.cwp).toBeCloseTo(1, 12);
    });
  }
});

describe('hullHydrostatics: wedge in plan (asymmetric waterplane)', () => {
  // Half-breadth grows linearly from 0 at the aft end to B/2 at the bow, the same at every height.
  const L = 30;
  const B = 12;
  const D = 5;
  const hull = new Hull({
    attributes: { LOA: L, BOA: B, Depth: D },
    halfBreadths: { waterlines: [0, 1], stations: [0, 1], table: [[0, 1], [0, 1]] },
  });
  const T = 3;
  const h = hullHydrostatics(hull, T);
  it('has LCB = LCF = 2L/3, KB = T/2 and the analytic waterplane inertias', () => {
    const V = (L * B * T) / 2;
    expect(rel(h.volume, V)).toBeLessThan(HYDROSTATICS.exactTable);
    expect(rel(h.lcb, (2 * L) / 3)).toBeLessThan(HYDROSTATICS.exactTable);
    expect(rel(h.lcf, (2 * L) / 3)).toBeLessThan(HYDROSTATICS.exactTable);
    expect(rel(h.kb, T / 2)).toBeLessThan(HYDROSTATICS.exactTable);
    // It = (2/3)∫b³dx = (2/3)(B/2)³L/4; Il = ∫x²·2b dx − A·LCF² = BL³/4 − (BL/2)(2L/3)² = BL³/36.
    expect(rel(h.bmt, ((2 / 3) * (B / 2) ** 3 * (L / 4)) / V)).toBeLessThan(HYDROSTATICS.exactTable);
    expect(rel(h.bml, (B * L ** 3) / 36 / V)).toBeLessThan(HYDROSTATICS.exactTable);
    expect(rel(h.cwp, 0.5)).toBeLessThan(HYDROSTATICS.exactTable);
  });
  it('has the wetted area of two slanted sides, the bottom and the bow end', () => {
    const sides = 2 * Math.hypot(L, B / 2) * T;
    expect(rel(h.wettedArea, sides + (L * B) / 2 + B * T)).toBeLessThan(HYDROSTATICS.exactTable);
  });
});

describe('hullHydrostatics: Wigley hull on a fine table', () => {
  const L = 100;
  const B = 10;
  const T = 6.25;
  const hull = new Hull(wigleyHull(L, B, T, 41, 81));
  const h = hullHydrostatics(hull, T);
  it('has Cb = 4/9, Cwp = 2/3, Cm = Cp = 2/3 within 0.5 %', () => {
    for (const [key, formula, exact] of wigleyClosedForms(L, B, T).filter(([k]) => ['volume', 'cb', 'cwp', 'cm', 'cp'].includes(k))) {
      expect(rel(h[key], exact), `${key} = ${formula}`).toBeLessThan(HYDROSTATICS.wigley);
    }
  });
  it('has KB = 5T/8, BMt = 3B²/(35T), BMl = 3L²/(40T), LCB = LCF = L/2 within 0.5 %', () => {
    for (const [key, formula, exact] of wigleyClosedForms(L, B, T).filter(([k]) => ['kb', 'bmt', 'bml'].includes(k))) {
      expect(rel(h[key], exact), `${key} = ${formula}`).toBeLessThan(HYDROSTATICS.wigley);
    }
    expect(rel(h.lcb, L / 2)).toBeLessThan(1e-9);
    expect(rel(h.lcf, L / 2)).toBeLessThan(1e-9);
    expect(h.lwl).toBeCloseTo(L, 9);
    expect(rel(h.bwl, B)).toBeLessThan(1e-9);
  });
  it('has the wetted area of an independent fine midpoint integration within 0.5 %', () => {
    // Surface y(x, z') of the analytic Wigley hull, both sides: ∫∫ sqrt(1 + y_x² + y_z²) dx dz'.
    const n = 800;
    let s = 0;
    for (let a = 0; a < n; a++) {
      const xi = -1 + ((a + 0.5) * 2) / n;
      for (let c = 0; c < n; c++) {
        const zeta = (c + 0.5) / n;
        const yx = (B / 2) * (-2 * xi) * (2 / L) * (1 - zeta * zeta);
        const yz = (B / 2) * (1 - xi * xi) * (-2 * zeta) / T;
        s += Math.sqrt(1 + yx * yx + yz * yz);
      }
    }
    const reference = 2 * s * (L / n) * (T / n);
    expect(rel(h.wettedArea, reference)).toBeLessThan(0.005);
  });
});

describe('hullHydrostatics: invariance and errors', () => {
  it('moving a hull forward (zero stations added aft) shifts LCB and LCF only', () => {
    const base = wigleyHull(60, 8, 4, 21, 31);
    // Same hull placed in the forward half of a hull twice as long: stations rescaled, zero station at 0.
    const shift = 60;
    const moved: HullSpec = {
      attributes: { LOA: 120, BOA: 8, Depth: 4 },
      halfBreadths: {
        waterlines: base.halfBreadths.waterlines,
        stations: [0, ...base.halfBreadths.stations.map((s) => (s * 60 + shift) / 120)],
        table: base.halfBreadths.table.map((row) => [0, ...row]),
      },
    };
    const a = hullHydrostatics(new Hull(base), 3);
    const b = hullHydrostatics(new Hull(moved), 3);
    for (const key of ['volume', 'waterplaneArea', 'kb', 'bmt', 'bml', 'lwl', 'bwl', 'cb', 'cp', 'cm', 'cwp', 'wettedArea'] as const) {
      expect(rel(b[key], a[key])).toBeLessThan(1e-10);
    }
    expect(b.lcb - a.lcb).toBeCloseTo(shift, 9);
    expect(b.lcf - a.lcf).toBeCloseTo(shift, 9);
  });

  it('rejects drafts at the keel or above the table', () => {
    const hull = new Hull(boxHull(10, 4, 2));
    expect(() => hullHydrostatics(hull, 0)).toThrow(HydrostaticsError);
    expect(() => hullHydrostatics(hull, 2.5)).toThrow(/above the highest waterline/);
    expect(() => hullHydrostatics(hull, NaN)).toThrow(/finite/);
  });
});

describe('draftAtMass', () => {
  it('round-trips mass → draft → displacement on the Wigley hull', () => {
    const hull = new Hull(wigleyHull(100, 10, 6.25, 21, 41));
    for (const T of [0.4, 1.3, 3.01, 5.5, 6.2]) {
      const mass = hullHydrostatics(hull, T).displacement;
      expect(draftAtMass(hull, mass)).toBeCloseTo(T, 10);
    }
  });
  it('solves the box in closed form: T = m / (ρ L B)', () => {
    const hull = new Hull(boxHull(42, 8, 4));
    expect(draftAtMass(hull, 1025 * 42 * 8 * 2.345)).toBeCloseTo(2.345, 12);
    expect(draftAtMass(hull, 1000 * 42 * 8 * 1.5, new Environment({ rho: 1000 }))).toBeCloseTo(1.5, 12);
  });
  it('throws saying the ship sinks, or that the mass is not positive', () => {
    const hull = new Hull(boxHull(42, 8, 4));
    expect(() => draftAtMass(hull, 1025 * 42 * 8 * 4.01)).toThrow(/sinks/);
    let caught: unknown;
    try {
      draftAtMass(hull, 2e6);
    } catch (error) {
      caught = error;
    }
    expect(caught).toBeInstanceOf(VesselHydroError);
    expect([(caught as HydrostaticsError).kind, (caught as HydrostaticsError).code, (caught as HydrostaticsError).field]).toEqual(['sinks', 'hydrostatics.sinks', 'mass']);
    expect(() => draftAtMass(hull, 0)).toThrow(/positive/);
    expect(() => draftAtMass(hull, -5)).toThrow(HydrostaticsError);
  });
  it('throws that the ship floats out of the table when the table stops below the depth', () => {
    const hull = new Hull({
      attributes: { LOA: 10, BOA: 4, Depth: 3 },
      halfBreadths: { waterlines: [0, 0.5], stations: [0, 1], table: [[1, 1], [1, 1]] },
    });
    expect(draftAtMass(hull, 1025 * 10 * 4 * 1.2)).toBeCloseTo(1.2, 12);
    expect(() => draftAtMass(hull, 1025 * 10 * 4 * 2)).toThrow(/floats out of the table/);
  });
});

describe('Hull.waterplane with bounds (deck plates)', () => {
  // Wedge in plan: b(x) = (B/2) x / L with B/2 = 6, L = 30.
  const hull = new Hull({
    attributes: { LOA: 30, BOA: 12, Depth: 5 },
    halfBreadths: { waterlines: [0, 1], stations: [0, 1], table: [[0, 1], [0, 1]] },
  });
  it('clips a centred deck to the hull and to its breadth', () => {
    // |y| ≤ 3: width 2b for x < 15, 6 for x ≥ 15 → area 2·(15·3/2) + 15·6 = 135.
    const wp = hull.waterplane(4, { minX: 0, maxX: 30, minY: -3, maxY: 3 });
    expect(wp.area).toBeCloseTo(135, 10);
    // ∫x·w: ∫0..15 x·(2·6x/30) dx + ∫15..30 6x dx = 0.4·15³/3 + 3·(30² − 15²) = 450 + 2025.
    expect(wp.xc).toBeCloseTo((450 + 2025) / 135, 10);
    expect(wp.yc).toBeCloseTo(0, 12);
  });
  it('handles an off-centre deck on the port side only', () => {
    // 1 ≤ y ≤ 4: width clamp(b, 1, 4) − 1 → 0 for x < 5, b − 1 for 5 ≤ x < 20, 3 for x ≥ 20.
    const wp = hull.waterplane(4, { minY: 1, maxY: 4 });
    const area = (15 * 3) / 2 + 10 * 3;
    expect(wp.area).toBeCloseTo(area, 10);
    expect(wp.minX).toBeCloseTo(5, 10);
    // ∫ y dA = ∫ (u² − l²)/2 dx: ∫5..20 ((x/5)² − 1)/2 dx + ∫20..30 (16 − 1)/2 dx.
    const my = ((20 ** 3 - 5 ** 3) / 75 - 15) / 2 + 75;
    expect(wp.yc).toBeCloseTo(my / area, 10);
  });
});
