/**
 * Real WAMIT-format files from other projects (tests/fixtures/external/README.md says where each comes from):
 * HAMS certification cases (WAMIT-format output of the HAMS BEM code, period and wave-number columns, finite and
 * infinite depth, 36 headings, model scale) and WEC-Sim's WAMIT v7 examples (ellipsoid; RM3, two bodies, 12 DOF).
 * Each test checks read numbers against something independent of our reader: the producer's own RAOs, the
 * producer's own mass and restoring inputs, symmetry of the body, or the long-wave limit of a free-floating body.
 */
import { readFileSync } from 'node:fs';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { describe, expect, it } from 'vitest';
import type { Complex } from '../../src/math/complex.js';
import { parseWamit1, parseWamit3, parseWamit4, parseWamitFrc, parseWamitHst, parseWamitMmx, readWamit, solveRaos, WamitParseError } from '../../src/index.js';
import type { HydroWarning } from '../../src/warnings.js';

const here = dirname(fileURLToPath(import.meta.url));
const external = (folder: string, file: string): string => readFileSync(join(here, '..', 'fixtures', 'external', folder, file), 'utf8');

/** The 6×6 matrices of a HAMS `Hydrostatic.in` (a title line, then six rows of six numbers), by title. */
function hamsMatrices(text: string): Record<string, number[][]> {
  const out: Record<string, number[][]> = {};
  let title = '';
  for (const raw of text.split(/\r?\n/)) {
    const line = raw.trim();
    if (line === '') continue;
    const numbers = line.split(/\s+/).map(Number);
    if (numbers.some((value) => Number.isNaN(value))) {
      title = line.replace(/:$/, '');
      out[title] = [];
    } else out[title]!.push(numbers);
  }
  return out;
}

const HAMS_G = 9.80665; // HAMS's gravity: its .hst C33 = ρ g A_wp matches Hydrostatic.in only with this value
const HAMS_RHO = 1025;

interface Worst {
  amplitude: number;
  phaseDeg: number;
  compared: number;
}

/**
 * Largest relative amplitude error and phase error (deg) of `ours` against `reference` over every (period, heading,
 * dof) whose reference amplitude is above 1 % of that DOF's maximum.
 */
function compare(ours: (ip: number, ih: number, dof: number) => Complex, reference: (ip: number, ih: number, dof: number) => Complex, nP: number, nH: number, n: number): Worst {
  const worst: Worst = { amplitude: 0, phaseDeg: 0, compared: 0 };
  for (let dof = 0; dof < n; dof++) {
    let max = 0;
    for (let ip = 0; ip < nP; ip++) for (let ih = 0; ih < nH; ih++) { const r = reference(ip, ih, dof); max = Math.max(max, Math.hypot(r.re, r.im)); }
    for (let ip = 0; ip < nP; ip++) {
      for (let ih = 0; ih < nH; ih++) {
        const r = reference(ip, ih, dof);
        const size = Math.hypot(r.re, r.im);
        if (size <= 0.01 * max) continue;
        const v = ours(ip, ih, dof);
        worst.amplitude = Math.max(worst.amplitude, Math.abs(Math.hypot(v.re, v.im) / size - 1));
        const d = Math.atan2(v.im, v.re) - Math.atan2(r.im, r.re);
        worst.phaseDeg = Math.max(worst.phaseDeg, (Math.abs(Math.atan2(Math.sin(d), Math.cos(d))) * 180) / Math.PI);
        worst.compared++;
      }
    }
  }
  return worst;
}

/**
 * solveRaos from the HAMS .1/.3/.hst with HAMS's own mass, damping and restoring inputs, against HAMS's .4.
 * HAMS writes its .4 as i·ξ/(ρg) (a documented quirk of its WAMIT-format writer, identical for every period,
 * heading and DOF of all four cases: the phase is 90° ahead and the amplitude ρg too small), so the reference is
 * rescaled by −i·ρg before comparing; that the long-wave heave tends to 1 m/m in phase with the wave is checked
 * separately, so the rescaling is not fitted to our own answer.
 */
