/**
 * The one parse error of the text readers (io/text.ts): inside a numeric table a row that does not parse is an
 * error naming the file, the line and the column of the bad token — never a header that is skipped. Only the lines
 * before the first data row (and recognised header formats: Tecplot zone titles, `#` lines of RAO tables) are
 * skipped.
 */
import { describe, expect, it } from 'vitest';
import {
  parseNemohExcitation,
  parseNemohHydrostatics,
  parseNemohRadiation,
  parseRaoTable,
  parseShipSpec,
  parseWamit1,
  parseWamit3,
  parseWamit4,
  parseWamitHst,
  readWamit,
  SpecError,
  VesselHydroError,
  WamitParseError,
  type HydroWarning,
} from '../../src/index.js';

/** The thrown error (fails the test when nothing is thrown). */
function thrown(run: () => unknown): unknown {
  try {
    run();
  } catch (error) {
    return error;
  }
  throw new Error('expected an error');
}

function parseError(run: () => unknown): WamitParseError {
  const error = thrown(run);
  expect(error).toBeInstanceOf(WamitParseError);
  expect(error).toBeInstanceOf(VesselHydroError);
  return error as WamitParseError;
}

const row3 = (period: string, re = '0.0E+00') => `  ${period}   0.0   1   2.0E+00   90.0   ${re}   2.0E+00`;

describe('WAMIT tables: a bad row inside the table is an error, not a header', () => {
  it('.3 with a corrupted period (x.yzE+00): error at its line and column, no rows-missing warning', () => {
    const text = [' WAMIT Numeric Output -- ship.3', row3('1.000000E+01'), row3('x.yzE+00'), row3('1.200000E+01')].join('\n');
    const warnings: HydroWarning[] = [];
    const error = parseError(() => parseWamit3(text, { fileName: 'ship.3', onWarning: (w) => warnings.push(w) }));
    expect(error.message).toBe("ship.3, line 3: column 1 (PER) is 'x.yzE+00', not a finite number; expected columns PER BETA I |X| phase Re X Im X. Fix or remove this row.");
    expect([error.code, error.fileName, error.line, error.column, error.reason.slice(0, 10)]).toEqual(['wamit.parse', 'ship.3', 3, 3, 'column 1 (']);
    expect(warnings).toEqual([]);
    // The same through readWamit, with the file name it builds.
    const files = { '1': '  1.000000E+01   1   1   1.0   1.0\n  1.200000E+01   1   1   1.0   1.0', '3': text };
    expect(() => readWamit(files, { baseName: 'ship' })).toThrow("ship.3, line 3: column 1 (PER) is 'x.yzE+00', not a finite number;");
  });

  it('.3 with a corrupted value mid-row', () => {
    const text = [row3('1.000000E+01'), row3('1.100000E+01', '0.0E+0#'), row3('1.200000E+01')].join('\n');
    const error = parseError(() => parseWamit3(text, { fileName: 'ship.3' }));
    expect(error.message).toBe("ship.3, line 2: column 6 (Re X) is '0.0E+0#', not a finite number; expected columns PER BETA I |X| phase Re X Im X.");
    expect([error.line, error.column]).toEqual([2, 45]);
  });

  it('.1 with a corrupted period and with a corrupted value mid-row', () => {
    const first = '  10.0   1   1   1.2E+04   3.0E+02';
    const period = parseError(() => parseWamit1(`${first}\n  x.yzE+00   3   3   4.0E+04   2.0E+02`, { fileName: 'ship.1' }));
    expect(period.message).toBe("ship.1, line 2: column 1 (PER) is 'x.yzE+00', not a finite number; expected columns PER I J A B. Fix or remove this row.");
    expect([period.line, period.column]).toEqual([2, 3]);
    const value = parseError(() => parseWamit1(`${first}\n  10.0   3   3   4.0E+O4   2.0E+02`, { fileName: 'ship.1' }));
    expect(value.message).toBe("ship.1, line 2: column 4 (A) is '4.0E+O4', not a finite number; expected columns PER I J A B.");
    expect([value.line, value.column]).toEqual([2, 18]);
  });

  it('.1: a word line after the first data row is an error (only leading headers are skipped)', () => {
    const error = parseError(() => parseWamit1('header\n  10.0   1   1   1.2E+04   3.0E+02\nmore header\n  10.0   3   3   4.0E+04   2.0E+02', { fileName: 'ship.1' }));
    expect(error.message).toBe("ship.1, line 3: column 1 (PER) is 'more', not a finite number; expected columns PER I J A B. Fix or remove this row.");
    expect(error.column).toBe(1);
  });

  it('.4 and .hst with a corrupted value mid-row', () => {
    const raos = parseError(() => parseWamit4('  10.0  0.0  3  1.0  0.0  1.0  0.0\n  10.0  0.0  5  1.0  0.0  1,0  0.0', { fileName: 'ship.4' }));
    expect(raos.message).toBe("ship.4, line 2: column 6 (Re ξ) is '1,0', not a finite number; expected columns PER BETA I |ξ| phase Re ξ Im ξ.");
    expect([raos.line, raos.column]).toEqual([2, 27]);
    const hst = parseError(() => parseWamitHst(' 1 1 1.0\n 3 3 2.5E+O3\n', { fileName: 'ship.hst' }));
    expect(hst.message).toBe("ship.hst, line 2: column 3 (C) is '2.5E+O3', not a finite number; expected columns I J C.");
    expect([hst.line, hst.column]).toEqual([2, 6]);
  });

  it('a leading header is still skipped and the values are read', () => {
    const data = parseWamit3([' WAMIT Numeric Output', '  PER  BETA  I  |X|  phase  Re  Im', row3('1.000000E+01')].join('\n'), { rho: 1, g: 1 });
    expect(Array.from(data.periods)).toEqual([10]);
    expect(Array.from(data.values.subarray(0, 2))).toEqual([0, 2]);
  });
});

