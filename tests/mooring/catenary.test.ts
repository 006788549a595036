import { describe, expect, it } from 'vitest';
import { CatenarySolution, solveCatenary } from '../../src/mooring/catenary/solution.js';
import type { CatenaryInput } from '../../src/mooring/catenary/input.js';
import { MooringError } from '../../src/mooring/errors.js';
import { VesselHydroError } from '../../src/errors.js';

/** Deterministic pseudo-random numbers in [0, 1). */
function random(seed: number): () => number {
  let state = seed;
  return () => {
    state = (state * 16807) % 2147483647;
    return state / 2147483647;
  };
}

/** Random configurations over every profile (elastic, inextensible, friction, near-weightless). */
function randomInputs(count: number, seed: number): CatenaryInput[] {
  const r = random(seed);
  const out: CatenaryInput[] = [];
  while (out.length < count) {
    const length = 10 + r() * 1500;
    const weight = Math.pow(10, r() * 4 - 1);
    const ea = r() < 0.2 ? Infinity : weight * length * Math.pow(10, r() * 5 - 1);
    const verticalSpan = r() < 0.03 ? 0 : r() * length * 1.1;
    const horizontalSpan = r() < 0.03 ? 0 : r() * length * 1.2;
    if (ea === Infinity && Math.hypot(horizontalSpan, verticalSpan) >= length) continue;
    out.push({ horizontalSpan, verticalSpan, length, ea, weight, seabedFriction: r() < 0.5 ? 0 : 2 * r() });
  }
  return out;
}

/** Central differences of the fairlead tensions with respect to the spans. */
function numericStiffness(input: CatenaryInput, step: number): number[][] {
  const at = (dx: number, dz: number) =>
    solveCatenary({ ...input, horizontalSpan: input.horizontalSpan + dx, verticalSpan: input.verticalSpan + dz });
  const xp = at(step, 0);
  const xm = at(-step, 0);
  const zp = at(0, step);
  const zm = at(0, -step);
  return [
    [(xp.fairleadHorizontal - xm.fairleadHorizontal) / (2 * step), (zp.fairleadHorizontal - zm.fairleadHorizontal) / (2 * step)],
    [(xp.fairleadVertical - xm.fairleadVertical) / (2 * step), (zp.fairleadVertical - zm.fairleadVertical) / (2 * step)],
  ];
}

/**
 * Checks that `sol.profileType` is the profile its own forces imply, from statics alone: the line's weight in
 * water w·L against the fairlead's vertical pull V says whether the anchor lifts (suspended/taut: V ≥ wL, nothing
 * on the seabed, anchor pull V − wL) or the line rests on the seabed (touchdown: L − V/w on the bottom, anchor
 * pull H − μ w L_b, or zero when friction takes it all: touchdown-friction).
 */
function expectProfileFromStatics(input: CatenaryInput, sol: CatenarySolution): void {
  const w = input.weight;
  const wl = w * input.length;
  const scale = sol.fairleadTension + wl;
  const mu = input.seabedFriction ?? 0;
  const distance = Math.hypot(input.horizontalSpan, input.verticalSpan);
  switch (sol.profileType) {
    case 'suspended':
    case 'taut':
      expect(sol.fairleadVertical).toBeGreaterThanOrEqual(wl - 1e-9 * scale);
      expect(sol.lengthOnSeabed).toBe(0);
      expect(Math.abs(sol.anchorVertical - (sol.fairleadVertical - wl))).toBeLessThanOrEqual(1e-9 * scale);
      expect(Math.abs(sol.anchorHorizontal - sol.fairleadHorizontal)).toBeLessThanOrEqual(1e-9 * scale);
      expect(sol.profileType).toBe(distance >= input.length ? 'taut' : 'suspended');
      break;
    case 'touchdown':
    case 'touchdown-friction': {
      expect(sol.fairleadVertical).toBeLessThan(wl);
      const lb = input.length - sol.fairleadVertical / w;
      expect(Math.abs(sol.lengthOnSeabed - lb)).toBeLessThanOrEqual(1e-9 * input.length);
      expect(sol.anchorVertical).toBe(0);
      const anchor = Math.max(sol.fairleadHorizontal - mu * w * lb, 0);
      expect(Math.abs(sol.anchorHorizontal - anchor)).toBeLessThanOrEqual(1e-9 * scale);
      expect(sol.profileType).toBe(anchor > 0 ? 'touchdown' : 'touchdown-friction');
      break;
    }
    case 'slack': // no horizontal pull; the fairlead holds the hanging part only
      expect(sol.fairleadHorizontal).toBe(0);
      expect(Math.abs(sol.fairleadVertical - w * (input.length - sol.lengthOnSeabed))).toBeLessThanOrEqual(1e-9 * scale);
      break;
    case 'seabed': // fairlead on the seabed: the whole line lies on it
      expect(input.verticalSpan).toBe(0);
      expect(sol.fairleadVertical).toBe(0);
      expect(sol.lengthOnSeabed).toBe(input.length);
      break;
    case 'vertical': // fairlead straight above the anchor
      expect(input.horizontalSpan).toBeLessThan(1e-6 * input.verticalSpan);
      expect(Math.abs(sol.anchorVertical - Math.max(sol.fairleadVertical - wl, 0))).toBeLessThanOrEqual(1e-9 * scale);
      break;
  }
}

