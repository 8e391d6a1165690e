/**
 * The 15 sensor joints of NiTE2, in NiTE2's order. This is the order of `joints` in the
 * skeleton-recording v1 header and of every flat buffer of sensor joints in the project
 * (positions [15×3] mm, confidences [15], orientations [15×4] x,y,z,w, orientation confidences [15]).
 */
export const SENSOR_JOINTS = [
  'head',
  'neck',
  'leftShoulder',
  'rightShoulder',
  'leftElbow',
  'rightElbow',
  'leftHand',
  'rightHand',
  'torso',
  'leftHip',
  'rightHip',
  'leftKnee',
  'rightKnee',
  'leftFoot',
  'rightFoot',
] as const;

export type SensorJointName = (typeof SENSOR_JOINTS)[number];

/** Number of sensor joints (J = 15). */
export const SENSOR_JOINT_COUNT = SENSOR_JOINTS.length;

/** Index of each sensor joint in NiTE2's order. */
export const SENSOR_INDEX: Readonly<Record<SensorJointName, number>> = Object.freeze(
  Object.fromEntries(SENSOR_JOINTS.map((name, index) => [name, index])) as Record<SensorJointName, number>,
);

/**
 * Sensor joint hierarchy (NiTE2's skeleton as a tree rooted at the torso), used by the
 * reliability estimator's hierarchy cue: a child of an unreliable joint is suspect.
 */
export const SENSOR_PARENT_NAME: Readonly<Record<SensorJointName, SensorJointName | null>> = Object.freeze({
  torso: null,
  neck: 'torso',
  head: 'neck',
  leftShoulder: 'neck',
  rightShoulder: 'neck',
  leftElbow: 'leftShoulder',
  rightElbow: 'rightShoulder',
  leftHand: 'leftElbow',
  rightHand: 'rightElbow',
  leftHip: 'torso',
  rightHip: 'torso',
  leftKnee: 'leftHip',
  rightKnee: 'rightHip',
  leftFoot: 'leftKnee',
  rightFoot: 'rightKnee',
});

/** Parent index of each sensor joint; -1 for the torso. */
export const SENSOR_PARENT: Int8Array = Int8Array.from(SENSOR_JOINTS, (name) => {
  const parent = SENSOR_PARENT_NAME[name];
  return parent === null ? -1 : SENSOR_INDEX[parent];
});

/**
 * Joints that privacy mode lets leave the sender's machine: head, neck, shoulders, elbows and
 * hands. Every other joint is null on the wire and in recordings made from the wire.
 */
export const PRIVACY_JOINTS: readonly SensorJointName[] = Object.freeze([
  'head',
  'neck',
  'leftShoulder',
  'rightShoulder',
  'leftElbow',
  'rightElbow',
  'leftHand',
  'rightHand',
]);

/** Per sensor joint: 1 when privacy mode keeps it, 0 when it is removed. */
export const PRIVACY_KEEP: Uint8Array = Uint8Array.from(SENSOR_JOINTS, (name) => (PRIVACY_JOINTS.includes(name) ? 1 : 0));

/** Joints whose orientation NiTE2 never reports (orientation confidence is always 0). */
export const SENSOR_JOINTS_WITHOUT_ORIENTATION: readonly SensorJointName[] = Object.freeze([
  'leftHand',
  'rightHand',
  'leftFoot',
  'rightFoot',
]);

/** Sensor joints scored by the evaluation's mpjpe_lower_mm: torso, hips, knees, feet. */
export const LOWER_BODY_JOINTS: readonly SensorJointName[] = Object.freeze([
  'torso',
  'leftHip',
  'rightHip',
  'leftKnee',
  'rightKnee',
  'leftFoot',
  'rightFoot',
]);
