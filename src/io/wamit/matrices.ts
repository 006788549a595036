/**
 * WAMIT `.hst` (hydrostatic restoring), `.frc` and `.mmx` (mass and external force matrices) readers, dimensional
 * (WAMIT User Manual v7, ch. 4.1, 4.3, 4.9).
 */
import { defaultEnvironment } from '../../environment/environment.js';
import type { ForceMatrices } from '../../hydro/database.js';
import type { Matrix } from '../../math/matrix.js';
import { MAX_DOF_INDEX, parseFortranNumber, scanRows, textLines, WamitParseError } from '../text.js';
import { dimensional, dofCountOf, isRotation, resolve, type WamitOptions } from './options.js';

/** Mass and external force matrices of one body from a WAMIT `.frc` or `.mmx` file (dimensional, 6×6, SI). */
export interface WamitForceMatrices extends ForceMatrices {
  /** `.frc` alternative 1 only: vertical centre of gravity VCG [m] relative to the body origin. */
  vcg?: number;
  /** `.frc` alternative 1 only: the radii of gyration matrix XPRDCT [m] (3×3). */
  radiiOfGyration?: Matrix;
  /**
   * `.frc` alternative 1 only: VCG and XPRDCT of every body when the file lists several (VCG(1), XPRDCT(1),
   * VCG(2), XPRDCT(2) …, as WEC-Sim's multibody examples do); the first entry equals `vcg` / `radiiOfGyration`.
   */
  bodies?: { vcg: number; radiiOfGyration: Matrix }[];
  /** `.frc` alternative 2 only: centre of gravity (XCG, YCG, ZCG) [m] as given. */
  centreOfGravity?: [number, number, number];
  /** `.frc` alternative 2 only: the water density RHO [kg/m³] as given. */
  rho?: number;
}

/** Dimensional restoring of a `.hst` file. */
export interface WamitHstData {
  /** 6N. */
  dofCount: number;
  /** C [N/m, N, N·m/rad] row-major n×n (hydrostatic plus gravitational, as WAMIT writes it). */
  restoring: Float64Array;
}

/**
 * Reads a WAMIT `.hst` file (I J C̄) into the dimensional restoring matrix C = C̄ ρ g Lᵏ,
 * k = 2 + (I rotational) + (J rotational) (WAMIT manual 4.1): N/m heave–heave, N heave–rotation, N·m/rad rotation–rotation.
 * @throws WamitParseError on a malformed, truncated or duplicated row
 */
export function parseWamitHst(text: string, opts?: WamitOptions): WamitHstData {
  const o = resolve(opts, 'WAMIT .hst file');
  const rows = scanRows(text, o.fileName, { columns: ['I', 'J', 'C'], counts: [3], integerColumns: [0, 1] });
  if (rows.length === 0) throw new WamitParseError(o.fileName, 0, 'no data rows (I J C) found; is this a WAMIT .hst file?');
  let maxIndex = 0;
  for (const row of rows) maxIndex = Math.max(maxIndex, row.values[0]!, row.values[1]!);
  const n = dofCountOf(maxIndex, o.dofCount, o.fileName);
  const restoring = new Float64Array(n * n);
  const seen = new Map<number, number>();
  for (const row of rows) {
    const [iRaw, jRaw, cBar] = row.values as [number, number, number];
    const i = iRaw - 1;
    const j = jRaw - 1;
    const previous = seen.get(i * n + j);
    if (previous !== undefined) throw new WamitParseError(o.fileName, row.line, `duplicate row for I ${iRaw}, J ${jRaw} (first given on line ${previous}); remove one of them.`);
    seen.set(i * n + j, row.line);
    restoring[i * n + j] = dimensional(cBar, o.rho * o.g * o.ulen ** (2 + (isRotation(i) ? 1 : 0) + (isRotation(j) ? 1 : 0)), row.line, `C(${iRaw},${jRaw})`, o.fileName);
  }
  return { dofCount: n, restoring };
}


function numericLines(text: string): { line: number; values: number[] }[] {
  return textLines(text).map(({ line, tokens }) => {
    // WAMIT input lines may carry a comment after the numbers (`0   VCG(1)`, `... XPRDCT`): keep the leading numbers.
    const values: number[] = [];
    for (const token of tokens) {
      const value = parseFortranNumber(token);
      if (!Number.isFinite(value)) break;
      values.push(value);
    }
    return { line, values };
  });
}

/**
 * Reads a WAMIT force-control `.frc` file (WAMIT manual 4.3). Alternative 2 (title, IOPTN, RHO, XCG YCG ZCG,
 * IMASS + 6 rows, IDAMP + 6 rows, ISTIF + 6 rows, …) gives dimensional mass, external damping and stiffness;
 * alternative 1 (title, IOPTN, VCG, 3 rows of XPRDCT, …) gives VCG and the radii of gyration, from which
 * `massMatrix` builds M. Lines after the matrices (NBETAH, NFIELD …) are ignored.
 * @throws WamitParseError when a matrix row is missing or not numeric
 */
