import type { Fender, Hawser } from '../../src/mooring/hawser.js';

/**
 * −∂(loads)/∂poses of a hawser or fender by central differences over the 6N pose entries, with steps `translation` [m]
 * and `rotation` [rad].
 */
export function numericStiffness(link: Hawser | Fender, poses: readonly number[], steps: { translation: number; rotation: number }): number[][] {
  const n = poses.length;
  const k = Array.from({ length: n }, () => new Array<number>(n).fill(0));
  for (let j = 0; j < n; j++) {
    const step = j % 6 < 3 ? steps.translation : steps.rotation;
    const plus = [...poses];
    const minus = [...poses];
    plus[j]! += step;
    minus[j]! -= step;
    const fp = new Array<number>(n).fill(0);
    const fm = new Array<number>(n).fill(0);
    link.addLoads(plus, fp);
    link.addLoads(minus, fm);
    for (let i = 0; i < n; i++) k[i]![j] = -(fp[i]! - fm[i]!) / (2 * step);
  }
  return k;
}
