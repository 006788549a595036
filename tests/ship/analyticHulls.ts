/**
 * Hulls with closed-form hydrostatics, shared by tests/ship/hydrostatics.test.ts and the validation page
 * (tools/docs/validation.ts): Vessel.js half-breadth tables (fractions of BOA/2 on fractions of Depth × LOA).
 */
import type { HullSpec } from '../../src/ship/spec.js';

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
