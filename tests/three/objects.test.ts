// Scene objects follow three.js's own add-ons (Water extends Mesh): each is an instance of the three.js class it
// draws as and frees its geometries and materials in dispose(); SceneSync.dispose() frees the whole case.
import { describe, it, expect, vi } from 'vitest';
import { BufferGeometry, Group, Line, Mesh, Object3D, type Material } from 'three';
import { VesselHydroError } from '../../src/errors.js';
import {
  BoxObject, CatenaryLineObject, HawserObject, HullGeometry, MarkerObject, OceanSurface, SceneSync, SeabedObject, ShipObject,
  type HullShape,
} from '../../src/three/index.js';
import { thrown } from '../helpers/thrown.js';

/** Spies on `dispose` of every geometry and material below `object`; returns the spies (one per distinct resource). */
function spyResources(object: Object3D): ReturnType<typeof vi.fn>[] {
  const seen = new Set<BufferGeometry | Material>();
  object.traverse((o) => {
    const drawn = o as Object3D & { geometry?: BufferGeometry; material?: Material | Material[] };
    if (drawn.geometry) seen.add(drawn.geometry);
    for (const m of [drawn.material ?? []].flat()) seen.add(m);
  });
  return [...seen].map((r) => vi.spyOn(r, 'dispose') as unknown as ReturnType<typeof vi.fn>);
}

const wedge: HullShape = {
  attributes: { LOA: 60, BOA: 12, Depth: 6 },
  halfBreadths: { waterlines: [0, 0.5, 1], stations: [0, 0.5, 1], table: [[0.5, 1, 0.2], [0.8, 1, 0.4], [1, 1, 0.6]] },
};

describe('scene objects are three.js objects', () => {
  it('each class is an instance of the three.js class it draws as', () => {
    expect(new OceanSurface(() => 0, { size: 10, segments: 2 })).toBeInstanceOf(Mesh);
    expect(new SeabedObject(30)).toBeInstanceOf(Group);
    expect(new CatenaryLineObject(8)).toBeInstanceOf(Line);
    expect(new HawserObject()).toBeInstanceOf(Line);
    expect(new MarkerObject([1, 2, 3])).toBeInstanceOf(Mesh);
    expect(new ShipObject({ hull: wedge, draft: 3 })).toBeInstanceOf(Group);
    const box = new BoxObject({ length: 20, breadth: 8, height: 4, draft: 2 });
    expect(box).toBeInstanceOf(ShipObject);
    expect(box.name).toBe('box');
    expect(new HullGeometry(wedge, { draft: 3 })).toBeInstanceOf(BufferGeometry);
  });

  it('a marker sits at its position with the given radius; a seabed plane at z = −depth', () => {
    const m = new MarkerObject([4, -5, -30], 2.5);
    expect(m.position.toArray()).toEqual([4, -5, -30]);
    expect(m.scale.toArray()).toEqual([2.5, 2.5, 2.5]);
    const bed = new SeabedObject(45, { centerX: 10, centerY: -20 });
    expect(bed.plane.position.toArray()).toEqual([10, -20, -45]);
    expect(bed.grid!.position.z).toBeCloseTo(-44.95, 12);
    expect(new SeabedObject(45, { gridSpacing: 0 }).grid).toBeUndefined();
  });

  it('a cloned ship shares its geometries and keeps the body-frame offset', () => {
    const ship = new ShipObject({ hull: wedge, draft: 3 });
    const copy = ship.clone();
    expect(copy).toBeInstanceOf(ShipObject);
    expect(copy.children[0]!.position.toArray()).toEqual([-30, -0, -3]);
    const hull = (o: Object3D): Mesh => o.children[0]!.children.find((c) => c.name === 'hull') as Mesh;
    expect(hull(copy).geometry).toBe(hull(ship).geometry);
    expect(new BoxObject({ length: 20, breadth: 8, height: 4, draft: 2 }).clone()).toBeInstanceOf(BoxObject);
  });
});

