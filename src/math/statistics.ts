/**
 * Order statistics, one convention for the whole project.
 *
 *  - percentile(sorted, p), p in [0, 1]: the value at 0-based index ⌊p·n⌋ of the n sorted values
 *    (the last one for p = 1), i.e. the smallest value with more than p·n values at or below it.
 *    It is always one of the values, never an interpolation: p = 0.99 of the values 1..100 is
 *    100, p = 0.999 of 6000 values is the 5995th. The database's jump limits (p = 0.999) were
 *    tuned with it, so it is the convention everywhere.
 *  - median: the middle value, the mean of the two middle values for an even count (what the
 *    robust estimates want: it leans to neither side). Not percentile(…, 0.5), which for an even
 *    count is the upper middle value.
 *
 * Nothing here allocates: callers sort their own buffers (sortPrefix sorts a prefix in place).
 */

/** The p-quantile (p in [0, 1]) of `sorted` (ascending): the value at index ⌊p·n⌋; null when empty. */
export function percentile(sorted: ArrayLike<number>, p: number): number | null {
  const n = sorted.length;
  if (n === 0) return null;
  return sorted[Math.min(n - 1, Math.max(0, Math.floor(p * n)))];
}

/** Sorts values[0..n) ascending in place (an insertion sort: for the short lists of the per-frame path). */
export function sortPrefix(values: Float32Array | Float64Array, n: number): void {
  for (let i = 1; i < n; i++) {
    const value = values[i];
    let k = i - 1;
    while (k >= 0 && values[k] > value) {
      values[k + 1] = values[k];
      k--;
    }
    values[k + 1] = value;
  }
}

/** Median of the sorted (ascending) values[0..n); 0 for n = 0. */
export function medianOfSorted(values: ArrayLike<number>, n: number): number {
  if (n === 0) return 0;
  return n % 2 === 1 ? values[(n - 1) >> 1] : (values[n / 2 - 1] + values[n / 2]) / 2;
}

/** Median of values[0..n), which are sorted in place; 0 for n = 0. Allocates nothing. */
export function medianInPlace(values: Float32Array | Float64Array, n: number): number {
  sortPrefix(values, n);
  return medianOfSorted(values, n);
}
