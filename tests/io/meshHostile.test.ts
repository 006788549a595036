// Corrupted and unusual mesh files (issue 24, issue 25): the waterline is judged by an absolute tolerance (1e-4 m),
// coordinates beyond 1e5 m are refused, lid panels are checked like hull panels, a hull that encloses no volume is
// an error, and a .gdf may end with zeros after its NPAN panels (HAMS's marin_semi_low.gdf).
import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { createPanelMesh, meshHydrostatics, MeshError, parseGdf, parseNemohMesh, parseStl, validateLidMesh, validatePanelMesh, WamitParseError, writeGdf, type HydroWarning, type PanelMesh } from '../../src/index.js';
import { thrown } from '../helpers/thrown.js';
import { boxMesh, nemohLines } from '../helpers/meshes.js';

/** A 2 × 2 grid of lid panels over [x0, x1] × [y0, y1] at height z, normals up. */
function lidPanels(x0: number, x1: number, y0: number, y1: number, z = 0): number[][] {
  const out: number[][] = [];
  const xs = [x0, (x0 + x1) / 2, x1];
  const ys = [y0, (y0 + y1) / 2, y1];
  for (let i = 0; i < 2; i++) for (let j = 0; j < 2; j++) out.push([xs[i]!, ys[j]!, z, xs[i + 1]!, ys[j]!, z, xs[i + 1]!, ys[j + 1]!, z, xs[i]!, ys[j + 1]!, z]);
  return out;
}

/** The panels of `mesh` as corner lists (12 numbers each). */
function cornersOf(mesh: PanelMesh): number[][] {
  const out: number[][] = [];
  for (let p = 0; p < mesh.panelCount; p++) {
    const c: number[] = [];
    for (let k = 0; k < 4; k++) c.push(...mesh.vertices.subarray(3 * mesh.panels[4 * p + k]!, 3 * mesh.panels[4 * p + k]! + 3));
    out.push(c);
  }
  return out;
}

/** A .gdf of the given panels, one vertex per line: panel p (0-based) starts on line 5 + 4p. */
function gdf(panels: number[][]): string {
  const lines = ['hostile', '1.0 9.81', '0 0', String(panels.length)];
  for (const c of panels) for (let k = 0; k < 4; k++) lines.push(c.slice(3 * k, 3 * k + 3).map((v) => v.toExponential(9)).join(' '));
  return `${lines.join('\n')}\n`;
}

/** A box L × B × T centred on the origin with its 4-panel lid. */
function boxWithLid(L: number, B: number, T: number, perMetre: number): number[][] {
  return [...cornersOf(boxMesh(L, B, T, perMetre)), ...lidPanels(-L / 2, L / 2, -B / 2, B / 2)];
}

function binaryStl(triangles: number[][]): Uint8Array {
  const bytes = new Uint8Array(84 + 50 * triangles.length);
  const view = new DataView(bytes.buffer);
  view.setUint32(80, triangles.length, true);
  triangles.forEach((t, f) => t.forEach((v, k) => view.setFloat32(84 + 50 * f + 12 + 4 * k, v, true)));
  return bytes;
}

