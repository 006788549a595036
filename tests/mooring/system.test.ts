import { describe, expect, it } from 'vitest';
import { spreadMooring } from '../../src/mooring/layouts.js';
import { MooringLine, type MooringLineSpec } from '../../src/mooring/line.js';
import { MooringSystem, mooringStiffness } from '../../src/mooring/system.js';
import { MooringError } from '../../src/mooring/errors.js';
import { solveCatenary } from '../../src/mooring/catenary/solution.js';
import type { HydroWarning } from '../../src/warnings.js';

const TRANSLATION_STEP = 1e-3;
const ROTATION_STEP = 1e-6;

/** −∂(loads)/∂pose by central differences of the system loads. */
function numericStiffness(system: MooringSystem, pose: readonly number[]): number[][] {
  const k = Array.from({ length: 6 }, () => new Array<number>(6).fill(0));
  for (let j = 0; j < 6; j++) {
    const step = j < 3 ? TRANSLATION_STEP : ROTATION_STEP;
    const plus = [...pose];
    const minus = [...pose];
    plus[j]! += step;
    minus[j]! -= step;
    const fp = Array.from(system.loads(plus));
    const fm = Array.from(system.loads(minus));
    for (let i = 0; i < 6; i++) k[i]![j] = -(fp[i]! - fm[i]!) / (2 * step);
  }
  return k;
}

/** Largest entry error relative to the entry, with a floor of 1e-6 of the largest entry of the same block type. */
function expectMatrixClose(actual: number[][], expected: number[][], relative: number): void {
  for (let i = 0; i < 6; i++) {
    for (let j = 0; j < 6; j++) {
      const floor = 1e-6 * Math.max(Math.abs(expected[i < 3 ? 0 : 3]![j < 3 ? 0 : 3]!), Math.abs(expected[i < 3 ? 2 : 5]![j < 3 ? 2 : 5]!));
      const scale = Math.max(Math.abs(expected[i]![j]!), floor);
      expect(Math.abs(actual[i]![j]! - expected[i]![j]!), `K[${i}][${j}] = ${actual[i]![j]} vs ${expected[i]![j]}`).toBeLessThanOrEqual(relative * scale);
    }
  }
}

const chainSpread = (): MooringLineSpec[] =>
  spreadMooring({ lineCount: 4, fairleadRadius: 40, fairleadZ: -8, anchorRadius: 900, depth: 250, length: 950, ea: 1.2e9, weight: 1100, azimuthOffset: Math.PI / 4 });

describe('mooringStiffness', () => {
  it('a symmetric 4-line spread has Kxx = Kyy and no surge–sway or surge–yaw coupling', () => {
    const k = mooringStiffness(chainSpread());
    const scale = k[0]![0]!;
    expect(scale).toBeGreaterThan(0);
    expect(k[1]![1]! / scale - 1).toBeCloseTo(0, 10);
    expect(k[3]![3]! / k[4]![4]! - 1).toBeCloseTo(0, 10);
    for (const [i, j] of [[0, 1], [1, 0], [0, 5], [5, 0], [1, 5], [5, 1], [0, 2], [2, 0], [1, 2]] as const) {
      expect(Math.abs(k[i]![j]!)).toBeLessThan(1e-9 * scale);
    }
    // Surge–pitch and sway–roll couple through the fairlead depth with opposite signs.
    expect(k[0]![4]! / -k[1]![3]! - 1).toBeCloseTo(0, 10);
    // Kxx equals the sum over lines of kH cos² + H/x sin² (independent 2-D evaluation of each catenary).
    let expected = 0;
    for (const line of chainSpread()) {
      const dx = line.fairlead[0]! - line.anchor[0]!;
      const dy = line.fairlead[1]! - line.anchor[1]!;
      const x = Math.hypot(dx, dy);
      const sol = solveCatenary({ horizontalSpan: x, verticalSpan: line.fairlead[2]! - line.anchor[2]!, length: line.length, ea: line.ea, weight: line.weight });
      const c = dx / x;
      expected += sol.stiffness[0][0] * c * c + (sol.fairleadHorizontal / x) * (1 - c * c);
    }
    expect(scale / expected - 1).toBeCloseTo(0, 10);
  });

  it('matches central differences of the system force within 0.5 % at rest and at an offset, rotated pose', () => {
    const lines = chainSpread();
    lines[1] = { ...lines[1]!, fairlead: [120, 25, 4], seabedFriction: 0.6 };
    lines.push({ anchor: [-300, -600, -250], fairlead: [-150, -20, -2], length: 700, ea: 4e8, weight: 600 });
    const system = new MooringSystem(lines);
    for (const pose of [
      [0, 0, 0, 0, 0, 0],
      [6, -4, 1.5, 0.04, -0.03, 0.25],
    ]) {
      const analytic = mooringStiffness(lines, pose);
      expectMatrixClose(analytic, numericStiffness(system, pose), 0.005);
    }
  });

  it('rejects a pose of the wrong length', () => {
    expect(() => mooringStiffness(chainSpread(), [0, 0, 0])).toThrow(
      'mooringStiffness pose must have 6 components (x, y, z, roll, pitch, yaw), got 3.',
    );
  });
});

