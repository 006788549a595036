// Corrupted mesh files: every mutation either reads to a mesh that passes the checks (with a positive volume; a
// moved vertex gives the mesh the file now describes) or throws the library's typed error naming the file, never a
// TypeError or a NaN volume.
import { describe, expect, it } from 'vitest';
import { meshHydrostatics, MeshError, parseGdf, parseNemohMesh, parseStl, validateLidMesh, validatePanelMesh, VesselHydroError, WamitParseError, writeGdf, type PanelMesh } from '../../src/index.js';
import { boxMesh, cylinderMesh, nemohLines } from '../helpers/meshes.js';
import { hostileText, mutate, random, seeded } from '../helpers/fuzz.js';

function check(read: () => ReturnType<typeof parseGdf>, fileName: string): 'read' | 'rejected' {
  try {
    const mesh = read();
    validatePanelMesh(mesh);
    expect(meshHydrostatics(mesh).volume).toBeGreaterThan(0);
    return 'read';
  } catch (error) {
    expect(error).toBeInstanceOf(VesselHydroError);
    const e = error as VesselHydroError;
    expect(e.message.startsWith(fileName)).toBe(true);
    expect(e.code).toMatch(/^(gdf|nemoh-mesh)\.parse$|^mesh\./);
    return 'rejected';
  }
}

describe('mesh readers on corrupted files', () => {
  it('.gdf: 300 mutations of a box and a cylinder, each read to a valid mesh or rejected with a typed error', () => {
    const pick = random(2024);
    const counts = { read: 0, rejected: 0 };
    for (const mesh of [boxMesh(4, 2, 1, 2), cylinderMesh(2, 1.5, 12, 2, 2)]) {
      const text = writeGdf(mesh);
      for (let k = 0; k < 150; k++) counts[check(() => parseGdf(mutate(text, pick), { fileName: 'fuzz.gdf' }), 'fuzz.gdf')]++;
    }
    // Both outcomes occur (a moved coordinate can leave a valid mesh).
    expect(counts.read).toBeGreaterThan(0);
    expect(counts.rejected).toBeGreaterThan(100);
  });
  it('Nemoh .dat: 150 mutations, each read to a valid mesh or rejected with a typed error', () => {
    const mesh = boxMesh(4, 2, 1, 2);
    const lines = nemohLines(mesh);
    const text = lines.join('\n');
    const pick = random(77);
    let rejected = 0;
    for (let k = 0; k < 150; k++) if (check(() => parseNemohMesh(mutate(text, pick), { fileName: 'fuzz.dat' }), 'fuzz.dat') === 'rejected') rejected++;
    expect(rejected).toBeGreaterThan(50);
  });
});

/** A sane mesh as the readers promise it: every vertex finite and within 1e5 m, a positive volume, a lid in z = 0. */
function expectSane(mesh: PanelMesh): void {
  validatePanelMesh(mesh, { waterlineTolerance: 1e-4 });
  for (const v of mesh.vertices) expect(Math.abs(v)).toBeLessThanOrEqual(1e5);
  const volume = meshHydrostatics(mesh).volume;
  expect(Number.isFinite(volume) && volume > 0).toBe(true);
  if (mesh.lid !== undefined) {
    validateLidMesh(mesh.lid, { waterlineTolerance: 1e-4 });
    for (let k = 2; k < mesh.lid.vertices.length; k += 3) expect(Math.abs(mesh.lid.vertices[k]!)).toBeLessThanOrEqual(1e-4);
  }
}

/**
 * Reads one mutated file: a sane mesh, or a typed error naming the file, with a code, and with the line whenever a
 * panel of a text file is to blame (`lines`: the reader knows lines).
 */
function outcome(read: () => PanelMesh, fileName: string, lines: boolean): 'read' | 'rejected' {
  let mesh: PanelMesh;
  try {
    mesh = read();
  } catch (error) {
    expect(error).toBeInstanceOf(VesselHydroError);
    const e = error as VesselHydroError;
    expect(e.message.startsWith(fileName)).toBe(true);
    expect(e.code).toMatch(/^(gdf|nemoh-mesh|stl)\.parse$|^mesh\.[a-z-]+$/);
    if (e instanceof WamitParseError) expect(Number.isInteger(e.line) && e.line >= 0).toBe(true);
    if (lines && e instanceof MeshError && e.panel !== undefined) expect(e.line).toBeGreaterThan(0);
    return 'rejected';
  }
  expectSane(mesh);
  return 'read';
}

