import { describe, expect, it } from 'vitest';
import { flipNormals, meshHydrostatics, MeshError, parseGdf, WamitParseError, writeGdf, type PanelMesh } from '../../src/index.js';
import { thrown } from '../helpers/thrown.js';
import { boxMesh, cylinderMesh } from '../helpers/meshes.js';

/** The corners of every panel as rounded coordinate lists, sorted: compares meshes independent of vertex numbering. */
function panelSet(mesh: PanelMesh): string[] {
  const out: string[] = [];
  for (let p = 0; p < mesh.panelCount; p++) {
    const corners: string[] = [];
    for (let k = 0; k < 4; k++) {
      const at = 3 * mesh.panels[4 * p + k]!;
      corners.push([0, 1, 2].map((c) => (mesh.vertices[at + c]! + 0).toFixed(6)).join(' '));
    }
    // Rotate so the smallest corner is first (same cycle, same orientation).
    const start = corners.indexOf([...corners].sort()[0]!);
    out.push([...corners.slice(start), ...corners.slice(0, start)].join(' | '));
  }
  return out.sort();
}

const header = (npan: number, isx = 0, isy = 0) => `test mesh\n1.0 9.81\n${isx} ${isy}\n${npan}\n`;
const row = (...v: number[]) => v.map((x) => x.toFixed(4)).join(' ');

// One quadrilateral panel of the bottom of a box, counter-clockwise seen from below (normal −z).
const bottom = [row(0, 0, -1), row(0, 1, -1), row(1, 1, -1), row(1, 0, -1)].join('\n');

describe('parseGdf / writeGdf', () => {
  it('reads back what writeGdf wrote: the same panels, vertices and hydrostatics', () => {
    const box = boxMesh(4, 2, 1, 2);
    const text = writeGdf(box);
    const read = parseGdf(text, { fileName: 'box.gdf' });
    expect(read.name).toBe('box.gdf');
    expect(read.panelCount).toBe(box.panelCount);
    expect(read.vertexCount).toBe(box.vertexCount);
    expect(panelSet(read)).toEqual(panelSet(box));
    expect(meshHydrostatics(read).volume).toBeCloseTo(8, 10);
    expect(writeGdf(read, { title: 'vessel-hydro panel mesh box' })).toBe(text);
  });

  it('expands ISY and ISX symmetry into full panels with outward normals', () => {
    const full = boxMesh(4, 2, 1, 2);
    // The quarter x ≥ 0, y ≥ 0 of the box.
    const keep = (mesh: PanelMesh, test: (x: number, y: number) => boolean) => {
      const lines: string[] = [];
      let count = 0;
      for (let p = 0; p < mesh.panelCount; p++) {
        if (!test(mesh.centroids[3 * p]!, mesh.centroids[3 * p + 1]!)) continue;
        count++;
        for (let k = 0; k < 4; k++) {
          const at = 3 * mesh.panels[4 * p + k]!;
          lines.push(row(mesh.vertices[at]!, mesh.vertices[at + 1]!, mesh.vertices[at + 2]!));
        }
      }
      return { count, body: lines.join('\n') };
    };
    const half = keep(full, (_x, y) => y > 0);
    const fromHalf = parseGdf(header(half.count, 0, 1) + half.body, { fileName: 'half.gdf' });
    expect(panelSet(fromHalf)).toEqual(panelSet(full));
    const quarter = keep(full, (x, y) => x > 0 && y > 0);
    const fromQuarter = parseGdf(header(quarter.count, 1, 1) + quarter.body, { fileName: 'quarter.gdf' });
    expect(panelSet(fromQuarter)).toEqual(panelSet(full));
    expect(meshHydrostatics(fromQuarter).volume).toBeCloseTo(8, 10);
  });

  it('reads numbers spread over lines in any way and a triangle that repeats any vertex', () => {
    const cylinder = cylinderMesh(2, 3, 12, 2, 2);
    const numbers = writeGdf(cylinder).split('\n').slice(4).join(' ').trim().split(/\s+/);
    const lines: string[] = [];
    for (let k = 0; k < numbers.length; k += 7) lines.push(numbers.slice(k, k + 7).join(' '));
    const read = parseGdf(header(cylinder.panelCount) + lines.join('\n'));
    expect(panelSet(read)).toEqual(panelSet(cylinder));
    // The bottom centre triangles of the cylinder repeat a vertex; a triangle given as (a, a, b, c) reads as (a, b, c, c).
    const tri = parseGdf(header(1) + [row(0, 0, -1), row(0, 0, -1), row(0, 1, -1), row(1, 0, -1)].join('\n'));
    expect(tri.panels[2]).toBe(tri.panels[3]);
    expect(tri.vertexCount).toBe(3);
    expect(tri.areas[0]).toBeCloseTo(0.5, 12);
  });

  it('returns panels lying in the waterplane apart as the lid', () => {
    const box = boxMesh(2, 2, 1, 1);
    const lid = [row(-1, -1, 0), row(1, -1, 0), row(1, 1, 0), row(-1, 1, 0)].join('\n');
    const text = writeGdf(box).replace(/^(\d+)   NPAN$/m, `${box.panelCount + 1}   NPAN`) + lid;
    const read = parseGdf(text);
    expect(read.panelCount).toBe(box.panelCount);
    expect(read.lid?.panelCount).toBe(1);
    expect(read.lid?.normals[2]).toBe(1);
    expect(meshHydrostatics(read).waterplaneArea).toBeCloseTo(4, 12);
  });
});

