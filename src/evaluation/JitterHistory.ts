import { SENSOR_JOINT_COUNT } from '../skeleton/sensorJoints';
import { MM_PER_METRE } from '../skeleton/sensorSpace';

/**
 * The last three frames of one position stream (a method's prediction, or the truth) of one
 * recording, for the jitter metric: |p(t) − 3p(t−1) + 3p(t−2) − p(t−3)| · fps³, in m/s³ with
 * positions in metres (the third finite difference approximates the third derivative, "jerk").
 * Layout: a ring of 4 frames × [15×3] mm. Allocates nothing per frame.
 */
export class JitterHistory {
  private readonly ring = new Float64Array(4 * SENSOR_JOINT_COUNT * 3);
  private count = 0;
  private head = 0;

  /** Forgets the stream (a new recording, or a gap in the scored frames). */
  reset(): void {
    this.count = 0;
    this.head = 0;
  }

  /**
   * Adds a frame ([15×3] mm) and returns the sum over the 15 joints of the jitter (m/s³), or −1
   * while fewer than four consecutive frames have been seen.
   */
  push(positions: ArrayLike<number>, fps: number): number {
    const size = SENSOR_JOINT_COUNT * 3;
    const base = this.head * size;
    for (let k = 0; k < size; k++) this.ring[base + k] = positions[k];
    this.head = (this.head + 1) % 4;
    this.count = Math.min(4, this.count + 1);
    if (this.count < 4) return -1;
    // Newest is at head−1, then head−2, head−3, head−4 (= head).
    const f0 = ((this.head + 3) % 4) * size;
    const f1 = ((this.head + 2) % 4) * size;
    const f2 = ((this.head + 1) % 4) * size;
    const f3 = this.head * size;
    const scale = (fps * fps * fps) / MM_PER_METRE;
    let sum = 0;
    for (let j = 0; j < SENSOR_JOINT_COUNT; j++) sum += jointJerk(this.ring, f0, f1, f2, f3, j) * scale;
    return sum;
  }
}

/**
 * |p(t) − 3p(t−1) + 3p(t−2) − p(t−3)| of joint j, in the positions' units: the four frames start
 * at offsets f0 (newest) … f3 (oldest) of `ring`, each [15×3].
 */
export function jointJerk(ring: Float64Array, f0: number, f1: number, f2: number, f3: number, j: number): number {
  let squared = 0;
  for (let c = 0; c < 3; c++) {
    const k = j * 3 + c;
    const d = ring[f0 + k] - 3 * ring[f1 + k] + 3 * ring[f2 + k] - ring[f3 + k];
    squared += d * d;
  }
  return Math.sqrt(squared);
}
