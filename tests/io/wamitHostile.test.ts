// Values and indices out of range in WAMIT files (issue 24): a DOF index beyond 600 (100 bodies), a heading beyond
// ±360°, a first column whose period is not finite, and a value or ULEN that overflows once dimensional are each a
// WamitParseError naming the file and the line — never a bare RangeError or Infinity in the data.
import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { parseWamit1, parseWamit3, parseWamit4, parseWamitDrift, parseWamitHst, parseWamitMmx, WamitParseError } from '../../src/index.js';
import { thrown } from '../helpers/thrown.js';

const data = (ext: string): string => readFileSync(new URL(`../../data/barge/barge.${ext}`, import.meta.url), 'utf8');

/** A mean-drift row PER BETA1 BETA2 I |F| phase Re Im (as text, so values may be any token). */
const drift = (per: string, beta: string, i: string, re: string, beta2 = beta): string => `${per} ${beta} ${beta2} ${i} 1.0 0.0 ${re} 0.0`;
const DRIFT_OK = [drift('8.0', '0.0', '1', '2.5'), drift('8.0', '0.0', '2', '0.5'), drift('8.0', '0.0', '6', '0.1')];

function refused(run: () => unknown): WamitParseError {
  return thrown(run, WamitParseError);
}

describe('parseWamitDrift: indices, headings and values out of range', () => {
  it('reads the good rows to finite dimensional values (ρ g L for forces, ρ g L² for moments)', () => {
    const d = parseWamitDrift(DRIFT_OK.join('\n'), { rho: 1000, g: 10, ulen: 2 });
    expect(Array.from(d.values.subarray(0, 6))).toEqual([2.5 * 1000 * 10 * 2, 0.5 * 1000 * 10 * 2, 0, 0, 0, 0.1 * 1000 * 10 * 4]);
  });
  it('a DOF index of 2147483648 is refused naming line and column (was a bare RangeError)', () => {
    const e = refused(() => parseWamitDrift([...DRIFT_OK, drift('8.0', '0.0', '2147483648', '1.0')].join('\n'), { fileName: 'big.8' }));
    expect([e.code, e.line, e.column]).toEqual(['wamit.parse', 4, 13]);
    expect(e.message).toBe("big.8, line 4: column 4 (I) is '2147483648'; a DOF index must be a positive integer (1..6N, at most 600: 100 bodies).");
    // 600 (100 bodies) is the largest index read.
    expect(parseWamitDrift(drift('8.0', '0.0', '600', '1.0')).dofCount).toBe(600);
  });
  it('BETA = 1e308 (a heading of Infinity rad) and BETA = 720 are refused; −180° and 360° are read', () => {
    for (const beta of ['1e308', '720', '-360.5']) {
      const e = refused(() => parseWamitDrift([...DRIFT_OK, drift('8.0', beta, '1', '1.0')].join('\n'), { fileName: 'beta.8' }));
      expect([e.code, e.line]).toEqual(['wamit.parse', 4]);
      expect(e.message).toBe(`beta.8, line 4: column 2 (BETA) is ${Number(beta)}°; a wave heading lies within ±360°.`);
    }
    const both = parseWamitDrift([drift('8.0', '-180', '1', '1.0'), drift('8.0', '360', '1', '2.0')].join('\n'));
    expect(Array.from(both.headings)).toEqual([-Math.PI, 2 * Math.PI]);
    // BETA2 of a bidirectional row is checked too.
    expect(refused(() => parseWamitDrift([...DRIFT_OK, drift('8.0', '0.0', '1', '1.0', '1e308')].join('\n'))).message).toContain('column 3 (BETA) is 1e+308°');
  });
  it('Re F = 1e306 and ULEN = 1e200 overflow once dimensional: wamit.overflow naming the line', () => {
    const big = refused(() => parseWamitDrift([...DRIFT_OK, drift('8.0', '0.0', '3', '1e306')].join('\n'), { fileName: 'f.8' }));
    expect([big.code, big.line]).toEqual(['wamit.overflow', 4]);
    expect(big.message).toBe('f.8, line 4: Re F = 1e+306 is Infinity once dimensional (× 1.006e+4 from ρ, g, ULEN and ω): the value or the length scale ULEN is out of range.');
    const ulen = refused(() => parseWamitDrift(DRIFT_OK.join('\n'), { fileName: 'f.8', ulen: 1e200 }));
    expect([ulen.code, ulen.line]).toEqual(['wamit.overflow', 3]); // the moment row (ULEN²); the forces are finite
    const omega = refused(() => parseWamitDrift(drift('1e-320', '0.0', '1', '1.0'), { fileName: 'f.8', firstColumn: 'omega' }));
    expect(omega.message).toBe('f.8, line 1: column 1 is 1e-320 (omega), a period of Infinity s: not a positive, finite period.');
  });
});

