/**
 * Irregular (random-phase) sea synthesis: a sea state as a finite sum of regular waves
 *   ζ(x, y, t) = Σᵢ Aᵢ cos(ωᵢ t − kᵢ (x cos βᵢ + y sin βᵢ) + φᵢ)      (CONVENTIONS.md, "Waves")
 * with kᵢ from the dispersion relation ω² = g k tanh(k h) (`waveNumber`), amplitudes Aᵢ = √(2 Eᵢ) from the energy Eᵢ of
 * each frequency bin of the spectrum, and phases φᵢ drawn from a seeded generator, so that the same seed
 * gives the same sea everywhere (the drawn ocean, body motions, tension histories). Directional spreading
 * uses the single-summation method (one direction per frequency component, drawn by stratified sampling of
 * the spreading function), which avoids the phase locking of a double sum (Jefferys 1987, Appl. Ocean Res. 9).
 */
import { Environment, defaultEnvironment } from './environment.js';
import { SeededRandom } from './random.js';
import { waveNumber } from './waves.js';
import { SpectrumError, type DirectionalSpreading, type WaveSpectrum } from './spectra.js';
import type { WarningHandler } from '../warnings.js';
import { interpolateLinear, inverseMonotone } from '../math/interpolate.js';

/** How the frequency band is divided into components. */
export type FrequencyBinning = 'equal-energy' | 'uniform';

/** Options of `irregularSea`. */
export interface IrregularSeaOptions {
  /** Number of wave components N (default 200). */
  count?: number;
  /**
   * `'equal-energy'` (default): N bins of equal energy m0/N (dense near the peak, all Aᵢ equal);
   * `'uniform'`: N bins of equal width Δω, Aᵢ = √(2 ∫_bin S dω).
   */
  binning?: FrequencyBinning;
  /** Seed of the random phases (and of the frequency jitter and directions); default 1. */
  seed?: number;
  /** Main wave direction β0 [rad]: the direction the waves travel to, counterclockwise from the earth x axis (0 = along +x). */
  heading?: number;
  /** Directional spreading about `heading`; omitted = long-crested sea. */
  spreading?: DirectionalSpreading;
  /** Lower end of the discretised band [rad/s]; default `spectrum.omegaMin`. */
  omegaMin?: number;
  /** Upper end of the discretised band [rad/s]; default `spectrum.omegaMax`. */
  omegaMax?: number;
  /**
   * Place each component at a random frequency inside its bin (default true), so the record never repeats;
   * `false` puts it at the bin's energy midpoint, and a uniform-binning record then repeats every 2π/Δω.
   */
  jitter?: boolean;
  /** g and the water depth of the dispersion relation (default deep water, g = 9.81). */
  environment?: Environment;
  /** Receives `irregular.record-repeats` and `irregular.band-truncated` warnings. */
  onWarning?: WarningHandler;
}

/** The components of a sea state: one regular wave per index (earth frame, CONVENTIONS.md). */
export interface SeaComponents {
  /** Circular frequencies ωᵢ [rad/s], > 0. */
  omega: ArrayLike<number>;
  /** Amplitudes Aᵢ [m], ≥ 0. */
  amplitude: ArrayLike<number>;
  /** Propagation directions βᵢ [rad] (direction travelled to, counterclockwise from the earth x axis). */
  direction: ArrayLike<number>;
  /** Phases φᵢ [rad] at x = y = t = 0. */
  phase: ArrayLike<number>;
}

/** A regular rectangular grid of the calm free surface in the earth frame: point (ix, iy) is (x0 + ix·dx, y0 + iy·dy). */
export interface OceanGrid {
  /** x of the first column [m]. */
  x0: number;
  /** y of the first row [m]. */
  y0: number;
  /** Column spacing [m]. */
  dx: number;
  /** Row spacing [m]. */
  dy: number;
  /** Number of columns (points along x). */
  nx: number;
  /** Number of rows (points along y). */
  ny: number;
}

/**
 * A sea state as a sum of regular wave components. Build one from a spectrum with `irregularSea`, or from
 * your own components with `new IrregularSea(components, environment)`. Immutable after construction.
 */