describe('Nemoh .tec and plain RAO tables', () => {
  const row = (w: string) => `${w} ${new Array(12).fill('1.0').join(' ')}`;
  const zone = 'Zone t="Diffraction force - beta = 180.0000 deg",I= 2,F=POINT';

  it('Nemoh: a corrupted ω is a bad row, not a zone title', () => {
    const error = parseError(() => parseNemohExcitation([zone, row('0.5'), row('x.yzE+00')].join('\n')));
    expect(error.message).toBe("ExcitationForce.tec, line 3: column 1 is 'x.yzE+00', not a finite number.");
    expect([error.code, error.line, error.column]).toEqual(['nemoh.parse', 3, 1]);
  });

  it('Nemoh: a corrupted value mid-row, in the radiation file and in KH.dat', () => {
    const error = parseError(() => parseNemohExcitation([zone, row('0.5'), '1.0 1.0 1.0 1.0 bad 1.0 1.0 1.0 1.0 1.0 1.0 1.0 1.0'].join('\n')));
    expect(error.message).toBe("ExcitationForce.tec, line 3: column 5 is 'bad', not a finite number.");
    expect([error.line, error.column]).toEqual([3, 17]);
    const radiation = parseError(() => parseNemohRadiation(['Zone t="Motion of body 1 in DOF 1",I= 1,F=POINT', '0.5 1.0 2.0 3.0 4,0 5.0 6.0 7.0 8.0 9.0 1.0 1.0 1.0'].join('\n')));
    expect(radiation.message).toBe("RadiationCoefficients.tec, line 2: column 5 is '4,0', not a finite number.");
    expect(radiation.column).toBe(17);
    const kh = parseError(() => parseNemohHydrostatics('0 0 0\n0 0 x'));
    expect(kh.message).toBe("KH.dat, line 2: column 3 is 'x', not a finite number; KH.dat holds only numbers.");
    expect([kh.line, kh.column]).toEqual([2, 5]);
  });

  const rao = ['# heading: deg', '# phase: deg lead', '# rotation: deg/m', 'period heading dof amplitude phase', '10.0 180 heave 0.95 -12.5'];

  it('RAO table: a corrupted period and a corrupted amplitude', () => {
    const period = parseError(() => parseRaoTable([...rao, 'x.yzE+00 180 heave 0.95 -12.5'].join('\n'), { fileName: 'ship.rao' }));
    expect(period.message).toBe("ship.rao, line 6: column 1 (period) is 'x.yzE+00', not a finite number.");
    expect([period.code, period.line, period.column]).toEqual(['rao-table.parse', 6, 1]);
    const amplitude = parseError(() => parseRaoTable([...rao, '12.0 180 heave 0.9x -12.5'].join('\n'), { fileName: 'ship.rao' }));
    expect(amplitude.message).toBe("ship.rao, line 6: column 4 (amplitude) is '0.9x', not a finite number.");
    expect([amplitude.line, amplitude.column]).toEqual([6, 16]);
  });
});

describe('ship spec JSON text', () => {
  it('a syntax error names the file, line and column', () => {
    const error = thrown(() => parseShipSpec('{\n  "attributes": {},\n  structure: 1\n}', { fileName: 'ship.json' }));
    expect(error).toBeInstanceOf(SpecError);
    const spec = error as SpecError;
    expect(spec.message.startsWith('ship.json: (root): must be valid JSON text: line 3, column 3: ')).toBe(true);
    expect([spec.code, spec.fileName, spec.line, spec.column, spec.path, spec.field]).toEqual(['spec.json-syntax', 'ship.json', 3, 3, '', '']);
    const cut = thrown(() => parseShipSpec('{\n  "attributes": {')) as SpecError;
    expect([cut.line, cut.column]).toEqual([2, 18]);
  });
});
