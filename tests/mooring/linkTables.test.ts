import { describe, expect, it } from 'vitest';
import { Fender, Hawser, hawserStiffness } from '../../src/mooring/hawser.js';
import { fenderLoadDeflection, PNEUMATIC_FENDER_CURVE, ROPE_CURVES, ropeLoadElongation } from '../../src/mooring/linkTables.js';
import { MooringError } from '../../src/mooring/errors.js';
import { numericStiffness as centralDifferences } from '../helpers/linkStiffness.js';
import { thrown } from '../helpers/thrown.js';

/** −∂(loads)/∂poses of a link by central differences (steps 1e-5 m, 1e-8 rad). */
function numericStiffness(link: Hawser | Fender, poses: readonly number[]): number[][] {
  return centralDifferences(link, poses, { translation: 1e-5, rotation: 1e-8 });
}

/** Independent piecewise-linear interpolation with linear extrapolation past the end. */
function interpolate(xs: readonly number[], ys: readonly number[], x: number): number {
  let s = 0;
  while (s < xs.length - 2 && x > xs[s + 1]!) s++;
  return ys[s]! + ((ys[s + 1]! - ys[s]!) / (xs[s + 1]! - xs[s]!)) * (x - xs[s]!);
}

const originB = [0, 110, 0];
const pointA = [60, 28, 12];
const pointB = [40, 86, 10];
const referencePoses = [0, 0, 0, 0, 0, 0, ...originB, 0, 0, 0];
const bodyPointB = pointB.map((v, i) => v - originB[i]!);
const reference = Math.hypot(...pointB.map((v, i) => v - pointA[i]!));
const nylon = ropeLoadElongation(ROPE_CURVES.nylon, { breakingLoad: 3e6, length: 80 });

describe('example curves', () => {
  it('follow the formulas their source states: F/MBL = (ε/ε_b)^n within the 4-digit rounding', () => {
    for (const [curve, eb, n] of [[ROPE_CURVES.polyester, 0.14, 1.3], [ROPE_CURVES.nylon, 0.25, 1.6]] as const) {
      curve.strain.forEach((e, i) => expect(Math.abs(curve.loadFraction[i]! - (e / eb) ** n)).toBeLessThan(6e-5));
      expect(curve.source).toContain(`${Math.round(eb * 100)} %`);
    }
    expect(nylon.elongation[10]).toBeCloseTo(20, 12);
    expect(nylon.tension[10]).toBeCloseTo(3e6, 6);
    const fender = fenderLoadDeflection(PNEUMATIC_FENDER_CURVE, { diameter: 3.3, ratedReaction: 2e6 });
    expect(fender.deflection[7]).toBeCloseTo(0.6 * 3.3, 12);
    expect(fender.load[7]).toBe(2e6);
  });
});

