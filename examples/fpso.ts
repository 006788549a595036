/**
 * Seed paper Sect. 5.7 — FPSO in regular waves from BEM RAOs: the FPSO (a box of Table 1's dimensions) on an
 * ocean whose wave is the one driving the motions; sliders for wave amplitude (5 values), period (30 values) and
 * heading (25 values, every 15°); 6-DOF plots, and the verification of the paper: the plotted amplitude next
 * to RAO × A from the `.4` file. Users can upload their own WAMIT files or RAO table.
 */
import { parseWamit4, type RaoTable, raoTableFromWamit4 } from 'vessel-hydro';
import { DOF_NAMES } from './imported/curves.js';
import { loadCaseTexts } from './imported/data.js';
import { clockParams, createBemCasePage, type BemHull, hullsOf, waveParams } from './imported/bemCasePage.js';
import { assembleMassMatrix, parseMassProperties, type BemMassProperties } from './imported/massProperties.js';
import { readUpload, type UploadReport } from './imported/upload.js';

const params = {
  ...waveParams({ periodMin: 1, heading: [0, 360, 15], folder: 'Wave' }),
  ...clockParams(),
};

const DEG = 180 / Math.PI;
const COLORS = ['#1f5fbf', '#2e7d32', '#c62828'];

/** The data animated: the table, the hulls it moves and where it came from. */
interface Source {
  table: RaoTable;
  hulls: BemHull[];
  label: string;
}

const warnings: string[] = [];
let properties: BemMassProperties | undefined;
let source: Source | undefined;

/** The `.4` of the FPSO alone (Capytaine), shown until the user uploads other data. */
async function bemSource(): Promise<Source> {
  const texts = await loadCaseTexts('fpso');
  properties = parseMassProperties(JSON.parse(texts.json) as unknown, 'fpso.json');
  const onWarning = (w: { message: string }): void => {
    if (!warnings.includes(w.message)) warnings.push(w.message);
  };
  const table = raoTableFromWamit4(parseWamit4(texts['4']!, { fileName: 'fpso.4' }), { onWarning });
  return { table, hulls: hullsOf(properties.bodies, 1), label: 'fpso.4 (Capytaine, FPSO alone, no mooring)' };
}
let lastReport: UploadReport | null = null;
let status: { source: (text: string) => void; warning: (text: string) => void } | undefined;

void createBemCasePage({
  title: 'FPSO in regular waves from BEM RAOs (Sect. 5.7)',
  guiTitle: 'FPSO in regular waves',
  description: 'Motions x(t) = A·|ξ|·cos(ωt + arg ξ) from the RAO table; the ocean shows the same wave. Between BEM periods ξ is interpolated linearly in ω on (Re, Im).',
  params,
  camera: { cameraPosition: [-420, -300, 160], target: [40, 60, -10], far: 8000 },
  ocean: { size: 1400, segments: 140 },
  plot: [
    { title: 'FPSO translations', series: (['surge', 'sway', 'heave'] as const).map((d, i) => ({ channel: `FPSO.${d}`, label: d, unit: 'm', color: COLORS[i]! })), windowSeconds: 40, height: 170 },
    { title: 'FPSO rotations', series: (['roll', 'pitch', 'yaw'] as const).map((d, i) => ({ channel: `FPSO.${d}`, label: d, unit: 'deg', scale: DEG, color: COLORS[i]! })), windowSeconds: 40, height: 170 },
  ],
  verification: { body: 'FPSO', title: 'Verification: plotted amplitude vs RAO × A' },
  upload: {
    label: 'Upload WAMIT files or an RAO table',
    async onFiles(files, ctx) {
      const result = await readUpload(files, { fallbackMass: { mass: assembleMassMatrix(properties!.bodies), caseName: 'fpso.json' } });
      // Everything validated: only now replace the running data.
      source = { table: result.table, hulls: hullsOf(result.bodies, result.table.dofCount / 6), label: `${result.report.files.join(', ')} (uploaded)` };
      await ctx.reload();
      lastReport = result.report;
      return result.report.summary;
    },
  },
  async build(_changed, p, ctx) {
    source ??= await bemSource();
    status ??= { source: ctx.hud.addStatus(''), warning: ctx.hud.addStatus('') };
    const { periods } = source.table;
    const [first, last] = [periods[0]!, periods[periods.length - 1]!];
    const inRange = p.wavePeriod >= first - 1e-9 && p.wavePeriod <= last + 1e-9;
    status.source(`Data: ${source.label}. ${inRange ? '' : `T = ${p.wavePeriod} s is outside the table's periods (${first.toFixed(1)}–${last.toFixed(1)} s): ξ is held at the nearest period.`}`);
    status.warning(warnings.length > 0 ? `Note: ${warnings[warnings.length - 1]}` : '');
    return { table: source.table, hulls: source.hulls, record: { interval: 1 / 20, capacity: 2400 } };
  },
  frame(sc, _dt, ctx) {
    ctx.viewer.sync.update({ time: sc.time, poses: sc.poses });
  },
  hook: (ctx) => ({
    /** Report of the last accepted upload. */
    uploadReport: () => lastReport,
    /** The wave as the model uses it and the time of the last change [s]. */
    state: () => ({ changedAt: ctx.rao.changedAt, omega: ctx.rao.motion!.omega, dofs: DOF_NAMES }),
  }),
});
