/**
 * The one error class of the twin: every `twin.*` error (a bad record, option or measurement file) is a
 * {@link TwinError}, a {@link VesselHydroError} with the stable code `twin.<what>` and where it was found — the
 * field, or for a measurement file the file name, the 1-based line and column.
 */
import { VesselHydroError, type ErrorLocation } from '../errors.js';

/** Thrown for invalid input to the twin (code `twin.<what>`); the message says what to fix. */
export class TwinError extends VesselHydroError {
  /**
   * Creates the error with code `twin.<what>` and its message; `location` is the offending field, or the field,
   * file, line and column.
   */
  constructor(what: string, message: string, location?: string | ErrorLocation) {
    super(`twin.${what}`, message, typeof location === 'string' ? { field: location } : (location ?? {}));
    this.name = 'TwinError';
  }

  /**
   * The error of a measurement file, `<fileName>, line <line>: <reason>` (or `<fileName>: <reason>` when `line` is
   * 0, a problem of the whole file), with the file name, the 1-based line and, for a bad cell, its 1-based column.
   */
  static inFile(what: string, fileName: string, line: number, reason: string, column?: number): TwinError {
    const message = line > 0 ? `${fileName}, line ${line}: ${reason}` : `${fileName}: ${reason}`;
    return new TwinError(what, message, { fileName, line, ...(column !== undefined && { column }) });
  }
}
