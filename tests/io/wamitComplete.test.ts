// Complete WAMIT files (docs/CONVENTIONS.md, "Complete WAMIT files"): a file cut at a row boundary or the files of
// two runs are refused with the missing entries named; files that leave out a DOF or an (I, J) pair throughout
// (modes not computed, zero by symmetry at a heading) still read, without a warning.
import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { parseWamit1, parseWamit3, readWamit, WamitParseError, type HydroWarning } from '../../src/index.js';
import { thrown } from '../helpers/thrown.js';
import { random } from '../helpers/fuzz.js';

const data = (name: string, ext: string): string => readFileSync(new URL(`../../data/${name}/${name}.${ext}`, import.meta.url), 'utf8');
const lines = (text: string): string[] => text.split('\n').filter((line) => line.trim() !== '');
const fpso = { '1': data('fpso', '1'), '3': data('fpso', '3'), hst: data('fpso', 'hst') };


describe('truncated WAMIT files', () => {
  it('a .3 cut at a row boundary inside its third period is a wamit.incomplete error naming the period, heading and DOFs', () => {
    const rows = lines(fpso['3']);
    // 25 headings × 6 DOFs per period: keep two periods, then heading 0 and DOFs 1–2 of heading 15 of the third.
    const cut = rows.slice(0, 2 * 150 + 8).join('\n');
    expect(cut.split('\n').at(-1)).toMatch(/^\s*5\.793103E\+00\s+15\.000\s+2\s/);
    const error = thrown(() => parseWamit3(cut, { fileName: 'fpso.3' }), WamitParseError);
    expect([error.code, error.fileName, error.line]).toEqual(['wamit.incomplete', 'fpso.3', 0]);
    expect(error.message).toBe(
      "fpso.3: 24 of 75 (period, heading) pairs lack rows that the rest of the file has (period 5.793103 s, heading 15°: no rows for I = 3, 4, 5, 6; period 5.793103 s, heading 30°: no rows; period 5.793103 s, heading 45°: no rows; period 5.793103 s, heading 60°: no rows; …); the file looks cut or damaged. Export it again, or pass incomplete: 'warn' to read the missing values as zero.",
    );
    // readWamit refuses it too: the .3 check comes first, with the file name it builds.
    expect(thrown(() => readWamit({ ...fpso, '3': cut }, { baseName: 'fpso' }), WamitParseError).message).toMatch(/^fpso\.3: 24 of 75 \(period, heading\) pairs/);
    // With incomplete: 'warn' the old reading: zeros and a warning.
    const warnings: HydroWarning[] = [];
    const read = parseWamit3(cut, { fileName: 'fpso.3', incomplete: 'warn', onWarning: (w) => warnings.push(w) });
    expect(read.periods.length).toBe(3);
    expect(warnings.map((w) => w.code)).toEqual(['wamit.rows-missing']);
  });

  it('a .1 cut at a row boundary is a wamit.incomplete error naming the (I, J) pairs of the last period', () => {
    const rows = lines(fpso['1']);
    const cut = rows.slice(0, rows.length - 30).join('\n'); // period 30 s keeps its (1, J) rows only
    const error = thrown(() => parseWamit1(cut, { fileName: 'fpso.1' }), WamitParseError);
    expect(error.code).toBe('wamit.incomplete');
    expect(error.message).toMatch(/^fpso\.1: 1 of 30 periods lack \(I, J\) rows that the other periods have \(period 30 s: no rows for \(I J\) = 2 1, 2 2, 2 3, 2 4, 2 5, 2 6 and 24 more\)/);
  });

  it('every cut at a row boundary of the .3 (seeded, 12 places) is refused by readWamit: cut inside a period or at a period boundary', () => {
    const rows = lines(fpso['3']);
    const pick = random(25);
    const codes = new Set<string>();
    for (let k = 0; k < 12; k++) {
      const at = 1 + pick(rows.length - 1);
      const error = thrown(() => readWamit({ ...fpso, '3': rows.slice(0, at).join('\n') }, { baseName: 'fpso' }), WamitParseError);
      expect(error.fileName).toBe('fpso.3');
      expect(error.code).toBe(at % 150 === 0 ? 'wamit.grid-mismatch' : 'wamit.incomplete');
      codes.add(error.code);
    }
    // A cut at each kind of boundary, chosen, so both branches are exercised whatever the draws.
    expect(thrown(() => readWamit({ ...fpso, '3': rows.slice(0, 1500).join('\n') }, { baseName: 'fpso' }), WamitParseError).code).toBe('wamit.grid-mismatch');
    expect(codes.has('wamit.incomplete')).toBe(true);
  });
});

