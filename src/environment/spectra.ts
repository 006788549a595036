/**
 * Wave spectra (JONSWAP, Pierson–Moskowitz, Bretschneider, user tables) and cos^{2s} directional
 * spreading. Spectral densities are one-sided, per rad/s: S(ω) [m²·s/rad], with m_n = ∫ ωⁿ S(ω) dω and
 * Hs = 4√m0.
 */
import { VesselHydroError } from '../errors.js';
import type { WarningHandler } from '../warnings.js';
import { bracketIndex } from '../math/interpolate.js';
import { defaultEnvironment, type Environment } from './environment.js';

/** Thrown for an invalid spectrum or spreading parameter or table; the message names the value and the fix. */
export class SpectrumError extends VesselHydroError {
  /**
   * Creates the error with its message (name `SpectrumError`, code `spectrum.invalid`) and the offending option:
   * `field` when given, else the parameter the message names first (`jonswap: gamma must …` gives `gamma`,
   * `IrregularSea: omega[3] = …` gives `omega[3]`).
   */
  constructor(message: string, field?: string) {
    const named = field ?? /^[^:]+: ([A-Za-z]\w*(?:\[\d+\])?) (?:=|must|has|is) /.exec(message)?.[1];
    super('spectrum.invalid', message, named === undefined ? {} : { field: named });
    this.name = 'SpectrumError';
  }
}

/** A one-sided wave spectrum S(ω) per rad/s. */
export interface WaveSpectrum {
  /** `'jonswap'`, `'bretschneider'` or `'table'` (free text for user implementations). */
  readonly kind: string;
  /** Nominal significant wave height 4√m0 of the whole spectrum [m]. */
  readonly hs: number;
  /** Peak period 2π/ωp [s]. */
  readonly tp: number;
  /**
   * Lower and upper frequency [rad/s] of the band that holds the energy worth discretising: for the
   * parametric spectra all but ≈ 0.1 % of m0 (Hs of the band within 0.05 % of `hs`); for a table, its range.
   */
  readonly omegaMin: number;
  /** See `omegaMin` [rad/s]. */
  readonly omegaMax: number;
  /** Spectral density S(ω) [m²·s/rad] at circular frequency ω [rad/s]; 0 for ω ≤ 0. */
  density(omega: number): number;
}

/** Parameters of a JONSWAP spectrum. */
export interface JonswapParams {
  /** Significant wave height Hs = 4√m0 [m]. */
  hs: number;
  /** Peak period Tp [s]. */
  tp: number;
  /** Peak enhancement factor γ (default 3.3); γ = 1 is Pierson–Moskowitz. DNV gives 1 ≤ γ ≤ 7. */
  gamma?: number;
  /** Spectral width below the peak σa (default 0.07). */
  sigmaA?: number;
  /** Spectral width above the peak σb (default 0.09). */
  sigmaB?: number;
}

/** Options of the spectrum factories. */
export interface SpectrumOptions {
  /** Receives `spectrum.gamma-out-of-range` and `spectrum.steep-sea` warnings. */
  onWarning?: WarningHandler;
  /** g [m/s²] of the steepness check 2πHs/(g Tp²); default `defaultEnvironment` (9.81 m/s²). */
  environment?: Environment;
}

// ---------------------------------------------------------------------------------------------------------
// Numerics: Γ(x) and Gauss–Legendre nodes (immutable module constants).

const LANCZOS_G = 7;
const LANCZOS = [
  0.99999999999980993, 676.5203681218851, -1259.1392167224028, 771.32342877765313, -176.61502916214059,
  12.507343278686905, -0.13857109526572012, 9.9843695780195716e-6, 1.5056327351493116e-7,
] as const;

/** ln Γ(x) for x > 0 (Lanczos approximation, g = 7, n = 9; relative error ≈ 1e-15). */
function lnGamma(x: number): number {
  if (x < 0.5) return Math.log(Math.PI / Math.abs(Math.sin(Math.PI * x))) - lnGamma(1 - x);
  const z = x - 1;
  let a = LANCZOS[0];
  const t = z + LANCZOS_G + 0.5;
  for (let i = 1; i < 9; i++) a += LANCZOS[i]! / (z + i);
  return 0.5 * Math.log(2 * Math.PI) + (z + 0.5) * Math.log(t) - t + Math.log(a);
}

