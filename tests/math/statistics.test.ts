import { describe, expect, it } from 'vitest';
import { medianInPlace, medianOfSorted, percentile, sortPrefix } from '../../src/math/statistics';

describe('statistics', () => {
  it('must take the value at index ⌊p·n⌋: always one of the values, the upper middle for an even count', () => {
    const sorted = Float64Array.from({ length: 100 }, (_, i) => i + 1);
    expect(percentile(sorted, 0.5)).toBe(51);
    expect(percentile(sorted, 0.99)).toBe(100);
    expect(percentile(sorted, 0)).toBe(1);
    expect(percentile(sorted, 1)).toBe(100);
    expect(percentile([1, 2, 3, 4], 0.5)).toBe(3);
    // The jump limits' case: p = 0.999 of 6000 values is the 5995th (index 5994).
    expect(percentile(Float64Array.from({ length: 6000 }, (_, i) => i), 0.999)).toBe(5994);
    expect(percentile(new Float64Array(0), 0.5)).toBeNull();
  });

  it('must take the median as the mean of the two middle values for an even count, 0 for none', () => {
    expect(medianInPlace(Float64Array.from([3, 1, 2, 10]), 4)).toBe(2.5);
    expect(medianInPlace(Float64Array.from([5, 1, 3]), 3)).toBe(3);
    expect(medianInPlace(new Float64Array(3), 0)).toBe(0);
    expect(medianOfSorted([1, 2, 4, 8], 4)).toBe(3);
  });

  it('must sort only the prefix it is given and leave the rest of the buffer as it was', () => {
    const values = Float32Array.from([4, 2, 3, 1, -7, 9]);
    sortPrefix(values, 4);
    expect([...values]).toEqual([1, 2, 3, 4, -7, 9]);
    const buffer = Float64Array.from([9, 1, 5, -1, -2]);
    expect(medianInPlace(buffer, 3)).toBe(5);
    expect([buffer[3], buffer[4]]).toEqual([-1, -2]);
  });
});