/** A box with a 2 × 2 lid, as a .gdf (the lid panels after the hull). */
function boxWithLidGdf(): string {
  const box = boxMesh(4, 2, 1, 2);
  const lid: number[] = [];
  for (const [x0, x1] of [[-2, 0], [0, 2]]) for (const [y0, y1] of [[-1, 0], [0, 1]]) lid.push(x0!, y0!, 0, x1!, y0!, 0, x1!, y1!, 0, x0!, y1!, 0);
  const lines = writeGdf(box).trim().split('\n');
  lines[3] = `${box.panelCount + 4}   NPAN`;
  for (let k = 0; k < lid.length; k += 3) lines.push(lid.slice(k, k + 3).join(' '));
  return lines.join('\n');
}

describe('mesh readers on hostile values (overflow, NaN, huge coordinates, corrupted lids)', () => {
  it('.gdf with a lid: 400 cases of hostile values in the header, hull and lid lines, each sane or a typed error with its line', () => {
    const pick = seeded(4242);
    const counts = { read: 0, rejected: 0 };
    for (const text of [boxWithLidGdf(), writeGdf(cylinderMesh(2, 1.5, 12, 2, 2))]) {
      for (let k = 0; k < 200; k++) {
        const mutated = pick(4) === 0 ? mutate(hostileText(text, pick, 1), pick) : hostileText(text, pick, 1);
        counts[outcome(() => parseGdf(mutated, { fileName: 'hostile.gdf' }), 'hostile.gdf', true)]++;
      }
    }
    expect(counts.read).toBeGreaterThan(10);
    expect(counts.rejected).toBeGreaterThan(200);
  });
  it('Nemoh .dat: 200 cases of hostile node coordinates and panel ids, each sane or a typed error', () => {
    const mesh = boxMesh(4, 2, 1, 2);
    const lines = nemohLines(mesh);
    const pick = seeded(5150);
    const counts = { read: 0, rejected: 0 };
    for (let k = 0; k < 200; k++) counts[outcome(() => parseNemohMesh(hostileText(lines.join('\n'), pick), { fileName: 'hostile.dat' }), 'hostile.dat', true)]++;
    expect(counts.read).toBeGreaterThan(5);
    expect(counts.rejected).toBeGreaterThan(100);
  });
  it('STL, ASCII and binary: 300 cases of hostile vertex values (a NaN or 3e38 facet in z = 0 among them), each sane or a typed error', () => {
    const box = boxMesh(2, 2, 1, 1);
    const triangles: number[][] = [];
    const corner = (p: number, k: number) => Array.from(box.vertices.subarray(3 * box.panels[4 * p + k]!, 3 * box.panels[4 * p + k]! + 3));
    for (let p = 0; p < box.panelCount; p++) triangles.push([...corner(p, 0), ...corner(p, 1), ...corner(p, 2)], [...corner(p, 0), ...corner(p, 2), ...corner(p, 3)]);
    triangles.push([-1, -1, 0, 1, -1, 0, 1, 1, 0], [-1, -1, 0, 1, 1, 0, -1, 1, 0]); // a lid
    const ascii = ['solid box', ...triangles.flatMap((t) => ['facet normal 0 0 0', 'outer loop', ...[0, 1, 2].map((k) => `vertex ${t.slice(3 * k, 3 * k + 3).join(' ')}`), 'endloop', 'endfacet']), 'endsolid box'].join('\n');
    const pick = seeded(31337);
    const counts = { read: 0, rejected: 0 };
    for (let k = 0; k < 150; k++) counts[outcome(() => parseStl(hostileText(ascii, pick), { fileName: 'hostile.stl' }), 'hostile.stl', true)]++;
    const floats = [Number.NaN, Infinity, -Infinity, 3e38, -3e38, 1e30, 1e-30, 0, 1e5, -2e5];
    for (let k = 0; k < 150; k++) {
      const bytes = new Uint8Array(84 + 50 * triangles.length);
      const view = new DataView(bytes.buffer);
      view.setUint32(80, triangles.length, true);
      triangles.forEach((t, f) => t.forEach((v, c) => view.setFloat32(84 + 50 * f + 12 + 4 * c, v, true)));
      for (let e = 1 + pick(2); e > 0; e--) view.setFloat32(84 + 50 * pick(triangles.length) + 12 + 4 * pick(9), floats[pick(floats.length)]!, true);
      counts[outcome(() => parseStl(bytes, { fileName: 'hostile.stl' }), 'hostile.stl', false)]++;
    }
    expect(counts.read).toBeGreaterThan(10);
    expect(counts.rejected).toBeGreaterThan(100);
  });
});
