import { Quaternion, Vector3 } from 'three';
import { BONE_INDEX, REST_OFFSETS } from '../skeleton/canonicalSkeleton';
import { posedSensorJoints, REST_ROTATIONS } from '../skeleton/restPose';
import { SENSOR_INDEX, SENSOR_JOINT_COUNT } from '../skeleton/sensorJoints';
import { canonicalToSensorPosition, sensorToCanonicalPosition } from '../skeleton/sensorSpace';
import { BodyProportions } from '../synthesis/bodyProportions';
import type { SensorFrame } from '../synthesis/sensorFrame';

/** Upper arms lowered from the T-pose to hang beside the body, radians (not quite vertical). */
const ARM_DROP = (80 * Math.PI) / 180;

/**
 * The 15 sensor joints of a neutral standing pose (arms hanging, legs straight), canonical metres,
 * canonical proportions, relative to the torso joint, facing +z (the sensor). Layout [15×3].
 */
export const NEUTRAL_POSE: Float32Array = (() => {
  const rotations = REST_ROTATIONS.slice();
  const q = new Quaternion();
  q.setFromAxisAngle(new Vector3(0, 0, 1), -ARM_DROP).toArray(rotations as unknown as number[], BONE_INDEX.leftUpperArm * 4);
  q.setFromAxisAngle(new Vector3(0, 0, 1), ARM_DROP).toArray(rotations as unknown as number[], BONE_INDEX.rightUpperArm * 4);
  const joints = new Float32Array(SENSOR_JOINT_COUNT * 3);
  posedSensorJoints(rotations, [0, 0, 0], REST_OFFSETS, joints);
  const torso = SENSOR_INDEX.torso * 3;
  const out = new Float32Array(SENSOR_JOINT_COUNT * 3);
  for (let j = 0; j < SENSOR_JOINT_COUNT; j++) for (let c = 0; c < 3; c++) out[j * 3 + c] = joints[j * 3 + c] - joints[torso + c];
  return out;
})();

/** Where the body is assumed to be before anything was seen: 2.5 m in front of the sensor, mm (sensor space). */
const DEFAULT_TORSO_MM: readonly number[] = [0, 0, 2500];

const J = SENSOR_INDEX;
/** Left/right pairs whose line gives the body's heading, in order of preference. */
const HEADING_PAIRS = Int8Array.from([J.leftShoulder, J.rightShoulder, J.leftHip, J.rightHip]);

/**
 * The neutral standing pose attached to the sensed body, for the baselines (none of which uses
 * the database): placed at the sensed torso (or at the sensed neck), turned to the heading of
 * the sensed shoulders (or hips), scaled by a simple proportion estimate from the joints with
 * pc > 0 (BodyProportions fed with them). Keeps the last placement when neither torso nor neck
 * is seen. Allocates nothing per frame.
 */
export class NeutralPose {
  private readonly proportions = new BodyProportions();
  private readonly canonical = new Float32Array(SENSOR_JOINT_COUNT * 3);
  private readonly seen = new Uint8Array(SENSOR_JOINT_COUNT);
  private readonly anchor = new Float64Array(3);
  private heading = 0;
  private readonly point = new Float32Array(3);

  constructor() {
    this.reset();
  }

  reset(): void {
    this.proportions.reset();
    sensorToCanonicalPosition(DEFAULT_TORSO_MM, 0, this.point, 0);
    this.anchor.set(this.point);
    this.heading = 0;
  }

  /** Follows the frame: proportions, anchor (the torso's place) and heading. */
  observe(frame: SensorFrame): void {
    for (let j = 0; j < SENSOR_JOINT_COUNT; j++) {
      this.seen[j] = frame.confidences[j] > 0 ? 1 : 0;
      sensorToCanonicalPosition(frame.positions, j * 3, this.canonical, j * 3);
    }
    this.proportions.update(this.canonical, this.seen);
    for (let k = 0; k < HEADING_PAIRS.length; k += 2) {
      const l = HEADING_PAIRS[k] * 3;
      const r = HEADING_PAIRS[k + 1] * 3;
      if (this.seen[HEADING_PAIRS[k]] === 1 && this.seen[HEADING_PAIRS[k + 1]] === 1) {
        // The body's left axis (right → left) gives its heading (0 = facing the sensor).
        this.heading = Math.atan2(-(this.canonical[l + 2] - this.canonical[r + 2]), this.canonical[l] - this.canonical[r]);
        break;
      }
    }
    const scale = this.proportions.scale;
    const from = this.seen[J.torso] === 1 ? J.torso : this.seen[J.neck] === 1 ? J.neck : -1;
    if (from < 0) return;
    this.offset(from, scale, this.point);
    for (let c = 0; c < 3; c++) this.anchor[c] = this.canonical[from * 3 + c] - this.point[c];
  }

  /** Writes where the neutral pose puts joint j, mm in sensor space, into out at outOffset. */
  joint(j: number, out: Float32Array, outOffset: number): void {
    this.offset(j, this.proportions.scale, this.point);
    for (let c = 0; c < 3; c++) this.point[c] += this.anchor[c];
    canonicalToSensorPosition(this.point, 0, out, outOffset);
  }

  /** Joint j of the neutral pose relative to the torso, turned by the heading and scaled (canonical m). */
  private offset(j: number, scale: number, out: Float32Array): void {
    const x = NEUTRAL_POSE[j * 3] * scale;
    const y = NEUTRAL_POSE[j * 3 + 1] * scale;
    const z = NEUTRAL_POSE[j * 3 + 2] * scale;
    const c = Math.cos(this.heading);
    const s = Math.sin(this.heading);
    // Ry(heading): x' = c·x + s·z, z' = −s·x + c·z.
    out[0] = c * x + s * z;
    out[1] = y;
    out[2] = -s * x + c * z;
  }
}
