/**
 * Couplings inside CumminsModel: a slack hawser that re-tensions gives the snap load of a mass on a one-sided
 * spring, v √(k (M + A)) (a database with constant added mass A = A∞ and no radiation damping, so the closed form
 * holds), and in a 12-DOF side-by-side run in an irregular sea (hawsers going slack, fenders in contact) every hawser
 * tension stays ≥ 0 and every fender load ≤ 0 at every right-hand-side evaluation and every step, and after each step
 * the recorded tensions and fender loads are their tables evaluated at the stretch of the two attachment points,
 * placed here independently (rotation Rz(ψ)Ry(θ)Rx(φ) written out, tables interpolated by hand).
 */
import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { HydroDatabase } from '../../src/hydro/database.js';
import { readWamit } from '../../src/io/wamit.js';
import { CumminsModel } from '../../src/motion/cummins/model.js';
import { couplingLoads } from '../../src/mooring/couplings.js';
import { Fender, Hawser } from '../../src/mooring/hawser.js';
import { fenderLoadDeflection, PNEUMATIC_FENDER_CURVE, ROPE_CURVES, ropeLoadElongation } from '../../src/mooring/linkTables.js';
import { spreadMooring } from '../../src/mooring/layouts.js';
import { MooringSystem } from '../../src/mooring/system.js';
import { irregularSea } from '../../src/environment/irregular.js';
import { jonswapSpectrum } from '../../src/environment/spectra.js';

const diag = (values: readonly number[]): number[][] => values.map((v, i) => values.map((_, j) => (i === j ? v : 0)));

/** Earth position of body-frame point f of body `body` at absolute poses q (x, y, z, roll φ, pitch θ, yaw ψ; R = Rz Ry Rx). */
function place(q: ArrayLike<number>, body: number, f: readonly number[]): number[] {
  const [x, y, z, phi, theta, psi] = Array.from({ length: 6 }, (_, i) => q[6 * body + i]!) as [number, number, number, number, number, number];
  const rx = (p: number[]): number[] => [p[0]!, Math.cos(phi) * p[1]! - Math.sin(phi) * p[2]!, Math.sin(phi) * p[1]! + Math.cos(phi) * p[2]!];
  const ry = (p: number[]): number[] => [Math.cos(theta) * p[0]! + Math.sin(theta) * p[2]!, p[1]!, -Math.sin(theta) * p[0]! + Math.cos(theta) * p[2]!];
  const rz = (p: number[]): number[] => [Math.cos(psi) * p[0]! - Math.sin(psi) * p[1]!, Math.sin(psi) * p[0]! + Math.cos(psi) * p[1]!, p[2]!];
  const r = rz(ry(rx([...f])));
  return [x + r[0]!, y + r[1]!, z + r[2]!];
}

/** Piecewise-linear y(x) through the table, continued with the last segment's slope. */
function interpolate(xs: readonly number[], ys: readonly number[], x: number): number {
  let s = 0;
  while (s < xs.length - 2 && x >= xs[s + 1]!) s++;
  return ys[s]! + ((ys[s + 1]! - ys[s]!) / (xs[s + 1]! - xs[s]!)) * (x - xs[s]!);
}

const distance = (a: readonly number[], b: readonly number[]): number => Math.hypot(a[0]! - b[0]!, a[1]! - b[1]!, a[2]! - b[2]!);

