/**
 * The payload of a panel-method study cell: a {@link DatabaseData} (one period of one hull at one draft, from a
 * `claimPeriod` solve) as compact, exact bytes. Layout (little-endian): the magic `VHDP`, a format version (u32),
 * the length of a JSON header (u32) and the header (UTF-8: sizes, body names, which optional parts are present), then
 * every number as a float64 in a fixed order — periods, headings, added mass and damping per period, excitation,
 * restoring, the ω = 0 / ∞ added mass, mean drift, each body's origin and mass matrix, the field points. Every
 * number goes through as its 64 bits (−0, NaN payloads and subnormals included), so decoding gives back the same
 * arrays bit for bit.
 */
import { VesselHydroError } from '../../errors.js';
import type { DatabaseData } from '../../hydro/databaseParts.js';
import type { MeanDriftData } from '../../hydro/database.js';
import type { FieldPointData } from '../../hydro/bem/fieldPoints.js';

/** The payload format's version (bumped when the layout changes; older payloads are then refused). */
export const BEM_PAYLOAD_VERSION = 1;

const MAGIC = [0x56, 0x48, 0x44, 0x50]; // 'VHDP'

/** What the header records: the sizes and which optional parts follow. */
interface PayloadHeader {
  dofCount: number;
  periods: number;
  headings: number;
  zero: boolean;
  infinite: boolean;
  drift: { method: MeanDriftData['method']; momentReference: MeanDriftData['momentReference'] | null } | null;
  bodies: { name: string; massMatrix: boolean }[];
  field: { points: number; lidEpsilon: boolean } | null;
}

function headerOf(data: DatabaseData): PayloadHeader {
  return {
    dofCount: data.dofCount,
    periods: data.periods.length,
    headings: data.headings.length,
    zero: data.addedMassZeroFrequency !== null,
    infinite: data.addedMassInfiniteFrequency !== null,
    drift: data.meanDrift ? { method: data.meanDrift.method, momentReference: data.meanDrift.momentReference ?? null } : null,
    bodies: data.bodies.map((b) => ({ name: b.name, massMatrix: b.massMatrix !== null })),
    field: data.fieldPoints ? { points: data.fieldPoints.points.length / 3, lidEpsilon: data.fieldPoints.lidEpsilon !== undefined } : null,
  };
}

/** The number arrays of `data` in payload order. */
function arraysOf(data: DatabaseData): ArrayLike<number>[] {
  const arrays: ArrayLike<number>[] = [data.periods, data.headings, ...data.addedMass, ...data.damping, data.excitation, data.restoring];
  if (data.addedMassZeroFrequency) arrays.push(data.addedMassZeroFrequency);
  if (data.addedMassInfiniteFrequency) arrays.push(data.addedMassInfiniteFrequency);
  if (data.meanDrift) arrays.push(data.meanDrift.values);
  for (const b of data.bodies) {
    arrays.push(b.origin);
    if (b.massMatrix) for (const row of b.massMatrix) arrays.push(row);
  }
  const f = data.fieldPoints;
  if (f) arrays.push([f.rho, f.g], f.points, f.diffraction, f.radiation, ...(f.lidEpsilon ? [f.lidEpsilon] : []));
  return arrays;
}

/** `data` as payload bytes (see the module notes); {@link decodeDatabaseData} gives it back bit for bit. */
export function encodeDatabaseData(data: DatabaseData): Uint8Array {
  const header = new TextEncoder().encode(JSON.stringify(headerOf(data)));
  const arrays = arraysOf(data);
  const count = arrays.reduce((sum, a) => sum + a.length, 0);
  const bytes = new Uint8Array(12 + header.length + 8 * count);
  const view = new DataView(bytes.buffer);
  bytes.set(MAGIC, 0);
  view.setUint32(4, BEM_PAYLOAD_VERSION, true);
  view.setUint32(8, header.length, true);
  bytes.set(header, 12);
  let at = 12 + header.length;
  for (const a of arrays) {
    for (let i = 0; i < a.length; i++, at += 8) view.setFloat64(at, a[i]!, true);
  }
  return bytes;
}

function corrupt(reason: string): VesselHydroError {
  return new VesselHydroError('study.corrupt-payload', `The panel-method part of a study cell is not readable: ${reason}. Delete the cell's file and run the study again to redo it.`, { field: 'payload' });
}

