/**
 * `vessel-hydro study merge DIR --out results.parquet [--out results.csv] [--partial]`: one table of every cell of the
 * study in DIR (a row per cell in index order: the cell, its axis values and seed, then the kind's values), checked
 * complete (the missing or unreadable cells listed), written as Parquet or CSV by the extension; and the kind's own
 * merged files (one database per hull and draft for the panel-method kind) next to the first table.
 */
import { mkdirSync } from 'node:fs';
import { dirname, join, resolve } from 'node:path';
import {
  axisColumns,
  cellCount,
  STUDY_KINDS,
  studyCells,
  VesselHydroError,
  writeStudyCsv,
  writeStudyParquet,
  type CellOutput,
  type Study,
  type StudyCell,
  type StudyColumn,
  type StudyKind,
  type StudyTable,
} from '../src/index.js';
import { parseOptions } from './args.js';
import { formatOf } from './convert.js';
import { describeError, type CliStreams } from './main.js';
import { formatDuration } from './progress.js';
import { importKind } from './studyLoad.js';
import { CellStore, describeCell, readStoredStudy, writeAtomic, type StoredCell } from './studyStore.js';

/** Table writers by extension. */
const TABLE_WRITERS: Readonly<Record<string, (table: StudyTable) => string | Uint8Array>> = {
  parquet: writeStudyParquet,
  csv: writeStudyCsv,
};

/** What `study merge` asks for. */
export interface StudyMergeArguments {
  dir: string;
  outs: string[];
  partial: boolean;
}

function bad(message: string, field: string): VesselHydroError {
  return new VesselHydroError('cli.bad-argument', `vessel-hydro study merge: ${message}`, { field });
}

/** The arguments of `study merge`. @throws VesselHydroError `cli.bad-argument` */
export function parseStudyMergeArguments(argv: readonly string[]): StudyMergeArguments {
  const parsed = parseOptions(argv, { out: { type: 'string', multiple: true }, partial: { type: 'boolean' } }, bad);
  const { values, positionals } = parsed;
  if (positionals.length !== 1) throw bad(`give one study output folder, got ${positionals.length}.`, 'dir');
  const outs = values.out ?? [];
  if (outs.length === 0) throw bad('give the table file with --out results.parquet (or .csv; --out may be repeated).', 'out');
  for (const out of outs) {
    if (!TABLE_WRITERS[formatOf(out)]) throw bad(`cannot write "${out}": the table formats are ${Object.keys(TABLE_WRITERS).map((k) => `.${k}`).join(' ')}.`, 'out');
  }
  return { dir: positionals[0]!, outs, partial: values.partial ?? false };
}

/** The table of the stored cells: the axis columns, the kind's columns, and `error` when some cell failed. */
export function studyTable(study: Study, kind: StudyKind<unknown>, stored: readonly StoredCell[]): StudyTable {
  const failed = stored.some((s) => s.error !== undefined);
  const columns: StudyColumn[] = [...axisColumns(study, kind), ...(stored[0]?.columns ?? []), ...(failed ? [{ name: 'error', role: 'value', type: 'name' } satisfies StudyColumn] : [])];
  const axisNames = columns.slice(1, 1 + study.axes.length);
  // each cell as one row by column name: its values, then its index, axis values, seed (and error)
  const rows = stored.map((s) => {
    const row: Record<string, number | string> = { ...s.output.values, cell: s.cell.index, seed: s.cell.seed };
    study.axes.forEach((a, i) => (row[axisNames[i]!.name] = s.cell.values[a.name]!));
    if (failed) row['error'] = s.error ?? '';
    return row;
  });
  const data = columns.map((c) => (c.type === 'name' ? rows.map((r) => String(r[c.name])) : Float64Array.from(rows, (r) => r[c.name] as number)));
  return {
    columns,
    data,
    rows: stored.length,
    metadata: {
      name: study.name,
      kind: study.kind,
      seed: study.seed,
      digest: study.digest,
      axes: study.axes.map((a, i) => ({ name: a.name, column: axisNames[i]!.name, unit: kind.axes[a.name]?.unit ?? '', values: [...a.values] })),
    },
  };
}

