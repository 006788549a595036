import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { parseWamitDrift, readWamit } from '../../src/io/wamit.js';
import { WamitParseError } from '../../src/io/text.js';
import { thrown } from '../helpers/thrown.js';
import type { HydroWarning } from '../../src/warnings.js';

const data = (ext: string): string => readFileSync(new URL(`../../data/barge/barge.${ext}`, import.meta.url), 'utf8');
const reference = JSON.parse(readFileSync(new URL('../fixtures/drift/barge-drift.json', import.meta.url), 'utf8')) as {
  rho: number; g: number; periods: number[]; headings_deg: number[]; surge: number[]; sway: number[]; yaw: number[];
};

/** A WAMIT mean-drift row PER BETA1 BETA2 I |F| phase Re Im. */
const row = (per: number, b1: number, b2: number, i: number, re: number, im = 0) =>
  `${per.toExponential(6)} ${b1.toFixed(3)} ${b2.toFixed(3)} ${i} ${Math.hypot(re, im).toExponential(6)} ${((Math.atan2(im, re) * 180) / Math.PI).toFixed(3)} ${re.toExponential(6)} ${im.toExponential(6)}`;

describe('WAMIT .8 / .9 mean drift', () => {
  it('round trip: nondimensional rows written with ρ g L (forces) and ρ g L² (moments) read back as the dimensional values', () => {
    const rho = 1000;
    const g = 10;
    const ulen = 3;
    // Dimensional loads per unit amplitude squared, per (period, heading, dof) for 6 DOFs (.9 style).
    const periods = [8, 12];
    const headings = [0, 90];
    const value = (ip: number, ih: number, dof: number) => (ip + 1) * 1000 + (ih + 1) * 100 + dof * 7 - 20;
    const lines = ['Mean drift forces, pressure integration'];
    for (let ip = periods.length - 1; ip >= 0; ip--) {
      for (let ih = 0; ih < headings.length; ih++) {
        for (let dof = 0; dof < 6; dof++) {
          const scale = rho * g * ulen ** (dof < 3 ? 1 : 2);
          lines.push(row(periods[ip]!, headings[ih]!, headings[ih]!, dof + 1, value(ip, ih, dof) / scale));
        }
        // A bidirectional row, complex, which the reader skips.
        lines.push(row(periods[ip]!, headings[ih]!, headings[1 - ih]!, 1, 0.5, 0.25));
      }
    }
    const parsed = parseWamitDrift(lines.join('\r\n'), { rho, g, ulen, fileName: 'case.9' });
    expect(Array.from(parsed.periods)).toEqual(periods);
    expect(Array.from(parsed.headings)).toEqual([0, Math.PI / 2]);
    expect(parsed.dofCount).toBe(6);
    expect(parsed.bidirectionalRows).toBe(4);
    for (let ip = 0; ip < 2; ip++) {
      for (let ih = 0; ih < 2; ih++) {
        for (let dof = 0; dof < 6; dof++) expect(parsed.values[(ip * 2 + ih) * 6 + dof]! / value(ip, ih, dof) - 1).toBeCloseTo(0, 6);
      }
    }
  });

  it('readWamit puts the barge .8 (Capytaine far field) on the database grid: equal to the generator\'s SI values', () => {
    const db = readWamit({ '1': data('1'), '3': data('3'), hst: data('hst'), '8': data('8') }, { baseName: 'barge' });
    expect(db.hasMeanDrift).toBe(true);
    expect(db.meanDriftData!.method).toBe('far-field');
    const nH = reference.headings_deg.length;
    expect(Array.from(db.headings, (h) => Math.round((h * 180) / Math.PI))).toEqual(reference.headings_deg);
    let checked = 0;
    reference.periods.forEach((period, ip) => {
      const iP = db.periodIndex(period);
      for (let ih = 0; ih < nH; ih++) {
        const drift = db.meanDrift(iP, ih);
        const r = ip * nH + ih;
        // 7 significant digits in the .8 file.
        for (const [got, want] of [[drift.surge, reference.surge[r]!], [drift.sway, reference.sway[r]!], [drift.yaw, reference.yaw[r]!]] as const) {
          expect(Math.abs(got - want)).toBeLessThanOrEqual(1e-6 * Math.abs(want) + 1e-9);
          checked++;
        }
      }
    });
    expect(checked).toBe(23 * 8 * 3);
  });

  it('the barge drift is physical: short-wave limits ½ρgA²B (head seas, within 5 %) and ½ρgA²L (beam seas, from below, within 8 % at 3 s), antisymmetries, no drift in long waves', () => {
    const db = readWamit({ '1': data('1'), '3': data('3'), '8': data('8') });
    const rhoG = reference.rho * reference.g;
    const iP = db.periodIndex(4); // λ = 25 m, a quarter of the barge length
    const head = db.meanDrift(iP, db.headingIndex(0));
    const beam = db.meanDrift(iP, db.headingIndex(Math.PI / 2));
    expect(Math.abs(head.surge / (0.5 * rhoG * 20) - 1)).toBeLessThan(0.05);
    // Beam seas: ½ρgA²L is the limit kT → ∞ (full reflection); with the 5 m draft some energy still passes below the
    // hull (kT = 1.26 at 4 s, 2.24 at 3 s): below the limit, and closer to it at 3 s than at 4 s.
    const beamAt = (period: number): number => db.meanDrift(db.periodIndex(period), db.headingIndex(Math.PI / 2)).sway / (0.5 * rhoG * 100);
    expect(beamAt(4)).toBeLessThan(beamAt(3));
    expect(beamAt(3)).toBeLessThan(1);
    expect(beamAt(3)).toBeGreaterThan(0.92);
    const following = db.meanDrift(iP, db.headingIndex(Math.PI));
    expect(following.surge / head.surge).toBeCloseTo(-1, 2);
    expect(Math.abs(head.sway)).toBeLessThan(1e-6 * head.surge);
    const long = db.meanDrift(db.periodIndex(25), db.headingIndex(0));
    expect(Math.abs(long.surge)).toBeLessThan(1e-3 * head.surge);
  });

  it('prefers .8 over .9 unless asked, and warns about database pairs without drift rows', () => {
    const text8 = [row(10, 0, 0, 1, 1), row(10, 0, 0, 2, 0), row(10, 0, 0, 6, 0)].join('\n');
    const text9 = [row(10, 0, 0, 1, 2), row(10, 0, 0, 3, 5)].join('\n');
    const one = [10, 12].flatMap((period) => [1, 2, 3, 4, 5, 6].map((i) => `${period} ${i} ${i} 1 1`)).join('\n');
    const three = ['10 0 1 1 0 1 0', '10 90 1 1 0 1 0', '12 0 1 1 0 1 0', '12 90 1 1 0 1 0'].join('\n');
    const warnings: HydroWarning[] = [];
    const db = readWamit({ '1': one, '3': three, '8': text8, '9': text9 }, { onWarning: (w) => warnings.push(w) });
    expect(db.meanDriftLoads(0, 0)[0]).toBeCloseTo(1025 * 9.81, 6);
    expect(warnings.map((w) => w.code)).toContain('wamit.rows-missing');
    expect(warnings.find((w) => w.code === 'wamit.rows-missing')!.message).toBe('WAMIT.8: 3 of 4 (period, heading) pairs of the database have no mean drift rows (period 10 s, heading 90.000°; period 12 s, heading 0.000°; period 12 s, heading 90.000°); their drift is taken as zero.');
    const pressure = readWamit({ '1': one, '3': three, '8': text8, '9': text9 }, { meanDriftFile: '9' });
    expect(pressure.meanDriftData!.method).toBe('pressure');
    expect(pressure.meanDriftLoads(0, 0)[2]).toBeCloseTo(5 * 1025 * 9.81, 6);
  });

  it('exact parse errors: file, line, column and reason', () => {
    const good = row(10, 0, 0, 1, 1);
    const cases: [string, string, number | undefined][] = [
      [`${good}\n10 0 0 2 1 0 1`, 'drift.8, line 2: the last row has 7 columns, expected 8 (PER BETA1 BETA2 I |F| phase Re F Im F): the file looks truncated; export it again or delete the incomplete row.', undefined],
      [`${good}\n10 0 0 2 1 0 x 0\n${good}`, "drift.8, line 2: column 7 (Re F) is 'x', not a finite number; expected columns PER BETA1 BETA2 I |F| phase Re F Im F.", 14],
      [`${good}\n10 0 0 1.5 1 0 1 0`, "drift.8, line 2: column 4 (I) is '1.5'; a DOF index must be a positive integer (1..6N, at most 600: 100 bodies).", 8],
      [`${good}\n${good}`, 'drift.8, line 2: duplicate row for PER 10, BETA 0, I 1 (first given on line 1); remove one of them.', undefined],
      [`-1 0 0 1 1 0 1 0`, 'drift.8, line 1: column 1 (PER) is -1; mean drift needs a positive period or frequency.', 1],
      ['title only', 'drift.8: no data rows (PER BETA1 BETA2 I |F| phase Re Im) found; is this a WAMIT .8 or .9 mean drift file?', undefined],
      [row(10, 0, 90, 1, 1), 'drift.8: all 1 rows are bidirectional (BETA1 ≠ BETA2); mean drift needs the unidirectional rows BETA1 = BETA2.', undefined],
    ];
    for (const [text, message, column] of cases) {
      const error = thrown(() => parseWamitDrift(text, { fileName: 'drift.8' }), WamitParseError);
      expect(error.message).toBe(message);
      expect(error.fileName).toBe('drift.8');
      expect(error.column).toBe(column);
    }
    // Through readWamit the file is named after the base name, and a .9 with more DOFs than the .1 is refused.
    const one = ['10 1 1 1 1'].join('\n');
    const three = ['10 0 1 1 0 1 0'].join('\n');
    const error = thrown(() => readWamit({ '1': one, '3': three, '9': row(10, 0, 0, 7, 1) }, { baseName: 'ship' }), WamitParseError);
    expect(error.fileName).toBe('ship.9');
    expect(error.message).toBe('ship.9: the file has DOF index 7 but option dofCount is 6; raise dofCount to at least 12.');
  });
});