/** The header of a payload, checked for the fields and sizes the decoder relies on. */
function readHeader(bytes: Uint8Array): { header: PayloadHeader; start: number } {
  if (bytes.length < 12 || MAGIC.some((m, i) => bytes[i] !== m)) throw corrupt('it does not start with the VHDP magic');
  const view = new DataView(bytes.buffer, bytes.byteOffset, bytes.byteLength);
  const version = view.getUint32(4, true);
  if (version !== BEM_PAYLOAD_VERSION) throw corrupt(`format version ${version}, this vessel-hydro reads version ${BEM_PAYLOAD_VERSION}`);
  const length = view.getUint32(8, true);
  if (12 + length > bytes.length) throw corrupt('its header is cut off');
  let header: PayloadHeader;
  try {
    header = JSON.parse(new TextDecoder('utf-8', { fatal: true }).decode(bytes.subarray(12, 12 + length))) as PayloadHeader;
  } catch (e) {
    throw corrupt(`its header is not JSON (${e instanceof Error ? e.message : String(e)})`);
  }
  const size = (v: unknown): boolean => Number.isInteger(v) && (v as number) >= 0 && (v as number) < 2 ** 26;
  const ok = header !== null && typeof header === 'object' && size(header.dofCount) && header.dofCount % 6 === 0 && size(header.periods) && size(header.headings)
    && Array.isArray(header.bodies) && header.bodies.length === header.dofCount / 6 && header.bodies.every((b) => b !== null && typeof b === 'object' && typeof b.name === 'string')
    && (header.field === null || (typeof header.field === 'object' && size(header.field.points)));
  if (!ok) throw corrupt('its header has missing or impossible sizes');
  return { header, start: 12 + length };
}

/**
 * The {@link DatabaseData} of payload `bytes` (from {@link encodeDatabaseData}).
 * @throws VesselHydroError `study.corrupt-payload` for bytes that are not a payload of this version, or cut off, or too long
 */
export function decodeDatabaseData(bytes: Uint8Array): DatabaseData {
  const { header: h, start } = readHeader(bytes);
  const view = new DataView(bytes.buffer, bytes.byteOffset, bytes.byteLength);
  let at = start;
  const take = (n: number): Float64Array => {
    if (at + 8 * n > bytes.length) throw corrupt('it is cut off');
    const out = new Float64Array(n);
    for (let i = 0; i < n; i++, at += 8) out[i] = view.getFloat64(at, true);
    return out;
  };
  const n = h.dofCount, nP = h.periods, nH = h.headings;
  const periods = take(nP);
  const headings = take(nH);
  const addedMass = Array.from({ length: nP }, () => take(n * n));
  const damping = Array.from({ length: nP }, () => take(n * n));
  const excitation = take(nP * nH * n * 2);
  const restoring = take(n * n);
  const addedMassZeroFrequency = h.zero ? take(n * n) : null;
  const addedMassInfiniteFrequency = h.infinite ? take(n * n) : null;
  const meanDrift: MeanDriftData | null = h.drift ? { values: take(nP * nH * n), method: h.drift.method, ...(h.drift.momentReference !== null && { momentReference: h.drift.momentReference }) } : null;
  const bodies = h.bodies.map((b) => {
    const o = take(3);
    return { name: b.name, origin: [o[0]!, o[1]!, o[2]!] as [number, number, number], massMatrix: b.massMatrix ? Array.from({ length: 6 }, () => Array.from(take(6))) : null };
  });
  let fieldPoints: FieldPointData | null = null;
  if (h.field) {
    const [rho, g] = take(2);
    const m = h.field.points;
    fieldPoints = { rho: rho!, g: g!, points: take(3 * m), diffraction: take(nP * nH * m * 2), radiation: take(nP * n * m * 2), ...(h.field.lidEpsilon && { lidEpsilon: take(m) }) };
  }
  if (at !== bytes.length) throw corrupt(`${bytes.length - at} bytes follow its last number`);
  return { periods, headings, dofCount: n, addedMass, damping, excitation, restoring, addedMassZeroFrequency, addedMassInfiniteFrequency, meanDrift, bodies, fieldPoints };
}
