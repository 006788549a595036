import type { BufferGeometry, Material, Object3D } from 'three';

/**
 * Frees the GPU resources of `object` and of everything below it: the geometry and material(s) of every mesh,
 * line and helper, and each object's own three.js `dispose` event. Shared geometries and materials (clones) are
 * freed too. Internal to `vessel-hydro/three`: the scene objects' `dispose()` and `SceneSync.dispose()` use it.
 */
export function disposeTree(object: Object3D): void {
  object.traverse((o) => {
    const drawn = o as Object3D & { geometry?: BufferGeometry; material?: Material | Material[] };
    drawn.geometry?.dispose();
    const m = drawn.material;
    if (Array.isArray(m)) for (const mi of m) mi.dispose();
    else m?.dispose();
    o.dispatchEvent({ type: 'dispose' });
  });
}
