/**
 * Static SVG line plots written at build time (no script, no inline style: colours are SVG presentation
 * attributes, which a `default-src 'self'` Content-Security-Policy allows).
 */
import { escapeHtml } from './html.js';

/** `text` escaped for SVG, each TeX-style `^{…}` (e.g. e^{+iωt}) raised as a superscript `<tspan>`. */
export function svgSuperscripts(text: string): string {
  return text
    .split(/(\^\{[^}]*\})/)
    .map((part) => (/^\^\{[^}]*\}$/.test(part) ? `<tspan dy="-4" font-size="9">${escapeHtml(part.slice(2, -1))}</tspan><tspan dy="4">\u200b</tspan>` : escapeHtml(part)))
    .join('');
}

/** One curve or marker set. */
export interface PlotSeries {
  label: string;
  x: ArrayLike<number>;
  y: ArrayLike<number>;
  color: string;
  /** `line` (default), `markers` or both. */
  mode?: 'line' | 'markers' | 'line+markers';
  dashed?: boolean;
}

/** A plot: axes labels with units, series, optional log axes and fixed ranges. */
export interface PlotSpec {
  title: string;
  xLabel: string;
  yLabel: string;
  series: readonly PlotSeries[];
  width?: number;
  height?: number;
  xLog?: boolean;
  yLog?: boolean;
  xRange?: [number, number];
  yRange?: [number, number];
  /** Draws the line y = x (parity plots). */
  diagonal?: boolean;
}

/** "Nice" tick values covering [lo, hi] (about `count` of them). */
export function niceTicks(lo: number, hi: number, count = 5): number[] {
  if (!(hi > lo)) return [lo];
  const raw = (hi - lo) / count;
  const mag = 10 ** Math.floor(Math.log10(raw));
  const step = [1, 2, 2.5, 5, 10].map((m) => m * mag).find((s) => s >= raw) ?? 10 * mag;
  const out: number[] = [];
  for (let v = Math.ceil(lo / step - 1e-9) * step; v <= hi + 1e-9 * step; v += step) out.push(Math.abs(v) < 1e-12 * step ? 0 : v);
  return out;
}

function range(values: number[], log: boolean): [number, number] {
  const v = values.filter((x) => Number.isFinite(x) && (!log || x > 0));
  if (v.length === 0) return log ? [1, 10] : [0, 1];
  let lo = Math.min(...v);
  let hi = Math.max(...v);
  if (log) return [10 ** Math.floor(Math.log10(lo)), 10 ** Math.ceil(Math.log10(hi))];
  if (hi === lo) {
    lo -= Math.abs(lo) * 0.1 + 1e-12;
    hi += Math.abs(hi) * 0.1 + 1e-12;
  }
  const pad = 0.05 * (hi - lo);
  return [lo - (lo >= 0 && lo - pad < 0 ? lo : pad), hi + pad];
}

/** A tick label: shortest of the plain and exponent forms, trailing zeros dropped. */
function tickLabel(t: number): string {
  if (t === 0) return '0';
  const a = Math.abs(t);
  if (a >= 1e5 || a < 1e-3) return t.toExponential(1).replace(/\.0e/, 'e').replace('e+', 'e');
  return String(Number(t.toPrecision(4)));
}

/** A power of ten as `1e5`. */
function logLabel(t: number): string {
  const e = Math.round(Math.log10(t));
  return e >= -2 && e <= 3 ? String(10 ** e >= 1 ? 10 ** e : Number((10 ** e).toPrecision(1))) : `1e${e}`;
}

