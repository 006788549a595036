/**
 * Upload path of the BEM pages (examples/imported/upload.ts): a `.4` alone, `.1` + `.3` + `.hst` (+ mass JSON),
 * and the messages for malformed, unknown, oversized or incomplete uploads. References: the library's own
 * `.4` reader on the same text, and the exact error texts (file and line).
 */
import { describe, expect, it } from 'vitest';
import { formatRaoTable, parseWamit4, parseWamitHst, raoTableFromWamit4 } from '../../src/index.js';
import { VesselHydroError } from '../../src/errors.js';
import { classifyUpload, readUpload, type UploadFile } from '../../examples/imported/upload.js';
import { dataText } from './helpers.js';

function file(name: string, text: string, size = text.length): UploadFile {
  return { name, size, text: () => Promise.resolve(text) };
}

describe('classifyUpload', () => {
  it('knows the WAMIT files, mass files and plain tables by extension', () => {
    expect(classifyUpload('fpso.1')).toBe('1');
    expect(classifyUpload('RUN.HST')).toBe('hst');
    expect(classifyUpload('a.b.4')).toBe('4');
    expect(classifyUpload('raos.csv')).toBe('rao-table');
    expect(classifyUpload('fpso.json')).toBe('json');
    expect(classifyUpload('fpso.gdf')).toBeNull();
    expect(classifyUpload('README')).toBeNull();
  });
});

