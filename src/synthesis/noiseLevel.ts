import { SENSOR_JOINT_COUNT } from '../skeleton/sensorJoints';
import { medianInPlace } from '../math/statistics';

/**
 * How noisy this sensor is on this person now, from the input alone: the median over the reliable
 * joints of |third difference of the position| × fps³ (m/s³, the jitter metric of
 * spec/evaluation.md), averaged over about EMA_SECONDS. Real motion's third difference is a tenth
 * of a depth sensor's noise (truth 80 m/s³ against an input of 300–1300 on held-out recordings,
 * growing with the distance to the sensor), so this measures the noise. The smoothing of the
 * output follows it (SynthesisPipeline: NOISE_RESPONSE): a fixed smoothing that kept the clean
 * jitter within 1.4 × the truth's on the quieter draws let 1.9 × through on the noisier ones,
 * and one heavy enough for those lagged the quiet ones for nothing.
 *
 * The median leaves out a joint that jumps (a failure the cues have not caught yet: with the
 * mean, the jumps of the failure scenarios made the smoothing lag a frame more), and a frame's
 * sample more than OUTLIER_FACTOR × the estimate counts as OUTLIER_FACTOR × the estimate. Until
 * WARM_UP_FRAMES frames have a sample the estimate is REFERENCE_JITTER. A camera source's frames
 * 0.5–1 s apart give a small estimate (real motion over long steps): the cutoffs then sit at
 * NOISE_RESPONSE.max. Preallocated; update() allocates nothing.
 */
export const REFERENCE_JITTER = 560;
export const EMA_SECONDS = 2;
export const OUTLIER_FACTOR = 3;
export const WARM_UP_FRAMES = 30;

export class NoiseLevel {
  /** Current estimate, m/s³. */
  jitter = REFERENCE_JITTER;
  /** Frames that gave a sample since the last reset. */
  frames = 0;
  /** [15×3×3] the last three positions of each joint (mm), newest first. */
  private readonly history = new Float64Array(SENSOR_JOINT_COUNT * 9);
  /** [15] consecutive reliable samples in the history (up to 3). */
  private readonly run = new Uint8Array(SENSOR_JOINT_COUNT);
  private sum = 0;
  private readonly samples = new Float64Array(SENSOR_JOINT_COUNT);

  reset(): void {
    this.jitter = REFERENCE_JITTER;
    this.frames = 0;
    this.run.fill(0);
    this.sum = 0;
  }

  /** One frame: `positions` [15×3] mm, `reliable` [15], `dt` seconds since the last frame. */
  update(positions: ArrayLike<number>, reliable: Uint8Array, dt: number): void {
    let joints = 0;
    const cube = 1 / (dt * dt * dt);
    for (let j = 0; j < SENSOR_JOINT_COUNT; j++) {
      const h = j * 9;
      if (reliable[j] !== 1) {
        this.run[j] = 0;
        continue;
      }
      if (this.run[j] === 3) {
        let squared = 0;
        for (let c = 0; c < 3; c++) {
          const d = positions[j * 3 + c] - 3 * this.history[h + c] + 3 * this.history[h + 3 + c] - this.history[h + 6 + c];
          squared += d * d;
        }
        this.samples[joints++] = (Math.sqrt(squared) / 1000) * cube;
      }
      // Shift the history: newest first.
      for (let c = 0; c < 3; c++) {
        this.history[h + 6 + c] = this.history[h + 3 + c];
        this.history[h + 3 + c] = this.history[h + c];
        this.history[h + c] = positions[j * 3 + c];
      }
      if (this.run[j] < 3) this.run[j]++;
    }
    if (joints === 0 || !(dt > 0)) return;
    let sample = medianInPlace(this.samples, joints);
    if (this.frames >= WARM_UP_FRAMES) sample = Math.min(sample, OUTLIER_FACTOR * this.jitter);
    this.frames++;
    if (this.frames <= WARM_UP_FRAMES) {
      this.sum += sample;
      if (this.frames === WARM_UP_FRAMES) this.jitter = this.sum / WARM_UP_FRAMES;
      return;
    }
    this.jitter += (sample - this.jitter) * Math.min(1, dt / EMA_SECONDS);
  }
}
