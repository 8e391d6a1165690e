import { Quaternion, Vector3 } from 'three';
import { BONE_COUNT, BONE_PARENT } from './canonicalSkeleton';
import { SENSOR_JOINT_COUNT } from './sensorJoints';
import { SENSOR_SITE_BONE, SENSOR_SITE_OFFSETS } from './sensorMapping';

// Module-level scratch: the per-frame path allocates nothing.
const parentRotation = new Quaternion();
const localRotation = new Quaternion();
const offset = new Vector3();

/**
 * Forward kinematics of the canonical skeleton.
 *
 * @param localRotations [B×4] x,y,z,w local rotations (identity = rest pose).
 * @param rootPosition [3] world position of the hips joint, metres.
 * @param offsets [B×3] bone offsets (REST_OFFSETS, or a person's own proportions).
 * @param outPositions [B×3] world joint positions, written.
 * @param outRotations [B×4] world rotations, written.
 * @param bones how many bones to place, in index order (parents come first): the first `bones` only are written.
 */
export function forwardKinematics(
  localRotations: ArrayLike<number>,
  rootPosition: ArrayLike<number>,
  offsets: ArrayLike<number>,
  outPositions: Float32Array | Float64Array,
  outRotations: Float32Array | Float64Array,
  localOffset = 0,
  bones: number = BONE_COUNT,
): void {
  for (let bone = 0; bone < bones; bone++) {
    const parent = BONE_PARENT[bone];
    const r = localOffset + bone * 4;
    localRotation.set(localRotations[r], localRotations[r + 1], localRotations[r + 2], localRotations[r + 3]);
    if (parent < 0) {
      outRotations[bone * 4] = localRotation.x;
      outRotations[bone * 4 + 1] = localRotation.y;
      outRotations[bone * 4 + 2] = localRotation.z;
      outRotations[bone * 4 + 3] = localRotation.w;
      outPositions[bone * 3] = rootPosition[0];
      outPositions[bone * 3 + 1] = rootPosition[1];
      outPositions[bone * 3 + 2] = rootPosition[2];
      continue;
    }
    parentRotation.fromArray(outRotations as unknown as number[], parent * 4);
    offset.set(offsets[bone * 3], offsets[bone * 3 + 1], offsets[bone * 3 + 2]).applyQuaternion(parentRotation);
    outPositions[bone * 3] = outPositions[parent * 3] + offset.x;
    outPositions[bone * 3 + 1] = outPositions[parent * 3 + 1] + offset.y;
    outPositions[bone * 3 + 2] = outPositions[parent * 3 + 2] + offset.z;
    localRotation.premultiply(parentRotation);
    outRotations[bone * 4] = localRotation.x;
    outRotations[bone * 4 + 1] = localRotation.y;
    outRotations[bone * 4 + 2] = localRotation.z;
    outRotations[bone * 4 + 3] = localRotation.w;
  }
}

/**
 * Positions of the 15 sensor joints on a posed canonical skeleton.
 *
 * @param worldPositions [B×3] from forwardKinematics.
 * @param worldRotations [B×4] from forwardKinematics.
 * @param out [15×3] sensor joint positions in the same space and units, written.
 * @param siteScale scale applied to the site offsets (the person's size relative to the rest pose).
 */
export function sensorJointPositions(
  worldPositions: ArrayLike<number>,
  worldRotations: ArrayLike<number>,
  out: Float32Array | Float64Array,
  siteScale = 1,
): void {
  for (let joint = 0; joint < SENSOR_JOINT_COUNT; joint++) {
    const bone = SENSOR_SITE_BONE[joint];
    parentRotation.set(worldRotations[bone * 4], worldRotations[bone * 4 + 1], worldRotations[bone * 4 + 2], worldRotations[bone * 4 + 3]);
    offset
      .set(SENSOR_SITE_OFFSETS[joint * 3], SENSOR_SITE_OFFSETS[joint * 3 + 1], SENSOR_SITE_OFFSETS[joint * 3 + 2])
      .multiplyScalar(siteScale)
      .applyQuaternion(parentRotation);
    out[joint * 3] = worldPositions[bone * 3] + offset.x;
    out[joint * 3 + 1] = worldPositions[bone * 3 + 1] + offset.y;
    out[joint * 3 + 2] = worldPositions[bone * 3 + 2] + offset.z;
  }
}
