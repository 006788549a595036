/**
 * Where a `Scenario`'s samples go: the recorder of its process, streaming statistics, or anything else with
 * this small interface (a CSV writer, a network feed). The scenario feeds each sink at its own interval.
 */

/** A receiver of samples: time and one value per channel of the scenario, in the scenario's channel order. */
export interface Sink {
  /** Takes one sample: time [s] and the channel values (read them now; the array is reused). Should not allocate. */
  record(time: number, values: ArrayLike<number>): void;
  /** Forgets every sample (the scenario was reset). */
  clear(): void;
}

/** A sink with the simulated time between its samples. */
export interface SinkOptions {
  /** The sink. */
  sink: Sink;
  /** Simulated seconds between samples, rounded to whole clock steps; default every step. */
  interval?: number;
}