/** Gauss–Legendre nodes and weights on [−1, 1] (Newton iteration on P_n; Golub–Welsch would do the same). */
function gaussLegendre(n: number): { nodes: Float64Array; weights: Float64Array } {
  const nodes = new Float64Array(n);
  const weights = new Float64Array(n);
  for (let i = 0; i < n; i++) {
    let x = Math.cos((Math.PI * (i + 0.75)) / (n + 0.5));
    let dp = 0;
    for (let it = 0; it < 100; it++) {
      let p0 = 1;
      let p1 = x;
      for (let k = 2; k <= n; k++) {
        const p2 = ((2 * k - 1) * x * p1 - (k - 1) * p0) / k;
        p0 = p1;
        p1 = p2;
      }
      dp = (n * (x * p1 - p0)) / (x * x - 1);
      const dx = p1 / dp;
      x -= dx;
      if (Math.abs(dx) < 1e-16) break;
    }
    nodes[i] = x;
    weights[i] = 2 / ((1 - x * x) * dp * dp);
  }
  return { nodes, weights };
}

const GL = gaussLegendre(24);

/** ∫_a^b f(x) dx by 24-point Gauss–Legendre. */
function gauss(f: (x: number) => number, a: number, b: number): number {
  const h = 0.5 * (b - a);
  const c = 0.5 * (b + a);
  let sum = 0;
  for (let i = 0; i < GL.nodes.length; i++) sum += GL.weights[i]! * f(c + h * GL.nodes[i]!);
  return sum * h;
}

// ---------------------------------------------------------------------------------------------------------
// Pierson–Moskowitz shape and JONSWAP

/** Energy fraction of a Pierson–Moskowitz spectrum below ν = ω/ωp is exp(−1.25 ν⁻⁴). */
const PM_NU_MIN = 0.55; // exp(−1.25/0.55⁴) ≈ 1.4e-6 of m0 below
const PM_NU_MAX = 5.95; // 1 − exp(−1.25/5.95⁴) ≈ 1.0e-3 of m0 above

function checkHsTp(where: string, hs: number, tp: number): void {
  if (!(hs >= 0) || !Number.isFinite(hs)) {
    throw new SpectrumError(`${where}: hs must be a significant wave height ≥ 0 in m, got ${hs}.`);
  }
  if (!(tp > 0) || !Number.isFinite(tp)) {
    throw new SpectrumError(`${where}: tp must be a peak period > 0 in s, got ${tp}; pass seconds, not rad/s.`);
  }
}

function peakEnhancementExponent(nu: number, sigmaA: number, sigmaB: number): number {
  const sigma = nu <= 1 ? sigmaA : sigmaB;
  const d = (nu - 1) / sigma;
  return Math.exp(-0.5 * d * d);
}

/**
 * The JONSWAP normalising factor A_γ that makes 4√m0 = Hs exactly for any γ, σa, σb:
 * A_γ = 1 / (1 + 5 ∫ ν⁻⁵ exp(−1.25 ν⁻⁴) (γ^{r(ν)} − 1) dν), ν = ω/ωp, r = exp(−(ν − 1)²/(2σ²)).
 * The integral of the peak enhancement's excess over the Pierson–Moskowitz shape (whose own integral is
 * 1/5 in these units) is taken by Gauss–Legendre quadrature on each side of the peak, to ≈ 1e-12.
 * DNV-RP-C205 (2021) eq. 3.5.5.3 gives the approximation 1 − 0.287 ln γ, within ≈ 1–2 % of this value.
 */