function hamsCase(folder: string, options: Parameters<typeof readWamit>[1]) {
  const files = { '1': external(folder, 'Buoy.1'), '3': external(folder, 'Buoy.3'), '4': external(folder, 'Buoy.4'), hst: external(folder, 'Buoy.hst') };
  const db = readWamit(files, { rho: HAMS_RHO, g: HAMS_G, ...options });
  const m = hamsMatrices(external(folder, 'Hydrostatic.in'));
  const raos = solveRaos(db, { mass: m['Body Mass Matrix']!, externalDamping: m['External Linear Damping Matrix']!, externalStiffness: m['External Restoring Matrix']! });
  const ref = db.motionRaos!;
  const nH = db.headings.length;
  const reference = (ip: number, ih: number, dof: number): Complex => {
    const k = 2 * ((ip * nH + ih) * 6 + dof);
    // −i·ρg·(re + i im) = ρg·(im − i re)
    return { re: HAMS_RHO * HAMS_G * ref.values[k + 1]!, im: -HAMS_RHO * HAMS_G * ref.values[k]! };
  };
  return { db, raos, hydrostatic: m, worst: compare((ip, ih, dof) => raos.value(ip, ih, dof), reference, db.periods.length, nH, 6) };
}

describe('HAMS certification cases (WAMIT-format output)', () => {
  it('Cylinder (periods, 10 m depth, 36 headings incl. 0–350°): .hst equals Hydrostatic.in and solveRaos reproduces the .4 within 0.5 % / 2°', () => {
    const { db, worst, hydrostatic } = hamsCase('hams-cylinder', { depth: 10 });
    expect(db.periods.length).toBe(30);
    expect(db.headings.length).toBe(36);
    expect(db.headings[35]).toBeCloseTo((350 * Math.PI) / 180, 12);
    expect(db.addedMassZeroFrequency).not.toBeNull();
    expect(db.addedMassInfiniteFrequency).not.toBeNull();
    const c = hydrostatic['Hydrostatic Restoring Matrix']!;
    for (const [i, j] of [[2, 2], [3, 3], [4, 4]] as const) expect(db.restoring[i]![j]! / c[i]![j]! - 1).toBeLessThan(2e-5);
    expect(worst.compared).toBeGreaterThan(1000);
    expect(worst.amplitude).toBeLessThan(0.005);
    expect(worst.phaseDeg).toBeLessThan(2);
  });

  it('Moonpool (periods in descending order, model scale): heave tends to 1 m/m in phase at the longest period; .4 within 0.5 % / 2°', () => {
    const { db, raos, worst } = hamsCase('hams-moonpool', { depth: 2 });
    expect(db.periods.length).toBe(34);
    for (let i = 1; i < db.periods.length; i++) expect(db.periods[i]!).toBeGreaterThan(db.periods[i - 1]!);
    const heave = raos.value(db.periods.length - 1, 0, 2);
    expect(Math.hypot(heave.re, heave.im)).toBeCloseTo(1, 1);
    expect(Math.abs(Math.atan2(heave.im, heave.re))).toBeLessThan(0.01);
    expect(worst.amplitude).toBeLessThan(0.005);
    expect(worst.phaseDeg).toBeLessThan(2);
  });

  it('HywindSpar and DeepCwind write a wave number k in the first column (Output_frequency_type 2): firstColumn "wavenumber" reproduces their .4', () => {
    for (const folder of ['hams-hywindspar', 'hams-deepcwind']) {
      const { db, worst } = hamsCase(folder, { firstColumn: 'wavenumber' });
      // Deep water (depth −200 / −1 in ControlFile.in): T = 2π/√(g k); the first k of both files is the smallest.
      const k0 = Number(external(folder, 'Buoy.3').trim().split(/\s+/)[0]);
      expect(db.periods[db.periods.length - 1]).toBeCloseTo((2 * Math.PI) / Math.sqrt(HAMS_G * k0), 9);
      expect(db.addedMassZeroFrequency).not.toBeNull();
      expect(worst.compared).toBeGreaterThan(5);
      expect(worst.amplitude).toBeLessThan(0.005);
      expect(worst.phaseDeg).toBeLessThan(2);
    }
    // Read as ω instead, the same files give RAOs that are off by far more than the tolerance.
    expect(hamsCase('hams-deepcwind', { firstColumn: 'omega' }).worst.amplitude).toBeGreaterThan(1);
  });

  it('wave-number files: k = 0 is ω = 0 and −1 is ω = ∞ (HAMS), and a finite depth uses ω² = g k tanh(k h)', () => {
    const text = external('hams-hywindspar', 'Buoy.1');
    const deep = parseWamit1(text, { firstColumn: 'wavenumber', g: HAMS_G });
    const zeroRow = text.split('\n').find((line) => /^\s*0\.000000E\+00\s+3\s+3\s/.test(line))!;
    const infRow = text.split('\n').find((line) => /^\s*-1\.000000E\+00\s+3\s+3\s/.test(line))!;
    expect(deep.addedMassZeroFrequency![2 * 6 + 2]).toBeCloseTo(Number(zeroRow.trim().split(/\s+/)[3]) * 1025, 6);
    expect(deep.addedMassInfiniteFrequency![2 * 6 + 2]).toBeCloseTo(Number(infRow.trim().split(/\s+/)[3]) * 1025, 6);
    const shallow = parseWamit1(text, { firstColumn: 'wavenumber', g: HAMS_G, depth: 3 });
    const k = 0.75;
    expect(shallow.periods[shallow.periods.length - 1]).toBeCloseTo((2 * Math.PI) / Math.sqrt(HAMS_G * k * Math.tanh(3 * k)), 12);
    expect(() => parseWamit1(text, { firstColumn: 'wavenumber', depth: -1 })).toThrow(WamitParseError);
  });

  it('a .1 holding only the limit rows (HAMS DeepCwind "Output" run) is refused with a sentence, not an empty database', () => {
    const onlyLimits = external('hams-deepcwind', 'Buoy.1').split('\n').filter((line) => /^\s*(0\.0+E\+00|-1\.0+E\+00)\s/.test(line)).join('\n');
    expect(parseWamit1(onlyLimits, { firstColumn: 'wavenumber' }).periods.length).toBe(0);
    expect(() => readWamit({ '1': onlyLimits, '3': external('hams-deepcwind', 'Buoy.3') }, { firstColumn: 'wavenumber' })).toThrow(/only the ω = 0 and ω = ∞ limit rows/);
  });

  it('a heading block missing for one period (rows cut from DeepCwind .3) is a wamit.incomplete error, or with incomplete: warn zero and reported as wamit.rows-missing', () => {
    const full = external('hams-deepcwind', 'Buoy.3');
    const cut = full.split('\n').filter((line) => !/^\s*1\.000000E\+00\s+9\.000000E\+01\s/.test(line)).join('\n');
    expect(cut.split('\n').length).toBe(full.split('\n').length - 6);
    const quiet: HydroWarning[] = [];
    parseWamit3(full, { onWarning: (w) => quiet.push(w) });
    expect(quiet).toEqual([]);
    expect(() => parseWamit3(cut)).toThrow(/1 of 15 \(period, heading\) pairs lack rows.*period 1 s, heading 90°: no rows.*looks cut/);
    const warnings: HydroWarning[] = [];
    const data = parseWamit3(cut, { incomplete: 'warn', onWarning: (w) => warnings.push(w) });
    expect(warnings.map((w) => w.code)).toEqual(['wamit.rows-missing']);
    expect(warnings[0]!.message).toMatch(/1 of 15 \(period, heading\) pairs.*period 1 s, heading 90°: no rows/);
    const ip = Array.from(data.periods).indexOf(1);
    const ih = Array.from(data.headings).findIndex((h) => Math.abs(h - Math.PI / 2) < 1e-12);
    const base = 2 * (ip * data.headings.length + ih) * 6;
    expect(Array.from(data.values.subarray(base, base + 12)).every((v) => v === 0)).toBe(true);
    // One DOF dropped from one pair is named too.
    const oneDof = full.split('\n').filter((line) => !/^\s*1\.500000E\+00\s+4\.500000E\+01\s+5\s/.test(line)).join('\n');
    const more: HydroWarning[] = [];
    parseWamit3(oneDof, { incomplete: 'warn', onWarning: (w) => more.push(w) });
    expect(more[0]?.message).toMatch(/period 1\.5 s, heading 45°: no rows for I = 5/);
  });

  it("'auto' cannot tell a wave number from ω: its warning names the wavenumber option", () => {
    const warnings: HydroWarning[] = [];
    parseWamit3(external('hams-deepcwind', 'Buoy.3'), { firstColumn: 'auto', onWarning: (w) => warnings.push(w) });
    expect(warnings[0]?.message).toMatch(/firstColumn: 'wavenumber'/);
  });
});

