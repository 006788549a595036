// solveBem fills the database's bodies: each body's name (given, else `body 1` …), its rotation centre as DOF origin
// and its mass matrix (a copy; null without one, since mass and centre of gravity alone leave the inertia open); names
// must be distinct before the solve starts; the bodies survive the worker split (databaseData → mergeByPeriod).
import { describe, expect, it } from 'vitest';
import { solveBem, type BemBody } from '../../src/hydro/bem/solver.js';
import { databaseData, mergeByPeriod } from '../../src/hydro/databaseParts.js';
import { rigidBodyMassMatrix } from '../../src/hydro/massMatrix.js';
import { boxMesh } from '../helpers/meshes.js';
import { thrown } from '../helpers/thrown.js';

const options = { periods: [4, 6], headings: [Math.PI], irregularFrequencyRemoval: false };

function twoBoxes(): BemBody[] {
  return [
    { mesh: boxMesh(4, 2, 1, 1, [0, -3]), rotationCenter: [0, -3, 0], mass: 1025 * 8, centerOfGravity: [0, -3, -0.2] },
    { mesh: boxMesh(4, 2, 1, 1, [0, 3]), rotationCenter: [0, 3, -0.5] },
  ];
}

describe('solveBem: the bodies of the database', () => {
  it('without names: `body 1`, `body 2`; origins are the rotation centres; no mass matrix (mass and centre of gravity do not give the inertia)', () => {
    const db = solveBem(twoBoxes(), options);
    expect(db.bodies.map((b) => b.name)).toEqual(['body 1', 'body 2']);
    expect(db.bodies.map((b) => b.origin)).toEqual([[0, -3, 0], [0, 3, -0.5]]);
    expect(db.bodies.map((b) => b.massMatrix)).toEqual([null, null]);
  });

  it('names and mass matrices as given (copied), kept through databaseData and mergeByPeriod', () => {
    const massMatrix = rigidBodyMassMatrix({ mass: 1025 * 8, cog: [0, 0, -0.2], radiiOfGyration: [0.8, 1.2, 1.3] });
    const [a, b] = twoBoxes();
    const bodies = [{ ...a!, name: 'barge', massMatrix }, { ...b!, name: 'tug' }];
    const db = solveBem(bodies, options);
    expect(db.bodies.map((body) => body.name)).toEqual(['barge', 'tug']);
    expect(db.bodies[0]!.massMatrix).toEqual(massMatrix);
    expect(db.bodies[0]!.massMatrix).not.toBe(massMatrix);
    expect(db.bodies[1]!.massMatrix).toBeNull();
    const parts = [solveBem(bodies, { ...options, periods: [4] }), solveBem(bodies, { ...options, periods: [6] })].map(databaseData);
    const merged = mergeByPeriod(parts);
    expect(merged.bodies).toEqual(db.bodies);
  });

  it('a name given twice, or one that is another body\'s default, is an error before the solve', () => {
    const [a, b] = twoBoxes();
    const twice = thrown(() => solveBem([{ ...a!, name: 'box' }, { ...b!, name: 'box' }], options));
    expect(twice.code).toBe('bem.invalid-input');
    expect(twice.field).toBe('bodies[1].name');
    expect(twice.message).toBe('solveBem: bodies[1].name is "box"; give each body its own non-empty name (without one it is "body 2").');
    const clash = thrown(() => solveBem([{ ...a!, name: 'body 2' }, b!], options));
    expect(clash.field).toBe('bodies[1].name');
    expect(thrown(() => solveBem([{ ...a!, name: '' }, b!], options)).field).toBe('bodies[0].name');
  });
});
