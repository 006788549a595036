/**
 * The measured quantities of the operation, read from the bodies' poses: each body's six motions (pose minus its
 * rest pose), then the library's coupling channels (`CouplingLoads.channels()`, with its names and signs: each
 * hawser's tension, each fender's load ≤ 0 and gap, the largest fairlead tension of the mooring lines) evaluated
 * by the same `CouplingLoads` that loads the bodies in the time domain, and the smallest gap between the hulls'
 * waterlines. The page records them, its statistics table and the operability study use them.
 */
import type { Channel, HullGap } from 'vessel-hydro';
import { DOF_NAMES, DOF_UNITS } from 'vessel-hydro';
import type { OperationLinks } from './links.js';
import { REST_POSES } from './links.js';

/** A channel (SI unit) with the unit the page shows and the factor to it. */
export interface ShownChannel extends Channel {
  shownUnit: string;
  shownScale: number;
}

/** The unit the page shows a channel of SI unit `unit` in, and the factor to it. */
function shown(channel: Channel): ShownChannel {
  const [shownUnit, shownScale] = channel.unit === 'N' ? ['kN', 1e-3] : channel.unit === 'rad' ? ['deg', 180 / Math.PI] : [channel.unit, 1];
  return { name: channel.name, unit: channel.unit, shownUnit, shownScale };
}

/** The channels of a run and a sampler that writes their values for given absolute poses (12 numbers). */
export class OperationChannels {
  readonly info: ShownChannel[] = [];

  /**
   * @param hullGap the gap between the two hulls' waterlines (channel `hull gap` [m]), or none
   */
  constructor(private readonly links: OperationLinks, bodyNames: readonly string[], private readonly hullGap: HullGap | null = null) {
    for (const body of bodyNames) DOF_NAMES.forEach((dof, i) => this.info.push(shown({ name: `${body}.${dof}`, unit: DOF_UNITS[i]! })));
    for (const c of links.coupling.channels()) this.info.push(shown(c));
    if (hullGap) this.info.push(shown({ name: 'hull gap', unit: 'm' }));
  }

  /** Index of channel `name`, or −1. */
  indexOf(name: string): number {
    return this.info.findIndex((c) => c.name === name);
  }

  /** Writes every channel's value (SI) for the absolute `poses` into `out`. Allocates nothing. */
  sample(poses: ArrayLike<number>, out: Float64Array): void {
    for (let i = 0; i < 12; i++) out[i] = poses[i]! - REST_POSES[i]!;
    const coupling = this.links.coupling.update(poses);
    coupling.sample(out, 12);
    if (this.hullGap) out[12 + coupling.channelCount] = this.hullGap.gap(poses);
  }
}
