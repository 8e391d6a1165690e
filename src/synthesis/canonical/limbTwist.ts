import { Quaternion, Vector3 } from 'three';

/** Direction of the elbow bend in the upper arm's frame, as the angle from +z toward +y (radians). */
export const ELBOW_BEND_ANGLE = Math.atan2(0.404, 0.7);
/** Bend (sine of the angle between the bones) under which a limb counts as straight: no twist from its plane. */
const STRAIGHT_LIMB = 0.17;
/** Bend above which the twist from the limb's plane applies in full (smoothstep from STRAIGHT_LIMB). */
const BENT_LIMB = 0.42;

// The bones' long axes in their own frames (never written): the upper arm's x, the thigh's y.
const UPPER_ARM_AXIS = new Vector3(1, 0, 0);
const THIGH_AXIS = new Vector3(0, 1, 0);
const boneInverse = new Quaternion();
const childInBone = new Vector3();
const twist = new Quaternion();

function smoothstep(edge0: number, edge1: number, x: number): number {
  const t = Math.min(1, Math.max(0, (x - edge0) / (edge1 - edge0)));
  return t * t * (3 - 2 * t);
}

function wrapAngle(angle: number): number {
  return Math.atan2(Math.sin(angle), Math.cos(angle));
}

/** `childDirection` (unit, world) in the frame of a bone whose world rotation is `bone` → childInBone: it decides the bone's twist. */
function childInBoneFrame(bone: Quaternion, childDirection: Vector3): Vector3 {
  return childInBone.copy(childDirection).applyQuaternion(boneInverse.copy(bone).invert());
}

/**
 * Twists an upper arm's world rotation `upperArm` (in place) about the arm so the forearm
 * (`forearmDirection`, unit, world) bends in CMU's elbow plane: forward and 30° up in the upper
 * arm's frame (ELBOW_BEND_ANGLE, measured on the shipped database). A nearly straight arm keeps
 * less of the twist, a straight one none.
 */
export function twistToElbowPlane(upperArm: Quaternion, forearmDirection: Vector3): void {
  const forearm = childInBoneFrame(upperArm, forearmDirection);
  const bend = Math.sqrt(forearm.y * forearm.y + forearm.z * forearm.z);
  const weight = smoothstep(STRAIGHT_LIMB, BENT_LIMB, bend);
  if (weight === 0) return;
  const angle = (ELBOW_BEND_ANGLE - Math.atan2(forearm.y, forearm.z)) * weight;
  twist.setFromAxisAngle(UPPER_ARM_AXIS, wrapAngle(angle));
  upperArm.multiply(twist);
}

/**
 * Twists a thigh's world rotation `thigh` (in place) about the thigh so the shin (`shinDirection`,
 * unit, world) bends in the thigh's sagittal plane. A nearly straight leg keeps less of the twist,
 * a straight one none. A knee bent the wrong way leaves the twist alone, so that it stays visible
 * to the pose-constraint cue.
 */
export function twistToKneePlane(thigh: Quaternion, shinDirection: Vector3): void {
  const shin = childInBoneFrame(thigh, shinDirection);
  const bend = Math.sqrt(shin.x * shin.x + shin.z * shin.z);
  // Only a knee that bends the shin backwards (child toward −z), the anatomical way, defines the thigh's twist.
  const chi = Math.atan2(shin.x, -shin.z);
  if (Math.abs(chi) > Math.PI / 2) return;
  const weight = smoothstep(STRAIGHT_LIMB, BENT_LIMB, bend);
  if (weight === 0) return;
  twist.setFromAxisAngle(THIGH_AXIS, -chi * weight);
  thigh.multiply(twist);
}
