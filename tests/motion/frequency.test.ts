import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import {
  blockDiagonal,
  cabs,
  carg,
  criticalDampingMatrix,
  HydroDatabase,
  naturalPeriod,
  parseWamit4,
  raoTableFromWamit4,
  readWamit,
  rigidBodyMassMatrix,
  solveRaos,
  type RaoTable,
} from '../../src/index.js';
import { compareRaos } from './raoComparison.js';
import { RAO_VS_BEM } from './tolerances.js';

interface CaseBody { name: string; mass: number; zG: number; radii_of_gyration: [number, number, number]; origin: [number, number, number]; mass_matrix: number[][]; length: number; beam: number }
interface CaseJson { bodies: CaseBody[]; rho: number; g: number }

const CASES = ['barge', 'fpso', 'suezmax', 'side-by-side'] as const;
const text = (name: string, ext: string): string => readFileSync(new URL(`../../data/${name}/${name}.${ext}`, import.meta.url), 'utf8');
const load = (name: string) => {
  const json = JSON.parse(text(name, 'json')) as CaseJson;
  const db = readWamit({ '1': text(name, '1'), '3': text(name, '3'), hst: text(name, 'hst') }, { baseName: name, rho: json.rho, g: json.g });
  const mass = blockDiagonal(json.bodies.map((b) => b.mass_matrix));
  const reference = raoTableFromWamit4(parseWamit4(text(name, '4'), { fileName: `${name}.4` }));
  return { json, db, mass, reference };
};

const compare = compareRaos;

describe('solveRaos reproduces the BEM reference .4 files (Capytaine, data/)', () => {
  for (const name of CASES) {
    it(`${name}: within 0.5 % of |ξ| and 2° in phase above 1 % of each DOF's maximum`, () => {
      const { db, mass, reference } = load(name);
      const solved = solveRaos(db, { mass });
      expect(Array.from(solved.periods)).toEqual(Array.from(reference.periods));
      expect(Array.from(solved.headings)).toEqual(Array.from(reference.headings));
      const { amplitude, phaseDeg, checked } = compare(solved, reference);
      expect(checked).toBeGreaterThan(reference.periods.length * reference.headings.length); // the filter keeps most entries
      expect(amplitude).toBeLessThan(RAO_VS_BEM.amplitude);
      expect(phaseDeg).toBeLessThan(RAO_VS_BEM.phaseDeg);
    });
  }
});

describe('mass matrix builder', () => {
  it('reproduces every case JSON mass_matrix from mass, z_G and the radii of gyration', () => {
    for (const name of CASES) {
      const json = JSON.parse(text(name, 'json')) as CaseJson;
      for (const body of json.bodies) {
        const built = rigidBodyMassMatrix({ mass: body.mass, cog: [0, 0, body.zG], radiiOfGyration: body.radii_of_gyration });
        for (let i = 0; i < 6; i++) for (let j = 0; j < 6; j++) expect(built[i]![j]!).toBeCloseTo(body.mass_matrix[i]![j]!, -Math.round(Math.log10(Math.abs(body.mass_matrix[i]![i]!))) + 9);
      }
    }
  });
  it('is symmetric and invariant: the kinetic energy of a rigid translation is ½mv² wherever the COG is', () => {
    const m = rigidBodyMassMatrix({ mass: 2e6, cog: [3, -1, -2], inertia: [[4e8, -1e6, 0], [-1e6, 9e8, 2e5], [0, 2e5, 9.5e8]] });
    for (let i = 0; i < 6; i++) for (let j = 0; j < 6; j++) expect(m[i]![j]).toBeCloseTo(m[j]![i]!, 6);
    // Rotation about the COG only: velocity v = ω × r_G must cancel; M·[−ω×r_G ; ω] gives zero force.
    const omega = [0.01, 0.02, -0.03];
    const r = [3, -1, -2];
    const v = [-(omega[1]! * r[2]! - omega[2]! * r[1]!), -(omega[2]! * r[0]! - omega[0]! * r[2]!), -(omega[0]! * r[1]! - omega[1]! * r[0]!)];
    const q = [...v, ...omega];
    for (let i = 0; i < 3; i++) expect(m[i]!.reduce((sum, value, j) => sum + value * q[j]!, 0)).toBeCloseTo(0, 6);
  });
});

describe('solveRaos takes the body origins from the database', () => {
  it('side-by-side with the case origins: the table places each body at its db.bodies origin', () => {
    const { db, mass } = load('side-by-side');
    const placed = db.withBodies([{ origin: [0, 0, 0] }, { origin: [0, -56, 0] }]);
    expect(solveRaos(placed, { mass }).bodyOrigins).toEqual([[0, 0, 0], [0, -56, 0]]);
    expect(solveRaos(db, { mass }).bodyOrigins).toEqual([[0, 0, 0], [0, 0, 0]]);
  });
});

describe('raoTableFromWamit4 and the solver give the same numbers', () => {
  it('side-by-side: value() and interpolate() at grid points agree to 0.5 %', () => {
    const { db, mass, reference } = load('side-by-side');
    const solved = solveRaos(db, { mass });
    for (let ip = 0; ip < solved.periods.length; ip += 3) {
      for (let ih = 0; ih < solved.headings.length; ih++) {
        for (const dof of [2, 3, 4, 8, 9, 10]) {
          const omega = (2 * Math.PI) / solved.periods[ip]!;
          const a = solved.interpolate(omega, solved.headings[ih]!, dof);
          const b = reference.interpolate(omega, reference.headings[ih]!, dof);
          const scale = Math.max(cabs(b), 1e-3 * cabs(reference.value(ip, ih, dof)) + 1e-12);
          expect(Math.hypot(a.re - b.re, a.im - b.im) / scale).toBeLessThan(0.005 + 0.02 * Number(cabs(b) < 1e-6));
        }
      }
    }
  });
});

