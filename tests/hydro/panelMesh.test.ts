import { describe, expect, it } from 'vitest';
import { createPanelMesh, HydroDatabase, VesselHydroError } from '../../src/index.js';
import { thrown } from '../helpers/thrown.js';

describe('createPanelMesh', () => {
  it('gives area, outward normal and centroid of a quadrilateral and of a triangle', () => {
    // Square 2 m × 1 m in the plane z = −1, counter-clockwise seen from below: normal −z.
    const vertices = new Float64Array([0, 0, -1, 0, 1, -1, 2, 1, -1, 2, 0, -1]);
    const mesh = createPanelMesh(vertices, new Uint32Array([0, 1, 2, 3, 0, 1, 2, 2]));
    expect(mesh.panelCount).toBe(2);
    expect(mesh.areas[0]).toBeCloseTo(2, 12);
    expect(Array.from(mesh.normals.subarray(0, 3))).toEqual([0, 0, -1]);
    expect(Array.from(mesh.centroids.subarray(0, 3)).map((x) => +x.toFixed(12))).toEqual([1, 0.5, -1]);
    // Triangle (0,0), (0,1), (2,1): area 1, centroid (2/3, 2/3).
    expect(mesh.areas[1]).toBeCloseTo(1, 12);
    expect(mesh.centroids[3]).toBeCloseTo(2 / 3, 12);
    expect(mesh.centroids[4]).toBeCloseTo(2 / 3, 12);
  });
  it('rejects an index out of range', () => {
    const error = thrown(() => createPanelMesh(new Float64Array(9), new Uint32Array([0, 1, 2, 3]), 'bad.gdf'));
    expect(error.code).toBe('mesh.invalid');
    expect(error.message).toBe('panel mesh bad.gdf: panel 1 refers to vertex 4 of 3.');
  });
});

describe('HydroDatabase mean drift', () => {
  const one = (n: number) => new Float64Array(n);
  const database = (drift: Float64Array | null, method: 'pressure' | 'far-field' = 'pressure') =>
    new HydroDatabase({
      periods: new Float64Array([5, 10]),
      headings: new Float64Array([0]),
      dofCount: 12,
      addedMass: [one(144), one(144)],
      damping: [one(144), one(144)],
      excitation: one(2 * 2 * 12),
      restoring: one(144),
      meanDrift: drift && { values: drift, method },
      bodies: [{ origin: [0, 10, 0] }, { origin: [50, -20, 0] }],
    });
  it('sums surge and sway over the bodies and takes the yaw moment about the earth origin', () => {
    const values = new Float64Array(2 * 12);
    // period 1: body 0 F = (1, 2), Mz 3; body 1 F = (4, 5), Mz 6.
    values.set([1, 2, 0, 0, 0, 3, 4, 5, 0, 0, 0, 6], 12);
    const db = database(values);
    expect(db.hasMeanDrift).toBe(true);
    expect(db.meanDrift(1, 0)).toEqual({ surge: 5, sway: 7, yaw: 3 + (0 * 2 - 10 * 1) + 6 + (50 * 5 - -20 * 4) });
    expect(Array.from(db.meanDriftLoads(1, 0)).slice(6, 8)).toEqual([4, 5]);
  });
  it('takes a far-field system load as it is: its yaw moment is already about the earth origin', () => {
    const values = new Float64Array(2 * 12);
    values.set([1, 2, 0, 0, 0, 3, 4, 5, 0, 0, 0, 6], 12);
    expect(database(values, 'far-field').meanDrift(1, 0)).toEqual({ surge: 5, sway: 7, yaw: 9 });
  });
  it('says so when there is none', () => {
    const error = thrown(() => database(null).meanDrift(0, 0), VesselHydroError);
    expect(error.code).toBe('hydro.no-mean-drift');
  });
});
