import { SourceError } from '../sources/SkeletonSource';

/** Settings of the live NiTE2 source beyond the library path. */
export interface NiteSourceOptions {
  /** NiTE's x points to the sensor's left: negate x, mirror orientations (HOTEN_NITE_MIRROR). */
  mirror?: boolean;
  /** NiTE's LEFT_* joints are the person's right side (HOTEN_NITE_SWAP_SIDES). */
  swapSides?: boolean;
  /**
   * niteSetSkeletonSmoothing factor in [0, 1] (0 = raw; HOTEN_NITE_SMOOTHING). Unset leaves
   * NiTE's own default; the pipeline has its own filters, so raw (0) is usually what you want.
   */
  smoothing?: number;
  /** How long stop() waits for a read in progress before giving up, ms. Default 2000. */
  stopTimeoutMs?: number;
}

const TRUE_WORDS = new Set(['1', 'true', 'yes', 'on']);
const FALSE_WORDS = new Set(['', '0', 'false', 'no', 'off']);

/**
 * Reads the NiTE2 source's switches from the environment: HOTEN_NITE_MIRROR,
 * HOTEN_NITE_SWAP_SIDES (1/0, true/false, yes/no, on/off) and HOTEN_NITE_SMOOTHING (a number
 * in [0, 1]). Throws SourceError SOURCE_INVALID naming the variable when a value is not one
 * of those, rather than guessing.
 */
export function niteOptionsFromEnv(env: Readonly<Record<string, string | undefined>>): NiteSourceOptions {
  const options: NiteSourceOptions = {
    mirror: readSwitch(env, 'HOTEN_NITE_MIRROR'),
    swapSides: readSwitch(env, 'HOTEN_NITE_SWAP_SIDES'),
  };
  const smoothing = env.HOTEN_NITE_SMOOTHING;
  if (smoothing !== undefined && smoothing.trim() !== '') {
    const factor = Number(smoothing);
    if (!Number.isFinite(factor) || factor < 0 || factor > 1) {
      throw new SourceError('SOURCE_INVALID', `HOTEN_NITE_SMOOTHING must be a number in [0, 1], got "${smoothing}"`);
    }
    options.smoothing = factor;
  }
  return options;
}

function readSwitch(env: Readonly<Record<string, string | undefined>>, name: string): boolean {
  const value = (env[name] ?? '').trim().toLowerCase();
  if (TRUE_WORDS.has(value)) return true;
  if (FALSE_WORDS.has(value)) return false;
  throw new SourceError('SOURCE_INVALID', `${name} must be 1 or 0 (true/false, yes/no, on/off), got "${env[name]}"`);
}
