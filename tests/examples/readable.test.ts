// The pages' shared number formatting and chart axes (examples/shared/format.ts, axes.ts) and the numerical-zero
// rule (numericalZero.ts): significant digits, one power of ten per axis, ranges that always hold numbered ticks.
import { describe, expect, it } from 'vitest';
import { engineeringExponent, formatNumber, formatQuantity, powerOfTen } from '../../examples/shared/format.js';
import { axisExponent, axisLabel, niceCeil, readableRange, tickTexts } from '../../examples/shared/axes.js';
import { isNumericalZero, maxAbs, NUMERICAL_ZERO, sameKindDofs } from '../../examples/shared/numericalZero.js';

describe('formatNumber (significant digits, integer digits kept)', () => {
  it('keeps the decimals a volume of 6.3 m³ needs and every digit of 6701', () => {
    expect(formatNumber(6.3)).toBe('6.30');
    expect(formatQuantity(6.3, 'm³')).toBe('6.30 m³');
    expect(formatNumber(6701.4)).toBe('6701');
    expect(formatNumber(0.0421)).toBe('0.0421');
    expect(formatNumber(-12.345, 4)).toBe('-12.35');
    expect(formatNumber(0)).toBe('0');
    expect(formatNumber(-0.00001)).toBe('-1.00e-5');
    expect(formatNumber(-0.0004)).toBe('-0.000400');
    expect(formatNumber(2.5e9)).toBe('2.50e9');
    expect(formatNumber(Number.NaN)).toBe('NaN');
  });
  it('writes powers of ten with superscripts and picks multiples of three', () => {
    expect(powerOfTen(6)).toBe('10⁶');
    expect(powerOfTen(-3)).toBe('10⁻³');
    expect(powerOfTen(0)).toBe('');
    expect(engineeringExponent(5.8e7)).toBe(6);
    expect(engineeringExponent(1e6)).toBe(6);
    expect(engineeringExponent(999)).toBe(0);
    expect(engineeringExponent(1.2e-10)).toBe(-12);
    expect(engineeringExponent(0)).toBe(0);
  });
});

describe('readable axes', () => {
  it('an A44 axis of 5.79e7 … 5.81e7 kg·m² prints three different ticks in 10⁶ kg·m², not "5.8e7" three times', () => {
    const [lo, hi] = readableRange(5.79e7, 5.81e7, 'auto');
    const e = axisExponent(lo, hi);
    expect(e).toBe(6);
    expect(axisLabel('kg·m²', e)).toBe('[10⁶ kg·m²]');
    expect(axisLabel('kg·m²', e, 'A44')).toBe('A44 [10⁶ kg·m²]');
    expect(tickTexts([5.79e7, 5.8e7, 5.81e7], 1e5, e)).toEqual(['57.9', '58.0', '58.1']);
    expect(lo).toBeLessThanOrEqual(5.79e7);
    expect(hi).toBeGreaterThanOrEqual(5.81e7);
  });
  it('prints plain numbers between 0.01 and 10⁴ and fixes the decimals from the step', () => {
    expect(axisExponent(-0.2, 0.2)).toBe(0);
    expect(axisExponent(0, 1500)).toBe(0);
    expect(axisExponent(0, 2e4)).toBe(3);
    expect(axisExponent(-0.005, 0.005)).toBe(-3);
    expect(tickTexts([-0.25, 0, 0.25], 0.25, 0)).toEqual(['-0.25', '0.00', '0.25']);
    expect(tickTexts([-0.0000001, 20], 20, 0)).toEqual(['0', '20']); // no "-0"
  });
  it('ends ranges on a 1-2-2.5-5 step of at most half the range, so a short plot still has three tick positions', () => {
    expect(niceCeil(0.066)).toBeCloseTo(0.1, 15);
    expect(niceCeil(0.21)).toBeCloseTo(0.25, 15);
    expect(niceCeil(3)).toBe(5);
    expect(niceCeil(1)).toBe(1);
    // The old ±1.1·max range of a 0.06° roll had no tick but 0 at a 24 px spacing; now ±0.1 (ticks at −0.1, 0, 0.1).
    expect(readableRange(-0.04, 0.06, 'symmetric', 1e-3)).toEqual([-0.1, 0.1]);
    expect(readableRange(0, 0, 'symmetric', 1e-3)).toEqual([-1e-3, 1e-3]);
    expect(readableRange(null, 290, 'positive', 1e-3)).toEqual([0, 500]);
    // 3.2 … 7.9 padded by 4 % of 4.7 each side is 3.01 … 8.09; a third of that is 1.69 → step 2 → [2, 10]: ticks 2, 4, …, 10.
    expect(readableRange(3.2, 7.9, 'auto')).toEqual([2, 10]);
    // Starting near zero (below 30 % of the top): the range starts at 0.
    expect(readableRange(0.2, 7.9, 'auto')).toEqual([0, 10]); // 0 … 8.22 padded, a third 2.84 → step 5
  });
  it('widens a flat or all-zero series to the floor instead of magnifying its last digits', () => {
    const [lo, hi] = readableRange(1e-10, 3e-10, 'auto', 1);
    expect(hi - lo).toBeGreaterThanOrEqual(1);
    const [zlo, zhi] = readableRange(0, 0, 'auto');
    expect(zhi - zlo).toBeGreaterThanOrEqual(1);
    const [flo, fhi] = readableRange(5.8e7, 5.8e7, 'auto');
    expect(fhi - flo).toBeGreaterThanOrEqual(5.8e4); // 10⁻³ of the value: four significant digits on the ticks
    expect(fhi - flo).toBeLessThan(1e6);
  });
});

describe('numerical zero (relative floor 1e-6 against the same kind of DOF)', () => {
  it('calls the 1e-10 deg/m roll of a symmetric hull in head seas zero beside a 1 deg/m pitch, not a small real roll', () => {
    expect(NUMERICAL_ZERO).toBe(1e-6);
    expect(isNumericalZero([1e-10, -3e-10, 2e-10], 1.2)).toBe(true);
    expect(isNumericalZero([1e-4, 0.02], 1.2)).toBe(false);
    expect(isNumericalZero([0, 0], 0)).toBe(false); // no reference: not decided here
    expect(maxAbs([1, -3, Number.NaN])).toBe(3);
  });
  it('compares translations with translations and rotations with rotations, per body', () => {
    expect(sameKindDofs(3)).toEqual([3, 4, 5]);
    expect(sameKindDofs(1)).toEqual([0, 1, 2]);
    expect(sameKindDofs(9)).toEqual([9, 10, 11]);
    expect(sameKindDofs(6)).toEqual([6, 7, 8]);
  });
});
