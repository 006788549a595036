/**
 * Reader of Vessel.js ship specification files: JSON text (or an already parsed value) to a validated
 * `ShipSpec`. The types and the validation rules belong to the ship layer (`ship/spec.ts`).
 */
import { validateShipSpec, type ParseShipSpecOptions, type ShipSpec } from '../ship/spec.js';

/**
 * Validates a Vessel.js ship specification and returns a deep copy typed as `ShipSpec`.
 * Accepts the parsed object or the JSON text. Throws `SpecError` naming the JSON path of the first bad field
 * and the rule it breaks (missing required field, non-numeric or negative value, empty table, unknown base object…).
 * Optional fields (`prismaticLengthRatio`, `bulb`, `decks`, `bulkheads`, `designState`, …) may be absent.
 */
export function parseShipSpec(json: unknown, options: ParseShipSpecOptions = {}): ShipSpec {
  return validateShipSpec(json, options);
}
