import { describe, it, expect } from 'vitest';
import { readFileSync } from 'node:fs';
import { Color, Matrix4, Mesh, Vector3, type BufferGeometry } from 'three';
import { OceanSurface, SeabedObject } from '../../src/three/ocean.js';
import { CatenaryLineObject, HawserObject, tensionColor, MarkerObject } from '../../src/three/lines.js';
import { SceneSync } from '../../src/three/sync.js';
import { BoxObject, derivedBoxes, derivedBoxesGeometry, ShipObject, type DerivedObjectsSpec } from '../../src/three/objects.js';
import type { HullShape } from '../../src/three/hull.js';

/** Rz(ψ)·Ry(θ)·Rx(φ) applied to v, written out independently of three.js. */
function rotateZYX(roll: number, pitch: number, yaw: number, v: [number, number, number]): [number, number, number] {
  const [x, y, z] = v;
  const y1 = Math.cos(roll) * y - Math.sin(roll) * z, z1 = Math.sin(roll) * y + Math.cos(roll) * z; // Rx
  const x2 = Math.cos(pitch) * x + Math.sin(pitch) * z1, z2 = -Math.sin(pitch) * x + Math.cos(pitch) * z1; // Ry
  return [Math.cos(yaw) * x2 - Math.sin(yaw) * y1, Math.sin(yaw) * x2 + Math.cos(yaw) * y1, z2]; // Rz
}

describe('OceanSurface', () => {
  it('draws the given elevation function at every vertex and time', () => {
    const zeta = (x: number, y: number, t: number): number => 1.5 * Math.cos(0.8 * t - 0.05 * (x * Math.cos(0.3) + y * Math.sin(0.3)));
    const ocean = new OceanSurface(zeta, { size: 200, segments: 40, centerX: 10, centerY: -20 });
    const before = ocean.geometry.getAttribute('position').array;
    ocean.update(3.7);
    const p = ocean.geometry.getAttribute('position');
    expect(p.array).toBe(before); // rewritten in place
    let worst = 0;
    for (let i = 0; i < p.count; i++) worst = Math.max(worst, Math.abs(p.getZ(i) - zeta(p.getX(i), p.getY(i), 3.7)));
    expect(worst).toBeLessThan(1e-6); // float32 storage
    expect(p.getX(0)).toBeCloseTo(-90, 4);
    expect(p.getY(0)).toBeCloseTo(80, 4);
  });

  it('normals are exact for a tilted plane and second-order for a wave', () => {
    const plane = new OceanSurface((x, y) => 0.1 * x - 0.2 * y, { size: 50, segments: 10 });
    plane.update(0);
    const n = plane.geometry.getAttribute('normal');
    const len = Math.hypot(0.1, 0.2, 1);
    for (let i = 0; i < n.count; i++) {
      expect(n.getX(i)).toBeCloseTo(-0.1 / len, 6);
      expect(n.getY(i)).toBeCloseTo(0.2 / len, 6);
      expect(n.getZ(i)).toBeCloseTo(1 / len, 6);
    }
    const k = 2 * Math.PI / 60;
    const wave = new OceanSurface((x) => 1 * Math.sin(k * x), { size: 120, segments: 120 });
    wave.update(0);
    const w = wave.geometry.getAttribute('normal');
    const p = wave.geometry.getAttribute('position');
    let worst = 0;
    for (let i = 0; i < w.count; i++) {
      const col = i % 121;
      if (col === 0 || col === 120) continue; // one-sided at the border
      const s = k * Math.cos(k * p.getX(i));
      worst = Math.max(worst, Math.abs(w.getX(i) + s / Math.hypot(s, 1)));
    }
    expect(worst).toBeLessThan(2e-3);
  });

  it('seabed lies at z = −depth and rejects a non-positive depth', () => {
    const bed = new SeabedObject(45, { gridSpacing: 0 });
    expect(bed.children[0]!.position.z).toBe(-45);
    expect(() => new SeabedObject(0)).toThrow('SeabedObject: depth must be a finite positive depth [m], got 0');
  });
});

