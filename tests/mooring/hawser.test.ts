import { describe, expect, it } from 'vitest';
import { Fender, Hawser, hawserStiffness } from '../../src/mooring/hawser.js';
import { MooringError } from '../../src/mooring/errors.js';
import { numericStiffness as centralDifferences } from '../helpers/linkStiffness.js';
import { thrown } from '../helpers/thrown.js';

/** −∂(loads)/∂poses of a link by central differences (steps 1e-4 m, 1e-7 rad). */
function numericStiffness(link: Hawser | Fender, poses: readonly number[]): number[][] {
  return centralDifferences(link, poses, { translation: 1e-4, rotation: 1e-7 });
}

function maxAbs(m: number[][]): number {
  return Math.max(...m.flat().map(Math.abs));
}

// FPSO (body 0) at the earth origin, a tanker (body 1) alongside to port.
const originA = [0, 0, 0];
const originB = [0, 110, 0];
const pointA = [60, 28, 12];
const pointB = [40, 86, 10];
const referencePoses = [...originA, 0, 0, 0, ...originB, 0, 0, 0];
const bodyPointA = pointA.map((v, i) => v - originA[i]!);
const bodyPointB = pointB.map((v, i) => v - originB[i]!);

describe('hawserStiffness', () => {
  it('equals central differences of a linear hawser without pretension (12×12)', () => {
    const k = 3e6;
    const analytic = hawserStiffness({ pointA, pointB, originA, originB, stiffness: k });
    expect(analytic).toHaveLength(12);
    const hawser = new Hawser({ pointA: bodyPointA, pointB: bodyPointB, stiffness: k, tensionOnly: false, referencePoses });
    const numeric = numericStiffness(hawser, referencePoses);
    const scale = maxAbs(analytic);
    for (let i = 0; i < 12; i++) {
      for (let j = 0; j < 12; j++) expect(Math.abs(analytic[i]![j]! - numeric[i]![j]!)).toBeLessThan(1e-5 * scale);
    }
  });

  it('is symmetric, k along the hawser, and zero for rigid motions of the pair', () => {
    const k = 2e6;
    const m = hawserStiffness({ pointA, pointB, originA, originB, stiffness: k });
    for (let i = 0; i < 12; i++) for (let j = 0; j < 12; j++) expect(m[i]![j]).toBeCloseTo(m[j]![i]!, 3);
    // Pulling B along the hawser direction: force k per metre.
    const d = pointB.map((v, i) => v - pointA[i]!);
    const length = Math.hypot(...d);
    const n = d.map((v) => v / length);
    let axial = 0;
    for (let i = 0; i < 3; i++) for (let j = 0; j < 3; j++) axial += n[i]! * m[6 + i]![6 + j]! * n[j]!;
    expect(axial / k - 1).toBeCloseTo(0, 12);
    // Rigid translation and rigid rotation about the earth origin of both bodies produce no force.
    const rotation = [0.01, -0.02, 0.03];
    const rigid: number[][] = [
      [1, 2, 3, 0, 0, 0, 1, 2, 3, 0, 0, 0],
      [
        ...cross(rotation, originA), ...rotation,
        ...cross(rotation, originB), ...rotation,
      ],
    ];
    for (const q of rigid) {
      for (let i = 0; i < 12; i++) {
        const f = m[i]!.reduce((sum, v, j) => sum + v * q[j]!, 0);
        expect(Math.abs(f)).toBeLessThan(1e-9 * k * 100);
      }
    }
  });

  it('places the blocks of bodies bodyA, bodyB in a larger system and adds the pretension geometric stiffness', () => {
    const big = hawserStiffness({ pointA, pointB, originA, originB, stiffness: 1e6, bodyA: 2, bodyB: 0, bodyCount: 3 });
    const small = hawserStiffness({ pointA, pointB, originA, originB, stiffness: 1e6 });
    for (let i = 0; i < 6; i++) {
      for (let j = 0; j < 6; j++) {
        expect(big[12 + i]![12 + j]).toBe(small[i]![j]);
        expect(big[i]![12 + j]).toBe(small[6 + i]![j]);
        expect(big[6 + i]![6 + j]).toBe(0);
      }
    }
    const pretension = 4e5;
    const pre = hawserStiffness({ pointA, pointB, originA, originB, stiffness: 1e6, pretension });
    const hawser = new Hawser({ pointA: bodyPointA, pointB: bodyPointB, stiffness: 1e6, pretension, referencePoses });
    hawser.update(referencePoses);
    expect(hawser.tension).toBeCloseTo(pretension, 6);
    const numeric = numericStiffness(hawser, referencePoses);
    const scale = maxAbs(pre);
    for (let i = 0; i < 12; i++) for (let j = 0; j < 12; j++) expect(Math.abs(pre[i]![j]! - numeric[i]![j]!)).toBeLessThan(1e-5 * scale);
  });

  it('rejects bad input', () => {
    expect(() => hawserStiffness({ pointA, pointB: pointA, originA, originB, stiffness: 1 })).toThrow(
      'hawser/fender points coincide, so the link has no direction; give two distinct attachment points.',
    );
    expect(() => hawserStiffness({ pointA, pointB, originA, originB, stiffness: 1, bodyB: 0 })).toThrow(MooringError);
    expect(() => hawserStiffness({ pointA, pointB, originA, originB, stiffness: 1, bodyB: 0 })).toThrow(expect.objectContaining({ code: 'mooring.invalid-input', field: 'bodyB' }));
    expect(() => hawserStiffness({ pointA, pointB, originA, originB, stiffness: 1, bodyB: 2 })).toThrow(
      'hawserStiffness bodyB must be a body index 0 … 1 (or −1 for an earth-fixed point), got 2.',
    );
  });
});

