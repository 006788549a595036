// Hostile and unusual input to solveBem (issue 24): seeded mutations of its options and body fields on a tiny box
// (8 panels). Every outcome is either a database whose every coefficient is finite, or the library's typed error
// with a code (`bem.*`, or `mesh.*` from the hydrostatics of a hand-made inconsistent PanelMesh); never a TypeError,
// RangeError or NaN. Most mutations are rejected before the
// solve (instant); the few that solve (extreme but valid values) are bounded by the tiny mesh.
import { describe, expect, it } from 'vitest';
import { createPanelMesh, solveBem, VesselHydroError, type BemBody, type BemOptions } from '../../src/index.js';
import { seeded } from '../helpers/fuzz.js';
import { boxMesh } from '../helpers/meshes.js';

/** Deterministic pseudo-random integers in [0, n) (mulberry32: all bits mixed, so small n are fair), so the test is reproducible. */
const random = seeded;

const mesh = boxMesh(2, 1, 0.5, 1);
const far = Float64Array.from(mesh.vertices);
far[3] = 1e300;
const lifted = Float64Array.from(mesh.vertices).map((c, k) => (k % 3 === 2 ? c + 0.6 : c));
const bad = [Number.NaN, Infinity, -Infinity, 0, -1, 1e-300, 1e300, -0];

/** One mutation of the body or the options; `pick` draws the field and the value. */
function mutate(body: Record<string, unknown>, options: Record<string, unknown>, pick: (n: number) => number): void {
  const any = <T>(values: readonly T[]): T => values[pick(values.length)]!;
  switch (pick(12)) {
    case 0: options.periods = any([[], [any(bad)], [3, 3], [any(bad), 3], [1e-3], [1e6], 'x', null]); break;
    case 1: options.headings = any([[any(bad)], [Number.NaN], null, [0, 0], [1e300]]); break;
    case 2: options.depth = any([...bad, 0.3, 0.5, 0.500001, 1e4, 1e300]); break;
    case 3: options.rho = any(bad); break;
    case 4: options.g = any(bad); break;
    case 5: body.rotationCenter = any([[1e300, 0, 0], [0, Number.NaN, 0], [0, 0], [2e6, 0, 0], null, [0, 0, 1e6]]); break;
    case 6: body.mass = any(bad); break;
    case 7: body.centerOfGravity = any([[Infinity, 0, 0], [0, 0], [0, 0, -1e300], [0, 0, -0.2]]); break;
    case 8: body.massMatrix = any([[[1]], [[Number.NaN, 0, 0, 0, 0, 0]], Array.from({ length: 6 }, (_, i) => Array.from({ length: 6 }, (_, j) => (i === j ? any(bad) : 0)))]); break;
    case 9: body.mesh = any([createPanelMesh(far, mesh.panels, 'far'), createPanelMesh(lifted, mesh.panels, 'lifted'), null, { ...mesh, panelCount: -1 }, { ...mesh, vertices: lifted }]); break;
    case 10: options.meanDrift = any([true, 1]); break;
    default: body.name = any(['', 7, 'body 1']);
  }
}

function check(body: Record<string, unknown>, options: Record<string, unknown>): 'solved' | 'rejected' {
  try {
    const db = solveBem([body as unknown as BemBody], options as unknown as BemOptions);
    for (let ip = 0; ip < db.periods.length; ip++) {
      for (const m of [db.addedMass(ip), db.damping(ip)]) for (const row of m) for (const v of row) expect(Number.isFinite(v)).toBe(true);
      for (let ih = 0; ih < db.headings.length; ih++) {
        for (const x of db.excitation(ip, ih)) expect(Number.isFinite(x.re) && Number.isFinite(x.im)).toBe(true);
      }
    }
    for (const row of db.restoring) for (const v of row) expect(Number.isFinite(v)).toBe(true);
    return 'solved';
  } catch (error) {
    expect(error).toBeInstanceOf(VesselHydroError);
    const e = error as VesselHydroError;
    expect(e.code).toMatch(/^(bem|linear|mesh)\./);
    return 'rejected';
  }
}

describe('solveBem on mutated options and bodies', () => {
  it('100 seeded mutations (1–3 fields each): a finite database or a typed bem.*/mesh.* error', () => {
    const pick = random(24);
    const counts = { solved: 0, rejected: 0 };
    for (let k = 0; k < 100; k++) {
      const body: Record<string, unknown> = { mesh, rotationCenter: [0, 0, 0] };
      const options: Record<string, unknown> = { periods: [3], headings: [0] };
      for (let m = 1 + pick(3); m > 0; m--) mutate(body, options, pick);
      counts[check(body, options)]++;
    }
    expect(counts.rejected).toBeGreaterThan(70);
    expect(counts.solved).toBeGreaterThan(0);
  });
});