describe('the waterline is judged by an absolute tolerance of 1e-4 m', () => {
  it('a corrupted z of −1e6 in a .gdf is refused naming its line, not read as a hull of one panel and a lid of the rest', () => {
    const panels = boxWithLid(2, 2, 1, 1);
    panels[2]![5] = -1e6; // panel 3, vertex 2, z
    const error = thrown(() => parseGdf(gdf(panels), { fileName: 'box.gdf' }), MeshError);
    expect(error.code).toBe('mesh.out-of-range');
    expect(error.line).toBe(5 + 4 * 2);
    expect(error.message).toBe('box.gdf, line 13: panel 3, vertex 2 has z = -1000000 m, beyond ±100000 m: a corrupted number, or a file in other units (option scale, e.g. 0.001 for millimetres).');
  });
  it('a corrupted z of −5e4 under a pontoon of 2 cm draft leaves every hull panel hull (a tolerance relative to the extent took 0.05 m)', () => {
    const panels = boxWithLid(4, 2, 0.02, 1);
    const hullCount = panels.length - 4;
    panels[0]![2] = -5e4;
    const warnings: HydroWarning[] = [];
    const mesh = parseGdf(gdf(panels), { fileName: 'pontoon.gdf', onWarning: (w) => warnings.push(w) });
    expect(mesh.panelCount).toBe(hullCount);
    expect(mesh.lid?.panelCount).toBe(4);
    // The corrupted vertex no longer meets its neighbours: the hole is reported at the corrupted panel's line.
    expect(warnings.map((w) => w.code)).toEqual(['mesh.open-edges']);
    expect(warnings[0]!.message.startsWith('pontoon.gdf, line 5:')).toBe(true);
  });
  it('a lid 0.9e-4 m below z = 0 is the lid of a 1 m box and of a 1000 m box alike; 2e-4 m below it is not', () => {
    for (const [L, perMetre] of [[1, 4], [1000, 0.01]] as const) {
      const hull = cornersOf(boxMesh(L, L / 2, L / 4, perMetre));
      const near = parseGdf(gdf([...hull, ...lidPanels(-L / 2, L / 2, -L / 4, L / 4, -0.9e-4)]));
      expect(near.panelCount).toBe(hull.length);
      expect(near.lid?.panelCount).toBe(4);
      // Deeper, the lid panels are hull panels: an inner plate whose edges meet no other panel (a warned hole).
      const warnings: string[] = [];
      const deep = parseGdf(gdf([...hull, ...lidPanels(-L / 2, L / 2, -L / 4, L / 4, -2e-4)]), { onWarning: (w) => warnings.push(w.code) });
      expect([deep.panelCount, deep.lid]).toEqual([hull.length + 4, undefined]);
      expect(warnings).toEqual(['mesh.open-edges']);
    }
  });
  it('a hull vertex 0.9e-4 m above z = 0 is on the waterline, 2e-4 m above it is not', () => {
    const hull = cornersOf(boxMesh(2, 2, 1, 1));
    const lift = (dz: number): number[][] => hull.map((c) => c.map((v, k) => (k % 3 === 2 && v === 0 ? dz : v)));
    expect(parseGdf(gdf(lift(0.9e-4))).panelCount).toBe(hull.length);
    expect(thrown(() => parseGdf(gdf(lift(2e-4))), MeshError).code).toBe('mesh.above-waterline');
  });
  it('a Nemoh node at −5e8 is refused naming the line of the first panel that uses it and the node row', () => {
    const box = boxMesh(2, 2, 1, 1);
    const lines = nemohLines(box);
    const node = 1 + box.panels[0]!; // a node of the first panel (row on line node + 1)
    lines[node] = `${node} 0 0 -5e8`;
    const error = thrown(() => parseNemohMesh(lines.join('\n'), { fileName: 'box.dat' }), MeshError);
    expect(error.code).toBe('mesh.out-of-range');
    expect(error.line).toBe(box.vertexCount + 3); // the first panel row
    const corner = Array.from(box.panels.subarray(0, 4)).indexOf(node - 1) + 1;
    expect(error.message).toBe(`box.dat, line ${box.vertexCount + 3}: panel 1, vertex ${corner} (node row on line ${node + 1}) has z = -500000000 m, beyond ±100000 m: a corrupted number, or a file in other units (option scale, e.g. 0.001 for millimetres).`);
  });
});

