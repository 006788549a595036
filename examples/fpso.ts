/**
 * Seed paper Sect. 5.7 — FPSO in regular waves from BEM RAOs: the FPSO (a box of Table 1's dimensions) on an
 * ocean whose wave is the one driving the motions; sliders for wave amplitude (5 values), period (30 values) and
 * heading (25 values, every 15°); 6-DOF plots, and the verification of the paper: the plotted amplitude next
 * to RAO × A from the `.4` file. Users can upload their own WAMIT files or RAO table.
 */
import { parseWamit4, parseWamitHst, type RaoTable, raoTableFromWamit4, TransferGrid } from 'vessel-hydro';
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

/** The data animated: the table, the hulls it moves, where it came from and whose geometry is drawn. */
interface Source {
  table: RaoTable;
  hulls: BemHull[];
  label: string;
  /** `case`: the FPSO's (its own data, or coefficients whose .hst is the FPSO's); `file`: a mass .json's dimensions; `unknown`: none in the files. */
  geometry: 'case' | 'file' | 'unknown';
}

/** Colour of the stand-in hull drawn when the files carry no geometry. */
const STAND_IN_COLOR = '#8aa0b8';

const warnings: string[] = [];
let properties: BemMassProperties | undefined;
/** Restoring of the FPSO case (fpso.hst), to tell whether uploaded coefficients are the FPSO's. */
let caseRestoring: Float64Array | undefined;
let source: Source | undefined;

/** The `.4` of the FPSO alone (Capytaine), shown until the user uploads other data. */
async function bemSource(): Promise<Source> {
  const texts = await loadCaseTexts('fpso');
  properties = parseMassProperties(JSON.parse(texts.json) as unknown, 'fpso.json');
  caseRestoring = parseWamitHst(texts.hst, { fileName: 'fpso.hst' }).restoring;
  const onWarning = (w: { message: string }): void => {
    if (!warnings.includes(w.message)) warnings.push(w.message);
  };
  const table = raoTableFromWamit4(parseWamit4(texts['4']!, { fileName: 'fpso.4' }), { onWarning });
  return { table, hulls: hullsOf(properties.bodies, 1), label: 'fpso.4 (Capytaine, FPSO alone, no mooring)', geometry: 'case' };
}

/**
 * Warnings of the table's grid for the wave shown (period off the table, heading off or between far-apart
 * headings): a fresh TransferGrid on the table's axes, so each build reports the current wave, not only the first.
 */
function waveWarnings(table: RaoTable, periodS: number, headingDeg: number): string[] {
  const found: string[] = [];
  const probe = new TransferGrid(table, { owner: 'RAO table', code: 'rao', quantity: 'RAO', onWarning: (w) => found.push(w.message) });
  probe.interpolateInto(new Float64Array(table.periods.length * table.headings.length), (2 * Math.PI) / periodS, (headingDeg * Math.PI) / 180, new Float64Array(1));
  return found;
}

/** What the page says about the geometry drawn. */
function geometryNote(s: Source): string {
  if (s.geometry === 'unknown') return `Geometry: the uploaded files carry none — the grey hull is a stand-in of the FPSO's size, not the body of these RAOs.`;
  if (s.geometry === 'file') return 'Geometry: the dimensions of the uploaded mass .json.';
  return '';
}
let lastReport: UploadReport | null = null;
/** The warnings shown for the current wave and data. */
let currentWarnings: string[] = [];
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
      const result = await readUpload(files, { fallbackMass: { mass: assembleMassMatrix(properties!.bodies), caseName: 'fpso.json', restoring: caseRestoring! } });
      // Everything validated: only now replace the running data. The FPSO is drawn only for the FPSO's coefficients.
      const geometry: Source['geometry'] = result.bodies ? 'file' : result.report.massSource?.startsWith('fpso.json') ? 'case' : 'unknown';
      const hulls = hullsOf(result.bodies, result.table.dofCount / 6).map((h) => (geometry === 'unknown' ? { ...h, color: STAND_IN_COLOR } : h));
      source = { table: result.table, hulls, label: `${result.report.files.join(', ')} (uploaded)`, geometry };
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
    const loud = [...waveWarnings(source.table, p.wavePeriod, p.waveHeadingDeg), geometryNote(source)].filter((t) => t !== '');
    currentWarnings = loud;
    status.warning(loud.length > 0 ? `⚠ ${loud.join(' ⚠ ')}` : warnings.length > 0 ? `Note: ${warnings[warnings.length - 1]}` : '');
    return { table: source.table, hulls: source.hulls, record: { interval: 1 / 20, capacity: 2400 } };
  },
  frame(sc, _dt, ctx) {
    ctx.viewer.sync.update({ time: sc.time, poses: sc.poses });
  },
  hook: (ctx) => ({
    /** Report of the last accepted upload. */
    uploadReport: () => lastReport,
    /** The warnings shown for the current wave and data (heading or period off the table, geometry not the data's). */
    dataWarnings: () => [...currentWarnings],
    /** Whose geometry is drawn: `case`, `file` or `unknown` (a stand-in). */
    geometry: () => source?.geometry ?? null,
    /** The wave as the model uses it and the time of the last change [s]. */
    state: () => ({ changedAt: ctx.rao.changedAt, omega: ctx.rao.motion!.omega, dofs: DOF_NAMES }),
  }),
});