export class IrregularSea {
  /** Number of components. */
  readonly count: number;
  /** ωᵢ [rad/s]. */
  readonly omega: Float64Array;
  /** Aᵢ [m]. */
  readonly amplitude: Float64Array;
  /** βᵢ [rad]. */
  readonly direction: Float64Array;
  /** φᵢ [rad]. */
  readonly phase: Float64Array;
  /** kᵢ [rad/m] from the dispersion relation in `environment`. */
  readonly waveNumber: Float64Array;
  /** kᵢ cos βᵢ [rad/m]. */
  readonly kx: Float64Array;
  /** kᵢ sin βᵢ [rad/m]. */
  readonly ky: Float64Array;
  /** The environment whose g and depth define kᵢ. */
  readonly environment: Environment;
  /** Seed the phases were drawn from (NaN for user-given components). */
  readonly seed: number;

  /**
   * Builds a sea from explicit components; their wave numbers come from the dispersion relation in `environment` (g, depth). `seed` is only recorded (NaN for user-given phases).
   * @throws SpectrumError if the arrays differ in length or hold a non-positive frequency, a negative
   *   amplitude or a non-finite value (the message names the array and index).
   */
  constructor(components: SeaComponents, environment: Environment = defaultEnvironment, seed = NaN) {
    const n = components.omega.length;
    for (const key of ['amplitude', 'direction', 'phase'] as const) {
      if (components[key].length !== n) {
        throw new SpectrumError(`IrregularSea: ${key} has ${components[key].length} entries but omega has ${n}; give one value per component.`);
      }
    }
    this.count = n;
    this.environment = environment;
    this.seed = seed;
    this.omega = Float64Array.from(components.omega);
    this.amplitude = Float64Array.from(components.amplitude);
    this.direction = Float64Array.from(components.direction);
    this.phase = Float64Array.from(components.phase);
    this.waveNumber = new Float64Array(n);
    this.kx = new Float64Array(n);
    this.ky = new Float64Array(n);
    for (let i = 0; i < n; i++) {
      if (!(this.omega[i]! > 0) || !Number.isFinite(this.omega[i]!)) throw new SpectrumError(`IrregularSea: omega[${i}] = ${components.omega[i]} must be a frequency > 0 in rad/s.`);
      if (!(this.amplitude[i]! >= 0) || !Number.isFinite(this.amplitude[i]!)) throw new SpectrumError(`IrregularSea: amplitude[${i}] = ${components.amplitude[i]} must be ≥ 0 in m.`);
      if (!Number.isFinite(this.direction[i]!)) throw new SpectrumError(`IrregularSea: direction[${i}] = ${components.direction[i]} must be a finite angle in rad.`);
      if (!Number.isFinite(this.phase[i]!)) throw new SpectrumError(`IrregularSea: phase[${i}] = ${components.phase[i]} must be a finite angle in rad.`);
      const k = waveNumber(this.omega[i]!, environment.depth, environment.g);
      this.waveNumber[i] = k;
      this.kx[i] = k * Math.cos(this.direction[i]!);
      this.ky[i] = k * Math.sin(this.direction[i]!);
    }
  }

  /** Variance of the elevation Σ Aᵢ²/2 [m²] (the discretised m0). */
  get variance(): number {
    let v = 0;
    for (let i = 0; i < this.count; i++) v += 0.5 * this.amplitude[i]! * this.amplitude[i]!;
    return v;
  }

  /** Significant wave height of the discretised sea 4√(Σ Aᵢ²/2) [m]. */
  get significantWaveHeight(): number {
    return 4 * Math.sqrt(this.variance);
  }

  /** Free-surface elevation ζ(x, y, t) [m] at earth-frame (x, y) [m] and time t [s]. */
  elevation(x: number, y: number, t: number): number {
    let z = 0;
    for (let i = 0; i < this.count; i++) {
      z += this.amplitude[i]! * Math.cos(this.omega[i]! * t - this.kx[i]! * x - this.ky[i]! * y + this.phase[i]!);
    }
    return z;
  }

  /**
   * Elevations at scattered points: out[j] = ζ(xs[j], ys[j], t). Allocates nothing; returns `out`.
   * For a regular grid use `createGridEvaluator`, which is ≈ 10× faster.
   */
  elevationAt<T extends Float32Array | Float64Array>(xs: ArrayLike<number>, ys: ArrayLike<number>, t: number, out: T): T {
    const m = Math.min(xs.length, ys.length, out.length);
    for (let j = 0; j < m; j++) out[j] = this.elevation(xs[j]!, ys[j]!, t);
    return out;
  }

