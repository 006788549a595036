import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { parseFortranNumber } from '../../src/io/text.js';
import { parseWamit1, parseWamit3, parseWamit4, parseWamitHst, raoTableFromWamit4, readWamit, WamitParseError, type HydroWarning } from '../../src/index.js';
import { thrown } from '../helpers/thrown.js';

const fixture = (name: string): string => readFileSync(new URL(`../fixtures/wamit/${name}`, import.meta.url), 'utf8');
const data = (name: string, ext: string): string => readFileSync(new URL(`../../data/${name}/${name}.${ext}`, import.meta.url), 'utf8');


/** A deterministic shuffle (LCG), so the test is reproducible. */
function shuffled<T>(items: T[]): T[] {
  const out = [...items];
  let seed = 12345;
  for (let i = out.length - 1; i > 0; i--) {
    seed = (seed * 1103515245 + 12345) % 2147483648;
    const j = seed % (i + 1);
    [out[i], out[j]] = [out[j]!, out[i]!];
  }
  return out;
}

describe('Fortran numbers', () => {
  it('reads E, D, lower-case and letterless three-digit exponents', () => {
    expect(parseFortranNumber('1.5E+01')).toBe(15);
    expect(parseFortranNumber('1.5D+01')).toBe(15);
    expect(parseFortranNumber('-2.5d-1')).toBe(-0.25);
    expect(parseFortranNumber('0.15+002')).toBe(15);
    expect(parseFortranNumber('0.123-100')).toBe(0.123e-100);
    expect(parseFortranNumber('.5')).toBe(0.5);
    expect(Number.isNaN(parseFortranNumber('1.2.3'))).toBe(true);
    expect(Number.isNaN(parseFortranNumber('abc'))).toBe(true);
  });
  it('a .3 file with D exponents, header and blank lines and rows out of order', () => {
    const x = parseWamit3(fixture('fortran-d.3'), { rho: 1, g: 1 });
    expect(Array.from(x.periods)).toEqual([8, 10]);
    expect(Array.from(x.headings)).toEqual([0]);
    // (period 8, heading 0): surge −1, heave 0.5; (period 10): surge 2i, heave 1. Sway etc. missing → 0.
    expect(Array.from(x.values.subarray(0, 6))).toEqual([-1, 0, 0, 0, 0.5, 0]);
    expect(Array.from(x.values.subarray(12, 18))).toEqual([0, 2, 0, 0, 1, 0]);
  });
});

describe('whole reference files survive reordering, CRLF, D exponents and headers', () => {
  it('side-by-side .1/.3/.hst: shuffled rows, CRLF, D exponents and a header give the same database', () => {
    const mangle = (text: string, title: string): string => [title, '', ...shuffled(text.split('\n').filter((l) => l.trim() !== '')).map((l) => l.replace(/E([+-])/g, 'D$1'))].join('\r\n');
    const plain = readWamit({ '1': data('side-by-side', '1'), '3': data('side-by-side', '3'), hst: data('side-by-side', 'hst') });
    const mangled = readWamit({ '1': mangle(data('side-by-side', '1'), ' PER I J A B'), '3': mangle(data('side-by-side', '3'), ' WAMIT .3'), hst: mangle(data('side-by-side', 'hst'), 'I J C') });
    expect(Array.from(mangled.periods)).toEqual(Array.from(plain.periods));
    expect(Array.from(mangled.headings)).toEqual(Array.from(plain.headings));
    expect(Array.from(mangled.excitationInterleaved())).toEqual(Array.from(plain.excitationInterleaved()));
    for (let ip = 0; ip < plain.periods.length; ip += 5) expect(mangled.addedMass(ip)).toEqual(plain.addedMass(ip));
    expect(mangled.restoring).toEqual(plain.restoring);
  });
  it('missing pairs are zero: the .hst of side-by-side has no body-to-body rows', () => {
    const c = parseWamitHst(data('side-by-side', 'hst'));
    expect(c.dofCount).toBe(12);
    expect(c.restoring[2 * 12 + 8]).toBe(0);
    expect(c.restoring[8 * 12 + 8]).toBeGreaterThan(0);
  });
});