describe('dispose()', () => {
  const cases: [string, () => Object3D & { dispose(): void }, number][] = [
    ['OceanSurface', () => new OceanSurface(() => 0, { size: 10, segments: 2 }), 2],
    ['SeabedObject', () => new SeabedObject(30, { gridSpacing: 10 }), 4],
    ['CatenaryLineObject', () => new CatenaryLineObject(8), 2],
    ['HawserObject', () => new HawserObject(), 2],
    ['MarkerObject', () => new MarkerObject([0, 0, 0]), 2],
    // hull geometry + two materials, waterline geometry + material, derived boxes geometry + material
    ['ShipObject', () => new ShipObject({ hull: wedge, draft: 3, boxes: [{ xCentre: 30, yCentre: 0, zBase: 6, length: 10, breadth: 6, height: 3 }] }), 7],
    ['BoxObject', () => new BoxObject({ length: 20, breadth: 8, height: 4, draft: 2 }), 5],
  ];
  for (const [name, make, resources] of cases) {
    it(`${name} frees each of its ${resources} geometries and materials and fires three.js's dispose event`, () => {
      const object = make();
      const spies = spyResources(object);
      expect(spies).toHaveLength(resources);
      const fired = vi.fn();
      object.addEventListener('dispose', fired);
      object.dispose();
      for (const s of spies) expect(s).toHaveBeenCalled();
      expect(fired).toHaveBeenCalledTimes(1);
    });
  }

  it('SceneSync.dispose frees every body, the ocean, lines, hawsers and static objects, and empties the root', () => {
    const sync = new SceneSync();
    sync.addBody(new BoxObject({ length: 20, breadth: 8, height: 4, draft: 2 }));
    const plain = new Group();
    plain.add(new MarkerObject([1, 0, 0]));
    sync.addBody(plain);
    sync.setOcean(new OceanSurface(() => 0, { size: 10, segments: 2 }));
    sync.addLine(new CatenaryLineObject(4));
    sync.addHawser(new HawserObject());
    sync.addStatic(new SeabedObject(30));
    const spies = spyResources(sync.root);
    expect(spies).toHaveLength(5 + 2 + 2 + 2 + 2 + 4);
    sync.dispose();
    for (const s of spies) expect(s).toHaveBeenCalled();
    expect(sync.root.children).toHaveLength(0);
    expect(sync.bodyCount).toBe(0);
    // Usable again: a new body gets index 0 and is moved by update.
    expect(sync.addBody(new Group())).toBe(0);
    sync.update({ time: 0, poses: [1, 2, 3, 0, 0, 0] });
    expect(sync.body(0).position.toArray()).toEqual([1, 2, 3]);
  });
});

describe('errors of the scene layer are VesselHydroErrors with codes', () => {

  it('names the option or table entry', () => {
    const ocean = thrown(() => new OceanSurface(() => 0, { size: -1 }));
    expect([ocean.code, ocean.field, ocean.message]).toEqual(['three.invalid-option', 'size', 'OceanSurface: size must be positive [m], got -1']);
    const segments = thrown(() => new OceanSurface(() => 0, { segments: 2.5 }));
    expect([segments.code, segments.field]).toEqual(['three.invalid-option', 'segments']);
    const bed = thrown(() => new SeabedObject(Number.NaN));
    expect([bed.code, bed.field]).toEqual(['three.invalid-option', 'depth']);
    const line = thrown(() => new CatenaryLineObject(1));
    expect([line.code, line.field]).toEqual(['three.invalid-option', 'maxPoints']);
    const box = thrown(() => new BoxObject({ length: 20, breadth: 0, height: 4, draft: 2 }));
    expect([box.code, box.field, box.message]).toEqual(['three.invalid-option', 'breadth', 'BoxObject: breadth must be positive [m], got 0']);
    const table = { ...wedge, halfBreadths: { ...wedge.halfBreadths, table: [[0.5, 1, 0.2], [0.8, -1, 0.4], [1, 1, 0.6]] } };
    const hull = thrown(() => new HullGeometry(table));
    expect([hull.code, hull.field]).toEqual(['three.invalid-hull', 'structure.hull.halfBreadths.table[1][1]']);
    const body = thrown(() => new SceneSync().body(0));
    expect([body.code, body.message]).toEqual(['three.index-out-of-range', 'SceneSync: no body 0; 0 bodies were added']);
  });
});