  /**
   * A reusable evaluator of the elevation on a regular grid (e.g. the ocean mesh), which precomputes the
   * separable spatial factors e^{−i kx x} and e^{−i ky y} so that each frame costs N·nx·ny multiply–adds.
   */
  createGridEvaluator(grid: OceanGrid): OceanGridEvaluator {
    return new OceanGridEvaluator(this, grid);
  }
}

/**
 * Elevation of an `IrregularSea` on a regular grid, written into a caller's Float32Array, e.g. the
 * vertex heights of the ocean mesh. Uses ζ = Σ Re{Aᵢ e^{i(ωᵢt + φᵢ)} e^{−i kxᵢ x} e^{−i kyᵢ y}}: the spatial
 * factors are tabulated per column and per row once, so a frame allocates nothing and needs no trigonometry
 * beyond 2N calls.
 */
export class OceanGridEvaluator {
  /** The sea evaluated. */
  readonly sea: IrregularSea;
  /** Number of columns (points along x). */
  readonly nx: number;
  /** Number of rows (points along y). */
  readonly ny: number;
  private x0: number;
  private y0: number;
  private readonly dx: number;
  private readonly dy: number;
  private readonly colRe: Float64Array;
  private readonly colIm: Float64Array;
  private readonly rowRe: Float64Array;
  private readonly rowIm: Float64Array;
  private readonly aColRe: Float64Array;
  private readonly aColIm: Float64Array;
  private readonly acc: Float64Array;

  /** Tabulates the spatial factors of `sea` for `grid` (origin x0, y0 and spacing dx, dy in m, earth frame) once; throws SpectrumError for a non-integer grid size or non-finite spacing. */
  constructor(sea: IrregularSea, grid: OceanGrid) {
    const { nx, ny, dx, dy } = grid;
    if (!Number.isInteger(nx) || !Number.isInteger(ny) || nx < 1 || ny < 1) {
      throw new SpectrumError(`OceanGridEvaluator: nx and ny must be positive integers, got ${nx} × ${ny}.`);
    }
    if (!Number.isFinite(dx) || !Number.isFinite(dy) || !Number.isFinite(grid.x0) || !Number.isFinite(grid.y0)) {
      throw new SpectrumError(`OceanGridEvaluator: x0, y0, dx, dy must be finite lengths in m, got ${grid.x0}, ${grid.y0}, ${dx}, ${dy}.`);
    }
    this.sea = sea;
    this.nx = nx;
    this.ny = ny;
    this.dx = dx;
    this.dy = dy;
    this.x0 = grid.x0;
    this.y0 = grid.y0;
    const n = sea.count;
    this.colRe = new Float64Array(n * nx);
    this.colIm = new Float64Array(n * nx);
    this.rowRe = new Float64Array(n * ny);
    this.rowIm = new Float64Array(n * ny);
    this.aColRe = new Float64Array(n * nx);
    this.aColIm = new Float64Array(n * nx);
    this.acc = new Float64Array(2 * nx);
    this.tabulate();
  }

  /**
   * ζ(x, y, t) served from this grid: the first query at a new t evaluates the whole grid (into a buffer
   * owned by the returned function), queries at grid points read it, other points fall back to the pointwise
   * sum. Made for per-vertex callbacks such as the three.js `OceanSurface`, which then cost one grid pass
   * per frame instead of N trigonometric calls per vertex.
   * @param tolerance distance [m] within which (x, y) counts as a grid point (default 1e-3, Float32 vertices)
   */
  elevationFunction(tolerance = 1e-3): (x: number, y: number, t: number) => number {
    const heights = new Float32Array(this.nx * this.ny);
    let evaluatedAt = NaN;
    return (x: number, y: number, t: number): number => {
      if (t !== evaluatedAt) {
        this.evaluate(t, heights);
        evaluatedAt = t;
      }
      const fx = (x - this.x0) / this.dx;
      const fy = (y - this.y0) / this.dy;
      const ix = Math.round(fx);
      const iy = Math.round(fy);
      if (ix < 0 || iy < 0 || ix >= this.nx || iy >= this.ny || Math.abs((fx - ix) * this.dx) > tolerance || Math.abs((fy - iy) * this.dy) > tolerance) {
        return this.sea.elevation(x, y, t);
      }
      return heights[iy * this.nx + ix]!;
    };
  }

