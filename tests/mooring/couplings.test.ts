import { describe, expect, it } from 'vitest';
import { couplingLoads, CouplingLoads } from '../../src/mooring/couplings.js';
import { Fender, Hawser } from '../../src/mooring/hawser.js';
import { spreadMooring } from '../../src/mooring/layouts.js';
import { MooringSystem } from '../../src/mooring/system.js';
import { MooringError } from '../../src/mooring/errors.js';
import { FossenModel } from '../../src/motion/fossen/model.js';
import { fenderLoadDeflection, PNEUMATIC_FENDER_CURVE, ROPE_CURVES, ropeLoadElongation } from '../../src/mooring/linkTables.js';
import { thrown } from '../helpers/thrown.js';

const diag = (values: readonly number[]): number[][] => values.map((v, i) => values.map((_, j) => (i === j ? v : 0)));

/** A free mass m [kg] (no added mass, damping or restoring; rotations held by 1e9) leaving x = 0 at surge speed v [m/s] under `forces`. */
function freeMass(m: number, v: number, forces: ConstructorParameters<typeof FossenModel>[0]['forces']): FossenModel {
  return new FossenModel({
    mass: diag([m, m, m, 1e9, 1e9, 1e9]),
    addedMass: diag([0, 0, 0, 0, 0, 0]),
    damping: diag([0, 0, 0, 0, 0, 0]),
    restoring: diag([0, 0, 0, 0, 0, 0]),
    coriolis: 'none',
    fixedStep: 0.05,
    tolerance: 1e-9,
    forces,
    initialState: { pose: [0, 0, 0, 0, 0, 0], velocity: [v, 0, 0, 0, 0, 0] },
  });
}
const spread = (radius: number) => spreadMooring({ lineCount: 4, fairleadRadius: radius, fairleadZ: -8, anchorRadius: 900, depth: 250, length: 950, ea: 1.2e9, weight: 1100, azimuthOffset: Math.PI / 4 });

/** Two bodies side by side: an FPSO at the origin and a tanker at y = 60 m; poses 12 long. */
function sideBySide(breakingLoad = Infinity) {
  const placement = [0, 0, 0, 0, 0, 0, 0, 60, 0, 0, 0, 0];
  const hawsers = [
    new Hawser({ pointA: [80, 25, 10], pointB: [70, -22, 8], loadElongation: ropeLoadElongation(ROPE_CURVES.nylon, { breakingLoad: 3e6, length: 40 }), pretension: 2e5, referencePoses: placement }),
    new Hawser({ pointA: [-80, 25, 10], pointB: [-70, -22, 8], stiffness: 8e5, pretension: 1e5, referencePoses: placement }),
  ];
  const fenders = [
    new Fender({ pointA: [30, 26, 0], pointB: [30, -26, 0], loadDeflection: fenderLoadDeflection(PNEUMATIC_FENDER_CURVE, { diameter: 3.3, ratedReaction: 2e6 }), freeLength: 8.5 }),
    new Fender({ pointA: [-30, 26, 0], pointB: [-30, -26, 0], stiffness: 1e6, freeLength: 8.2 }),
  ];
  const mooring = new MooringSystem(spread(40), { breakingLoad, names: ['NE', 'NW', 'SW', 'SE'] });
  return { placement, hawsers, fenders, mooring, couplings: couplingLoads({ bodyCount: 2, links: [...hawsers, ...fenders], mooring: [{ body: 0, system: mooring }] }) };
}

