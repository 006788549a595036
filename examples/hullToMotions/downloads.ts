/**
 * Download links of the hull-to-motions page: the WAMIT files of the last result (`writeWamit`: .1 with the ω = 0 / ∞
 * rows, .3, .hst with the restoring of the bodies' current mass properties; `writeWamit4`: the .4 RAOs shown;
 * `writeWamitMmx`: the mass and external matrices they were computed with) and each body's mesh as solved
 * (`writeGdf`, earth frame), as blob URLs (one link per file, `shared/download.ts`; old URLs revoked on each result).
 */
import { writeGdf, writeWamit, writeWamit4, writeWamitMmx, type HydroDatabase, type MmxMatrices, type PanelMesh, type RaoTable } from 'vessel-hydro';
import { DownloadLinkList } from '../shared/download.js';
import { createPanel, type Panel } from '../shared/panels.js';

/** The download panel. */
export class DownloadLinks {
  readonly panel: Panel = createPanel('Download (WAMIT format)');
  private readonly list = document.createElement('div');
  private readonly links = new DownloadLinkList();
  private texts: Record<string, string> | null = null;

  constructor() {
    this.list.dataset.testid = 'downloads';
    this.list.textContent = 'Solve first: the files of the result appear here.';
    this.list.style.display = 'flex';
    this.list.style.flexWrap = 'wrap';
    this.list.style.gap = '4px 12px';
    this.panel.body.appendChild(this.list);
  }

  /**
   * Replaces the links with the files of `db`, the RAOs `raos` and the `matrices` they were computed with, named
   * `<baseName>.<ext>`, and one `<name>.gdf` per body mesh.
   */
  set(baseName: string, db: HydroDatabase, raos: RaoTable, matrices: MmxMatrices, meshes: readonly { name: string; mesh: PanelMesh }[]): void {
    const files: Record<string, string> = {};
    for (const [ext, text] of Object.entries(writeWamit(db)) as [string, string | undefined][]) if (text !== undefined) files[`${baseName}.${ext}`] = text;
    files[`${baseName}.4`] = writeWamit4(raos);
    files[`${baseName}.mmx`] = writeWamitMmx(matrices, baseName);
    for (const { name, mesh } of meshes) files[`${name}.gdf`] = writeGdf(mesh);
    this.texts = files;
    const testId = (name: string): string => `download-${name.startsWith(`${baseName}.`) ? name.slice(baseName.length + 1) : name}`;
    this.list.replaceChildren(...this.links.replace(Object.entries(files).map(([name, text]) => ({ name, text, testId: testId(name) }))));
  }

  /** The texts of the files offered, by file name, or null before the first result. */
  files(): Record<string, string> | null {
    return this.texts ? { ...this.texts } : null;
  }
}
