import { describe, it, expect } from 'vitest';
import { readFileSync } from 'node:fs';
import type { BufferGeometry } from 'three';
import { HullGeometry, waterlineLoop, type HullShape } from '../../src/three/hull.js';

/** Signed volume [m³] of a triangle mesh (divergence theorem) about origin `o`; independent of `o` iff closed. */
function meshVolume(g: BufferGeometry, o: [number, number, number] = [0, 0, 0], group?: number): number {
  const p = g.getAttribute('position');
  const idx = g.getIndex()!;
  let start = 0, count = idx.count;
  if (group !== undefined) ({ start, count } = g.groups[group]!);
  let v = 0;
  for (let t = start; t < start + count; t += 3) {
    const a = idx.getX(t), b = idx.getX(t + 1), c = idx.getX(t + 2);
    const ax = p.getX(a) - o[0], ay = p.getY(a) - o[1], az = p.getZ(a) - o[2];
    const bx = p.getX(b) - o[0], by = p.getY(b) - o[1], bz = p.getZ(b) - o[2];
    const cx = p.getX(c) - o[0], cy = p.getY(c) - o[1], cz = p.getZ(c) - o[2];
    v += (ax * (by * cz - bz * cy) - ay * (bx * cz - bz * cx) + az * (bx * cy - by * cx)) / 6;
  }
  return v;
}

/** Wigley hull y = B/2 (1 − (2x/L − 1)²)(1 − (1 − z/T)²) sampled on a table; analytic volume (2/3)(2/3) L B T. */
function wigley(L: number, B: number, T: number, nSt: number, nWl: number): HullShape {
  const stations = Array.from({ length: nSt }, (_, j) => j / (nSt - 1));
  const waterlines = Array.from({ length: nWl }, (_, i) => i / (nWl - 1));
  const table = waterlines.map((w) => stations.map((s) => (1 - (2 * s - 1) ** 2) * (1 - (1 - w) ** 2)));
  return { attributes: { LOA: L, BOA: B, Depth: T }, halfBreadths: { waterlines, stations, table } };
}

