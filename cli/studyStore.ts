/**
 * The output folder of a study run: `study.json` (the study as parsed, with its digest: the folder belongs to one
 * study) and `cells/`, one result file per cell written atomically (the payload `c000012.bin` first, then the result
 * `c000012.json`, each to a temporary name and renamed into place), so a killed run leaves whole cells or none, and a
 * rerun — of any shard, from any machine sharing the folder — skips the finished cells. A cell file that does not read
 * back (truncated, edited, another study's, its payload missing) is moved aside to `….corrupt` (never deleted) and
 * its cell is run again.
 */
import { existsSync, mkdirSync, readdirSync, readFileSync, renameSync, rmSync, statSync, writeFileSync } from 'node:fs';
import { hostname } from 'node:os';
import { basename, join } from 'node:path';
import { bytesDigest, VesselHydroError, type CellOutput, type Study, type StudyCell, type StudyColumn } from '../src/index.js';

/** Format tag of the files. */
const CELL_FORMAT = 'vessel-hydro study cell 1';
const STUDY_FORMAT = 'vessel-hydro study 1';
/** Temporary files older than this are left over from a killed run and removed [ms]. */
const STALE_TEMPORARY_MS = 10 * 60 * 1000;

/** A finished cell as its file holds it. */
export interface StoredCell {
  cell: StudyCell;
  /** The kind's result columns (those of `kind.columns(study, case)`): each cell file lists its own. */
  columns: readonly StudyColumn[];
  output: CellOutput;
  /** The cell's error message when its run failed (deterministically: the model diverged, …); its values are NaN. */
  error?: string;
  /** Wall time of the run [ms] (not part of the results table: it differs from run to run). */
  elapsedMs: number;
  /** Which shard and host ran it. */
  shard: string;
  host: string;
}

/** The study as stored in the folder (plain data: the parsed study without its file's folder). */
export interface StoredStudy {
  format: string;
  study: Study;
  /** Absolute path of the study's kind module, for a kind of the user's (`kind: ./my-kind.mjs`). */
  kindModule?: string;
}

/** A number for JSON: finite numbers as they are (JSON keeps every bit), NaN, ±∞ and −0 (which JSON writes as 0) as strings. */
function encodeNumber(x: number | string): number | string {
  if (typeof x !== 'number') return x;
  return Object.is(x, -0) ? '-0' : Number.isFinite(x) ? x : String(x);
}

function decodeValue(x: unknown, column: StudyColumn): number | string {
  if (column.type === 'name') {
    if (typeof x !== 'string') throw new Error(`column "${column.name}" is not a name`);
    return x;
  }
  if (typeof x === 'number') return x;
  if (x === 'NaN' || x === 'Infinity' || x === '-Infinity' || x === '-0') return Number(x);
  throw new Error(`column "${column.name}" is not a number`);
}

/** Writes `content` to `path` through a temporary file in the same folder and a rename (atomic on POSIX file systems). */
export function writeAtomic(path: string, content: string | Uint8Array): void {
  const temporary = `${path}.${process.pid}.${Math.random().toString(36).slice(2, 8)}.tmp`;
  writeFileSync(temporary, content);
  renameSync(temporary, path);
}

/** The cells folder of a study run. */
export class CellStore {
  readonly cellsDir: string;
  private readonly width: number;

  /** The store of `study` (of `cellCount` cells) in `dir`. */
  constructor(readonly dir: string, readonly study: Study, readonly cellCount: number) {
    this.cellsDir = join(dir, 'cells');
    this.width = Math.max(6, String(cellCount - 1).length);
  }

  /** File name (in cells/) of cell `index`'s result. */
  fileName(index: number): string {
    return `c${String(index).padStart(this.width, '0')}.json`;
  }

  /**
   * Creates the folder and its `study.json`, or checks that the folder's study is this one.
   * @throws VesselHydroError `study.other-study` when the folder holds another study's cells
   */
  open(kindModule?: string): void {
    mkdirSync(this.cellsDir, { recursive: true });
    const path = join(this.dir, 'study.json');
    if (existsSync(path)) {
      const stored = readStoredStudy(this.dir);
      if (stored.study.digest !== this.study.digest) {
        throw new VesselHydroError('study.other-study', `${path} is study "${stored.study.name}" (digest ${stored.study.digest}), not this study "${this.study.name}" (digest ${this.study.digest}): its cells would not be this study's. Give another --out folder, or remove that one.`, { fileName: path });
      }
      return;
    }
    const study: Study = { ...this.study, fileName: basename(this.study.fileName) };
    writeAtomic(path, `${JSON.stringify({ format: STUDY_FORMAT, study, ...(kindModule !== undefined && { kindModule }) } satisfies StoredStudy, null, 1)}\n`);
  }

  /** Writes a finished cell: its payload first, then its result file (the one that marks it done). */
  write(stored: StoredCell): void {
    const base = join(this.cellsDir, this.fileName(stored.cell.index));
    const payload = stored.output.payload;
    if (payload) writeAtomic(base.replace(/\.json$/, '.bin'), payload);
    const values: Record<string, number | string> = {};
    for (const [k, v] of Object.entries(stored.output.values)) values[k] = encodeNumber(v);
    const record = {
      format: CELL_FORMAT,
      digest: this.study.digest,
      index: stored.cell.index,
      seed: stored.cell.seed,
      cell: stored.cell.values,
      columns: stored.columns,
      values,
      payload: payload ? { bytes: payload.byteLength, digest: bytesDigest(payload) } : null,
      ...(stored.error !== undefined && { error: stored.error }),
      elapsedMs: stored.elapsedMs,
      shard: stored.shard,
      host: stored.host,
    };
    writeAtomic(base, `${JSON.stringify(record)}\n`);
  }