export function parseWamitFrc(text: string, opts?: Pick<WamitOptions, 'fileName'>): WamitForceMatrices {
  const fileName = opts?.fileName ?? 'WAMIT .frc file';
  const lines = numericLines(text);
  // Line 1 is the title; line 2 the IOPTN flags.
  let cursor = 2;
  const take = (count: number, what: string): number[] => {
    const entry = lines[cursor];
    if (entry === undefined) throw new WamitParseError(fileName, 0, `the file ends before ${what}; see WAMIT manual 4.3 for the .frc layout.`);
    if (entry.values.length !== count) throw new WamitParseError(fileName, entry.line, `expected ${count} number(s) for ${what}, found '${text.split(/\r\n|\n|\r/)[entry.line - 1]!.trim()}'.`);
    cursor++;
    return entry.values;
  };
  const matrix = (what: string): number[][] => Array.from({ length: 6 }, (_, row) => take(6, `row ${row + 1} of ${what}`));
  if (lines.length < 3) throw new WamitParseError(fileName, 0, 'too few lines for a .frc file (title, IOPTN, then VCG or RHO).');
  const single = take(1, 'VCG (alternative 1) or RHO (alternative 2)')[0]!;
  const three = take(3, 'XCG YCG ZCG or the first row of XPRDCT');
  const next = lines[cursor];
  if (next !== undefined && next.values.length === 3) {
    const radii = [three, take(3, 'row 2 of XPRDCT'), take(3, 'row 3 of XPRDCT')];
    const bodies = [{ vcg: single, radiiOfGyration: radii }];
    // Further bodies: one number (VCG) followed by three rows of three (XPRDCT); NBETAH / NFIELD lines are not.
    while (lines[cursor]?.values.length === 1 && [1, 2, 3].every((k) => lines[cursor + k]?.values.length === 3)) {
      const vcg = take(1, `VCG(${bodies.length + 1})`)[0]!;
      bodies.push({ vcg, radiiOfGyration: [1, 2, 3].map((row) => take(3, `row ${row} of XPRDCT(${bodies.length + 1})`)) });
    }
    return { mass: null, externalDamping: null, externalStiffness: null, vcg: single, radiiOfGyration: radii, bodies };
  }
  const flag = (what: string): boolean => take(1, what)[0] === 1;
  const mass = flag('IMASS') ? matrix('the mass matrix') : null;
  const externalDamping = flag('IDAMP') ? matrix('the external damping matrix') : null;
  const externalStiffness = flag('ISTIF') ? matrix('the external stiffness matrix') : null;
  return { mass, externalDamping, externalStiffness, rho: single, centreOfGravity: [three[0]!, three[1]!, three[2]!] };
}

/**
 * Reads the matrix tables of a WAMIT `.mmx` output file (WAMIT manual 4.9) into 6N×6N matrices. Two layouts occur:
 * - an `External force matrices` table, rows `I J` followed by the mass, external damping and external stiffness
 *   entries (dimensional); the column order is taken from the table's title line (`I J Mass Damping Stiffness` or
 *   any order of those words); without a title, mass, damping, stiffness is assumed and a
 *   `wamit.mmx-column-order-assumed` warning is sent;
 * - a `Normalized mass matrix` table titled `I J MASS(I,J)/RHO` (WAMIT v7, as in WEC-Sim's examples): one column,
 *   made dimensional like the added mass, M = M̄ ρ Lᵏ with k = 3, 4, 5 (L from the file's `Length scale:` header,
 *   else the `ulen` option; ρ from the `rho` option, default 1025).
 * Per-body sections whose title names the body (`body 2`, `body N = 2`) and whose indices run 1..6 are placed at DOFs
 * 6(N−1)+1..6N. Other header lines (gravity, volumes, centres) are skipped.
 * @throws WamitParseError on a malformed row
 */
