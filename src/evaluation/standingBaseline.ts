import { SENSOR_INDEX, SENSOR_JOINT_COUNT } from '../skeleton/sensorJoints';
import { canonicalToSensorPosition, sensorToCanonicalPosition } from '../skeleton/sensorSpace';
import { BodyProportions } from '../synthesis/bodyProportions';
import type { SensorFrame } from '../synthesis/sensorFrame';
import type { BaselineMethod } from './BaselineMethod';

/** Cutoff of the low-pass on the shoulder line's heading, Hz (the synthesis's HEADING_CUTOFF, headingFilter.ts). */
export const STANDING_HEADING_CUTOFF = 1.5;
/** Frame time assumed between frames, seconds (the recordings' 30 fps). */
const FRAME_SECONDS = 1 / 30;

const J = SENSOR_INDEX;

/**
 * `standing`: a joint with pc > 0 as it is; a joint null or at pc = 0 from the database's mean
 * standing pose (standingPose.ts) hung from the sensed shoulders' midpoint (every tracker puts its
 * shoulders at the shoulder joints, not so its neck), turned with the sensed shoulder line's
 * heading (low-passed at STANDING_HEADING_CUTOFF) and scaled by the person's proportions
 * (BodyProportions.scale from the joints with pc > 0). Keeps the last placement while a shoulder
 * is missing. The privacy mode's "does the synthesis beat standing still?" reference.
 * Allocates nothing per frame.
 */
export class StandingBaseline implements BaselineMethod {
  readonly name = 'standing' as const;
  readonly predicted = new Float32Array(SENSOR_JOINT_COUNT * 3);
  private readonly proportions = new BodyProportions();
  private readonly canonical = new Float32Array(SENSOR_JOINT_COUNT * 3);
  private readonly seen = new Uint8Array(SENSOR_JOINT_COUNT);
  private readonly anchor = new Float64Array(3);
  private readonly point = new Float32Array(3);
  private heading = 0;
  private placed = false;

  /** @param pose [15×3] canonical metres relative to the shoulders' midpoint, facing +z (databaseStandingPose). */
  constructor(private readonly pose: Float32Array) {
    this.reset();
  }

  reset(): void {
    this.proportions.reset();
    this.anchor.set([0, 0, -2.5]);
    this.heading = 0;
    this.placed = false;
  }

  processFrame(frame: SensorFrame): void {
    for (let j = 0; j < SENSOR_JOINT_COUNT; j++) {
      this.seen[j] = frame.confidences[j] > 0 ? 1 : 0;
      sensorToCanonicalPosition(frame.positions, j * 3, this.canonical, j * 3);
    }
    this.proportions.update(this.canonical, this.seen);
    if (this.seen[J.leftShoulder] === 1 && this.seen[J.rightShoulder] === 1) {
      const l = J.leftShoulder * 3;
      const r = J.rightShoulder * 3;
      // The body's left axis (right → left) gives its heading (0 = facing +z), as NeutralPose.
      const sensed = Math.atan2(-(this.canonical[l + 2] - this.canonical[r + 2]), this.canonical[l] - this.canonical[r]);
      const alpha = this.placed ? 1 - Math.exp(-2 * Math.PI * STANDING_HEADING_CUTOFF * FRAME_SECONDS) : 1;
      this.heading += Math.atan2(Math.sin(sensed - this.heading), Math.cos(sensed - this.heading)) * alpha;
      for (let c = 0; c < 3; c++) this.anchor[c] = (this.canonical[l + c] + this.canonical[r + c]) / 2;
      this.placed = true;
    }
    for (let j = 0; j < SENSOR_JOINT_COUNT; j++) {
      if (this.seen[j] === 1) {
        for (let c = 0; c < 3; c++) this.predicted[j * 3 + c] = frame.positions[j * 3 + c];
        continue;
      }
      this.offset(j, this.proportions.scale, this.point);
      for (let c = 0; c < 3; c++) this.point[c] += this.anchor[c];
      canonicalToSensorPosition(this.point, 0, this.predicted, j * 3);
    }
  }

  /** Joint j of the pose relative to the shoulders' midpoint, turned by the heading and scaled (canonical m). */
  private offset(j: number, scale: number, out: Float32Array): void {
    const x = this.pose[j * 3] * scale;
    const y = this.pose[j * 3 + 1] * scale;
    const z = this.pose[j * 3 + 2] * scale;
    const c = Math.cos(this.heading);
    const s = Math.sin(this.heading);
    // Ry(heading): x' = c·x + s·z, z' = −s·x + c·z.
    out[0] = c * x + s * z;
    out[1] = y;
    out[2] = -s * x + c * z;
  }
}
