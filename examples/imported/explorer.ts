/**
 * Case logic of the RAO explorer (seed paper Sect. 5.6, Figs. 11 and 12): heave, roll and pitch RAOs of the
 * FPSO or the Suezmax, isolated and side by side, for the headings 150° and 210°, with or without the external
 * stiffness (FPSO spread mooring; side by side also the hawsers and fenders) — all solved by the library from
 * the `.1`/`.3`/`.hst` coefficients.
 */
import type { RaoTable } from 'vessel-hydro';
import { raoCurve, type RaoCurve } from './curves.js';
import { DEFAULT_MOORING } from './design.js';
import { bodyIndex, buildModel, solveModel, type OffloadingCases } from './models.js';
import { buildSpreadMooring, type SpreadMooring } from './spreadMooring.js';

/** Headings of the figures [deg]: 150° (FPSO sheltered by the Suezmax) and 210° (Suezmax sheltered). */
export const EXPLORER_HEADINGS_DEG = [150, 210] as const;
/** Plotted DOFs (local index 2 heave, 3 roll, 4 pitch). */
export const EXPLORER_DOFS = [2, 3, 4] as const;

/** GUI values of the explorer. */
export interface ExplorerParams {
  /** Vessel whose RAOs are shown. */
  vessel: 'FPSO' | 'Suezmax';
  /** Include Cᴱ (mooring; side by side also hawsers and fenders). */
  mooring: boolean;
  /** Mooring pretension per line [kN]. */
  pretensionKN: number;
  /** Unstretched line length [m]. */
  lineLength: number;
  /** Number of mooring lines (multiple of 4). */
  lineCount: number;
  /** Viscous roll damping [% of critical] added to every body. */
  rollDampingPercent: number;
}

/** Explorer defaults: the FPSO, mooring on, the design's mooring, 3 % roll damping. */
export const DEFAULT_EXPLORER: ExplorerParams = {
  vessel: 'FPSO',
  mooring: true,
  pretensionKN: DEFAULT_MOORING.pretensionKN,
  lineLength: DEFAULT_MOORING.lineLength,
  lineCount: DEFAULT_MOORING.lineCount,
  rollDampingPercent: 0,
};

/** One plotted series. */
export interface ExplorerSeries {
  /** Legend text, e.g. `side by side 150°, moored`. */
  label: string;
  configuration: 'isolated' | 'side-by-side';
  headingDeg: number;
  /** True when Cᴱ was included. */
  moored: boolean;
  /** Curves by local DOF (2 heave, 3 roll, 4 pitch). */
  curves: Record<number, RaoCurve>;
}

/** All series for one set of explorer parameters, and the mooring that was solved. */
export interface ExplorerResult {
  series: ExplorerSeries[];
  mooring: SpreadMooring | null;
  /** Model descriptions, for the page. */
  models: string[];
  /** RAO tables of the vessel alone and side by side, with Cᴱ when `mooring` is on (for a preview in waves). */
  tables: { isolated: RaoTable; sideBySide: RaoTable };
}

/**
 * Solves the isolated and side-by-side models of the chosen vessel at 150° and 210°, with Cᴱ when `mooring` is
 * on; with `mooring` on, the unmoored side-by-side curves are added as references (drawn dashed).
 * Isolated hulls are symmetric port–starboard, so 150° and 210° give the same amplitudes; the isolated curve
 * is shown at 150° only.
 */
export function explorerSeries(cases: OffloadingCases, params: ExplorerParams): ExplorerResult {
  const mooring = params.mooring ? buildSpreadMooring(params) : null;
  const isFpso = params.vessel === 'FPSO';
  const isolatedCase = isFpso ? cases.fpso : cases.suezmax;
  const out: ExplorerSeries[] = [];
  const models: string[] = [];
  const collect = (configuration: ExplorerSeries['configuration'], moored: boolean, headings: readonly number[]): RaoTable => {
    const bemCase = configuration === 'isolated' ? isolatedCase : cases.sideBySide;
    const model = buildModel(bemCase, {
      mooring: moored ? mooring : null,
      hawsers: moored,
      rollDampingPercent: params.rollDampingPercent,
    });
    models.push(model.description);
    const table = solveModel(model);
    const body = Math.max(0, bodyIndex(bemCase, isFpso ? 'fpso' : 'suezmax'));
    for (const headingDeg of headings) {
      const curves: Record<number, RaoCurve> = {};
      for (const dof of EXPLORER_DOFS) curves[dof] = raoCurve(table, 6 * body + dof, headingDeg);
      const place = configuration === 'isolated' ? 'isolated' : `side by side ${headingDeg}°`;
      const label = `${place}${moored ? (configuration === 'isolated' && !isFpso ? ' (not moored)' : ', with Cᴱ') : ''}`;
      out.push({ label, configuration, headingDeg, moored, curves });
    }
    return table;
  };
  const isolated = collect('isolated', params.mooring, [EXPLORER_HEADINGS_DEG[0]]);
  const sideBySide = collect('side-by-side', params.mooring, EXPLORER_HEADINGS_DEG);
  if (params.mooring) collect('side-by-side', false, EXPLORER_HEADINGS_DEG);
  return { series: out, mooring, models, tables: { isolated, sideBySide } };
}
