import { SENSOR_JOINT_COUNT } from '../skeleton/sensorJoints';
import type { SensorFrame } from '../synthesis/sensorFrame';
import type { BaselineMethod } from './BaselineMethod';
import { NeutralPose } from './neutralPose';

/**
 * `hold`: a joint with pc > 0 as it is; a joint now null or at pc = 0 keeps the last value it had
 * with pc > 0, or the neutral standing pose before it ever had one.
 */
export class HoldBaseline implements BaselineMethod {
  readonly name = 'hold' as const;
  readonly predicted = new Float32Array(SENSOR_JOINT_COUNT * 3);
  private readonly seen = new Uint8Array(SENSOR_JOINT_COUNT);
  private readonly neutral = new NeutralPose();

  reset(): void {
    this.seen.fill(0);
    this.neutral.reset();
  }

  processFrame(frame: SensorFrame): void {
    this.neutral.observe(frame);
    for (let j = 0; j < SENSOR_JOINT_COUNT; j++) {
      if (frame.confidences[j] > 0) {
        for (let c = 0; c < 3; c++) this.predicted[j * 3 + c] = frame.positions[j * 3 + c];
        this.seen[j] = 1;
      } else if (this.seen[j] === 0) {
        this.neutral.joint(j, this.predicted, j * 3);
      }
    }
  }
}