describe('lid panels are checked as hull panels are', () => {
  const box = boxMesh(2, 2, 1, 1);
  it('a binary STL facet in z = 0 with x = NaN is refused (it was kept in the lid; the solver then called the matrix singular)', () => {
    const triangles: number[][] = [];
    for (const c of [...cornersOf(box), ...lidPanels(-1, 1, -1, 1)]) {
      triangles.push([...c.slice(0, 9)]);
      triangles.push([...c.slice(0, 3), ...c.slice(6, 12)]);
    }
    triangles[triangles.length - 1]![3] = Number.NaN;
    const error = thrown(() => parseStl(binaryStl(triangles), { fileName: 'nan.stl' }), MeshError);
    expect(error.code).toBe('mesh.not-finite');
    expect(error.panel).toBe(triangles.length - 1);
    expect(error.message).toBe(`nan.stl: facet ${triangles.length}, vertex 2 has x = NaN, not a finite number of metres.`);
  });
  it('a zero-area, a repeated and a reversed lid panel are refused naming their lines', () => {
    const hull = cornersOf(box);
    const first = 5 + 4 * hull.length; // line of the first lid panel
    const collapsed = lidPanels(-1, 1, -1, 1);
    collapsed[1] = [...collapsed[1]!.slice(0, 3), ...collapsed[1]!.slice(0, 3), ...collapsed[1]!.slice(0, 3), ...collapsed[1]!.slice(0, 3)];
    const zero = thrown(() => parseGdf(gdf([...hull, ...collapsed]), { fileName: 'lid.gdf' }), MeshError);
    expect([zero.code, zero.line]).toEqual(['mesh.zero-area', first + 4]);
    expect(zero.message.startsWith('lid.gdf, line ' + String(first + 4) + ': lid panel 2 has zero area')).toBe(true);
    const repeated = lidPanels(-1, 1, -1, 1);
    repeated.push(repeated[2]!);
    const twice = thrown(() => parseGdf(gdf([...hull, ...repeated]), { fileName: 'lid.gdf' }), MeshError);
    expect([twice.code, twice.line]).toEqual(['mesh.duplicate-panel', first + 16]);
    const reversed = lidPanels(-1, 1, -1, 1);
    const r = reversed[3]!;
    reversed[3] = [...r.slice(9, 12), ...r.slice(6, 9), ...r.slice(3, 6), ...r.slice(0, 3)];
    const flipped = thrown(() => parseGdf(gdf([...hull, ...reversed]), { fileName: 'lid.gdf' }), MeshError);
    expect([flipped.code, flipped.line]).toEqual(['mesh.inconsistent-normals', first + 12]);
  });
  it('validateLidMesh refuses a lid panel off the waterplane and accepts the lid of a file', () => {
    const lid = parseGdf(gdf([...cornersOf(box), ...lidPanels(-1, 1, -1, 1)])).lid!;
    expect(() => validateLidMesh(lid)).not.toThrow();
    const v = lid.vertices.slice();
    v[2] = -0.5;
    const error = thrown(() => validateLidMesh(createPanelMesh(v, lid.panels, 'lid'), { waterlineTolerance: 1e-4 }), MeshError);
    expect(error.code).toBe('mesh.out-of-range');
    expect(error.message).toBe('lid: lid panel 1 has a vertex at z = -0.5 m; a lid lies in the waterplane z = 0 (tolerance 1.00e-4 m).');
  });
});

describe('a hull that encloses no volume is an error', () => {
  it('a single vertical plate (a .gdf of one panel) and the same plate built in code', () => {
    const plate = [0, 0, 0, 0, 0, -1, 1, 0, -1, 1, 0, 0];
    const error = thrown(() => parseGdf(gdf([plate]), { fileName: 'plate.gdf' }), MeshError);
    expect(error.code).toBe('mesh.zero-volume');
    expect(error.message.startsWith('plate.gdf: the panels and the waterplane enclose no volume (0 m³ for 1 m² of panels)')).toBe(true);
    const built = createPanelMesh(Float64Array.from(plate), Uint32Array.from([0, 1, 2, 3]), 'plate');
    expect(thrown(() => validatePanelMesh(built), MeshError).code).toBe('mesh.zero-volume');
  });
  it('a horizontal plate below the waterline (the volume of the water column above it) is a valid hull', () => {
    const plate = [0, 0, -1, 0, 1, -1, 1, 1, -1, 1, 0, -1]; // normal down, out of the column above it
    expect(meshHydrostatics(parseGdf(gdf([plate]))).volume).toBeCloseTo(1, 12);
  });
});

