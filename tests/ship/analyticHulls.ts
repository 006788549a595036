/**
 * Hulls with closed-form hydrostatics, shared by tests/ship/hydrostatics.test.ts and the validation page
 * (tools/docs/validation.ts): Vessel.js half-breadth tables (fractions of BOA/2 on fractions of Depth × LOA).
 */
import type { HullSpec } from '../../src/ship/spec.js';
import type { Hydrostatics } from '../../src/ship/hydrostatics.js';

/** A box L × B × D: the table is exact for every draft. */
export function boxHull(L: number, B: number, D: number): HullSpec {
  return {
    attributes: { LOA: L, BOA: B, Depth: D, APP: 0 },
    halfBreadths: { waterlines: [0, 1], stations: [0, 1], table: [[1, 1], [1, 1]] },
  };
}

/** A prism with a V section: half-breadth b(z) = (B/2) z/D from 0 at the keel (exact table). */
export function prismHull(L: number, B: number, D: number): HullSpec {
  return { attributes: { LOA: L, BOA: B, Depth: D }, halfBreadths: { waterlines: [0, 1], stations: [0, 1], table: [[0, 0], [1, 1]] } };
}

/** Wigley hull y = (B/2)(1 − (2x/L)²)(1 − (z'/T)²), z' depth below the design waterline, tabulated on nWl × nSt offsets up to it. */
export function wigleyHull(L: number, B: number, T: number, nWl: number, nSt: number): HullSpec {
  const waterlines = Array.from({ length: nWl }, (_, i) => i / (nWl - 1));
  const stations = Array.from({ length: nSt }, (_, j) => j / (nSt - 1));
  const table = waterlines.map((w) =>
    stations.map((s) => {
      const xi = 2 * s - 1; // 2x/L with x from midship
      const zeta = 1 - w; // depth below the waterline / T
      return (1 - xi * xi) * (1 - zeta * zeta);
    }),
  );
  return { attributes: { LOA: L, BOA: B, Depth: T }, halfBreadths: { waterlines, stations, table } };
}

/** A closed-form hydrostatic quantity: the `Hydrostatics` field, the formula as text, its exact value. */
export type ClosedForm = [key: keyof Hydrostatics, formula: string, exact: number];

/** Closed forms of the box L × B at draft T (the box's table is exact: hullHydrostatics meets them to round-off). */
export function boxClosedForms(L: number, B: number, T: number): ClosedForm[] {
  return [['volume', 'LBT', L * B * T], ['kb', 'T/2', T / 2], ['bmt', 'B²/(12T)', (B * B) / (12 * T)], ['bml', 'L²/(12T)', (L * L) / (12 * T)], ['waterplaneArea', 'LB', L * B], ['lcb', 'L/2', L / 2], ['lcf', 'L/2', L / 2], ['wettedArea', 'LB + 2(L + B)T', L * B + 2 * (L + B) * T], ['cb', '1', 1]];
}

/** Closed forms of the V-section prism L × B × D at draft T, w = (B/2)T/D the half-breadth at the waterline (exact table). */
export function prismClosedForms(L: number, B: number, D: number, T: number): ClosedForm[] {
  const w = (B / 2) * (T / D);
  return [['volume', 'L·w·T, w = (B/2)T/D', L * w * T], ['kb', '2T/3', (2 * T) / 3], ['bmt', '(2/3)w²/T', ((2 / 3) * w * w) / T], ['bml', 'L²/(12T)', (L ** 3 * 2 * w) / 12 / (L * w * T)], ['bwl', '2w', 2 * w], ['cb', '1/2', 0.5], ['cm', '1/2', 0.5], ['wettedArea', '2L√(T² + w²) + 2wT', 2 * L * Math.hypot(T, w) + 2 * w * T]];
}

/** Closed forms of the analytic Wigley hull L × B × T at its design draft (met to the discretisation of its table). */
export function wigleyClosedForms(L: number, B: number, T: number): ClosedForm[] {
  return [['volume', '(4/9)LBT', (4 / 9) * L * B * T], ['cb', '4/9', 4 / 9], ['cwp', '2/3', 2 / 3], ['cm', '2/3', 2 / 3], ['cp', '2/3', 2 / 3], ['kb', '5T/8', (5 * T) / 8], ['bmt', '3B²/(35T)', (3 * B * B) / (35 * T)], ['bml', '3L²/(40T)', (3 * L * L) / (40 * T)]];
}
