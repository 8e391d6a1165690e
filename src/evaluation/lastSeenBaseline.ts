import { SENSOR_JOINT_COUNT } from '../skeleton/sensorJoints';
import type { SensorFrame } from '../synthesis/sensorFrame';
import type { BaselineMethod } from './BaselineMethod';
import { NeutralPose } from './neutralPose';

/**
 * The rule `raw` and `hold` share: a joint the baseline accepts is taken as it is; any other
 * keeps the last accepted value, or the neutral standing pose before one was accepted. They
 * differ only in which joints they accept (`acceptsConfidence`).
 */
export abstract class LastSeenBaseline implements BaselineMethod {
  abstract readonly name: 'raw' | 'hold';
  readonly predicted = new Float32Array(SENSOR_JOINT_COUNT * 3);
  private readonly seen = new Uint8Array(SENSOR_JOINT_COUNT);
  private readonly neutral = new NeutralPose();

  /** Whether a joint with this position confidence (−1 = null) is taken from the sensor. */
  protected abstract acceptsConfidence(confidence: number): boolean;

  reset(): void {
    this.seen.fill(0);
    this.neutral.reset();
  }

  processFrame(frame: SensorFrame): void {
    this.neutral.observe(frame);
    for (let j = 0; j < SENSOR_JOINT_COUNT; j++) {
      if (this.acceptsConfidence(frame.confidences[j])) {
        for (let c = 0; c < 3; c++) this.predicted[j * 3 + c] = frame.positions[j * 3 + c];
        this.seen[j] = 1;
      } else if (this.seen[j] === 0) {
        this.neutral.joint(j, this.predicted, j * 3);
      }
    }
  }
}
