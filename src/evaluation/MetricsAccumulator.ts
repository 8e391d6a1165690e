import { LOWER_BODY_JOINTS, SENSOR_INDEX, SENSOR_JOINT_COUNT } from '../skeleton/sensorJoints';
import type { TakeMetrics } from './TakeMetricsAccumulator';
import { percentile } from '../math/statistics';

/**
 * The metrics object of docs/evaluation.md (../shared/spec/evaluation.md), field names as
 * there. Every field is present; a field that cannot be computed is null. The TakeMetrics
 * fields are there only in a `--without-truth` run (TakeMetricsAccumulator computes them).
 */
export interface MethodMetrics extends Partial<TakeMetrics> {
  mpjpe_mm: number | null;
  mpjpe_filled_mm: number | null;
  mpjpe_corrupt_mm: number | null;
  mpjpe_lower_mm: number | null;
  jitter: number | null;
  truth_jitter: number | null;
  detect: { precision: number | null; recall: number | null; f1: number | null } | null;
  rejected_rate: number | null;
  ms_per_frame: { median: number | null; p99: number | null };
  /** Only for the synthesis method: what it is (e.g. which filler completes the pose). */
  note?: string;
}

/** Per sensor joint: 1 for the joints of mpjpe_lower_mm (torso, hips, knees, feet). */
const LOWER: Uint8Array = Uint8Array.from({ length: SENSOR_JOINT_COUNT }, (_, j) => (LOWER_BODY_JOINTS.some((name) => SENSOR_INDEX[name] === j) ? 1 : 0));

/**
 * Sums for one method over any number of frames (one recording, or all of them: `merge`).
 * Means are pooled over (frame, joint) pairs, not averaged per recording.
 *
 * Per scored frame the caller gives, in sensor space (mm), the method's predicted positions and
 * the truth [15×3], and per joint: `unusable` (input null or pc = 0), `corrupt` (listed in
 * truth.corrupt), `candidate` (present with pc > 0) and `rejected` (the method did not take it
 * from the sensor). Jitter needs the three previous frames of the same recording: the caller
 * keeps them (JitterHistory) and passes the third differences here.
 *
 * A frame of a recording without truth (`--without-truth`) comes with `truth` null: it counts
 * for rejected_rate and jitter only, and a method scored on such frames alone has every
 * truth-based field null, `detect` included.
 */
export class MetricsAccumulator {
  private errorSum = 0;
  private errorCount = 0;
  private filledSum = 0;
  private filledCount = 0;
  private corruptSum = 0;
  private corruptCount = 0;
  private lowerSum = 0;
  private lowerCount = 0;
  private jitterSum = 0;
  private jitterCount = 0;
  private truthJitterSum = 0;
  private truthJitterCount = 0;
  private framesWithTruth = 0;
  private framesWithoutTruth = 0;
  private truePositives = 0;
  private falsePositives = 0;
  private falseNegatives = 0;
  private candidates = 0;
  private rejectedCount = 0;
  private readonly times: number[] = [];

  /**
   * @param rejects false for methods that by design take every present joint (raw, hold, rest):
   *   their `detect` is null.
   */
  constructor(private readonly rejects: boolean) {}

  /** Adds one scored frame; `truth` null for a frame without truth (then `corrupt` is not read). */
  addFrame(predicted: ArrayLike<number>, truth: ArrayLike<number> | null, unusable: Uint8Array, corrupt: Uint8Array, candidate: Uint8Array, rejected: Uint8Array): void {
    if (truth === null) {
      this.framesWithoutTruth++;
      for (let j = 0; j < SENSOR_JOINT_COUNT; j++) {
        if (candidate[j] === 0) continue;
        this.candidates++;
        if (rejected[j] === 1) this.rejectedCount++;
      }
      return;
    }
    this.framesWithTruth++;
    for (let j = 0; j < SENSOR_JOINT_COUNT; j++) {
      const p = j * 3;
      const error = Math.hypot(predicted[p] - truth[p], predicted[p + 1] - truth[p + 1], predicted[p + 2] - truth[p + 2]);
      this.errorSum += error;
      this.errorCount++;
      if (unusable[j] === 1 || corrupt[j] === 1) {
        this.filledSum += error;
        this.filledCount++;
      }
      if (corrupt[j] === 1) {
        this.corruptSum += error;
        this.corruptCount++;
      }
      if (LOWER[j] === 1) {
        this.lowerSum += error;
        this.lowerCount++;
      }
      if (candidate[j] === 1) {
        this.candidates++;
        if (rejected[j] === 1) {
          this.rejectedCount++;
          if (corrupt[j] === 1) this.truePositives++;
          else this.falsePositives++;
        } else if (corrupt[j] === 1) {
          this.falseNegatives++;
        }
      }
    }
  }

