/**
 * Reader of Vessel.js ship specification files: JSON text (or an already parsed value) to a validated
 * `ShipSpec`. The types and the validation rules belong to the ship layer (`ship/spec.ts`, `ship/specValidation.ts`); this file does the
 * text → JSON part, so that a syntax error names the file, line and column.
 */
import { SpecError, type ParseShipSpecOptions, type ShipSpec } from '../ship/spec.js';
import { validateShipSpec } from '../ship/specValidation.js';
import { jsonErrorPosition } from './text.js';

/**
 * Validates a Vessel.js ship specification and returns a deep copy typed as `ShipSpec`.
 * Accepts the parsed object or the JSON text. Throws `SpecError` naming the JSON path of the first bad field
 * and the rule it breaks (missing required field, non-numeric or negative value, empty table, unknown base object…),
 * or, for JSON text that does not parse, `SpecError` with code `spec.json-syntax` and the `line` and `column` of
 * the syntax error. Optional fields (`prismaticLengthRatio`, `bulb`, `decks`, `bulkheads`, `designState`, …) may be absent.
 */
export function parseShipSpec(json: unknown, options: ParseShipSpecOptions = {}): ShipSpec {
  let value = json;
  if (typeof json === 'string') {
    // A UTF-8 byte-order mark (files saved by some Windows editors) is not JSON; drop it.
    const text = json.charCodeAt(0) === 0xfeff ? json.slice(1) : json;
    try {
      value = JSON.parse(text) as unknown;
    } catch (error) {
      const reason = (error as Error).message;
      const { line, column } = jsonErrorPosition(text, reason);
      throw new SpecError('', `must be valid JSON text: line ${line}, column ${column}: ${reason}`, {
        code: 'spec.json-syntax',
        line,
        column,
        ...(options.fileName !== undefined && { fileName: options.fileName }),
      });
    }
  }
  return validateShipSpec(value, options);
}
