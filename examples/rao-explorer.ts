/**
 * Seed paper Sect. 5.6 — RAO explorer: heave, roll and pitch RAOs (amplitude and phase against period) of the
 * FPSO or the Suezmax, isolated and side by side, for waves from 150° and 210° (the paper's Figs. 11 and 12),
 * solved live by the library's coupled solver (Eq. 5) from the Capytaine `.1`/`.3`/`.hst` files, with the
 * external stiffness Cᴱ of the library's own mooring lines and hawsers. Every slider re-solves the curves.
 */
import { clockParams, createBemCasePage, fpsoHull, mooringParams, notePanel, suezmaxHull, waveParams, type BemCasePageContext } from './imported/bemCasePage.js';
import { amplitudeUnit, DOF_NAMES } from './imported/curves.js';
import { loadCaseTexts } from './imported/data.js';
import { POLYESTER_DIAMETER, POLYESTER_EA, WATER_DEPTH, polyesterWeightInWater } from './imported/design.js';
import { DEFAULT_EXPLORER, EXPLORER_DOFS, explorerSeries, type ExplorerResult } from './imported/explorer.js';
import { loadBemCase, type OffloadingCases } from './imported/models.js';
import type { ChartCurve } from './imported/raoChart.js';
import { spreadMooringStiffness } from './imported/spreadMooring.js';

const PREVIEW = 'Preview in a regular wave';
const params = {
  vessel: { value: DEFAULT_EXPLORER.vessel, options: ['FPSO', 'Suezmax'], label: 'Vessel shown' },
  mooring: { value: DEFAULT_EXPLORER.mooring, label: 'Mooring + hawsers (Cᴱ)' },
  ...mooringParams(),
  preview: { value: 'side by side', options: ['isolated', 'side by side'], label: 'Preview configuration', folder: PREVIEW },
  ...waveParams({ periodMin: 4, heading: [150, 210, 60], folder: PREVIEW }),
  ...clockParams(PREVIEW),
};
type Ctx = BemCasePageContext<typeof params>;
type Values = Ctx['controls']['params'];

/** Parameters of the preview only: they move the hulls, the RAO curves stay. */
const PREVIEW_ONLY: readonly string[] = ['preview', 'waveAmplitude', 'wavePeriod', 'waveHeadingDeg'];
const COLORS = { isolated: '#111111', 150: '#1f5fbf', 210: '#c62828' } as const;
const DESIGN_NOTE =
  `Polyester D = ${POLYESTER_DIAMETER} m: EA = 1.09e9·D² = ${(POLYESTER_EA / 1e6).toFixed(1)} MN, ` +
  `weight in water ${polyesterWeightInWater().toFixed(1)} N/m. Water depth ${WATER_DEPTH} m, our choice (the BEM data is for ` +
  'infinite depth; at 1000 m k·h > 4.4 for every period up to 30 s). Four clusters at ±45° off bow and stern, fairleads on the side ' +
  'shell 2 m above the keel. Side by side, Cᴱ also holds 4 hawsers and 4 fenders.';

let cases: OffloadingCases | undefined;
let result: ExplorerResult | null = null;
let status: { solved: (t: string) => void; error: (t: string) => void; preview: (t: string) => void; mooring: (t: string) => void } | undefined;

async function loadCases(): Promise<OffloadingCases> {
  const [fpso, suezmax, sideBySide] = await Promise.all([loadCaseTexts('fpso'), loadCaseTexts('suezmax'), loadCaseTexts('side-by-side')]);
  return { fpso: loadBemCase('fpso', fpso), suezmax: loadBemCase('suezmax', suezmax), sideBySide: loadBemCase('side-by-side', sideBySide) };
}

/** Solves every model of the figure and draws its curves; an impossible mooring keeps the previous curves. */
function draw(p: Values, ctx: Ctx): void {
  const started = performance.now();
  let next: ExplorerResult;
  try {
    next = explorerSeries(cases!, p);
  } catch (e) {
    status!.error(e instanceof Error ? e.message : String(e));
    return;
  }
  status!.error('');
  result = next;
  for (const dof of EXPLORER_DOFS) {
    const name = DOF_NAMES[dof]!;
    const toCurves = (key: 'amplitude' | 'phaseDeg'): ChartCurve[] =>
      next.series.map((s) => ({
        label: s.label,
        color: s.configuration === 'isolated' ? COLORS.isolated : COLORS[s.headingDeg as 150 | 210],
        dashed: p.mooring && !s.moored,
        x: s.curves[dof]!.periods,
        y: s.curves[dof]![key],
      }));
    ctx.charts.get(`${name}-amplitude`)!.setCurves(toCurves('amplitude'));
    ctx.charts.get(`${name}-phase`)!.setCurves(toCurves('phaseDeg'));
  }
  status!.solved(`${p.vessel}: ${next.models.length} models solved in ${(performance.now() - started).toFixed(0)} ms — ${[...new Set(next.models)].join(' | ')}`);
  status!.mooring(next.mooring ? mooringSummary(next) : 'Cᴱ off: potential flow and hydrostatics only (the BEM .4 case).');
}

