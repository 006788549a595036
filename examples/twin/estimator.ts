/**
 * Runs the sea-state estimation of the twin page in a Web Worker (./estimate.worker.ts): one request at a time;
 * a window that arrives while one is being estimated replaces any window still waiting (only the newest matters).
 */
import type { JensenHullParams, SeaStateInput } from 'vessel-hydro';
import type { EstimateReply, EstimateRequest } from './estimate.worker.js';
import type { TwinEstimate } from './seaState.js';

/** Queue of one over the estimation worker. */
export class Estimator {
  private readonly worker = new Worker(new URL('./estimate.worker.ts', import.meta.url), { type: 'module' });
  private busy: { id: number; from: number; to: number } | undefined;
  private waiting: { input: SeaStateInput; from: number; to: number } | undefined;
  private nextId = 1;
  /** Estimates done. */
  completed = 0;
  /** Requests up to this id belong to a previous source: their replies are dropped. */
  private droppedUpTo = 0;

  constructor(private readonly hull: JensenHullParams, private readonly onEstimate: (e: TwinEstimate) => void, private readonly onError: (message: string) => void) {
    this.worker.onmessage = (event: MessageEvent<EstimateReply>) => {
      const done = this.busy;
      this.busy = undefined;
      const reply = event.data;
      if (done && reply.id === done.id && done.id > this.droppedUpTo) {
        this.completed++;
        if ('error' in reply) this.onError(reply.error);
        else this.onEstimate({ estimate: reply.estimate, from: done.from, to: done.to, elapsedMs: reply.elapsedMs });
      }
      this.next();
    };
    this.worker.onerror = (event) => {
      this.busy = undefined;
      this.onError(`the estimation worker failed: ${event.message}`);
      this.next();
    };
  }

  /** True while a window is being estimated. */
  get running(): boolean {
    return this.busy !== undefined;
  }

  /** Forgets the waiting window and the reply of the running one (the source changed). */
  reset(): void {
    this.waiting = undefined;
    this.droppedUpTo = this.nextId - 1;
  }

  /** Estimates `input` (a gap-free window) as soon as the worker is free. */
  request(input: SeaStateInput): void {
    this.waiting = { input, from: input.time[0]!, to: input.time[input.time.length - 1]! };
    this.next();
  }

  private next(): void {
    if (this.busy || !this.waiting) return;
    const { input, from, to } = this.waiting;
    this.waiting = undefined;
    const id = this.nextId++;
    this.busy = { id, from, to };
    const request: EstimateRequest = { id, hull: this.hull, input };
    this.worker.postMessage(request);
  }
}