export function jonswapNormalisation(gamma: number, sigmaA = 0.07, sigmaB = 0.09): number {
  if (!(gamma > 0) || !Number.isFinite(gamma)) {
    throw new SpectrumError(`jonswap: gamma must be a peak enhancement factor > 0 (1 = Pierson–Moskowitz, typical 3.3), got ${gamma}.`);
  }
  if (!(sigmaA > 0) || !(sigmaB > 0) || !Number.isFinite(sigmaA) || !Number.isFinite(sigmaB)) {
    throw new SpectrumError(`jonswap: sigmaA and sigmaB must be positive spectral widths (typical 0.07 and 0.09), got ${sigmaA} and ${sigmaB}.`);
  }
  if (gamma === 1) return 1;
  const lnGammaFactor = Math.log(gamma);
  const excess = (nu: number): number => {
    const inv4 = 1 / (nu * nu * nu * nu);
    return (inv4 / nu) * Math.exp(-1.25 * inv4) * Math.expm1(lnGammaFactor * peakEnhancementExponent(nu, sigmaA, sigmaB));
  };
  // Each side of the (kinked) peak in two pieces of 5σ out to 10σ, where the excess is e^-50; going to
  // five pieces changes A_γ by < 1e-14.
  let integral = 0;
  const low = Math.max(0.05, 1 - 10 * sigmaA);
  const high = 1 + 10 * sigmaB;
  const piecesLow = 2;
  const piecesHigh = 2;
  for (let i = 0; i < piecesLow; i++) {
    integral += gauss(excess, low + ((1 - low) * i) / piecesLow, low + ((1 - low) * (i + 1)) / piecesLow);
  }
  for (let i = 0; i < piecesHigh; i++) {
    integral += gauss(excess, 1 + ((high - 1) * i) / piecesHigh, 1 + ((high - 1) * (i + 1)) / piecesHigh);
  }
  return 1 / (1 + 5 * integral);
}

/**
 * JONSWAP density with a precomputed normalisation (no validation; the hot path of `JonswapSpectrum`).
 * S(ω) = A_γ (5/16) Hs² ωp⁴ ω⁻⁵ exp(−1.25 (ωp/ω)⁴) γ^{exp(−(ω−ωp)²/(2σ²ωp²))}.
 */
function jonswapDensity(omega: number, hs: number, omegaP: number, gamma: number, sigmaA: number, sigmaB: number, norm: number): number {
  if (!(omega > 0)) return 0;
  const nu = omega / omegaP;
  const inv4 = 1 / (nu * nu * nu * nu);
  const pm = ((0.3125 * hs * hs) / omegaP) * (inv4 / nu) * Math.exp(-1.25 * inv4);
  if (gamma === 1) return pm;
  return norm * pm * Math.pow(gamma, peakEnhancementExponent(nu, sigmaA, sigmaB));
}

/**
 * JONSWAP spectral density [m²·s/rad] at ω [rad/s] (Hasselmann et al. 1973, in the form of DNV-RP-C205
 * (2021) eq. 3.5.5.1): S_J(ω) = A_γ S_PM(ω) γ^{exp(−0.5((ω − ωp)/(σ ωp))²)}, with the Pierson–Moskowitz
 * spectrum S_PM(ω) = (5/16) Hs² ωp⁴ ω⁻⁵ exp(−(5/4)(ω/ωp)⁻⁴), ωp = 2π/Tp, σ = σa (ω ≤ ωp) or σb, and A_γ
 * from `jonswapNormalisation` (exact, so that 4√m0 = Hs for any γ; not DNV's 1 − 0.287 ln γ).
 * `gamma = 1` is Pierson–Moskowitz. Each call recomputes A_γ (≈ 2 µs): for many frequencies build a
 * `jonswapSpectrum` once and call its `density`.
 */
export function jonswap(omega: number, params: JonswapParams): number {
  const { hs, tp, gamma = 3.3, sigmaA = 0.07, sigmaB = 0.09 } = params;
  checkHsTp('jonswap', hs, tp);
  const norm = jonswapNormalisation(gamma, sigmaA, sigmaB);
  return jonswapDensity(omega, hs, (2 * Math.PI) / tp, gamma, sigmaA, sigmaB, norm);
}

/** A JONSWAP spectrum with its normalisation computed once (see `jonswap` for the formula). */
export interface JonswapSpectrum extends WaveSpectrum {
  /** Discriminant: a JONSWAP spectrum. */
  readonly kind: 'jonswap';
  /** Peak enhancement factor γ [-] (1 = Pierson–Moskowitz). */
  readonly gamma: number;
  /** Spectral width σa [-] below the peak (ω ≤ ωp). */
  readonly sigmaA: number;
  /** Spectral width σb [-] above the peak (ω > ωp). */
  readonly sigmaB: number;
  /** The normalising factor A_γ [-]. */
  readonly normalisation: number;
}

