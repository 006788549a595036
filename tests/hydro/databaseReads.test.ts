/** The public non-allocating reads of HydroDatabase agree with the allocating ones (the pages' charts use them). */
import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { readWamit } from '../../src/io/wamit.js';

const data = (ext: string): string => readFileSync(new URL(`../../data/barge/barge.${ext}`, import.meta.url), 'utf8');
const db = readWamit({ '1': data('1'), '3': data('3'), hst: data('hst') });

describe('HydroDatabase entry reads', () => {
  it('addedMassEntry and dampingEntry equal addedMass(i)[r][c] and damping(i)[r][c], by index or DOF name', () => {
    for (const ip of [0, 7, db.periods.length - 1]) {
      expect(db.addedMassEntry(ip, 2, 2)).toBe(db.addedMass(ip)[2]![2]);
      expect(db.addedMassEntry(ip, 'surge', 'pitch')).toBe(db.addedMass(ip)[0]![4]);
      expect(db.dampingEntry(ip, 'roll', 3)).toBe(db.damping(ip)[3]![3]);
    }
    expect(() => db.addedMassEntry(db.periods.length, 0, 0)).toThrow(`HydroDatabase: period index ${db.periods.length} outside 0..${db.periods.length - 1}.`);
  });

  it('excitationInto writes excitation(i, h) interleaved into out and returns it', () => {
    const out = new Float64Array(12);
    expect(db.excitationInto(5, 1, out)).toBe(out);
    const expected = db.excitation(5, 1).flatMap((x) => [x.re, x.im]);
    expect(Array.from(out)).toEqual(expected);
    expect(Array.from(db.excitationInto(5, 1))).toEqual(expected);
    expect(() => db.excitationInto(0, db.headings.length, out)).toThrow(/heading index/);
  });
});