describe('solveCatenary: analytic solutions', () => {
  it('inextensible touchdown equals the closed form of CONVENTIONS.md', () => {
    const w = 1200;
    const l = 900;
    for (const [a, h] of [
      [150, 200],
      [800, 120],
      [40, 300],
      [5000, 50],
    ] as const) {
      // l − a·sinh(acosh(h/a + 1)) + a·acosh(h/a + 1) − d = 0 gives d for this a = H/w.
      const c = Math.acosh(h / a + 1);
      const d = l - a * Math.sinh(c) + a * c;
      const sol = solveCatenary({ horizontalSpan: d, verticalSpan: h, length: l, ea: Infinity, weight: w });
      const suspended = Math.sqrt(h * (h + 2 * a));
      expect(sol.profileType).toBe('touchdown');
      expect(sol.fairleadHorizontal / (a * w) - 1).toBeCloseTo(0, 8);
      expect(sol.fairleadVertical / (w * suspended) - 1).toBeCloseTo(0, 8);
      expect(sol.lengthOnSeabed).toBeCloseTo(l - suspended, 6);
      expect(sol.anchorHorizontal).toBeCloseTo(sol.fairleadHorizontal, 6);
      expect(sol.anchorVertical).toBe(0);
    }
  });

  it('the elastic solution tends to the inextensible one as EA → ∞ (error ∝ 1/EA)', () => {
    const base = { horizontalSpan: 780, verticalSpan: 200, length: 900, weight: 1000, seabedFriction: 0.4 };
    const rigid = solveCatenary({ ...base, ea: Infinity });
    const errors = [1e9, 1e10, 1e11, 1e12].map((ea) => Math.abs(solveCatenary({ ...base, ea }).fairleadHorizontal / rigid.fairleadHorizontal - 1));
    for (let i = 1; i < errors.length; i++) expect(errors[i]! / errors[i - 1]!).toBeCloseTo(0.1, 1);
    expect(errors[3]).toBeLessThan(1e-4);
  });

  it('a line without seabed contact satisfies the classic catenary equations', () => {
    const w = 800;
    // Vertex of z = a cosh((x − x0)/a) at x0 < 0 (before the anchor): the anchor carries an uplift.
    for (const [a, x0, xf] of [
      [300, -50, 400],
      [1000, -400, 600],
      [80, -5, 120],
    ] as const) {
      const zf = a * (Math.cosh((xf - x0) / a) - Math.cosh(-x0 / a));
      const length = a * (Math.sinh((xf - x0) / a) - Math.sinh(-x0 / a));
      const sol = solveCatenary({ horizontalSpan: xf, verticalSpan: zf, length, ea: Infinity, weight: w });
      expect(sol.profileType).toBe('suspended');
      expect(sol.fairleadHorizontal / (w * a) - 1).toBeCloseTo(0, 8);
      expect(sol.anchorHorizontal / (w * a) - 1).toBeCloseTo(0, 8);
      expect(sol.fairleadVertical / (w * a * Math.sinh((xf - x0) / a)) - 1).toBeCloseTo(0, 8);
      expect((sol.anchorVertical - w * a * Math.sinh(-x0 / a)) / sol.fairleadTension).toBeCloseTo(0, 8);
      expect(sol.lengthOnSeabed).toBe(0);
      // Every drawn point lies on the catenary through the anchor.
      for (const p of sol.points(25)) {
        expect(p.z).toBeCloseTo(a * (Math.cosh((p.x - x0) / a) - Math.cosh(-x0 / a)), 6);
      }
    }
  });

  it('a taut weightless line is a linear spring EA/L', () => {
    const ea = 2e8;
    const length = 500;
    const xf = 480;
    const zf = 180;
    const d = Math.hypot(xf, zf);
    const sol = solveCatenary({ horizontalSpan: xf, verticalSpan: zf, length, ea, weight: 0 });
    const tension = (ea * (d - length)) / length;
    expect(sol.profileType).toBe('taut');
    expect(sol.fairleadTension / tension - 1).toBeCloseTo(0, 12);
    expect(sol.fairleadHorizontal / sol.fairleadVertical).toBeCloseTo(xf / zf, 12);
    // Along the line the stiffness is EA/L, across it T/d.
    const [[hx, hz], [vx, vz]] = sol.stiffness;
    const n = [xf / d, zf / d];
    const t = [-zf / d, xf / d];
    const quad = (u: number[], v: number[]) => u[0]! * (hx * v[0]! + hz * v[1]!) + u[1]! * (vx * v[0]! + vz * v[1]!);
    expect(quad(n, n) / (ea / length) - 1).toBeCloseTo(0, 12);
    expect(quad(t, t) / (tension / d) - 1).toBeCloseTo(0, 12);
    // The catenary equations with a vanishing weight converge to the same spring.
    const light = solveCatenary({ horizontalSpan: xf, verticalSpan: zf, length, ea, weight: 1e-6 });
    expect(light.profileType).toBe('taut');
    expect(light.fairleadTension / tension - 1).toBeCloseTo(0, 6);
    expect(light.stiffness[0][0] / hx - 1).toBeCloseTo(0, 5);
    // Shorter than its length, a weightless line is slack.
    const slack = solveCatenary({ horizontalSpan: 300, verticalSpan: 100, length, ea, weight: 0 });
    expect(slack.profileType).toBe('slack');
    expect(slack.fairleadTension).toBe(0);
  });

  it('slack: zero horizontal tension, the hanging part carries its own (stretched) weight', () => {
    const w = 1500;
    const ea = 5e7;
    const zf = 100;
    const sol = solveCatenary({ horizontalSpan: 200, verticalSpan: zf, length: 400, ea, weight: w });
    // z = s + w s²/(2 EA) for the hanging unstretched length s.
    const s = (-1 + Math.sqrt(1 + (2 * w * zf) / ea)) * (ea / w);
    expect(sol.profileType).toBe('slack');
    expect(sol.fairleadHorizontal).toBe(0);
    expect(sol.fairleadVertical / (w * s) - 1).toBeCloseTo(0, 12);
    expect(sol.lengthOnSeabed).toBeCloseTo(400 - s, 9);
    expect(sol.stiffness[1][1] / (w / (1 + (w * s) / ea)) - 1).toBeCloseTo(0, 12);
    const last = sol.points(10)[9]!;
    expect(last.x).toBeCloseTo(200, 9);
    expect(last.z).toBeCloseTo(zf, 9);
  });

  it('vertical: a fully suspended line straight above its anchor stretches under its weight', () => {
    const w = 900;
    const ea = 4e7;
    const length = 150;
    const zf = 152;
    const sol = solveCatenary({ horizontalSpan: 0, verticalSpan: zf, length, ea, weight: w });
    // z = L + (V L − w L²/2)/EA.
    const v = ((zf - length) * ea) / length + (w * length) / 2;
    expect(sol.profileType).toBe('vertical');
    expect(sol.fairleadVertical / v - 1).toBeCloseTo(0, 12);
    expect(sol.anchorVertical / (v - w * length) - 1).toBeCloseTo(0, 12);
    expect(sol.fairleadHorizontal).toBe(0);
    expect(sol.stiffness[1][1]).toBeCloseTo(ea / length, 6);
    // The lateral stiffness is the limit of the Newton branch: compare with a slightly offset fairlead.
    const offset = solveCatenary({ horizontalSpan: 0.05, verticalSpan: zf, length, ea, weight: w });
    expect(offset.profileType).toBe('taut');
    expect(offset.fairleadHorizontal / 0.05 / sol.stiffness[0][0] - 1).toBeCloseTo(0, 3);
  });

  it('friction on the seabed can take the anchor tension to zero', () => {
    const base = { horizontalSpan: 800, verticalSpan: 150, length: 850, ea: 3e8, weight: 1000 };
    const none = solveCatenary(base);
    const some = solveCatenary({ ...base, seabedFriction: 0.1 });
    const much = solveCatenary({ ...base, seabedFriction: 1.5 });
    expect(none.profileType).toBe('touchdown');
    expect(none.anchorHorizontal).toBeCloseTo(none.fairleadHorizontal, 6);
    expect(some.profileType).toBe('touchdown');
    expect(some.anchorHorizontal).toBeCloseTo(some.fairleadHorizontal - 0.1 * 1000 * some.lengthOnSeabed, 6);
    expect(much.profileType).toBe('touchdown-friction');
    expect(much.anchorHorizontal).toBe(0);
    expect(much.fairleadHorizontal).toBeLessThan(1000 * 1.5 * much.lengthOnSeabed);
    // Friction holds back the stretch of the resting part, so the same span needs more fairlead tension.
    expect(much.fairleadHorizontal).toBeGreaterThan(none.fairleadHorizontal);
    // Inextensible lines do not feel friction in their shape.
    const rigid = solveCatenary({ ...base, ea: Infinity });
    const rigidFriction = solveCatenary({ ...base, ea: Infinity, seabedFriction: 1.5 });
    expect(rigidFriction.fairleadHorizontal).toBeCloseTo(rigid.fairleadHorizontal, 6);
  });

  it('a fairlead on the seabed stretches the line along it', () => {
    const sol = solveCatenary({ horizontalSpan: 101, verticalSpan: 0, length: 100, ea: 1e7, weight: 500 });
    expect(sol.profileType).toBe('seabed');
    expect(sol.fairleadHorizontal).toBeCloseTo(1e5, 6);
    const friction = solveCatenary({ horizontalSpan: 100.001, verticalSpan: 0, length: 100, ea: 1e7, weight: 500, seabedFriction: 1 });
    // x = L + H²/(2 EA cb w) when friction stops the tension before the anchor.
    expect(friction.fairleadHorizontal).toBeCloseTo(Math.sqrt(2 * 1e7 * 500 * 0.001), 6);
    expect(friction.anchorHorizontal).toBe(0);
  });
});