/** `vessel-hydro study merge …`: the exit code (0 written, 1 incomplete or failed, 2 bad arguments). */
export async function runStudyMerge(argv: readonly string[], streams: CliStreams): Promise<number> {
  let args: StudyMergeArguments;
  try {
    args = parseStudyMergeArguments(argv);
  } catch (e) {
    streams.stderr(`${describeError(e)}\nsee vessel-hydro study --help\n`);
    return 2;
  }
  const log = (text: string): void => streams.stderr(`vessel-hydro study merge: ${text}\n`);
  try {
    const dir = resolve(args.dir);
    const { study, kindModule } = readStoredStudy(dir);
    const kind = STUDY_KINDS[study.kind] ?? (kindModule !== undefined ? await importKind(kindModule, study.kind) : undefined);
    if (!kind) throw new VesselHydroError('study.unknown-kind', `the study in ${dir} is of kind "${study.kind}", which this version does not know.`, { field: 'kind' });
    const total = cellCount(study);
    const store = new CellStore(dir, study, total);
    const stored: StoredCell[] = [];
    const missing: string[] = [];
    for (const cell of studyCells(study)) {
      const s = store.read(cell.index, cell);
      if ('problem' in s) missing.push(`${describeCell(cell)}: ${s.problem === 'missing' ? 'not run' : `${store.fileName(cell.index)} is corrupt (${s.problem}); "study run" moves it aside and runs it again`}`);
      else if (stored.length > 0 && JSON.stringify(s.columns) !== JSON.stringify(stored[0]!.columns)) missing.push(`${describeCell(cell)}: ${store.fileName(cell.index)} has other columns than cell ${stored[0]!.cell.index}'s (a run of another version of the case?)`);
      else stored.push(s);
    }
    if (missing.length > 0) {
      const shown = missing.slice(0, 20).map((m) => `  ${m}`).join('\n');
      const more = missing.length > 20 ? `\n  … and ${missing.length - 20} more` : '';
      if (!args.partial) {
        log(`${missing.length} of ${total} cells are missing; run the study's shards again (finished cells are skipped), or merge with --partial:\n${shown}${more}`);
        return 1;
      }
      log(`warning: ${missing.length} of ${total} cells are missing; the table (--partial) has the other ${stored.length}:\n${shown}${more}`);
    }
    const failed = stored.filter((s) => s.error !== undefined);
    for (const s of failed.slice(0, 20)) log(`warning: ${describeCell(s.cell)} failed in its run: ${s.error}`);
    const table = studyTable(study, kind, stored);
    const written: string[] = [];
    for (const out of args.outs) {
      const path = resolve(out);
      mkdirSync(dirname(path), { recursive: true });
      writeAtomic(path, TABLE_WRITERS[formatOf(out)]!(table));
      written.push(out);
    }
    if (kind.merge && missing.length === 0) {
      const cells: { cell: StudyCell; output: CellOutput }[] = stored.map((s) => ({ cell: s.cell, output: s.output }));
      const files = await kind.merge(study, cells);
      const folder = dirname(resolve(args.outs[0]!));
      for (const [name, content] of Object.entries(files)) {
        const path = join(folder, name);
        mkdirSync(dirname(path), { recursive: true });
        writeAtomic(path, content);
        written.push(join(dirname(args.outs[0]!), name));
      }
    } else if (kind.merge) log('warning: the kind\'s merged files need every cell; not written with cells missing.');
    const cpu = stored.reduce((s, c) => s + c.elapsedMs, 0) / 1000;
    const shards = new Set(stored.map((s) => s.shard)).size;
    log(`${study.name}: ${stored.length} of ${total} cells (${shards} shard${shards === 1 ? '' : 's'}, ${formatDuration(cpu)} of cell run time)${failed.length ? `, ${failed.length} failed in their run (error column)` : ''}.`);
    streams.stdout(`${written.join('\n')}\n`);
    return 0;
  } catch (e) {
    log(describeError(e));
    return 1;
  }
}