describe('headings that are not on a regular grid', () => {
  it('are sorted and interpolated linearly on the circle, with wrap-around 330° → 0°', () => {
    const table = raoTableFromWamit4(parseWamit4(fixture('irregular-headings.4')));
    expect(Array.from(table.headings, (h) => Math.round((h * 180) / Math.PI))).toEqual([0, 30, 100, 330]);
    const omega = (2 * Math.PI) / 10;
    const deg = Math.PI / 180;
    expect(table.interpolate(omega, 65 * deg, 2).re).toBeCloseTo(2, 12); // halfway 30° (1) → 100° (3)
    expect(table.interpolate(omega, 345 * deg, 2).re).toBeCloseTo(1.5, 12); // halfway 330° (2) → 360° (1)
    expect(table.interpolate(omega, -15 * deg, 2).re).toBeCloseTo(1.5, 12); // the same heading, negative
    expect(table.interpolate(omega, 100 * deg + 4 * Math.PI, 2).re).toBeCloseTo(3, 12);
  });
});

describe('malformed files: typed errors with file, line and the fix', () => {
  it('a truncated last line', () => {
    const error = thrown(() => parseWamit3(fixture('truncated.3'), { fileName: 'truncated.3' }), WamitParseError);
    expect(error.fileName).toBe('truncated.3');
    expect(error.line).toBe(3);
    expect(error.message).toBe('truncated.3, line 3: the last row has 6 columns, expected 7 (PER BETA I |X| phase Re X Im X): the file looks truncated; export it again or delete the incomplete row.');
  });
  it('NaN in a number column', () => {
    const error = thrown(() => parseWamit1(fixture('nan.1'), { fileName: 'nan.1' }), WamitParseError);
    expect(error.line).toBe(4);
    expect(error.message).toBe("nan.1, line 4: column 4 (A) is 'NaN', not a finite number; expected columns PER I J A B.");
  });
  it('text in a number column', () => {
    const error = thrown(() => parseWamit1(fixture('text.1'), { fileName: 'text.1' }), WamitParseError);
    expect(error.line).toBe(2);
    expect(error.message).toBe("text.1, line 2: column 5 (B) is 'abc', not a finite number; expected columns PER I J A B.");
  });
  it('NaN as the first column is not mistaken for a header', () => {
    const error = thrown(() => parseWamit4('10 0 1 1 0 1 0\nNaN 0 3 1 0 1 0\n'), WamitParseError);
    expect(error.message).toBe("WAMIT .4 file, line 2: column 1 (PER) is 'NaN', not a finite number; expected columns PER BETA I |ξ| phase Re ξ Im ξ. Fix or remove this row.");
  });
  it('duplicate rows', () => {
    const error = thrown(() => parseWamitHst(fixture('duplicate.hst'), { fileName: 'duplicate.hst' }), WamitParseError);
    expect(error.line).toBe(4);
    expect(error.message).toBe('duplicate.hst, line 4: duplicate row for I 3, J 3 (first given on line 1); remove one of them.');
    const dup3 = thrown(() => parseWamit3('10 0 1 1 0 1 0\n10 0 1 1 0 1 0\n'), WamitParseError);
    expect(dup3.message).toBe('WAMIT .3 file, line 2: duplicate row for PER 10, BETA 0, I 1 (first given on line 1); remove one of them.');
    const dup1 = thrown(() => parseWamit1('-1 1 1 5\n-1 1 1 5\n'), WamitParseError);
    expect(dup1.message).toBe('WAMIT .1 file, line 2: duplicate row for PER -1, I 1, J 1 (first given on line 1); remove one of them.');
  });
  it('a row with a column too many in the middle of a file', () => {
    const error = thrown(() => parseWamitHst('1 1 2\n3 3 1 7\n5 5 1\n'), WamitParseError);
    expect(error.message).toBe('WAMIT .hst file, line 2: found 4 columns, expected 3 (I J C). Check that this is the right file type and that no row is split or merged.');
  });
  it('a DOF index that is not a positive integer, and a finite-period row without damping', () => {
    expect(thrown(() => parseWamitHst('0 1 2\n'), WamitParseError).message).toBe("WAMIT .hst file, line 1: column 1 (I) is '0'; a DOF index must be a positive integer (1..6N, at most 600: 100 bodies).");
    expect(thrown(() => parseWamit1('10 1 1 5\n'), WamitParseError).message).toBe('WAMIT .1 file, line 1: a row at a finite period needs 5 columns (PER I J A B), found 4: the damping B is missing.');
  });
  it('a file without data rows', () => {
    expect(thrown(() => parseWamit3('just a title\n\n'), WamitParseError).message).toBe('WAMIT .3 file: no data rows (PER BETA I |X| phase Re Im) found; is this the right file?');
  });
});