describe('Hawser and Fender in the time domain', () => {
  it('a tension-only hawser goes slack in compression; its stiffness matches differences of its loads when taut', () => {
    const hawser = new Hawser({ pointA: bodyPointA, pointB: bodyPointB, stiffness: 1e6, referencePoses });
    const closer = [...referencePoses];
    closer[7] = originB[1]! - 2; // tanker 2 m towards the FPSO
    const loads = new Array<number>(12).fill(0);
    hawser.addLoads(closer, loads);
    expect(hawser.tension).toBe(0);
    expect(loads.every((v) => v === 0)).toBe(true);
    const away = [...referencePoses];
    away[7] = originB[1]! + 1.5;
    away[11] = 0.01;
    hawser.addLoads(away, loads);
    expect(hawser.tension).toBeGreaterThan(0);
    // Equal and opposite forces on the two bodies.
    for (let i = 0; i < 3; i++) expect(loads[i]).toBeCloseTo(-loads[6 + i]!, 6);
    const analytic = hawser.stiffness(away, 2);
    const numeric = numericStiffness(hawser, away);
    const scale = maxAbs(analytic);
    for (let i = 0; i < 12; i++) for (let j = 0; j < 12; j++) expect(Math.abs(analytic[i]![j]! - numeric[i]![j]!)).toBeLessThan(1e-4 * scale);
  });

  it('a tension-only hawser without pretension linearises to hawserStiffness at the reference pose', () => {
    const hawser = new Hawser({ pointA: bodyPointA, pointB: bodyPointB, stiffness: 2e6, referencePoses });
    const fromClass = hawser.stiffness(referencePoses, 2);
    const fromFunction = hawserStiffness({ pointA, pointB, originA, originB, stiffness: 2e6 });
    for (let i = 0; i < 12; i++) for (let j = 0; j < 12; j++) expect(fromClass[i]![j]).toBeCloseTo(fromFunction[i]![j]!, 3);
  });

  it('a fender pushes only when compressed, with k × compression', () => {
    // Fender between the FPSO side (y = 28) and the tanker side (y = 86 − 110 = −24 in its frame) at contact 3 m.
    const fender = new Fender({ pointA: [0, 28, 0], pointB: [0, -24, 0], stiffness: 5e6, freeLength: 3, bodyA: 0, bodyB: 1 });
    const at = (gap: number) => {
      const poses = [0, 0, 0, 0, 0, 0, 0, 28 + 24 + gap, 0, 0, 0, 0];
      const out = new Array<number>(12).fill(0);
      fender.addLoads(poses, out);
      return out;
    };
    expect(at(4).every((v) => v === 0)).toBe(true);
    const pushed = at(2.5);
    expect(fender.compressionForce).toBeCloseTo(5e6 * 0.5, 6);
    expect(pushed[7]).toBeCloseTo(5e6 * 0.5, 6); // tanker pushed to port (+y)
    expect(pushed[1]).toBeCloseTo(-5e6 * 0.5, 6);
    // A quay fender (earth-fixed end A) acts on the single body only.
    const quay = new Fender({ bodyA: -1, bodyB: 0, pointA: [0, -30, 0], pointB: [0, -28, 0], stiffness: 1e6, freeLength: 2 });
    const out = new Array<number>(6).fill(0);
    quay.addLoads([0, -0.5, 0, 0, 0, 0], out);
    expect(out[1]).toBeCloseTo(0.5e6, 6);
  });
});

function cross(a: number[], b: number[]): number[] {
  return [a[1]! * b[2]! - a[2]! * b[1]!, a[2]! * b[0]! - a[0]! * b[2]!, a[0]! * b[1]! - a[1]! * b[0]!];
}

