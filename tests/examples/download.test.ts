// The pages' CSV writer (examples/shared/download.ts): RFC 4180 quoting, numbers at full precision, blanks for
// missing values, so a downloaded table reads back to the numbers shown.
import { describe, expect, it } from 'vitest';
import { toCsv } from '../../examples/shared/download.js';
import { splitCsvLine } from '../../src/twin/csv.js';

describe('toCsv', () => {
  it('quotes what must be quoted and keeps numbers at full precision', () => {
    const text = toCsv(['quantity', 'unit', 'mean'], [['hawser "fwd", breast', 'kN', 305.2345678901234], ['roll', 'deg', NaN], [' padded', '', 1e-20]]);
    expect(text).toBe('quantity,unit,mean\n"hawser ""fwd"", breast",kN,305.2345678901234\nroll,deg,\n" padded",,1e-20\n');
    // Read back by the library's CSV splitter: the same cells.
    const lines = text.trimEnd().split('\n').map((l) => splitCsvLine(l)!.map((c) => c.text));
    expect(lines[1]).toEqual(['hawser "fwd", breast', 'kN', '305.2345678901234']);
    expect(Number(lines[1]![2])).toBe(305.2345678901234);
  });
});
