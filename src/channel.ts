/**
 * The one channel type and the one plain record type of the library: a named, recorded quantity with its unit — a column of a recording, a CSV
 * header cell `name [unit]`, a plot axis label. Every layer that names its values uses it (mooring couplings, the
 * scenario's process and sinks, the twin's measurements, which add what a measured channel is).
 */

/** One recorded quantity: its name and the unit its values are in. */
export interface Channel {
  /** Name, e.g. `FPSO.heave`, `hawser fwd breast tension`, `line 3 broken`. */
  name: string;
  /** Unit as printed, e.g. `m`, `rad`, `N`, `deg`, `-` for a flag or ratio. */
  unit: string;
}

/**
 * The one plain record: sample times and named channels, one value per sample in each (SI units unless the
 * channel says otherwise). A channel that was not measured is absent. The twin's estimator takes one
 * (`estimateSeaState`'s `{ time, channels: { heave, roll, … } }`), `MeasurementRecord.toSeaStateInput` and
 * `synthesizeMeasurements` give one, `compareChannels` and `evaluateAlarms` read one.
 */
export interface ChannelRecord<Name extends string = string, Values extends ArrayLike<number> = ArrayLike<number>> {
  /** Sample times [s], ascending. */
  time: Values;
  /** The channels by name, each as long as `time`. */
  channels: Partial<Record<Name, Values>>;
}