describe('WEC-Sim WAMIT v7 examples', () => {
  const ellipsoid = (ext: string): string => external('wecsim-ellipsoid', `ellipsoid.${ext}`);

  it('ellipsoid .frc with comments after the numbers (VCG(1), XPRDCT) reads as alternative 1', () => {
    const frc = parseWamitFrc(ellipsoid('frc'));
    expect(frc.vcg).toBe(0);
    expect(frc.radiiOfGyration).toEqual([[0, 0, 0], [0, 0, 0], [0, 0, 0]]);
    expect(frc.bodies).toHaveLength(1);
  });

  it('ellipsoid .mmx "Normalized mass matrix MASS(I,J)/RHO": mass = ρ × the displaced volume printed in its header', () => {
    const text = ellipsoid('mmx');
    const volume = Number(/VOLX,VOLY,VOLZ\):\s+(\S+)/.exec(text)![1]);
    const warnings: HydroWarning[] = [];
    const m = parseWamitMmx(text, { rho: 1000, onWarning: (w) => warnings.push(w) });
    expect(warnings).toEqual([]);
    for (let i = 0; i < 3; i++) expect(m.mass![i]![i]! / (1000 * volume) - 1).toBeLessThan(1e-5);
    expect(m.mass![0]![5]).toBeCloseTo(-2.173594e-6 * 1000 * 1, 9); // translation–rotation: ρ L⁴ with L = 1
    expect(m.externalDamping).toBeNull();
    expect(m.externalStiffness).toBeNull();
  });

  it('ellipsoid: .3fk + .3sc equals .3 within print precision; an axisymmetric body has A11 = A22 and C44 = C55', () => {
    const withTotal = readWamit({ '1': ellipsoid('1'), '3': ellipsoid('3'), hst: ellipsoid('hst') }, { rho: 1000 });
    const withParts = readWamit({ '1': ellipsoid('1'), '3fk': ellipsoid('3fk'), '3sc': ellipsoid('3sc'), hst: ellipsoid('hst') }, { rho: 1000 });
    expect(withTotal.periods.length).toBe(308);
    const a = withTotal.excitationInterleaved();
    const b = withParts.excitationInterleaved();
    let max = 0;
    let diff = 0;
    for (let k = 0; k < a.length; k++) {
      max = Math.max(max, Math.abs(a[k]!));
      diff = Math.max(diff, Math.abs(a[k]! - b[k]!));
    }
    expect(diff / max).toBeLessThan(1e-5);
    for (let ip = 0; ip < withTotal.periods.length; ip += 17) {
      const added = withTotal.addedMass(ip);
      expect(Math.abs(added[0]![0]! - added[1]![1]!) / added[0]![0]!).toBeLessThan(1e-3);
    }
    expect(withTotal.restoring[3]![3]! / withTotal.restoring[4]![4]! - 1).toBeLessThan(1e-4);
  });

  it('ellipsoid: solveRaos with the .mmx mass gives the long-wave limit of a free body (heave 1 in phase, surge amplitude 1)', () => {
    const db = readWamit({ '1': ellipsoid('1'), '3': ellipsoid('3'), hst: ellipsoid('hst'), mmx: ellipsoid('mmx'), frc: ellipsoid('frc') }, { rho: 1000 });
    expect(db.forceMatrices?.mass?.[2]?.[2]).toBeGreaterThan(7e4);
    const warnings: HydroWarning[] = [];
    const raos = solveRaos(db, { mass: db.forceMatrices!.mass!, onWarning: (w) => warnings.push(w) });
    // The .frc gives zero radii of gyration, and an axisymmetric body has no yaw added mass or restoring: nothing
    // holds yaw, and solveRaos says so (its yaw "RAO" is round-off over round-off).
    expect(warnings.map((w) => w.code)).toEqual(['rao.dof-unrestrained']);
    expect(warnings[0]!.message).toMatch(/DOF 5 \(0-based\) has no mass/);
    // With a yaw inertia from a radius of gyration of 1 m the warning goes away.
    const withYaw = db.forceMatrices!.mass!.map((row) => [...row]);
    withYaw[5]![5] = withYaw[0]![0]! * 1;
    const quiet: HydroWarning[] = [];
    solveRaos(db, { mass: withYaw, onWarning: (w) => quiet.push(w) });
    expect(quiet).toEqual([]);
    const longest = db.periods.length - 1;
    expect(db.periods[longest]).toBeGreaterThan(200);
    const heave = raos.value(longest, 0, 2);
    const surge = raos.value(longest, 0, 0);
    expect(Math.hypot(heave.re, heave.im)).toBeCloseTo(1, 2);
    expect(Math.abs(Math.atan2(heave.im, heave.re))).toBeLessThan(0.02);
    // Surge follows the orbital motion in amplitude; its phase is pulled off −90° by the surge–pitch coupling of a
    // body whose .frc gives zero pitch inertia, so only the amplitude is a clean limit here.
    expect(Math.hypot(surge.re, surge.im)).toBeCloseTo(1, 1);
    expect(Math.atan2(surge.im, surge.re)).toBeLessThan(0);
  });

  const rm3 = (ext: string): string => external('wecsim-rm3', `rm3.${ext}`);

  it('RM3 (two bodies): .mmx body sections "body N = 2" land at DOFs 7–12 and the two-body .frc lists both bodies', () => {
    const m = parseWamitMmx(rm3('mmx'), { rho: 1000 });
    expect(m.mass).toHaveLength(12);
    expect(m.mass![0]![0]).toBeCloseTo(725.8333 * 1000, 6);
    expect(m.mass![6]![6]).toBeCloseTo(886.6873 * 1000, 6);
    expect(m.mass![0]![6]).toBe(0);
    const frc = parseWamitFrc(rm3('frc'));
    expect(frc.bodies).toHaveLength(2);
  });

  it('RM3: 12-DOF database keeps float–spar coupling and both bodies heave with a long wave', () => {
    const warnings: HydroWarning[] = [];
    const db = readWamit({ '1': rm3('1'), '3': rm3('3'), hst: rm3('hst'), mmx: rm3('mmx') }, { rho: 1000, onWarning: (w) => warnings.push(w) });
    expect(warnings).toEqual([]);
    expect(db.dofCount).toBe(12);
    expect(db.addedMassZeroFrequency![2 * 12 + 8]).not.toBe(0);
    expect(db.restoring[8]![8]).toBeCloseTo(2.823846e1 * 1000 * 9.81, 3);
    const hstRows = parseWamitHst(rm3('hst'), { rho: 1000 });
    expect(hstRows.dofCount).toBe(12);
    const raos = solveRaos(db, { mass: db.forceMatrices!.mass! });
    const longest = db.periods.length - 1;
    for (const dof of [2, 8]) {
      const heave = raos.value(longest, 0, dof);
      expect(Math.hypot(heave.re, heave.im)).toBeCloseTo(1, 1);
    }
    // Every value of the solution is finite (zero roll/pitch inertia in these files does not break the solve).
    for (let ip = 0; ip < db.periods.length; ip++) for (let dof = 0; dof < 12; dof++) expect(Number.isFinite(raos.value(ip, 0, dof).re)).toBe(true);
  });

  it("producer 'hams' undoes HAMS's .4 scaling: raoTableFromWamit4 then equals solveRaos of the same run", async () => {
    const { raoTableFromWamit4 } = await import('../../src/index.js');
    const { db, raos } = hamsCase('hams-cylinder', { depth: 10 });
    const table = raoTableFromWamit4(parseWamit4(external('hams-cylinder', 'Buoy.4'), { producer: 'hams', rho: HAMS_RHO, g: HAMS_G }));
    const worst = compare((ip, ih, dof) => table.value(ip, ih, dof), (ip, ih, dof) => raos.value(ip, ih, dof), db.periods.length, db.headings.length, 6);
    expect(worst.compared).toBeGreaterThan(1000);
    expect(worst.amplitude).toBeLessThan(0.005);
    expect(worst.phaseDeg).toBeLessThan(2);
    const plain = parseWamit4(external('hams-cylinder', 'Buoy.4'));
    // Heave at the longest period as written (~1/(ρg) m/m) and as corrected (~1 m/m, in phase with the wave).
    const at = 2 * ((plain.periods.length - 1) * plain.headings.length * 6 + 2);
    expect(Math.hypot(plain.values[at]!, plain.values[at + 1]!)).toBeLessThan(1e-3);
    const fixed = parseWamit4(external('hams-cylinder', 'Buoy.4'), { producer: 'hams', rho: HAMS_RHO, g: HAMS_G });
    expect(fixed.values[at]).toBeGreaterThan(0.9);
    expect(Math.abs(fixed.values[at + 1]!)).toBeLessThan(0.1);
  });

  it('parseWamit4 of a HAMS .4 and parseWamit3 agree on the grid of the same run', () => {
    const forces = parseWamit3(external('hams-cylinder', 'Buoy.3'));
    const motions = parseWamit4(external('hams-cylinder', 'Buoy.4'));
    expect(Array.from(motions.periods)).toEqual(Array.from(forces.periods));
    expect(Array.from(motions.headings)).toEqual(Array.from(forces.headings));
  });
});