describe('the other WAMIT readers: the same class', () => {
  it('.1: A or B of 1e306, ULEN 1e100 (ULEN⁵ overflows), a DOF index 2147483648 and ω = 1e-320 are refused naming the line', () => {
    const text = data('1');
    const lines = text.split('\n');
    const at = lines.findIndex((l) => /^\s*3\.000000E\+00\s+3\s+3\s/.test(l));
    const tokens = lines[at]!.trim().split(/\s+/);
    for (const column of [3, 4]) {
      const bad = [...lines];
      bad[at] = tokens.map((t, k) => (k === column ? '1.0E+306' : t)).join(' ');
      const e = refused(() => parseWamit1(bad.join('\n'), { fileName: 'barge.1' }));
      expect([e.code, e.line]).toEqual(['wamit.overflow', at + 1]);
      expect(e.message).toContain(column === 3 ? 'A(3,3) = 1e+306 is Infinity once dimensional' : 'B(3,3) = 1e+306 is Infinity once dimensional');
    }
    expect(refused(() => parseWamit1(text, { ulen: 1e100 })).code).toBe('wamit.overflow');
    expect(refused(() => parseWamit1(`${text}\n3.0 2147483648 1 1.0 1.0`)).message).toContain("column 2 (I) is '2147483648'");
    expect(refused(() => parseWamit1('1e-320 1 1 1.0 1.0', { firstColumn: 'omega' })).message).toContain('a period of Infinity s');
    expect(() => parseWamit1(text, { dofCount: 6e9 })).toThrow(/option dofCount must be a positive multiple of 6 \(6 per body\) up to 600/);
  });
  it('.3 and .4: Re X = 1e306, BETA = 1e308 and a HAMS .4 whose ρg scaling overflows are refused naming the line', () => {
    const row = (beta: string, re: string) => `8.0 ${beta} 3 1.0 0.0 ${re} 0.0`;
    const x = refused(() => parseWamit3([row('0.0', '1.0'), row('90.0', '1e306')].join('\n'), { fileName: 'x.3' }));
    expect([x.code, x.line]).toEqual(['wamit.overflow', 2]);
    expect(x.message.startsWith('x.3, line 2: Re X = 1e+306 is Infinity once dimensional')).toBe(true);
    const beta = refused(() => parseWamit3([row('0.0', '1.0'), row('1e308', '1.0')].join('\n'), { fileName: 'x.3' }));
    expect([beta.code, beta.line]).toEqual(['wamit.parse', 2]);
    const hams = refused(() => parseWamit4(row('0.0', '1e306'), { fileName: 'Buoy.4', producer: 'hams', rho: 1025, g: 9.80665 }));
    expect([hams.code, hams.line]).toEqual(['wamit.overflow', 1]);
    // The HAMS correction itself is unchanged: (re, im) → ρg (im, −re).
    const four = parseWamit4('8.0 0.0 3 1.0 0.0 2.0 0.5', { producer: 'hams', rho: 1000, g: 10 });
    expect(Array.from(four.values.subarray(4, 6))).toEqual([0.5 * 1e4, -2 * 1e4]);
    expect(Array.from(parseWamit4('8.0 0.0 3 1.0 0.0 1e306 0.0').values.subarray(4, 6))).toEqual([1e306, 0]); // .4 translations have no scale
  });
  it('.hst: C = 1e306 overflows (wamit.overflow, line); .mmx: an index beyond 600, a body number beyond 100 bodies and a Length scale of 1e200 are refused', () => {
    const hst = refused(() => parseWamitHst('3 3 1.0\n4 4 1e306\n', { fileName: 'b.hst' }));
    expect([hst.code, hst.line]).toEqual(['wamit.overflow', 2]);
    const index = refused(() => parseWamitMmx('I J Mass Damping Stiffness\n99999999999 1 1.0 0.0 0.0\n', { fileName: 'b.mmx' }));
    expect(index.line).toBe(2);
    expect(index.message).toBe('b.mmx, line 2: DOF indices I and J must be positive integers (1..6N, at most 600: 100 bodies), got 99999999999 and 1.');
    const body = refused(() => parseWamitMmx('body N = 2147483647\nI J Mass Damping Stiffness\n1 1 1.0 0.0 0.0\n', { fileName: 'b.mmx' }));
    expect(body.message).toContain('(body 2147483647)');
    const scaled = refused(() => parseWamitMmx('Length scale: 1e200\nI J MASS(I,J)/RHO\n4 4 2.0\n', { fileName: 'b.mmx' }));
    expect([scaled.code, scaled.line]).toEqual(['wamit.overflow', 3]);
    // A normalized table at a sane scale: M44 = M̄ ρ L⁵.
    expect(parseWamitMmx('Length scale: 2\nI J MASS(I,J)/RHO\n4 4 2.0\n', { rho: 1000 }).mass![3]![3]).toBe(2 * 1000 * 32);
  });
});
