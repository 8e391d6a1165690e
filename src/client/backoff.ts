/**
 * Reconnect delays: capped exponential backoff with jitter. Pure.
 *
 * Attempt n (0 = the first retry after a connection was lost) waits
 *   base(n) = min(maxMs, initialMs · factor^n)
 * shortened by up to `jitter` of itself, so many pages that lost the same bridge do not all
 * knock again in the same millisecond: delay ∈ [base · (1 − jitter), base].
 */
export interface BackoffOptions {
  /** First delay, ms. */
  readonly initialMs: number;
  /** Largest delay, ms. */
  readonly maxMs: number;
  /** Growth per attempt. */
  readonly factor: number;
  /** Fraction of the delay that is random, in [0, 1). */
  readonly jitter: number;
}

export const DEFAULT_BACKOFF: BackoffOptions = Object.freeze({ initialMs: 500, maxMs: 10_000, factor: 2, jitter: 0.2 });

/**
 * Delay before reconnect attempt `attempt`, ms.
 *
 * @param attempt 0 for the first retry, then 1, 2, …
 * @param random a uniform number in [0, 1) (Math.random(), or fixed in tests).
 */
export function backoffDelay(attempt: number, random: number, options: BackoffOptions = DEFAULT_BACKOFF): number {
  const exponent = Math.max(0, Math.floor(attempt));
  // Past ~30 doublings the power overflows nothing useful; the cap has long been reached.
  const base = Math.min(options.maxMs, options.initialMs * Math.pow(options.factor, Math.min(exponent, 30)));
  const r = Math.min(Math.max(random, 0), 1);
  return base * (1 - options.jitter * r);
}