describe('hydrodynamic coupling between bodies (shadow effect, seed paper Sect. 5.6)', () => {
  it('zeroing the off-diagonal 6×6 blocks of A and B changes the Suezmax heave RAO in 150° waves by > 10 % near its natural period', () => {
    const { db, mass, reference } = load('side-by-side');
    const n = db.dofCount;
    const strip = (m: Float64Array): Float64Array => m.map((value, k) => (Math.floor(Math.floor(k / n) / 6) === Math.floor((k % n) / 6) ? value : 0));
    const uncoupled = new HydroDatabase({
      periods: db.periods,
      headings: db.headings,
      dofCount: n,
      addedMass: Array.from(db.periods, (_, ip) => strip(db.addedMassRowMajor(ip))),
      damping: Array.from(db.periods, (_, ip) => strip(db.dampingRowMajor(ip))),
      excitation: db.excitationInterleaved(),
      restoring: db.restoringRowMajor(),
    });
    const coupled = solveRaos(db, { mass });
    const decoupled = solveRaos(uncoupled, { mass });
    const heave = 8; // Suezmax heave: body 1, DOF 6·1 + 2
    const tn = naturalPeriod(db, mass, heave);
    expect(tn).toBeGreaterThan(8);
    expect(tn).toBeLessThan(16);
    const ih = reference.headings.findIndex((h) => Math.abs(h - (150 * Math.PI) / 180) < 1e-9);
    let largest = 0;
    db.periods.forEach((period, ip) => {
      if (Math.abs(period - tn) > 2) return;
      const a = cabs(coupled.value(ip, ih, heave));
      const b = cabs(decoupled.value(ip, ih, heave));
      largest = Math.max(largest, Math.abs(a - b) / a);
    });
    expect(largest).toBeGreaterThan(0.1);
    // The coupled solution is the one the BEM reference holds.
    expect(compare(coupled, reference).amplitude).toBeLessThan(RAO_VS_BEM.amplitude);
    expect(compare(decoupled, reference).amplitude).toBeGreaterThan(0.1);
  });
});

describe('external damping and stiffness', () => {
  it('criticalDampingMatrix: 5 % of critical roll damping gives the damping ratio 0.05 at resonance of an uncoupled DOF', () => {
    const { db, mass } = load('barge');
    const roll = 3;
    const percent = [0, 0, 0, 5, 0, 0];
    const bE = criticalDampingMatrix(db, mass, percent);
    const tn = naturalPeriod(db, mass, roll);
    const omega = (2 * Math.PI) / tn;
    // Independent check: ζ = Bᴱ / (2 ω_n (M + A(ω_n))) with A(ω_n) from the two neighbouring tabulated periods.
    const ip = db.periods.findIndex((p) => p > tn);
    const t = (omega - db.omegas[ip - 1]!) / (db.omegas[ip]! - db.omegas[ip - 1]!);
    const a = (1 - t) * db.addedMass(ip - 1)[roll]![roll]! + t * db.addedMass(ip)[roll]![roll]!;
    expect(omega * omega * (mass[roll]![roll]! + a)).toBeCloseTo(db.restoring[roll]![roll]!, -Math.round(Math.log10(db.restoring[roll]![roll]!)) + 8);
    expect(bE[roll]![roll]! / (2 * omega * (mass[roll]![roll]! + a))).toBeCloseTo(0.05, 10);
    expect(bE[0]![0]).toBe(0);
    expect(bE[roll]![2]).toBe(0);
  });
  it('roll damping lowers the beam-sea roll peak and a stiff spring removes heave', () => {
    const { db, mass } = load('barge');
    const free = solveRaos(db, { mass });
    const damped = solveRaos(db, { mass, externalDamping: criticalDampingMatrix(db, mass, [0, 0, 0, 10, 0, 0]) });
    const beam = db.headings.findIndex((h) => Math.abs(h - Math.PI / 2) < 1e-9);
    const peak = (table: RaoTable): number => Math.max(...Array.from(db.periods, (_, ip) => cabs(table.value(ip, beam, 3))));
    expect(peak(damped)).toBeLessThan(0.5 * peak(free));
    const stiffness = Array.from({ length: 6 }, (_, i) => Array.from({ length: 6 }, (_, j) => (i === j && i === 2 ? 1e12 : 0)));
    const held = solveRaos(db, { mass, externalStiffness: stiffness });
    // Quasi-static: ξ₃ ≈ X₃ / (C₃₃ + Cᴱ₃₃).
    const ip = db.periods.length - 1;
    const x = db.excitation(ip, beam)[2]!;
    const expected = cabs(x) / (db.restoring[2]![2]! + 1e12);
    expect(cabs(held.value(ip, beam, 2)) / expected).toBeCloseTo(1, 2);
  });
  it('rejects matrices of the wrong size with a message naming the fix', () => {
    const { db } = load('side-by-side');
    const six = Array.from({ length: 6 }, () => new Array<number>(6).fill(1));
    expect(() => solveRaos(db, { mass: six })).toThrow('solveRaos: mass is 6×6 but the hydrodynamic data has 12 DOFs; give a 12×12 matrix (blockDiagonal() assembles one from 6×6 blocks).');
  });
});
