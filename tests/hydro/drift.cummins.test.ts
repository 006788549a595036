/**
 * Drift loads in CumminsModel (radiation memory, the barge of data/barge with its Capytaine far-field .8): the mean
 * offset under drift equals K⁻¹F̄ (K = hydrostatics + mooring springs), and the slow-drift surge standard deviation
 * agrees with the frequency-domain estimate of the Newman force through the surge admittance.
 */
import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { readWamit } from '../../src/io/wamit.js';
import { DriftLoads, slowDriftStd } from '../../src/hydro/drift.js';
import { irregularSea } from '../../src/environment/irregular.js';
import { jonswapSpectrum } from '../../src/environment/spectra.js';
import { CumminsModel } from '../../src/motion/cummins/model.js';
import { fitRadiationStateSpace } from '../../src/motion/radiation/fit.js';
import { solveLinear } from './solve.js';

const data = (ext: string): string => readFileSync(new URL(`../../data/barge/barge.${ext}`, import.meta.url), 'utf8');
const db = readWamit({ '1': data('1'), '3': data('3'), hst: data('hst'), '8': data('8') }, { baseName: 'barge' });
const mass = (JSON.parse(data('json')) as { bodies: { mass_matrix: number[][] }[] }).bodies[0]!.mass_matrix;
const surgeMass = mass[0]![0]! + db.addedMassAt(25, 'surge', 'surge');
const yawInertia = mass[5]![5]! + db.addedMassAt(25, 'yaw', 'yaw');
const swayMass = mass[1]![1]! + db.addedMassAt(25, 'sway', 'sway');
// Horizontal mooring springs for natural periods of 120 s (surge, sway) and 100 s (yaw), 10 % damping.
const spring = (m: number, period: number) => m * ((2 * Math.PI) / period) ** 2;
const k = [spring(surgeMass, 120), spring(swayMass, 120), 0, 0, 0, spring(yawInertia, 100)];
const b = [2 * 0.1 * Math.sqrt(k[0]! * surgeMass), 2 * 0.1 * Math.sqrt(k[1]! * swayMass), 0, 0, 0, 2 * 0.1 * Math.sqrt(k[5]! * yawInertia)];
const diag = (values: readonly number[]): number[][] => values.map((v, i) => values.map((_, j) => (i === j ? v : 0)));
// The barge table (3 … 25 s, no ω = ∞ row) has a sharp heave peak: a 15 % fit is enough for the horizontal slow drift.
const radiation = fitRadiationStateSpace(db, { tolerance: 0.15 });
const spectrum = jonswapSpectrum({ hs: 3, tp: 8 });

function run(loads: DriftLoads, duration: number, skip: number): { mean: number[]; surgeStd: number } {
  const model = new CumminsModel({ database: db, mass, externalStiffness: diag(k), externalDamping: diag(b), radiation, loads: [loads.addLoads], timeStep: 0.25 });
  const sum = new Array<number>(6).fill(0);
  let square = 0;
  let count = 0;
  const surge: number[] = [];
  for (let t = 0; t < duration; t += 1) {
    model.advance(1);
    if (model.time < skip) continue;
    for (let i = 0; i < 6; i++) sum[i]! += model.pose[i]!;
    surge.push(model.pose[0]!);
    count++;
  }
  const mean = sum.map((s) => s / count);
  for (const x of surge) square += (x - mean[0]!) ** 2;
  return { mean, surgeStd: Math.sqrt(square / count) };
}

describe('drift in CumminsModel (barge, state-space memory)', () => {
  it('mean offset under drift equals K⁻¹F̄ to 1e-6 (surge, sway, yaw; head-quartering sea)', () => {
    const sea = irregularSea(spectrum, { count: 200, seed: 5, heading: Math.PI / 6 });
    const loads = new DriftLoads({ database: db, sea, model: 'mean', rampDuration: 200 });
    // K = hydrostatic restoring + mooring springs (6×6); K⁻¹F̄ solved independently.
    const stiffness = db.restoring.map((row, i) => row.map((v, j) => v + (i === j ? k[i]! : 0)));
    const expected = solveLinear(stiffness, Array.from(loads.mean));
    const { mean } = run(loads, 2400, 1800);
    for (const dof of [0, 1, 5]) expect(Math.abs(mean[dof]! / expected[dof]! - 1), `dof ${dof}`).toBeLessThan(1e-6);
    expect(expected[0]).toBeGreaterThan(0.3);
  });

  it('slow-drift surge: 3 h mean within 1.5 % of K⁻¹F̄ and std within 5 % of the frequency-domain estimate', () => {
    const sea = irregularSea(spectrum, { count: 200, seed: 12 });
    const loads = new DriftLoads({ database: db, sea });
    const { mean, surgeStd } = run(loads, 3 * 3600 + 600, 600);
    expect(Math.abs(mean[0]! / (loads.mean[0]! / k[0]!) - 1)).toBeLessThan(0.015); // 1.35 % with seed 12
    const estimate = slowDriftStd({ database: db, spectrum, heading: 0, dof: 0, mass: surgeMass, stiffness: k[0]!, damping: b[0]! + db.dampingAt(25, 'surge', 'surge') });
    expect(Math.abs(surgeStd / estimate - 1)).toBeLessThan(0.05); // 4.5 % with seed 12 (one 3 h realisation)
  });
});
