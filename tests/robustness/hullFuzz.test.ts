/**
 * Random offsets tables of the shapes real Vessel.js files use — nulls below, above and between numbers (bulbs,
 * transoms, rising keels), repeated waterlines and stations (steps), waterlines above the deck — through Hull and
 * hullHydrostatics. Checked against calculus identities that do not use the code's own formulas:
 * dV/dT = A_wp(T), d(V·KB)/dT = T·A_wp(T), d(V·LCB)/dT = A_wp(T)·LCF(T) (central differences), V non-decreasing in T,
 * every number finite, and draftAtMass ∘ displacement = identity. Then the same tables, and mutated ones, through
 * meshFromHull: each outcome a valid, finite, symmetric mesh whose volume is the table's (upright) or lies between
 * the upright volumes at the lowest and highest waterline heights (trimmed), or a VesselHydroError with a code.
 */
import { describe, expect, it } from 'vitest';
import { Hull } from '../../src/ship/Hull.js';
import type { HullSpec } from '../../src/ship/spec.js';
import { draftAtMass, hullHydrostatics, submergedVolume } from '../../src/ship/hydrostatics.js';
import { meshFromHull, type MeshFromHullOptions } from '../../src/hydro/mesh/fromHull.js';
import { meshHydrostatics } from '../../src/hydro/mesh/hydrostatics.js';
import { meshSymmetry } from '../../src/hydro/mesh/transform.js';
import { validatePanelMesh } from '../../src/hydro/mesh/validate.js';
import { VesselHydroError } from '../../src/errors.js';

