/**
 * A stand-in for vitest's `bench`/`describe`/`afterAll` used by count-instructions.sh: a bench file bundled against
 * it runs one chosen bench body N times (env BENCH_ONLY: part of the bench's name; N: the count), nothing else.
 */
type Body = () => unknown;
const benches: { name: string; fn: Body }[] = [];

export function describe(_name: string, body: () => void): void {
  body();
}

export function bench(name: string, fn: Body): void {
  benches.push({ name, fn });
}

export function afterAll(_fn: () => void): void {}

setTimeout(async () => {
  const only = process.env.BENCH_ONLY ?? '';
  const chosen = benches.find((b) => b.name.includes(only));
  if (!chosen) throw new Error(`no bench named like "${only}" (have: ${benches.map((b) => b.name).join('; ')})`);
  const n = Number(process.env.N);
  for (let i = 0; i < n; i++) {
    const p = chosen.fn();
    if (p instanceof Promise) await p;
  }
}, 0);
