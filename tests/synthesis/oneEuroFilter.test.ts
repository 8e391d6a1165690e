import { describe, expect, it } from 'vitest';
import { OneEuroFilter } from '../../src/synthesis/oneEuroFilter';

describe('OneEuroFilter', () => {
  const settings = { minCutoff: 1, beta: 3, derivativeCutoff: 1 };

  it('must pass the first sample through and then remove most of the jitter of a still point', () => {
    const filter = new OneEuroFilter(1, settings);
    const out = new Float64Array(3);
    let state = 7;
    const noise = () => ((state = (state * 16807) % 2147483647) / 2147483647 - 0.5) * 0.02;
    filter.filter(0, [1, 2, 3], out, 1 / 30);
    expect(Array.from(out)).toEqual([1, 2, 3]);
    let rawSpread = 0;
    let filteredSpread = 0;
    for (let i = 0; i < 300; i++) {
      const sample = [1 + noise(), 2 + noise(), 3 + noise()];
      filter.filter(0, sample, out, 1 / 30);
      if (i > 60) {
        rawSpread += Math.abs(sample[0] - 1);
        filteredSpread += Math.abs(out[0] - 1);
      }
    }
    expect(filteredSpread).toBeLessThan(rawSpread * 0.4);
  });

  it('must keep up with a fast movement (little lag at speed)', () => {
    const filter = new OneEuroFilter(1, settings);
    const out = new Float64Array(3);
    const speed = 2; // m/s
    let lag = 0;
    for (let i = 0; i < 60; i++) {
      const x = (speed * i) / 30;
      filter.filter(0, [x, 0, 0], out, 1 / 30);
      lag = x - out[0];
    }
    // A fixed 1 Hz low-pass would lag speed / (2π · 1 Hz) ≈ 0.32 m; the adaptive cutoff far less.
    expect(lag).toBeGreaterThan(0);
    expect(lag).toBeLessThan(0.06);
  });

  it('must restart a point after reset', () => {
    const filter = new OneEuroFilter(2, settings);
    const out = new Float64Array(6);
    filter.filter(1, [0, 0, 0, 0, 0, 0], out, 1 / 30);
    filter.reset(1);
    filter.filter(1, [0, 0, 0, 5, 5, 5], out, 1 / 30);
    expect(Array.from(out.subarray(3))).toEqual([5, 5, 5]);
  });
});