describe('solveCatenary: invariants over random configurations', () => {
  const inputs = randomInputs(3000, 11);

  it('covers every profile and never returns NaN; the drawn line ends at the fairlead', () => {
    const seen = new Set<string>();
    for (const input of inputs) {
      const sol = solveCatenary(input);
      seen.add(sol.profileType);
      expectProfileFromStatics(input, sol);
      const values = [sol.fairleadHorizontal, sol.fairleadVertical, sol.anchorHorizontal, sol.anchorVertical, sol.lengthOnSeabed, ...sol.stiffness.flat()];
      for (const v of values) expect(Number.isFinite(v)).toBe(true);
      const d = Math.hypot(input.horizontalSpan, input.verticalSpan);
      const pts = sol.points(30);
      expect(pts[0]!.x).toBeCloseTo(0, 9);
      expect(pts[0]!.z).toBeCloseTo(0, 9);
      expect(Math.abs(pts[29]!.x - input.horizontalSpan)).toBeLessThanOrEqual(2e-9 * d + 1e-12);
      expect(Math.abs(pts[29]!.z - input.verticalSpan)).toBeLessThanOrEqual(2e-9 * d + 1e-12);
      for (let i = 1; i < 30; i++) expect(pts[i]!.z).toBeGreaterThanOrEqual(pts[i - 1]!.z - 1e-9 * d);
    }
    expect([...seen].sort()).toEqual(['seabed', 'slack', 'suspended', 'taut', 'touchdown', 'touchdown-friction', 'vertical']);
  });

  it('force balance at both ends: ΔV = w × suspended length, ΔH = friction on the resting part', () => {
    for (const input of inputs) {
      const sol = solveCatenary(input);
      if (sol.profileType === 'slack' || sol.profileType === 'seabed' || input.weight === 0) continue;
      const suspended = input.length - sol.lengthOnSeabed;
      const scale = sol.fairleadTension + input.weight * input.length;
      expect(Math.abs(sol.fairleadVertical - sol.anchorVertical - input.weight * suspended)).toBeLessThan(1e-9 * scale);
      const friction = (input.seabedFriction ?? 0) * input.weight * sol.lengthOnSeabed;
      expect(Math.abs(sol.anchorHorizontal - Math.max(sol.fairleadHorizontal - friction, 0))).toBeLessThan(1e-9 * scale);
    }
  });

  it('the stiffness (inverse Jacobian) matches central differences of re-solved tensions', () => {
    let checked = 0;
    for (const input of inputs.slice(0, 1500)) {
      const sol = solveCatenary(input);
      if (sol.profileType === 'slack' || sol.profileType === 'seabed' || sol.profileType === 'vertical') continue;
      const d = Math.hypot(input.horizontalSpan, input.verticalSpan);
      const step = 1e-6 * d;
      if (input.horizontalSpan < 10 * step || input.verticalSpan < 10 * step) continue;
      const numeric = numericStiffness(input, step);
      const types = [-1, 1].flatMap((sx) => [solveCatenary({ ...input, horizontalSpan: input.horizontalSpan + sx * step }).profileType, solveCatenary({ ...input, verticalSpan: input.verticalSpan + sx * step }).profileType]);
      if (types.some((t) => t !== sol.profileType)) continue; // a profile boundary lies inside the stencil
      const scale = Math.max(Math.abs(sol.stiffness[0][0]), Math.abs(sol.stiffness[1][1]));
      for (let i = 0; i < 2; i++) {
        for (let j = 0; j < 2; j++) expect(Math.abs(sol.stiffness[i]![j]! - numeric[i]![j]!)).toBeLessThan(1e-3 * scale);
      }
      checked++;
    }
    expect(checked).toBeGreaterThan(300);
  });

  it('warm starts reach the same solution in fewer iterations', () => {
    const solver = new CatenarySolution();
    let warmIterations = 0;
    let coldIterations = 0;
    for (const input of inputs.slice(0, 500)) {
      const cold = solveCatenary(input);
      solver.solve(input);
      const moved = { ...input, horizontalSpan: input.horizontalSpan * 1.0001, verticalSpan: input.verticalSpan * 0.9999 };
      const reference = solveCatenary(moved);
      solver.solve(moved, true);
      coldIterations += reference.iterations;
      warmIterations += solver.iterations;
      const scale = reference.fairleadTension + input.weight * input.length;
      expect(Math.abs(solver.fairleadHorizontal - reference.fairleadHorizontal)).toBeLessThan(1e-6 * scale);
      expect(Math.abs(solver.fairleadVertical - reference.fairleadVertical)).toBeLessThan(1e-6 * scale);
      // The cold solve's profile is the one its forces imply; the in-place solver and the warm start agree with it.
      expectProfileFromStatics(input, cold);
      expectProfileFromStatics(moved, reference);
      expect(solver.profileType).toBe(reference.profileType);
      expect(Math.abs(solver.lengthOnSeabed - reference.lengthOnSeabed)).toBeLessThan(1e-6 * input.length);
      // initialGuess does the same from a previous solution object.
      const guessed = solveCatenary({ ...moved, initialGuess: cold });
      expect(Math.abs(guessed.fairleadHorizontal - reference.fairleadHorizontal)).toBeLessThan(1e-6 * scale);
    }
    expect(warmIterations).toBeLessThan(0.6 * coldIterations);
  });

  it('the bracketing fallback solves what a starved Newton cannot', () => {
    for (const input of inputs.slice(0, 300)) {
      const reference = solveCatenary(input);
      if (reference.iterations < 3) continue;
      const starved = solveCatenary({ ...input, maxIterations: 2, initialGuess: { fairleadHorizontal: 1e-6, fairleadVertical: 1e15 } });
      const scale = reference.fairleadTension + input.weight * input.length;
      expect(Math.abs(starved.fairleadHorizontal - reference.fairleadHorizontal)).toBeLessThan(1e-7 * scale);
      expect(Math.abs(starved.fairleadVertical - reference.fairleadVertical)).toBeLessThan(1e-7 * scale);
      expect(starved.profileType).toBe(reference.profileType);
    }
  });

  it('points() reuses its buffer; pointsInto() fills an interleaved typed array', () => {
    const sol = solveCatenary({ horizontalSpan: 720, verticalSpan: 150, length: 850, ea: 3e8, weight: 1000 });
    expect(sol.profileType).toBe('touchdown');
    const first = sol.points(12);
    const second = sol.points(12);
    expect(second).toBe(first);
    const buffer = new Float64Array(24);
    expect(sol.pointsInto(12, buffer)).toBe(buffer);
    expect(buffer[22]).toBeCloseTo(first[11]!.x, 12);
    expect(buffer[23]).toBeCloseTo(first[11]!.z, 12);
    // The touchdown point is at lengthOnSeabed (stretched), and the resting part stays at z = 0.
    for (const p of first) if (p.x < sol.lengthOnSeabed) expect(p.z).toBe(0);
  });
});