function warnSteepness(where: string, hs: number, tp: number, options: SpectrumOptions): void {
  const { onWarning, environment = defaultEnvironment } = options;
  // DNV-RP-C205 (2021) 3.5.5.4: the average steepness 2πHs/(g Tp²) of a sea state is limited to 1/15.
  const steepness = (2 * Math.PI * hs) / (environment.g * tp * tp);
  if (onWarning && steepness > 1 / 15) {
    onWarning({
      code: 'spectrum.steep-sea',
      message: `${where}: Hs = ${hs} m with Tp = ${tp} s has steepness 2πHs/(gTp²) = ${steepness.toFixed(3)} > 1/15, steeper than a physical sea (DNV-RP-C205 3.5.5.4); check that Tp is in s and Hs in m.`,
    });
  }
}

/** Builds a JONSWAP spectrum (`gamma = 1`: Pierson–Moskowitz); see `jonswap` for the formula. */
export function jonswapSpectrum(params: JonswapParams, options: SpectrumOptions = {}): JonswapSpectrum {
  const { hs, tp, gamma = 3.3, sigmaA = 0.07, sigmaB = 0.09 } = params;
  checkHsTp('jonswapSpectrum', hs, tp);
  const normalisation = jonswapNormalisation(gamma, sigmaA, sigmaB);
  if (options.onWarning && (gamma < 1 || gamma > 7)) {
    options.onWarning({
      code: 'spectrum.gamma-out-of-range',
      message: `jonswapSpectrum: gamma = ${gamma} is outside 1 … 7, where DNV-RP-C205 3.5.5.5 considers JONSWAP valid; the spectrum is still normalised to Hs.`,
    });
  }
  warnSteepness('jonswapSpectrum', hs, tp, options);
  const omegaP = (2 * Math.PI) / tp;
  return Object.freeze({
    kind: 'jonswap' as const,
    hs,
    tp,
    gamma,
    sigmaA,
    sigmaB,
    normalisation,
    omegaMin: PM_NU_MIN * omegaP,
    omegaMax: PM_NU_MAX * omegaP,
    density: (omega: number) => jonswapDensity(omega, hs, omegaP, gamma, sigmaA, sigmaB, normalisation),
  });
}

// ---------------------------------------------------------------------------------------------------------
// Bretschneider (two-parameter Pierson–Moskowitz form)

/** Tp/Tz of the Pierson–Moskowitz shape: Tz = 2π√(m0/m2), m_n ∝ ωpⁿ (5/4)^{n/4} Γ(1 − n/4), so Tp/Tz = (5π/4)^{1/4}. */
export const PM_TP_OVER_TZ = Math.pow((5 * Math.PI) / 4, 0.25);
/** Tp/T1 of the Pierson–Moskowitz shape: T1 = 2π m0/m1, Tp/T1 = (5/4)^{1/4} Γ(3/4). */
export const PM_TP_OVER_T1 = Math.pow(1.25, 0.25) * Math.exp(lnGamma(0.75));

/** Parameters of a Bretschneider spectrum: Hs and exactly one of the periods. */
export interface BretschneiderParams {
  /** Significant wave height [m]. */
  hs: number;
  /** Peak period [s]. */
  tp?: number;
  /** Zero-up-crossing period Tz = 2π√(m0/m2) [s] (Tp = 1.4077 Tz). */
  tz?: number;
  /** Mean period T1 = 2π m0/m1 [s] (Tp = 1.2957 T1). */
  t1?: number;
}

function bretschneiderTp(where: string, params: BretschneiderParams): number {
  const given = (['tp', 'tz', 't1'] as const).filter((key) => params[key] !== undefined);
  if (given.length !== 1) {
    throw new SpectrumError(`${where}: give exactly one of tp, tz or t1 (in s), got ${given.length === 0 ? 'none' : given.join(' and ')}.`);
  }
  const key = given[0]!;
  const value = params[key]!;
  if (!(value > 0) || !Number.isFinite(value)) throw new SpectrumError(`${where}: ${key} must be a period > 0 in s, got ${value}.`);
  return key === 'tp' ? value : key === 'tz' ? value * PM_TP_OVER_TZ : value * PM_TP_OVER_T1;
}

