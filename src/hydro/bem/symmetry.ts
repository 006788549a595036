/**
 * The y = 0 mirror symmetry of a panel set: which panels pair up, so that the influence system can split into a
 * symmetric and an antisymmetric half-size system (influenceSystem.ts).
 * @internal
 */
import type { PanelSet } from './rankine.js';

/** Rows of the half y ≥ 0 and their mirror partners (see {@link mirrorPairs}). */
export interface MirrorPairs {
  /** The panels with y > 0, then those on y = 0. */
  half: Int32Array;
  /** The mirror partner of each entry of `half` (the panel itself on y = 0). */
  mirror: Int32Array;
  /** How many entries of `half` have a distinct partner (the first ones). */
  pairCount: number;
}

/**
 * Mirror images about y = 0: when every panel p has a partner with the mirrored centroid, area and normal, or lies
 * on y = 0 and is its own mirror (centroid on the plane, n_y = 0, corners symmetric: e.g. keel panels across the
 * centreline), the rows to assemble (`half`: the panels with y > 0, then those on y = 0), their partners (`mirror`,
 * the panel itself on y = 0) and the number of paired rows; else null.
 */
export function mirrorPairs(set: PanelSet): MirrorPairs | null {
  const n = set.count;
  if (n < 2) return null;
  let size = 0;
  for (let p = 0; p < n; p++) size = Math.max(size, set.radii[p]!);
  const tol = 1e-6 * Math.max(size, 1e-9);
  const key = (x: number, y: number, z: number): string => `${Math.round(x / tol)},${Math.round(y / tol)},${Math.round(z / tol)}`;
  const index = new Map<string, number>();
  for (let p = 0; p < n; p++) index.set(key(set.centroids[3 * p]!, set.centroids[3 * p + 1]!, set.centroids[3 * p + 2]!), p);
  const half: number[] = [];
  const mirror: number[] = [];
  const self: number[] = [];
  const c = set.corners;
  for (let p = 0; p < n; p++) {
    const y = set.centroids[3 * p + 1]!;
    if (Math.abs(y) <= tol) {
      if (Math.abs(set.normals[3 * p + 1]!) > 1e-6) return null;
      // every corner has its mirror among the panel's corners
      for (let v = 0; v < 4; v++) {
        let found = false;
        for (let w = 0; w < 4 && !found; w++) {
          found = Math.abs(c[12 * p + 3 * v]! - c[12 * p + 3 * w]!) <= tol && Math.abs(c[12 * p + 3 * v + 1]! + c[12 * p + 3 * w + 1]!) <= tol && Math.abs(c[12 * p + 3 * v + 2]! - c[12 * p + 3 * w + 2]!) <= tol;
        }
        if (!found) return null;
      }
      self.push(p);
      continue;
    }
    if (y < 0) continue;
    const q = index.get(key(set.centroids[3 * p]!, -y, set.centroids[3 * p + 2]!));
    if (q === undefined) return null;
    if (Math.abs(set.areas[q]! - set.areas[p]!) > 1e-6 * set.areas[p]!) return null;
    const dn = Math.abs(set.normals[3 * q]! - set.normals[3 * p]!) + Math.abs(set.normals[3 * q + 1]! + set.normals[3 * p + 1]!) + Math.abs(set.normals[3 * q + 2]! - set.normals[3 * p + 2]!);
    if (dn > 1e-6) return null;
    half.push(p);
    mirror.push(q);
  }
  const pairCount = half.length;
  if (pairCount === 0 || 2 * pairCount + self.length !== n) return null;
  return { half: Int32Array.from([...half, ...self]), mirror: Int32Array.from([...mirror, ...self]), pairCount };
}
