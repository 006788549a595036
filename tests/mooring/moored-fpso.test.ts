/**
 * The moored FPSO of the seed paper (Sect. 5.6–5.7) in the frequency domain: the mooring's linearised 6×6
 * stiffness (mooringStiffness) is the Cᴱ of Eq. 5 (solveRaos), and the surge, sway and yaw resonances it creates
 * appear in the RAOs at 2π√((M + A)/K) of each DOF.
 */
import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { readWamit } from '../../src/io/wamit.js';
import type { HydroDatabase } from '../../src/hydro/database.js';
import { cabs } from '../../src/math/complex.js';
import { naturalPeriod, solveRaos } from '../../src/hydro/frequency.js';
import type { MooringLineSpec } from '../../src/mooring/line.js';
import { mooringStiffness } from '../../src/mooring/system.js';

const text = (ext: string): string => readFileSync(new URL(`../../data/fpso/fpso.${ext}`, import.meta.url), 'utf8');
const json = JSON.parse(text('json')) as { rho: number; g: number; bodies: { mass_matrix: number[][] }[] };
const db = readWamit({ '1': text('1'), '3': text('3'), hst: text('hst') }, { baseName: 'fpso', rho: json.rho, g: json.g });
const mass = json.bodies[0]!.mass_matrix;

/**
 * Four bundles of three taut lines from the bow and stern quarters (fairleads at x = ±150 m, y = ±20 m on the
 * waterplane), 1000 m horizontally to anchors in 300 m of water. Stiff (EA 3.8 GN) so that the mooring
 * resonances fall inside the BEM period range 4–30 s and can be seen in the RAOs.
 */
function fpsoMooring(): MooringLineSpec[] {
  const lines: MooringLineSpec[] = [];
  for (const [x, y, azimuthDeg] of [[150, 20, 45], [150, -20, -45], [-150, 20, 135], [-150, -20, -135]] as const) {
    for (const spreadDeg of [-5, 0, 5]) {
      const a = ((azimuthDeg + spreadDeg) * Math.PI) / 180;
      lines.push({ anchor: [x + 1000 * Math.cos(a), y + 1000 * Math.sin(a), -300], fairlead: [x, y, 0], length: 1040, ea: 3.8e9, weight: 700 });
    }
  }
  return lines;
}

/** Added mass A_ii at ω, linear in ω between the tabulated periods, constant outside. */
function addedMassAt(database: HydroDatabase, dof: number, omega: number): number {
  const omegas = Array.from(database.omegas);
  const values = omegas.map((_, i) => database.addedMass(i)[dof]![dof]!);
  if (omega >= omegas[0]!) return values[0]!;
  if (omega <= omegas[omegas.length - 1]!) return values[values.length - 1]!;
  const i = omegas.findIndex((w, k) => k + 1 < omegas.length && w >= omega && omegas[k + 1]! <= omega);
  const t = (omega - omegas[i]!) / (omegas[i + 1]! - omegas[i]!);
  return (1 - t) * values[i]! + t * values[i + 1]!;
}

/** T = 2π√((M_ii + A_ii(2π/T)) / (C_ii + K_ii)) by fixed-point iteration. */
function uncoupledPeriod(dof: number, k: number[][]): number {
  const stiffness = db.restoring[dof]![dof]! + k[dof]![dof]!;
  let period = 2 * Math.PI * Math.sqrt(mass[dof]![dof]! / stiffness);
  for (let it = 0; it < 200; it++) period = 2 * Math.PI * Math.sqrt((mass[dof]![dof]! + addedMassAt(db, dof, (2 * Math.PI) / period)) / stiffness);
  return period;
}

const headingIndex = (deg: number): number => Array.from(db.headings).findIndex((h) => Math.abs((h * 180) / Math.PI - deg) < 1e-6);

describe('moored FPSO: mooring stiffness as Cᴱ of the frequency-domain solver', () => {
  const k = mooringStiffness(fpsoMooring());
  const moored = solveRaos(db, { mass, externalStiffness: k });
  const free = solveRaos(db, { mass });
  const periods = Array.from(db.periods);
  const step = periods[1]! - periods[0]!;

  it('the spread is symmetric: no surge–sway–yaw coupling, restoring in surge, sway and yaw', () => {
    expect(k[0]![0]).toBeGreaterThan(0);
    expect(k[1]![1]).toBeGreaterThan(0);
    expect(k[5]![5]).toBeGreaterThan(0);
    for (const [i, j] of [[0, 1], [0, 5], [1, 5], [5, 0], [5, 1], [1, 0]] as const) {
      expect(Math.abs(k[i]![j]!)).toBeLessThan(1e-9 * Math.max(k[i]![i]!, k[j]![j]!));
    }
  });

  for (const [name, dof, headingDeg] of [
    ['surge', 0, 180],
    ['sway', 1, 90],
    ['yaw', 5, 135],
  ] as const) {
    it(`${name}: the RAO peaks at the natural period 2π√((M + A)/K) the mooring creates`, () => {
      const predicted = uncoupledPeriod(dof, k);
      // Inside the table, and far from the free-floating case where this DOF has no restoring at all.
      expect(predicted).toBeGreaterThan(periods[0]! + 2 * step);
      expect(predicted).toBeLessThan(periods[periods.length - 1]! - 2 * step);
      expect(db.restoring[dof]![dof]!).toBe(0);
      // Same period from the frequency module's own root finder.
      expect(naturalPeriod(db, mass, dof, k) / predicted - 1).toBeCloseTo(0, 4);
      const ih = headingIndex(headingDeg);
      const amplitude = periods.map((_, ip) => cabs(moored.value(ip, ih, dof)));
      // The largest response within ±4 s of the prediction is at the grid period nearest to it (± one step).
      const window = periods.map((p, ip) => [p, amplitude[ip]!] as const).filter(([p]) => Math.abs(p - predicted) < 4);
      const [peakPeriod, peakAmplitude] = window.reduce((best, e) => (e[1] > best[1] ? e : best));
      expect(Math.abs(peakPeriod - predicted)).toBeLessThan(step);
      // A true resonance: well above the response two grid steps away on either side …
      const ip = periods.indexOf(peakPeriod);
      expect(peakAmplitude).toBeGreaterThan(3 * amplitude[ip - 3]!);
      expect(peakAmplitude).toBeGreaterThan(3 * amplitude[ip + 3]!);
      // … and absent without the mooring, where the long-period response has no peak there.
      const freeAmplitude = periods.map((_, i) => cabs(free.value(i, ih, dof)));
      expect(freeAmplitude[ip]!).toBeLessThan(1.5 * Math.max(freeAmplitude[ip - 3]!, freeAmplitude[ip + 3]!));
    });
  }
});
