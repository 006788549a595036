/**
 * The one number formatter of the example pages: significant digits (never fewer than the integer digits, so
 * 6701 stays 6701 and 6.3 is not printed as 6), powers of ten written as 10⁶, engineering exponents for axes.
 */

const SUPERSCRIPT: Record<string, string> = { '-': '⁻', '+': '⁺', '0': '⁰', '1': '¹', '2': '²', '3': '³', '4': '⁴', '5': '⁵', '6': '⁶', '7': '⁷', '8': '⁸', '9': '⁹' };

/** `n` in superscript digits, e.g. −6 → `⁻⁶`. */
export function superscript(n: number): string {
  return String(n).replace(/./g, (c) => SUPERSCRIPT[c] ?? c);
}

/** `10ᵉ` written with superscript digits (`10⁶`); an empty string for e = 0. */
export function powerOfTen(exponent: number): string {
  return exponent === 0 ? '' : `10${superscript(exponent)}`;
}

/** The multiple of 3 at or below log10(`maxAbs`), so that `maxAbs` / 10ᵉ lies in [1, 1000); 0 for 0 or non-finite. */
export function engineeringExponent(maxAbs: number): number {
  if (!(maxAbs > 0) || !Number.isFinite(maxAbs)) return 0;
  return 3 * Math.floor(Math.log10(maxAbs) / 3 + 1e-12);
}

/**
 * `value` with `digits` significant digits (default 3) and at least its integer digits: 6.3 → `6.30`, 6701 →
 * `6701`, 0.0421 → `0.0421`; |value| < 1e-4 (but not 0) or ≥ 1e9 in exponent form (`1.23e-10`); −0 → `0`.
 */
export function formatNumber(value: number, digits = 3): string {
  if (!Number.isFinite(value)) return String(value);
  if (value === 0) return '0';
  const abs = Math.abs(value);
  if (abs < 1e-4 || abs >= 1e9) return value.toExponential(digits - 1).replace('e+', 'e');
  const decimals = Math.max(0, digits - 1 - Math.floor(Math.log10(abs)));
  const text = value.toFixed(decimals);
  return /^-0(\.0*)?$/.test(text) ? text.slice(1) : text;
}

/** `value` and its unit with a thin space: `6.30 m³`. */
export function formatQuantity(value: number, unit: string, digits = 3): string {
  return `${formatNumber(value, digits)} ${unit}`;
}