/**
 * Bretschneider (ITTC/ISSC two-parameter) spectral density [m²·s/rad] at ω [rad/s]:
 * S(ω) = (5/16) Hs² ωp⁴ ω⁻⁵ exp(−(5/4)(ωp/ω)⁴) (DNV-RP-C205 (2021) eq. 3.5.5.1 with γ = 1). In terms of the
 * mean period this is ITTC's S = 173 Hs² T1⁻⁴ ω⁻⁵ exp(−691 T1⁻⁴ ω⁻⁴). Give Hs and one of Tp, Tz, T1.
 */
export function bretschneider(omega: number, params: BretschneiderParams): number {
  checkHsTp('bretschneider', params.hs, 1);
  const tp = bretschneiderTp('bretschneider', params);
  return jonswapDensity(omega, params.hs, (2 * Math.PI) / tp, 1, 0.07, 0.09, 1);
}

/** Builds a Bretschneider spectrum; see `bretschneider`. Its `tp` is the peak period whichever was given. */
export function bretschneiderSpectrum(params: BretschneiderParams, options: SpectrumOptions = {}): WaveSpectrum {
  checkHsTp('bretschneiderSpectrum', params.hs, 1);
  const tp = bretschneiderTp('bretschneiderSpectrum', params);
  const hs = params.hs;
  warnSteepness('bretschneiderSpectrum', hs, tp, options);
  const omegaP = (2 * Math.PI) / tp;
  return Object.freeze({
    kind: 'bretschneider',
    hs,
    tp,
    omegaMin: PM_NU_MIN * omegaP,
    omegaMax: PM_NU_MAX * omegaP,
    density: (omega: number) => jonswapDensity(omega, hs, omegaP, 1, 0.07, 0.09, 1),
  });
}

// ---------------------------------------------------------------------------------------------------------
// User table

/** A tabulated spectrum: ascending frequencies and densities. */
export interface SpectrumTable {
  /** Circular frequencies [rad/s], strictly ascending, ≥ 0. */
  omega: ArrayLike<number>;
  /** Densities S(ω) [m²·s/rad], ≥ 0, one per frequency. */
  density: ArrayLike<number>;
}

/** Options of `tabulatedSpectrum`. */
export interface TabulatedSpectrumOptions {
  /** Name used in error messages (e.g. the file name the table came from). */
  source?: string;
}

/**
 * A spectrum from a user table, linearly interpolated between the points and zero outside
 * [omega[0], omega[last]]; `omegaMin` is the first positive table frequency. Its `hs` is 4√m0 of the interpolant (trapezoidal rule, exact for it) and `tp` is
 * 2π over the frequency of the largest density.
 * @throws SpectrumError naming the first bad entry (`omega[3]`, `density[7]`) and why it is bad.
 */
