import { describe, expect, it } from 'vitest';
import { createRng, deriveSeed } from '../../src/math/rng';

describe('rng', () => {
  it('must give the same stream for the same seed and another for another seed', () => {
    const a = createRng(42);
    const b = createRng(42);
    const c = createRng(43);
    const streamA = Array.from({ length: 20 }, () => a.next());
    expect(Array.from({ length: 20 }, () => b.next())).toEqual(streamA);
    expect(Array.from({ length: 20 }, () => c.next())).not.toEqual(streamA);
  });

  it('must keep next() in [0, 1) and int() inside its inclusive bounds', () => {
    const rng = createRng(1);
    const values = Array.from({ length: 10_000 }, () => rng.next());
    const integers = new Set(Array.from({ length: 10_000 }, () => rng.int(2, 6)));
    expect(Math.min(...values)).toBeGreaterThanOrEqual(0);
    expect(Math.max(...values)).toBeLessThan(1);
    expect([...integers].sort()).toEqual([2, 3, 4, 5, 6]);
  });

  it('must draw standard normal numbers (mean 0, variance 1)', () => {
    const rng = createRng(7);
    const n = 20_000;
    let sum = 0;
    let sumSquares = 0;
    for (let i = 0; i < n; i++) {
      const value = rng.gaussian();
      sum += value;
      sumSquares += value * value;
    }
    expect(Math.abs(sum / n)).toBeLessThan(0.03);
    expect(sumSquares / n).toBeGreaterThan(0.95);
    expect(sumSquares / n).toBeLessThan(1.05);
  });

  it('must derive different, stable seeds for different purposes', () => {
    expect(deriveSeed(7, 'noise')).toBe(deriveSeed(7, 'noise'));
    expect(deriveSeed(7, 'noise')).not.toBe(deriveSeed(7, 'body'));
    expect(deriveSeed(7, 'noise')).not.toBe(deriveSeed(8, 'noise'));
    expect(Number.isInteger(deriveSeed(0xffffffff, 'x'))).toBe(true);
  });
});
