import type { RecordedJoint } from '../../src/recording/recordingTypes';
import { SENSOR_INDEX, SENSOR_JOINTS, SENSOR_JOINTS_WITHOUT_ORIENTATION } from '../../src/skeleton/sensorJoints';
import { NITE_JOINT_COUNT } from './niteConstants';
import type { NiteJoint } from './niteStructs';

/**
 * Conversion of NiTE2 joints to sensor space (skeleton-recording v1: mm, y up, z = distance
 * from the sensor, x to the sensor's right as seen from behind it, so a person facing the
 * sensor has their left hand at the larger x; joint names are the person's anatomical sides).
 *
 * Assumption (default, no option set): NiTE2's real-world coordinates are OpenNI's — mm,
 * x growing to the right of the scene as the sensor sees it (with depth mirroring off), y up,
 * z the distance — and NiTE's LEFT_* / RIGHT_* joints are the person's own sides. That is
 * sensor space already, so the default conversion only sanitises values. Whether a given
 * driver mirrors the depth stream (libfreenect's OpenNI2 driver starts unmirrored; OpenNI2's
 * PS1080 driver is reported to mirror by default) is for a real sensor to confirm;
 * docs/nite2.md gives the two-step check and the switches:
 *   mirror     x → −x, and every orientation mirrored the same way;
 *   swapSides  NiTE's LEFT_* joints are taken as the person's right side and vice versa.
 * A mirrored depth stream tracked by a tracker that fits a person facing it needs both.
 */
export interface NiteAxisOptions {
  /** NiTE's x points to the sensor's left: negate x and mirror orientations. */
  readonly mirror: boolean;
  /** NiTE labels the person's left side RIGHT_*: exchange left and right joints. */
  readonly swapSides: boolean;
}

/** The mapping we believe in: NiTE2's space and labels are sensor space already. */
export const DEFAULT_NITE_AXES: NiteAxisOptions = Object.freeze({ mirror: false, swapSides: false });

/** For each sensor joint, the sensor joint of the other side (itself on the midline). */
export const SIDE_SWAP: readonly number[] = Object.freeze(
  SENSOR_JOINTS.map((name) => {
    const other = name.startsWith('left') ? name.replace('left', 'right') : name.replace('right', 'left');
    return SENSOR_INDEX[other as keyof typeof SENSOR_INDEX];
  }),
);

const HAS_ORIENTATION: readonly boolean[] = SENSOR_JOINTS.map((name) => !SENSOR_JOINTS_WITHOUT_ORIENTATION.includes(name));

/** Smallest quaternion norm accepted; NiTE writes (0, 0, 0, 0) where it has no orientation. */
const MIN_QUATERNION_NORM = 1e-6;

/**
 * Converts one NiTE skeleton (15 joints in NiteJointType order) to 15 recorded joints in
 * SENSOR_JOINTS order. Position confidences are clamped to [0, 1]; a joint with a non-finite
 * coordinate gets pc = 0 (its position is then meaningless, as the format allows) and
 * coordinates 0. Hands and feet get identity orientation with qc = 0; a zero or non-finite
 * quaternion becomes identity with qc = 0; others are normalised. Does not modify `joints`.
 * Allocates the result.
 */
export function niteJointsToSensor(joints: readonly NiteJoint[], options: NiteAxisOptions = DEFAULT_NITE_AXES): RecordedJoint[] {
  if (joints.length !== NITE_JOINT_COUNT) {
    throw new RangeError(`a NiTE skeleton has ${NITE_JOINT_COUNT} joints, got ${joints.length}`);
  }
  const result: RecordedJoint[] = [];
  for (let index = 0; index < NITE_JOINT_COUNT; index++) {
    const source = joints[options.swapSides ? SIDE_SWAP[index] : index];
    result.push(niteJointToSensor(source, HAS_ORIENTATION[index], options.mirror));
  }
  return result;
}

/** Converts one NiTE joint; `hasOrientation` is false for hands and feet. */
export function niteJointToSensor(joint: NiteJoint, hasOrientation: boolean, mirror: boolean): RecordedJoint {
  const { x, y, z } = joint.position;
  const positionFinite = Number.isFinite(x) && Number.isFinite(y) && Number.isFinite(z);
  // `+ 0` turns −0 (mirroring 0) into 0, so JSON output and equality checks stay plain.
  const px = positionFinite ? (mirror ? -x : x) + 0 : 0;
  const py = positionFinite ? y : 0;
  const pz = positionFinite ? z : 0;
  const pc = positionFinite ? clampConfidence(joint.positionConfidence) : 0;

  const q = joint.orientation;
  const norm = Math.hypot(q.x, q.y, q.z, q.w);
  if (!hasOrientation || !Number.isFinite(norm) || norm < MIN_QUATERNION_NORM) {
    return [px, py, pz, pc, 0, 0, 0, 1, 0];
  }
  // Mirroring x is M = diag(−1, 1, 1); a rotation R becomes M·R·M, which for a quaternion
  // keeps x and w and negates y and z (the axis is a pseudovector: det(M)·M·axis).
  const qx = q.x / norm;
  const qy = (mirror ? -q.y : q.y) / norm + 0;
  const qz = (mirror ? -q.z : q.z) / norm + 0;
  const qw = q.w / norm;
  return [px, py, pz, pc, qx, qy, qz, qw, clampConfidence(joint.orientationConfidence)];
}

/** Confidence in [0, 1]; NaN counts as 0. */
function clampConfidence(value: number): number {
  if (!(value > 0)) return 0;
  return value > 1 ? 1 : value;
}
