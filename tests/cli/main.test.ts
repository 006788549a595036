// cli/main.ts and its helpers in process: the solver body of each mesh, the one-line errors, the progress line and
// the floating-condition warnings.
import { describe, expect, it } from 'vitest';
import { meshHydrostatics, restoringMatrix, VesselHydroError, WamitParseError } from '../../src/index.js';
import { parseBemArguments } from '../../cli/args.js';
import { floatingWarnings, type LoadedBody } from '../../cli/bodies.js';
import { bodyOf, describeError } from '../../cli/main.js';
import { formatDuration, progressLine, ProgressPrinter } from '../../cli/progress.js';
import { boxMesh } from '../helpers/meshes.js';

function loaded(name: string, mesh = boxMesh(4, 2, 1), mass?: number, cg?: [number, number, number]): LoadedBody {
  return { name, meshFile: `${name}.gdf`, bytes: Buffer.alloc(0), mesh, rotationCenter: [0, 0, 0], mass, cg, massMatrix: null };
}

describe('vessel-hydro bem: the solver body', () => {
  it('is named after the mesh file without extension, with its mass properties', () => {
    const args = parseBemArguments(['meshes/hull-A.gdf', '--periods', '4:6:1', '--headings', '0', '--out', 'case', '--rotation-center', '1,0,0', '--mass', '8200', '--cg', '1,0,-0.3']);
    const body = bodyOf({ ...loaded('hull-A'), rotationCenter: args.bodies[0]!.rotationCenter, mass: 8200, cg: [1, 0, -0.3] });
    expect(body.name).toBe('hull-A');
    expect(body.rotationCenter).toEqual([1, 0, 0]);
    expect([body.mass, body.centerOfGravity]).toEqual([8200, [1, 0, -0.3]]);
    expect(bodyOf(loaded('x')).mass).toBeUndefined();
  });
});

describe('vessel-hydro bem: errors name the file once', () => {
  it('a reader error: file:line:column, then the reason without the reader\'s own file prefix', () => {
    const e = new WamitParseError('bad.gdf', 7, 'column 2 is "x", not a number.', { column: 3 });
    expect(e.message).toBe('bad.gdf, line 7: column 2 is "x", not a number.');
    expect(describeError(e)).toBe('bad.gdf:7:3: column 2 is "x", not a number. [wamit.parse]');
    const whole = new WamitParseError('a.1', 0, 'no data rows.');
    expect(describeError(whole)).toBe('a.1: no data rows. [wamit.parse]');
    expect(describeError(new VesselHydroError('cli.file', 'cannot read the mesh file (ENOENT).', { fileName: 'missing.gdf' }))).toBe('missing.gdf: cannot read the mesh file (ENOENT). [cli.file]');
  });
});

describe('vessel-hydro bem: progress over all problems', () => {
  it('the line shows the bar, the count over the total, the elapsed time and the time left', () => {
    expect(progressLine({ done: 0, total: 8, elapsedS: 3 }, 8)).toBe('[........]   0 % 0/8 problems, 3 s elapsed, estimating the time left');
    // 2 of 8 in 30 s: 6 more at 15 s each
    expect(progressLine({ done: 2, total: 8, elapsedS: 30 }, 8)).toBe('[##......]  25 % 2/8 problems, 30 s elapsed, about 1 min 30 s left');
    expect(progressLine({ done: 8, total: 8, elapsedS: 125 }, 8)).toBe('[########] 100 % 8/8 problems, 2 min 05 s elapsed, done');
    expect(formatDuration(3725)).toBe('1 h 02 min');
  });

  it('prints a line per tenth off a terminal, the whole line redrawn on one (also between reports)', () => {
    let now = 0;
    const lines: string[] = [];
    const plain = new ProgressPrinter((t) => lines.push(t), false, 20, () => now, 0);
    for (let done = 0; done <= 20; done++) {
      now = 1000 * done;
      plain.update(done);
    }
    expect(lines).toHaveLength(11);
    expect(lines.every((l) => / \d+\/20 problems/.test(l))).toBe(true);
    const tty: string[] = [];
    now = 0;
    const term = new ProgressPrinter((t) => tty.push(t), true, 4, () => now, 0);
    term.update(1);
    now = 5000;
    term.tick();
    expect(tty).toEqual(['\r[######..................]  25 % 1/4 problems, 0 s elapsed, estimating the time left'.replace('estimating the time left', 'about 0 s left'), '\r[######..................]  25 % 1/4 problems, 5 s elapsed, about 15 s left']);
  });
});

describe('vessel-hydro bem: floating-condition warnings', () => {
  it('warn for a mass far from ρ∇, for C44 or C55 < 0 (saying what it means), and for missing mass properties', () => {
    const mesh = boxMesh(4, 2, 1);
    const displaced = 1025 * meshHydrostatics(mesh).volume;
    const solve = (mass: number, cg: [number, number, number]) => ({ restoring: restoringMatrix(mesh, { rotationCenter: [0, 0, 0], mass, centerOfGravity: cg }) });
    // floating, centre of gravity low: no warning
    expect(floatingWarnings([loaded('box', mesh, displaced, [0, 0, -0.4])], solve(displaced, [0, 0, -0.4]).restoring, null, 1025, 9.81)).toEqual([]);
    // heavy: 10 % above ρ∇
    const heavy = floatingWarnings([loaded('box', mesh, 1.1 * displaced, [0, 0, -0.4])], solve(1.1 * displaced, [0, 0, -0.4]).restoring, null, 1025, 9.81);
    expect(heavy).toHaveLength(1);
    expect(heavy[0]).toMatch(/^box: the mass .* is 10\.0 % above ρ∇ = .* kg of the mesh: the body does not float at this draft/);
    // centre of gravity 2 m above the waterline: KB = 0.5 m, BMt = B²/(12 T) = 0.33 m, BMl = L²/(12 T) = 1.33 m, KG = 3 m, so GMt and GMl < 0
    const db = solve(displaced, [0, 0, 2]);
    const high = floatingWarnings([loaded('box', mesh, displaced, [0, 0, 2])], db.restoring, null, 1025, 9.81);
    expect(high).toHaveLength(2);
    const c44 = db.restoring[3]![3]!;
    expect(c44).toBeLessThan(0);
    expect(high[0]).toContain(`statically unstable in roll: C44 = ${c44.toPrecision(4)} N·m/rad < 0`);
    expect(high[0]).toContain(`GMt = C/(m g) = ${(c44 / (displaced * 9.81)).toFixed(3)} m`);
    expect(high[0]).toContain('the roll RAOs in the .4 mean nothing');
    expect(c44 / (displaced * 9.81)).toBeCloseTo(0.5 + 4 / 12 - 3, 2); // GMt = KB + BMt − KG
    expect(high[1]).toMatch(/statically unstable in pitch/);
    // an external roll stiffness that makes up for it silences the roll warning
    const k = Array.from({ length: 6 }, (_, i) => Array.from({ length: 6 }, (_, j) => (i === j && i >= 3 ? 2 * Math.abs(db.restoring[i]![i]!) : 0)));
    expect(floatingWarnings([loaded('box', mesh, displaced, [0, 0, 2])], db.restoring, k, 1025, 9.81)).toEqual([]);
    expect(floatingWarnings([loaded('bare', mesh)], restoringMatrix(mesh, { rotationCenter: [0, 0, 0] }), null, 1025, 9.81)[0]).toMatch(/^bare: no --mass and --cg, so the .hst holds buoyancy only/);
  });
});
