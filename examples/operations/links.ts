/**
 * The library objects of the operation's couplings, built from the plain layout (`layout.ts`) for the toggles
 * of the page: the FPSO's spread mooring as a `MooringSystem` (lines break above their breaking load), the
 * hawsers as tension-only `Hawser`s with their load–elongation table, the fenders as compression-only `Fender`s
 * with their load–deflection table, all in one `CouplingLoads`; and their linearisation about the rest poses, the Cᴱ of the frequency domain.
 */
import { CouplingLoads, Fender, Hawser, MooringSystem, type MooringLineSpec } from 'vessel-hydro';
import { LINE_BREAKING_LOAD } from '../imported/offloadingState.js';
import { ORIGINS, fenderLayouts, hawserLayouts, type FenderLayout, type HawserLayout } from './layout.js';

/** Which couplings a run has. */
export interface CouplingToggles {
  mooring: boolean;
  hawsers: boolean;
  fenders: boolean;
}

/** The couplings of one run. */
export interface OperationLinks {
  /** Mooring lines of the FPSO (empty when the mooring is off). */
  lines: MooringLineSpec[];
  mooring: MooringSystem | null;
  hawsers: Hawser[];
  fenders: Fender[];
  hawserLayouts: HawserLayout[];
  fenderLayouts: FenderLayout[];
  /** All of them as the time-domain loads (`coupling.addLoads`) with their recorded tensions. */
  coupling: CouplingLoads;
}

/** Absolute rest poses of FPSO and Suezmax (6 each: x, y, z, roll, pitch, yaw) [m, rad]. */
export const REST_POSES: Float64Array = Float64Array.from([...ORIGINS[0]!, 0, 0, 0, ...ORIGINS[1]!, 0, 0, 0]);

/** Builds the couplings of `toggles` with the spread-mooring lines `lines` (FPSO body frame fairleads). */
export function buildLinks(lines: readonly MooringLineSpec[], toggles: CouplingToggles): OperationLinks {
  const hawsers = toggles.hawsers ? hawserLayouts() : [];
  const fenders = toggles.fenders ? fenderLayouts() : [];
  const moored = toggles.mooring ? [...lines] : [];
  const mooring = moored.length > 0 ? new MooringSystem(moored, { breakingLoad: LINE_BREAKING_LOAD, names: moored.map((_, i) => `line ${i + 1}`) }) : null;
  const hawserLinks = hawsers.map((h) => new Hawser({ bodyA: 0, bodyB: 1, pointA: h.pointA, pointB: h.pointB, pretension: h.pretension, loadElongation: h.loadElongation, referencePoses: REST_POSES }));
  const fenderLinks = fenders.map((f) => new Fender({ bodyA: 0, bodyB: 1, pointA: f.pointA, pointB: f.pointB, freeLength: f.contactLength, loadDeflection: f.loadDeflection }));
  return {
    lines: moored,
    mooring,
    hawsers: hawserLinks,
    fenders: fenderLinks,
    hawserLayouts: hawsers,
    fenderLayouts: fenders,
    coupling: new CouplingLoads({
      bodyCount: 2,
      links: [...hawserLinks, ...fenderLinks],
      ...(mooring ? { mooring } : {}),
      // Channels `hawser fwd breast tension`, `fender 1 load`, `fender 1 gap`, `largest line tension`.
      linkNames: [...hawsers.map((h) => h.name), ...fenders.map((f) => f.name.replace(/^fender /, ''))],
      lineChannels: 'largest',
    }),
  };
}

/**
 * 12×12 linearised stiffness of the couplings about the rest poses (force = −K·q): the lines' analytic
 * stiffness on the FPSO block, each hawser's and fender's tangent stiffness (table slope at its rest load, plus
 * the geometric term of its rest load) coupling the two bodies.
 */
export function linearisedStiffness(links: OperationLinks): number[][] {
  return links.coupling.stiffness(REST_POSES);
}
