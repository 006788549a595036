// Corrupted measurement CSV files and absurd options (issue 24): every case either reads to a record whose times are
// finite and increasing and whose values are finite or NaN (missing, never ±Infinity), with segments that hold
// finite values only, or is refused with a TwinError that has a code and names the file and line (or the option).
import { describe, expect, it } from 'vitest';
import { readMeasurementCsv, TwinError, type HydroWarning, type MeasurementCsvOptions, type MeasurementRecord } from '../../src/index.js';
import { hostileCells, seeded } from '../helpers/fuzz.js';

const HEADER = 'time [s],psv.heave [m],psv.roll [deg],hawser [kN]';

function baseCsv(): string[] {
  const rows = [HEADER];
  for (let i = 0; i < 60; i++) rows.push([0.5 * i, Math.sin(0.3 * i), 2 * Math.cos(0.2 * i), 150 + 10 * Math.sin(0.1 * i)].map((v) => v.toFixed(4)).join(','));
  return rows;
}

/** One to three edits of the rows: hostile cells (the time column too), a dropped or extra cell, moved, repeated or removed rows, a comment, a header unit. */
function mutateCsv(rows: string[], pick: (n: number) => number): string {
  const out = [...rows];
  for (let e = 1 + pick(3); e > 0; e--) {
    const at = 1 + pick(out.length - 1);
    const cells = out[at]!.split(',');
    switch (pick(8)) {
      case 0: case 1: case 2: out[at] = hostileCells(cells, pick).join(','); break;
      case 3: out[at] = hostileCells(cells, pick).slice(0, 1).concat(cells.slice(1)).join(','); break; // a hostile time
      case 4: out[at] = pick(2) === 0 ? cells.slice(1).join(',') : `${out[at]},1`; break;
      case 5: { const other = 1 + pick(out.length - 1); [out[at], out[other]] = [out[other]!, out[at]!]; break; }
      case 6: out.splice(at, 0, pick(2) === 0 ? out[at]! : '# a comment'); break;
      default: out[0] = ['time [min],psv.heave [mm],psv.roll [rad],hawser [MN]', 'time [s],psv.heave [m],psv.roll [deg],hawser [kN]', 'time [ms],psv.heave [cm],psv.roll [deg],hawser [N]'][pick(3)]!; break;
    }
  }
  return out.join('\n');
}

const OPTIONS: MeasurementCsvOptions[] = [{}, { gapTolerance: Number.NaN }, { gapTolerance: -1 }, { gapTolerance: 0 }, { gapTolerance: 1 }, { gapTolerance: Infinity }, { nominalStep: 0 }, { nominalStep: -1 }, { nominalStep: 0.5 }, { nominalStep: 1e-300 }, { nominalStep: Infinity }];

function expectSane(record: MeasurementRecord): void {
  const { time } = record;
  for (let i = 0; i < time.length; i++) {
    expect(Number.isFinite(time[i]!)).toBe(true);
    if (i > 0) expect(time[i]! > time[i - 1]! && Number.isFinite(time[i]! - time[i - 1]!)).toBe(true);
  }
  for (const column of record.values) for (const v of column) expect(Number.isNaN(v) || Number.isFinite(v)).toBe(true);
  expect(Number.isNaN(record.nominalStep) || (record.nominalStep > 0 && Number.isFinite(record.nominalStep))).toBe(true);
  for (const segment of record.segments) {
    expect(0 <= segment.start && segment.start < segment.end && segment.end <= time.length).toBe(true);
    for (const column of record.values) for (let i = segment.start; i < segment.end; i++) expect(Number.isFinite(column[i]!)).toBe(true);
  }
}

describe('readMeasurementCsv on corrupted files and options', () => {
  it('600 seeded cases: a sane record (finite times, finite-or-missing values) or a TwinError with code and line', () => {
    const pick = seeded(2412);
    const rows = baseCsv();
    const counts = { read: 0, rejected: 0, missing: 0 };
    for (let k = 0; k < 600; k++) {
      const text = mutateCsv(rows, pick);
      const options = OPTIONS[pick(OPTIONS.length)]!;
      const warnings: HydroWarning[] = [];
      let record: MeasurementRecord;
      try {
        record = readMeasurementCsv(text, { ...options, fileName: 'fuzz.csv', onWarning: (w) => warnings.push(w) });
      } catch (error) {
        expect(error).toBeInstanceOf(TwinError);
        const e = error as TwinError;
        expect(e.code).toMatch(/^twin\.[a-z-]+$/);
        if (e.code === 'twin.invalid-option') expect(['gapTolerance', 'nominalStep']).toContain(e.field);
        else {
          expect(e.fileName).toBe('fuzz.csv');
          expect(Number.isInteger(e.line) && e.line! >= 0).toBe(true);
          expect(e.message.startsWith(e.line! > 0 ? `fuzz.csv, line ${e.line}: ` : 'fuzz.csv: ')).toBe(true);
        }
        counts.rejected++;
        continue;
      }
      expectSane(record);
      for (const w of warnings) {
        expect(w.code).toMatch(/^twin\.[a-z-]+$/);
        expect(w.message.startsWith('fuzz.csv')).toBe(true);
      }
      if (warnings.some((w) => w.code === 'twin.missing-value')) counts.missing++;
      counts.read++;
    }
    expect(counts.read).toBeGreaterThan(100);
    expect(counts.rejected).toBeGreaterThan(100);
    expect(counts.missing).toBeGreaterThan(5); // overflow and NaN cells kept as missing values
  });
});