// Issue 24: hostile tables and options. Every path (Hawser, Fender, hawserStiffness) uses the one check of
// linkTables.ts (checkedLaw, checkedLinkValue), so each refuses the same input with the same code and field.
describe('hostile hawser and fender input is refused, not turned into NaN, 0 or Infinity', () => {
  const ulp = 2.220446049250313e-16;
  const earth = { pointA: [0, 0, 0], pointB: [10, 0, 0], bodyA: -1, bodyB: 0 } as const;
  it('a near-vertical table ([0, 1, 1 + ulp] → [0, 1e5, 1e300]) is refused by Hawser, Fender and hawserStiffness (it gave NaN at the knot)', () => {
    const steep = { elongation: [0, 1, 1 + ulp], tension: [0, 1e5, 2e5] };
    const e = thrown(() => new Hawser({ ...earth, loadElongation: steep }), MooringError);
    expect([e.code, e.field]).toEqual(['mooring.invalid-table', 'loadElongation.elongation[2]']);
    expect(e.message).toBe('hawser loadElongation: the segment from elongation [1] = 1 to [2] = 1.0000000000000002 m rises 100000 N, a slope of 4.504e+20 N/m above the bound of 1e+12 N/m (the bound of every link law, docs/COUPLINGS.md): a near-vertical step; spread the points or lower the load.');
    const huge = thrown(() => new Hawser({ ...earth, loadElongation: { elongation: [0, 1, 1 + ulp], tension: [0, 1e5, 1e300] } }), MooringError);
    expect([huge.code, huge.field]).toEqual(['mooring.invalid-table', 'loadElongation.tension[2]']);
    const viaStiffness = thrown(() => hawserStiffness({ pointA, pointB, originA, originB, loadElongation: steep }), MooringError);
    expect([viaStiffness.code, viaStiffness.field]).toEqual(['mooring.invalid-table', 'loadElongation.elongation[2]']);
    const fender = thrown(() => new Fender({ ...earth, freeLength: 12, loadDeflection: { deflection: [0, 1, 1 + ulp], load: [0, 1e5, 2e5] } }), MooringError);
    expect([fender.code, fender.field]).toEqual(['mooring.invalid-table', 'loadDeflection.deflection[2]']);
  });
  it('a steep but representable table still evaluates to finite numbers at and beyond its knots', () => {
    const hawser = new Hawser({ ...earth, freeLength: 9, loadElongation: { elongation: [0, 1, 1.001], tension: [0, 1e5, 1e8] } });
    for (const x of [9, 10, 10.001, 10.0005, 1e4]) {
      hawser.update([x - 10, 0, 0, 0, 0, 0]);
      expect(Number.isFinite(hawser.tension) && Number.isFinite(hawser.slope), `x = ${x}`).toBe(true);
    }
  });
  it('pretension NaN, −5 or Infinity is refused by Hawser as by hawserStiffness (it was taken as 0)', () => {
    for (const pretension of [NaN, -5, Infinity]) {
      const link = thrown(() => new Hawser({ ...earth, stiffness: 1e5, pretension }), MooringError);
      const matrix = thrown(() => hawserStiffness({ pointA, pointB, originA, originB, stiffness: 1e5, pretension }), MooringError);
      expect([link.code, link.field]).toEqual(['mooring.invalid-input', 'pretension']);
      expect([matrix.code, matrix.field]).toEqual(['mooring.invalid-input', 'pretension']);
      expect(link.message).toBe(`hawser pretension must be a finite tension ≥ 0 N, got ${String(pretension)}.`);
      expect(matrix.message).toBe(`hawserStiffness pretension must be a finite tension ≥ 0 N, got ${String(pretension)}.`);
    }
  });
  it('a fender or hawser freeLength of Infinity or NaN is refused (a fender gave force Infinity)', () => {
    for (const freeLength of [Infinity, NaN, -1]) {
      const fender = thrown(() => new Fender({ ...earth, stiffness: 1e5, freeLength }), MooringError);
      expect([fender.code, fender.field, fender.message]).toEqual(['mooring.invalid-input', 'freeLength', `fender freeLength must be a finite length ≥ 0 m, got ${String(freeLength)}.`]);
      const hawser = thrown(() => new Hawser({ ...earth, stiffness: 1e5, freeLength, tensionOnly: false }), MooringError);
      expect([hawser.code, hawser.field]).toEqual(['mooring.invalid-input', 'freeLength']);
    }
  });
  it('stiffness and loads above the 1e12 bound, a free length above 1e5 m (a fender force of Infinity) and non-finite reference poses are refused with their field', () => {
    expect(thrown(() => new Hawser({ ...earth, stiffness: 1e300 }), MooringError).field).toBe('stiffness');
    expect(thrown(() => hawserStiffness({ pointA, pointB, originA, originB, stiffness: 1e13 }), MooringError).field).toBe('stiffness');
    expect(thrown(() => new Hawser({ ...earth, stiffness: 1e5, pretension: 1e13 }), MooringError).field).toBe('pretension');
    expect(thrown(() => new Fender({ ...earth, loadDeflection: { deflection: [0, 1], load: [0, 1e13] } }), MooringError).field).toBe('loadDeflection.load[1]');
    expect(thrown(() => new Hawser({ ...earth, stiffness: 1e5, referencePoses: [0, NaN, 0, 0, 0, 0] }), MooringError).field).toBe('referencePoses[1]');
    expect(thrown(() => new Fender({ ...earth, stiffness: 1e5, freeLength: 1.7976931348623157e308 }), MooringError).message).toBe('fender freeLength 1.798e+308 m is above the bound of 1e+5 m (the bound of every link law, docs/COUPLINGS.md); check the units.');
  });
});
