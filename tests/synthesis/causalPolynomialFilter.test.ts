import { describe, expect, it } from 'vitest';
import { CausalPolynomialFilter } from '../../src/synthesis/causalPolynomialFilter';

describe('CausalPolynomialFilter', () => {
  it('must follow motion of constant acceleration with no lag, at even or uneven sample times', () => {
    for (const times of [Array.from({ length: 40 }, (_, i) => i / 30), Array.from({ length: 40 }, (_, i) => i / 30 + (i % 3) * 0.011)]) {
      const filter = new CausalPolynomialFilter(1, { window: 9, degree: 2 });
      const out = new Float64Array(3);
      for (const t of times) {
        const p = [100 + 400 * t - 250 * t * t, -30 * t, 7];
        filter.filter(0, p, out, t);
        expect(out[0]).toBeCloseTo(p[0], 6);
        expect(out[1]).toBeCloseTo(p[1], 6);
        expect(out[2]).toBeCloseTo(7, 6);
      }
    }
  });

  it('must average white noise on a still point down to about three quarters', () => {
    const filter = new CausalPolynomialFilter(1, { window: 17, degree: 2 });
    const out = new Float64Array(3);
    let seed = 11;
    const noise = () => ((seed = (seed * 16807) % 2147483647) / 2147483647 - 0.5) * 20;
    let squared = 0;
    let inputSquared = 0;
    let count = 0;
    for (let i = 0; i < 300; i++) {
      const sample = [noise(), noise(), noise()];
      filter.filter(0, sample, out, i / 30);
      if (i >= 17) {
        squared += out[0] * out[0];
        inputSquared += sample[0] * sample[0];
        count++;
      }
    }
    // A quadratic fit over 17 samples, evaluated at its newest end, keeps about √(9/17) ≈ 0.73 of white noise.
    expect(Math.sqrt(squared / inputSquared)).toBeLessThan(0.8);
    expect(Math.sqrt(squared / count)).toBeGreaterThan(1);
  });

  it('must pass samples through until it has enough for a fit, restart on reset, and refuse a window too small for its degree', () => {
    const filter = new CausalPolynomialFilter(2, { window: 5, degree: 2 });
    const out = new Float64Array(6);
    const input = [1, 2, 3, 40, 50, 60];
    filter.filter(1, input, out, 0);
    expect(Array.from(out.slice(3))).toEqual([40, 50, 60]);
    for (let i = 1; i < 5; i++) filter.filter(1, [0, 0, 0, 40 + i, 50, 60], out, i / 30);
    expect(out[3]).toBeCloseTo(44, 6);
    filter.reset(1);
    filter.filter(1, [0, 0, 0, -5, -5, -5], out, 1);
    expect(Array.from(out.slice(3))).toEqual([-5, -5, -5]);
    expect(() => new CausalPolynomialFilter(1, { window: 2, degree: 2 })).toThrow(RangeError);
  });
});
