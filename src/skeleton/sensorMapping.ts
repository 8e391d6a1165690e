import { BONE_INDEX, type CanonicalBoneName, CANONICAL_BONES } from './canonicalSkeleton';
import { SENSOR_JOINTS, type SensorJointName } from './sensorJoints';

/**
 * Where each of the 15 sensor joints sits on the canonical skeleton, and which bone's
 * orientation it reports.
 *
 * A sensor joint's position is `site.bone`'s joint plus `site.offset` (metres, in that bone's
 * frame, scaled with the bone). The orientation of a sensor joint is that of the bone that
 * starts at it (skeleton-recording v1): head → head, neck → neck, torso → chest,
 * shoulder → upper arm, elbow → forearm, hip → thigh, knee → shin; hands and feet report none.
 */
export interface SensorJointSite {
  /** Canonical bone whose joint (start) the sensor joint is attached to. */
  readonly bone: CanonicalBoneName;
  /** Offset from that joint, metres, in the bone's rest frame. */
  readonly offset: readonly [number, number, number];
  /** Canonical bone whose world orientation this sensor joint reports, or null (hands, feet). */
  readonly orientationBone: CanonicalBoneName | null;
}

export const SENSOR_JOINT_SITES: Readonly<Record<SensorJointName, SensorJointSite>> = Object.freeze({
  // NiTE2's head joint is the centre of the head, about 9 cm above the top of the neck.
  head: { bone: 'head', offset: [0, 0.09, 0], orientationBone: 'head' },
  // NiTE2's neck sits between the shoulders, at the base of the neck.
  neck: { bone: 'neck', offset: [0, 0, 0], orientationBone: 'neck' },
  leftShoulder: { bone: 'leftUpperArm', offset: [0, 0, 0], orientationBone: 'leftUpperArm' },
  rightShoulder: { bone: 'rightUpperArm', offset: [0, 0, 0], orientationBone: 'rightUpperArm' },
  leftElbow: { bone: 'leftLowerArm', offset: [0, 0, 0], orientationBone: 'leftLowerArm' },
  rightElbow: { bone: 'rightLowerArm', offset: [0, 0, 0], orientationBone: 'rightLowerArm' },
  // NiTE2's hand joint is near the palm, a few centimetres past the wrist.
  leftHand: { bone: 'leftHand', offset: [0.05, 0, 0], orientationBone: null },
  rightHand: { bone: 'rightHand', offset: [-0.05, 0, 0], orientationBone: null },
  // NiTE2's torso joint is the middle of the trunk, halfway between hips and neck.
  torso: { bone: 'chest', offset: [0, 0, 0], orientationBone: 'chest' },
  leftHip: { bone: 'leftUpperLeg', offset: [0, 0, 0], orientationBone: 'leftUpperLeg' },
  rightHip: { bone: 'rightUpperLeg', offset: [0, 0, 0], orientationBone: 'rightUpperLeg' },
  leftKnee: { bone: 'leftLowerLeg', offset: [0, 0, 0], orientationBone: 'leftLowerLeg' },
  rightKnee: { bone: 'rightLowerLeg', offset: [0, 0, 0], orientationBone: 'rightLowerLeg' },
  leftFoot: { bone: 'leftFoot', offset: [0, 0, 0], orientationBone: null },
  rightFoot: { bone: 'rightFoot', offset: [0, 0, 0], orientationBone: null },
});

/** Per sensor joint (NiTE2 order): index of the canonical bone it is attached to. */
export const SENSOR_SITE_BONE: Int8Array = Int8Array.from(SENSOR_JOINTS, (name) => BONE_INDEX[SENSOR_JOINT_SITES[name].bone]);

/** Per sensor joint: site offsets [15×3], metres, in the site bone's rest frame. */
export const SENSOR_SITE_OFFSETS: Float32Array = Float32Array.from(SENSOR_JOINTS.flatMap((name) => SENSOR_JOINT_SITES[name].offset));

/** Per sensor joint: index of the bone whose orientation it reports, or -1. */
export const SENSOR_ORIENTATION_BONE: Int8Array = Int8Array.from(SENSOR_JOINTS, (name) => {
  const bone = SENSOR_JOINT_SITES[name].orientationBone;
  return bone === null ? -1 : BONE_INDEX[bone];
});

/**
 * Canonical bones whose rotation the sensor determines, with the sensor joints that determine
 * it: the bone's swing comes from the direction `from → to`; twist, where available, from the
 * orientation of `from` or from the torso. Bones not listed here are never sensed (M_na).
 */
export interface SensedBone {
  readonly bone: CanonicalBoneName;
  readonly from: SensorJointName;
  readonly to: SensorJointName;
}

export const SENSED_BONES: readonly SensedBone[] = Object.freeze([
  // The hips' heading and tilt come from the hip joints and the torso.
  { bone: 'hips', from: 'leftHip', to: 'rightHip' },
  // The upper body's lean comes from torso → neck (and the shoulder line); it is spread evenly
  // over spine, chest and upperChest.
  { bone: 'spine', from: 'torso', to: 'neck' },
  { bone: 'chest', from: 'torso', to: 'neck' },
  { bone: 'upperChest', from: 'torso', to: 'neck' },
  { bone: 'neck', from: 'neck', to: 'head' },
  // The clavicles point from the base of the neck to the sensed shoulders.
  { bone: 'leftShoulder', from: 'neck', to: 'leftShoulder' },
  { bone: 'rightShoulder', from: 'neck', to: 'rightShoulder' },
  { bone: 'head', from: 'neck', to: 'head' },
  { bone: 'leftUpperArm', from: 'leftShoulder', to: 'leftElbow' },
  { bone: 'leftLowerArm', from: 'leftElbow', to: 'leftHand' },
  { bone: 'rightUpperArm', from: 'rightShoulder', to: 'rightElbow' },
  { bone: 'rightLowerArm', from: 'rightElbow', to: 'rightHand' },
  // Hands continue their forearms: the wrist angle is not measured.
  { bone: 'leftHand', from: 'leftElbow', to: 'leftHand' },
  { bone: 'rightHand', from: 'rightElbow', to: 'rightHand' },
  { bone: 'leftUpperLeg', from: 'leftHip', to: 'leftKnee' },
  { bone: 'leftLowerLeg', from: 'leftKnee', to: 'leftFoot' },
  { bone: 'rightUpperLeg', from: 'rightHip', to: 'rightKnee' },
  { bone: 'rightLowerLeg', from: 'rightKnee', to: 'rightFoot' },
]);

/** Per bone: 1 where the sensor can determine its rotation (listed in SENSED_BONES), else 0. */
export const SENSABLE_BONE: Uint8Array = Uint8Array.from(CANONICAL_BONES, (bone) => (SENSED_BONES.some((sensed) => sensed.bone === bone) ? 1 : 0));

/** Canonical bones the sensor never determines (M_na): feet and toes (and the fingers the skeleton does not have). */
export const NEVER_SENSED_BONES: readonly CanonicalBoneName[] = Object.freeze(
  CANONICAL_BONES.filter((_, bone) => SENSABLE_BONE[bone] === 0),
);
