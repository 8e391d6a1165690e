import { percentile } from '../math/statistics';

/**
 * A bounded record of latency samples (ms) with percentiles, for the stats and the page
 * benchmark. add() allocates nothing; percentile() sorts a copy (call it rarely).
 */
export class LatencySamples {
  private readonly values: Float64Array;
  private next = 0;
  private filled = 0;
  /** Samples ever added (the ring keeps the last `capacity`). */
  total = 0;

  constructor(capacity = 4096) {
    this.values = new Float64Array(capacity);
  }

  add(ms: number): void {
    if (!Number.isFinite(ms)) return;
    this.values[this.next] = ms;
    this.next = (this.next + 1) % this.values.length;
    if (this.filled < this.values.length) this.filled++;
    this.total++;
  }

  /** The samples held, oldest first (a copy). */
  toArray(): number[] {
    const out: number[] = [];
    const start = this.filled < this.values.length ? 0 : this.next;
    for (let i = 0; i < this.filled; i++) out.push(this.values[(start + i) % this.values.length]);
    return out;
  }

  /** Percentile, p in [0, 100] (math/statistics.ts's convention); NaN without samples. */
  percentile(p: number): number {
    return percentileOf(this.toArray(), p);
  }

  clear(): void {
    this.next = 0;
    this.filled = 0;
    this.total = 0;
  }
}

/** Percentile of `samples` (not modified), p in [0, 100], by math/statistics.ts's convention; NaN when empty. */
export function percentileOf(samples: readonly number[], p: number): number {
  const sorted = [...samples].sort((a, b) => a - b);
  return percentile(sorted, Math.min(Math.max(p, 0), 100) / 100) ?? Number.NaN;
}
