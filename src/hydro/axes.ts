/**
 * Lookup by value on the axes of hydrodynamic grids (period, ω, heading), shared by `HydroDatabase` and
 * `RaoTable`: the index of a grid value within a tolerance, or an error naming the nearest values.
 */
import { VesselHydroError } from '../errors.js';

/** Options of the lookups by value (`periodIndex`, `omegaIndex`, `headingIndex`). */
export interface AxisLookupOptions {
  /**
   * Largest accepted difference between the requested and the grid value: relative for periods and frequencies
   * (default 1e-6, so values printed with six digits match), absolute in rad for headings (default 1e-6 rad).
   */
  tolerance?: number;
}

const TWO_PI = 2 * Math.PI;

/** Signed difference a − b of two headings [rad], reduced to (−π, π]. */
function headingDifference(a: number, b: number): number {
  let d = (a - b) % TWO_PI;
  if (d > Math.PI) d -= TWO_PI;
  else if (d <= -Math.PI) d += TWO_PI;
  return d;
}

/**
 * Index of `value` in `axis`: relative tolerance for `kind` `relative`, absolute on the circle (mod 2π) for
 * `heading`. The closest grid value within tolerance wins.
 * @throws VesselHydroError `hydro.value-not-found` (field `field`) naming the nearest grid values, in `unit`
 */
export function axisIndex(axis: ArrayLike<number>, value: number, kind: 'relative' | 'heading', what: { owner: string; field: string; unit: string; scale?: number }, options: AxisLookupOptions = {}): number {
  const tolerance = options.tolerance ?? 1e-6;
  if (!Number.isFinite(value)) throw new VesselHydroError('hydro.value-not-found', `${what.owner}: ${what.field} must be a finite number, got ${value}.`, { field: what.field });
  let best = -1;
  let bestDistance = Infinity;
  for (let i = 0; i < axis.length; i++) {
    const distance = kind === 'heading' ? Math.abs(headingDifference(axis[i]!, value)) : Math.abs(axis[i]! - value);
    if (distance < bestDistance) {
      bestDistance = distance;
      best = i;
    }
  }
  const allowed = kind === 'heading' ? tolerance : tolerance * Math.abs(value);
  if (best >= 0 && bestDistance <= allowed) return best;
  const scale = what.scale ?? 1;
  const nearest = Array.from(axis, (v, i) => ({ v, i, d: kind === 'heading' ? Math.abs(headingDifference(v, value)) : Math.abs(v - value) }))
    .sort((a, b) => a.d - b.d)
    .slice(0, 2)
    .sort((a, b) => a.i - b.i)
    .map((e) => `${Number((e.v * scale).toPrecision(6))} ${what.unit} (index ${e.i})`);
  throw new VesselHydroError('hydro.value-not-found', `${what.owner}: ${what.field} ${Number((value * scale).toPrecision(6))} ${what.unit} is not on the grid; the nearest are ${nearest.join(' and ')}. Interpolate, or pick a grid value.`, { field: what.field });
}
