// Simple closed-form wetted-surface meshes for the mesh tests: box, truncated vertical cylinder, half-submerged
// sphere. Panels are oriented with their normal away from `centre` (the bodies are convex), vertices merged.
import { createPanelMesh, type PanelMesh } from '../../src/index.js';

type Point = [number, number, number];

/** Builds a mesh from grids of points (each a function of i in 0..ni, j in 0..nj), oriented away from `centre`. */
export function gridMesh(patches: { ni: number; nj: number; at: (i: number, j: number) => Point }[], centre: Point, name?: string): PanelMesh {
  const coords: number[] = [];
  const ids = new Map<string, number>();
  const vertex = ([x, y, z]: Point): number => {
    const key = [x, y, z].map((c) => Math.round(c * 1e9)).join(',');
    let id = ids.get(key);
    if (id === undefined) {
      id = coords.length / 3;
      coords.push(x, y, z);
      ids.set(key, id);
    }
    return id;
  };
  const panels: number[] = [];
  for (const patch of patches) {
    for (let i = 0; i < patch.ni; i++) {
      for (let j = 0; j < patch.nj; j++) {
        const corners = [patch.at(i, j), patch.at(i + 1, j), patch.at(i + 1, j + 1), patch.at(i, j + 1)];
        const quad = corners.map(vertex);
        const distinct: number[] = [];
        for (let k = 0; k < 4; k++) if (quad[k] !== quad[(k + 3) % 4]) distinct.push(quad[k]!);
        if (distinct.length < 3) continue;
        const q = distinct.length === 3 ? [...distinct, distinct[2]!] : distinct;
        // Orientation: area vector (c − a) × (d − b) against the direction from the centre.
        const p = q.map((k) => [coords[3 * k]!, coords[3 * k + 1]!, coords[3 * k + 2]!]);
        const d1 = [0, 1, 2].map((c) => p[2]![c]! - p[0]![c]!);
        const d2 = [0, 1, 2].map((c) => p[3]![c]! - p[1]![c]!);
        const n = [d1[1]! * d2[2]! - d1[2]! * d2[1]!, d1[2]! * d2[0]! - d1[0]! * d2[2]!, d1[0]! * d2[1]! - d1[1]! * d2[0]!];
        const mid = [0, 1, 2].map((c) => (p[0]![c]! + p[1]![c]! + p[2]![c]! + p[3]![c]!) / 4 - centre[c]!);
        const outward = n[0]! * mid[0]! + n[1]! * mid[1]! + n[2]! * mid[2]! > 0;
        panels.push(...(outward ? q : q.length === 4 && q[3] === q[2] ? [q[0]!, q[2]!, q[1]!, q[1]!] : [q[0]!, q[3]!, q[2]!, q[1]!]));
      }
    }
  }
  return createPanelMesh(Float64Array.from(coords), Uint32Array.from(panels), name);
}

/** Box of length L (x), breadth B (y), draft T, centred on the z axis, n panels per metre along each edge (≥ 1 per edge). */
export function boxMesh(L: number, B: number, T: number, perMetre = 1, centre: [number, number] = [0, 0]): PanelMesh {
  const nx = Math.max(1, Math.round(L * perMetre));
  const ny = Math.max(1, Math.round(B * perMetre));
  const nz = Math.max(1, Math.round(T * perMetre));
  const [cx, cy] = centre;
  const x = (i: number) => cx - L / 2 + (L * i) / nx;
  const y = (j: number) => cy - B / 2 + (B * j) / ny;
  const z = (k: number) => -T + (T * k) / nz;
  return gridMesh(
    [
      { ni: nx, nj: ny, at: (i, j) => [x(i), y(j), -T] },
      { ni: nx, nj: nz, at: (i, k) => [x(i), cy - B / 2, z(k)] },
      { ni: nx, nj: nz, at: (i, k) => [x(i), cy + B / 2, z(k)] },
      { ni: ny, nj: nz, at: (j, k) => [cx - L / 2, y(j), z(k)] },
      { ni: ny, nj: nz, at: (j, k) => [cx + L / 2, y(j), z(k)] },
    ],
    [cx, cy, -T / 2],
    'box',
  );
}

/** Truncated vertical cylinder of radius R and draft T: nTheta sides, nz rows on the side, nr rings on the bottom. */
export function cylinderMesh(R: number, T: number, nTheta: number, nz: number, nr: number): PanelMesh {
  const angle = (i: number) => (2 * Math.PI * i) / nTheta;
  return gridMesh(
    [
      { ni: nTheta, nj: nz, at: (i, k) => [R * Math.cos(angle(i)), R * Math.sin(angle(i)), -T + (T * k) / nz] },
      { ni: nTheta, nj: nr, at: (i, r) => [(R * r * Math.cos(angle(i))) / nr, (R * r * Math.sin(angle(i))) / nr, -T] },
    ],
    [0, 0, -T / 2],
    'cylinder',
  );
}

/** Lower half of a sphere of radius R centred at the origin: nTheta meridians, nPhi parallels. */
export function hemisphereMesh(R: number, nTheta: number, nPhi: number): PanelMesh {
  return gridMesh(
    [{ ni: nTheta, nj: nPhi, at: (i, j) => {
      const theta = (2 * Math.PI * i) / nTheta;
      const phi = (Math.PI / 2) * (j / nPhi); // 0 at the bottom pole, π/2 at the waterline
      return [R * Math.sin(phi) * Math.cos(theta), R * Math.sin(phi) * Math.sin(theta), j === nPhi ? 0 : -R * Math.cos(phi)];
    } }],
    [0, 0, 0],
    'hemisphere',
  );
}

/** The lines of a Nemoh .dat of `mesh` (ISym = 0): `2 0`, node rows `id x y z` (node k on line k + 1), `0 0 0 0`, panel rows, `0 0 0 0`. */
export function nemohLines(mesh: PanelMesh): string[] {
  const lines = ['2 0'];
  for (let k = 0; k < mesh.vertexCount; k++) lines.push(`${k + 1} ${Array.from(mesh.vertices.subarray(3 * k, 3 * k + 3)).join(' ')}`);
  lines.push('0 0 0 0');
  for (let p = 0; p < mesh.panelCount; p++) lines.push(Array.from(mesh.panels.subarray(4 * p, 4 * p + 4), (i) => i + 1).join(' '));
  lines.push('0 0 0 0');
  return lines;
}
