import { SENSOR_JOINTS, SENSOR_JOINT_COUNT, type SensorJointName } from '../skeleton/sensorJoints';

/**
 * The fields `npm run eval -- --without-truth` adds to every method (../shared/spec/evaluation.md,
 * "Recordings without truth"), all computed over the (frame, joint) pairs whose input was
 * present with pc > 0, none of them from truth. A field that cannot be computed is null.
 */
export interface TakeMetrics {
  /** rejected_rate per joint name (null for a joint never present). */
  rejected_by_joint: Record<SensorJointName, number | null>;
  /** Longest stretch of recording time, seconds, in which one present joint was continuously not taken from the sensor. */
  longest_rejection_s: number | null;
  /** Mean |predicted − input| (mm) over the pairs the method took from the sensor. */
  sensor_deviation_mm: number | null;
  /** Jitter of the input positions of present joints, m/s³ (as `jitter`). */
  input_jitter: number | null;
}

/**
 * Sums of the take metrics of one method over one recording (or over several: `merge`).
 *
 * A rejection stretch of joint j starts at the `t` of the first frame in which j is present and
 * not taken, and ends at the `t` of the first frame in which it is taken, missing (null, pc = 0),
 * or has no user; a stretch still open at the end of the recording ends one frame interval
 * after the last frame (`finish`). So a joint rejected in n consecutive frames at a steady
 * frame rate counts n / fps seconds.
 */
export class TakeMetricsAccumulator {
  private readonly candidates = new Float64Array(SENSOR_JOINT_COUNT);
  private readonly rejections = new Float64Array(SENSOR_JOINT_COUNT);
  /** Per joint: `t` (ms) at which its open rejection stretch began, NaN when none is open. */
  private readonly stretchStart = new Float64Array(SENSOR_JOINT_COUNT).fill(Number.NaN);
  private longestMs = 0;
  private deviationSum = 0;
  private deviationCount = 0;
  private inputJitterSum = 0;
  private inputJitterCount = 0;

  /**
   * Adds one scored frame at time `t` (ms): the method's predicted positions and the input
   * positions [15×3] mm, `candidate[j]` = 1 when the joint is present with pc > 0 and
   * `rejected[j]` = 1 when the method did not take that joint from the sensor.
   */
  addFrame(t: number, predicted: ArrayLike<number>, input: ArrayLike<number>, candidate: Uint8Array, rejected: Uint8Array): void {
    for (let j = 0; j < SENSOR_JOINT_COUNT; j++) {
      const open = !Number.isNaN(this.stretchStart[j]);
      if (candidate[j] === 0) {
        if (open) this.closeStretch(j, t);
        continue;
      }
      this.candidates[j]++;
      if (rejected[j] === 1) {
        this.rejections[j]++;
        if (!open) this.stretchStart[j] = t;
        continue;
      }
      if (open) this.closeStretch(j, t);
      const p = j * 3;
      this.deviationSum += Math.hypot(predicted[p] - input[p], predicted[p + 1] - input[p + 1], predicted[p + 2] - input[p + 2]);
      this.deviationCount++;
    }
  }

  /** A frame at time `t` (ms) with no user to score: every open stretch ends there. */
  interrupt(t: number): void {
    for (let j = 0; j < SENSOR_JOINT_COUNT; j++) if (!Number.isNaN(this.stretchStart[j])) this.closeStretch(j, t);
  }

  /** The end of the recording at `t` (ms; the last frame's t plus one frame interval). */
  finish(t: number): void {
    this.interrupt(t);
  }

  /** Adds the input jitter of one frame: the sum (m/s³) over `count` joints. */
  addInputJitter(sum: number, count: number): void {
    this.inputJitterSum += sum;
    this.inputJitterCount += count;
  }

  /** Adds everything another (finished) accumulator has seen. */
  merge(other: TakeMetricsAccumulator): void {
    for (let j = 0; j < SENSOR_JOINT_COUNT; j++) {
      this.candidates[j] += other.candidates[j];
      this.rejections[j] += other.rejections[j];
    }
    this.longestMs = Math.max(this.longestMs, other.longestMs);
    this.deviationSum += other.deviationSum;
    this.deviationCount += other.deviationCount;
    this.inputJitterSum += other.inputJitterSum;
    this.inputJitterCount += other.inputJitterCount;
  }

  /** The fields, rounded as the other metrics: rates to 1e−5, seconds to 1e−3, mm and m/s³ to 0.01. */
  toJson(): TakeMetrics {
    const byJoint = {} as Record<SensorJointName, number | null>;
    let present = 0;
    SENSOR_JOINTS.forEach((name, j) => {
      present += this.candidates[j];
      byJoint[name] = this.candidates[j] > 0 ? round(this.rejections[j] / this.candidates[j], 5) : null;
    });
    return {
      rejected_by_joint: byJoint,
      longest_rejection_s: present > 0 ? round(this.longestMs / 1000, 3) : null,
      sensor_deviation_mm: this.deviationCount > 0 ? round(this.deviationSum / this.deviationCount, 2) : null,
      input_jitter: this.inputJitterCount > 0 ? round(this.inputJitterSum / this.inputJitterCount, 2) : null,
    };
  }

  private closeStretch(joint: number, t: number): void {
    this.longestMs = Math.max(this.longestMs, t - this.stretchStart[joint]);
    this.stretchStart[joint] = Number.NaN;
  }
}

function round(value: number, digits: number): number {
  const factor = 10 ** digits;
  return Math.round(value * factor) / factor;
}
