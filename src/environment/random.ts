/**
 * Seeded pseudo-random numbers, so that an irregular sea state is reproducible from its seed.
 *
 * Generator: xoshiro128** 1.1 (Blackman & Vigna, "Scrambled linear pseudorandom number generators",
 * ACM TOMS 47(4), 2021; reference C code at https://prng.di.unimi.it/xoshiro128starstar.c), 128-bit state,
 * period 2¹²⁸ − 1. The state is filled from the 32-bit seed with SplitMix32 so that nearby seeds
 * (0, 1, 2 …) give unrelated streams. Each instance owns its state: there is no global generator.
 */

import { VesselHydroError } from '../errors.js';

/** Thrown when a seed is not a finite number. */
export class RandomSeedError extends VesselHydroError {
  /** Creates the error with its message (name `RandomSeedError`, code `random.invalid-seed`, field `seed`). */
  constructor(message: string) {
    super('random.invalid-seed', message, { field: 'seed' });
    this.name = 'RandomSeedError';
  }
}

/**
 * The 32-bit finaliser of MurmurHash3 (SplitMix32's output step): a bijection of 32-bit unsigned integers that mixes
 * every input bit into every output bit.
 * @internal also seeds the cells of a study (`cellSeed`)
 */
export function mix32(z: number): number {
  z = Math.imul(z ^ (z >>> 16), 0x85ebca6b) >>> 0;
  z = Math.imul(z ^ (z >>> 13), 0xc2b2ae35) >>> 0;
  return (z ^ (z >>> 16)) >>> 0;
}

/** One step of SplitMix32 (a 32-bit variant of Steele, Lea & Flood's SplitMix64) used only for seeding. */
function splitMix32(state: Uint32Array): number {
  state[0] = (state[0]! + 0x9e3779b9) >>> 0;
  return mix32(state[0]!);
}

/**
 * A seeded stream of pseudo-random numbers (xoshiro128**). The same seed always gives the same stream,
 * in Node and in every browser.
 */
export class SeededRandom {
  /** The seed this stream started from (an integer; non-integers are truncated towards zero). */
  readonly seed: number;
  private readonly s = new Uint32Array(4);

  /**
   * Starts a stream from `seed`, filling the 128-bit state with SplitMix32.
   * @param seed any finite number; it is truncated to an integer and reduced modulo 2³².
   * @throws RandomSeedError if the seed is NaN or infinite.
   */
  constructor(seed: number) {
    if (!Number.isFinite(seed)) {
      throw new RandomSeedError(`SeededRandom: seed must be a finite number, got ${seed}; pass an integer such as 1 or 42.`);
    }
    this.seed = Math.trunc(seed);
    const mix = new Uint32Array([this.seed >>> 0]);
    for (let i = 0; i < 4; i++) this.s[i] = splitMix32(mix);
    // xoshiro must not start from the all-zero state (SplitMix32 never gives four zeros, but be explicit).
    if ((this.s[0]! | this.s[1]! | this.s[2]! | this.s[3]!) === 0) this.s[0] = 1;
  }

  /**
   * A stream that starts from an explicit xoshiro128** state (four 32-bit words, not all zero), for
   * reproducing reference test vectors; `seed` is then NaN-free but meaningless (0).
   */
  static fromState(s0: number, s1: number, s2: number, s3: number): SeededRandom {
    if (((s0 | s1 | s2 | s3) >>> 0) === 0) {
      throw new RandomSeedError('SeededRandom.fromState: the xoshiro128** state must not be all zero; pass at least one non-zero word.');
    }
    const r = new SeededRandom(0);
    r.s[0] = s0;
    r.s[1] = s1;
    r.s[2] = s2;
    r.s[3] = s3;
    return r;
  }

  /** Next raw 32-bit unsigned integer in [0, 2³²). */
  nextUint32(): number {
    const s = this.s;
    const s0 = s[0]!;
    const s1 = s[1]!;
    const s2 = s[2]!;
    const s3 = s[3]!;
    // result = rotl(s1 * 5, 7) * 9
    const m = Math.imul(s1, 5);
    const result = Math.imul((m << 7) | (m >>> 25), 9) >>> 0;
    const t = (s1 << 9) >>> 0;
    const n2 = (s2 ^ s0) >>> 0;
    const n3 = (s3 ^ s1) >>> 0;
    s[1] = s1 ^ n2;
    s[0] = s0 ^ n3;
    s[2] = n2 ^ t;
    s[3] = (n3 << 11) | (n3 >>> 21);
    return result;
  }

  /** Uniform number in [0, 1) with 32 bits of resolution. */
  next(): number {
    return this.nextUint32() / 4294967296;
  }

  /** Uniform number in [low, high). */
  uniform(low: number, high: number): number {
    return low + (high - low) * this.next();
  }

  /** Standard normal deviate (Box–Muller transform; one of the pair is discarded, so no hidden state). */
  normal(): number {
    const u1 = 1 - this.next(); // (0, 1]: log is finite
    const u2 = this.next();
    return Math.sqrt(-2 * Math.log(u1)) * Math.cos(2 * Math.PI * u2);
  }

  /** Fills `out` with a random permutation of 0 … out.length − 1 (Fisher–Yates) and returns it. */
  permutation<T extends Uint32Array | Int32Array | Float64Array>(out: T): T {
    const n = out.length;
    for (let i = 0; i < n; i++) out[i] = i;
    for (let i = n - 1; i > 0; i--) {
      const j = Math.floor(this.next() * (i + 1));
      const tmp = out[i]!;
      out[i] = out[j]!;
      out[j] = tmp;
    }
    return out;
  }
}
