// Seeded mutations of hawser and fender laws and options (issue 24): tables with NaN, infinite, negative, huge, tiny,
// repeated or one-ulp-apart points, and hostile stiffness, pretension, free length and reference poses, given to
// Hawser, Fender and hawserStiffness. Every outcome is either a MooringError (a VesselHydroError with a mooring.*
// code and the field) or a link whose tension, slope and loads stay finite at random poses, alone and inside
// CouplingLoads — never NaN or Infinity (the near-vertical table gave NaN at its knot, a fender of infinite free
// length an infinite force).
import { describe, expect, it } from 'vitest';
import { CouplingLoads, Fender, Hawser, MooringError, SeededRandom, VesselHydroError, hawserStiffness } from '../../src/index.js';

const HOSTILE = [NaN, Infinity, -Infinity, -5, 0, 1e-300, 5e-324, 1e300, 1.7976931348623157e308, 1e13, 1 + 2.220446049250313e-16];

/** A random monotonic table of 2–8 points (abscissae 0 … 10 m, loads 0 … 1e7 N), then one or two mutations. */
function table(random: SeededRandom): { x: number[]; y: number[] } {
  const n = 2 + Math.floor(random.next() * 7);
  const x = [0];
  const y = [0];
  for (let i = 1; i < n; i++) {
    x.push(x[i - 1]! + random.uniform(0.01, 2));
    y.push(y[i - 1]! + random.uniform(0, 2e6) + (i === n - 1 ? 1 : 0));
  }
  const mutations = Math.floor(random.next() * 3);
  for (let m = 0; m < mutations; m++) {
    const column = random.next() < 0.5 ? x : y;
    const at = Math.floor(random.next() * n);
    const kind = Math.floor(random.next() * 5);
    if (kind === 0) column[at] = HOSTILE[Math.floor(random.next() * HOSTILE.length)]!;
    else if (kind === 1 && at > 0) column[at] = column[at - 1]!; // a repeated point
    else if (kind === 2 && at > 0) column[at] = column[at - 1]! * (1 + 2.220446049250313e-16) + 5e-324; // one ulp apart
    else if (kind === 3) column[at] = column[at]! * 10 ** (random.next() * 600 - 300); // any magnitude
    else column.splice(at, 1); // a ragged table
  }
  return { x, y };
}

/** A hostile or ordinary scalar option (undefined: not given). */
function option(random: SeededRandom, ordinary: number): number | undefined {
  const u = random.next();
  if (u < 0.3) return undefined;
  if (u < 0.7) return ordinary * random.uniform(0.1, 10);
  return HOSTILE[Math.floor(random.next() * HOSTILE.length)];
}

/** Tension, slope, force and stiffness of `link` at `poses` are finite. */
function expectFinite(link: Hawser | Fender, poses: number[], label: string): void {
  link.update(poses);
  expect(Number.isFinite(link.tension) && Number.isFinite(link.slope), `${label}: tension ${link.tension}, slope ${link.slope}`).toBe(true);
  const out = new Float64Array(12);
  link.addLoads(poses, out);
  expect(out.every(Number.isFinite), `${label}: loads ${Array.from(out)}`).toBe(true);
}

describe('hawser and fender laws under seeded mutation', () => {
  it('1,500 mutated tables and options: a MooringError with code and field, or finite tensions, loads and stiffness at random poses', () => {
    const random = new SeededRandom(24_2026);
    const started = performance.now();
    const tally = { built: 0, refused: 0 };
    for (let k = 0; k < 1500; k++) {
      const kind = Math.floor(random.next() * 4);
      const { x, y } = table(random);
      const stiffness = option(random, 1e6);
      const pretension = option(random, 1e5);
      const freeLength = option(random, 40);
      const poseJitter = random.next() < 0.1 ? HOSTILE[Math.floor(random.next() * HOSTILE.length)]! : 0;
      const base = { bodyA: 0, bodyB: 1, pointA: [10, 5, 3], pointB: [-10, -5, 3], referencePoses: [0, 0, 0, 0, 0, 0, 30 + poseJitter, 40, 0, 0, 0, 0] };
      const label = `case ${k} kind ${kind}: x ${x}, y ${y}, k ${stiffness}, T0 ${pretension}, l0 ${freeLength}, jitter ${poseJitter}`;
      try {
        let link: Hawser | Fender | null = null;
        if (kind === 0) link = new Hawser({ ...base, loadElongation: { elongation: x, tension: y }, ...(pretension !== undefined && { pretension }), ...(freeLength !== undefined && random.next() < 0.3 && { freeLength }) });
        else if (kind === 1) link = new Hawser({ ...base, ...(stiffness !== undefined ? { stiffness } : { stiffness: 1e6 }), ...(pretension !== undefined && { pretension }), ...(freeLength !== undefined && { freeLength }), tensionOnly: random.next() < 0.5 });
        else if (kind === 2) link = new Fender({ ...base, ...(random.next() < 0.5 ? { loadDeflection: { deflection: x, load: y } } : { stiffness: stiffness ?? 1e6 }), freeLength: freeLength ?? 60 });
        else {
          const matrix = hawserStiffness({ pointA: [10, 5, 3], pointB: [20, 45, 3], originA: [0, 0, 0], originB: [30, 40, 0], ...(random.next() < 0.5 ? { loadElongation: { elongation: x, tension: y } } : { stiffness: stiffness ?? 1e6 }), ...(pretension !== undefined && { pretension }) });
          expect(matrix.flat().every(Number.isFinite), label).toBe(true);
        }
        if (link) {
          for (let p = 0; p < 6; p++) {
            const poses = [random.uniform(-50, 50), random.uniform(-50, 50), random.uniform(-5, 5), random.uniform(-0.3, 0.3), random.uniform(-0.3, 0.3), random.uniform(-3, 3), 30 + random.uniform(-50, 50), 40 + random.uniform(-50, 50), 0, 0, 0, random.uniform(-3, 3)];
            expectFinite(link, poses, label);
          }
          const couplings = new CouplingLoads({ bodyCount: 2, links: [link] });
          const out = new Float64Array(12);
          couplings.addLoads(0, [1, 2, 0, 0.1, 0, 0.2, 31, 38, 0, 0, 0.1, 0], new Float64Array(12), out);
          expect(out.every(Number.isFinite) && couplings.stiffness(new Float64Array(12)).flat().every(Number.isFinite), label).toBe(true);
        }
        tally.built++;
      } catch (error) {
        if (!(error instanceof VesselHydroError)) throw new Error(`${label}: ${String(error)}`);
        expect(error, label).toBeInstanceOf(MooringError);
        expect(error.code, label).toMatch(/^mooring\.(invalid-table|invalid-input|impossible)$/);
        expect(error.field, label).toBeTruthy();
        tally.refused++;
      }
    }
    // Both outcomes occur (the mutations are neither all harmless nor all fatal), within a few seconds.
    expect(tally.built).toBeGreaterThan(300);
    expect(tally.refused).toBeGreaterThan(300);
    expect(performance.now() - started).toBeLessThan(20_000);
  });
});