  /** Adds the jitter of one frame: sums over the 15 joints of |Δ³p|·fps³ (m/s³), predicted and truth (null without truth). */
  addJitter(predictedSum: number, truthSum: number | null): void {
    this.jitterSum += predictedSum;
    this.jitterCount += SENSOR_JOINT_COUNT;
    if (truthSum === null) return;
    this.truthJitterSum += truthSum;
    this.truthJitterCount += SENSOR_JOINT_COUNT;
  }

  /** Adds the wall time (ms) of one frame of the method's work. */
  addTime(ms: number): void {
    this.times.push(ms);
  }

  /** Adds everything another accumulator has seen. */
  merge(other: MetricsAccumulator): void {
    this.errorSum += other.errorSum;
    this.errorCount += other.errorCount;
    this.filledSum += other.filledSum;
    this.filledCount += other.filledCount;
    this.corruptSum += other.corruptSum;
    this.corruptCount += other.corruptCount;
    this.lowerSum += other.lowerSum;
    this.lowerCount += other.lowerCount;
    this.jitterSum += other.jitterSum;
    this.jitterCount += other.jitterCount;
    this.truthJitterSum += other.truthJitterSum;
    this.truthJitterCount += other.truthJitterCount;
    this.framesWithTruth += other.framesWithTruth;
    this.framesWithoutTruth += other.framesWithoutTruth;
    this.truePositives += other.truePositives;
    this.falsePositives += other.falsePositives;
    this.falseNegatives += other.falseNegatives;
    this.candidates += other.candidates;
    this.rejectedCount += other.rejectedCount;
    for (const time of other.times) this.times.push(time);
  }

  /** The metrics object (numbers rounded for the report). */
  toJson(): MethodMetrics {
    const mean = (sum: number, count: number, digits: number): number | null => (count > 0 ? round(sum / count, digits) : null);
    let detect: MethodMetrics['detect'] = null;
    // Detection is scored against truth.corrupt: nothing to say about frames that have no truth.
    const onlyWithoutTruth = this.framesWithTruth === 0 && this.framesWithoutTruth > 0;
    if (this.rejects && !onlyWithoutTruth) {
      const predictedPositive = this.truePositives + this.falsePositives;
      const positive = this.truePositives + this.falseNegatives;
      const precision = predictedPositive > 0 ? this.truePositives / predictedPositive : null;
      const recall = positive > 0 ? this.truePositives / positive : null;
      const f1 = precision === null || recall === null ? null : precision + recall > 0 ? (2 * precision * recall) / (precision + recall) : 0;
      detect = { precision: roundOrNull(precision, 4), recall: roundOrNull(recall, 4), f1: roundOrNull(f1, 4) };
    }
    const sorted = Float64Array.from(this.times).sort();
    return {
      mpjpe_mm: mean(this.errorSum, this.errorCount, 2),
      mpjpe_filled_mm: mean(this.filledSum, this.filledCount, 2),
      mpjpe_corrupt_mm: mean(this.corruptSum, this.corruptCount, 2),
      mpjpe_lower_mm: mean(this.lowerSum, this.lowerCount, 2),
      jitter: mean(this.jitterSum, this.jitterCount, 2),
      truth_jitter: mean(this.truthJitterSum, this.truthJitterCount, 2),
      detect,
      rejected_rate: this.candidates > 0 ? round(this.rejectedCount / this.candidates, 5) : null,
      ms_per_frame: { median: roundOrNull(percentile(sorted, 0.5), 4), p99: roundOrNull(percentile(sorted, 0.99), 4) },
    };
  }
}

function round(value: number, digits: number): number {
  const factor = 10 ** digits;
  return Math.round(value * factor) / factor;
}

function roundOrNull(value: number | null, digits: number): number | null {
  return value === null ? null : round(value, digits);
}