describe('a .gdf ending with zeros after its NPAN panels', () => {
  const box = cornersOf(boxMesh(2, 2, 1, 1));
  it('blank lines and lines of zeros after the last panel are ignored with one warning naming them', () => {
    const warnings: HydroWarning[] = [];
    const mesh = parseGdf(`${gdf(box)}0\n\n0 0 0\n`, { fileName: 'box.gdf', onWarning: (w) => warnings.push(w) });
    expect(mesh.panelCount).toBe(box.length);
    const last = 4 + 4 * box.length;
    expect(warnings).toEqual([{ code: 'gdf.trailing-zeros', message: `box.gdf, lines ${last + 1}–${last + 3}: zeros after the ${box.length} panels NPAN announces (line 4) are ignored; the file holds ${box.length} panels.` }]);
  });
  it('a real extra panel after the zeros is still an error naming its line and column', () => {
    const error = thrown(() => parseGdf(`${gdf(box)}0\n0 1.5 0\n`, { fileName: 'box.gdf' }), WamitParseError);
    expect(error.code).toBe('gdf.parse');
    expect(error.line).toBe(4 + 4 * box.length + 2);
    expect(error.column).toBe(3);
    expect(error.message).toContain(`more numbers than NPAN = ${box.length} panels (line 4) hold`);
  });
  it("HAMS's marin_semi_low.gdf (OC4 semisubmersible, a trailing `0` line) reads to WAMIT_MeshTran's volume within 0.1 %", () => {
    const text = readFileSync(new URL('../fixtures/external/hams-marin-semi/marin_semi_low.gdf', import.meta.url), 'utf8');
    const warnings: HydroWarning[] = [];
    const mesh = parseGdf(text, { fileName: 'marin_semi_low.gdf', onWarning: (w) => warnings.push(w) });
    expect(warnings.find((w) => w.code === 'gdf.trailing-zeros')?.message).toBe('marin_semi_low.gdf, line 6473: zeros after the 1617 panels NPAN announces (line 4) are ignored; the file holds 1617 panels.');
    // 1617 panels of the half (ISY = 1): 1479 hull panels (HAMS's DeepCwind HullMesh.pnl) and 138 in the waterplane.
    expect(mesh.panelCount).toBe(2 * 1479);
    expect(mesh.lid?.panelCount).toBe(2 * 138);
    // HAMS's CertTest/DeepCwind/Input/Hydrostatic.in: body mass 1.40179e7 kg = ρ∇ by WAMIT_MeshTran.exe, ρ = 1025.
    expect(Math.abs(meshHydrostatics(mesh, { rho: 1025 }).volume / (1.40179e7 / 1025) - 1)).toBeLessThan(1e-3);
    // The file with the zero line removed reads to the same mesh, without the warning.
    const trimmed = parseGdf(text.replace(/\n\s*0\s*\n?$/, '\n'), { fileName: 'marin_semi_low.gdf', onWarning: (w) => warnings.push(w) });
    expect(Array.from(trimmed.vertices)).toEqual(Array.from(mesh.vertices));
    expect(warnings.filter((w) => w.code === 'gdf.trailing-zeros')).toHaveLength(1);
  });
  it('the only number after its 1617 panels is the `0` line, and it writes back as 3234 panels without it', () => {
    const text = readFileSync(new URL('../fixtures/external/hams-marin-semi/marin_semi_low.gdf', import.meta.url), 'utf8');
    const lines = text.split('\n').filter((l) => l.trim() !== '');
    expect(lines.length).toBe(4 + 4 * 1617 + 1);
    expect(lines[lines.length - 1]!.trim()).toBe('0');
    expect(writeGdf(parseGdf(text)).split('\n').filter((l) => l.trim() !== '').length).toBe(4 + 4 * (2958 + 276));
  });
});