export function tabulatedSpectrum(table: SpectrumTable, options: TabulatedSpectrumOptions = {}): WaveSpectrum {
  const where = options.source ? `tabulatedSpectrum (${options.source})` : 'tabulatedSpectrum';
  const n = table.omega?.length ?? 0;
  if (!table.density || table.density.length !== n) {
    throw new SpectrumError(`${where}: omega has ${n} entries but density has ${table.density?.length ?? 0}; give one density per frequency.`);
  }
  if (n < 2) throw new SpectrumError(`${where}: a table needs at least 2 points, got ${n}.`);
  const omega = Float64Array.from(table.omega);
  const density = Float64Array.from(table.density);
  for (let i = 0; i < n; i++) {
    if (!(omega[i]! >= 0) || !Number.isFinite(omega[i]!)) throw new SpectrumError(`${where}: omega[${i}] = ${table.omega[i]} must be a frequency ≥ 0 in rad/s.`);
    if (i > 0 && !(omega[i]! > omega[i - 1]!)) {
      throw new SpectrumError(`${where}: omega[${i}] = ${omega[i]} is not greater than omega[${i - 1}] = ${omega[i - 1]}; sort the table by frequency and remove duplicates.`);
    }
    if (!(density[i]! >= 0) || !Number.isFinite(density[i]!)) throw new SpectrumError(`${where}: density[${i}] = ${table.density[i]} must be a spectral density ≥ 0 in m²·s/rad.`);
  }
  let m0 = 0;
  let iPeak = 0;
  for (let i = 0; i < n; i++) {
    if (i > 0) m0 += 0.5 * (density[i]! + density[i - 1]!) * (omega[i]! - omega[i - 1]!);
    if (density[i]! > density[iPeak]!) iPeak = i;
  }
  if (!(m0 > 0)) throw new SpectrumError(`${where}: the table holds no energy (all densities are zero).`);
  const last = n - 1;
  const densityAt = (w: number): number => {
    if (!(w >= omega[0]!) || w > omega[last]!) return 0;
    const lo = bracketIndex(omega, w);
    const f = (w - omega[lo]!) / (omega[lo + 1]! - omega[lo]!);
    return density[lo]! + f * (density[lo + 1]! - density[lo]!);
  };
  return Object.freeze({
    kind: 'table',
    hs: 4 * Math.sqrt(m0),
    tp: omega[iPeak]! > 0 ? (2 * Math.PI) / omega[iPeak]! : Infinity,
    // A table starting at ω = 0 would make log-spaced grids start at 0: begin at its first positive frequency.
    omegaMin: omega[0]! > 0 ? omega[0]! : omega[1]!,
    omegaMax: omega[last]!,
    density: densityAt,
  });
}

// ---------------------------------------------------------------------------------------------------------
// Moments

/** Spectral moments m_n = ∫ ωⁿ S(ω) dω for n = 0, 1, 2, 4 (units m²·(rad/s)ⁿ for a wave spectrum). */
export interface SpectralMoments {
  /** Zeroth moment m0 = ∫ S dω [m²] (variance of the elevation; Hs = 4√m0). */
  m0: number;
  /** First moment m1 = ∫ ω S dω [m²·rad/s] (mean period T1 = 2π m0/m1). */
  m1: number;
  /** Second moment m2 = ∫ ω² S dω [m²·(rad/s)²] (zero-upcrossing period Tz = 2π√(m0/m2)). */
  m2: number;
  /** Fourth moment m4 = ∫ ω⁴ S dω [m²·(rad/s)⁴] (mean crest period Tc = 2π√(m2/m4)). */
  m4: number;
}

/** Options of `spectralMoments`. */
export interface MomentOptions {
  /** Lower integration limit [rad/s]; default `spectrum.omegaMin`. */
  omegaMin?: number;
  /** Upper integration limit [rad/s]; default `spectrum.omegaMax`. */
  omegaMax?: number;
  /** Number of intervals of the composite Simpson rule (made even); default 4000. */
  intervals?: number;
}

/**
 * Spectral moments of a spectrum over [omegaMin, omegaMax] by the composite Simpson rule. The default band
 * of a parametric spectrum leaves out ≈ 0.1 % of m0 and, since m4 of an ω⁻⁵ tail diverges, m4 depends on
 * the upper limit: state it when you report an acceleration statistic.
 */
export function spectralMoments(spectrum: WaveSpectrum, options: MomentOptions = {}): SpectralMoments {
  const a = options.omegaMin ?? spectrum.omegaMin;
  const b = options.omegaMax ?? spectrum.omegaMax;
  if (!(b > a) || !(a >= 0)) throw new SpectrumError(`spectralMoments: need 0 ≤ omegaMin < omegaMax in rad/s, got ${a} and ${b}.`);
  let n = Math.max(2, Math.round(options.intervals ?? 4000));
  if (n % 2 === 1) n++;
  const h = (b - a) / n;
  let m0 = 0;
  let m1 = 0;
  let m2 = 0;
  let m4 = 0;
  for (let i = 0; i <= n; i++) {
    const w = a + i * h;
    const weight = i === 0 || i === n ? 1 : i % 2 === 1 ? 4 : 2;
    const s = weight * spectrum.density(w);
    const w2 = w * w;
    m0 += s;
    m1 += s * w;
    m2 += s * w2;
    m4 += s * w2 * w2;
  }
  const f = h / 3;
  return { m0: m0 * f, m1: m1 * f, m2: m2 * f, m4: m4 * f };
}

