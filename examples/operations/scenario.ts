/**
 * The library `Scenario` of a built operation, as the page runs it live and the operability study headless: the
 * operation's model at its fixed step, every measured channel (`channels.ts`, SI units) sampled from the
 * scenario's poses, the process recorded for the plots and the CSV, and the given sinks (the page's streaming
 * statistics).
 */
import { Scenario, type SimulationClockOptions, type Sink, type SinkOptions } from 'vessel-hydro';
import type { Operation } from './case.js';
import { BODY_NAMES } from './settings.js';

/** How the scenario of an operation runs. */
export interface OperationScenarioOptions {
  /** Fixed step [s] (the operation's model step). */
  step: number;
  /** Clock options of a live page (speed, pause, most sub-steps per frame); default a headless clock. */
  clock?: Omit<SimulationClockOptions, 'fixedStep'>;
  /** Simulated seconds between recorded samples, and samples kept; default 0.1 s and 1500. */
  record?: { interval: number; capacity: number };
  /** Further sinks, e.g. the live statistics. */
  sinks?: readonly (Sink | SinkOptions)[];
  /** Stop on the model's first error and keep the last good state (a live page); default false (throw). */
  stopOnError?: boolean;
}

/** The scenario of `op`: its two bodies, its model, every measured channel. */
export function operationScenario(op: Operation, options: OperationScenarioOptions): Scenario {
  const record = options.record ?? { interval: 0.1, capacity: 1500 };
  return new Scenario({
    bodies: BODY_NAMES.map((name) => ({ name })),
    model: op.model,
    clock: { ...options.clock, fixedStep: options.step },
    record: { ...record, motions: false, extraChannels: op.channels.info, sample: (sc, out) => op.channels.sample(sc.poses, out) },
    ...(options.sinks ? { sinks: options.sinks } : {}),
    stopOnError: options.stopOnError ?? false,
  });
}
