/**
 * Opt-in report lines of a test (the numbers behind a documented "reached" value): written to stdout only when the
 * environment variable VH_REPORT is set (`VH_REPORT=1 npx vitest run …`), so a normal run prints nothing.
 */
export function report(line: string): void {
  if (process.env.VH_REPORT) process.stdout.write(`${line}\n`);
}
