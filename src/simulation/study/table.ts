/**
 * The results table of a study (`vessel-hydro study merge`): one row per cell, the cell's index, axis values and seed,
 * then its values and go / no-go columns, with the study's description as metadata. Written as CSV and Parquet with the
 * same column names (units in brackets, e.g. `hs [m]`), read back by the operability page.
 */
import type { StudyColumn } from './kind.js';

/** What the table records of its study (Parquet key-value metadata `vessel-hydro.study`; CSV: none). */
export interface StudyTableMetadata {
  name: string;
  kind: string;
  seed: number;
  digest: string;
  /** The axes with their values and units, in the study's order. */
  axes: { name: string; column: string; unit: string; values: (number | string)[] }[];
}

/** A results table: columns and their data (numbers as Float64Array, names as string arrays), `rows` long. */
export interface StudyTable {
  columns: StudyColumn[];
  data: (Float64Array | string[])[];
  rows: number;
  /** The study's description, when the file carries it (Parquet written by us). */
  metadata?: StudyTableMetadata;
}
