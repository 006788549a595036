/**
 * Web Worker of the irregular-sea page: computes an operability table (go / no-go over Hs × Tp × heading)
 * off the main thread and posts its progress. The page sends the case as data (the `.4` text or the
 * closed-form hull), so the worker builds the same transfer function the page animates.
 */
import {
  cos2sSpreading,
  dofChannel,
  operabilityTable,
  parseWamit4,
  pointMotionChannel,
  raoTableFromWamit4,
  relativeMotionChannel,
  transferFromJensen,
  transferFromRaoTable,
  type JensenHullParams,
  type OperabilityCriterion,
  type OperabilityTable,
  type ResponseChannel,
  type TransferFunction,
} from 'vessel-hydro';

/** The case's motions: a WAMIT `.4` text or closed-form hull particulars. */
export type OperabilitySource = { kind: 'bem'; text4: string; fileName: string } | { kind: 'jensen'; hull: JensenHullParams };

/** A hawser between body 0 and body 1 whose tension limit is a callback on the statistics. */
export interface HawserCriterion {
  /** Fairlead on body 0 and on body 1, relative to each body's origin [m]. */
  a: [number, number, number];
  b: [number, number, number];
  /** Axial stiffness [N/m], pretension [N], minimum breaking load [N], safety factor [-]. */
  stiffness: number;
  pretension: number;
  breakingLoad: number;
  safetyFactor: number;
}

/** What the page asks for. */
export interface OperabilityRequest {
  id: number;
  source: OperabilitySource;
  dofCount: number;
  gamma: number;
  /** cos^{2s} spreading exponent (full-angle form); 0 = long-crested. */
  spreadingS: number;
  hs: number[];
  tp: number[];
  headingsDeg: number[];
  rollLimitDeg: number;
  /** Vertical acceleration limit [m/s²] (most probable maximum in `durationS`) at `accelerationPoint` of body 0. */
  accelerationLimit: number;
  accelerationPoint: [number, number, number];
  hawser?: HawserCriterion;
  durationS: number;
}

/** What the worker posts back. */
export type OperabilityMessage =
  | { type: 'progress'; id: number; fraction: number }
  | { type: 'result'; id: number; table: OperabilityTable; elapsedMs: number }
  | { type: 'error'; id: number; message: string };

const DEG = Math.PI / 180;

function transferOf(source: OperabilitySource): TransferFunction {
  if (source.kind === 'jensen') return transferFromJensen(source.hull);
  return transferFromRaoTable(raoTableFromWamit4(parseWamit4(source.text4, { fileName: source.fileName })));
}

/** Channels and criteria of a request (exported for the page, which shows the same criteria). */
export function criteriaOf(request: Omit<OperabilityRequest, 'id' | 'source'>): { channels: ResponseChannel[]; criteria: OperabilityCriterion[] } {
  const bodies = request.dofCount / 6;
  const channels: ResponseChannel[] = [];
  const criteria: OperabilityCriterion[] = [];
  for (let n = 0; n < bodies; n++) {
    const roll = dofChannel(6 * n + 3, request.dofCount, `body ${n} roll`);
    channels.push(roll);
    criteria.push({ name: `body ${n} roll sig. amplitude < ${request.rollLimitDeg}°`, channel: roll.name, statistic: 'significantAmplitude', limit: request.rollLimitDeg * DEG });
  }
  const acc = pointMotionChannel({ dofCount: request.dofCount, point: request.accelerationPoint, derivative: 2, name: 'crane tip vertical acceleration' });
  channels.push(acc);
  criteria.push({ name: `crane tip acceleration MPM < ${request.accelerationLimit} m/s²`, channel: acc.name, statistic: 'mostProbableMaximum', limit: request.accelerationLimit });
  const hawser = request.hawser;
  if (hawser && bodies >= 2) {
    const d = [hawser.b[0] - hawser.a[0], hawser.b[1] - hawser.a[1], hawser.b[2] - hawser.a[2]] as const;
    const tension = relativeMotionChannel({ dofCount: request.dofCount, a: { body: 0, point: hawser.a }, b: { body: 1, point: hawser.b }, direction: d, scale: hawser.stiffness, name: 'hawser dynamic tension' });
    channels.push(tension);
    const allowed = hawser.breakingLoad / hawser.safetyFactor;
    criteria.push({
      name: `hawser tension < MBL/${hawser.safetyFactor}`,
      utilisation: (s) => (hawser.pretension + s['hawser dynamic tension']!.mostProbableMaximum) / allowed,
    });
  }
  return { channels, criteria };
}

/** Runs one request, posting progress through `post`. */
export function runOperability(request: OperabilityRequest, post: (message: OperabilityMessage) => void): void {
  const started = performance.now();
  try {
    const { channels, criteria } = criteriaOf(request);
    let lastPosted = -1;
    const table = operabilityTable({
      transfer: transferOf(request.source),
      dofCount: request.dofCount,
      channels,
      criteria,
      hs: request.hs,
      tp: request.tp,
      headings: request.headingsDeg.map((h) => h * DEG),
      gamma: request.gamma,
      ...(request.spreadingS > 0 ? { spreading: cos2sSpreading(request.spreadingS) } : {}),
      durationS: request.durationS,
      onProgress: (fraction) => {
        if (fraction - lastPosted >= 0.02 || fraction === 1) {
          lastPosted = fraction;
          post({ type: 'progress', id: request.id, fraction });
        }
      },
    });
    post({ type: 'result', id: request.id, table, elapsedMs: performance.now() - started });
  } catch (e) {
    post({ type: 'error', id: request.id, message: e instanceof Error ? e.message : String(e) });
  }
}

// Inside a worker only (the page imports the types and `criteriaOf` from this module too).
const scope = globalThis as unknown as { WorkerGlobalScope?: unknown; postMessage: (m: unknown, transfer?: Transferable[]) => void; onmessage: unknown };
if (typeof scope.WorkerGlobalScope !== 'undefined') {
  scope.onmessage = (event: MessageEvent<OperabilityRequest>) => {
    runOperability(event.data, (message) => {
      if (message.type === 'result') {
        const t = message.table;
        scope.postMessage(message, [t.go.buffer, t.utilisation.buffer, t.governing.buffer]);
      } else scope.postMessage(message);
    });
  };
}