describe('files of two runs', () => {
  it('a 30-period .1 with a 10-period .3 is a wamit.grid-mismatch error naming the missing periods, not 10 silent periods', () => {
    const ten = lines(fpso['3']).slice(0, 10 * 150).join('\n');
    const error = thrown(() => readWamit({ ...fpso, '3': ten }, { baseName: 'fpso' }), WamitParseError);
    expect([error.code, error.fileName]).toEqual(['wamit.grid-mismatch', 'fpso.3']);
    expect(error.message).toBe(
      "fpso.3: fpso.3 has 10 periods and fpso.1 has 30: no rows for period(s) 12.96552, 13.86207, 14.75862, 15.65517, 16.55172, 17.44828 and 14 more s of fpso.1; the files come from different runs, or this one is cut. Export them again, or pass incomplete: 'warn' to drop those periods.",
    );
    const warnings: HydroWarning[] = [];
    expect(readWamit({ ...fpso, '3': ten }, { incomplete: 'warn', onWarning: (w) => warnings.push(w) }).periods.length).toBe(10);
    expect(warnings.map((w) => w.code)).toEqual(['wamit.period-missing']);
  });

  it('a .3 with periods the .1 lacks is refused (the .1 is named)', () => {
    const shortOne = lines(fpso['1']).filter((line) => !/^\s*3\.000000E\+01\s/.test(line)).join('\n');
    const error = thrown(() => readWamit({ ...fpso, '1': shortOne }, { baseName: 'fpso' }), WamitParseError);
    expect([error.code, error.fileName]).toEqual(['wamit.grid-mismatch', 'fpso.1']);
    expect(error.message).toMatch(/^fpso\.1: fpso\.1 has no added mass or damping for period\(s\) 30 s of fpso\.3;/);
  });

  it('a 12-DOF .1 with a 6-DOF .3, and a .4 on other headings, are refused', () => {
    const two = { '1': data('side-by-side', '1'), '3': data('side-by-side', '3'), hst: data('side-by-side', 'hst') };
    const oneBody = lines(two['3']).filter((line) => Number(line.trim().split(/\s+/)[2]) <= 6).join('\n');
    const error = thrown(() => readWamit({ ...two, '3': oneBody }, { baseName: 'sbs' }), WamitParseError);
    expect([error.code, error.fileName]).toEqual(['wamit.grid-mismatch', 'sbs.3']);
    expect(error.message).toMatch(/sbs\.1 has 2 bodies \(12 DOFs\) but this file has exciting forces for 1 \(6 DOFs\)/);
    const raosNoHead = lines(data('fpso', '4')).filter((line) => Number(line.trim().split(/\s+/)[1]) !== 180).join('\n');
    const grid = thrown(() => readWamit({ ...fpso, '4': raosNoHead }, { baseName: 'fpso' }), WamitParseError);
    expect([grid.code, grid.fileName]).toEqual(['wamit.grid-mismatch', 'fpso.4']);
    expect(grid.message).toMatch(/no RAO rows for heading\(s\) of fpso\.3: 180 °/);
  });
});

describe('legitimately sparse files still read', () => {
  it('DOFs left out at one heading at every period (zero by symmetry) and an (I, J) pair left out throughout: no error, no warning', () => {
    // Head seas (180°) without sway, roll and yaw at every period; the .1 without the surge–pitch coupling.
    const sparse3 = lines(fpso['3']).filter((line) => {
      const [, beta, dof] = line.trim().split(/\s+/);
      return !(Number(beta) === 180 && [2, 4, 6].includes(Number(dof)));
    }).join('\n');
    const sparse1 = lines(fpso['1']).filter((line) => !/^\s*\S+\s+(1\s+5|5\s+1)\s/.test(line)).join('\n');
    expect(sparse1.split('\n').length).toBe(lines(fpso['1']).length - 2 * 32);
    const warnings: HydroWarning[] = [];
    const db = readWamit({ ...fpso, '1': sparse1, '3': sparse3 }, { onWarning: (w) => warnings.push(w) });
    expect(warnings).toEqual([]);
    expect(db.periods.length).toBe(30);
    const head = db.headingIndex(Math.PI);
    expect(db.excitation(5, head)[1]!.re).toBe(0);
    expect(db.excitation(5, head)[2]!.re).not.toBe(0);
  });

  it('rejects an unknown incomplete option', () => {
    const error = thrown(() => parseWamit3(fpso['3'], { incomplete: 'ignore' as 'warn' }), WamitParseError);
    expect([error.code, error.field]).toEqual(['wamit.invalid-option', 'incomplete']);
  });
});
