/**
 * The linear frequency-domain prediction of the quantities the operations page measures in the time domain:
 * RAOs of the 12-DOF side-by-side system with the couplings linearised about rest (`solveRaos` with Cᴱ from
 * `links.ts`), and for the synthesised sea the spectral statistics of each channel (`seaResponseStatistics` of
 * the same components the time domain is driven by): the motions, each hawser's and fender's load as its rest
 * load plus stiffness × elongation, and the gap between the hulls at each fender. First-order waves have no mean:
 * the mean of each channel is its rest value plus, with the drift on, the static offset under the mean drift load,
 * x̄ = (C + Cᴱ)⁻¹ F̄ (hydrostatic restoring plus the couplings linearised at rest; {@link meanOffset}).
 */
import {
  DOF_NAMES,
  dofChannel,
  relativeMotionChannel,
  seaResponseStatistics,
  solveRaos,
  transferFromRaoTable,
  type IrregularSea,
  type LinearChannel,
  type RaoTable,
  type ResponseStatistics,
} from 'vessel-hydro';
import type { BemCase } from '../imported/models.js';
import { REST_POSES, linearisedStiffness, type OperationLinks } from './links.js';

/** The RAOs of the coupled system: `bemCase` with the couplings' linearised stiffness and `externalDamping`. */
export function linearRaos(bemCase: BemCase, links: OperationLinks, externalDamping: number[][]): RaoTable {
  return solveRaos(bemCase.db, {
    mass: bemCase.mass,
    externalStiffness: linearisedStiffness(links),
    externalDamping,
  });
}

/** Smallest pivot of {@link meanOffset} relative to the largest diagonal stiffness: below it the system is singular. */
const SINGULAR = 1e-10;

/**
 * The static offset x̄ (12 DOFs [m, rad]) under the mean load `meanLoad` (forces [N], moments [N·m]):
 * (C + Cᴱ) x̄ = F̄, with C the hydrostatic restoring of `bemCase` and Cᴱ the couplings linearised at rest (Gauss
 * elimination with partial pivoting). Null when that stiffness is singular: without the mooring nothing holds the
 * ships in surge, sway and yaw, and the drift pushes them away instead of offsetting them.
 */
export function meanOffset(bemCase: BemCase, links: OperationLinks, meanLoad: ArrayLike<number>): Float64Array | null {
  const n = 12;
  const external = linearisedStiffness(links);
  const c = bemCase.db.restoring;
  const a = Array.from({ length: n }, (_, i) => Float64Array.from({ length: n + 1 }, (__, j) => (j === n ? meanLoad[i]! : c[i]![j]! + external[i]![j]!)));
  let scale = 0;
  for (let i = 0; i < n; i++) scale = Math.max(scale, Math.abs(a[i]![i]!));
  for (let k = 0; k < n; k++) {
    let p = k;
    for (let i = k + 1; i < n; i++) if (Math.abs(a[i]![k]!) > Math.abs(a[p]![k]!)) p = i;
    if (!(Math.abs(a[p]![k]!) > SINGULAR * scale)) return null;
    [a[k], a[p]] = [a[p]!, a[k]!];
    for (let i = k + 1; i < n; i++) {
      const f = a[i]![k]! / a[k]![k]!;
      for (let j = k; j <= n; j++) a[i]![j] = a[i]![j]! - f * a[k]![j]!;
    }
  }
  const x = new Float64Array(n);
  for (let i = n - 1; i >= 0; i--) {
    let sum = a[i]![n]!;
    for (let j = i + 1; j < n; j++) sum -= a[i]![j]! * x[j]!;
    x[i] = sum / a[i]![i]!;
  }
  return x;
}

/** A linear channel of the prediction with its mean (rest) value. */
interface PredictedChannel {
  name: string;
  mean: number;
  channel: LinearChannel;
}

function unit(a: ArrayLike<number>, b: ArrayLike<number>): [number, number, number] {
  const d = [b[0]! - a[0]!, b[1]! - a[1]!, b[2]! - a[2]!];
  const n = Math.hypot(d[0]!, d[1]!, d[2]!);
  return [d[0]! / n, d[1]! / n, d[2]! / n];
}

/**
 * The channels of the prediction, named and signed as the time-domain channels (`channels.ts`, the library's
 * `CouplingLoads.channels()`): body DOFs, each hawser's tension [N], each fender's load [N] (≤ 0: minus the
 * compression) and gap (distance of its two points − contact length [m]).
 */
function predictedChannels(links: OperationLinks, bodyNames: readonly string[]): PredictedChannel[] {
  const out: PredictedChannel[] = [];
  const names = links.coupling.channels().map((c) => c.name);
  const hawserCount = links.hawsers.length;
  const fenderCount = links.fenders.length;
  bodyNames.forEach((body, b) => DOF_NAMES.forEach((d, i) => out.push({ name: `${body}.${d}`, mean: 0, channel: dofChannel(6 * b + i, 12, `${body}.${d}`) })));
  for (let i = 0; i < hawserCount; i++) {
    const h = links.hawsers[i]!.update(REST_POSES);
    const name = names[i]!;
    out.push({ name, mean: h.tension, channel: relativeMotionChannel({ dofCount: 12, a: { body: 0, point: links.hawserLayouts[i]!.pointA }, b: { body: 1, point: links.hawserLayouts[i]!.pointB }, direction: unit(h.positionA, h.positionB), scale: h.slope, name }) });
  }
  for (let i = 0; i < fenderCount; i++) {
    const f = links.fenders[i]!.update(REST_POSES);
    const layout = links.fenderLayouts[i]!;
    const direction = unit(f.positionA, f.positionB);
    const a = { body: 0, point: layout.pointA } as const;
    const b = { body: 1, point: layout.pointB } as const;
    const load = names[hawserCount + i]!;
    const gap = names[hawserCount + fenderCount + i]!;
    out.push({ name: load, mean: f.tension, channel: relativeMotionChannel({ dofCount: 12, a, b, direction, scale: f.slope, name: load }) });
    out.push({ name: gap, mean: f.distance - f.freeLength, channel: relativeMotionChannel({ dofCount: 12, a, b, direction, name: gap }) });
  }
  return out;
}

/** The prediction of each channel by name: its mean (rest value plus drift offset) and the spectral statistics of its dynamic part (SI). */
export type LinearPrediction = Map<string, { mean: number; statistics: ResponseStatistics }>;

/**
 * Linear statistics of every channel in `sea`: the mean (the rest value, plus the channel of the static offset
 * `offset` when given: {@link meanOffset} of the mean drift load), and the spectral moments of the dynamic part
 * (`seaResponseStatistics` of the sea's own components), from which the page takes the standard deviation and the
 * most probable largest value for the duration simulated so far.
 */
export function linearPrediction(table: RaoTable, links: OperationLinks, bodyNames: readonly string[], sea: IrregularSea, offset: ArrayLike<number> | null = null): LinearPrediction {
  const predicted = predictedChannels(links, bodyNames);
  const stats = seaResponseStatistics(transferFromRaoTable(table), sea, predicted.map((p) => p.channel), { dofCount: 12 });
  const out: LinearPrediction = new Map();
  predicted.forEach((p, i) => {
    let mean = p.mean;
    if (offset) for (let k = 0; k < 12; k++) mean += p.channel.weights[k]! * offset[k]!;
    out.set(p.name, { mean, statistics: stats[i]! });
  });
  return out;
}
