import { BONE_COUNT, BONE_PARENT, REST_OFFSETS, REST_ROOT_POSITION } from './canonicalSkeleton';
import { forwardKinematics, sensorJointPositions } from './forwardKinematics';
import { SENSOR_JOINT_COUNT } from './sensorJoints';

// Module-level scratch for posedSensorJoints: it allocates nothing.
const scratchPositions = new Float32Array(BONE_COUNT * 3);
const scratchWorld = new Float32Array(BONE_COUNT * 4);

/**
 * The 15 sensor joints [15×3] of the canonical skeleton posed by `localRotations` [B×4]
 * (x, y, z, w) with its hips at `rootPosition` and bone `offsets` [B×3] (metres): forward
 * kinematics, then the sensor sites. Written into `out`; allocates nothing.
 */
export function posedSensorJoints(
  localRotations: ArrayLike<number>,
  rootPosition: ArrayLike<number>,
  offsets: ArrayLike<number>,
  out: Float32Array | Float64Array,
): void {
  forwardKinematics(localRotations, rootPosition, offsets, scratchPositions, scratchWorld);
  sensorJointPositions(scratchPositions, scratchWorld, out);
}

/** [B×4] the rest pose's local rotations: identity for every bone. */
export const REST_ROTATIONS: Float32Array = Float32Array.from({ length: BONE_COUNT * 4 }, (_, i) => (i % 4 === 3 ? 1 : 0));

/** [B×3] world joint positions of the rest pose (T-pose, hips at REST_ROOT_POSITION, feet at y = 0), metres. */
export const REST_JOINT_POSITIONS: Float64Array = (() => {
  const out = new Float64Array(BONE_COUNT * 3);
  for (let bone = 0; bone < BONE_COUNT; bone++) {
    const parent = BONE_PARENT[bone];
    for (let axis = 0; axis < 3; axis++) out[bone * 3 + axis] = parent < 0 ? REST_ROOT_POSITION[axis] : out[parent * 3 + axis] + REST_OFFSETS[bone * 3 + axis];
  }
  return out;
})();

/** [15×3] the sensor joints of the rest pose (hips at REST_ROOT_POSITION), metres. */
export const REST_SENSOR_JOINTS: Float32Array = (() => {
  const out = new Float32Array(SENSOR_JOINT_COUNT * 3);
  posedSensorJoints(REST_ROTATIONS, REST_ROOT_POSITION, REST_OFFSETS, out);
  return out;
})();

/** Distance (m) between sensor joints a and b of the rest pose. */
export function restSensorDistance(a: number, b: number): number {
  const j = REST_SENSOR_JOINTS;
  return Math.hypot(j[a * 3] - j[b * 3], j[a * 3 + 1] - j[b * 3 + 1], j[a * 3 + 2] - j[b * 3 + 2]);
}
