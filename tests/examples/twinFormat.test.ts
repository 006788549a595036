// The twin page's `value ± σ` (examples/twin/format.ts): σ to two significant digits, the value to the same
// decimal place, so a Tp of 9.03 ± 0.04 s is not shown as "9.0 ± 0.0 s".
import { describe, expect, it } from 'vitest';
import { plusMinus } from '../../examples/twin/format.js';

describe('plusMinus', () => {
  it('gives sigma two significant digits and the value the same decimals', () => {
    expect(plusMinus(9.0312, 0.0437)).toBe('9.031 ± 0.044');
    expect(plusMinus(9.0312, 0.437)).toBe('9.03 ± 0.44');
    expect(plusMinus(150.4, 12.3)).toBe('150 ± 12');
    expect(plusMinus(2.5, 0.00001)).toBe('2.5000 ± < 0.0001');
  });

  it('says so when there is no uncertainty', () => {
    expect(plusMinus(9.0312, 0)).toBe('9.03 ± 0 (no uncertainty available)');
    expect(plusMinus(9.0312, NaN)).toBe('9.03 ± unknown');
  });
});
