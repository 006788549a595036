// Seeded mutations of text files for the robustness ("fuzz") tests: a deterministic PRNG and token-level edits a
// corrupted export, a hand edit or an attacker would make. The same seed gives the same cases on every run.

/** Deterministic pseudo-random integers in [0, n) (LCG), so the tests are reproducible. */
export function random(seed: number): (n: number) => number {
  let state = seed;
  return (n: number) => {
    state = (state * 1103515245 + 12345) % 2147483648;
    return state % n;
  };
}

/**
 * Deterministic pseudo-random integers in [0, n) from mulberry32 (all bits mixed, unlike the low bits of the LCG
 * above, whose short cycles repeat the same line and column); the hostile-value tests use it.
 */
export function seeded(seed: number): (n: number) => number {
  let state = seed >>> 0;
  return (n: number) => {
    state = (state + 0x6d2b79f5) >>> 0;
    let t = state;
    t = Math.imul(t ^ (t >>> 15), t | 1);
    t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
    return Math.floor((((t ^ (t >>> 14)) >>> 0) / 4294967296) * n);
  };
}

/** Tokens that are numbers gone wrong: not numbers, overflow (before or after a unit or ULEN), huge indices, angles. */
export const HOSTILE_TOKENS = ['NaN', 'x', '1.0.0', '***', '-', '1e999', '-1e999', '1e306', '-1e306', '1e308', '1e-320', '2147483648', '-1', '0', '720', 'Infinity', '-5e8', '1e6'] as const;

/**
 * One edit of a whitespace-separated text at a random line: drop a number, put a bad token, move a coordinate by
 * ±0.5, drop a line, truncate, swap two lines, or repeat a number.
 */
export function mutate(text: string, pick: (n: number) => number): string {
  const lines = text.split('\n');
  const line = pick(lines.length);
  const tokens = lines[line]!.trim().split(/\s+/);
  const token = pick(Math.max(tokens.length, 1));
  switch (pick(7)) {
    case 0: tokens.splice(token, 1); break; // drop a number
    case 1: tokens[token] = ['NaN', 'x', '1.0.0', '***', '-', '1e999'][pick(6)]!; break; // a bad token
    case 2: tokens[token] = String(Number(tokens[token]) + 0.5 * (pick(3) - 1)); break; // move a coordinate
    case 3: lines.splice(line, 1); return lines.join('\n'); // drop a line
    case 4: return lines.slice(0, line).join('\n'); // truncate
    case 5: { const other = pick(lines.length); [lines[line], lines[other]] = [lines[other]!, lines[line]!]; return lines.join('\n'); } // swap lines
    default: tokens.push(tokens[token] ?? '0'); break; // an extra number
  }
  lines[line] = tokens.join(' ');
  return lines.join('\n');
}

/**
 * `count` edits of values in `cells` (the tokens of a line, split by the caller's separator): a hostile token, a
 * value scaled by 1e±(1…308), or a sign flip. Returns the edited cells.
 */
export function hostileCells(cells: string[], pick: (n: number) => number, count = 1): string[] {
  const out = [...cells];
  for (let k = 0; k < count; k++) {
    const at = pick(Math.max(out.length, 1));
    const value = Number(out[at]);
    switch (pick(3)) {
      case 0: out[at] = HOSTILE_TOKENS[pick(HOSTILE_TOKENS.length)]!; break;
      case 1: out[at] = Number.isFinite(value) && value !== 0 ? (value * 10 ** (pick(2) === 0 ? 1 + pick(308) : -1 - pick(308))).toExponential(6) : '1e306'; break;
      default: out[at] = Number.isFinite(value) ? String(-value) : '-1'; break;
    }
  }
  return out;
}

/** A copy of `text` with `count` lines (of `lines` from `from` on) given hostile values (whitespace-separated). */
export function hostileText(text: string, pick: (n: number) => number, from = 0, count = 1 + pick(2)): string {
  const lines = text.split('\n');
  for (let k = 0; k < count; k++) {
    const line = from + pick(Math.max(lines.length - from, 1));
    if (lines[line] === undefined || lines[line]!.trim() === '') continue;
    const indent = /^\s*/.exec(lines[line]!)![0];
    lines[line] = indent + hostileCells(lines[line]!.trim().split(/\s+/), pick).join(' ');
  }
  return lines.join('\n');
}
