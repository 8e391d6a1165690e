/**
 * Mean of the last `capacity` samples, in a preallocated ring. add() allocates nothing. Pure.
 */
export class RollingMean {
  private readonly values: Float64Array;
  private next = 0;
  private filled = 0;
  private sum = 0;

  constructor(capacity: number) {
    if (!(Number.isInteger(capacity) && capacity > 0)) throw new RangeError(`RollingMean capacity must be a positive integer (got ${capacity})`);
    this.values = new Float64Array(capacity);
  }

  /** Adds a sample; non-finite values are ignored (a missing measurement is not a zero). */
  add(value: number): void {
    if (!Number.isFinite(value)) return;
    if (this.filled === this.values.length) this.sum -= this.values[this.next];
    else this.filled++;
    this.values[this.next] = value;
    this.sum += value;
    this.next = (this.next + 1) % this.values.length;
  }

  /** Mean of the samples held, or NaN when there are none. */
  get mean(): number {
    return this.filled === 0 ? Number.NaN : this.sum / this.filled;
  }

  get count(): number {
    return this.filled;
  }

  clear(): void {
    this.next = 0;
    this.filled = 0;
    this.sum = 0;
  }
}