describe('HullGeometry', () => {
  it('a box table gives the exact box volume, closed (volume independent of the origin)', () => {
    const box: HullShape = {
      attributes: { LOA: 40, BOA: 12, Depth: 5 },
      halfBreadths: { waterlines: [0, 0.5, 1], stations: [0, 0.5, 1], table: [[1, 1, 1], [1, 1, 1], [1, 1, 1]] },
    };
    const g = new HullGeometry(box, { draft: 2 });
    expect(meshVolume(g)).toBeCloseTo(40 * 12 * 5, 6);
    expect(meshVolume(g, [100, -50, 30])).toBeCloseTo(40 * 12 * 5, 6);
    g.computeBoundingBox();
    expect(g.boundingBox!.min.toArray()).toEqual([0, -6, 0]);
    expect(g.boundingBox!.max.toArray()).toEqual([40, 6, 5]);
  });

  it('the underwater group closed at the waterplane has the displaced volume of a box', () => {
    const box: HullShape = {
      attributes: { LOA: 40, BOA: 12, Depth: 5 },
      halfBreadths: { waterlines: [0, 1], stations: [0, 1], table: [[1, 1], [1, 1]] },
    };
    const g = new HullGeometry(box, { draft: 2 });
    // Group 0 is open at the waterline; with the origin on the waterplane the lid adds no volume.
    expect(meshVolume(g, [0, 0, 2], 0)).toBeCloseTo(40 * 12 * 2, 6);
  });

  it('a sampled Wigley hull converges to its analytic volume', () => {
    const L = 100, B = 10, T = 6.25;
    const exact = (4 / 9) * L * B * T;
    const coarse = Math.abs(meshVolume(new HullGeometry(wigley(L, B, T, 11, 6))) / exact - 1);
    const fine = Math.abs(meshVolume(new HullGeometry(wigley(L, B, T, 41, 21))) / exact - 1);
    expect(coarse).toBeLessThan(0.05);
    expect(fine).toBeLessThan(0.004);
    expect(fine).toBeLessThan(coarse / 8); // second-order convergence of the linear loft
    // Moving the hull (origin shift) keeps the volume: the mesh is closed.
    const g = new HullGeometry(wigley(L, B, T, 21, 11), { draft: 3 });
    expect(meshVolume(g, [-30, 7, 2])).toBeCloseTo(meshVolume(g), 6);
  });

  it('a row of vertices lies exactly on the draft, and the waterline loop follows the table', () => {
    const hull = wigley(80, 12, 8, 21, 5);
    const draft = 5; // between waterlines 0.5 and 0.75 of Depth
    const g = new HullGeometry(hull, { draft });
    const p = g.getAttribute('position');
    let onDraft = 0;
    for (let i = 0; i < p.count; i++) if (Math.abs(p.getZ(i) - draft) < 1e-5) onDraft++;
    expect(onDraft).toBeGreaterThanOrEqual(2 * 21);
    const loop = waterlineLoop(hull, draft);
    expect(loop.length).toBe(3 * 2 * 21);
    // Midship half-breadth at z = 5: linear between table waterlines z = 4 and 6.
    const yAt = (w: number): number => 6 * (1 - (1 - w) ** 2);
    const expected = yAt(0.5) + (yAt(0.75) - yAt(0.5)) * 0.5;
    expect(loop[3 * 10 + 1]).toBeCloseTo(expected, 12);
    expect(loop[3 * 10]).toBeCloseTo(40, 12);
  });

  it('a repeated waterline is a step: a box narrower below half depth has 3/4 of the box volume', () => {
    const L = 30, B = 10, D = 6;
    const stepped: HullShape = {
      attributes: { LOA: L, BOA: B, Depth: D },
      halfBreadths: { waterlines: [0, 0.5, 0.5, 1], stations: [0, 0.5, 1], table: [[0.5, 0.5, 0.5], [0.5, 0.5, 0.5], [1, 1, 1], [1, 1, 1]] },
    };
    for (const draft of [undefined, 2, 3, 4.5]) {
      const g = new HullGeometry(stepped, draft === undefined ? {} : { draft });
      expect(meshVolume(g)).toBeCloseTo(0.75 * L * B * D, 6);
      expect(meshVolume(g, [5, -2, 9])).toBeCloseTo(0.75 * L * B * D, 6);
      if (draft !== undefined) {
        const below = draft <= 3 ? L * (B / 2) * draft : L * (B / 2) * 3 + L * B * (draft - 3);
        expect(meshVolume(g, [0, 0, draft], 0)).toBeCloseTo(below, 6);
      }
    }
  });

  it('a repeated station is a step (a transom face), and [0, 0, 1] waterlines as in Vessel.js barges load', () => {
    const L = 20, B = 8, D = 4;
    const transom: HullShape = {
      attributes: { LOA: L, BOA: B, Depth: D },
      halfBreadths: { waterlines: [0, 0, 1], stations: [0, 0, 1], table: [[0, 0.9, 0.9], [0, 1, 1], [0, 1, 1]] },
    };
    const g = new HullGeometry(transom, { draft: 1.5 });
    expect(meshVolume(g)).toBeCloseTo(L * B * D, 6);
    expect(meshVolume(g, [-3, 4, 1])).toBeCloseTo(L * B * D, 6);
    expect(meshVolume(g, [0, 0, 1.5], 0)).toBeCloseTo(L * B * 1.5, 6);
    expect(() => new HullGeometry({ ...transom, halfBreadths: { ...transom.halfBreadths, stations: [0, 0.5, 0.4] } }))
      .toThrow('HullGeometry: structure.hull.halfBreadths.stations[2] must not be aft of the previous station (sort them ascending; a repeated value is a step)');
  });

  it('says which table entry is wrong', () => {
    const bad: HullShape = {
      attributes: { LOA: 10, BOA: 4, Depth: 2 },
      halfBreadths: { waterlines: [0, 1], stations: [0, 1], table: [[1, 1], [1, -0.5]] },
    };
    expect(() => new HullGeometry(bad)).toThrow('HullGeometry: structure.hull.halfBreadths.table[1][1] must be a half-breadth fraction ≥ 0 or null, got -0.5');
    const short: HullShape = { ...bad, halfBreadths: { ...bad.halfBreadths, table: [[1, 1]] } };
    expect(() => new HullGeometry(short)).toThrow('has 1 rows but there are 2 waterlines');
  });

  const px121 = new URL('../fixtures/vesseljs/PX121.json', import.meta.url);
  it('meshes the real PX121 table with nulls (closed, full extent)', () => {
    const spec = JSON.parse(readFileSync(px121, 'utf8')) as { structure: { hull: HullShape } };
    const hull = spec.structure.hull;
    const g = new HullGeometry(hull, { draft: 6.5 });
    const v = meshVolume(g);
    expect(v).toBeGreaterThan(0);
    expect(meshVolume(g, [40, 3, -7])).toBeCloseTo(v, 3);
    g.computeBoundingBox();
    const { LOA, BOA, Depth } = hull.attributes;
    expect(g.boundingBox!.max.x).toBeCloseTo(LOA, 4);
    expect(g.boundingBox!.max.y).toBeCloseTo(BOA / 2, 4); // midship table entry 1 at waterline 1.4
    expect(g.boundingBox!.max.z).toBeCloseTo(1.8 * Depth, 4);
    // Underwater volume against an independent integration of the table itself: trapezoidal sectional
    // areas (2∫y dz up to the draft) integrated by the trapezoidal rule along x.
    const { waterlines, stations, table } = hull.halfBreadths;
    const draft = 6.5;
    const area = stations.map((_, j) => {
      let a = 0;
      for (let i = 0; i + 1 < waterlines.length; i++) {
        const y0 = table[i]![j], y1 = table[i + 1]![j];
        if (y0 === null || y1 === null || y0 === undefined || y1 === undefined) continue;
        const z0 = waterlines[i]! * Depth, z1 = Math.min(waterlines[i + 1]! * Depth, draft);
        if (z1 <= z0) continue;
        const y1c = y0 + ((y1 - y0) * (z1 - z0)) / (waterlines[i + 1]! * Depth - z0);
        a += (z1 - z0) * (y0 + y1c) * (BOA / 2);
      }
      return a;
    });
    let tableVolume = 0;
    for (let j = 0; j + 1 < stations.length; j++) tableVolume += ((stations[j + 1]! - stations[j]!) * LOA * (area[j]! + area[j + 1]!)) / 2;
    const under = meshVolume(g, [0, 0, draft], 0);
    expect(Math.abs(under / tableVolume - 1)).toBeLessThan(0.02);
    for (let i = 0; i < g.getAttribute('normal').count; i++) expect(Number.isNaN(g.getAttribute('normal').getX(i))).toBe(false);
  });
});
