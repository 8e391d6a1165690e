/**
 * The simulator's seeded pseudo-random numbers: mulberry32 (32-bit state, period 2^32), which is
 * plenty for a few thousand frames and is bit-identical on every JavaScript engine because it
 * uses only 32-bit integer arithmetic (Math.imul). Math.random is never used: the same seed must
 * give the same recording, byte for byte.
 */

/** A seeded stream of random numbers. Each call advances the stream. */
export interface Rng {
  /** Uniform in [0, 1). */
  next(): number;
  /** Uniform in [min, max). */
  uniform(min: number, max: number): number;
  /** Uniform integer in [min, max] (both inclusive). */
  int(min: number, max: number): number;
  /** Standard normal (mean 0, standard deviation 1), Box–Muller. */
  gaussian(): number;
  /** One of `items`, chosen with probability proportional to `weights`. */
  pick<T>(items: readonly T[], weights?: readonly number[]): T;
}

/** Largest seed accepted: seeds are unsigned 32-bit integers. */
export const MAX_SEED = 0xffffffff;

/** Creates a mulberry32 stream from an unsigned 32-bit seed. */
export function createRng(seed: number): Rng {
  let state = seed >>> 0;
  let spareGaussian: number | null = null;
  const next = (): number => {
    state = (state + 0x6d2b79f5) >>> 0;
    let t = state;
    t = Math.imul(t ^ (t >>> 15), t | 1);
    t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
  return {
    next,
    uniform: (min, max) => min + (max - min) * next(),
    int: (min, max) => min + Math.floor(next() * (max - min + 1)),
    gaussian: () => {
      if (spareGaussian !== null) {
        const value = spareGaussian;
        spareGaussian = null;
        return value;
      }
      // 1 − u keeps the logarithm's argument in (0, 1].
      const radius = Math.sqrt(-2 * Math.log(1 - next()));
      const angle = 2 * Math.PI * next();
      spareGaussian = radius * Math.sin(angle);
      return radius * Math.cos(angle);
    },
    pick: <T>(items: readonly T[], weights?: readonly number[]): T => {
      if (items.length === 0) throw new Error('Rng.pick: no items to pick from');
      if (weights === undefined) return items[Math.floor(next() * items.length)];
      const total = weights.reduce((sum, weight) => sum + weight, 0);
      let threshold = next() * total;
      for (let i = 0; i < items.length; i++) {
        threshold -= weights[i];
        if (threshold < 0) return items[i];
      }
      return items[items.length - 1];
    },
  };
}

/**
 * A seed for one named purpose ("noise", "episodes", ...) derived from the user's seed, so
 * that the streams are independent: changing the scenario does not change the noise or the
 * placement drawn for the same seed. FNV-1a over the label, mixed with murmur3's finaliser.
 */
export function deriveSeed(seed: number, label: string): number {
  let hash = 0x811c9dc5;
  for (let i = 0; i < label.length; i++) hash = Math.imul(hash ^ label.charCodeAt(i), 0x01000193);
  let mixed = (hash ^ (seed >>> 0)) >>> 0;
  mixed = Math.imul(mixed ^ (mixed >>> 16), 0x85ebca6b);
  mixed = Math.imul(mixed ^ (mixed >>> 13), 0xc2b2ae35);
  return (mixed ^ (mixed >>> 16)) >>> 0;
}
