/**
 * A study file and its grid: `parseStudy` reads the JSON or YAML study file (kind, seed, axes, case, statistics,
 * criteria) and checks it against its kind; `studyCells` lists the cells (row-major over the axes, the first axis
 * slowest), each seeded from the study seed and its own index (`cellSeed`), so a cell's result never depends on how
 * the study is split; `parseShard` / `shardOf` / `shardCells` split the cells among N shards round robin (neighbouring
 * cells, similar in cost, go to different shards); `shardFromEnvironment` reads a scheduler's shard from its
 * environment variables (Slurm job arrays, Kubernetes Indexed Jobs, GitLab parallel jobs).
 */
import { parse as parseYaml, YAMLParseError } from 'yaml';
import { mix32 } from '../../environment/random.js';
import { VesselHydroError } from '../../errors.js';
import type { Study, StudyCell, StudyColumn, StudyKind } from './kind.js';

/** The largest grid a study may have (cells): beyond it a typo in a range is more likely than a real study. */
export const MAX_STUDY_CELLS = 10_000_000;

/** Options of {@link parseStudy}. */
export interface ParseStudyOptions {
  /** Name of the study file, for errors and the default study name. */
  fileName: string;
  /** The kinds the study may name (e.g. `STUDY_KINDS`), by name. */
  kinds: Readonly<Record<string, StudyKind<unknown>>>;
}

const TOP_LEVEL = ['name', 'kind', 'seed', 'axes', 'case', 'statistics', 'criteria', 'description'] as const;

/** The `study.invalid` error of field `field` (a JSON path such as `case.sea.gamma`) of study file `fileName`: `<file>: <field> <reason>`. */
export function studyInvalid(fileName: string, field: string, reason: string): VesselHydroError {
  return new VesselHydroError('study.invalid', `${fileName}: ${field} ${reason}`, { field, fileName });
}


/** The study file's text as plain data: JSON when it starts with `{`, else YAML (a syntax error names the line). */
function parseText(text: string, fileName: string): unknown {
  const trimmed = text.trimStart();
  if (trimmed.startsWith('{')) {
    try {
      return JSON.parse(text) as unknown;
    } catch (e) {
      throw new VesselHydroError('study.invalid', `${fileName}: not valid JSON (${e instanceof Error ? e.message : String(e)}).`, { fileName, cause: e });
    }
  }
  try {
    return parseYaml(text, { uniqueKeys: true }) as unknown;
  } catch (e) {
    const line = e instanceof YAMLParseError ? e.linePos?.[0]?.line : undefined;
    const reason = e instanceof Error ? e.message.split('\n')[0] : String(e);
    throw new VesselHydroError('study.invalid', `${fileName}${line ? `, line ${line}` : ''}: not valid YAML or JSON (${reason}).`, { fileName, ...(line !== undefined && { line }), cause: e });
  }
}

/**
 * Whether `x` is a plain object of the study file (not an array, not null).
 * @internal shared by the kinds' readers of the case block
 */
export function isRecord(x: unknown): x is Record<string, unknown> {
  return typeof x === 'object' && x !== null && !Array.isArray(x);
}

/** Values of a number axis given as `{ from, to, step }` or `{ from, to, count }` (both ends included). */
function rangeValues(spec: Record<string, unknown>, field: string, fileName: string): number[] {
  const { from, to, step, count } = spec;
  for (const k of Object.keys(spec)) if (!['from', 'to', 'step', 'count'].includes(k)) throw studyInvalid(fileName, `${field}.${k}`, 'is not a range field: give { from, to, step } or { from, to, count }.');
  if (typeof from !== 'number' || !Number.isFinite(from) || typeof to !== 'number' || !Number.isFinite(to)) throw studyInvalid(fileName, field, 'needs finite numbers `from` and `to`.');
  if ((step === undefined) === (count === undefined)) throw studyInvalid(fileName, field, 'needs exactly one of `step` and `count`.');
  if (count !== undefined) {
    if (typeof count !== 'number' || !Number.isInteger(count) || count < 1 || count > MAX_STUDY_CELLS) throw studyInvalid(fileName, `${field}.count`, `must be a whole number ≥ 1, got ${JSON.stringify(count)}.`);
    return count === 1 ? [from] : Array.from({ length: count }, (_, i) => from + ((to - from) * i) / (count - 1));
  }
  if (typeof step !== 'number' || !(step > 0) || !Number.isFinite(step)) throw studyInvalid(fileName, `${field}.step`, `must be a positive number, got ${JSON.stringify(step)}.`);
  if (to < from) throw studyInvalid(fileName, field, `runs from ${from} down to ${to}: give to ≥ from.`);
  const n = Math.floor((to - from) / step + 1e-9) + 1;
  if (n > MAX_STUDY_CELLS) throw studyInvalid(fileName, field, `has ${n} values, more than a study may have.`);
  return Array.from({ length: n }, (_, i) => from + i * step);
}