function mooringSummary(next: ExplorerResult): string {
  const m = next.mooring!;
  const k = spreadMooringStiffness(m);
  const ref = m.reference;
  return `${m.lines.length} lines, anchors ${m.horizontalSpan.toFixed(0)} m from the fairleads, ${ref.profileType} profile, ` +
    `H = ${(ref.fairleadHorizontal / 1e3).toFixed(0)} kN, V = ${(ref.fairleadVertical / 1e3).toFixed(0)} kN. ` +
    `Cᴱ diagonal: surge ${(k[0]![0]! / 1e3).toFixed(1)} kN/m, sway ${(k[1]![1]! / 1e3).toFixed(1)} kN/m, heave ${(k[2]![2]! / 1e3).toFixed(1)} kN/m, ` +
    `roll ${(k[3]![3]! / 1e6).toFixed(0)} MN·m/rad, pitch ${(k[4]![4]! / 1e6).toFixed(0)} MN·m/rad, yaw ${(k[5]![5]! / 1e6).toFixed(0)} MN·m/rad.`;
}

void createBemCasePage({
  title: 'RAO explorer: FPSO and Suezmax side by side (Sect. 5.6)',
  guiTitle: 'RAO explorer',
  description:
    'RAOs solved in the page from the Capytaine .1/.3/.hst files (infinite depth) with Eq. 5. Black: vessel alone; blue: side by side, waves from 150° (FPSO sheltered); red: 210° (Suezmax sheltered). With Cᴱ on, dashed = side by side without Cᴱ. Phase = lead on the wave crest at the earth origin.',
  params,
  camera: { cameraPosition: [-360, -560, 230], target: [0, -30, -10], far: 8000 },
  ocean: { size: 1400, segments: 140 },
  bodyClass: 'bem-explorer-page',
  reset: false,
  closedFolders: [PREVIEW],
  plot: [{
    title: 'Preview: motions of the vessel shown',
    series: [
      { channel: 'shown.heave', label: 'heave', unit: 'm', color: '#1f5fbf' },
      { channel: 'shown.roll', label: 'roll', unit: 'deg', scale: 180 / Math.PI, color: '#c62828' },
      { channel: 'shown.pitch', label: 'pitch', unit: 'deg', scale: 180 / Math.PI, color: '#2e7d32' },
    ],
    windowSeconds: 40,
    height: 120,
  }],
  charts: EXPLORER_DOFS.flatMap((dof) => {
    const name = DOF_NAMES[dof]!;
    return [
      { key: `${name}-amplitude`, title: `${name} amplitude`, unit: amplitudeUnit(dof), testId: `chart-${name}-amplitude` },
      { key: `${name}-phase`, title: `${name} phase (lead)`, unit: 'deg', testId: `chart-${name}-phase` },
    ];
  }),
  panels(ctx) {
    const mooring = notePanel('Mooring design (Table 2; our choices)', ['', DESIGN_NOTE]);
    status = { solved: ctx.hud.addStatus('Loading the BEM files…'), error: ctx.hud.addStatus(''), preview: ctx.hud.addStatus(''), mooring: mooring.set[0]! };
    return [mooring.element];
  },
  async build(changed, p, ctx) {
    cases ??= await loadCases();
    if (changed.some((k) => !PREVIEW_ONLY.includes(k))) draw(p, ctx);
    if (!result) return undefined;
    // The preview in a regular wave: the configuration shown, moving with the RAOs just solved.
    status!.preview(`Preview: ${p.preview}, ${p.wavePeriod} s, ${p.waveHeadingDeg}°`);
    const shownFpso = p.vessel === 'FPSO';
    if (p.preview !== 'side by side') return { table: result.tables.isolated, hulls: [shownFpso ? fpsoHull('shown') : suezmaxHull('shown', [0, 0, 0])] };
    return { table: result.tables.sideBySide, hulls: [fpsoHull(shownFpso ? 'shown' : 'other'), suezmaxHull(shownFpso ? 'other' : 'shown')] };
  },
  frame(sc, _dt, ctx) {
    ctx.viewer.sync.update({ time: sc.time, poses: sc.poses });
  },
  hook: () => ({
    /** The RAO curves shown: per series label, per DOF, periods [s], amplitude (m/m or deg/m) and phase [deg]. */
    curves: () =>
      (result?.series ?? []).map((s) => ({
        label: s.label,
        configuration: s.configuration,
        headingDeg: s.headingDeg,
        moored: s.moored,
        curves: Object.fromEntries(EXPLORER_DOFS.map((dof) => [DOF_NAMES[dof], s.curves[dof]])),
      })),
  }),
});
