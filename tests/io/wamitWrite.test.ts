import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { HydroDatabase, parseWamit4, parseWamitDrift, parseWamitMmx, raoTableFromWamit4, readWamit, rigidBodyMassMatrix, writeWamit, writeWamit4, writeWamitMmx, VesselHydroError, WamitParseError, type WamitFiles } from '../../src/index.js';
import { thrown } from '../helpers/thrown.js';

const read = (name: string): WamitFiles => {
  const at = (ext: string) => readFileSync(new URL(`../../data/${name}/${name}.${ext}`, import.meta.url), 'utf8');
  return { '1': at('1'), '3': at('3'), hst: at('hst') };
};

/** Largest |a − b| over the largest |b| of a list of numbers. */
function relative(a: ArrayLike<number>, b: ArrayLike<number>): number {
  let scale = 0;
  let worst = 0;
  for (let k = 0; k < b.length; k++) {
    scale = Math.max(scale, Math.abs(b[k]!));
    worst = Math.max(worst, Math.abs(a[k]! - b[k]!));
  }
  return scale === 0 ? worst : worst / scale;
}

function expectSame(back: HydroDatabase, db: HydroDatabase, tolerance: number): void {
  expect(back.dofCount).toBe(db.dofCount);
  expect(back.periods.length).toBe(db.periods.length);
  expect(relative(back.periods, db.periods)).toBeLessThan(1e-9);
  expect(relative(back.headings, db.headings)).toBeLessThan(1e-9);
  for (let ip = 0; ip < db.periods.length; ip++) {
    // Every matrix entry to print precision (7 digits) of the matrix's largest entry, per block of units.
    expect(relative(back.addedMassRowMajor(ip), db.addedMassRowMajor(ip))).toBeLessThan(tolerance);
    expect(relative(back.dampingRowMajor(ip), db.dampingRowMajor(ip))).toBeLessThan(tolerance);
    for (let ih = 0; ih < db.headings.length; ih++) {
      const offset = db.excitationOffset(ip, ih);
      const n2 = 2 * db.dofCount;
      expect(relative(back.excitationInterleaved().subarray(offset, offset + n2), db.excitationInterleaved().subarray(offset, offset + n2))).toBeLessThan(tolerance);
    }
  }
  expect(relative(back.restoringRowMajor(), db.restoringRowMajor())).toBeLessThan(tolerance);
  // The ω = 0 and ω = ∞ rows (PER −1 and 0).
  for (const [a, b] of [[back.addedMassZeroFrequencyFlat, db.addedMassZeroFrequencyFlat], [back.addedMassInfiniteFrequencyFlat, db.addedMassInfiniteFrequencyFlat]] as const) {
    expect(a === null).toBe(b === null);
    if (a !== null && b !== null) expect(relative(a, b)).toBeLessThan(tolerance);
  }
  // Entry by entry: each value to 7 significant digits of itself (plus the matrix's rounding floor).
  const a0 = db.addedMassRowMajor(0);
  const a1 = back.addedMassRowMajor(0);
  for (let k = 0; k < a0.length; k++) expect(Math.abs(a1[k]! - a0[k]!)).toBeLessThanOrEqual(1e-6 * Math.abs(a0[k]!) + 1e-12 * Math.max(...a0.map(Math.abs)));
}

