import { describe, expect, it } from 'vitest';
import { backoffDelay, DEFAULT_BACKOFF } from '../../src/client/backoff';

describe('backoffDelay', () => {
  it('must double from 0.5 s and stop at 10 s without jitter', () => {
    const delays = Array.from({ length: 8 }, (_, attempt) => backoffDelay(attempt, 0));
    expect(delays).toEqual([500, 1000, 2000, 4000, 8000, 10_000, 10_000, 10_000]);
  });

  it('must shorten by at most the jitter fraction, never lengthen', () => {
    for (let attempt = 0; attempt < 10; attempt++) {
      const base = backoffDelay(attempt, 0);
      for (const random of [0, 0.25, 0.5, 0.999]) {
        const delay = backoffDelay(attempt, random);
        expect(delay).toBeLessThanOrEqual(base);
        expect(delay).toBeGreaterThanOrEqual(base * (1 - DEFAULT_BACKOFF.jitter));
      }
    }
    expect(backoffDelay(0, 0.5)).toBeCloseTo(450, 9);
  });

  it('must stay finite and capped for huge attempt numbers and clamp bad randoms', () => {
    expect(backoffDelay(10_000, 0)).toBe(10_000);
    expect(backoffDelay(-3, 0)).toBe(500);
    expect(backoffDelay(0, 7)).toBeCloseTo(400, 9);
    expect(backoffDelay(0, -1)).toBe(500);
  });

  it('must honour custom options', () => {
    const options = { initialMs: 100, maxMs: 250, factor: 3, jitter: 0 };
    expect([0, 1, 2].map((attempt) => backoffDelay(attempt, 0.9, options))).toEqual([100, 250, 250]);
  });
});