describe('frequency files', () => {
  it("firstColumn 'omega' reads ω and gives the same database as the period file", () => {
    // WAMIT keeps PER = −1 (ω = 0) and PER = 0 (ω = ∞) as limit markers in frequency files too.
    const toOmega = (text: string): string => text.split('\n').map((line) => {
      const t = line.trim().split(/\s+/);
      const v = Number(t[0]);
      if (!(v > 0)) return line;
      return [(2 * Math.PI / v).toPrecision(17), ...t.slice(1)].join(' ');
    }).join('\n');
    const byPeriod = readWamit({ '1': data('barge', '1'), '3': data('barge', '3') });
    const warnings: HydroWarning[] = [];
    const byOmega = readWamit({ '1': toOmega(data('barge', '1')), '3': toOmega(data('barge', '3')) }, { firstColumn: 'auto', onWarning: (w) => warnings.push(w) });
    expect(warnings.map((w) => w.code)).toEqual(['wamit.frequency-detected', 'wamit.frequency-detected']);
    byPeriod.periods.forEach((p, i) => expect(byOmega.periods[i]).toBeCloseTo(p, 9));
    expect(byOmega.damping(4)[2]![2]).toBeCloseTo(byPeriod.damping(4)[2]![2]!, 3);
    expect(byOmega.addedMassZeroFrequency).toEqual(byPeriod.addedMassZeroFrequency);
    expect(byOmega.addedMassInfiniteFrequency).toEqual(byPeriod.addedMassInfiniteFrequency);
    // HAMS-style frequency files write the limits by value: 0 rad/s is ω = 0, −1 stands for ω = ∞.
    const byValue = toOmega(data('barge', '1')).split('\n').map((line) => line.replace(/^\s*-1\.0+E\+00/, '  X').replace(/^\s*0\.0+E\+00/, ' -1.0').replace(/^  X/, '  0.0')).join('\n');
    const hams = parseWamit1(byValue, { firstColumn: 'omega', limitRows: 'by-value' });
    expect(Array.from(hams.addedMassZeroFrequency!)).toEqual(Array.from(byPeriod.addedMassZeroFrequencyFlat!));
    expect(Array.from(hams.addedMassInfiniteFrequency!)).toEqual(Array.from(byPeriod.addedMassInfiniteFrequencyFlat!));
  });
  it("'auto' keeps period files as periods without a warning", () => {
    const warnings: HydroWarning[] = [];
    const db = readWamit({ '1': data('fpso', '1'), '3': data('fpso', '3') }, { firstColumn: 'auto', onWarning: (w) => warnings.push(w) });
    expect(db.periods[0]).toBe(4);
    expect(warnings).toEqual([]);
  });
});

describe('.3fk + .3sc, .frc and .mmx', () => {
  it('.3fk + .3sc sum to the total exciting force', () => {
    const scale = (text: string, factor: number): string => text.split('\n').filter((l) => l.trim()).map((l) => {
      const t = l.trim().split(/\s+/);
      return [...t.slice(0, 5), String(Number(t[5]) * factor), String(Number(t[6]) * factor)].join(' ');
    }).join('\n');
    const total = readWamit({ '1': data('barge', '1'), '3': data('barge', '3') });
    const split = readWamit({ '1': data('barge', '1'), '3fk': scale(data('barge', '3'), 0.25), '3sc': scale(data('barge', '3'), 0.75) });
    const a = total.excitationInterleaved();
    const b = split.excitationInterleaved();
    for (let k = 0; k < a.length; k++) expect(b[k]).toBeCloseTo(a[k]!, 6);
  });
  it('.frc alternative 2 gives dimensional mass, damping and stiffness; alternative 1 the radii of gyration', async () => {
    const { parseWamitFrc } = await import('../../src/index.js');
    const alt2 = parseWamitFrc(fixture('alt2.frc'));
    expect(alt2.rho).toBe(1025);
    expect(alt2.centreOfGravity).toEqual([0, 0, 1]);
    expect(alt2.mass![1]![3]).toBe(-1e7);
    expect(alt2.externalDamping).toBeNull();
    expect(alt2.externalStiffness![5]![5]).toBe(3e8);
    const alt1 = parseWamitFrc(fixture('alt1.frc'));
    expect(alt1.vcg).toBe(1);
    expect(alt1.radiiOfGyration).toEqual([[14.1, 0, 0], [0, 28, 0], [0, 0, 29]]);
    expect(alt1.mass).toBeNull();
    expect(thrown(() => parseWamitFrc('title\n1 1 1\n1025\n0 0 1\n1\n1 2 3\n', { fileName: 'bad.frc' }), WamitParseError).message).toBe("bad.frc, line 6: expected 6 number(s) for row 1 of the mass matrix, found '1 2 3'.");
  });
  it('.mmx rows fill the mass, damping and stiffness matrices; readWamit attaches them', async () => {
    const { parseWamitMmx } = await import('../../src/index.js');
    const m = parseWamitMmx(fixture('barge.mmx'));
    expect(m.mass![0]![4]).toBe(1e7);
    expect(m.externalDamping![3]![3]).toBe(5e6);
    expect(m.externalStiffness![0]![0]).toBe(1e5);
    expect(m.mass![2]![2]).toBe(0);
    const two = parseWamitMmx(fixture('two-body.mmx'));
    expect(two.mass![8]![8]).toBe(4e7);
    expect(two.externalStiffness![8]![8]).toBe(5e5);
    expect(two.externalDamping![2]![2]).toBe(3e4);
    const warnings: HydroWarning[] = [];
    parseWamitMmx('1 1 5 0 0\n', { onWarning: (w) => warnings.push(w) });
    expect(warnings.map((w) => w.code)).toEqual(['wamit.mmx-column-order-assumed']);
    const db = readWamit({ '1': data('barge', '1'), '3': data('barge', '3'), mmx: fixture('barge.mmx') });
    expect(db.forceMatrices?.externalStiffness?.[5]?.[5]).toBe(3e8);
    // The body carries the .mmx mass matrix; the files hold no name or origin, so those are the defaults.
    expect(db.bodies).toEqual([{ name: 'body 1', origin: [0, 0, 0], massMatrix: m.mass }]);
    expect(readWamit({ '1': data('barge', '1'), '3': data('barge', '3') }).bodies[0]!.massMatrix).toBeNull();
  });
});