describe('writeWamit', () => {
  for (const name of ['fpso', 'side-by-side']) {
    it(`${name}: readWamit(writeWamit(db)) gives the same numbers (ULEN 1 and ULEN 10)`, () => {
      const db = readWamit(read(name));
      if (name === 'fpso') expect(db.addedMassZeroFrequencyFlat).not.toBeNull();
      expectSame(readWamit(writeWamit(db)), db, 1e-6);
      const scaled = writeWamit(db, { ulen: 10 });
      expectSame(readWamit(scaled, { ulen: 10 }), db, 1e-6);
      // Nondimensional: C̄33 = C33 / (ρ g L²).
      const c33 = scaled.hst.split('\n').find((line) => /^\s+3\s+3\s/.test(line))!;
      expect(Number(c33.trim().split(/\s+/)[2]) * 1025 * 9.81 * 100).toBeCloseTo(db.restoringAt('heave', 'heave'), -2);
    });
  }

  it('writes the file text readWamit reads: the files it was read from, to print precision', () => {
    const files = read('fpso');
    const written = writeWamit(readWamit(files));
    // The first .hst rows of both files hold the same numbers.
    const numbers = (text: string) => text.trim().split(/\s+/).map(Number);
    expect(relative(numbers(written.hst), numbers(files.hst!))).toBeLessThan(1e-6);
    expect(written['8']).toBeUndefined();
  });

  it('writes mean drift as .8 (surge, sway, yaw per body) that readWamit reads back', () => {
    const db = readWamit(read('side-by-side'));
    const nP = db.periods.length;
    const nH = db.headings.length;
    const values = new Float64Array(nP * nH * 12);
    for (let ip = 0; ip < nP; ip++) {
      for (let ih = 0; ih < nH; ih++) {
        const k = (ip * nH + ih) * 12;
        values[k] = 1e4 * Math.cos(db.headings[ih]!) * (1 + ip);
        values[k + 1] = -2e4 * Math.sin(db.headings[ih]!);
        values[k + 5] = 3e5 * Math.sin(2 * db.headings[ih]!);
        values[k + 6] = -0.5 * values[k]!;
        values[k + 11] = 123.456;
      }
    }
    const withDrift = new HydroDatabase({
      periods: db.periods, headings: db.headings, dofCount: 12,
      addedMass: Array.from(db.periods, (_p, i) => db.addedMassRowMajor(i)), damping: Array.from(db.periods, (_p, i) => db.dampingRowMajor(i)),
      excitation: db.excitationInterleaved(), restoring: db.restoringRowMajor(),
      meanDrift: { values, method: 'far-field' },
    });
    const files = writeWamit(withDrift, { ulen: 2 });
    const rows = files['8']!.trim().split('\n');
    expect(rows.length).toBe(nP * nH * 6);
    expect(rows.map((row) => Number(row.trim().split(/\s+/)[3])).slice(0, 6)).toEqual([1, 2, 6, 7, 8, 12]);
    const back = readWamit(files, { ulen: 2 });
    expect(back.hasMeanDrift).toBe(true);
    expect(relative(back.meanDriftData!.values, values)).toBeLessThan(1e-6);
    const parsed = parseWamitDrift(files['8']!, { ulen: 2 });
    expect(parsed.dofCount).toBe(12);
    expect(parsed.values[11]).toBeCloseTo(123.456, 3);
  });

  it('rejects a bad option; parseWamitDrift names a malformed row', () => {
    const db = readWamit(read('fpso'));
    expect(thrown(() => writeWamit(db, { ulen: 0 }), VesselHydroError).message).toBe('writeWamit: option ulen must be a positive finite number, got 0.');
    const error = thrown(() => parseWamitDrift('  4.0  0.0  0.0  1  1.0  0.0  1.0\n', { fileName: 'run.8' }), WamitParseError);
    expect(error.message).toBe('run.8, line 1: the last row has 7 columns, expected 8 (PER BETA1 BETA2 I |F| phase Re F Im F): the file looks truncated; export it again or delete the incomplete row.');
  });

  it('writeWamit4 writes the .4 that parseWamit4 reads back (Capytaine barge RAOs, ULEN 1 and 5)', () => {
    const parsed = parseWamit4(readFileSync(new URL('../../data/barge/barge.4', import.meta.url), 'utf8'));
    const table = raoTableFromWamit4(parsed);
    for (const ulen of [1, 5]) {
      const back = parseWamit4(writeWamit4(table, { ulen }), { ulen });
      expect(Array.from(back.periods)).toEqual(Array.from(parsed.periods));
      expect(relative(back.headings, parsed.headings)).toBeLessThan(1e-9);
      expect(relative(back.values, parsed.values)).toBeLessThan(1e-6);
    }
    expect(thrown(() => writeWamit4(table, { ulen: -1 }), VesselHydroError).code).toBe('wamit.invalid-option');
  });

  it('writeWamitMmx writes the mass and external matrices that parseWamitMmx reads back, two bodies', () => {
    const m = rigidBodyMassMatrix({ mass: 2.5e6, cog: [1, 0, -2], radiiOfGyration: [8, 20, 21] });
    const mass = Array.from({ length: 12 }, (_, i) => Array.from({ length: 12 }, (_, j) => (Math.floor(i / 6) === Math.floor(j / 6) ? m[i % 6]![j % 6]! : 0)));
    const stiffness = Array.from({ length: 12 }, (_, i) => Array.from({ length: 12 }, (_, j) => (i === j ? 1e5 * (i + 1) : i === j + 6 || j === i + 6 ? -3e4 : 0)));
    const text = writeWamitMmx({ mass, externalStiffness: stiffness });
    const back = parseWamitMmx(text, { onWarning: () => { throw new Error('no warning expected: the title line names the columns'); } });
    for (let i = 0; i < 12; i++) {
      for (let j = 0; j < 12; j++) {
        expect(Math.abs(back.mass![i]![j]! - mass[i]![j]!)).toBeLessThanOrEqual(1e-6 * Math.abs(mass[i]![j]!));
        expect(Math.abs(back.externalStiffness![i]![j]! - stiffness[i]![j]!)).toBeLessThanOrEqual(1e-6 * Math.abs(stiffness[i]![j]!));
        expect(back.externalDamping![i]![j]).toBe(0);
      }
    }
  });
});