describe('couplings in CumminsModel', () => {
  it('a slack hawser re-tensions with the snap load v√(k(M + A)) of a mass on a one-sided spring', () => {
    const m = 2e6;
    const a = 4e5; // surge added mass, the same at every frequency (A∞ = A), no damping: no memory
    const k = 5e5;
    const v = 0.8;
    const periods = Float64Array.from([3, 4, 5, 6, 8, 10, 12, 14, 20, 30]);
    const added = new Float64Array(36);
    added[0] = a;
    added[7] = a;
    added[14] = a;
    for (const i of [3, 4, 5]) added[7 * i] = 1e8;
    const restoring = new Float64Array(36);
    restoring[14] = 1e7;
    restoring[21] = 1e9;
    restoring[28] = 1e9;
    const db = new HydroDatabase({
      periods,
      headings: Float64Array.from([0]),
      dofCount: 6,
      addedMass: Array.from(periods, () => added),
      damping: Array.from(periods, () => new Float64Array(36)),
      excitation: new Float64Array(periods.length * 6 * 2),
      restoring,
      addedMassInfiniteFrequency: added,
    });
    const hawser = new Hawser({ bodyA: -1, bodyB: 0, pointA: [-10, 0, 0], pointB: [0, 0, 0], stiffness: k, freeLength: 10.5 });
    const couplings = couplingLoads({ bodyCount: 1, links: [hawser] });
    let smallest = Infinity;
    const model = new CumminsModel({
      database: db,
      mass: diag([m, m, m, 1e9, 1e9, 1e9]),
      memory: 'convolution',
      timeStep: 0.01,
      loads: [(t, pose, velocity, out) => {
        couplings.addLoads(t, pose, velocity, out);
        smallest = Math.min(smallest, couplings.hawserTensions[0]!);
      }],
      initialState: { pose: [0, 0, 0, 0, 0, 0], velocity: [v, 0, 0, 0, 0, 0] },
    });
    let peak = 0;
    const period = 2 * Math.PI * Math.sqrt((m + a) / k);
    for (let t = 0; t < 0.5 / v + period; t += 0.01) {
      model.advance(0.01);
      couplings.update(model.pose);
      peak = Math.max(peak, couplings.hawserTensions[0]!);
    }
    expect(Math.abs(peak / (v * Math.sqrt(k * (m + a))) - 1)).toBeLessThan(1e-6); // docs/COUPLINGS.md
    expect(model.velocity[0]).toBeCloseTo(-v, 2); // elastic rebound
    expect(smallest).toBeGreaterThanOrEqual(0);
  });

  it('12-DOF side by side in an irregular sea: hawser tension ≥ 0 and fender load ≤ 0 at every evaluation and step, each equal to its table at the pose', () => {
    const file = (ext: string) => readFileSync(new URL(`../../data/side-by-side/side-by-side.${ext}`, import.meta.url), 'utf8');
    const json = JSON.parse(file('json')) as { bodies: { origin: number[]; mass_matrix: number[][] }[] };
    const db = readWamit({ '1': file('1'), '3': file('3'), hst: file('hst') }).withBodies(json.bodies.map((b) => ({ origin: b.origin })));
    const mass = Array.from({ length: 12 }, (_, i) => Array.from({ length: 12 }, (_, j) => (Math.floor(i / 6) === Math.floor(j / 6) ? json.bodies[Math.floor(i / 6)]!.mass_matrix[i % 6]![j % 6]! : 0)));
    const [o0, o1] = [json.bodies[0]!.origin, json.bodies[1]!.origin];
    const placement = [o0[0]!, o0[1]!, 0, 0, 0, 0, o1[0]!, o1[1]!, 0, 0, 0, 0];
    const gap = Math.abs(o1[1]! - o0[1]!);
    const side = gap / 2 - 2; // fender points 2 m inside each hull's side from the middle of the gap
    const sign = Math.sign(o1[1]! - o0[1]!);
    const table = ropeLoadElongation(ROPE_CURVES.nylon, { breakingLoad: 3e6, length: 30 });
    const hawserEnds = [-60, 60].map((x) => ({ a: [x, sign * side, 8], b: [x * 0.8, -sign * side, 6] }));
    const fenderEnds = [-30, 30].map((x) => ({ a: [x, sign * (side - 1), 0], b: [x, -sign * (side - 1), 0] }));
    const fenderTable = fenderLoadDeflection(PNEUMATIC_FENDER_CURVE, { diameter: 3.3, ratedReaction: 2e6 });
    const hawsers = hawserEnds.map(({ a, b }) => new Hawser({ pointA: a, pointB: b, loadElongation: table, pretension: 5e4, referencePoses: placement }));
    const fenders = fenderEnds.map(({ a, b }) => new Fender({ pointA: a, pointB: b, loadDeflection: fenderTable, freeLength: 4 }));
    // Independent laws: free length = distance at the placement − the elongation of the pretension (table read backwards).
    const pretensionStretch = interpolate(table.tension, table.elongation, 5e4);
    const hawserFree = hawserEnds.map(({ a, b }) => distance(place(placement, 0, a), place(placement, 1, b)) - pretensionStretch);
    const expectedHawser = (q: ArrayLike<number>, i: number): number => {
      const stretch = distance(place(q, 0, hawserEnds[i]!.a), place(q, 1, hawserEnds[i]!.b)) - hawserFree[i]!;
      return stretch < 0 ? 0 : interpolate(table.elongation, table.tension, stretch);
    };
    const expectedFender = (q: ArrayLike<number>, i: number): number => {
      const deflection = 4 - distance(place(q, 0, fenderEnds[i]!.a), place(q, 1, fenderEnds[i]!.b));
      return deflection < 0 ? 0 : -interpolate(fenderTable.deflection, fenderTable.load, deflection);
    };
    const mooring = new MooringSystem(spreadMooring({ lineCount: 4, fairleadRadius: 40, fairleadZ: -8, anchorRadius: 900, depth: 250, length: 950, ea: 1.2e9, weight: 1100, azimuthOffset: Math.PI / 4 }));
    const couplings = couplingLoads({ bodyCount: 2, links: [...hawsers, ...fenders], mooring: [{ body: 0, system: mooring }] });
    const linear = couplings.stiffness(placement);
    let worstHawser = Infinity;
    let worstFender = -Infinity;
    const sea = irregularSea(jonswapSpectrum({ hs: 3.5, tp: 9 }), { seed: 3, heading: Math.PI + 0.25, count: 80 });
    const model = new CumminsModel({
      // The gap resonances of the side-by-side table need many states; a coarse passive fit is enough for this check.
      database: db, mass, waves: sea, rampDuration: 30, timeStep: 0.1, fit: { tolerance: 0.6 },
      externalDamping: diag(Array.from({ length: 12 }, (_, i) => (i % 6 < 3 ? 2e5 : 1e8))),
      externalStiffness: diag(Array.from({ length: 12 }, (_, i) => (i % 6 === 5 || i % 6 < 2 ? 0.02 * Math.abs(linear[i]![i]!) : 0))),
      loads: [(t, pose, velocity, out) => {
        couplings.addLoads(t, pose, velocity, out);
        for (const h of couplings.hawserTensions) worstHawser = Math.min(worstHawser, h);
        for (const f of couplings.fenderLoads) worstFender = Math.max(worstFender, f);
      }],
    });
    let slack = 0;
    let contact = 0;
    for (let step = 0; step < 600; step++) {
      model.advance(0.5);
      couplings.update(model.pose);
      couplings.hawserTensions.forEach((h, i) => {
        expect(h).toBeGreaterThanOrEqual(0);
        expect(Math.abs(h - expectedHawser(model.pose, i)), `hawser ${i}, step ${step}`).toBeLessThan(1e-9 * 3e6);
        if (h === 0) slack++;
      });
      couplings.fenderLoads.forEach((f, i) => {
        expect(f).toBeLessThanOrEqual(0);
        expect(Math.abs(f - expectedFender(model.pose, i)), `fender ${i}, step ${step}`).toBeLessThan(1e-9 * 2e6);
        if (f < 0) contact++;
      });
    }
    expect(worstHawser).toBeGreaterThanOrEqual(0);
    expect(worstFender).toBeLessThanOrEqual(0);
    expect(contact).toBeGreaterThan(0);
    expect(slack).toBeGreaterThan(0);
  });
});