/** One axis's values from the study file (a list, a range, one value; `replication: n` is 1 … n). */
function axisValues(name: string, raw: unknown, type: 'number' | 'name', fileName: string): (number | string)[] {
  const field = `axes.${name}`;
  if (name === 'replication' && typeof raw === 'number') {
    if (!Number.isInteger(raw) || raw < 0 || raw > MAX_STUDY_CELLS) throw studyInvalid(fileName, field, `must be a number of replications (a whole number ≥ 0) or a list of them, got ${raw}.`);
    return Array.from({ length: raw }, (_, i) => i + 1);
  }
  const list = isRecord(raw) ? rangeValues(raw, field, fileName) : Array.isArray(raw) ? raw : [raw];
  const values = list.map((v, i) => {
    const at = Array.isArray(raw) ? `${field}[${i}]` : field;
    if (type === 'number' && (typeof v !== 'number' || !Number.isFinite(v))) throw studyInvalid(fileName, at, `must be a finite number, got ${JSON.stringify(v)}.`);
    if (type === 'name' && (typeof v !== 'string' || v === '')) throw studyInvalid(fileName, at, `must be a name (a non-empty string), got ${JSON.stringify(v)}.`);
    return v as number | string;
  });
  const seen = new Set<number | string>();
  values.forEach((v, i) => {
    if (seen.has(v)) throw studyInvalid(fileName, `${field}[${i}]`, `repeats the value ${JSON.stringify(v)}: each value of an axis once.`);
    seen.add(v);
  });
  return values;
}

/** The axes block: each axis known to the kind, in the file's order; unknown axes and an empty grid are errors. */
function parseAxes(raw: unknown, kind: StudyKind<unknown>, fileName: string): Study['axes'] {
  if (!isRecord(raw) || Object.keys(raw).length === 0) throw studyInvalid(fileName, 'axes', `must name at least one axis (${Object.keys(kind.axes).join(', ')}), each with its values.`);
  const axes = Object.entries(raw).map(([name, values]) => {
    const info = kind.axes[name];
    if (!info) throw new VesselHydroError('study.unknown-axis', `${fileName}: axes.${name} is not an axis of a ${kind.name} study; its axes are ${Object.entries(kind.axes).map(([n, a]) => `${n}${a.unit ? ` [${a.unit}]` : ''} (${a.description})`).join(', ')}.`, { field: `axes.${name}`, fileName });
    return { name, values: axisValues(name, values, info.type, fileName) };
  });
  const empty = axes.find((a) => a.values.length === 0);
  if (empty) throw new VesselHydroError('study.empty-grid', `${fileName}: axes.${empty.name} has no values, so the grid has zero cells; give it at least one value.`, { field: `axes.${empty.name}`, fileName });
  const cells = axes.reduce((n, a) => n * a.values.length, 1);
  if (cells > MAX_STUDY_CELLS) throw studyInvalid(fileName, 'axes', `make a grid of ${cells} cells, more than the ${MAX_STUDY_CELLS} a study may have.`);
  return axes;
}