describe('CouplingLoads', () => {
  it('adds the sum of every hawser, fender and line load, and records their tensions with the stated signs', () => {
    const { placement, hawsers, fenders, mooring, couplings } = sideBySide();
    const pose = [...placement];
    pose[0] = 3; pose[5] = 0.01; pose[7] = 60 - 1.5; pose[11] = -0.02; pose[1] = -2;
    const out = new Float64Array(12).fill(1);
    couplings.addLoads(0, pose, new Float64Array(12), out);
    // Independent sum: each element on its own.
    const expected = new Array<number>(12).fill(1);
    for (const link of [...hawsers, ...fenders]) link.addLoads(pose, expected);
    const moor = mooring.loads(pose.slice(0, 6));
    for (let i = 0; i < 6; i++) expected[i]! += moor[i]!;
    for (let i = 0; i < 12; i++) expect(out[i]).toBeCloseTo(expected[i]!, 3);
    expect(Array.from(couplings.hawserTensions)).toEqual(hawsers.map((h) => h.tension));
    expect(Array.from(couplings.fenderLoads)).toEqual(fenders.map((f) => f.tension));
    expect(couplings.fenderLoads[0]).toBeLessThan(0); // 52 − 1.5 → 50.5 < 52 + 8.5: in contact
    expect(Array.from(couplings.lineTensions)).toEqual(mooring.lines.map((l) => l.fairleadTension));
    const channels = couplings.channels('sts.');
    expect(channels.map((c) => c.name)).toEqual([
      'sts.hawser 0 tension', 'sts.hawser 1 tension', 'sts.fender 0 load', 'sts.fender 1 load', 'sts.fender 0 gap', 'sts.fender 1 gap',
      'sts.NE tension', 'sts.NW tension', 'sts.SW tension', 'sts.SE tension',
      'sts.NE broken', 'sts.NW broken', 'sts.SW broken', 'sts.SE broken',
    ]);
    const values = new Float64Array(channels.length + 1);
    expect(couplings.channelCount).toBe(channels.length);
    expect(couplings.sample(values, 1)).toBe(values);
    expect(values[0]).toBe(0); // before the offset: untouched
    expect(Array.from(couplings.sample()).slice(0, 3)).toEqual(Array.from(values.subarray(1, 4)));
    values.copyWithin(0, 1);
    expect(values[0]).toBe(hawsers[0]!.tension);
    expect(values[4]).toBeCloseTo(fenders[0]!.distance - 8.5, 12);
    expect(values[4]).toBeLessThan(0);
    expect(values[6]).toBe(mooring.lines[0]!.fairleadTension);
  });

  it('names the link channels after linkNames and records only the largest line tension when asked', () => {
    const { placement, hawsers, fenders, mooring } = sideBySide();
    const named = couplingLoads({ bodyCount: 2, links: [...hawsers, ...fenders], mooring: [{ body: 0, system: mooring }], linkNames: ['bow', 'stern', 'F1', 'F2'], lineChannels: 'largest' });
    expect(named.channels().map((c) => c.name)).toEqual(['hawser bow tension', 'hawser stern tension', 'fender F1 load', 'fender F2 load', 'fender F1 gap', 'fender F2 gap', 'largest line tension']);
    expect(named.channelCount).toBe(7);
    named.update(placement);
    expect(named.sample()[6]).toBe(Math.max(...named.lineTensions));
    expect(thrown(() => couplingLoads({ bodyCount: 2, links: hawsers, linkNames: ['bow'] })).field).toBe('linkNames');
  });

  it('with both bodies rolled, pitched and yawed (one rotation per body shared by its links and lines) the loads equal each element on its own to 1e-12', () => {
    const { placement, hawsers, fenders, mooring, couplings } = sideBySide();
    const pose = [...placement];
    pose.splice(0, 6, 2, -1.5, 0.3, 0.03, -0.02, 0.05);
    pose.splice(6, 6, -1, 58.7, -0.2, -0.04, 0.015, -0.03);
    const out = new Float64Array(12);
    couplings.addLoads(0, pose, new Float64Array(12), out);
    const expected = new Float64Array(12);
    for (const link of [...hawsers, ...fenders]) link.addLoads(pose, expected);
    const tensions = [...hawsers, ...fenders].map((l) => l.tension);
    for (const line of mooring.lines) line.addLoads(pose.slice(0, 6), expected, 0);
    const scale = Math.max(...Array.from(expected, Math.abs));
    for (let i = 0; i < 12; i++) expect(Math.abs(out[i]! - expected[i]!) / scale, `load ${i}`).toBeLessThan(1e-12);
    expect([...couplings.hawserTensions, ...couplings.fenderLoads]).toEqual(tensions);
    expect(tensions.filter((t) => t !== 0).length).toBeGreaterThan(2);
  });

  it('its 12×12 stiffness equals central differences of its loads', () => {
    const { placement, couplings } = sideBySide();
    const pose = [...placement];
    pose[7] = 60 - 0.5; pose[0] = 1;
    const k = couplings.stiffness(pose);
    const f = (p: number[]) => {
      const out = new Float64Array(12);
      couplings.addLoads(0, p, p, out);
      return out;
    };
    let scale = 0;
    for (const row of k) for (const v of row) scale = Math.max(scale, Math.abs(v));
    for (let j = 0; j < 12; j++) {
      const h = j % 6 < 3 ? 1e-4 : 1e-7;
      const plus = [...pose]; plus[j]! += h;
      const minus = [...pose]; minus[j]! -= h;
      const fp = f(plus);
      const fm = f(minus);
      for (let i = 0; i < 12; i++) expect(Math.abs(k[i]![j]! + (fp[i]! - fm[i]!) / (2 * h)), `K[${i}][${j}]`).toBeLessThan(1e-4 * scale);
    }
  });

  it('its tension gradients equal central differences of the recorded tensions and fender loads', () => {
    const { placement, couplings } = sideBySide();
    const pose = [...placement];
    pose[7] = 60 - 0.6; pose[0] = 1; pose[5] = 0.004; pose[9] = 0.01;
    const rows = couplings.tensionGradients(pose);
    expect(rows).toHaveLength(4);
    const values = (p: number[]) => {
      couplings.update(p);
      return [...couplings.hawserTensions, ...couplings.fenderLoads];
    };
    for (let j = 0; j < 12; j++) {
      const h = j % 6 < 3 ? 1e-5 : 1e-8;
      const plus = [...pose]; plus[j]! += h;
      const minus = [...pose]; minus[j]! -= h;
      const vp = values(plus);
      const vm = values(minus);
      rows.forEach((row, r) => {
        const numeric = (vp[r]! - vm[r]!) / (2 * h);
        expect(Math.abs(row[j]! - numeric), `link ${r}, dof ${j}`).toBeLessThan(1e-5 * Math.max(...row.map(Math.abs)) + 1e-3);
      });
    }
    expect(rows[0]!.some((v) => v !== 0) && rows[2]!.some((v) => v !== 0)).toBe(true);
  });

  it('a mooring line breaks above its breaking load, is flagged and carries nothing afterwards; repair restores it', () => {
    const intact = new MooringSystem(spread(40));
    intact.loads([0, 0, 0, 0, 0, 0]);
    const atRest = intact.lines[0]!.fairleadTension;
    const { placement, couplings } = sideBySide(1.5 * atRest);
    couplings.update(placement);
    expect(Array.from(couplings.lineBroken)).toEqual([0, 0, 0, 0]);
    const far = [...placement];
    far[0] = -40; far[1] = -40;
    couplings.update(far);
    expect(Array.from(couplings.lineBroken)).toEqual([1, 0, 0, 0]);
    expect(couplings.lineTensions[0]).toBe(0);
    const out = new Float64Array(12);
    couplings.addLoads(0, placement, placement, out);
    // The remaining three lines at rest pull the body towards NE's opposite side: net force away from NE (−x −y).
    expect(out[0]).toBeLessThan(-0.1 * atRest);
    expect(out[1]).toBeLessThan(-0.1 * atRest);
    expect(couplings.lineBroken[0]).toBe(1);
    couplings.repair();
    couplings.update(placement);
    expect(couplings.lineTensions[0]).toBeCloseTo(atRest, 3);
  });

  it('rejects links and moorings on bodies that do not exist', () => {
    const hawser = new Hawser({ bodyA: 0, bodyB: 2, pointA: [0, 0, 0], pointB: [0, 0, 0], stiffness: 1, freeLength: 1 });
    const error = thrown(() => new CouplingLoads({ bodyCount: 2, links: [hawser] }), MooringError);
    expect([error.code, error.field]).toEqual(['mooring.invalid-input', 'links[0]']);
    const moor = thrown(() => couplingLoads({ bodyCount: 1, mooring: [{ body: 1, system: new MooringSystem(spread(40)) }] }), MooringError);
    expect(moor.field).toBe('mooring[0].body');
  });
});

