/**
 * Irregular sea, linear case: the standard deviations of a 3-hour CumminsModel run of the FPSO in a short-crested
 * JONSWAP sea equal the spectral values of the irregular-sea module (`seaResponseStatistics` over the same seeded
 * components) within 3 %. The transfer function given to it is an independent frequency-domain solve at each
 * component, H(ω, β) = [−ω²(M + A(ω)) + iω(B(ω) + Bᴱ) + C + Cᴱ]⁻¹ X(ω, β), with A, B, X linear in period between the
 * table's periods and X linear in heading.
 */
import { describe, expect, it } from 'vitest';
import { CumminsModel, cos2sSpreading, dofChannels, irregularSea, jonswapSpectrum, seaResponseStatistics, type TransferFunction } from '../../src/index.js';
import { cases } from './cumminsCases.js';
import { report } from '../helpers/report.js';

describe('CumminsModel in an irregular sea', () => {
  it('FPSO, Hs 4 m, Tp 11 s, 150° with cos-2s spreading: 3-hour standard deviations within 3 % of the spectral values', () => {
    const { db, mass, stiffness, damping } = cases().fpso;
    const n = 6;
    const sea = irregularSea(jonswapSpectrum({ hs: 4, tp: 11, gamma: 3.3 }), { seed: 5, heading: (150 * Math.PI) / 180, spreading: cos2sSpreading(10), count: 120 });

    // Independent frequency-domain transfer function.
    const periods = db.periods;
    const lerp = (period: number, get: (ip: number) => number): number => {
      if (period <= periods[0]!) return get(0);
      if (period >= periods[periods.length - 1]!) return get(periods.length - 1);
      let k = 0;
      while (periods[k + 1]! < period) k++;
      const f = (period - periods[k]!) / (periods[k + 1]! - periods[k]!);
      return (1 - f) * get(k) + f * get(k + 1);
    };
    const headings = Array.from(db.headings);
    const excitation = (period: number, heading: number, dof: number): { re: number; im: number } => {
      const h = ((heading % (2 * Math.PI)) + 2 * Math.PI) % (2 * Math.PI);
      let j = 0;
      while (j + 1 < headings.length - 1 && headings[j + 1]! <= h) j++;
      const g = (h - headings[j]!) / (headings[j + 1]! - headings[j]!);
      const x = db.excitationInterleaved();
      const part = (hi: number, c: number): number => lerp(period, (ip) => x[db.excitationOffset(ip, hi) + 2 * dof + c]!);
      return { re: (1 - g) * part(j, 0) + g * part(j + 1, 0), im: (1 - g) * part(j, 1) + g * part(j + 1, 1) };
    };
    const restoring = db.restoringRowMajor();
    const transfer: TransferFunction = (omega, heading, dof) => {
      const period = (2 * Math.PI) / omega;
      // Real 2n×2n form of Z (u + iv) = X.
      const size = 2 * n;
      const a = new Float64Array(size * (size + 1));
      for (let i = 0; i < n; i++) {
        for (let j = 0; j < n; j++) {
          const e = i * n + j;
          const zr = -omega * omega * (mass[i]![j]! + lerp(period, (ip) => db.addedMassRowMajor(ip)[e]!)) + restoring[e]! + stiffness[i]![j]!;
          const zi = omega * (lerp(period, (ip) => db.dampingRowMajor(ip)[e]!) + damping[i]![j]!);
          a[i * (size + 1) + j] = zr;
          a[i * (size + 1) + n + j] = -zi;
          a[(n + i) * (size + 1) + j] = zi;
          a[(n + i) * (size + 1) + n + j] = zr;
        }
        const x = excitation(period, heading, i);
        a[i * (size + 1) + size] = x.re;
        a[(n + i) * (size + 1) + size] = x.im;
      }
      const w = size + 1;
      for (let c = 0; c < size; c++) {
        let p = c;
        for (let r = c + 1; r < size; r++) if (Math.abs(a[r * w + c]!) > Math.abs(a[p * w + c]!)) p = r;
        for (let k = 0; k < w; k++) [a[c * w + k], a[p * w + k]] = [a[p * w + k]!, a[c * w + k]!];
        for (let r = 0; r < size; r++) {
          if (r === c) continue;
          const f = a[r * w + c]! / a[c * w + c]!;
          for (let k = c; k < w; k++) a[r * w + k] -= f * a[c * w + k]!;
        }
      }
      return { re: a[dof * w + size]! / a[dof * w + dof]!, im: a[(n + dof) * w + size]! / a[(n + dof) * w + n + dof]! };
    };
    const spectral = seaResponseStatistics(transfer, sea, dofChannels(6));

    const run = (): Float64Array[] => {
      const model = new CumminsModel({ database: db, mass, externalStiffness: stiffness, externalDamping: damping, waves: sea, rampDuration: 60 });
      model.advance(300);
      const samples = 10800 * 2;
      const records = Array.from({ length: n }, () => new Float64Array(samples));
      for (let k = 0; k < samples; k++) {
        model.advance(0.5);
        for (let d = 0; d < n; d++) records[d]![k] = model.pose[d]!;
      }
      return records;
    };
    const records = run();
    for (const dof of [0, 1, 2, 3, 4, 5]) {
      const r = records[dof]!;
      let mean = 0;
      for (const v of r) mean += v / r.length;
      let variance = 0;
      for (const v of r) variance += (v - mean) ** 2 / r.length;
      const std = Math.sqrt(variance);
      report(`DOF ${dof}: time domain ${std.toExponential(4)}, spectral ${spectral[dof]!.rms.toExponential(4)}, ratio ${(std / spectral[dof]!.rms).toFixed(4)}`);
      expect(Math.abs(std / spectral[dof]!.rms - 1), `DOF ${dof}`).toBeLessThan(0.03);
    }
  });
});