describe('Nemoh 2 ExcitationForce.tec zone titles without the unit', () => {
  it("reads 'beta =  90.000\",I=' (Nemoh 2 postProcessor: beta·180/π in F7.3, no 'deg') as degrees, like Nemoh 3's 'deg' titles", async () => {
    const { parseNemohExcitation } = await import('../../src/index.js');
    // The exact layout of Nemoh 2's Main.f90 writer: WRITE(10,'(A,F7.3,A,I6,A)') 'Zone t="Excitation force - beta = ',beta,'",I=',N,',F=POINT'
    const header = ['VARIABLES="w (rad/s)"', ...[1, 2, 3, 4, 5, 6].map((k) => `"abs(F   1   ${k})" "angle(F   1   ${k})"`)];
    const row = (omega: number, phase: number) => ` ${omega.toExponential(7)}${' 0.1000000E+01 '.concat(phase.toExponential(7)).repeat(6)}`;
    const zone = (beta: number) => [`Zone t="Excitation force - beta = ${beta.toFixed(3).padStart(7)}",I=     2,F=POINT`, row(0.5, 0.25), row(1.0, -0.5)];
    const v2 = parseNemohExcitation([...header, ...zone(0), ...zone(90), ...zone(180)].join('\n'));
    expect(Array.from(v2.headings)).toEqual([0, Math.PI / 2, Math.PI]);
    const v3 = parseNemohExcitation([...header, ...zone(0), ...zone(90), ...zone(180)].join('\n').replace(/",I=/g, ' deg",I='));
    expect(Array.from(v3.values)).toEqual(Array.from(v2.values));
    // e^{-iωt} → e^{+iωt}: X = |F| e^{−i arg F}
    expect(v2.values[1]).toBeCloseTo(-Math.sin(-0.5), 12);
  });
});

describe('RAO tables of single-heading real files', () => {
  it('HAMS Moonpool .4 (one heading, 30°): asking for another heading warns once that the only heading is used', async () => {
    const { raoTableFromWamit4 } = await import('../../src/index.js');
    const warnings: HydroWarning[] = [];
    const table = raoTableFromWamit4(parseWamit4(external('hams-moonpool', 'Buoy.4')), { onWarning: (w) => warnings.push(w) });
    const at30 = table.interpolate((2 * Math.PI) / 5, Math.PI / 6, 2);
    expect(warnings).toEqual([]);
    const at180 = table.interpolate((2 * Math.PI) / 5, Math.PI, 2);
    expect(at180).toEqual(at30);
    table.interpolate((2 * Math.PI) / 5, Math.PI / 2, 2);
    expect(warnings.map((w) => w.code)).toEqual(['rao.heading-gap']);
    expect(warnings[0]!.message).toMatch(/single heading 30\.0°.*180\.0°/);
  });
});

describe('ULEN ≠ 1: Froude scaling of a real run', () => {
  it('HAMS Cylinder re-labelled as a body λ = 3 times larger (ULEN = 3, periods × √λ): translation RAOs unchanged, rotation RAOs ÷ λ', () => {
    const lambda = 3;
    // The nondimensional coefficients of geometrically similar bodies are equal at Froude-similar periods, so the
    // same numbers with T·√λ and ULEN = λ describe the larger body (WAMIT manual 3.1). Only the period column changes.
    const relabel = (text: string): string =>
      text
        .split('\n')
        .map((line) => line.replace(/^(\s*)(\S+)/, (all, space: string, first: string) => (Number(first) > 0 ? `${space}${(Number(first) * Math.sqrt(lambda)).toExponential(9)}` : all)))
        .join('\n');
    const files = { '1': external('hams-cylinder', 'Buoy.1'), '3': external('hams-cylinder', 'Buoy.3'), hst: external('hams-cylinder', 'Buoy.hst') };
    const m = hamsMatrices(external('hams-cylinder', 'Hydrostatic.in'));
    const mass = m['Body Mass Matrix']!;
    const small = solveRaos(readWamit(files, { rho: HAMS_RHO, g: HAMS_G }), { mass });
    const bigDb = readWamit({ '1': relabel(files['1']), '3': relabel(files['3']), hst: files.hst }, { rho: HAMS_RHO, g: HAMS_G, ulen: lambda });
    const k = (i: number, j: number): number => 3 + (i >= 3 ? 1 : 0) + (j >= 3 ? 1 : 0);
    const bigMass = mass.map((row, i) => row.map((value, j) => value * lambda ** k(i, j)));
    const big = solveRaos(bigDb, { mass: bigMass });
    expect(bigDb.periods[0]! / small.periods[0]!).toBeCloseTo(Math.sqrt(lambda), 8);
    let worst = 0;
    for (let ip = 0; ip < small.periods.length; ip += 3) {
      for (let ih = 0; ih < small.headings.length; ih += 5) {
        for (let dof = 0; dof < 6; dof++) {
          const a = small.value(ip, ih, dof);
          const b = big.value(ip, ih, dof);
          const factor = dof >= 3 ? 1 / lambda : 1;
          const size = Math.hypot(a.re, a.im);
          if (size < 1e-6) continue;
          worst = Math.max(worst, Math.hypot(b.re - factor * a.re, b.im - factor * a.im) / (factor * size));
        }
      }
    }
    expect(worst).toBeLessThan(1e-6);
  });
});