describe('lines', () => {
  it('places a catenary profile in the anchor–fairlead vertical plane, in place', () => {
    const line = new CatenaryLineObject(8);
    const anchor = [100, 50, -60];
    const fairlead = [100 - 30, 50 + 40, -5]; // horizontal span 50 m
    const profile = Array.from({ length: 6 }, (_, i) => ({ x: i * 10, z: (55 * (i * 10) ** 2) / 2500 }));
    line.setShape(anchor, fairlead, profile);
    expect(line.pointCount).toBe(6);
    // The drawn attribute itself holds the new vertices (not a copy).
    const drawn = line.geometry.getAttribute('position');
    expect(drawn.getX(5)).toBeCloseTo(fairlead[0]!, 4);
    expect(drawn.getZ(5)).toBeCloseTo(fairlead[2]!, 4);
    const last = line.vertex(5);
    expect(last[0]).toBeCloseTo(fairlead[0]!, 4);
    expect(last[1]).toBeCloseTo(fairlead[1]!, 4);
    expect(last[2]).toBeCloseTo(fairlead[2]!, 4);
    const v2 = line.vertex(2);
    expect(Math.hypot(v2[0]! - anchor[0]!, v2[1]! - anchor[1]!)).toBeCloseTo(20, 4);
    line.setPoints([1, 2, 3, 4, 5, 6, 7, 8, 9]);
    expect(line.pointCount).toBe(3);
    expect(line.vertex(2)).toEqual([7, 8, 9]);
    line.setBroken(true);
    expect(line.visible).toBe(false);
    expect(() => new CatenaryLineObject(1)).toThrow('maxPoints must be an integer ≥ 2, got 1');
  });

  it('colours by tension ratio: green at 0, yellow at 0.5, red at and beyond 1', () => {
    const c = new Color();
    tensionColor(0, c);
    expect(c.g).toBeGreaterThan(c.r);
    tensionColor(0.5, c);
    expect(c.r).toBeCloseTo(1, 6);
    expect(c.g).toBeCloseTo(0.8, 6);
    tensionColor(2, c);
    expect([c.r, c.g, c.b]).toEqual([1, 0, 0]);
    tensionColor(NaN, c);
    expect([c.r, c.g, c.b]).toEqual([1, 0, 0]);
  });
});

describe('SceneSync', () => {
  it('owns the z-up → y-up transform: physics (x, y, z) appears at three.js (x, z, −y)', () => {
    const sync = new SceneSync();
    const v = sync.toView(1, 2, 3, new Vector3());
    expect(v.x).toBeCloseTo(1, 12);
    expect(v.y).toBeCloseTo(3, 12);
    expect(v.z).toBeCloseTo(-2, 12);
    const back = sync.fromView(v, new Vector3());
    expect(back.toArray().map((a) => Number(a.toFixed(12)))).toEqual([1, 2, 3]);
  });

  it('moves each body so body points follow x_earth = r + Rz·Ry·Rx · x_body', () => {
    const sync = new SceneSync();
    const a = sync.addBody(new BoxObject({ length: 20, breadth: 8, height: 4, draft: 2 }));
    const b = sync.addBody(new BoxObject({ length: 10, breadth: 4, height: 3, draft: 1 }));
    const poses = [5, -3, 0.4, 0.05, -0.03, 0.8, -40, 12, -0.2, -0.1, 0.02, 2.5];
    sync.update({ time: 0, poses });
    sync.root.updateMatrixWorld(true);
    const toPhysics = new Matrix4().copy(sync.root.matrixWorld).invert();
    for (const [i, local] of [[a, [10, 4, 2]], [b, [-5, 2, -1]]] as const) {
      const o = 6 * i;
      const w = new Vector3(...local).applyMatrix4(sync.body(i).matrixWorld).applyMatrix4(toPhysics);
      const r = rotateZYX(poses[o + 3]!, poses[o + 4]!, poses[o + 5]!, [...local]);
      expect(w.x).toBeCloseTo(poses[o]! + r[0], 10);
      expect(w.y).toBeCloseTo(poses[o + 1]! + r[1], 10);
      expect(w.z).toBeCloseTo(poses[o + 2]! + r[2], 10);
    }
    expect(() => sync.body(2)).toThrow('SceneSync: no body 2; 2 bodies were added');
  });

  it('updates ocean, lines and hawsers from the state and hides broken ones', () => {
    const sync = new SceneSync();
    const ocean = new OceanSurface((x, _y, t) => Math.sin(x + t), { size: 10, segments: 2 });
    sync.setOcean(ocean);
    const line = new CatenaryLineObject(4);
    const hawser = new HawserObject();
    sync.addLine(line);
    sync.addHawser(hawser);
    sync.addStatic(new MarkerObject([0, 0, -30]));
    const profile = [{ x: 0, z: 0 }, { x: 5, z: 1 }, { x: 10, z: 20 }];
    sync.update({
      time: 1, poses: [],
      lines: [{ anchor: [0, 0, -30], fairlead: [10, 0, -10], profile, tensionRatio: 0.2 }],
      hawsers: [{ a: [0, 0, 0], b: [0, 5, 1], tensionRatio: 1.5 }],
    });
    expect(ocean.heightAt(0, 0)).toBeCloseTo(Math.sin(-5 + 1), 6);
    expect(line.vertex(2)).toEqual([10, 0, -10]);
    expect(line.geometry.getAttribute('position').getX(2)).toBe(10);
    expect(hawser.geometry.getAttribute('position').getY(1)).toBe(5);
    expect(hawser.material.color.r).toBe(1);
    sync.update({ time: 2, poses: [], lines: [{ anchor: [0, 0, -30], fairlead: [10, 0, -10], profile, tensionRatio: 1.2, broken: true }] });
    expect(line.visible).toBe(false);
  });
});

