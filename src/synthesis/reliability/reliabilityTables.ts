import { BONE_COUNT, BONE_INDEX, type CanonicalBoneName } from '../../skeleton/canonicalSkeleton';
import { SENSOR_INDEX, SENSOR_JOINT_COUNT, SENSOR_PARENT, type SensorJointName } from '../../skeleton/sensorJoints';
import { SENSED_BONES } from '../../skeleton/sensorMapping';
import { EDGE_COUNT, EDGE_JOINTS } from './boneLengthCue';

/**
 * Which joints, edges and trunk bones go with each canonical bone, for the estimator: tables built
 * once from SENSED_BONES, the sensor tree and the length edges. Layouts: [B×2] per bone, [B] per
 * bone, [15] per sensor joint; −1 = none.
 */

/** Joints that define each bone's rotation (for "was this bone trusted last frame"). */
function definingJoints(bone: number): [number, number] {
  const name = Object.keys(BONE_INDEX).find((key) => BONE_INDEX[key as CanonicalBoneName] === bone) as CanonicalBoneName;
  if (name === 'hips') return [SENSOR_INDEX.leftHip, SENSOR_INDEX.rightHip];
  if (name === 'spine' || name === 'chest' || name === 'upperChest') return [SENSOR_INDEX.torso, SENSOR_INDEX.neck];
  const sensed = SENSED_BONES.find((entry) => entry.bone === name);
  return sensed ? [SENSOR_INDEX[sensed.from], SENSOR_INDEX[sensed.to]] : [-1, -1];
}

/** Index of the length edge between joints a and b (either order), or −1. */
export function edgeBetween(a: number, b: number): number {
  for (let e = 0; e < EDGE_COUNT; e++) {
    const x = EDGE_JOINTS[e * 2];
    const y = EDGE_JOINTS[e * 2 + 1];
    if ((x === a && y === b) || (x === b && y === a)) return e;
  }
  return -1;
}

/** [B×2] defining joints per bone (−1 when the sensor never gives the bone). */
export const BONE_JOINTS: Int8Array = Int8Array.from(Array.from({ length: BONE_COUNT }, (_, bone) => definingJoints(bone)).flat());

/** Bones whose continuity counts as evidence on their length edge: the limb bones and the neck. */
const CONTINUITY_BONES: readonly CanonicalBoneName[] = ['neck', 'leftUpperArm', 'leftLowerArm', 'rightUpperArm', 'rightLowerArm', 'leftUpperLeg', 'leftLowerLeg', 'rightUpperLeg', 'rightLowerLeg'];
/** [B] the length edge between a bone's defining joints, or −1. */
export const BONE_EDGE_ANY: Int8Array = Int8Array.from({ length: BONE_COUNT }, (_, bone) => (BONE_JOINTS[bone * 2] < 0 ? -1 : edgeBetween(BONE_JOINTS[bone * 2], BONE_JOINTS[bone * 2 + 1])));
/** [B] the edge a bone's continuity is evidence on, or −1. */
export const BONE_EDGE: Int8Array = Int8Array.from({ length: BONE_COUNT }, (_, bone) => (CONTINUITY_BONES.some((name) => BONE_INDEX[name] === bone) ? BONE_EDGE_ANY[bone] : -1));

/**
 * Joint an uncovered bone direction blames: the hinge joint of the limb (knee, elbow). A thigh
 * or upper arm pointing where no one's does has its end misplaced; a shin or forearm bent the
 * impossible way has an ambiguous knee or elbow (the classic "knee flip" of depth trackers),
 * while the foot or hand at its end is where the depth image shows it. Trunk bones and the neck
 * blame nobody: their directions come from several joints, and a held-out person's head tilt is
 * often outside the database's cells (docs/reliability.md).
 */
const COVERAGE_BLAME_NAMES: Partial<Record<CanonicalBoneName, SensorJointName[]>> = {
  leftUpperArm: ['leftElbow'],
  rightUpperArm: ['rightElbow'],
  leftLowerArm: ['leftElbow'],
  rightLowerArm: ['rightElbow'],
  leftUpperLeg: ['leftKnee'],
  rightUpperLeg: ['rightKnee'],
  leftLowerLeg: ['leftKnee'],
  rightLowerLeg: ['rightKnee'],
};
/** [B×2] joints blamed by an uncovered bone, −1 = none. */
export const COVERAGE_BLAME: Int8Array = Int8Array.from(
  Array.from({ length: BONE_COUNT }, (_, bone) => {
    const name = Object.keys(BONE_INDEX).find((key) => BONE_INDEX[key as CanonicalBoneName] === bone) as CanonicalBoneName;
    const joints = COVERAGE_BLAME_NAMES[name] ?? [];
    return [joints[0] ? SENSOR_INDEX[joints[0]] : -1, joints[1] ? SENSOR_INDEX[joints[1]] : -1];
  }).flat(),
);

/** [B] the trunk bone a limb bone's frame hangs from (chest for arms, hips for legs), or −1. */
export const TRUNK_OF: Int8Array = Int8Array.from({ length: BONE_COUNT }, (_, bone) => {
  const name = Object.keys(BONE_INDEX).find((key) => BONE_INDEX[key as CanonicalBoneName] === bone) as CanonicalBoneName;
  if (/(UpperArm|LowerArm)$/.test(name)) return BONE_INDEX.chest;
  if (/(UpperLeg|LowerLeg)$/.test(name)) return BONE_INDEX.hips;
  return -1;
});

/** [15] edge between each joint and its SENSOR_PARENT, or −1. */
export const PARENT_EDGE: Int8Array = Int8Array.from({ length: SENSOR_JOINT_COUNT }, (_, joint) => (SENSOR_PARENT[joint] < 0 ? -1 : edgeBetween(joint, SENSOR_PARENT[joint])));

export const LEFT_FOREARM_EDGE = edgeBetween(SENSOR_INDEX.leftElbow, SENSOR_INDEX.leftHand);
export const RIGHT_FOREARM_EDGE = edgeBetween(SENSOR_INDEX.rightElbow, SENSOR_INDEX.rightHand);