  /** Reads cell `index`'s file: the cell, or why it is not usable (`missing` when there is no file). */
  read(index: number, expected: StudyCell): StoredCell | { problem: string } {
    const path = join(this.cellsDir, this.fileName(index));
    if (!existsSync(path)) return { problem: 'missing' };
    try {
      const r = JSON.parse(readFileSync(path, 'utf8')) as Record<string, unknown>;
      if (r['format'] !== CELL_FORMAT) throw new Error('not a study cell file');
      if (r['digest'] !== this.study.digest) throw new Error(`it is another study's cell (digest ${String(r['digest'])})`);
      if (r['index'] !== index || r['seed'] !== expected.seed || JSON.stringify(r['cell']) !== JSON.stringify(expected.values)) throw new Error('its index, seed or axis values are not the cell\'s');
      const raw = r['values'] as Record<string, unknown> | undefined;
      if (typeof raw !== 'object' || raw === null) throw new Error('it has no values');
      const columns = readColumns(r['columns']);
      const values: Record<string, number | string> = {};
      for (const column of columns) {
        if (!(column.name in raw)) throw new Error(`it has no value for "${column.name}"`);
        values[column.name] = decodeValue(raw[column.name], column);
      }
      const output: CellOutput = { values };
      const p = r['payload'] as { bytes: number; digest: string } | null;
      if (p) {
        const binary = path.replace(/\.json$/, '.bin');
        if (!existsSync(binary)) throw new Error('its payload file is missing');
        const bytes = new Uint8Array(readFileSync(binary));
        if (bytes.byteLength !== p.bytes || bytesDigest(bytes) !== p.digest) throw new Error('its payload file does not match it (size or digest)');
        output.payload = bytes;
      }
      const error = typeof r['error'] === 'string' ? r['error'] : undefined;
      return { cell: expected, columns, output, ...(error !== undefined && { error }), elapsedMs: Number(r['elapsedMs']) || 0, shard: String(r['shard'] ?? ''), host: String(r['host'] ?? '') };
    } catch (e) {
      return { problem: e instanceof SyntaxError ? `not valid JSON (${e.message})` : e instanceof Error ? e.message : String(e) };
    }
  }

  /**
   * Moves a corrupt cell file (and its payload) aside to `….corrupt` so its cell runs again; returns the new name.
   */
  setAside(index: number): string {
    const path = join(this.cellsDir, this.fileName(index));
    const aside = `${path}.${Date.now()}.corrupt`;
    renameSync(path, aside);
    const binary = path.replace(/\.json$/, '.bin');
    if (existsSync(binary)) renameSync(binary, `${binary}.${Date.now()}.corrupt`);
    return aside;
  }

  /** Removes temporary files that a killed run left (older than ten minutes: a live writer's are milliseconds old). */
  removeStaleTemporaries(now = Date.now()): number {
    let removed = 0;
    for (const name of readdirSync(this.cellsDir)) {
      if (!name.endsWith('.tmp')) continue;
      const path = join(this.cellsDir, name);
      try {
        if (now - statSync(path).mtimeMs > STALE_TEMPORARY_MS) {
          rmSync(path, { force: true });
          removed++;
        }
      } catch {
        // another process removed or renamed it meanwhile
      }
    }
    return removed;
  }
}

/** The columns a cell file lists. @throws Error when they are not a list of columns */
function readColumns(raw: unknown): StudyColumn[] {
  if (!Array.isArray(raw) || raw.length === 0) throw new Error('it lists no columns');
  return raw.map((c: Partial<StudyColumn>) => {
    if (typeof c?.name !== 'string' || (c.role !== 'value' && c.role !== 'go' && c.role !== 'axis') || (c.type !== 'number' && c.type !== 'name')) throw new Error('its columns are not columns');
    return { name: c.name, role: c.role, type: c.type };
  });
}

/**
 * The study stored in folder `dir` (`study.json`).
 * @throws VesselHydroError `study.not-a-study-folder` when there is none or it does not read
 */
export function readStoredStudy(dir: string): StoredStudy {
  const path = join(dir, 'study.json');
  if (!existsSync(path)) throw new VesselHydroError('study.not-a-study-folder', `${dir} is not the output folder of a study run: it has no study.json (run "vessel-hydro study run <study> --out ${dir}" first).`, { fileName: path });
  try {
    const stored = JSON.parse(readFileSync(path, 'utf8')) as StoredStudy;
    if (stored.format !== STUDY_FORMAT || typeof stored.study?.digest !== 'string') throw new Error('not a vessel-hydro study.json');
    return stored;
  } catch (e) {
    throw new VesselHydroError('study.not-a-study-folder', `${path} does not read as a study (${e instanceof Error ? e.message : String(e)}).`, { fileName: path, cause: e });
  }
}

/** The cell as one line: `cell 12 (hs 2, tp 10, heading 180)`. */
export function describeCell(cell: StudyCell): string {
  return `cell ${cell.index} (${Object.entries(cell.values).map(([k, v]) => `${k} ${v}`).join(', ')})`;
}

/** Host name of this machine, for the cell files. */
export const HOST = hostname();