// ---------------------------------------------------------------------------------------------------------
// Directional spreading

/** Which cos^{2s} spreading function. */
export type SpreadingForm = 'full-angle' | 'half-angle';

/** A directional spreading function D(θ) of the angle θ from the main wave direction, ∫ D dθ = 1. */
export interface DirectionalSpreading {
  /** Spreading exponent s (the function is cos^{2s}). */
  readonly s: number;
  /** Which cos^{2s} form: `full-angle` cos^{2s}(θ) on |θ| ≤ π/2, or `half-angle` cos^{2s}(θ/2) on |θ| ≤ π. */
  readonly form: SpreadingForm;
  /** D(θ) = 0 for |θ| > halfWidth [rad]: π/2 for the full-angle form, π for the half-angle form. */
  readonly halfWidth: number;
  /** Spreading density D(θ) [1/rad] at θ [rad] from the main direction. */
  density(theta: number): number;
}

/** M directions with weights Σ wⱼ = 1 that discretise a spreading function, angles relative to the main direction. */
export interface SpreadingDiscretisation {
  /** Angles θⱼ [rad] from the main direction (bin centres, ascending). */
  angles: Float64Array;
  /** Weights wⱼ = ∫_bin D dθ, normalised to Σ wⱼ = 1. */
  weights: Float64Array;
}

/**
 * cos^{2s} directional spreading, normalised to ∫ D dθ = 1:
 * - `'full-angle'` (default; DNV-RP-C205 (2021) eq. 3.5.8.4 with n = 2s):
 *   D(θ) = Γ(s + 1) / (√π Γ(s + ½)) cos^{2s} θ for |θ| ≤ π/2; s = 1 … 2 for wind seas.
 * - `'half-angle'` (Longuet-Higgins, Cartwright & Smith 1963; Mitsuyasu):
 *   D(θ) = Γ(s + 1) / (2√π Γ(s + ½)) cos^{2s}(θ/2) for |θ| ≤ π; s ≈ 10 for wind seas, 25–75 for swell.
 */
export function cos2sSpreading(s: number, form: SpreadingForm = 'full-angle'): DirectionalSpreading {
  if (!(s > 0) || !Number.isFinite(s)) {
    throw new SpectrumError(`cos2sSpreading: s must be a positive spreading exponent (e.g. 1 or 2 for the full-angle form), got ${s}; for long-crested seas give no spreading.`);
  }
  if (form !== 'full-angle' && form !== 'half-angle') {
    throw new SpectrumError(`cos2sSpreading: form must be 'full-angle' or 'half-angle', got '${String(form)}'.`);
  }
  const c = Math.exp(lnGamma(s + 1) - lnGamma(s + 0.5)) / Math.sqrt(Math.PI);
  const half = form === 'full-angle';
  const halfWidth = half ? Math.PI / 2 : Math.PI;
  return Object.freeze({
    s,
    form,
    halfWidth,
    density: (theta: number): number => {
      if (!(Math.abs(theta) <= halfWidth)) return 0;
      return half ? c * Math.pow(Math.cos(theta), 2 * s) : 0.5 * c * Math.pow(Math.cos(0.5 * theta), 2 * s);
    },
  });
}

/**
 * Discretises a spreading function into `count` equal-angle bins over [−halfWidth, halfWidth]; each
 * direction is its bin centre and carries the bin's integral of D (Gauss–Legendre), renormalised to 1.
 * An odd count puts one direction on the main direction.
 */
export function discretiseSpreading(spreading: DirectionalSpreading, count: number): SpreadingDiscretisation {
  if (!Number.isInteger(count) || count < 1) throw new SpectrumError(`discretiseSpreading: count must be an integer ≥ 1, got ${count}.`);
  const angles = new Float64Array(count);
  const weights = new Float64Array(count);
  const width = (2 * spreading.halfWidth) / count;
  let total = 0;
  for (let j = 0; j < count; j++) {
    const a = -spreading.halfWidth + j * width;
    angles[j] = a + 0.5 * width;
    weights[j] = gauss((theta) => spreading.density(theta), a, a + width);
    total += weights[j]!;
  }
  for (let j = 0; j < count; j++) weights[j] = weights[j]! / total;
  return { angles, weights };
}
