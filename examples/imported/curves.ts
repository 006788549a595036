/**
 * RAO curves for the plots of the RAO explorer (seed paper Figs. 11 and 12): amplitude and phase against period
 * for one DOF of one body at one heading of a {@link RaoTable}.
 */
import { cabs, carg, VesselHydroError, type RaoTable } from 'vessel-hydro';

/** DOF names in CONVENTIONS.md order. */
export const DOF_NAMES = ['surge', 'sway', 'heave', 'roll', 'pitch', 'yaw'] as const;
/** One of {@link DOF_NAMES}. */
export type DofName = (typeof DOF_NAMES)[number];

/** Amplitude unit shown for a DOF: m/m for translations, deg/m for rotations. */
export function amplitudeUnit(dof: number): string {
  return dof % 6 >= 3 ? 'deg/m' : 'm/m';
}

/** An RAO curve: periods [s] ascending, amplitude per metre of wave (m/m or deg/m) and phase lead [deg]. */
export interface RaoCurve {
  periods: number[];
  amplitude: number[];
  /** Phase lead arg ξ in degrees, (−180, 180], relative to the wave crest at the earth origin (e^{+iωt}). */
  phaseDeg: number[];
}

/**
 * Index of `headingDeg` among the table's headings (tolerance 1e-6 rad, 360° ≡ 0°).
 * @throws RangeError naming the headings on file when it is not one of them
 */
export function headingIndex(table: Pick<RaoTable, 'headings'>, headingDeg: number): number {
  const target = (headingDeg * Math.PI) / 180;
  const twoPi = 2 * Math.PI;
  for (let i = 0; i < table.headings.length; i++) {
    const d = Math.abs(((((table.headings[i]! - target) % twoPi) + 3 * Math.PI) % twoPi) - Math.PI);
    if (d < 1e-6) return i;
  }
  const onFile = Array.from(table.headings, (h) => ((h * 180) / Math.PI).toFixed(0)).join(', ');
  throw new VesselHydroError('rao.heading-not-found', `heading ${headingDeg}° is not in the RAO table (headings on file: ${onFile}°).`, { field: 'headingDeg' });
}

/** Curve of global DOF `dof` (6·body + local DOF) at `headingDeg` over all periods of `table`. */
export function raoCurve(table: RaoTable, dof: number, headingDeg: number): RaoCurve {
  const ih = headingIndex(table, headingDeg);
  const scale = dof % 6 >= 3 ? 180 / Math.PI : 1;
  const periods: number[] = [];
  const amplitude: number[] = [];
  const phaseDeg: number[] = [];
  for (let ip = 0; ip < table.periods.length; ip++) {
    const value = table.value(ip, ih, dof);
    periods.push(table.periods[ip]!);
    amplitude.push(cabs(value) * scale);
    phaseDeg.push((carg(value) * 180) / Math.PI);
  }
  return { periods, amplitude, phaseDeg };
}
