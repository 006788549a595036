/**
 * Box-barge coefficients against closed forms and against Capytaine's panel results for three boxes
 * (data/barge, data/fpso, data/suezmax: .hst restoring, .1 added mass at ω = 0 and ω = ∞, .json mass matrix).
 */
import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { parseWamit1, parseWamitHst } from '../../src/io/wamit.js';
import { Environment } from '../../src/environment/environment.js';
import {
  BargeError,
  bargeCoefficients,
  bargeHydrostatics,
  prolateSpheroidCoefficients,
  rectangleAddedMassCoefficient,
  shipCoefficients,
} from '../../src/motion/fossen/bargeCoefficients.js';
import { parseShipSpec } from '../../src/io/shipSpec.js';
import { Ship } from '../../src/ship/Ship.js';
import type { HydroWarning } from '../../src/warnings.js';

interface BoxCase {
  name: string;
  body: { length: number; beam: number; draft: number; KG: number; mass: number; radii_of_gyration: number[]; mass_matrix: number[][] };
  hst: number[][];
  zeroFrequency: number[][];
  infiniteFrequency: number[][];
}

function load(name: string): BoxCase {
  const dir = new URL(`../../data/${name}/`, import.meta.url);
  const read = (file: string): string => readFileSync(new URL(file, dir), 'utf8');
  const json = JSON.parse(read(`${name}.json`)) as { bodies: BoxCase['body'][] };
  const hst = parseWamitHst(read(`${name}.hst`), { fileName: `${name}.hst` });
  const one = parseWamit1(read(`${name}.1`), { fileName: `${name}.1` });
  const matrix = (flat: ArrayLike<number> | null | undefined): number[][] => {
    if (!flat) throw new Error(`${name}.1 has no ω = 0 / ∞ rows`);
    return Array.from({ length: 6 }, (_, i) => Array.from({ length: 6 }, (_, j) => flat[i * hst.dofCount + j]!));
  };
  return {
    name,
    body: json.bodies[0]!,
    hst: matrix(hst.restoring),
    zeroFrequency: matrix(one.addedMassZeroFrequency),
    infiniteFrequency: matrix(one.addedMassInfiniteFrequency),
  };
}

const boxes = ['barge', 'fpso', 'suezmax'].map(load);

describe('bargeHydrostatics: closed forms of a box', () => {
  it('volume, KB, BM, GM of the 100 × 20 × 5 m barge with KG = 6 m', () => {
    const h = bargeHydrostatics({ length: 100, beam: 20, draft: 5, kg: 6 });
    expect(h.volume).toBe(10000);
    expect(h.displacement).toBe(1025 * 10000);
    expect(h.kb).toBe(2.5);
    expect(h.bmt).toBeCloseTo(400 / 60, 12);
    expect(h.bml).toBeCloseTo(10000 / 60, 12);
    expect(h.gmt).toBeCloseTo(2.5 + 400 / 60 - 6, 12);
    expect(h.zg).toBe(1);
  });

  it('the draft follows from the mass (m = ρ L B T) and a contradiction is an error', () => {
    const env = new Environment({ rho: 1000 });
    expect(bargeHydrostatics({ length: 50, beam: 10, mass: 1.5e6, kg: 3, environment: env }).draft).toBeCloseTo(3, 12);
    expect(() => bargeHydrostatics({ length: 50, beam: 10, draft: 2, mass: 1.5e6, kg: 3, environment: env })).toThrow(
      'bargeCoefficients: draft: 2 m disagrees with mass 1500000 kg, which floats the box at 3.0000 m (m = ρ L B T, ρ = 1000 kg/m³); give only one of them',
    );
    expect(() => bargeHydrostatics({ length: 50, beam: 10, kg: 3 })).toThrow(BargeError);
  });
});

