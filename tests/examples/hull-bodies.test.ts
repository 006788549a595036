/**
 * The bodies of the hull-to-motions page (examples/hullToMotions/bodies.ts): the restoring the page puts into a
 * solved database for the current mass properties equals the solver's own for those properties (so a mass change
 * needs no new solve); a placed body's mesh, rotation centre and centre of gravity move with its position; the
 * 12×12 system matrices are block-diagonal; a 6×6 matrix typed as text is read or refused with its row.
 */
import { describe, expect, it } from 'vitest';
import { solveBem, VesselHydroError } from '../../src/index.js';
import { assumedMassInput, cogEarth, massMatrixOf, parseMatrix, placeBody, systemMatrices, uniqueName, withMassProperties } from '../../examples/hullToMotions/bodies.js';
import { boxMesh } from '../helpers/meshes.js';
import { thrown } from '../helpers/thrown.js';

const box = boxMesh(8, 4, 2, 1);

describe('hull-to-motions bodies', () => {
  it('withMassProperties: the restoring of new mass properties equals solveBem\'s for them (no new solve needed)', () => {
    const small = boxMesh(4, 2, 1, 1); // 20 panels: two solves of one period
    const body = placeBody({ name: 'box', localMesh: small, defaults: assumedMassInput(small), assumed: 'assumed' });
    const options = { periods: [6], headings: [Math.PI] };
    const solved = solveBem([{ name: 'box', mesh: body.mesh, rotationCenter: body.rotationCenter }], options);
    body.mass = { mass: 1.05 * body.defaults.mass, cog: [0.3, -0.1, -0.3], radii: [0.7, 1, 1] };
    const direct = solveBem([{ name: 'box', mesh: body.mesh, rotationCenter: body.rotationCenter, mass: body.mass.mass, centerOfGravity: cogEarth(body) }], options);
    const replaced = withMassProperties(solved, [body]);
    for (let i = 0; i < 6; i++) for (let j = 0; j < 6; j++) expect(replaced.restoring[i]![j]).toBeCloseTo(direct.restoring[i]![j]!, 6);
    expect(replaced.restoring[4]![4]).not.toBeCloseTo(solved.restoring[4]![4]!, 0);
    // Same coefficients, the body's mass matrix attached.
    expect(replaced.addedMassEntry(0, 2, 2)).toBe(solved.addedMassEntry(0, 2, 2));
    expect(replaced.bodies[0]!.massMatrix).toEqual(massMatrixOf(body));
  });

  it('a placed body moves its mesh, rotation centre and centre of gravity; the system matrices are block-diagonal', () => {
    const a = placeBody({ name: 'a', localMesh: box, defaults: assumedMassInput(box), assumed: null });
    const b = placeBody({ name: 'b', localMesh: box, offset: [3, 10], defaults: assumedMassInput(box), assumed: null });
    expect(b.rotationCenter[0]).toBeCloseTo(a.rotationCenter[0] + 3, 12);
    expect(b.rotationCenter[1]).toBeCloseTo(a.rotationCenter[1] + 10, 12);
    expect(cogEarth(b)).toEqual([b.mass.cog[0] + 3, b.mass.cog[1] + 10, b.mass.cog[2]]);
    expect(b.mesh.vertices[1]! - box.vertices[1]!).toBeCloseTo(10, 12);
    b.external.stiffness[3]![3] = 7e6;
    const m = systemMatrices([a, b]);
    expect(m.mass).toHaveLength(12);
    expect(m.mass[6 + 3]![6 + 3]).toBeCloseTo(massMatrixOf(b)[3]![3]!, 6);
    expect(m.mass[0]![6]).toBe(0);
    expect(m.stiffness[9]![9]).toBe(7e6);
    expect(m.stiffness[3]![3]).toBe(0);
    expect(uniqueName('spar', ['spar', 'spar 2'])).toBe('spar 3');
  });

  it('parseMatrix reads six rows of six numbers and names the row it cannot read', () => {
    const text = ['1 0 0 0 0 0', '0,2,0,0,0,0', '0 0 3 0 0 0', '0 0 0 4e9 0 0', '0 0 0 0 5 0', '0 0 0 0 0 6', ''].join('\n');
    expect(parseMatrix(text, 'stiffness').map((row, i) => row[i])).toEqual([1, 2, 3, 4e9, 5, 6]);
    expect(parseMatrix('  \n', 'stiffness').flat().every((v) => v === 0)).toBe(true);
    const e = thrown(() => parseMatrix(text.replace('0 0 3 0 0 0', '0 0 3 x 0 0'), 'external stiffness'), VesselHydroError);
    expect([e.code, e.line, e.message]).toEqual(['page.invalid-matrix', 3, 'external stiffness, row 3: "0 0 3 x 0 0" is not six numbers.']);
    expect(thrown(() => parseMatrix('1 2 3 4 5 6', 'damping'), VesselHydroError).message).toBe('damping: 1 rows; give six rows of six numbers (SI units).');
  });
});
