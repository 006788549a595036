/**
 * The one channel type of the library: a named, recorded quantity with its unit — a column of a recording, a CSV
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