/** `value` with the keys of every object sorted, as JSON: the same content gives the same text. */
function canonicalJson(value: unknown): string {
  if (Array.isArray(value)) return `[${value.map(canonicalJson).join(',')}]`;
  if (isRecord(value)) return `{${Object.keys(value).sort().filter((k) => value[k] !== undefined).map((k) => `${JSON.stringify(k)}:${canonicalJson(value[k])}`).join(',')}}`;
  return JSON.stringify(value) ?? 'null';
}

/** A 64-bit digest of `n` 16-bit codes `code(i)` (two differently seeded 32-bit FNV-1a style hashes, finalised), as 16 hex digits. */
function digestOf(n: number, code: (i: number) => number): string {
  let a = 0x811c9dc5;
  let b = 0x01000193 ^ 0x5bd1e995;
  for (let i = 0; i < n; i++) {
    const c = code(i);
    a = Math.imul(a ^ c, 0x01000193);
    b = Math.imul(b ^ c, 0x5bd1e995) ^ (b >>> 15);
  }
  return mix32(a).toString(16).padStart(8, '0') + mix32(b ^ n).toString(16).padStart(8, '0');
}

/** A 64-bit digest of a text (of its UTF-16 code units), as 16 hex digits: a check of content, not a cryptographic hash. */
export function textDigest(text: string): string {
  return digestOf(text.length, (i) => text.charCodeAt(i));
}

/** A 64-bit digest of bytes, as 16 hex digits (a check that a file is whole, not a cryptographic hash). */
export function bytesDigest(bytes: Uint8Array): string {
  return digestOf(bytes.length, (i) => bytes[i]!);
}

/**
 * The seed of cell `index` of a study seeded `seed` (both integers ≥ 0): a 32-bit unsigned integer that depends on
 * the two alone, so a cell draws the same random numbers whichever shard, worker or order runs it.
 */
export function cellSeed(seed: number, index: number): number {
  return mix32((mix32(seed >>> 0) + Math.imul(index >>> 0, 0x9e3779b9) + Math.floor(index / 2 ** 32)) >>> 0);
}

/**
 * Reads a study file (JSON or YAML): `kind`, `seed` (integer ≥ 0, default 1), `axes` (each axis of the kind with a
 * list of values, one value, a `{ from, to, step | count }` range, or for `replication` a count), and the `case`,
 * `statistics` and `criteria` blocks, which the kind checks.
 * @throws VesselHydroError `study.invalid` (syntax, a field that is wrong, named with its path), `study.unknown-axis`,
 * `study.empty-grid`, `study.unknown-kind`
 */
export function parseStudy(text: string, options: Readonly<ParseStudyOptions>): Study {
  const { fileName, kinds } = options;
  const raw = parseText(text, fileName);
  if (!isRecord(raw)) throw studyInvalid(fileName, '(top level)', 'must be an object with kind, axes and case.');
  for (const key of Object.keys(raw)) if (!(TOP_LEVEL as readonly string[]).includes(key)) throw studyInvalid(fileName, key, `is not a study field (fields: ${TOP_LEVEL.join(', ')}).`);
  const kind = typeof raw['kind'] === 'string' ? kinds[raw['kind']] : undefined;
  if (!kind) throw new VesselHydroError('study.unknown-kind', `${fileName}: kind must be one of ${Object.keys(kinds).map((k) => `"${k}"`).join(', ')}, got ${JSON.stringify(raw['kind'])}.`, { field: 'kind', fileName });
  const seed = raw['seed'] ?? 1;
  if (typeof seed !== 'number' || !Number.isInteger(seed) || seed < 0 || seed > 2 ** 32 - 1) throw studyInvalid(fileName, 'seed', `must be a whole number from 0 to 2³² − 1, got ${JSON.stringify(seed)}.`);
  const name = raw['name'] ?? fileName.replace(/^.*[\\/]/, '').replace(/\.[^.]*$/, '');
  if (typeof name !== 'string' || name === '') throw studyInvalid(fileName, 'name', `must be a non-empty string, got ${JSON.stringify(name)}.`);
  const caseBlock = raw['case'] ?? {};
  if (!isRecord(caseBlock)) throw studyInvalid(fileName, 'case', 'must be an object (the case every cell runs).');
  const axes = parseAxes(raw['axes'], kind, fileName);
  const content = { kind: kind.name, seed, axes, case: caseBlock, statistics: raw['statistics'], criteria: raw['criteria'] };
  const study: Study = { name, ...content, fileName, digest: textDigest(canonicalJson(content)) };
  kind.check(study);
  return study;
}

