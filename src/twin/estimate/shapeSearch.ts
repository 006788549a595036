/**
 * The search for the best shape: a coarse grid of headings and periods, Levenberg–Marquardt from the best distinct
 * starts, two passes of iteratively reweighted least squares, and the mirrored headings that heave alone cannot tell
 * apart (tried as starts, then held fixed for the ambiguity diagnostic).
 */
import { wrapAngle, wrapSigned, type Shape, type ShapeFit, type ShapeFitResult } from './shapeFit.js';

/** The best fit and the fits held at its distinct mirrored headings, with their cost relative to it (≥ 1). */
export interface ShapeSearchResult {
  best: ShapeFitResult;
  alternatives: { heading: number; costRatio: number }[];
}

/** Coarse starting periods [s] (12 headings 30° apart each). */
const START_PERIODS = [5, 7, 9, 11.5, 14, 17, 21];

/**
 * Up to three starts of the grid, best first, that differ in heading by more than 0.6 rad or in ln Tp by more than
 * 0.3; sets the prior's weight from the best start's residual cost.
 */
function coarseStarts(fit: ShapeFit): Shape[] {
  const starts: { x: Shape; cost: number }[] = [];
  for (let h = 0; h < 12; h++) {
    for (const tp of START_PERIODS) {
      const x = fit.clamp([Math.log(tp), Math.log(3.3), (h * Math.PI) / 6, Math.log(4)]);
      starts.push({ x, cost: fit.cost(x) });
    }
  }
  starts.sort((a, b) => a.cost - b.cost);
  if (fit.bounds.gammaPrior) {
    fit.setPriorWeight(starts[0]!.cost);
    for (const start of starts) start.cost += fit.priorCost(start.x);
  }
  const chosen: Shape[] = [];
  for (const s of starts) {
    if (chosen.length >= 3) break;
    if (chosen.every((c) => Math.abs(wrapSigned(c[2] - s.x[2])) > 0.6 || Math.abs(c[0] - s.x[0]) > 0.3)) chosen.push(s.x);
  }
  return chosen;
}

/** Two passes of reweighting the rows by the current best model, each followed by a new refinement. */
function reweightedFit(fit: ShapeFit, first: ShapeFitResult): ShapeFitResult {
  let best = first;
  for (let pass = 0; pass < 2; pass++) {
    fit.respond(best.x);
    const [h2] = fit.project();
    fit.spectra.reweight(fit.unit, h2);
    fit.respond(best.x);
    fit.setPriorWeight(fit.project()[1]);
    best = fit.refine(best.x, 25);
  }
  return best;
}

/** The mirrored headings −β₀, π − β₀, π + β₀ [rad]. */
const mirrors = (b0: number): number[] => [-b0, Math.PI - b0, Math.PI + b0];

/** Searches the shape from the coarse grid; see the module comment. */
export function searchShape(fit: ShapeFit): ShapeSearchResult {
  const chosen = coarseStarts(fit);
  let best: ShapeFitResult = { x: chosen[0]!, cost: Infinity, iterations: 0 };
  for (const start of chosen) {
    const result = fit.refine(start, 25);
    if (result.cost < best.cost) best = result;
  }
  best = reweightedFit(fit, best);
  // A free fit from each mirror may find a better optimum.
  for (const heading of mirrors(best.x[2])) {
    const result = fit.refine([best.x[0], best.x[1], heading, best.x[3]], 10);
    if (result.cost < best.cost * (1 - 1e-6)) best = result;
  }
  // Mirrors that coincide with the estimate (β₀ = 0 or π has −β₀ = β₀; β₀ = ±π/2 has π − β₀ = β₀) are no alternative.
  const b0 = best.x[2];
  const distinct = mirrors(b0).filter((h) => Math.abs(wrapSigned(h - b0)) > (20 * Math.PI) / 180);
  const alternatives = distinct.map((heading) => {
    const held = fit.refine([best.x[0], best.x[1], heading, best.x[3]], 6, true);
    return { heading: wrapAngle(heading), costRatio: Math.max(1, held.cost / best.cost) };
  });
  return { best, alternatives };
}
