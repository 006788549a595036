/**
 * solveBem on unusual input says so (issue 24): a shallow body's lid stays above its keel (or is dropped with a
 * warning), a body given twice is an overlap, a keel at the seabed is a warning, negative diagonal damping is always
 * a warning naming body, DOF and period, non-finite coefficients are an error, and inputs out of their documented
 * bounds are rejected.
 */
import { describe, expect, it } from 'vitest';
import { meshBodiesOverlap, solveBem, VesselHydroError, waterplaneLid, type HydroWarning } from '../../src/index.js';
import { checkPeriod, dampingScales, NEGATIVE_DAMPING_TOLERANCE } from '../../src/hydro/bem/diagnostics.js';
import { BEM_COORDINATE_LIMIT } from '../../src/hydro/bem/validate.js';
import { boxMesh } from '../helpers/meshes.js';
import { thrown } from '../helpers/thrown.js';

const options = { periods: [4], headings: [] as number[] };

function collect(): { warnings: HydroWarning[]; onWarning: (w: HydroWarning) => void } {
  const warnings: HydroWarning[] = [];
  return { warnings, onWarning: (w) => warnings.push(w) };
}

describe('solveBem: the interior lid of a shallow body', () => {
  // 2 mm draft, 0.5 m panels: 1 % of a panel (5 mm) would put the lid below the keel
  const flat = boxMesh(4, 4, 0.002, 2);
  const bodies = [{ mesh: flat, rotationCenter: [0, 0, 0] }];
  const noLid = solveBem(bodies, { ...options, irregularFrequencyRemoval: false });

  it('the default lid lies between the free surface and the keel: A33 and B33 within 2 % of the no-lid answer, B33 > 0, no warning', () => {
    const { warnings, onWarning } = collect();
    const db = solveBem(bodies, { ...options, onWarning });
    expect(warnings.filter((w) => w.code === 'bem.lid-dropped' || w.code === 'bem.negative-damping')).toEqual([]);
    expect(db.damping(0)[2]![2]).toBeGreaterThan(0);
    expect(Math.abs(db.addedMass(0)[2]![2]! / noLid.addedMass(0)[2]![2]! - 1)).toBeLessThan(0.02);
    expect(Math.abs(db.damping(0)[2]![2]! / noLid.damping(0)[2]![2]! - 1)).toBeLessThan(0.02);
  });

  it('a lid given on z = 0 is lowered by 10 % of the draft, not 1 % of its panels (3.5 mm, below the keel): the same answer as that lid at z = −0.2 mm', () => {
    const { warnings, onWarning } = collect();
    const given = solveBem([{ ...bodies[0]!, lid: waterplaneLid(flat, { panelSize: 0.5 }) }], { ...options, onWarning });
    expect(warnings.filter((w) => w.code === 'bem.lid-dropped')).toEqual([]);
    const lowered = solveBem([{ ...bodies[0]!, lid: waterplaneLid(flat, { panelSize: 0.5, z: -0.0002 }) }], options);
    expect(given.addedMass(0)[2]![2]! / lowered.addedMass(0)[2]![2]!).toBeCloseTo(1, 6);
    expect(given.damping(0)[2]![2]! / lowered.damping(0)[2]![2]!).toBeCloseTo(1, 6);
    expect(given.damping(0)[2]![2]!).toBeGreaterThan(0);
  });

  it('a lid below the keel is dropped with bem.lid-dropped, and the body solves as without a lid', () => {
    const lid = waterplaneLid(flat, { panelSize: 0.5, z: -0.005 });
    const { warnings, onWarning } = collect();
    const db = solveBem([{ ...bodies[0]!, lid, name: 'raft' }], { ...options, onWarning });
    const dropped = warnings.filter((w) => w.code === 'bem.lid-dropped');
    expect(dropped).toHaveLength(1);
    expect(dropped[0]!.message).toMatch(/raft: 64 of the 64 panels of its interior lid .*100 % of its area.*solved without a lid/);
    expect(db.addedMass(0)).toEqual(noLid.addedMass(0));
    expect(db.damping(0)).toEqual(noLid.damping(0));
  });
});

describe('solveBem: a lid reaching beyond its body', () => {
  it('the lid cells outside the waterline are removed with bem.lid-dropped; the rest solve as the lid of the body alone', () => {
    const box = boxMesh(4, 4, 1, 2);
    const { warnings, onWarning } = collect();
    const wide = solveBem([{ mesh: box, rotationCenter: [0, 0, 0], lid: waterplaneLid(boxMesh(8, 4, 1, 2), { panelSize: 0.5 }) }], { ...options, onWarning });
    const dropped = warnings.filter((w) => w.code === 'bem.lid-dropped');
    expect(dropped).toHaveLength(1);
    expect(dropped[0]!.message).toMatch(/body 1: 64 of the 128 panels .* 50\.0 % of its area.*solved with the other 64/);
    const own = solveBem([{ mesh: box, rotationCenter: [0, 0, 0], lid: waterplaneLid(box, { panelSize: 0.5 }) }], options);
    for (const i of [0, 2, 4]) {
      expect(wide.addedMass(0)[i]![i]! / own.addedMass(0)[i]![i]!).toBeCloseTo(1, 9);
      expect(wide.damping(0)[i]![i]! / own.damping(0)[i]![i]!).toBeCloseTo(1, 9);
    }
  });
});