describe('bargeCoefficients against Capytaine (three boxes)', () => {
  for (const box of boxes) {
    const { length, beam, draft, KG, radii_of_gyration: radii } = box.body;
    const c = bargeCoefficients({ length, beam, draft, kg: KG, radiiOfGyration: radii });
    const rhoG = 1025 * 9.81;

    it(`${box.name}: mass matrix equals the .json mass_matrix (m z_G couplings included)`, () => {
      for (let i = 0; i < 6; i++) {
        for (let j = 0; j < 6; j++) {
          expect(Math.abs(c.mass[i]![j]! - box.body.mass_matrix[i]![j]!)).toBeLessThan(1e-9 * box.body.mass_matrix[4]![4]!);
        }
      }
    });

    it(`${box.name}: restoring within 4 % of the panel-code .hst (GM, not BM: weight terms included)`, () => {
      // Capytaine integrates the waterplane over its panels (midpoint rule), so C44 and C55 are a few % low.
      for (const i of [2, 3, 4]) {
        const reference = box.hst[i]![i]!;
        expect(Math.abs(c.restoring[i]![i]! / reference - 1)).toBeLessThan(0.04);
      }
      expect(c.restoring[2]![2]! / box.hst[2]![2]!).toBeCloseTo(1, 6);
      // BM alone (no KB − KG) would be off by far more than the tolerance:
      const bmOnly = rhoG * length * beam * draft * (beam * beam) / (12 * draft);
      expect(Math.abs(bmOnly / box.hst[3]![3]! - 1)).toBeGreaterThan(0.1);
    });

    it(`${box.name}: added-mass estimates near the panel code's frequency limits`, () => {
      const ratio = (i: number, reference: number[][]) => c.addedMass[i]![i]! / reference[i]![i]!;
      // Heave, roll and pitch against ω = ∞; surge, sway and yaw against ω = 0 (see bargeAddedMass).
      expect(Math.abs(ratio(2, box.infiniteFrequency) - 1)).toBeLessThan(0.05);
      expect(Math.abs(ratio(4, box.infiniteFrequency) - 1)).toBeLessThan(0.08);
      expect(Math.abs(ratio(3, box.infiniteFrequency) - 1)).toBeLessThan(0.25);
      expect(Math.abs(ratio(1, box.zeroFrequency) - 1)).toBeLessThan(0.05);
      expect(Math.abs(ratio(0, box.zeroFrequency) - 1)).toBeLessThan(0.35);
      expect(Math.abs(ratio(5, box.zeroFrequency) - 1)).toBeLessThan(0.2);
    });
  }
});

describe('added-mass building blocks', () => {
  it('prolate spheroid coefficients equal Lamb\'s table (Hydrodynamics §373)', () => {
    const table: [number, number, number, number][] = [
      [2, 0.21, 0.704, 0.24],
      [4, 0.082, 0.86, 0.608],
      [10, 0.021, 0.96, 0.883],
    ];
    for (const [ratio, k1, k2, kr] of table) {
      const k = prolateSpheroidCoefficients(ratio);
      expect(k.k1).toBeCloseTo(k1, 2);
      expect(k.k2).toBeCloseTo(k2, 2);
      expect(k.kRotation).toBeCloseTo(kr, 2);
    }
    // Sphere limit: ½ in every direction, no rotational added inertia.
    const sphere = prolateSpheroidCoefficients(1.0011);
    expect(sphere.k1).toBeCloseTo(0.5, 2);
    expect(sphere.k2).toBeCloseTo(0.5, 2);
    expect(sphere.kRotation).toBeCloseTo(0, 3);
  });

  it('rectangle coefficient: table values, thin-plate limit, monotonic in between', () => {
    expect(rectangleAddedMassCoefficient(1, 1)).toBeCloseTo(1.51, 12);
    expect(rectangleAddedMassCoefficient(10, 1)).toBeCloseTo(1.14, 12);
    expect(rectangleAddedMassCoefficient(1e8, 1)).toBeCloseTo(1, 6);
    let previous = Infinity;
    for (const r of [0.05, 0.1, 0.3, 1, 3, 10, 100, 1e4]) {
      const value = rectangleAddedMassCoefficient(r, 1);
      expect(value).toBeLessThanOrEqual(previous);
      previous = value;
    }
  });
});

