// tools/operability.mjs: with --out the CSV goes to the file only (stdout stays empty for pipes), with the file's
// name on stderr; the table has the header and one row per cell.
import { describe, expect, it } from 'vitest';
import { spawnSync } from 'node:child_process';
import { mkdtempSync, readFileSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join, resolve } from 'node:path';

const root = resolve(import.meta.dirname, '../..');

describe('tools/operability.mjs', () => {
  it('writes the CSV to --out and nothing to stdout', () => {
    const dir = mkdtempSync(join(tmpdir(), 'vessel-hydro-operability-'));
    try {
      const out = join(dir, 'table.csv');
      const r = spawnSync(process.execPath, ['tools/operability.mjs', '--hs', '1', '--tp', '8', '--heading', '180', '--duration', '10', '--workers', '1', '--out', out], { cwd: root, encoding: 'utf8' });
      expect(r.status, r.stderr).toBe(0);
      expect(r.stdout).toBe('');
      expect(r.stderr).toContain(`wrote ${out} (1 cells)`);
      const lines = readFileSync(out, 'utf8').trim().split('\n');
      expect(lines[0]).toBe('hs_m,tp_s,heading_deg,max_hawser_tension_kN,max_fender_load_kN,allowed_kN,go,elapsed_s');
      expect(lines).toHaveLength(2);
      expect(lines[1]).toMatch(/^1,8,180,\d+\.\d,\d+\.\d,1500,[01],\d+\.\d\d$/);
    } finally {
      rmSync(dir, { recursive: true, force: true });
    }
  }, 120_000);
});