  /** Moves the grid (e.g. to follow the camera) without reallocating: point (0, 0) goes to (x0, y0) [m]. */
  setOrigin(x0: number, y0: number): void {
    if (!Number.isFinite(x0) || !Number.isFinite(y0)) throw new SpectrumError(`OceanGridEvaluator.setOrigin: x0 and y0 must be finite in m, got ${x0}, ${y0}.`);
    this.x0 = x0;
    this.y0 = y0;
    this.tabulate();
  }

  private tabulate(): void {
    const { sea, nx, ny } = this;
    for (let i = 0; i < sea.count; i++) {
      const kx = sea.kx[i]!;
      const ky = sea.ky[i]!;
      for (let ix = 0; ix < nx; ix++) {
        const arg = -kx * (this.x0 + ix * this.dx);
        this.colRe[i * nx + ix] = Math.cos(arg);
        this.colIm[i * nx + ix] = Math.sin(arg);
      }
      for (let iy = 0; iy < ny; iy++) {
        const arg = -ky * (this.y0 + iy * this.dy);
        this.rowRe[i * ny + iy] = Math.cos(arg);
        this.rowIm[i * ny + iy] = Math.sin(arg);
      }
    }
  }

  /**
   * Writes ζ at time t [s] into out[iy·nx + ix] (row-major, x fastest) and returns `out`.
   * @throws SpectrumError if `out` is shorter than nx·ny.
   */
  evaluate(t: number, out: Float32Array): Float32Array {
    const { sea, nx, ny, colRe, colIm, rowRe, rowIm, aColRe, aColIm, acc } = this;
    if (out.length < nx * ny) throw new SpectrumError(`OceanGridEvaluator.evaluate: out has ${out.length} entries, needs nx·ny = ${nx * ny}; allocate new Float32Array(${nx * ny}) once.`);
    const n = sea.count;
    for (let i = 0; i < n; i++) {
      const arg = sea.omega[i]! * t + sea.phase[i]!;
      const ar = sea.amplitude[i]! * Math.cos(arg);
      const ai = sea.amplitude[i]! * Math.sin(arg);
      const base = i * nx;
      for (let ix = 0; ix < nx; ix++) {
        const cr = colRe[base + ix]!;
        const ci = colIm[base + ix]!;
        aColRe[base + ix] = ar * cr - ai * ci;
        aColIm[base + ix] = ar * ci + ai * cr;
      }
    }
    // Rows in pairs and components in fours, so that each loaded coefficient serves two rows and each
    // accumulator update four components (≈ 3× faster than the plain triple loop in V8).
    const n4 = n - (n % 4);
    let iy = 0;
    for (; iy + 1 < ny; iy += 2) {
      acc.fill(0);
      for (let i = 0; i < n4; i += 4) {
        const c = i * ny + iy;
        const y0r = rowRe[c]!, y0i = rowIm[c]!, z0r = rowRe[c + 1]!, z0i = rowIm[c + 1]!;
        const y1r = rowRe[c + ny]!, y1i = rowIm[c + ny]!, z1r = rowRe[c + ny + 1]!, z1i = rowIm[c + ny + 1]!;
        const y2r = rowRe[c + 2 * ny]!, y2i = rowIm[c + 2 * ny]!, z2r = rowRe[c + 2 * ny + 1]!, z2i = rowIm[c + 2 * ny + 1]!;
        const y3r = rowRe[c + 3 * ny]!, y3i = rowIm[c + 3 * ny]!, z3r = rowRe[c + 3 * ny + 1]!, z3i = rowIm[c + 3 * ny + 1]!;
        const b0 = i * nx;
        for (let ix = 0; ix < nx; ix++) {
          const b = b0 + ix;
          const a0r = aColRe[b]!, a0i = aColIm[b]!, a1r = aColRe[b + nx]!, a1i = aColIm[b + nx]!;
          const a2r = aColRe[b + 2 * nx]!, a2i = aColIm[b + 2 * nx]!, a3r = aColRe[b + 3 * nx]!, a3i = aColIm[b + 3 * nx]!;
          acc[ix] += a0r * y0r - a0i * y0i + a1r * y1r - a1i * y1i + a2r * y2r - a2i * y2i + a3r * y3r - a3i * y3i;
          acc[nx + ix] += a0r * z0r - a0i * z0i + a1r * z1r - a1i * z1i + a2r * z2r - a2i * z2i + a3r * z3r - a3i * z3i;
        }
      }
      for (let i = n4; i < n; i++) {
        const c = i * ny + iy;
        const yr = rowRe[c]!, yi = rowIm[c]!, zr = rowRe[c + 1]!, zi = rowIm[c + 1]!;
        const b0 = i * nx;
        for (let ix = 0; ix < nx; ix++) {
          const ar = aColRe[b0 + ix]!;
          const ai = aColIm[b0 + ix]!;
          acc[ix] += ar * yr - ai * yi;
          acc[nx + ix] += ar * zr - ai * zi;
        }
      }
      const row = iy * nx;
      for (let ix = 0; ix < 2 * nx; ix++) out[row + ix] = acc[ix]!;
    }
    if (iy < ny) {
      // The last row of an odd row count.
      acc.fill(0);
      for (let i = 0; i < n; i++) {
        const yr = rowRe[i * ny + iy]!;
        const yi = rowIm[i * ny + iy]!;
        const b0 = i * nx;
        for (let ix = 0; ix < nx; ix++) acc[ix] += aColRe[b0 + ix]! * yr - aColIm[b0 + ix]! * yi;
      }
      const row = iy * nx;
      for (let ix = 0; ix < nx; ix++) out[row + ix] = acc[ix]!;
    }
    return out;
  }
}

