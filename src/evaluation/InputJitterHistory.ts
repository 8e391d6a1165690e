import { SENSOR_JOINT_COUNT } from '../skeleton/sensorJoints';
import { MM_PER_METRE } from '../skeleton/sensorSpace';
import { jointJerk } from './JitterHistory';

/**
 * The jitter of the sensor's own input (`input_jitter` of ../shared/spec/evaluation.md): as
 * JitterHistory, |p(t) − 3p(t−1) + 3p(t−2) − p(t−3)| · fps³ in m/s³, but per joint and only over
 * the joints present with pc > 0 in all four frames (a joint that was missing has no input to
 * difference). Layout: a ring of 4 frames × [15×3] mm and a per-joint count of consecutive
 * present frames. Allocates nothing per frame.
 */
export class InputJitterHistory {
  private readonly ring = new Float64Array(4 * SENSOR_JOINT_COUNT * 3);
  private readonly present = new Uint8Array(SENSOR_JOINT_COUNT);
  private head = 0;
  /** Joints that contributed to the last push's sum. */
  lastCount = 0;

  /** Forgets the stream (a new recording, or a frame without a user). */
  reset(): void {
    this.present.fill(0);
    this.head = 0;
    this.lastCount = 0;
  }

  /**
   * Adds a frame: positions [15×3] mm and `usable[j]` = 1 for the joints present with pc > 0.
   * Returns the sum of the jitter (m/s³) over the joints present in this frame and the three
   * before it; their number is `lastCount`.
   */
  push(positions: ArrayLike<number>, usable: Uint8Array, fps: number): number {
    const size = SENSOR_JOINT_COUNT * 3;
    const base = this.head * size;
    for (let k = 0; k < size; k++) this.ring[base + k] = positions[k];
    const f0 = base;
    const f1 = ((this.head + 3) % 4) * size;
    const f2 = ((this.head + 2) % 4) * size;
    const f3 = ((this.head + 1) % 4) * size;
    this.head = (this.head + 1) % 4;
    const scale = (fps * fps * fps) / MM_PER_METRE;
    let sum = 0;
    this.lastCount = 0;
    for (let j = 0; j < SENSOR_JOINT_COUNT; j++) {
      this.present[j] = usable[j] === 1 ? Math.min(4, this.present[j] + 1) : 0;
      if (this.present[j] < 4) continue;
      sum += jointJerk(this.ring, f0, f1, f2, f3, j) * scale;
      this.lastCount++;
    }
    return sum;
  }
}