function rng(seed: number): () => number {
  let s = seed >>> 0;
  return () => {
    s = (s + 0x6d2b79f5) >>> 0;
    let t = s;
    t = Math.imul(t ^ (t >>> 15), t | 1);
    t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
}

function increasingWithSteps(random: () => number, count: number, top: number): number[] {
  const out = [0];
  while (out.length < count) {
    const last = out[out.length - 1]!;
    const repeat = out.length >= 2 && out[out.length - 2] !== last && random() < 0.15;
    out.push(repeat ? last : last + (top / count) * (0.2 + 1.6 * random()));
  }
  return out.map((v) => v * (top / out[out.length - 1]!));
}

function randomHull(random: () => number): Hull {
  return new Hull(randomHullSpec(random));
}

function randomHullSpec(random: () => number): HullSpec {
  const nWl = 3 + Math.floor(random() * 8);
  const nSt = 3 + Math.floor(random() * 12);
  const waterlines = increasingWithSteps(random, nWl, random() < 0.3 ? 1.2 : 1);
  const stations = increasingWithSteps(random, nSt, 1);
  const table: (number | null)[][] = [];
  for (let i = 0; i < nWl; i++) {
    const row: (number | null)[] = [];
    for (let j = 0; j < nSt; j++) {
      const u = random();
      row.push(u < 0.12 ? null : Math.min(1, (0.2 + 0.8 * (i / (nWl - 1))) * (0.3 + 0.7 * random())));
    }
    table.push(row);
  }
  table[nWl - 1]![Math.floor(nSt / 2)] = 0.9; // at least one number
  return { attributes: { LOA: 20 + 200 * random(), BOA: 4 + 40 * random(), Depth: 2 + 20 * random(), APP: 0 }, halfBreadths: { waterlines, stations, table } };
}

describe('Hull hydrostatics on random real-shaped offsets tables', () => {
  it('300 hulls × 5 drafts satisfy dV/dT = Awp, d(V·KB)/dT = T·Awp, d(V·LCB)/dT = Awp·LCF; draftAtMass inverts the displacement', () => {
    const random = rng(7);
    let checked = 0;
    for (let k = 0; k < 300; k++) {
      const hull = randomHull(random);
      const bottom = hull.bottomZ;
      const top = hull.topZ;
      let previousVolume = 0;
      for (let d = 1; d <= 5; d++) {
        const draft = bottom + ((top - bottom) * d) / 5.5;
        const h = hullHydrostatics(hull, draft);
        for (const value of Object.values(h)) if (typeof value === 'number' && h.volume > 0 && h.waterplaneArea > 0) expect(Number.isFinite(value)).toBe(true);
        expect(h.volume).toBeGreaterThanOrEqual(previousVolume);
        previousVolume = h.volume;
        if (!(h.volume > 1e-9 * hull.loa * hull.boa * hull.depth) || !(h.waterplaneArea > 0)) continue;
        const step = 1e-5 * hull.depth;
        const lo = hullHydrostatics(hull, draft - step);
        const hi = hullHydrostatics(hull, draft + step);
        const scaleV = h.waterplaneArea;
        expect(Math.abs((hi.volume - lo.volume) / (2 * step) - h.waterplaneArea) / scaleV).toBeLessThan(1e-3);
        expect(Math.abs((hi.volume * hi.kb - lo.volume * lo.kb) / (2 * step) - draft * h.waterplaneArea) / (draft * scaleV)).toBeLessThan(1e-3);
        expect(Math.abs((hi.volume * hi.lcb - lo.volume * lo.lcb) / (2 * step) - h.waterplaneArea * h.lcf) / (hull.loa * scaleV)).toBeLessThan(1e-3);
        if (draft <= hull.depth) expect(draftAtMass(hull, h.displacement)).toBeCloseTo(draft, 6);
        checked++;
      }
    }
    expect(checked).toBeGreaterThan(800);
  });
});

/** Mesh of `hull` with `options`, checked: 'mesh' for a sane mesh, the error code otherwise. */
function meshOutcome(hull: Hull, options: MeshFromHullOptions): string {
  let mesh;
  try {
    mesh = meshFromHull(hull, options);
  } catch (error) {
    expect(error).toBeInstanceOf(VesselHydroError);
    expect((error as VesselHydroError).code).toMatch(/^(mesh|spec)\.[a-z-]+$/);
    return (error as VesselHydroError).code;
  }
  validatePanelMesh(mesh);
  for (const value of mesh.vertices) expect(Number.isFinite(value)).toBe(true);
  for (let k = 0; k < mesh.vertexCount; k++) expect(mesh.vertices[3 * k + 2]!).toBeLessThanOrEqual(0);
  expect(meshSymmetry(mesh).y).toBe(true);
  const h = meshHydrostatics(mesh);
  const draft = options.draft!;
  const trim = options.trim ?? 0;
  if (trim === 0) {
    expect(Math.abs(h.volume / submergedVolume(hull, draft) - 1)).toBeLessThan(1e-9); // the table's own volume (issue: within 0.5 %)
    if (!hull.waterlineZ.includes(draft)) expect(Math.abs(h.waterplaneArea / hull.waterplane(draft).area - 1)).toBeLessThan(1e-9);
  } else {
    const origin = options.originX ?? hull.loa / 2;
    const ends = [hull.stationX[0]!, hull.stationX[hull.stationCount - 1]!].map((x) => draft + (x - origin) * Math.tan(trim));
    const scale = Math.cos(trim); // heights measured normal to the inclined waterplane
    expect(h.volume).toBeGreaterThanOrEqual(submergedVolume(hull, Math.min(...ends)) * (1 - 1e-9) * Math.min(1, scale));
    expect(h.volume).toBeLessThanOrEqual(submergedVolume(hull, Math.max(...ends)) * (1 + 1e-9) / Math.min(1, scale));
  }
  return 'mesh';
}

describe('meshFromHull on random and mutated offsets tables', () => {
  it('150 random real-shaped tables (nulls, steps, waterlines above the deck) × drafts, trims and lids: a sane mesh or a coded error', () => {
    const random = rng(24);
    const outcomes = new Map<string, number>();
    for (let k = 0; k < 150; k++) {
      const hull = randomHull(random);
      const bottom = hull.bottomZ;
      const top = hull.topZ;
      // A draft inside an interval, or on a table waterline (a repeated one too).
      const onWaterline = random() < 0.25 && hull.waterlineCount > 2;
      const draft = onWaterline ? hull.waterlineZ[1 + Math.floor(random() * (hull.waterlineCount - 1))]! : bottom + (top - bottom) * (0.1 + 0.8 * random());
      const panelSize = Math.max(hull.loa, hull.boa, hull.depth) / (4 + 8 * random());
      const trim = random() < 0.3 ? (random() - 0.5) * 0.04 : 0;
      const outcome = meshOutcome(hull, { draft, panelSize, trim, lid: random() < 0.3 });
      outcomes.set(outcome, (outcomes.get(outcome) ?? 0) + 1);
    }
    // Most tables mesh; the rest are refused with a code (a draft on the keel, a trim out of the table …).
    expect(outcomes.get('mesh')!).toBeGreaterThan(120);
  });

  it('200 mutations of tables and options (NaN, ±Infinity, 0, negative, 1e300, tiny panels, absurd lengths): a sane mesh or a coded error, quickly', () => {
    const random = rng(2024);
    const bad = [Number.NaN, Infinity, -Infinity, 0, -1, 1e300, 1e-300, 1e7];
    const pick = <T>(list: readonly T[]): T => list[Math.floor(random() * list.length)]!;
    const t0 = performance.now();
    const outcomes = new Map<string, number>();
    for (let k = 0; k < 200; k++) {
      const spec = randomHullSpec(random);
      const options: MeshFromHullOptions = { draft: 0, panelSize: Math.max(spec.attributes.LOA, spec.attributes.BOA, spec.attributes.Depth) / 8 };
      let draftFraction = 0.2 + 0.6 * random();
      switch (Math.floor(random() * 8)) {
        case 0: (spec.attributes as unknown as Record<string, number>)[pick(['LOA', 'BOA', 'Depth'])] = pick(bad); break;
        case 1: options.panelSize = pick([...bad, 1e-6, 1e-3]); break;
        case 2: draftFraction = pick([Number.NaN, -0.5, 0, 1, 1.5, 1e-12, 1 - 1e-12]); break;
        case 3: options.trim = pick([Number.NaN, 0.3, -0.3, 1e-9, Math.PI / 4, 0.05]); break;
        case 4: options.maxPanels = pick([Number.NaN, 0, 1, 10, Infinity]); break;
        case 5: options.originX = pick([...bad, -spec.attributes.LOA]); break;
        case 6: { // every breadth zero, or a whole row or station column zero
          const table = spec.halfBreadths.table;
          const which = Math.floor(random() * 3);
          for (let i = 0; i < table.length; i++) for (let j = 0; j < table[i]!.length; j++) if (which === 0 || (which === 1 && i === 0) || (which === 2 && j === 0)) table[i]![j] = 0;
          break;
        }
        default: { // a station or waterline moved onto its neighbour (a step), or a breadth made absurd
          const axis = random() < 0.5 ? spec.halfBreadths.stations : spec.halfBreadths.waterlines;
          const i = 1 + Math.floor(random() * (axis.length - 1));
          if (random() < 0.5) axis[i] = axis[i - 1]!;
          else spec.halfBreadths.table[Math.floor(random() * spec.halfBreadths.table.length)]![0] = pick([...bad, 1e-12]);
        }
      }
      let hull: Hull;
      try {
        hull = new Hull(spec);
      } catch (error) {
        expect(error).toBeInstanceOf(VesselHydroError);
        outcomes.set('spec', (outcomes.get('spec') ?? 0) + 1);
        continue;
      }
      options.draft = hull.bottomZ + draftFraction * (hull.topZ - hull.bottomZ);
      const outcome = meshOutcome(hull, options);
      outcomes.set(outcome, (outcomes.get(outcome) ?? 0) + 1);
    }
    expect(performance.now() - t0).toBeLessThan(30_000);
    expect(outcomes.get('mesh')!).toBeGreaterThan(40);
    expect(outcomes.get('mesh.too-many-panels')!).toBeGreaterThan(5);
    expect(outcomes.get('mesh.invalid-option')!).toBeGreaterThan(5);
  });
});