export function parseWamitMmx(text: string, opts?: Pick<WamitOptions, 'fileName' | 'dofCount' | 'onWarning' | 'rho' | 'ulen'>): WamitForceMatrices {
  const fileName = opts?.fileName ?? 'WAMIT .mmx file';
  const rho = opts?.rho ?? defaultEnvironment.rho;
  if (!(rho > 0) || !Number.isFinite(rho)) throw new WamitParseError(fileName, 0, `option rho must be a positive finite number, got ${rho}.`, { code: 'wamit.invalid-option', field: 'rho' });
  let ulen = opts?.ulen ?? 1;
  type Column = 'mass' | 'damping' | 'stiffness';
  const rows: { line: number; i: number; j: number; entries: number[]; order: Column[] | null; normalized: boolean }[] = [];
  let order: Column[] | null = null;
  let normalized = false;
  let body = 1;
  for (const { line: lineNumber, text: trimmed, tokens, columns } of textLines(text)) {
    // Table rows start with two integers; every other line (gravity, CG, volumes, titles) is header.
    if (tokens.length >= 3 && /^\d+$/.test(tokens[0]!) && /^\d+$/.test(tokens[1]!)) {
      const entries = tokens.slice(2).map(parseFortranNumber);
      const bad = entries.findIndex((value) => !Number.isFinite(value));
      if (bad >= 0) throw new WamitParseError(fileName, lineNumber, `column ${bad + 3} is '${tokens[bad + 2]}', not a finite number.`, { column: columns[bad + 2]! });
      if (entries.length > 3) throw new WamitParseError(fileName, lineNumber, `found ${tokens.length} columns, expected at most 5 (I J and three matrix entries).`);
      let i = Number(tokens[0]);
      let j = Number(tokens[1]);
      if (body > 1 && i <= 6 && j <= 6) {
        i += 6 * (body - 1);
        j += 6 * (body - 1);
      }
      if (i < 1 || j < 1 || i > MAX_DOF_INDEX || j > MAX_DOF_INDEX) throw new WamitParseError(fileName, lineNumber, `DOF indices I and J must be positive integers (1..6N, at most ${MAX_DOF_INDEX}: 100 bodies), got ${i} and ${j}${body > 1 ? ` (body ${body})` : ''}.`);
      rows.push({ line: lineNumber, i, j, entries, order, normalized });
      continue;
    }
    const lower = trimmed.toLowerCase();
    const scale = /length\s+scale\s*:?\s*(\S+)/.exec(lower);
    if (scale && opts?.ulen === undefined) {
      const value = parseFortranNumber(scale[1]!);
      if (value > 0 && Number.isFinite(value)) ulen = value;
    }
    const bodyMatch = /\bbody\s*(?:number|no\.?|n)?\s*[:=#]?\s*(\d+)/.exec(lower);
    if (bodyMatch) body = Number(bodyMatch[1]);
    if (/^i\s+j\b/.test(lower)) {
      const positions = (['mass', 'damping', 'stiffness'] as const).map((word) => ({ word, at: lower.search(new RegExp(`\\b${word}\\b`)) })).filter((p) => p.at >= 0);
      if (positions.length >= 1) {
        order = positions.sort((a, b) => a.at - b.at).map((p) => p.word);
        normalized = /\/\s*rho\b/.test(lower);
      }
    }
  }
  if (rows.length === 0 && !/mass\s+matri/i.test(text)) throw new WamitParseError(fileName, 0, 'no matrix rows (I J MASS DAMPING STIFFNESS) found; is this a WAMIT .mmx file?');
  if (rows.some((row) => row.order === null)) {
    opts?.onWarning?.({ code: 'wamit.mmx-column-order-assumed', message: `${fileName}: no 'I J Mass Damping Stiffness' title line found; the columns were read as mass, damping, stiffness. Add the title line if your file differs.` });
  }
  let maxIndex = 0;
  for (const row of rows) maxIndex = Math.max(maxIndex, row.i, row.j);
  const n = dofCountOf(maxIndex, opts?.dofCount, fileName);
  const zeros = (): number[][] => Array.from({ length: n }, () => new Array<number>(n).fill(0));
  const matrices = { mass: zeros(), damping: zeros(), stiffness: zeros() };
  const found = { mass: false, damping: false, stiffness: false };
  for (const row of rows) {
    const columns = row.order ?? ['mass', 'damping', 'stiffness'];
    if (row.entries.length > columns.length) throw new WamitParseError(fileName, row.line, `found ${row.entries.length} matrix entries but the table title names only ${columns.join(', ')}.`);
    const k = 3 + (isRotation(row.i - 1) ? 1 : 0) + (isRotation(row.j - 1) ? 1 : 0);
    row.entries.forEach((value, c) => {
      const which = columns[c]!;
      found[which] = true;
      matrices[which][row.i - 1]![row.j - 1] = row.normalized ? dimensional(value, rho * ulen ** k, row.line, `MASS(${row.i},${row.j})/RHO`, fileName) : value;
    });
  }
  if (rows.length === 0) found.mass = true; // a normalized mass table with no rows: the bodies have zero mass
  return { mass: found.mass ? matrices.mass : null, externalDamping: found.damping ? matrices.damping : null, externalStiffness: found.stiffness ? matrices.stiffness : null };
}
