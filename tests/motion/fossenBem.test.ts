/**
 * BEM-driven time domain: coefficients from the Capytaine barge (.1 at one period, .hst) and regular waves
 * from its .3; the steady state must match the frequency-domain RAO of the same matrices (solveRaos, a 6×6
 * complex solve) and the RAO file Capytaine wrote itself (.4).
 */
import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { cabs, carg } from '../../src/math/complex.js';
import { parseWamit4, readWamit } from '../../src/io/wamit.js';
import { solveRaos } from '../../src/hydro/frequency.js';
import { FossenModel } from '../../src/motion/fossen/model.js';
import { bemCoefficients, combineForces, earthFrameForces, regularWaveForcesFromDatabase } from '../../src/motion/fossen/forces.js';
import type { HydroWarning } from '../../src/warnings.js';
import { peakMagnitudes, upCrossings } from './fossenHelpers.js';

const dir = new URL('../../data/barge/', import.meta.url);
const read = (name: string): string => readFileSync(new URL(name, dir), 'utf8');
const db = readWamit({ '1': read('barge.1'), '3': read('barge.3'), hst: read('barge.hst') }, { baseName: 'barge' });
const json = JSON.parse(read('barge.json')) as { bodies: { mass_matrix: number[][] }[] };
const mass = json.bodies[0]!.mass_matrix;
const wamit4 = parseWamit4(read('barge.4'), { fileName: 'barge.4' });
const raos = solveRaos(db, { mass });

/** Amplitude and phase (lead, rad) of the ω component of samples x(t_k) over whole periods. */
function harmonic(times: number[], x: number[], omega: number): { amplitude: number; phase: number } {
  let a = 0, b = 0;
  for (let k = 0; k < times.length; k++) {
    a += x[k]! * Math.cos(omega * times[k]!);
    b += x[k]! * Math.sin(omega * times[k]!);
  }
  a *= 2 / times.length;
  b *= 2 / times.length;
  // x = a cos ωt + b sin ωt = |X| cos(ωt + φ) with X = a − i b
  return { amplitude: Math.hypot(a, b), phase: Math.atan2(-b, a) };
}

function rao4(iPeriod: number, headingDeg: number, dof: number): { re: number; im: number } {
  const iP = Array.from(wamit4.periods).findIndex((p) => Math.abs(p - db.periods[iPeriod]!) < 1e-9);
  const iH = Array.from(wamit4.headings).findIndex((h) => Math.abs(h - (headingDeg * Math.PI) / 180) < 1e-9);
  if (iP < 0 || iH < 0) throw new Error(`no .4 value for T = ${db.periods[iPeriod]} s, β = ${headingDeg}°`);
  const k = 2 * ((iP * wamit4.headings.length + iH) * wamit4.dofCount + dof);
  return { re: wamit4.values[k]!, im: wamit4.values[k + 1]! };
}

