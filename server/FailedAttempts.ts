/**
 * Counts failed publish-token attempts per remote address, so the token cannot be guessed by
 * trying: after `limit` failures within `windowMs`, that address is refused without a check
 * until the oldest of those failures is `windowMs` old. At most `maxAddresses` are tracked
 * (the oldest is forgotten first), so a flood of addresses cannot grow memory.
 */
export class FailedAttempts {
  private readonly failures = new Map<string, number[]>();

  constructor(
    readonly limit: number,
    readonly windowMs: number,
    private readonly maxAddresses = 10_000,
  ) {}

  /** Milliseconds until `address` may try again; 0 when it may try now. `now` in ms. */
  blockedFor(address: string, now: number): number {
    const times = this.recent(address, now);
    if (times.length < this.limit) return 0;
    return times[0] + this.windowMs - now;
  }

  /** Records one failure of `address` at `now`. */
  note(address: string, now: number): void {
    const times = this.recent(address, now);
    times.push(now);
    if (times.length > this.limit) times.shift();
    // Re-inserting keeps the map in order of last failure: the first key is the stalest.
    this.failures.delete(address);
    this.failures.set(address, times);
    if (this.failures.size > this.maxAddresses) this.failures.delete(this.failures.keys().next().value as string);
  }

  /** Addresses tracked now. */
  get size(): number {
    return this.failures.size;
  }

  private recent(address: string, now: number): number[] {
    const times = this.failures.get(address) ?? [];
    while (times.length > 0 && times[0] <= now - this.windowMs) times.shift();
    return times;
  }
}
