import { medianInPlace } from '../../math/statistics';

/**
 * A bank of robust running estimates of slowly varying quantities (bone-length ratios, edge
 * lengths), one slot each, in preallocated typed arrays (no allocation per sample):
 *   - warm-up: the first `warmUpSamples` samples inside [min, max] are kept; the estimate starts
 *     as the mean of those within `outlierFraction` of their median (one glitched frame among
 *     them must not shift it);
 *   - then an exponential moving average (weight `rate` per sample) that ignores samples more
 *     than `outlierFraction` away from the estimate;
 *   - after `restartAfter` consecutive rejections the estimate is taken to be wrong (e.g. it
 *     warmed up on a bad pose) and the warm-up starts again.
 */
export interface RobustRunningMeanSettings {
  readonly warmUpSamples: number;
  readonly rate: number;
  readonly outlierFraction: number;
  readonly restartAfter: number;
}

export class RobustRunningMean {
  /** [n] current estimate per slot (meaningful where `ready` is 1). */
  readonly values: Float64Array;
  /** [n] 1 once a slot has finished its warm-up. */
  readonly ready: Uint8Array;
  private readonly samples: Float64Array;
  private readonly sorted: Float64Array;
  private readonly count: Int32Array;
  private readonly rejections: Int32Array;

  constructor(
    readonly size: number,
    private readonly settings: RobustRunningMeanSettings,
  ) {
    this.values = new Float64Array(size);
    this.ready = new Uint8Array(size);
    this.samples = new Float64Array(size * settings.warmUpSamples);
    this.sorted = new Float64Array(settings.warmUpSamples);
    this.count = new Int32Array(size);
    this.rejections = new Int32Array(size);
  }

  /** Forgets every slot. */
  reset(): void {
    this.values.fill(0);
    this.ready.fill(0);
    this.count.fill(0);
    this.rejections.fill(0);
  }

  /** Starts slot `slot` warmed up at `value` (a calibration measured it). */
  seed(slot: number, value: number): void {
    this.values[slot] = value;
    this.ready[slot] = 1;
    this.count[slot] = 0;
    this.rejections[slot] = 0;
  }

  /** Forgets slot `slot`: it warms up again. */
  forget(slot: number): void {
    this.ready[slot] = 0;
    this.count[slot] = 0;
    this.rejections[slot] = 0;
  }

  /**
   * Adds one sample to slot `slot`; samples outside [min, max] are ignored during the warm-up.
   * Returns true when the slot's estimate changed.
   */
  add(slot: number, sample: number, min: number, max: number): boolean {
    const s = this.settings;
    if (this.ready[slot] === 0) {
      if (!(sample >= min && sample <= max)) return false;
      const n = s.warmUpSamples;
      this.samples[slot * n + this.count[slot]] = sample;
      this.count[slot]++;
      if (this.count[slot] < n) return false;
      this.values[slot] = this.trimmedMean(slot);
      this.ready[slot] = 1;
      this.rejections[slot] = 0;
      return true;
    }
    const estimate = this.values[slot];
    if (!(Math.abs(sample - estimate) <= s.outlierFraction * Math.abs(estimate))) {
      if (++this.rejections[slot] >= s.restartAfter) {
        // Persistently different: the estimate, not the body, is wrong. Measure again.
        this.ready[slot] = 0;
        this.count[slot] = 0;
        this.rejections[slot] = 0;
      }
      return false;
    }
    this.rejections[slot] = 0;
    this.values[slot] = estimate + s.rate * (sample - estimate);
    return true;
  }

  /** Mean of the slot's warm-up samples within outlierFraction of their median. */
  private trimmedMean(slot: number): number {
    const n = this.settings.warmUpSamples;
    const sorted = this.sorted;
    for (let i = 0; i < n; i++) sorted[i] = this.samples[slot * n + i];
    const median = medianInPlace(sorted, n);
    let sum = 0;
    let kept = 0;
    for (let i = 0; i < n; i++) {
      if (Math.abs(sorted[i] - median) > this.settings.outlierFraction * Math.abs(median)) continue;
      sum += sorted[i];
      kept++;
    }
    return kept > 0 ? sum / kept : median;
  }
}
