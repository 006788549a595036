/**
 * The contract between the study machinery (grid, shards, cell files, merge: `study/grid.ts`, the CLI's `study`
 * command) and a kind of study (time-domain operability, panel-method batch): a kind names the axes it accepts,
 * builds its case once per worker from the study file and the files it names, runs one cell, and optionally merges
 * the cells' payloads into files of its own (one database per hull for the panel-method batch).
 *
 * Every cell is deterministic: its result depends on the study and on the cell alone (its axis values and its seed,
 * which is derived from the study seed and the cell index), never on the shard, the worker or the order of the runs.
 */
import type { HydroDatabase } from '../../hydro/database.js';
import type { WarningHandler } from '../../warnings.js';

/** One axis of a kind: what it is, its unit ('' for none) and whether its values are numbers or names. */
export interface StudyAxisInfo {
  /** One line for errors and --help, e.g. 'significant wave height'. */
  description: string;
  /** Unit of the values ('m', 's', 'deg', '' for none). */
  unit: string;
  /** 'number' (finite numbers) or 'name' (strings, e.g. hull names). */
  type: 'number' | 'name';
}

/** A column of the results table: its name (unit in brackets where it has one, e.g. `barge.heave max [m]`). */
export interface StudyColumn {
  /** Full column name as written in CSV and Parquet, e.g. `hs [m]`, `barge.heave max [m]`, `go`. */
  name: string;
  /** 'axis' (the cell's coordinates: index, axis values, seed), 'value' (a result), 'go' (a 0/1 criterion). */
  role: 'axis' | 'value' | 'go';
  /** 'number' or 'name' (string). */
  type: 'number' | 'name';
}

/** One cell of a study grid. */
export interface StudyCell {
  /** Position in the grid (row-major over the axes in the study file's order, the first axis slowest), 0-based. */
  index: number;
  /** The cell's value on each axis, by axis name. */
  values: Readonly<Record<string, number | string>>;
  /** Seed of the cell's random numbers (`cellSeed(study.seed, index)`), a 32-bit unsigned integer. */
  seed: number;
}

/** A parsed, validated study file (see `parseStudy`). */
export interface Study {
  /** The study's name (default: the file's name without extension). */
  name: string;
  /** The kind of study: `'time-domain'` or `'bem'`. */
  kind: string;
  /** Study seed (integer ≥ 0; default 1). */
  seed: number;
  /** The axes in the file's order, each with its values (a `replications: n` axis is expanded to 1 … n). */
  axes: readonly { name: string; values: readonly (number | string)[] }[];
  /** The case block of the study file as written (checked by the kind's `load`). */
  case: Readonly<Record<string, unknown>>;
  /** The statistics block as written (the kind interprets it), or undefined. */
  statistics: unknown;
  /** Criteria (go / no-go) as written, or undefined. */
  criteria: unknown;
  /** Name of the study file (for errors), and its folder: the case's relative file paths are relative to it. */
  fileName: string;
  /** A digest of the study's content (hex): cell files of another study in the same folder are refused. */
  digest: string;
}

/** What a kind may ask of its environment to load its case (the CLI reads files; a test may give fixtures). */
export interface StudyLoadContext {
  /** The text of a file named in the study (path relative to the study file). */
  readText(path: string): Promise<string>;
  /** The bytes of a file named in the study. */
  readBytes(path: string): Promise<Uint8Array>;
  /** A hydrodynamic database from any format `vessel-hydro convert` reads (WAMIT stem, Nemoh .tec, .h5, .nc). */
  readDatabase(path: string): Promise<HydroDatabase>;
  /** Receives the warnings of loading and of the runs. */
  onWarning: WarningHandler;
}

/** What one cell gives. */
export interface CellOutput {
  /** Values by column name (the kind's `columns`), numbers (NaN/±∞ allowed) or names. */
  values: Readonly<Record<string, number | string>>;
  /** Optional binary payload kept next to the cell's result (a panel-method part), merged by the kind's `merge`. */
  payload?: Uint8Array;
}

/** A kind of study. */
export interface StudyKind<Case = unknown> {
  /** The kind's name in the study file (`kind: time-domain`). */
  readonly name: string;
  /** The axes the kind accepts, by name. */
  readonly axes: Readonly<Record<string, StudyAxisInfo>>;
  /**
   * Checks the study's case, statistics and criteria blocks without reading files (a bad field is a
   * `study.invalid` error naming it, e.g. `case.sea.gamma`), so that a bad study fails before any run.
   */
  check(study: Study): void;
  /**
   * The result columns of every cell (role 'value' and 'go'), in table order. `c` is the loaded case, for a kind whose
   * columns are named after what its files hold (the time-domain kind's channels carry the database's body names):
   * such a kind may need it, and says so with a `study.invalid` error when it is not given.
   */
  columns(study: Study, c?: Case): StudyColumn[];
  /** Builds the case once per worker (reads its files, fits what every cell shares). */
  load(study: Study, context: StudyLoadContext): Promise<Case>;
  /** Runs one cell of the case; deterministic in (study, cell). */
  run(c: Case, cell: StudyCell, study: Study, onProgress?: (fraction: number) => void): CellOutput | Promise<CellOutput>;
  /**
   * Merges the cells' payloads into files of the kind's own (path relative to the merge's output folder → content),
   * or undefined when the kind has none. Cells come in index order, all present.
   */
  merge?(study: Study, cells: readonly { cell: StudyCell; output: CellOutput }[]): Record<string, string | Uint8Array> | Promise<Record<string, string | Uint8Array>>;
}
