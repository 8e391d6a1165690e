import { SENSOR_JOINT_COUNT } from '../skeleton/sensorJoints';
import type { SensorFrame } from '../synthesis/sensorFrame';
import type { BaselineMethod } from './BaselineMethod';
import { NeutralPose } from './neutralPose';

/**
 * `rest`: a joint with pc > 0 as it is; a joint null or at pc = 0 from the neutral standing pose
 * attached to the sensed torso (or neck), scaled by a simple proportion estimate (NeutralPose).
 */
export class RestBaseline implements BaselineMethod {
  readonly name = 'rest' as const;
  readonly predicted = new Float32Array(SENSOR_JOINT_COUNT * 3);
  private readonly neutral = new NeutralPose();

  reset(): void {
    this.neutral.reset();
  }

  processFrame(frame: SensorFrame): void {
    this.neutral.observe(frame);
    for (let j = 0; j < SENSOR_JOINT_COUNT; j++) {
      if (frame.confidences[j] > 0) {
        for (let c = 0; c < 3; c++) this.predicted[j * 3 + c] = frame.positions[j * 3 + c];
      } else {
        this.neutral.joint(j, this.predicted, j * 3);
      }
    }
  }
}