/** The plot as an inline `<svg>` inside a `<figure>` with a legend. */
export function svgPlot(spec: PlotSpec): string {
  const width = spec.width ?? 480;
  const height = spec.height ?? 260;
  const m = { left: 66, right: 12, top: 26, bottom: 40 };
  const pw = width - m.left - m.right;
  const ph = height - m.top - m.bottom;
  const xs = spec.series.flatMap((s) => Array.from(s.x));
  const ys = spec.series.flatMap((s) => Array.from(s.y));
  const [x0, x1] = spec.xRange ?? range(xs, !!spec.xLog);
  const [y0, y1] = spec.yRange ?? range(ys, !!spec.yLog);
  const tx = (x: number): number => spec.xLog ? (Math.log10(x / x0) / Math.log10(x1 / x0)) * pw : ((x - x0) / (x1 - x0)) * pw;
  const ty = (y: number): number => ph - (spec.yLog ? (Math.log10(y / y0) / Math.log10(y1 / y0)) * ph : ((y - y0) / (y1 - y0)) * ph);
  const ticks = (lo: number, hi: number, log: boolean): number[] => {
    if (!log) return niceTicks(lo, hi);
    const out: number[] = [];
    for (let e = Math.round(Math.log10(lo)); e <= Math.round(Math.log10(hi)); e++) out.push(10 ** e);
    return out.length > 7 ? out.filter((_, i) => i % Math.ceil(out.length / 6) === 0) : out;
  };
  const parts: string[] = [];
  parts.push(`<rect x="0" y="0" width="${pw}" height="${ph}" fill="#ffffff" stroke="#999999"/>`);
  for (const t of ticks(x0, x1, !!spec.xLog)) {
    const x = tx(t).toFixed(1);
    parts.push(`<line x1="${x}" y1="0" x2="${x}" y2="${ph}" stroke="#e4e4e4"/>`);
    parts.push(`<text x="${x}" y="${ph + 14}" text-anchor="middle" font-size="10" fill="#333333">${escapeHtml(spec.xLog ? logLabel(t) : tickLabel(t))}</text>`);
  }
  for (const t of ticks(y0, y1, !!spec.yLog)) {
    const y = ty(t).toFixed(1);
    parts.push(`<line x1="0" y1="${y}" x2="${pw}" y2="${y}" stroke="#e4e4e4"/>`);
    parts.push(`<text x="-4" y="${y}" dy="3" text-anchor="end" font-size="10" fill="#333333">${escapeHtml(spec.yLog ? logLabel(t) : tickLabel(t))}</text>`);
  }
  if (spec.diagonal) {
    const a = Math.max(x0, y0);
    const b = Math.min(x1, y1);
    parts.push(`<line x1="${tx(a).toFixed(1)}" y1="${ty(a).toFixed(1)}" x2="${tx(b).toFixed(1)}" y2="${ty(b).toFixed(1)}" stroke="#888888" stroke-dasharray="4 3"/>`);
  }
  const inside = (x: number, y: number): boolean => Number.isFinite(x) && Number.isFinite(y) && (!spec.xLog || x > 0) && (!spec.yLog || y > 0);
  for (const s of spec.series) {
    const mode = s.mode ?? 'line';
    const pts: [number, number][] = [];
    for (let i = 0; i < s.x.length; i++) if (inside(s.x[i]!, s.y[i]!)) pts.push([tx(s.x[i]!), ty(s.y[i]!)]);
    if (mode !== 'markers' && pts.length > 1) {
      const d = pts.map(([x, y], i) => `${i ? 'L' : 'M'}${x.toFixed(1)} ${y.toFixed(1)}`).join('');
      parts.push(`<path d="${d}" fill="none" stroke="${escapeHtml(s.color)}" stroke-width="1.6"${s.dashed ? ' stroke-dasharray="5 3"' : ''}><title>${escapeHtml(s.label)}</title></path>`);
    }
    if (mode !== 'line') {
      for (const [x, y] of pts) parts.push(`<circle cx="${x.toFixed(1)}" cy="${y.toFixed(1)}" r="2.4" fill="none" stroke="${escapeHtml(s.color)}"/>`);
    }
  }
  const svg =
    `<svg xmlns="http://www.w3.org/2000/svg" class="plot" viewBox="0 0 ${width} ${height}" width="${width}" height="${height}" role="img" aria-label="${escapeHtml(spec.title.replace(/\^\{([^}]*)\}/g, '^($1)'))}">` +
    `<text x="${width / 2}" y="15" text-anchor="middle" font-size="12" font-weight="bold" fill="#111111">${svgSuperscripts(spec.title)}</text>` +
    `<g transform="translate(${m.left},${m.top})">${parts.join('')}</g>` +
    `<text x="${m.left + pw / 2}" y="${height - 6}" text-anchor="middle" font-size="11" fill="#111111">${escapeHtml(spec.xLabel)}</text>` +
    `<text transform="translate(12,${m.top + ph / 2}) rotate(-90)" text-anchor="middle" font-size="11" fill="#111111">${escapeHtml(spec.yLabel)}</text>` +
    `</svg>`;
  const legend = spec.series
    .map((s) => `<li><svg width="22" height="10" aria-hidden="true"><line x1="1" y1="5" x2="21" y2="5" stroke="${escapeHtml(s.color)}" stroke-width="2"${s.dashed ? ' stroke-dasharray="4 2"' : ''}${(s.mode ?? 'line') === 'markers' ? ' stroke-opacity="0"' : ''}/>${(s.mode ?? 'line') !== 'line' ? `<circle cx="11" cy="5" r="2.6" fill="none" stroke="${escapeHtml(s.color)}"/>` : ''}</svg>${escapeHtml(s.label)}</li>`)
    .join('');
  return `<figure class="plot">${svg}<figcaption><ul class="legend">${legend}</ul></figcaption></figure>`;
}
