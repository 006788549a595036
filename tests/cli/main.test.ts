// cli/main.ts in process: the body handed to solveBem is named after the mesh file, without folder or extension.
import { describe, expect, it } from 'vitest';
import { parseBemArguments } from '../../cli/args.js';
import { bodyOf } from '../../cli/main.js';
import { boxMesh } from '../helpers/meshes.js';

describe('vessel-hydro bem: the solver body', () => {
  it('is named after the mesh file without extension', () => {
    const args = parseBemArguments(['meshes/hull-A.gdf', '--periods', '4:6:1', '--headings', '0', '--out', 'case']);
    const body = bodyOf(boxMesh(4, 2, 1), args);
    expect(body.name).toBe('hull-A');
    expect(body.rotationCenter).toEqual(args.rotationCenter);
  });
});
