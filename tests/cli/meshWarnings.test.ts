// The command's mesh reading passes the readers' warnings on (issue 25: a real third-party .gdf, HAMS's
// marin_semi_low.gdf, ends with a zero line after its panels; it is read, and the command says so on stderr).
import { describe, it, expect } from 'vitest';
import { readFileSync } from 'node:fs';
import { resolve } from 'node:path';
import { readMesh } from '../../cli/bodies.js';
import type { HydroWarning } from '../../src/index.js';

const file = resolve(import.meta.dirname, '../fixtures/external/hams-marin-semi/marin_semi_low.gdf');

describe('vessel-hydro bem: mesh reader warnings', () => {
  it('marin_semi_low.gdf is read, and its trailing zero line is a warning naming the file', () => {
    const warnings: HydroWarning[] = [];
    const mesh = readMesh(file, readFileSync(file), (w) => warnings.push(w));
    expect(mesh.panelCount).toBeGreaterThan(1000);
    // (it also has hanging vertices, which the reader reports as mesh.open-edges: not this test's point)
    const trailing = warnings.filter((w) => w.code === 'gdf.trailing-zeros');
    expect(trailing).toHaveLength(1);
    expect(trailing[0]!.message).toMatch(/^marin_semi_low\.gdf, .*zeros after the \d+ panels NPAN announces/);
  });

  it('the same file with its trailing zero removed reads without that warning', () => {
    const text = readFileSync(file, 'utf8').replace(/\s+0\s*$/, '\n');
    const warnings: HydroWarning[] = [];
    readMesh(file, Buffer.from(text), (w) => warnings.push(w));
    expect(warnings.map((w) => w.code)).not.toContain('gdf.trailing-zeros');
    expect(warnings.map((w) => w.code)).toContain('mesh.open-edges');
  });
});