describe('Fossen model driven by imported BEM data (acceptance: heave and pitch within 2 % of the RAO)', () => {
  const cases = [
    { periodS: 10, headingDeg: 180 },
    { periodS: 8, headingDeg: 135 },
    { periodS: 14, headingDeg: 180 },
  ];
  const variants = [
    // A realistic amplitude with the rigid-body Coriolis terms: within the acceptance 2 %.
    { amplitude: 0.5, coriolis: 'rigid-body' as const, tolerance: 0.02, phaseDeg: 2 },
    // The strictly linear model at a small amplitude reproduces the RAO to integration accuracy.
    { amplitude: 0.05, coriolis: 'none' as const, tolerance: 2e-4, phaseDeg: 0.02 },
  ];
  for (const { periodS, headingDeg } of cases) for (const { amplitude, coriolis, tolerance, phaseDeg } of variants) {
    it(`T = ${periodS} s, β = ${headingDeg}°, A = ${amplitude} m, coriolis '${coriolis}': steady-state heave and pitch`, () => {
      const c = bemCoefficients(db, { mass, periodS });
      const iHeading = Array.from(db.headings).findIndex((h) => Math.abs(h - (headingDeg * Math.PI) / 180) < 1e-9);
      expect(iHeading).toBeGreaterThanOrEqual(0);
      const waves = regularWaveForcesFromDatabase(db, { iPeriod: c.iPeriod, iHeading, amplitude, rampDuration: 3 * periodS });
      const model = new FossenModel({ ...c, forces: waves, fixedStep: 0.1, coriolis });
      model.setState({ pose: [0, 0, 0, 0, 0, 0] });
      const settle = 30 * periodS;
      model.advance(settle);
      const times: number[] = [];
      const heave: number[] = [];
      const pitch: number[] = [];
      const samplesPerPeriod = 100;
      for (let k = 0; k < 5 * samplesPerPeriod; k++) {
        times.push(model.time);
        heave.push(model.pose[2]!);
        pitch.push(model.pose[4]!);
        model.advance(periodS / samplesPerPeriod);
      }
      for (const [dof, series] of [[2, heave], [4, pitch]] as const) {
        const measured = harmonic(times, series, c.omega);
        const reference = raos.value(c.iPeriod, iHeading, dof);
        const capytaine = rao4(c.iPeriod, headingDeg, dof);
        const expected = cabs(reference) * amplitude;
          expect(Math.abs(measured.amplitude / expected - 1)).toBeLessThan(tolerance);
        expect(Math.abs(measured.amplitude / (cabs(capytaine) * amplitude) - 1)).toBeLessThan(tolerance);
        const phaseError = Math.atan2(Math.sin(measured.phase - carg(reference)), Math.cos(measured.phase - carg(reference)));
        expect(Math.abs(phaseError)).toBeLessThan((phaseDeg * Math.PI) / 180);
      }
    });
  }

  it('radiation problem (seed paper Sect. 5.4): heave free decay with the BEM A, B, C at T = 8 s', () => {
    const c = bemCoefficients(db, { mass, periodS: 8 });
    const model = new FossenModel(c);
    model.setState({ pose: [0, 0, 0.5, 0, 0, 0] });
    const dt = 0.02;
    const samples: number[] = [0.5];
    for (let k = 0; k < 2500; k++) {
      model.advance(dt);
      samples.push(model.pose[2]!);
    }
    const m = mass[2]![2]! + c.addedMass[2]![2]!;
    const k = c.restoring[2]![2]!;
    const zeta = c.damping[2]![2]! / (2 * Math.sqrt(k * m));
    const period = (2 * Math.PI * Math.sqrt(m / k)) / Math.sqrt(1 - zeta * zeta);
    const crossings = upCrossings(samples, dt);
    const measured = (crossings[crossings.length - 1]! - crossings[0]!) / (crossings.length - 1);
    expect(Math.abs(measured / period - 1)).toBeLessThan(0.01);
    const peaks = peakMagnitudes(samples).filter((p) => p > 1e-4);
    for (let i = 1; i < peaks.length; i++) expect(peaks[i]!).toBeLessThan(peaks[i - 1]!);
    const decrement = Math.log(peaks[0]! / peaks[2]!);
    expect(Math.abs(decrement / ((2 * Math.PI * zeta) / Math.sqrt(1 - zeta * zeta)) - 1)).toBeLessThan(0.02);
  });

  it('bemCoefficients takes the nearest period and says so', () => {
    const warnings: HydroWarning[] = [];
    const c = bemCoefficients(db, { mass, periodS: 10.2, onWarning: (w) => warnings.push(w) });
    expect(c.periodS).toBe(10);
    expect(c.omega).toBeCloseTo((2 * Math.PI) / 10, 12);
    expect(warnings.map((w) => w.code)).toEqual(['fossen.period-nearest']);
    expect(c.addedMass[2]![2]).toBeCloseTo(db.addedMass(c.iPeriod)[2]![2]!, 6);
    expect(c.restoring[3]![3]).toBe(db.restoring[3]![3]);
    expect(() => bemCoefficients(db, { mass, periodS: 10, body: 1 })).toThrow('bemCoefficients: body 1 does not exist; the data has 1 bodies');
  });
});