describe('nonlinear couplings in a time-domain run (FossenModel, one body in surge)', () => {
  it('a slack hawser re-tensions with the snap load v√(k m) of a mass on a one-sided spring', () => {
    // A mass m leaves at speed v with its tension-only hawser (to a bollard 10 m behind) 0.5 m slack; once taut
    // the spring k stops it: ½ m v² = ½ k δ², so the peak tension is k δ = v √(k m). No damping, no restoring.
    const m = 2e6;
    const k = 5e5;
    const v = 0.8;
    const hawser = new Hawser({ bodyA: -1, bodyB: 0, pointA: [-10, 0, 0], pointB: [0, 0, 0], stiffness: k, freeLength: 10.5 });
    const couplings = couplingLoads({ bodyCount: 1, links: [hawser] });
    let minTension = Infinity;
    const model = freeMass(m, v, (t, pose, velocity, out) => {
      couplings.addLoads(t, pose, velocity, out);
      minTension = Math.min(minTension, couplings.hawserTensions[0]!);
    });
    let peak = 0;
    let slackAgain = false;
    const period = 2 * Math.PI * Math.sqrt(m / k);
    for (let t = 0; t < 0.5 / v + period; t += 0.01) {
      model.advance(0.01);
      couplings.update(model.pose);
      peak = Math.max(peak, couplings.hawserTensions[0]!);
      if (peak > 0 && couplings.hawserTensions[0] === 0) slackAgain = true;
    }
    const expected = v * Math.sqrt(k * m);
    expect(Math.abs(peak / expected - 1)).toBeLessThan(1e-3);
    expect(slackAgain).toBe(true);
    expect(model.velocity[0]).toBeCloseTo(-v, 3); // elastic rebound: leaves at −v
    expect(minTension).toBeGreaterThanOrEqual(0);
  });

  it('a slack nylon hawser (table law) snaps to T(δ) with ∫₀^δ T de = ½ m v² (energy balance on the table)', () => {
    const m = 3e6;
    const v = 1.2;
    const table = ropeLoadElongation(ROPE_CURVES.nylon, { breakingLoad: 4e6, length: 60 });
    // Independent: the stretch δ where the area under the piecewise-linear table equals the kinetic energy.
    const energy = 0.5 * m * v * v;
    let area = 0;
    let peak = NaN;
    for (let i = 0; i + 1 < table.elongation.length && Number.isNaN(peak); i++) {
      const e0 = table.elongation[i]!, e1 = table.elongation[i + 1]!;
      const t0 = table.tension[i]!, t1 = table.tension[i + 1]!;
      const k = (t1 - t0) / (e1 - e0);
      const segment = 0.5 * (t0 + t1) * (e1 - e0);
      if (area + segment >= energy) {
        // Solve area + t0 x + ½ k x² = energy for x in the segment.
        const x = (-t0 + Math.sqrt(t0 * t0 + 2 * k * (energy - area))) / k;
        peak = t0 + k * x;
      }
      area += segment;
    }
    expect(peak).toBeGreaterThan(table.tension[2]!);
    const hawser = new Hawser({ bodyA: -1, bodyB: 0, pointA: [-60, 0, 0], pointB: [0, 0, 0], loadElongation: table, freeLength: 61 });
    const couplings = couplingLoads({ bodyCount: 1, links: [hawser] });
    const model = freeMass(m, v, couplings.addLoads);
    let maxTension = 0;
    for (let step = 0; step < 4000; step++) {
      model.advance(0.01);
      couplings.update(model.pose);
      maxTension = Math.max(maxTension, couplings.hawserTensions[0]!);
    }
    expect(Math.abs(maxTension / peak - 1)).toBeLessThan(2e-3);
  });

  it('hawser tension ≥ 0 and fender load ≤ 0 at every step and every right-hand-side evaluation of a forced run', () => {
    // A body between a quay fender (nonlinear table) and a pretensioned nylon hawser to a bollard, pushed by a
    // harmonic sway force large enough to open the fender and slacken the hawser in turn.
    const hawser = new Hawser({ bodyA: -1, bodyB: 0, pointA: [0, 40, 0], pointB: [0, 10, 0], loadElongation: ropeLoadElongation(ROPE_CURVES.nylon, { breakingLoad: 2e6, length: 30 }), pretension: 1e5 });
    const fender = new Fender({ bodyA: -1, bodyB: 0, pointA: [0, -14, 0], pointB: [0, -10, 0], loadDeflection: fenderLoadDeflection(PNEUMATIC_FENDER_CURVE, { diameter: 2.5, ratedReaction: 1e6 }), freeLength: 4.5 });
    const couplings = couplingLoads({ bodyCount: 1, links: [hawser, fender] });
    let worstHawser = Infinity;
    let worstFender = -Infinity;
    let sawSlack = false;
    let sawContact = false;
    const model = new FossenModel({
      mass: diag([5e6, 5e6, 5e6, 1e10, 1e10, 1e10]),
      addedMass: diag([0, 2e6, 0, 0, 0, 0]),
      damping: diag([1e5, 1e5, 1e5, 1e8, 1e8, 1e8]),
      restoring: diag([0, 0, 1e7, 1e9, 1e9, 0]),
      coriolis: 'none',
      forces: (t, pose, velocity, out) => {
        couplings.addLoads(t, pose, velocity, out);
        out[1] = out[1]! + 6e5 * Math.sin(0.3 * t);
        worstHawser = Math.min(worstHawser, couplings.hawserTensions[0]!);
        worstFender = Math.max(worstFender, couplings.fenderLoads[0]!);
      },
    });
    for (let step = 0; step < 3000; step++) {
      model.advance(0.1);
      couplings.update(model.pose);
      expect(couplings.hawserTensions[0]).toBeGreaterThanOrEqual(0);
      expect(couplings.fenderLoads[0]).toBeLessThanOrEqual(0);
      if (couplings.hawserTensions[0] === 0) sawSlack = true;
      if (couplings.fenderLoads[0]! < 0) sawContact = true;
    }
    expect(worstHawser).toBeGreaterThanOrEqual(0);
    expect(worstFender).toBeLessThanOrEqual(0);
    expect(sawSlack && sawContact).toBe(true);
  });
});