describe('MooringLine and MooringSystem', () => {
  it('line force points from the fairlead towards the anchor with the catenary tensions', () => {
    const line = new MooringLine({ anchor: [600, 300, -200], fairlead: [20, 10, -5], length: 700, ea: 5e8, weight: 900 });
    line.update([0, 0, 0, 0, 0, 0]);
    const x = Math.hypot(580, 290);
    const sol = solveCatenary({ horizontalSpan: x, verticalSpan: 195, length: 700, ea: 5e8, weight: 900 });
    expect(line.force[0]! / (sol.fairleadHorizontal * (580 / x)) - 1).toBeCloseTo(0, 10);
    expect(line.force[1]! / (sol.fairleadHorizontal * (290 / x)) - 1).toBeCloseTo(0, 10);
    expect(line.force[2]! / -sol.fairleadVertical - 1).toBeCloseTo(0, 10);
    expect(line.fairleadTension).toBeCloseTo(sol.fairleadTension, 3);
    expect(line.anchorTension).toBeCloseTo(sol.anchorTension, 3);
    expect(line.lengthOnSeabed).toBeCloseTo(sol.lengthOnSeabed, 6);
    // Moment about the body origin = lever × force.
    expect(line.moment[2]).toBeCloseTo(20 * line.force[1]! - 10 * line.force[0]!, 3);
    // The drawn line starts at the anchor and ends at the fairlead in the earth frame.
    const pts = line.pointsInto(20, new Float64Array(60));
    expect([pts[0], pts[1], pts[2]]).toEqual([600, 300, -200]);
    expect(pts[57]).toBeCloseTo(20, 6);
    expect(pts[58]).toBeCloseTo(10, 6);
    expect(pts[59]).toBeCloseTo(-5, 6);
  });

  it('a pure yaw of the body about a centred spread gives a restoring yaw moment and no net force', () => {
    const system = new MooringSystem(chainSpread());
    const loads = system.loads([0, 0, 0, 0, 0, 0.02]);
    expect(loads[5]).toBeLessThan(0);
    expect(Math.abs(loads[0]!)).toBeLessThan(1e-6 * Math.abs(loads[5]!));
    expect(Math.abs(loads[1]!)).toBeLessThan(1e-6 * Math.abs(loads[5]!));
    // A surge offset is resisted.
    expect(system.loads([5, 0, 0, 0, 0, 0])[0]).toBeLessThan(0);
  });

  it('loads fill the given out and return it (a new array when omitted); addLoads accumulates like a time-domain callback', () => {
    const system = new MooringSystem(chainSpread());
    const first = system.loads([1, 2, 0, 0, 0, 0]);
    const copy = Array.from(first);
    const given = new Float64Array([9, 9, 9, 9, 9, 9]);
    expect(system.loads([1, 2, 0, 0, 0, 0], given)).toBe(given);
    expect(Array.from(given)).toEqual(copy);
    expect(system.loads([1, 2, 0, 0, 0, 0])).not.toBe(first);
    const out = new Float64Array([1, 1, 1, 1, 1, 1]);
    system.addLoads(0, [1, 2, 0, 0, 0, 0], [0, 0, 0, 0, 0, 0], out);
    for (let i = 0; i < 6; i++) expect(out[i]).toBeCloseTo(copy[i]! + 1, 6);
  });

  it('a line breaks when its tension exceeds the breaking load, warns once and then carries nothing', () => {
    const warnings: HydroWarning[] = [];
    const lines = chainSpread();
    const intact = new MooringSystem(lines);
    const tensionAtRest = intact.loads([0, 0, 0, 0, 0, 0]) && intact.lines[0]!.fairleadTension;
    const system = new MooringSystem(lines, { breakingLoad: 1.5 * tensionAtRest, onWarning: (w) => warnings.push(w), names: ['NE', 'NW', 'SW', 'SE'] });
    system.loads([0, 0, 0, 0, 0, 0]);
    expect(system.brokenLines).toHaveLength(0);
    // Line 0 runs towards +x+y: moving the body the other way loads it up.
    system.loads([-40, -40, 0, 0, 0, 0]);
    expect(system.brokenLines.map((l) => l.name)).toEqual(['NE']);
    expect(warnings).toHaveLength(1);
    expect(warnings[0]!.code).toBe('mooring.line-broken');
    expect(warnings[0]!.message).toMatch(/^NE broke: tension [\d.e+]+ N exceeds its breaking load [\d.e+]+ N/);
    const line = system.lines[0]!;
    expect(line.fairleadTension).toBe(0);
    expect(Array.from(line.force)).toEqual([0, 0, 0]);
    system.loads([0, 0, 0, 0, 0, 0]);
    expect(warnings).toHaveLength(1);
    expect(line.broken).toBe(true);
    line.repair();
    system.loads([0, 0, 0, 0, 0, 0]);
    expect(line.fairleadTension).toBeCloseTo(tensionAtRest, 3);
  });

  it('errors name the line', () => {
    const line = new MooringLine({ anchor: [500, 0, -100], fairlead: [0, 0, 0], length: 400, ea: Infinity, weight: 500 }, { name: 'bow line' });
    expect(() => line.update([0, 0, 0, 0, 0, 0])).toThrow(/^bow line: anchor–fairlead distance 509\.902 m exceeds the stretched line length 400 m/);
    expect(() => line.update([0, 0, 0, 0, 0, 0])).toThrow(expect.objectContaining({ code: 'mooring.impossible', field: 'length' }));
    expect(() => new MooringLine({ anchor: [1, 2], fairlead: [0, 0, 0], length: 1, ea: 1, weight: 1 })).toThrow(MooringError);
    expect(() => new MooringLine({ anchor: [1, 2], fairlead: [0, 0, 0], length: 1, ea: 1, weight: 1 })).toThrow(expect.objectContaining({ code: 'mooring.invalid-input', field: expect.stringMatching(/\.anchor$/) }));
  });
});
