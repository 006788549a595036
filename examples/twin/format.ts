/** Number formats of the twin page's panels. */

/**
 * `value ± sigma` with sigma to two significant digits and the value to the same decimal place (at most 4
 * decimals, a smaller sigma shown as `< 0.0001`); a sigma that is zero or not finite is written as such, the value then with 3 significant digits.
 */
export function plusMinus(value: number, sigma: number): string {
  if (!(sigma > 0) || !Number.isFinite(sigma)) return `${Number(value.toPrecision(3))} ± ${Number.isFinite(sigma) ? '0 (no uncertainty available)' : 'unknown'}`;
  const decimals = Math.min(4, Math.max(0, 1 - Math.floor(Math.log10(sigma))));
  const shown = sigma.toFixed(decimals);
  return Number(shown) === 0 ? `${value.toFixed(decimals)} ± < ${(10 ** -decimals).toFixed(decimals)}` : `${value.toFixed(decimals)} ± ${shown}`;
}