describe('bargeCoefficients damping and checks', () => {
  it('damping ratios give B = 2 ζ √(C (M + A)) and a ratio on a DOF without restoring is an error', () => {
    const c = bargeCoefficients({ length: 100, beam: 20, draft: 5, kg: 6, dampingRatios: [0, 0, 0.1, 0.05, 0.02, 0] });
    for (const [i, zeta] of [[2, 0.1], [3, 0.05], [4, 0.02]] as const) {
      const critical = 2 * Math.sqrt(c.restoring[i]![i]! * (c.mass[i]![i]! + c.addedMass[i]![i]!));
      expect(c.damping[i]![i]! / critical).toBeCloseTo(zeta, 12);
    }
    expect(() => bargeCoefficients({ length: 100, beam: 20, draft: 5, kg: 6, dampingRatios: [0.1, 0, 0, 0, 0, 0] })).toThrow(
      'bargeCoefficients: dampingRatios[0]: this DOF has no hydrostatic restoring, so critical damping is undefined; give its damping in `damping` [SI]',
    );
  });

  it('warns when the barge is not stable upright (GM ≤ 0)', () => {
    const warnings: HydroWarning[] = [];
    bargeCoefficients({ length: 100, beam: 20, draft: 5, kg: 12, onWarning: (w) => warnings.push(w) });
    expect(warnings.map((w) => w.code)).toEqual(['barge.unstable']);
    expect(() => bargeCoefficients({ length: -1, beam: 20, draft: 5, kg: 6 })).toThrow(
      'bargeCoefficients: length: must be a positive finite number (SI units), got -1',
    );
  });
});

describe('shipCoefficients: a Vessel.js barge spec', () => {
  const spec = parseShipSpec(JSON.parse(readFileSync(new URL('../../specs/barge.json', import.meta.url), 'utf8')));
  const ship = new Ship(spec);

  it('equals the box formulas for a box hull (hull hydrostatics, weights and inertia from the spec)', () => {
    const c = shipCoefficients(ship, { dampingRatios: [0, 0, 0.05, 0.05, 0.05, 0] });
    const fc = ship.floatingCondition();
    const mp = ship.massProperties();
    const radii = [mp.inertia.ixx, mp.inertia.iyy, mp.inertia.izz].map((i) => Math.sqrt(i / mp.mass));
    const box = bargeCoefficients({ length: 42, beam: 8, mass: mp.mass, kg: fc.kg, radiiOfGyration: radii, dampingRatios: [0, 0, 0.05, 0.05, 0.05, 0] });
    expect(c.hydrostatics.draft).toBeCloseTo(box.hydrostatics.draft, 6);
    for (let i = 0; i < 6; i++) {
      for (let j = 0; j < 6; j++) {
        const scale = Math.max(1, Math.abs(box.restoring[i]![i]!), Math.abs(box.restoring[j]![j]!));
        expect(Math.abs(c.restoring[i]![j]! - box.restoring[i]![j]!)).toBeLessThan(1e-6 * scale);
        const mScale = Math.max(Math.abs(box.mass[i]![i]!), Math.abs(box.mass[j]![j]!));
        // The spec's CG sits x_G off midships: the box matrix plus the x_G terms of Fossen 2011, eq. 3.44.
        const xg = mp.cg.x - 21;
        const zg = mp.cg.z - fc.draft;
        const m = mp.mass;
        const shift: Record<string, number> = {
          '1,5': m * xg, '5,1': m * xg, '2,4': -m * xg, '4,2': -m * xg,
          '4,4': m * xg * xg, '5,5': m * xg * xg, '3,5': -m * xg * zg, '5,3': -m * xg * zg,
        };
        expect(Math.abs(c.mass[i]![j]! - box.mass[i]![j]! - (shift[`${i},${j}`] ?? 0))).toBeLessThan(1e-6 * mScale);
        expect(Math.abs(c.addedMass[i]![j]! - box.addedMass[i]![j]!)).toBeLessThan(1e-6 * Math.max(1, Math.abs(box.addedMass[i]![i]!)));
      }
    }
    expect(c.origin.originX).toBe(21);
    expect(c.mass[1]![5]).toBeCloseTo(mp.mass * (mp.cg.x - 21), 3);
  });
});