// ---------------------------------------------------------------------------------------------------------
// Synthesis from a spectrum

const CDF_POINTS = 8192;

/** Cumulative energy of S on a fine uniform grid (trapezoidal), for bin energies and inverse-CDF lookups. */
interface Cumulative {
  omega: Float64Array;
  energy: Float64Array;
}

function cumulativeEnergy(spectrum: WaveSpectrum, a: number, b: number): Cumulative {
  const omega = new Float64Array(CDF_POINTS);
  const energy = new Float64Array(CDF_POINTS);
  const h = (b - a) / (CDF_POINTS - 1);
  let prev = spectrum.density(a);
  omega[0] = a;
  for (let j = 1; j < CDF_POINTS; j++) {
    const w = a + j * h;
    const s = spectrum.density(w);
    omega[j] = w;
    energy[j] = energy[j - 1]! + 0.5 * (s + prev) * h;
    prev = s;
  }
  return { omega, energy };
}

/**
 * Synthesises an irregular sea from a spectrum: N components over [omegaMin, omegaMax] (equal-energy or
 * uniform bins, each component at a seeded random frequency inside its bin unless `jitter: false`), seeded
 * uniform random phases in [0, 2π), and, with `spreading`, one direction per component drawn by stratified
 * inverse-CDF sampling of the spreading function. The discretised variance equals ∫ S dω over the band
 * exactly (to the 8192-point trapezoidal rule), so its Hs is the spectrum's to within the energy left
 * outside the band (≈ 0.05 % of Hs for the parametric spectra' default bands).
 * Random numbers are drawn in a fixed order (phases, then frequency jitter, then directions), so a seed
 * always gives the same sea for the same spectrum and options.
 */
export function irregularSea(spectrum: WaveSpectrum, options: IrregularSeaOptions = {}): IrregularSea {
  const {
    count = 200,
    binning = 'equal-energy',
    seed = 1,
    heading = 0,
    spreading,
    jitter = true,
    environment = defaultEnvironment,
    onWarning,
  } = options;
  const a = options.omegaMin ?? spectrum.omegaMin;
  const b = options.omegaMax ?? spectrum.omegaMax;
  if (!Number.isInteger(count) || count < 1) throw new SpectrumError(`irregularSea: count must be an integer ≥ 1, got ${count}.`);
  if (binning !== 'equal-energy' && binning !== 'uniform') throw new SpectrumError(`irregularSea: binning must be 'equal-energy' or 'uniform', got '${String(binning)}'.`);
  if (!(a > 0) || !(b > a) || !Number.isFinite(b)) throw new SpectrumError(`irregularSea: need 0 < omegaMin < omegaMax in rad/s, got ${a} and ${b}.`);
  if (!Number.isFinite(heading)) throw new SpectrumError(`irregularSea: heading must be a finite angle in rad, got ${heading}.`);
  const random = new SeededRandom(seed);
  const phase = new Float64Array(count);
  for (let i = 0; i < count; i++) phase[i] = 2 * Math.PI * random.next();

  const cdf = cumulativeEnergy(spectrum, a, b);
  const total = cdf.energy[CDF_POINTS - 1]!;
  // A calm sea (Hs = 0, e.g. a slider at zero) is legal: zero amplitudes; a band without energy is a mistake.
  const calm = spectrum.hs === 0;
  if (!(total > 0) && !calm) throw new SpectrumError(`irregularSea: the spectrum holds no energy between ${a} and ${b} rad/s; widen omegaMin/omegaMax or check Hs.`);
  if (onWarning && spectrum.hs > 0) {
    const bandHs = 4 * Math.sqrt(total);
    if (Math.abs(bandHs / spectrum.hs - 1) > 0.01) {
      onWarning({
        code: 'irregular.band-truncated',
        message: `irregularSea: the band ${a.toFixed(3)} … ${b.toFixed(3)} rad/s holds Hs = ${bandHs.toFixed(3)} m of the spectrum's ${spectrum.hs.toFixed(3)} m; widen omegaMin/omegaMax to keep more than 98 % of the energy.`,
      });
    }
  }
  const { omega, amplitude } = binComponents(cdf, a, b, count, calm ? 'calm' : binning, jitter, random);
  if (!jitter && binning === 'uniform' && !calm && onWarning) {
    onWarning({
      code: 'irregular.record-repeats',
      message: `irregularSea: uniform bins without jitter repeat the record about every 2π/Δω = ${((2 * Math.PI * count) / (b - a)).toFixed(0)} s; keep jitter: true for long simulations.`,
    });
  }
  const direction = new Float64Array(count).fill(heading);
  if (spreading) spreadDirectionsInto(spreading, heading, random, direction);
  return new IrregularSea({ omega, amplitude, direction, phase }, environment, seed);
}

