// The closed-form model against Capytaine (BEM) RAOs of the 100 × 20 × 5 m box barge in data/barge
// (WAMIT .4 format, e^{+iωt}, phase a lead relative to the crest at the body origin, as here). Jensen's
// heave/pitch model *is* a box, so for λ/L ≳ 1.5 it must agree in modulus and, above all, in phase.
import { readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { describe, it, expect } from 'vitest';
import { jensenMotions, type Complex, type JensenHullParams } from '../../src/index.js';

const file = fileURLToPath(new URL('../../data/barge/barge.4', import.meta.url));

/** (period, heading°, dof 1..6) → complex RAO, parsed independently of the library's WAMIT reader. */
function readDotFour(path: string): Map<string, Complex> {
  const table = new Map<string, Complex>();
  for (const line of readFileSync(path, 'utf8').split('\n')) {
    const f = line.trim().split(/\s+/).map((s) => Number(s.replace(/D/i, 'E')));
    if (f.length < 7 || f.some((v) => Number.isNaN(v))) continue;
    table.set(`${f[0]}|${f[1]}|${f[2]}`, { re: f[5] as number, im: f[6] as number });
  }
  return table;
}

// Barge: KB = T/2 = 2.5 m, BM = B²/(12T) = 6.667 m, KG = 6 m (README) → GMt = 3.167 m; roll radius 7 m.
const barge: JensenHullParams = {
  length: 100,
  beam: 20,
  draft: 5,
  blockCoefficient: 1,
  waterplaneCoefficient: 1,
  gmt: 2.5 + 400 / 60 - 6,
  rollRadiusOfGyration: 7,
};

const phaseDeg = (z: Complex): number => (Math.atan2(z.im, z.re) * 180) / Math.PI;
const phaseGap = (a: Complex, b: Complex): number => Math.abs(((phaseDeg(a) - phaseDeg(b) + 540) % 360) - 180);
const abs = (z: Complex): number => Math.hypot(z.re, z.im);

describe('jensenMotions vs Capytaine box-barge RAOs', () => {
  const bem = readDotFour(file);
  const at = (period: number, heading: number, dof: number): Complex => {
    const z = bem.get(`${period}|${heading}|${dof}`);
    if (!z) throw new Error(`no BEM value for T = ${period} s, β = ${heading}°, dof ${dof}`);
    return z;
  };

  it('heave and pitch in head, following and oblique seas for λ/L ≥ 1.5 (T ≥ 10 s): modulus and phase', () => {
    let worstHeave = 0;
    let worstPitch = 0;
    let worstPhase = 0;
    for (const heading of [0, 45, 135, 180, 225, 315]) {
      for (const period of [10, 12, 14, 16, 20, 25]) {
        const m = jensenMotions(barge, { omega: (2 * Math.PI) / period, heading: (heading * Math.PI) / 180 });
        const heave = at(period, heading, 3);
        const pitch = at(period, heading, 5);
        worstHeave = Math.max(worstHeave, Math.abs(abs(m.heave) - abs(heave)));
        worstPitch = Math.max(worstPitch, Math.abs(abs(m.pitch) / abs(pitch) - 1));
        worstPhase = Math.max(worstPhase, phaseGap(m.heave, heave), phaseGap(m.pitch, pitch));
      }
    }
    // measured: heave 0.068 (β = 135°, T = 10 s: the paper's "heave too small"), pitch 6.3 %, phase 8.8°
    expect(worstHeave).toBeLessThan(0.08); // per metre of wave amplitude
    expect(worstPitch).toBeLessThan(0.1);
    expect(worstPhase).toBeLessThan(10); // degrees; a sign error would be 180
  });

  it('beam-sea heave for T ≥ 12 s', () => {
    for (const period of [12, 14, 16, 20, 25]) {
      const m = jensenMotions(barge, { omega: (2 * Math.PI) / period, heading: Math.PI / 2 });
      expect(Math.abs(abs(m.heave) - abs(at(period, 90, 3)))).toBeLessThan(0.05);
      expect(phaseGap(m.heave, at(period, 90, 3))).toBeLessThan(5);
    }
  });

  it('roll has the BEM phase (with the wave slope) above resonance, for waves from starboard and port', () => {
    for (const heading of [90, 135, 270, 225]) {
      for (const period of [14, 16, 20, 25]) {
        const m = jensenMotions(barge, { omega: (2 * Math.PI) / period, heading: (heading * Math.PI) / 180 });
        expect(phaseGap(m.roll, at(period, heading, 4))).toBeLessThan(20);
      }
    }
  });
});
