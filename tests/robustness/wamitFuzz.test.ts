// Hostile values in WAMIT files (issue 24): seeded edits of the barge's .1, .3, .4, .hst and .8 and the ellipsoid's
// .mmx — overflowing numbers, huge DOF indices, headings of 1e308°, frequencies whose period is Infinity — under
// absurd length scales. Each case reads to data that is finite everywhere (periods, headings, values) or is refused
// with a WamitParseError that has a code and names the file and line: never a bare RangeError, never Infinity data.
import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { parseWamit1, parseWamit3, parseWamit4, parseWamitDrift, parseWamitHst, parseWamitMmx, WamitParseError, type WamitOptions } from '../../src/index.js';
import { hostileText, seeded } from '../helpers/fuzz.js';

const barge = (ext: string): string => readFileSync(new URL(`../../data/barge/barge.${ext}`, import.meta.url), 'utf8');
const mmx = readFileSync(new URL('../fixtures/external/wecsim-ellipsoid/ellipsoid.mmx', import.meta.url), 'utf8');

/** Every number in `value` (typed arrays, arrays, nested objects) is finite. */
function allFinite(value: unknown): boolean {
  if (typeof value === 'number') return Number.isFinite(value);
  if (value === null || typeof value !== 'object') return true;
  if (ArrayBuffer.isView(value)) return (value as Float64Array).every(Number.isFinite);
  return Object.values(value as Record<string, unknown>).every(allFinite);
}

const READERS: [string, string, (text: string, o: WamitOptions) => unknown][] = [
  ['barge.1', barge('1'), parseWamit1],
  ['barge.3', barge('3'), parseWamit3],
  ['barge.4', barge('4'), (text, o) => parseWamit4(text, { ...o, producer: o.ulen === 2 ? 'hams' : 'wamit' })],
  ['barge.hst', barge('hst'), parseWamitHst],
  ['barge.8', barge('8'), parseWamitDrift],
  ['ellipsoid.mmx', mmx, parseWamitMmx],
];
const ULENS = [1, 1, 2, 1e60, 1e100, 1e200, 1e-200];

describe('WAMIT readers on hostile values', () => {
  it('6 readers × 100 seeded cases: finite data everywhere, or a WamitParseError with code and line', () => {
    const pick = seeded(1955);
    for (const [fileName, text, read] of READERS) {
      const counts = { read: 0, rejected: 0 };
      for (let k = 0; k < 100; k++) {
        const mutated = hostileText(text, pick);
        const options = { fileName, ulen: ULENS[pick(ULENS.length)]! };
        let data: unknown;
        try {
          data = read(mutated, options);
        } catch (error) {
          expect(error).toBeInstanceOf(WamitParseError);
          const e = error as WamitParseError;
          expect(e.code).toMatch(/^wamit\.[a-z-]+$/);
          expect(Number.isInteger(e.line) && e.line >= 0).toBe(true);
          expect(e.message.startsWith(e.line > 0 ? `${fileName}, line ${e.line}: ` : `${fileName}: `)).toBe(true);
          counts.rejected++;
          continue;
        }
        expect(allFinite(data)).toBe(true);
        const d = data as { dofCount?: number; headings?: Float64Array };
        if (d.dofCount !== undefined) expect(d.dofCount).toBeLessThanOrEqual(600);
        if (d.headings !== undefined) for (const h of d.headings) expect(Math.abs(h)).toBeLessThanOrEqual(2 * Math.PI);
        counts.read++;
      }
      // Both outcomes occur for every reader (a sign flip or a smaller value is still a valid file).
      expect(counts.read, fileName).toBeGreaterThan(5);
      expect(counts.rejected, fileName).toBeGreaterThan(20);
    }
  });
});
