/** The cells of the simulation layer's CSV exports (RFC 4180): numbers and quoted text fields. Module-internal. */

/** `x` with `digits` significant digits (shortest form), `NaN`, `Infinity` or `-Infinity`. */
export function csvNumber(x: number, digits: number): string {
  if (!Number.isFinite(x)) return Number.isNaN(x) ? 'NaN' : x > 0 ? 'Infinity' : '-Infinity';
  return String(Number(x.toPrecision(digits)));
}

/** `s` as a CSV field: quoted (inner quotes doubled) when it holds a quote, comma or line break. */
export function csvField(s: string): string {
  return /[",\n\r]/.test(s) ? `"${s.replace(/"/g, '""')}"` : s;
}
