import { SENSOR_JOINT_COUNT } from '../skeleton/sensorJoints';

/**
 * The lag of a method's output behind the truth: the delay d (frames, in steps of 1/4) that
 * minimises the mean distance between the output now and the truth d frames ago (linearly
 * interpolated between frames), over the joints the method took from the sensor. Smoothing
 * delays motion; noise and offsets add the same amount to every delay, so the minimum is where
 * the motion lines up. Layout: a ring of the last MAX_LAG_FRAMES + 2 truth frames [15×3] mm.
 * Allocates nothing per frame.
 */
export const MAX_LAG_FRAMES = 4;
/** Delays tried per frame. */
export const LAG_STEPS_PER_FRAME = 4;
const DELAYS = MAX_LAG_FRAMES * LAG_STEPS_PER_FRAME + 1;
const RING = MAX_LAG_FRAMES + 2;

export class LagAccumulator {
  private readonly ring = new Float64Array(RING * SENSOR_JOINT_COUNT * 3);
  private readonly errorSums = new Float64Array(DELAYS);
  private count = 0;
  private head = 0;
  private frames = 0;

  /** A gap in the scored frames (or a new recording): delays do not reach across it. */
  interrupt(): void {
    this.count = 0;
    this.head = 0;
  }

  /** Adds one frame: predicted and truth [15×3] mm; `used[j]` = 1 for the joints taken from the sensor. */
  addFrame(predicted: ArrayLike<number>, truth: ArrayLike<number>, used: Uint8Array): void {
    const size = SENSOR_JOINT_COUNT * 3;
    this.ring.set(truth as ArrayLike<number>, this.head * size);
    this.head = (this.head + 1) % RING;
    this.count = Math.min(RING, this.count + 1);
    if (this.count < RING) return;
    let joints = 0;
    for (let j = 0; j < SENSOR_JOINT_COUNT; j++) if (used[j] === 1) joints++;
    if (joints === 0) return;
    for (let d = 0; d < DELAYS; d++) {
      const delay = d / LAG_STEPS_PER_FRAME;
      const whole = Math.floor(delay);
      const fraction = delay - whole;
      // Frame k back is at ring slot head − 1 − k.
      const a = ((this.head - 1 - whole + 2 * RING) % RING) * size;
      const b = ((this.head - 2 - whole + 2 * RING) % RING) * size;
      let sum = 0;
      for (let j = 0; j < SENSOR_JOINT_COUNT; j++) {
        if (used[j] !== 1) continue;
        let squared = 0;
        for (let c = 0; c < 3; c++) {
          const k = j * 3 + c;
          const delayed = (1 - fraction) * this.ring[a + k] + fraction * this.ring[b + k];
          const difference = predicted[k] - delayed;
          squared += difference * difference;
        }
        sum += Math.sqrt(squared);
      }
      this.errorSums[d] += sum / joints;
    }
    this.frames++;
  }

  /** The delay of least error, frames (null before any frame was scored). */
  get lagFrames(): number | null {
    if (this.frames === 0) return null;
    let best = 0;
    for (let d = 1; d < DELAYS; d++) if (this.errorSums[d] < this.errorSums[best]) best = d;
    return best / LAG_STEPS_PER_FRAME;
  }
}
