// Issue 16, "Synthetic truth": records synthesised from known JONSWAP seas (Hs 1–5 m, Tp 6–16 s, headings every 30°,
// zero and forward speed, cos^{2s} spreading, s 2–10) through the PSV's closed-form RAOs and the FPSO's BEM RAOs, with
// 5 % sensor noise and 20-minute windows (2 Hz), read back by estimateSeaState from the measured motions (the PSV's
// heave, roll and pitch, the only DOFs of the closed-form model; all six DOFs of the FPSO, whose 316 m hull hardly
// heaves, rolls or pitches in 6–8 s waves, so that its surge, sway and yaw carry much of the information).
//
// The issue asks Hs within 10 %, Tp within 10 %, mean heading within 15° (the 180° ambiguity resolved by roll/pitch).
// The truth of a 20-minute record is the sea state it realised, not the nominal spectrum it was drawn from: the
// record's own Hs (4σ of the synthesised wave elevation at the ship, noise variance removed) differs from the nominal
// Hs by the sampling variability of a finite record. For a Gaussian sea of encountered spectrum S(ω_e) over a
// duration T the sample variance m̂0 has var m̂0 ≈ (2π/T) ∫S² dω_e, so
//   σ(Ĥs)/Hs ≈ ½ √(2π ∫S² dω_e / (T m0²)) = √(π / (2 T B)),  B = m0² / ∫S² dω_e (the spectral bandwidth, rad/s),
// and for the synthesised sea (components of fixed amplitudes aᵢ, random phases, encounter frequencies ωᵢ) exactly
//   σ(m̂0)² = ½ Σ_{i<j} aᵢ² aⱼ² sinc²((ωᵢ − ωⱼ) T / 2),  m0 = Σ aᵢ²/2,
// which tends to the former for dense components (hsSamplingSpread in vessels.ts). For these cases it is 3–8 % of Hs: long
// narrow seas fill few of the 2π/T-wide frequency bins a 20-minute record resolves.
// Every case therefore asks Hs within 10 % of the realised Hs (the bound, against the record's truth), and,
// against the nominal Hs, within 3 standard deviations of the sampling spread and the estimate's own standard error
// combined; over all cases the realised Hs must scatter about the nominal Hs as the formula says and the estimates
// must be unbiased against the nominal Hs.
//
// The cases [Hs m, Tp s, heading °, U m/s, seed, s] were drawn at random once (Python random.uniform / randrange,
// unseeded, 17 Dec 2026; the third draw) and are fixed here; none of them was used to tune the estimator (nor was the
// estimator changed when the realised-Hs criterion replaced the earlier "20 of 24 within 10 %").
// Tuning cases: five PSV cases with s = 4 ([3, 9, 150, 0, 5], [2, 12, 60, 0, 6], [4, 8, 30, 5, 7], [1.5, 14, 240, 5, 8],
// [2.5, 7, 330, 0, 9]); then two earlier random draws of 24 cases each, made the same way (PSV headings 0 … 330° with
// U alternating 0 / 5 m/s, FPSO with U = 2 m/s at every second or third heading), whose failures (21 and then 17 of 24
// within all bounds) led to the reweighted least squares, the γ prior and its weight, uniform frequency bins in the
// synthesis and all six DOFs for the FPSO. Their seeds: PSV 1888332497, 1250659634, 986045791, 1724333462, 1286852198,
// 775599592, 1783000926, 466386781, 1507413865, 1584450532, 288959973, 1262510436 and 554615782, 1795767406,
// 1787753646, 1676990976, 1829747329, 1120531322, 610076079, 1238509329, 72457003, 464445492, 1178656436, 431896786;
// FPSO 1443660016, 1755409330, 428707577, 463204602, 22196763, 237591832, 1729981530, 47272551, 1819602819, 97930287,
// 500879063, 1076958329 and 435465392, 784385273, 771910349, 222447471, 1804841323, 836541661, 2125537428, 1363199471,
// 1633760249, 2022997225, 1399165886, 1143226666.
import { describe, expect, it } from 'vitest';
import { estimateSeaState } from '../../src/twin/estimate.js';
import { synthesizeMeasurements } from '../../src/twin/synthesize.js';
import type { DofName, RaoTable } from '../../src/index.js';
import { report } from '../helpers/report.js';
import { fpsoTable, hsSamplingSpread, psvTable, realisedHs } from './vessels.js';

type Case = [hs: number, tp: number, headingDeg: number, speed: number, seed: number, spreading: number];

const PSV: Case[] = [
  [3.07, 14.2, 0, 0, 1022253822, 4.9],
  [2.82, 13.2, 30, 5, 1888798585, 2.5],
  [4.51, 6.4, 60, 0, 1167993824, 5.3],
  [3.65, 15.5, 90, 5, 1658672114, 5.8],
  [2.64, 12.6, 120, 0, 130307363, 6.1],
  [2.39, 9.0, 150, 5, 1666403520, 2.9],
  [1.75, 15.7, 180, 0, 1962810963, 9.9],
  [2.81, 14.4, 210, 5, 1436355176, 4.6],
  [3.9, 15.1, 240, 0, 102318053, 3.5],
  [1.44, 15.8, 270, 5, 541853124, 2.9],
  [1.73, 10.0, 300, 0, 475911645, 2.7],
  [4.26, 12.1, 330, 5, 6428085, 5.6],
];
const FPSO: Case[] = [
  [3.53, 9.1, 0, 0, 1364860907, 4.6],
  [3.61, 8.2, 30, 2, 1692338772, 4.1],
  [2.72, 10.0, 60, 0, 481194215, 5.6],
  [1.75, 10.1, 90, 2, 1949922744, 3.1],
  [2.65, 12.6, 120, 0, 604600568, 3.6],
  [1.0, 9.2, 150, 2, 1342696729, 9.9],
  [3.66, 7.7, 180, 0, 396265697, 5.6],
  [3.77, 14.1, 210, 2, 1068561445, 3.5],
  [4.23, 7.0, 240, 0, 924007730, 9.2],
  [4.84, 12.3, 270, 2, 2118482715, 9.2],
  [1.62, 11.5, 300, 0, 758710924, 7.4],
  [2.09, 10.8, 330, 2, 533045939, 9.1],
];