describe('a number cut off in the last row and the optional .4 in readWamit', () => {
  it('names the truncation', () => {
    const error = thrown(() => parseWamit3('10 0 1 1 0 1 0\n10 0 3 1 0 1 0.0E+', { fileName: 'cut.3' }), WamitParseError);
    expect(error.message).toBe("cut.3, line 2: column 7 (Im X) is '0.0E+', not a finite number; expected columns PER BETA I |X| phase Re X Im X. The file looks truncated in its last row; export it again or delete the incomplete row.");
  });
  it('keeps the .4 RAOs as motionRaos, and explains what to do with a .4 alone', () => {
    const db = readWamit({ '1': data('barge', '1'), '3': data('barge', '3'), '4': data('barge', '4') });
    expect(db.motionRaos?.values).toEqual(parseWamit4(data('barge', '4')).values);
    expect(db.bodyCount).toBe(1);
    expect(thrown(() => readWamit({ '4': data('barge', '4') }), WamitParseError).message).toBe('WAMIT.1: readWamit needs the .1 file (added mass and damping); to animate a .4 file alone use raoTableFromWamit4(parseWamit4(text)).');
  });
});

describe('joining files of one run', () => {
  it('matches periods printed with different precision; periods missing from the .3 are an error, or with incomplete: warn dropped with a warning', () => {
    const rounded = data('fpso', '3').split('\n').map((line) => line.replace(/^\s*(\S+)/, (_, p: string) => ` ${Number(p).toFixed(4)}`)).join('\n');
    expect(readWamit({ '1': data('fpso', '1'), '3': rounded }).periods.length).toBe(30);
    const withoutLast = rounded.split('\n').filter((line) => !line.trim().startsWith('30.0000')).join('\n');
    const error = thrown(() => readWamit({ '1': data('fpso', '1'), '3': withoutLast }, { baseName: 'fpso' }), WamitParseError);
    expect([error.code, error.fileName]).toEqual(['wamit.grid-mismatch', 'fpso.3']);
    expect(error.message).toMatch(/^fpso\.3: fpso\.3 has 29 periods and fpso\.1 has 30: no rows for period\(s\) 30 s of fpso\.1;/);
    const warnings: HydroWarning[] = [];
    const db = readWamit({ '1': data('fpso', '1'), '3': withoutLast }, { baseName: 'fpso', incomplete: 'warn', onWarning: (w) => warnings.push(w) });
    expect(db.periods.length).toBe(29);
    expect(db.periods[28]).toBeLessThan(30);
    expect(warnings).toEqual([{ code: 'wamit.period-missing', message: 'fpso.3 has no rows for period(s) 30 s of fpso.1; those periods were dropped.' }]);
    const full = readWamit({ '1': data('fpso', '1'), '3': data('fpso', '3') });
    expect(db.excitation(7, 3)[2]!.re).toBeCloseTo(full.excitation(7, 3)[2]!.re, 3);
  });
});