describe('parseGdf warnings', () => {
  it('warns of a hole in the mesh, naming the line of the first panel next to it', () => {
    const lines = writeGdf(boxMesh(2, 2, 1, 1)).split('\n');
    const warnings: string[] = [];
    parseGdf(lines.join('\n'), { fileName: 'box.gdf', onWarning: (w) => warnings.push(w.code) });
    expect(warnings).toEqual([]);
    // Drop panel 1 (lines 5..8), the bottom panel the four side panels meet.
    const holed = [...lines.slice(0, 3), '11   NPAN', ...lines.slice(8)].join('\n');
    const found: { code: string; message: string }[] = [];
    const mesh = parseGdf(holed, { fileName: 'box.gdf', onWarning: (w) => found.push(w) });
    expect(mesh.panelCount).toBe(11);
    expect(found).toEqual([{ code: 'mesh.open-edges', message: "box.gdf, line 5: 4 panel edge(s) below the waterline belong to one panel only (the first in panel 1): the mesh has a hole or vertices hanging on another panel's edge. Volume and waterplane assume a surface closed by the waterplane; close the hole or give every panel its neighbours' vertices." }]);
  });
});

describe('parseGdf errors', () => {
  const parse = (text: string) => thrown(() => parseGdf(text, { fileName: 'bad.gdf' }));
  it('names a bad header line', () => {
    const error = parse('title\n1.0 x\n0 0\n1\n' + bottom);
    expect(error).toBeInstanceOf(WamitParseError);
    expect(error.code).toBe('gdf.parse');
    expect(error.message).toBe("bad.gdf, line 2: expected ULEN GRAV (length scale and gravity) on line 2; 'x' is not a number.");
    expect(error.column).toBe(5);
    expect(parse('title\n1.0 9.81\n2 0\n1\n' + bottom).message).toBe('bad.gdf, line 3: ISX is 2; it must be 0 (no symmetry) or 1 (the x = 0 plane is a plane of symmetry).');
    expect(parse('title\n1.0 9.81\n0 0\n1.5\n' + bottom).message).toBe('bad.gdf, line 4: NPAN is 1.5; it must be a positive whole number of panels.');
    expect(parse('title\n1.0 9.81\n0 0\n3 1\n' + bottom).message).toBe('bad.gdf, line 4: line 4 reads NPATCH 3 IGDEF 1: a higher-order geometry (IGDEF ≠ 0), which this reader does not support; export the low-order form (ILOWHI = 0, four vertices per panel).');
  });
  it('names a token that is not a number, with its line and column', () => {
    const error = parse(header(1) + bottom.replace('1.0000 1.0000 -1.0000', '1.0000 NaN -1.0000'));
    expect(error.message).toBe("bad.gdf, line 7: 'NaN' is not a finite number; after NPAN the file holds x y z of four vertices per panel (panel 1, vertex 3, y).");
    expect(error.line).toBe(7);
    expect(error.column).toBe(8);
  });
  it('says when NPAN disagrees with the panels in the file', () => {
    expect(parse(header(2) + bottom).message).toBe('bad.gdf: NPAN (line 4) is 2 but the file holds 1 complete panels. Fix NPAN or the panel list.');
    expect(parse(header(1) + bottom.split('\n').slice(0, 3).join('\n')).message).toBe('bad.gdf: NPAN (line 4) is 1 but the file holds 0 complete panels and 9 of the 12 numbers of panel 1 (from line 5): the file looks truncated. Fix NPAN or the panel list.');
    const extra = parse(header(1) + bottom + '\n' + row(0, 0, -1));
    expect(extra.message).toBe('bad.gdf, line 9: more numbers than NPAN = 1 panels (line 4) hold: the file has more panels than NPAN says, or NPAN is wrong.');
  });
  it('names the line of a zero-area panel', () => {
    const box = writeGdf(boxMesh(2, 2, 1, 1)).split('\n');
    // Panel 3 starts on line 5 + 2·4 = 13: collapse it onto its first vertex.
    for (let k = 13; k <= 15; k++) box[k] = box[12]!;
    const error = thrown(() => parseGdf(box.join('\n'), { fileName: 'bad.gdf' }), MeshError);
    expect(error.code).toBe('mesh.zero-area');
    expect(error.line).toBe(13);
    expect(error.panel).toBe(2);
    expect(error.message).toBe('bad.gdf, line 13: panel 3 has zero area (0.00e+0 m²): its vertices coincide or lie on one line. Remove the panel or fix its vertices.');
  });
  it('names the line of a panel above the waterline', () => {
    const text = writeGdf(boxMesh(2, 2, 1, 1)).replace(/^ 1\.00000000E\+0 {2}1\.00000000E\+0  0\.00000000E\+0$/m, ' 1.00000000E+0  1.00000000E+0  2.50000000E-1');
    const error = thrown(() => parseGdf(text, { fileName: 'bad.gdf' }), MeshError);
    expect(error.code).toBe('mesh.above-waterline');
    expect(error.message).toBe('bad.gdf, line 33: panel 8 reaches z = 0.25 m, above the waterline z = 0 (tolerance 1.00e-4 m). A hull mesh holds the wetted surface only: cut it at z = 0 (read the file with { clipAtWaterline: true } or call clipAtWaterline(mesh); a lid for irregular-frequency removal is given separately), or check the vertical origin of the file.');
    // Panel 8 is the first panel (lines 33..36) that has the raised vertex.
    expect(text.split('\n').slice(32, 36).some((line) => line.endsWith('2.50000000E-1'))).toBe(true);
    expect(text.split('\n').slice(4, 32).some((line) => line.endsWith('2.50000000E-1'))).toBe(false);
  });
  it('detects normals pointing into the hull and offers flipNormals', () => {
    const inward = writeGdf(flipNormals(boxMesh(2, 2, 1, 1)));
    const error = thrown(() => parseGdf(inward, { fileName: 'inward.gdf' }), MeshError);
    expect(error.code).toBe('mesh.inward-normals');
    expect(error.line).toBe(5);
    expect(error.message).toBe("inward.gdf, line 5: the normals point into the hull: the volume enclosed by the panels and the waterplane is -4 m³, negative. Number every panel's vertices counter-clockwise seen from the water (normals out of the body), or read the file with { flipNormals: true } or call flipNormals(mesh).");
    const fixed = parseGdf(inward, { flipNormals: true });
    expect(meshHydrostatics(fixed).volume).toBeCloseTo(4, 12);
    expect(meshHydrostatics(flipNormals(flipNormals(fixed))).volume).toBeCloseTo(4, 12);
  });
  it('names the lines of a panel given twice', () => {
    const lines = writeGdf(boxMesh(2, 2, 1, 1)).split('\n');
    // Panel 3 (lines 13..16) again at the end, its vertices in another cyclic order.
    const again = [...lines.slice(13, 16), lines[12]!];
    const text = [...lines.slice(0, 3), '13   NPAN', ...lines.slice(4).filter((l) => l !== ''), ...again].join('\n');
    const error = thrown(() => parseGdf(text, { fileName: 'bad.gdf' }), MeshError);
    expect(error.code).toBe('mesh.duplicate-panel');
    expect(error.message).toBe('bad.gdf, line 53: panel 13 has the same vertices as panel 3 (line 13): a panel given twice counts twice. Remove one of them.');
  });
  it('names the line of one panel numbered the other way round', () => {
    const lines = writeGdf(boxMesh(2, 2, 1, 2)).split('\n');
    // Reverse the vertex order of panel 6 (lines 25..28).
    const reversed = lines.slice(24, 28).reverse();
    lines.splice(24, 4, ...reversed);
    const error = thrown(() => parseGdf(lines.join('\n'), { fileName: 'bad.gdf' }), MeshError);
    expect(error.code).toBe('mesh.inconsistent-normals');
    expect(error.message).toBe('bad.gdf, line 25: panel 6 is numbered the other way round from its neighbours (its normal points into the hull): reverse the order of its vertices.');
  });
});