describe('readUpload', () => {
  const text4 = dataText('fpso/fpso.4');

  it('reads a .4 alone and reports bodies, periods, headings and DOFs', async () => {
    const result = await readUpload([file('fpso.4', text4)]);
    const reference = raoTableFromWamit4(parseWamit4(text4));
    expect(result.db).toBeNull();
    expect(result.report.source).toBe('raos');
    expect(result.report.bodies).toBe(1);
    expect(result.report.dofs).toBe(6);
    expect(result.report.periodCount).toBe(30);
    expect(result.report.headingsDeg).toHaveLength(25);
    expect(result.report.periodRange).toEqual([4, 30]);
    expect(result.report.summary).toMatch(/^fpso\.4: 1 body, 6 DOFs, 30 periods \(4\.00–30\.00 s\), 25 headings \(0, 15, 30/);
    const v = result.table.value(7, 10, 2);
    const r = reference.value(7, 10, 2);
    expect(v.re).toBe(r.re);
    expect(v.im).toBe(r.im);
  });

  it('reads a plain RAO table (the library format) to the same RAOs as the .4 it was written from', async () => {
    const parsed = parseWamit4(text4);
    const result = await readUpload([file('fpso-raos.txt', formatRaoTable(parsed))]);
    const reference = raoTableFromWamit4(parsed);
    expect(result.report.summary).toMatch(/^fpso-raos\.txt: 1 body, 6 DOFs, 30 periods/);
    let worst = 0;
    for (let ip = 0; ip < 30; ip += 7) for (let ih = 0; ih < 25; ih += 6) for (let dof = 0; dof < 6; dof++) {
      const a = result.table.value(ip, ih, dof);
      const b = reference.value(ip, ih, dof);
      worst = Math.max(worst, Math.hypot(a.re - b.re, a.im - b.im) / Math.max(1e-12, Math.hypot(b.re, b.im)));
    }
    expect(worst).toBeLessThan(1e-5);
    const broken = formatRaoTable(parsed).split('\n');
    const row = broken.findIndex((l) => /^\s*[0-9]/.test(l));
    broken[row + 3] = broken[row + 3]!.replace(/\S+$/, 'NaN');
    await expect(readUpload([file('t.csv', broken.join('\n'))])).rejects.toThrow(new RegExp(`^t\\.csv, line ${row + 4}: `));
  });

  it('passes on the reader’s file name and line for a corrupted .4', async () => {
    const lines = text4.split('\n');
    lines[99] = lines[99]!.replace(/(\S+)$/, 'x.5E-03');
    const error = await readUpload([file('bad.4', lines.join('\n'))]).catch((e: unknown) => e);
    expect(error).toBeInstanceOf(VesselHydroError);
    expect((error as VesselHydroError).fileName).toBe('bad.4');
    expect((error as VesselHydroError).line).toBe(100);
    const none = (await readUpload([]).catch((e: unknown) => e)) as VesselHydroError;
    expect([none.code, none.fileName, none.message]).toEqual(['upload.no-file', undefined, 'No file chosen: pick WAMIT .1 + .3 (+ .hst), a .4 alone, or a plain RAO table.']);
    expect((error as VesselHydroError).message).toMatch(/^bad\.4, line 100: column 7 \(.*\) is 'x\.5E-03', not a finite number/);
  });

  it('solves RAOs from .1 + .3 + .hst + mass JSON that equal the .4 of the same run', async () => {
    const result = await readUpload([
      file('sbs.1', dataText('side-by-side/side-by-side.1')),
      file('sbs.3', dataText('side-by-side/side-by-side.3')),
      file('sbs.hst', dataText('side-by-side/side-by-side.hst')),
      file('sbs.json', dataText('side-by-side/side-by-side.json')),
    ]);
    expect(result.report.source).toBe('coefficients');
    expect(result.report.bodies).toBe(2);
    expect(result.report.headingsDeg).toEqual([150, 180, 210]);
    expect(result.report.massSource).toBe('sbs.json');
    expect(result.bodies?.map((b) => b.name)).toEqual(['fpso', 'suezmax']);
    const reference = raoTableFromWamit4(parseWamit4(dataText('side-by-side/side-by-side.4')));
    for (const dof of [2, 3, 8, 9]) {
      let scale = 0;
      let worst = 0;
      for (let ip = 0; ip < reference.periods.length; ip++) {
        const r = reference.value(ip, 0, dof);
        const v = result.table.value(ip, 0, dof);
        scale = Math.max(scale, Math.hypot(r.re, r.im));
        worst = Math.max(worst, Math.hypot(v.re - r.re, v.im - r.im));
      }
      expect(worst / scale).toBeLessThan(2e-3);
    }
  });

  it('uses the current case’s mass when none is uploaded and the DOF count matches, and says so', async () => {
    const json = JSON.parse(dataText('fpso/fpso.json')) as { bodies: { mass_matrix: number[][] }[] };
    const upload = [file('f.1', dataText('fpso/fpso.1')), file('f.3', dataText('fpso/fpso.3')), file('f.hst', dataText('fpso/fpso.hst'))];
    const result = await readUpload(upload, { fallbackMass: { mass: json.bodies[0]!.mass_matrix, caseName: 'fpso' } });
    expect(result.report.massSource).toBe('fpso (current case; no mass file uploaded)');
    await expect(readUpload(upload)).rejects.toThrow('f.1: 6 DOFs but no mass matrix. Add a mass .json (bodies[].mass_matrix, as in data/), a WAMIT .frc or .mmx, or upload the .4 instead.');
  });

  it('refuses to run another body’s coefficients with the current case’s mass (the .hst is not the case’s), and accepts the case’s own', async () => {
    const json = JSON.parse(dataText('fpso/fpso.json')) as { bodies: { mass_matrix: number[][] }[] };
    const fallbackMass = { mass: json.bodies[0]!.mass_matrix, caseName: 'fpso.json', restoring: parseWamitHst(dataText('fpso/fpso.hst')).restoring };
    const suezmax = [file('s.1', dataText('suezmax/suezmax.1')), file('s.3', dataText('suezmax/suezmax.3')), file('s.hst', dataText('suezmax/suezmax.hst'))];
    const error = (await readUpload(suezmax, { fallbackMass }).catch((e: unknown) => e)) as VesselHydroError;
    expect([error.code, error.fileName]).toEqual(['upload.mass-not-of-data', 's.hst']);
    expect(error.message).toMatch(/^s\.hst: these coefficients are of another body than fpso\.json \(C33 \d+\.?\d* MN\/m against \d+\.?\d*; C44 .*; C55 .*\), so the current case's mass does not belong to them\./);
    const own = await readUpload([file('f.1', dataText('fpso/fpso.1')), file('f.3', dataText('fpso/fpso.3')), file('f.hst', dataText('fpso/fpso.hst'))], { fallbackMass });
    expect(own.report.massSource).toBe('fpso.json (current case; no mass file uploaded, and f.hst has its hydrostatics within 2 %)');
  });

  it('refuses a truncated .3 and a .1 and .3 of different lengths, naming what is missing', async () => {
    const rows = dataText('fpso/fpso.3').split('\n').filter((l) => l.trim() !== '');
    const mass = { mass: (JSON.parse(dataText('fpso/fpso.json')) as { bodies: { mass_matrix: number[][] }[] }).bodies[0]!.mass_matrix, caseName: 'fpso.json' };
    const upload = (three: string) => [file('f.1', dataText('fpso/fpso.1')), file('f.3', three), file('f.hst', dataText('fpso/fpso.hst'))];
    const cut = (await readUpload(upload(rows.slice(0, 308).join('\n')), { fallbackMass: mass }).catch((e: unknown) => e)) as VesselHydroError;
    expect([cut.code, cut.fileName]).toEqual(['wamit.incomplete', 'f.3']);
    expect(cut.message).toMatch(/period 5\.793103 s, heading 15°: no rows for I = 3, 4, 5, 6/);
    const ten = (await readUpload(upload(rows.slice(0, 1500).join('\n')), { fallbackMass: mass }).catch((e: unknown) => e)) as VesselHydroError;
    expect([ten.code, ten.fileName]).toEqual(['wamit.grid-mismatch', 'f.3']);
    expect(ten.message).toMatch(/^f\.3: f\.3 has 10 periods and f\.1 has 30: no rows for period\(s\) 12\.96552, /);
  });

  it('rejects unknown types, oversized files and incomplete sets with a clear message', async () => {
    await expect(readUpload([file('hull.gdf', 'x')])).rejects.toThrow(/^hull\.gdf: unknown file type\. Accepted: WAMIT \.1, \.3, \.hst/);
    await expect(readUpload([file('big.4', 'x', 60 * 1024 * 1024)])).rejects.toThrow('big.4: 60.0 MB is larger than the 50 MB limit; use a smaller file.');
    await expect(readUpload([file('run.1', 'x')])).rejects.toThrow(/run\.1: the solver needs both the \.1 .* and the \.3 .*; add the \.3 file, or upload a \.4 alone\./);
    await expect(readUpload([file('run.hst', '1 1 1.0')])).rejects.toThrow('run.hst: no motion data. Add the WAMIT .1 and .3 files, or upload a .4 or a plain RAO table.');
    await expect(readUpload([])).rejects.toThrow(/^No file chosen/);
  });
});
