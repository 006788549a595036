/**
 * One base error for the whole library (STYLE.md rule 10), shaped like the warnings (`HydroWarning`): a stable,
 * machine-readable `code` plus, where there is one, the offending field, JSON path or file position. Subclasses
 * (`SpecError`, `WamitParseError`, `MooringError`, …) exist where users catch by kind; all are `VesselHydroError`s.
 */

/** Where an error was found: the option, field or JSON path, and for files the file name, line and column. */
export interface ErrorLocation {
  /** The offending option, field or JSON path (e.g. `wave.period`, `structure.hull.halfBreadths.table[3][2]`). */
  field?: string;
  /** Name of the file being read. */
  fileName?: string;
  /** 1-based line in that file. */
  line?: number;
  /** 1-based column in that line. */
  column?: number;
  /** The underlying error, if any. */
  cause?: unknown;
}

/** The base class of every error the library throws on purpose. */
export class VesselHydroError extends Error {
  /** Stable machine-readable code, e.g. `spec.invalid`, `wamit.parse`, `mooring.impossible`, `range`. */
  readonly code: string;
  /** The offending option, field or JSON path, when there is one. */
  readonly field: string | undefined;
  /** The file being read, when the error is about a file. */
  readonly fileName: string | undefined;
  /** 1-based line in {@link fileName}, when known. */
  readonly line: number | undefined;
  /** 1-based column in {@link line}, when known. */
  readonly column: number | undefined;

  /** An error with a stable `code`, a message saying what is wrong and how to fix it, and where it was found. */
  constructor(code: string, message: string, location: ErrorLocation = {}) {
    super(message, location.cause === undefined ? undefined : { cause: location.cause });
    this.name = 'VesselHydroError';
    this.code = code;
    this.field = location.field;
    this.fileName = location.fileName;
    this.line = location.line;
    this.column = location.column;
  }
}