/** Signed volume of one geometry group about the origin (divergence theorem). */
function groupVolume(g: BufferGeometry, group: number, offset: Vector3): number {
  const p = g.getAttribute('position');
  const idx = g.getIndex()!;
  const { start, count } = g.groups[group]!;
  let v = 0;
  const A = new Vector3(), B = new Vector3(), C = new Vector3();
  for (let t = start; t < start + count; t += 3) {
    A.fromBufferAttribute(p, idx.getX(t)).add(offset);
    B.fromBufferAttribute(p, idx.getX(t + 1)).add(offset);
    C.fromBufferAttribute(p, idx.getX(t + 2)).add(offset);
    v += A.dot(B.clone().cross(C)) / 6;
  }
  return v;
}

describe('ship and box objects', () => {
  it('a box body has its waterplane at body z = 0 and the displaced volume L·B·T below it', () => {
    const box = new BoxObject({ length: 30, breadth: 10, height: 5, draft: 1.5 });
    const content = box.children[0]!;
    const hull = content.children.find((c) => c.name === 'hull') as Mesh;
    expect(groupVolume(hull.geometry, 0, content.position)).toBeCloseTo(30 * 10 * 1.5, 6);
    const wl = content.children.find((c) => c.name === 'waterline') as Mesh;
    const p = wl.geometry.getAttribute('position');
    for (let i = 0; i < p.count; i++) expect(p.getZ(i) + content.position.z).toBeCloseTo(0, 6);
  });

  const px121 = new URL('../fixtures/vesseljs/PX121.json', import.meta.url);
  it('resolves and colours the derived objects of a real spec', () => {
    const spec = JSON.parse(readFileSync(px121, 'utf8')) as DerivedObjectsSpec & { structure: { hull: HullShape } };
    const boxes = derivedBoxes(spec);
    const withDims = (spec.derivedObjects ?? []).filter((d) => typeof d.baseObject !== 'string' || spec.baseObjects?.find((b) => b.id === d.baseObject)?.boxDimensions);
    expect(boxes.length).toBe(withDims.length);
    expect(boxes.length).toBeGreaterThan(50);
    const g = derivedBoxesGeometry(boxes);
    expect(g.getAttribute('position').count).toBe(24 * boxes.length);
    const tank1 = boxes.findIndex((b) => b.id === 'Tank1');
    const c = new Color('#aabbcc');
    expect(g.getAttribute('color').getX(24 * tank1)).toBeCloseTo(c.r, 6);
    g.computeBoundingBox();
    expect(g.boundingBox!.min.z).toBeCloseTo(Math.min(...boxes.map((b) => b.zBase)), 4);
    const ship = new ShipObject({ hull: spec.structure.hull, draft: 6.5, boxes });
    expect(ship.children[0]!.position.toArray()).toEqual([-41, -0, -6.5]);
    expect(ship.children[0]!.children.map((o) => o.name)).toEqual(['hull', 'waterline', 'derivedObjects']);
  });
});