describe('hawser with a load–elongation table', () => {
  it('carries the interpolated tension, never pushes, and its slope is the linearisation (central differences)', () => {
    const hawser = new Hawser({ pointA, pointB: bodyPointB, loadElongation: nylon, freeLength: reference - 3, bodyA: 0, bodyB: 1 });
    // Point A given in body A's frame (body A at the origin, so frames coincide).
    for (const dy of [-4, -1, 0, 0.7, 2.3, 9, 25]) {
      const poses = [...referencePoses];
      poses[7] = originB[1]! + dy;
      hawser.update(poses);
      const stretch = hawser.distance - hawser.freeLength;
      const expected = stretch > 0 ? interpolate(nylon.elongation, nylon.tension, stretch) : 0;
      expect(hawser.tension).toBeGreaterThanOrEqual(0);
      expect(Math.abs(hawser.tension - expected)).toBeLessThan(1e-6 * 3e6);
    }
    const poses = [...referencePoses];
    poses[7] = originB[1]! + 2.3;
    poses[11] = 0.01;
    const analytic = hawser.stiffness(poses, 2);
    const numeric = numericStiffness(hawser, poses);
    const scale = Math.max(...analytic.flat().map(Math.abs));
    for (let i = 0; i < 12; i++) for (let j = 0; j < 12; j++) expect(Math.abs(analytic[i]![j]! - numeric[i]![j]!)).toBeLessThan(2e-4 * scale);
  });

  it('is pretensioned from the table, and hawserStiffness with the table equals its linearisation at the reference pose', () => {
    const pretension = 4e5; // 0.133·MBL: between table points 2 (0.0761·MBL) and 3 (0.1457·MBL)
    const hawser = new Hawser({ pointA, pointB: bodyPointB, loadElongation: nylon, pretension, referencePoses });
    hawser.update(referencePoses);
    expect(hawser.tension).toBeCloseTo(pretension, 4);
    const slope = (nylon.tension[3]! - nylon.tension[2]!) / (nylon.elongation[3]! - nylon.elongation[2]!);
    expect(hawser.slope).toBeCloseTo(slope, 6);
    const fromFunction = hawserStiffness({ pointA, pointB, originA: [0, 0, 0], originB, loadElongation: nylon, pretension });
    const fromClass = hawser.stiffness(referencePoses, 2);
    const linear = hawserStiffness({ pointA, pointB, originA: [0, 0, 0], originB, stiffness: slope, pretension });
    for (let i = 0; i < 12; i++) {
      for (let j = 0; j < 12; j++) {
        expect(fromFunction[i]![j]).toBeCloseTo(linear[i]![j]!, 6);
        expect(Math.abs(fromClass[i]![j]! - fromFunction[i]![j]!)).toBeLessThan(1e-6 * slope * 100);
      }
    }
  });

  it('rejects tables that are not monotonic or start wrong, naming code and field', () => {
    const bad = (table: { elongation: number[]; tension: number[] }) => thrown(() => new Hawser({ pointA, pointB: bodyPointB, loadElongation: table, referencePoses }), MooringError);
    const notMonotonic = bad({ elongation: [0, 1, 2, 3], tension: [0, 1e5, 3e5, 2e5] });
    expect(notMonotonic.code).toBe('mooring.invalid-table');
    expect(notMonotonic.field).toBe('loadElongation.tension[3]');
    expect(notMonotonic.message).toBe('hawser loadElongation: tension must not decrease (the table is not monotonic): [3] = 200000 N is below [2] = 300000 N.');
    const backwards = bad({ elongation: [0, 2, 1], tension: [0, 1e5, 3e5] });
    expect([backwards.code, backwards.field]).toEqual(['mooring.invalid-table', 'loadElongation.elongation[2]']);
    const offset = bad({ elongation: [0, 1], tension: [5e4, 1e5] });
    expect([offset.code, offset.field]).toEqual(['mooring.invalid-table', 'loadElongation.tension[0]']);
    const late = bad({ elongation: [0.5, 1], tension: [0, 1e5] });
    expect([late.code, late.field]).toEqual(['mooring.invalid-table', 'loadElongation.elongation[0]']);
    const ragged = bad({ elongation: [0, 1, 2], tension: [0, 1e5] });
    expect([ragged.code, ragged.field]).toEqual(['mooring.invalid-table', 'loadElongation.tension']);
    const nan = bad({ elongation: [0, 1, NaN], tension: [0, 1e5, 2e5] });
    expect([nan.code, nan.field]).toEqual(['mooring.invalid-table', 'loadElongation.elongation[2]']);
    const both = thrown(() => new Hawser({ pointA, pointB: bodyPointB, loadElongation: nylon, stiffness: 1e6, referencePoses }), MooringError);
    expect([both.code, both.field]).toEqual(['mooring.invalid-input', 'stiffness']);
  });
});

describe('fender with a load–deflection table', () => {
  const table = fenderLoadDeflection(PNEUMATIC_FENDER_CURVE, { diameter: 3.3, ratedReaction: 2e6 });

  it('pushes with the interpolated reaction only in contact; load ≤ 0 as tension', () => {
    const fender = new Fender({ pointA: [0, 28, 0], pointB: [0, -24, 0], loadDeflection: table, freeLength: 3.3, bodyA: 0, bodyB: 1 });
    for (const gap of [5, 3.3, 2.9, 2, 1.4, 1]) {
      const poses = [0, 0, 0, 0, 0, 0, 0, 52 + gap, 0, 0, 0, 0];
      const out = new Array<number>(12).fill(0);
      fender.addLoads(poses, out);
      const deflection = Math.max(0, 3.3 - gap);
      const expected = deflection > 0 ? interpolate(table.deflection, table.load, deflection) : 0;
      expect(fender.tension).toBeLessThanOrEqual(0);
      expect(fender.compressionForce).toBeCloseTo(expected, 4);
      expect(out[7]).toBeCloseTo(expected, 4); // body B pushed to +y
    }
  });

  it('rejects a non-monotonic (buckling-type) table with code and field', () => {
    const error = thrown(() => new Fender({ pointA: [0, 0, 0], pointB: [0, 0, 0], freeLength: 2, loadDeflection: { deflection: [0, 0.5, 1, 1.5], load: [0, 1e6, 0.9e6, 2e6] } }), MooringError);
    expect(error.code).toBe('mooring.invalid-table');
    expect(error.field).toBe('loadDeflection.load[2]');
  });
});