const DEG = Math.PI / 180;
const DURATION = 1200;
const angleError = (a: number, b: number): number => Math.abs((((a - b) % (2 * Math.PI)) + 3 * Math.PI) % (2 * Math.PI) - Math.PI);

interface Outcome { label: string; nominal: number; realised: number; estimate: number; spread: number; standardError: number }
const outcomes: Outcome[] = [];

function check(table: RaoTable, [hs, tp, headingDeg, speed, seed, spreading]: Case, dofs: readonly DofName[]): void {
  const record = synthesizeMeasurements(table, { hs, tp, heading: headingDeg * DEG, spreading, speed, seed, duration: DURATION, sampleInterval: 0.5, noise: 0.05 });
  const channels = Object.fromEntries(dofs.map((d) => [d, record.channels[d]]));
  const estimate = estimateSeaState({ time: record.time, channels }, table, { speed, directional: false });
  const realised = realisedHs(record);
  const spread = hsSamplingSpread(record.truth.sea, speed, DURATION);
  const label = `${hs} m ${tp} s ${headingDeg}° ${speed} m/s: realised Hs ${realised.toFixed(2)} m (σ ${(100 * spread).toFixed(1)} %) → Hs ${estimate.hs.toFixed(2)} ± ${estimate.uncertainty.hs.toFixed(2)} m, Tp ${estimate.tp.toFixed(2)} s, heading ${(estimate.heading / DEG).toFixed(1)}°`;
  report(label);
  outcomes.push({ label, nominal: hs, realised, estimate: estimate.hs, spread, standardError: estimate.uncertainty.hs / estimate.hs });
  // the bounds, Hs against the sea state the record realised
  expect(Math.abs(estimate.hs / realised - 1), label).toBeLessThan(0.1);
  expect(Math.abs(estimate.tp / tp - 1), label).toBeLessThan(0.1);
  expect(angleError(estimate.heading, headingDeg * DEG) / DEG, label).toBeLessThan(15);
  // the record realises the nominal sea within its sampling spread
  expect(Math.abs(realised / hs - 1), label).toBeLessThan(3 * spread);
  // against the nominal Hs: sampling spread and the estimate's standard error combined
  expect(Math.abs(estimate.hs / hs - 1), label).toBeLessThan(3 * Math.hypot(spread, estimate.uncertainty.hs / estimate.hs));
  // roll and pitch tell the mirrored headings apart: none fits nearly as well
  expect(estimate.diagnostics.headingAmbiguous, label).toBe(false);
}

describe('estimateSeaState reads the sea back from the PSV (closed-form RAOs)', () => {
  const tables = new Map<number, RaoTable>();
  for (const c of PSV) {
    it(`Hs ${c[0]} m, Tp ${c[1]} s, β ${c[2]}°, U ${c[3]} m/s, s ${c[5]}`, () => {
      if (!tables.has(c[3])) tables.set(c[3], psvTable(c[3]));
      check(tables.get(c[3])!, c, ['heave', 'roll', 'pitch']);
    }, 120_000);
  }
});

describe('estimateSeaState reads the sea back from the FPSO (BEM RAOs, data/fpso; the BEM RAOs are used unchanged under way)', () => {
  let table: RaoTable | undefined;
  for (const c of FPSO) {
    it(`Hs ${c[0]} m, Tp ${c[1]} s, β ${c[2]}°, U ${c[3]} m/s, s ${c[5]}`, () => {
      table ??= fpsoTable();
      check(table, c, ['surge', 'sway', 'heave', 'roll', 'pitch', 'yaw']);
    }, 120_000);
  }
});

describe('over all cases', () => {
  it('the realised Hs scatter about the nominal Hs as the sampling spread predicts, and the estimates are unbiased against the nominal Hs', () => {
    expect(outcomes.length, 'every case ran').toBe(PSV.length + FPSO.length);
    const n = outcomes.length;
    // z = (realised/nominal − 1)/σ: its RMS over 24 independent records is 1 within about ±0.3 (χ² with 24 degrees of freedom: 0.55 … 1.45 holds 99.8 %)
    const rmsZ = Math.sqrt(outcomes.reduce((sum, o) => sum + ((o.realised / o.nominal - 1) / o.spread) ** 2, 0) / n);
    expect(rmsZ, outcomes.map((o) => o.label).join('; ')).toBeGreaterThan(0.55);
    expect(rmsZ).toBeLessThan(1.45);
    // mean error against the nominal Hs within 3 standard errors of the mean of independent cases
    const bias = outcomes.reduce((sum, o) => sum + (o.estimate / o.nominal - 1), 0) / n;
    const sigma = Math.sqrt(outcomes.reduce((sum, o) => sum + o.spread ** 2 + o.standardError ** 2, 0) / n);
    expect(Math.abs(bias)).toBeLessThan((3 * sigma) / Math.sqrt(n));
  });
});