/**
 * Frequencies [rad/s] and amplitudes [m] of `count` components over [a, b]: one per bin of equal energy or equal width
 * (`calm`: equal width, zero amplitudes), at a random point of the bin (`jitter`) or its energy midpoint.
 */
function binComponents(
  cdf: Cumulative,
  a: number,
  b: number,
  count: number,
  binning: 'equal-energy' | 'uniform' | 'calm',
  jitter: boolean,
  random: SeededRandom,
): { omega: Float64Array; amplitude: Float64Array } {
  const total = cdf.energy[CDF_POINTS - 1]!;
  const calm = binning === 'calm';
  const omega = new Float64Array(count);
  const amplitude = new Float64Array(count);
  for (let i = 0; i < count; i++) {
    const u = jitter ? random.next() : 0.5;
    if (calm) {
      omega[i] = a + ((b - a) * (i + u)) / count;
      amplitude[i] = 0;
    } else if (binning === 'equal-energy') {
      omega[i] = inverseMonotone(cdf.omega, cdf.energy, ((i + u) / count) * total);
      amplitude[i] = Math.sqrt((2 * total) / count);
    } else {
      const lo = a + ((b - a) * i) / count;
      const hi = a + ((b - a) * (i + 1)) / count;
      const eLo = interpolateLinear(cdf.omega, cdf.energy, lo);
      const eHi = interpolateLinear(cdf.omega, cdf.energy, hi);
      const binEnergy = Math.max(0, eHi - eLo);
      // The energy midpoint of the bin when not jittered: a component sits where its energy is.
      omega[i] = jitter ? lo + u * (hi - lo) : binEnergy > 0 ? inverseMonotone(cdf.omega, cdf.energy, 0.5 * (eLo + eHi)) : 0.5 * (lo + hi);
      amplitude[i] = Math.sqrt(2 * binEnergy);
    }
  }
  return { omega, amplitude };
}

/**
 * One direction per component [rad] into `out` (its length is the component count): heading + θ, θ drawn by
 * stratified inverse-CDF sampling of the spreading function. Returns `out`.
 */
function spreadDirectionsInto(spreading: DirectionalSpreading, heading: number, random: SeededRandom, out: Float64Array): Float64Array {
  const count = out.length;
  const m = 2048;
  const theta = new Float64Array(m);
  const cum = new Float64Array(m);
  const hw = spreading.halfWidth;
  const h = (2 * hw) / (m - 1);
  let prev = spreading.density(-hw);
  theta[0] = -hw;
  for (let j = 1; j < m; j++) {
    theta[j] = -hw + j * h;
    const d = spreading.density(theta[j]!);
    cum[j] = cum[j - 1]! + 0.5 * (d + prev) * h;
    prev = d;
  }
  const strata = random.permutation(new Uint32Array(count));
  for (let i = 0; i < count; i++) {
    const q = ((strata[i]! + random.next()) / count) * cum[m - 1]!;
    out[i] = heading + inverseMonotone(theta, cum, q);
  }
  return out;
}