describe('solveCatenary: errors', () => {
  it('an inextensible line that cannot reach says so with the numbers', () => {
    const input = { horizontalSpan: Math.sqrt(812 * 812 - 100 * 100), verticalSpan: 100, length: 805, ea: Infinity, weight: 1000 };
    expect(() => solveCatenary(input)).toThrow(expect.objectContaining({ name: 'MooringError', code: 'mooring.impossible', field: 'length' }));
    expect(() => solveCatenary(input)).toThrow(
      'anchor–fairlead distance 812 m exceeds the stretched line length 805 m under any tension (inextensible line, ea = Infinity); lengthen the line, move the anchor closer or give a finite ea.',
    );
  });

  it('rejects invalid inputs with the field and the fix', () => {
    const ok = { horizontalSpan: 500, verticalSpan: 100, length: 600, ea: 1e9, weight: 1000 };
    const cases: [Partial<CatenaryInput>, string, string, string?][] = [
      [{ length: -3 }, 'length', 'catenary length must be a finite number > 0 (unstretched line length in m), got -3 m.'],
      [{ horizontalSpan: Number.NaN }, 'horizontalSpan', 'catenary horizontalSpan must be a finite number ≥ 0 (horizontal anchor–fairlead distance in m), got NaN m.'],
      [{ ea: 0 }, 'ea', 'catenary ea must be a number > 0 (axial stiffness in N; Infinity for an inextensible line), got 0 N.'],
      [{ weight: -10 }, 'weight', 'catenary weight must be a finite number ≥ 0 (weight in water per metre in N/m; buoyant lines are not supported), got -10 N/m.'],
      [{ seabedFriction: -1 }, 'seabedFriction', 'catenary seabedFriction must be a finite number ≥ 0 (Coulomb friction coefficient), got -1.'],
      [{ verticalSpan: -3 }, 'verticalSpan', 'catenary verticalSpan is -3 m: the fairlead is below the anchor, but the anchor is on the seabed; give the fairlead height above the anchor (≥ 0).', 'mooring.impossible'],
    ];
    for (const [change, field, message, code = 'mooring.invalid-input'] of cases) {
      let caught: unknown;
      try {
        solveCatenary({ ...ok, ...change });
      } catch (error) {
        caught = error;
      }
      expect(caught).toBeInstanceOf(MooringError);
      expect(caught).toBeInstanceOf(VesselHydroError);
      expect((caught as MooringError).code).toBe(code);
      expect((caught as MooringError).field).toBe(field);
      expect((caught as MooringError).message).toBe(message);
    }
    // Non-finite values of every input (the solver checks them inline before its per-field messages).
    const nonFinite: [Partial<CatenaryInput>, string][] = [
      [{ length: Infinity }, 'length'], [{ length: Number.NaN }, 'length'],
      [{ horizontalSpan: Infinity }, 'horizontalSpan'], [{ ea: Number.NaN }, 'ea'],
      [{ weight: Infinity }, 'weight'], [{ weight: Number.NaN }, 'weight'],
      [{ seabedFriction: Infinity }, 'seabedFriction'], [{ seabedFriction: Number.NaN }, 'seabedFriction'],
      [{ verticalSpan: Infinity }, 'verticalSpan'], [{ verticalSpan: Number.NaN }, 'verticalSpan'], [{ verticalSpan: -Infinity }, 'verticalSpan'],
    ];
    for (const [change, field] of nonFinite) {
      let caught: unknown;
      try {
        solveCatenary({ ...ok, ...change });
      } catch (error) {
        caught = error;
      }
      expect(caught, JSON.stringify(change)).toBeInstanceOf(MooringError);
      expect((caught as MooringError).code).toBe('mooring.invalid-input');
      expect((caught as MooringError).field).toBe(field);
    }
    // At the round-off band below the seabed the fairlead counts as on it.
    expect(solveCatenary({ ...ok, verticalSpan: -1e-10 * ok.length }).verticalSpan).toBe(0);
  });
});