/** Number of cells of `study`'s grid. */
export function cellCount(study: Pick<Study, 'axes'>): number {
  return study.axes.reduce((n, a) => n * a.values.length, 1);
}

/** Cell `index` of `study`'s grid (row-major over the axes, the first axis slowest). */
export function studyCell(study: Pick<Study, 'axes' | 'seed'>, index: number): StudyCell {
  const values: Record<string, number | string> = {};
  let rest = index;
  for (let a = study.axes.length - 1; a >= 0; a--) {
    const axis = study.axes[a]!;
    values[axis.name] = axis.values[rest % axis.values.length]!;
    rest = Math.floor(rest / axis.values.length);
  }
  const ordered: Record<string, number | string> = {};
  for (const axis of study.axes) ordered[axis.name] = values[axis.name]!;
  return { index, values: ordered, seed: cellSeed(study.seed, index) };
}

/** Every cell of `study`, in index order. */
export function studyCells(study: Pick<Study, 'axes' | 'seed'>): StudyCell[] {
  return Array.from({ length: cellCount(study) }, (_, i) => studyCell(study, i));
}

/** A shard: `index` of `count` (0-based: shards 0 … count − 1). */
export interface Shard {
  /** This shard's number, 0 … count − 1. */
  index: number;
  /** Number of shards the study is split into (≥ 1). */
  count: number;
}

/**
 * A shard from its text `I/N` (0-based: `0/4` … `3/4`).
 * @throws VesselHydroError `study.bad-shard` for anything else (naming `field`, the option or variable it came from)
 */
export function parseShard(text: string, field = '--shard'): Shard {
  const m = /^\s*(\d+)\s*\/\s*(\d+)\s*$/.exec(text);
  if (!m) throw new VesselHydroError('study.bad-shard', `${field} must be I/N (shard I of N, numbered 0 … N − 1, e.g. 0/4), got "${text}".`, { field });
  const index = Number(m[1]);
  const count = Number(m[2]);
  if (count < 1) throw new VesselHydroError('study.bad-shard', `${field} ${text}: N must be at least 1.`, { field });
  if (index >= count) throw new VesselHydroError('study.bad-shard', `${field} ${text}: shards are numbered 0 … ${count - 1} for N = ${count}, so I must be below ${count}.`, { field });
  return { index, count };
}

/** The shard that runs cell `index` of a study split into `count` shards (round robin). */
export function shardOf(index: number, count: number): number {
  return index % count;
}

/** The cells of `cells` that shard `shard` runs. */
export function shardCells<T extends { index: number }>(cells: readonly T[], shard: Shard): T[] {
  return cells.filter((c) => shardOf(c.index, shard.count) === shard.index);
}

/** A shard read from the environment, and the variables it came from. */
export interface EnvironmentShard extends Shard {
  /** The variables it was read from, e.g. `SLURM_ARRAY_TASK_ID=3, SLURM_ARRAY_TASK_COUNT=8`. */
  source: string;
}

function envInteger(env: Readonly<Record<string, string | undefined>>, name: string): number | undefined {
  const v = env[name];
  if (v === undefined || v === '') return undefined;
  if (!/^\s*\d+\s*$/.test(v)) throw new VesselHydroError('study.bad-shard', `the environment variable ${name} must be a whole number ≥ 0, got "${v}".`, { field: name });
  return Number(v);
}

function envShard(index: number, count: number, source: string, field: string): EnvironmentShard {
  return { ...parseShard(`${index}/${count}`, field), source };
}

