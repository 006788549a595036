// Arguments of `vessel-hydro bem`: ranges and lists as documented in the usage text, and every bad argument a
// clear error naming the option.
import { describe, it, expect } from 'vitest';
import { VesselHydroError } from '../../src/index.js';
import { parseBemArguments, parseMatrixText, parseNumberList, splitInterleaved } from '../../cli/args.js';
import { thrown } from '../helpers/thrown.js';

const base = ['hull.gdf', '--periods', '4:30:1', '--headings', '0:360:15', '--out', 'case'];

describe('vessel-hydro bem arguments', () => {
  it('ranges include the stop value on the grid; lists are sorted without duplicates', () => {
    expect(parseNumberList('4:30:1', 'periods')).toEqual(Array.from({ length: 27 }, (_, i) => 4 + i));
    expect(parseNumberList('0:360:15', 'headings')).toHaveLength(25);
    expect(parseNumberList('0:1:0.1', 'x')).toHaveLength(11); // 0.1 steps reach 1 despite rounding
    expect(parseNumberList('0:1:0.3', 'x')).toEqual([0, 0.3, 0.6, 0.8999999999999999]);
    expect(parseNumberList('8, 5,5,12', 'periods')).toEqual([5, 8, 12]);
  });

  it('reads the documented command line with its defaults', () => {
    const a = parseBemArguments(base);
    expect(a.bodies.map((b) => b.mesh)).toEqual(['hull.gdf']);
    expect(a.periods).toHaveLength(27);
    expect(a.headingsDeg[24]).toBe(360);
    expect(a.out).toBe('case');
    expect(a.depth).toBe(Infinity);
    expect(a.threads).toBeUndefined();
    expect(a.bodies[0]!.rotationCenter).toEqual([0, 0, 0]);
    expect(a.limits).toBe(true);
    expect(a.rho).toBe(1025);
    expect(a.g).toBe(9.81);
    expect(a.lid).toBe(true);
    expect(a.drift).toBe(false);
    const b = parseBemArguments([...base, '--depth=50', '--threads', '3', '--mass', '1e6', '--cg', '0,0,-1.5', '--gyration', '4,12,12', '--drift', '--no-lid', '--no-limits', '--name', 'x', '--external-stiffness', 'k.txt', '--external-damping', 'b.txt']);
    const body = b.bodies[0]!;
    expect([b.depth, b.threads, body.mass, body.cg, body.gyration, b.drift, b.lid, b.limits, b.name, b.externalStiffnessFile, b.externalDampingFile]).toEqual([50, 3, 1e6, [0, 0, -1.5], [4, 12, 12], true, false, false, 'x', 'k.txt', 'b.txt']);
  });

  it('bad arguments are errors naming the option', () => {
    const cases: [string[], string][] = [
      [['--periods', '4:30:1', '--headings', '0', '--out', 'o'], 'mesh'],
      [['a.gdf', '--headings', '0', '--out', 'o'], 'periods'],
      [['a.gdf', '--periods', '0:10:1', '--headings', '0', '--out', 'o'], 'periods'],
      [['a.gdf', '--periods', '-3,4', '--headings', '0', '--out', 'o'], 'periods'],
      [['a.gdf', '--periods', '4:3:1', '--headings', '0', '--out', 'o'], 'periods'],
      [['a.gdf', '--periods', '4:10:0', '--headings', '0', '--out', 'o'], 'periods'],
      [['a.gdf', '--periods', '4:x:1', '--headings', '0', '--out', 'o'], 'periods'],
      [['a.gdf', '--periods', '', '--headings', '0', '--out', 'o'], 'periods'],
      [['a.gdf', '--periods', '4', '--headings', '0'], 'out'],
      [[...base, '--threads', '0'], 'threads'],
      [[...base, '--threads', '1.5'], 'threads'],
      [[...base, '--depth', '-5'], 'depth'],
      [[...base, '--mass', '1e6'], 'cg'],
      [[...base, '--cg', '1,2'], 'cg'],
      [[...base, '--mass', '1e6', '--cg', '0,0,0', '--drift'], 'drift'],
      [[...base, '--frobnicate'], 'frobnicate'],
      [[...base, '--out'], 'out'],
      [[...base, '--drift=yes'], 'drift'],
      [[...base, '--depth', '5', '--depth', '6'], 'depth'],
      [[...base, '--mass-matrix', 'm.txt', '--gyration', '1,1,1'], 'gyration'],
      [[...base, '--gyration', '1,1,1'], 'gyration'],
      [['a.gdf', 'b.gdf', '--periods', '4', '--headings', '0', '--out', 'o', '--mass', '1e6', '--cg', '0,0,0'], 'mass'],
      [['a.gdf', 'b.gdf', '--periods', '4', '--headings', '0', '--out', 'o', '--mass', '1', '--mass', '2', '--cg', '0,0,0', '--cg', '5,0'], 'cg[1]'],
      [['a.gdf', 'b.gdf', '--periods', '4', '--headings', '0', '--out', 'o', '--mass', '1', '--mass', '2', '--cg', '0,0,0', '--cg', '9,0,0', '--gyration', '1,1,1', '--gyration', '-', '--drift'], 'drift'],
    ];
    for (const [argv, field] of cases) {
      const e = thrown(() => parseBemArguments(argv), VesselHydroError);
      expect(e.code, argv.join(' ')).toBe('cli.bad-argument');
      expect(e.field, argv.join(' ')).toBe(field);
      expect(e.message).toMatch(/^vessel-hydro bem: /);
    }
  });

  it('several meshes are several bodies, per-body options once per mesh in mesh order', () => {
    const a = parseBemArguments(['a.gdf', 'b.dat', '--periods', '4', '--headings', '0', '--out', 'o', '--mass', '1e6', '--cg', '0,0,-1', '--mass', '2e6', '--cg', '50,0,-1', '--rotation-center', '0,0,0', '--rotation-center', '50,0,0', '--gyration', '1,2,3', '--gyration', '-', '--mass-matrix', '-', '--mass-matrix', 'm.txt']);
    expect(a.bodies).toEqual([
      { mesh: 'a.gdf', rotationCenter: [0, 0, 0], mass: 1e6, cg: [0, 0, -1], gyration: [1, 2, 3], massMatrixFile: undefined },
      { mesh: 'b.dat', rotationCenter: [50, 0, 0], mass: 2e6, cg: [50, 0, -1], gyration: undefined, massMatrixFile: 'm.txt' },
    ]);
  });

  it('reads matrix files of n rows of n numbers, and names the file and line of a bad one', () => {
    expect(parseMatrixText('# K\n1 2\n3,4 # row 2\n\n', 'k.txt', 2)).toEqual([[1, 2], [3, 4]]);
    expect(parseMatrixText('1D3 0\n0 -2.5e-1\n', 'k.txt', 2)).toEqual([[1000, 0], [0, -0.25]]);
    for (const [text, line, message] of [['1 2\n3\n', 2, 'needs 2 numbers, found 1'], ['1 2\nx 4\n', 2, '"x" is not a finite number'], ['1 2\n', 1, '1 rows found'], ['1 2\n3 4\n5 6\n', 3, 'more than 2 rows']] as const) {
      const e = thrown(() => parseMatrixText(text, 'k.txt', 2), VesselHydroError);
      expect([e.code, e.fileName, e.line]).toEqual(['cli.bad-matrix', 'k.txt', line]);
      expect(e.message).toContain(message);
    }
  });

  it('splits periods over workers interleaved, never more workers than periods', () => {
    expect(splitInterleaved(5, 2)).toEqual([[0, 2, 4], [1, 3]]);
    expect(splitInterleaved(2, 8)).toEqual([[0], [1]]);
    expect(splitInterleaved(3, 1)).toEqual([[0, 1, 2]]);
  });
});