describe('solveBem: bodies that coincide, a keel at the seabed', () => {
  it('the same box twice overlaps (meshBodiesOverlap) and solveBem refuses it; boxes sharing a face do not', () => {
    const box = boxMesh(4, 2, 1, 1);
    expect(meshBodiesOverlap(box, box)).toBe(true);
    const error = thrown(() => solveBem([{ mesh: box, rotationCenter: [0, 0, 0] }, { mesh: box, rotationCenter: [0, 0, 0] }], options), VesselHydroError);
    expect(error.code).toBe('bem.overlapping-bodies');
    expect(meshBodiesOverlap(boxMesh(4, 2, 1, 1, [0, -1]), boxMesh(4, 2, 1, 1, [0, 1]))).toBe(false);
  });

  it('a keel 1 mm above the seabed under 0.5 m panels warns bem.seabed-clearance naming the panel; 1 m of clearance does not', () => {
    const mesh = boxMesh(4, 4, 1, 2);
    const near = collect();
    solveBem([{ mesh, rotationCenter: [0, 0, 0], name: 'barge' }], { ...options, depth: 1.001, onWarning: near.onWarning });
    const clearance = near.warnings.filter((w) => w.code === 'bem.seabed-clearance');
    expect(clearance).toHaveLength(1);
    expect(clearance[0]!.message).toMatch(/barge: panel \d+ is 0\.001\d* m above the seabed/);
    const far = collect();
    solveBem([{ mesh, rotationCenter: [0, 0, 0] }], { ...options, depth: 2, onWarning: far.onWarning });
    expect(far.warnings.filter((w) => w.code === 'bem.seabed-clearance')).toEqual([]);
  });
});

describe('solveBem: its own answers checked', () => {
  const meshes = [boxMesh(4, 2, 1, 1)];
  const scales = dampingScales(meshes, 1025);
  const zeros = (): Float64Array => new Float64Array(36);

  it('negative diagonal damping beyond the tolerance is one bem.negative-damping warning naming body, DOF and period; round-off is not', () => {
    const b = zeros();
    b[2 * 6 + 2] = -5;
    b[3 * 6 + 3] = -1e-3 * NEGATIVE_DAMPING_TOLERANCE * scales[3]!; // below the tolerance: noise
    const { warnings, onWarning } = collect();
    checkPeriod(0.58, zeros(), b, new Float64Array(4), scales, ['cylinder'], onWarning);
    expect(warnings).toHaveLength(1);
    expect(warnings[0]!.code).toBe('bem.negative-damping');
    expect(warnings[0]!.message).toMatch(/at period 0\.58 s: cylinder heave B33 = -5\.00/);
    expect(warnings[0]!.message).not.toMatch(/roll/);
  });

  it('a non-finite coefficient is the error bem.non-finite naming the period', () => {
    for (const at of ['a', 'b', 'x'] as const) {
      const a = zeros(), b = zeros(), x = new Float64Array(4);
      ({ a, b, x })[at][1] = at === 'x' ? Number.NaN : Infinity;
      const error = thrown(() => checkPeriod(7, a, b, x, scales, ['body 1'], () => undefined), VesselHydroError);
      expect(error.code).toBe('bem.non-finite');
      expect(error.message).toMatch(/at period 7 s/);
    }
  });

  it('a rotation centre, centre of gravity or vertex beyond ±1e6 m, a mass, rho or g not finite and positive: bem.invalid-input naming the field', () => {
    const mesh = boxMesh(4, 2, 1, 1);
    const far = Float64Array.from(mesh.vertices);
    far[0] = 2 * BEM_COORDINATE_LIMIT;
    const cases: [Parameters<typeof solveBem>, string][] = [
      [[[{ mesh, rotationCenter: [1e300, 0, 0] }], options], 'bodies[0].rotationCenter'],
      [[[{ mesh, rotationCenter: [0, 0, 0], centerOfGravity: [0, 0, Infinity] }], options], 'bodies[0].centerOfGravity'],
      [[[{ mesh, rotationCenter: [0, 0, 0], mass: -1 }], options], 'bodies[0].mass'],
      [[[{ mesh, rotationCenter: [0, 0, 0], massMatrix: [[1]] }], options], 'bodies[0].massMatrix'],
      [[[{ mesh: { ...mesh, vertices: far }, rotationCenter: [0, 0, 0] }], options], 'bodies[0].mesh'],
      [[[{ mesh, rotationCenter: [0, 0, 0] }], { ...options, rho: Number.NaN }], 'rho'],
      [[[{ mesh, rotationCenter: [0, 0, 0] }], { ...options, g: 0 }], 'g'],
    ];
    for (const [args, field] of cases) {
      const error = thrown(() => solveBem(...args), VesselHydroError);
      expect(error.code).toBe('bem.invalid-input');
      expect(error.field).toBe(field);
    }
  });
});