/**
 * The shard of this process from a scheduler's environment variables, or null when none is set (the whole study):
 * `VESSEL_HYDRO_SHARD=I/N`; a Slurm job array (`SLURM_ARRAY_TASK_ID` − `SLURM_ARRAY_TASK_MIN` of
 * `SLURM_ARRAY_TASK_COUNT`, so `--array=0-7` and `--array=1-8` both work); a Kubernetes Indexed Job
 * (`JOB_COMPLETION_INDEX` of `VESSEL_HYDRO_SHARD_COUNT`, which the Job's spec sets to its `completions`); GitLab's
 * `parallel:` (`CI_NODE_INDEX`, 1-based, of `CI_NODE_TOTAL`).
 * @throws VesselHydroError `study.bad-shard` for a variable that is not a whole number, an index out of range, or a
 * Kubernetes index without its count
 */
export function shardFromEnvironment(env: Readonly<Record<string, string | undefined>>): EnvironmentShard | null {
  const explicit = env['VESSEL_HYDRO_SHARD'];
  if (explicit !== undefined && explicit !== '') return { ...parseShard(explicit, 'VESSEL_HYDRO_SHARD'), source: `VESSEL_HYDRO_SHARD=${explicit}` };
  const slurmId = envInteger(env, 'SLURM_ARRAY_TASK_ID');
  if (slurmId !== undefined) {
    const count = envInteger(env, 'SLURM_ARRAY_TASK_COUNT');
    if (count === undefined) throw new VesselHydroError('study.bad-shard', 'SLURM_ARRAY_TASK_ID is set but SLURM_ARRAY_TASK_COUNT is not: run inside a Slurm job array (sbatch --array=0-N) or give --shard I/N.', { field: 'SLURM_ARRAY_TASK_COUNT' });
    const min = envInteger(env, 'SLURM_ARRAY_TASK_MIN') ?? 0;
    return envShard(slurmId - min, count, `SLURM_ARRAY_TASK_ID=${slurmId}, SLURM_ARRAY_TASK_MIN=${min}, SLURM_ARRAY_TASK_COUNT=${count}`, 'SLURM_ARRAY_TASK_ID');
  }
  const k8s = envInteger(env, 'JOB_COMPLETION_INDEX');
  if (k8s !== undefined) {
    const count = envInteger(env, 'VESSEL_HYDRO_SHARD_COUNT');
    if (count === undefined) throw new VesselHydroError('study.bad-shard', 'JOB_COMPLETION_INDEX is set but VESSEL_HYDRO_SHARD_COUNT is not: set it to the Indexed Job\'s completions in its env (see docs/STUDIES.md), or give --shard I/N.', { field: 'VESSEL_HYDRO_SHARD_COUNT' });
    return envShard(k8s, count, `JOB_COMPLETION_INDEX=${k8s}, VESSEL_HYDRO_SHARD_COUNT=${count}`, 'JOB_COMPLETION_INDEX');
  }
  const gitlab = envInteger(env, 'CI_NODE_INDEX');
  if (gitlab !== undefined) {
    const count = envInteger(env, 'CI_NODE_TOTAL');
    if (count === undefined) throw new VesselHydroError('study.bad-shard', 'CI_NODE_INDEX is set but CI_NODE_TOTAL is not; give --shard I/N.', { field: 'CI_NODE_TOTAL' });
    if (gitlab < 1) throw new VesselHydroError('study.bad-shard', `CI_NODE_INDEX is 1-based, got ${gitlab}.`, { field: 'CI_NODE_INDEX' });
    return envShard(gitlab - 1, count, `CI_NODE_INDEX=${gitlab}, CI_NODE_TOTAL=${count}`, 'CI_NODE_INDEX');
  }
  return null;
}

/** The axis columns of `study`'s table: `cell`, each axis (`hs [m]`), `seed`. */
export function axisColumns(study: Pick<Study, 'axes'>, kind: Pick<StudyKind<unknown>, 'axes'>): StudyColumn[] {
  return [
    { name: 'cell', role: 'axis', type: 'number' },
    ...study.axes.map((a): StudyColumn => {
      const info = kind.axes[a.name]!;
      return { name: info.unit ? `${a.name} [${info.unit}]` : a.name, role: 'axis', type: info.type };
    }),
    { name: 'seed', role: 'axis', type: 'number' },
  ];
}
