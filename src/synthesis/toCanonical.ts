import { Quaternion } from 'three';
import { BONE_COUNT, BONE_INDEX } from '../skeleton/canonicalSkeleton';
import { SENSOR_INDEX, SENSOR_JOINT_COUNT } from '../skeleton/sensorJoints';
import { sensorToCanonicalPosition } from '../skeleton/sensorSpace';
import { armParentRotation, clavicle } from './canonical/clavicle';
import { hipsFrame } from './canonical/hipsFrame';
import { limb } from './canonical/limb';
import { neckAndHead } from './canonical/neckAndHead';
import { usableJointMask } from './canonical/observationBuffers';
import { headingOf } from './canonical/trunkFrame';
import { spreadSpine, upperBodyFrame } from './canonical/upperBodyFrame';
import type { SensorFrame } from './sensorFrame';

export { ELBOW_BEND_ANGLE } from './canonical/limbTwist';

/**
 * From one sensor frame to canonical bone rotations (pure, no allocation per frame).
 *
 * Output (canonical world space: metres, y up, the body faces +z at heading 0):
 *   jointPositions [15×3]  the sensor joints converted from sensor space
 *   worldRotations [B×4]   world rotations of the bones the used joints determine
 *   boneSensed     [B]     1 where worldRotations holds a sensed value
 *   rootPosition   [3]     the hips joint, when rootSensed
 *   heading                body heading (radians), from the hips or else the shoulders, when headingSensed
 *
 * Swing comes from bone directions. Twist: hips and upper body from their joint triangles;
 * upper arms from the elbow's bend plane (CMU's elbow hinge bends the forearm forward and 30°
 * up in the upper arm's frame, measured on the shipped database); thighs from the knee's bend
 * plane only when it bends the anatomical way (a knee bent backwards stays visible to the
 * pose-constraint cue); the head from the sensor's head orientation when its confidence ≥ 0.5.
 * The spine's bend is spread evenly over spine, chest and upperChest.
 */
export interface CanonicalObservation {
  jointPositions: Float32Array;
  worldRotations: Float32Array;
  boneSensed: Uint8Array;
  /**
   * 1 where a sensed bone's direction is measured but not its twist about itself: an upper arm
   * or thigh whose hand or foot is not used (the end joint's bend plane sets that twist). The
   * synthesis takes such a bone's twist from the segment.
   */
  boneDirectionOnly: Uint8Array;
  rootPosition: Float32Array;
  rootSensed: boolean;
  heading: number;
  headingSensed: boolean;
}

/** Allocates an empty observation (nothing sensed). */
export function createCanonicalObservation(): CanonicalObservation {
  return {
    jointPositions: new Float32Array(SENSOR_JOINT_COUNT * 3),
    worldRotations: new Float32Array(BONE_COUNT * 4),
    boneSensed: new Uint8Array(BONE_COUNT),
    boneDirectionOnly: new Uint8Array(BONE_COUNT),
    rootPosition: new Float32Array(3),
    rootSensed: false,
    heading: 0,
    headingSensed: false,
  };
}

const J = SENSOR_INDEX;
const B = BONE_INDEX;
/** Per sensor joint: 1 where toCanonical reads it (use[j] = 1 and pc > 0). */
const usableJoints = new Uint8Array(SENSOR_JOINT_COUNT);
// World rotations of the two trunk frames and of the bones the upper arms hang from.
const hipsRotation = new Quaternion();
const upperBodyRotation = new Quaternion();
const leftArmParent = new Quaternion();
const rightArmParent = new Quaternion();

/**
 * Computes the canonical observation of a sensor frame from the joints with use[j] = 1
 * (callers pass "present with pc > 0" for the reliability cues, and the reliable joints for
 * synthesis). Writes into `out`; allocates nothing. The steps, each in ./canonical/: the hips
 * frame, the upper-body frame (and the heading from the shoulders when the hips give none), the
 * spine between them, the neck and head, the clavicles, then the arms and the legs.
 */
export function toCanonical(frame: SensorFrame, use: Uint8Array, out: CanonicalObservation): void {
  out.boneSensed.fill(0);
  out.boneDirectionOnly.fill(0);
  out.rootSensed = false;
  out.headingSensed = false;
  for (let j = 0; j < SENSOR_JOINT_COUNT; j++) sensorToCanonicalPosition(frame.positions, j * 3, out.jointPositions, j * 3);
  const usable = usableJointMask(frame, use, usableJoints);

  const hipsKnown = hipsFrame(out, usable, hipsRotation);
  const upperKnown = upperBodyFrame(out, usable, hipsKnown, upperBodyRotation);
  if (upperKnown) {
    if (!out.headingSensed) {
      out.heading = headingOf(upperBodyRotation);
      out.headingSensed = true;
    }
    // The spine is spread only when the upper body's up axis is measured, not the vertical: with
    // the hips known, the neck alone measures it (neck − torso, or else neck − root).
    if (hipsKnown && usable[J.neck]) spreadSpine(out, hipsRotation, upperBodyRotation);
    neckAndHead(out, usable, frame, upperBodyRotation);
    clavicle(out, usable, B.leftShoulder, J.leftShoulder, upperBodyRotation);
    clavicle(out, usable, B.rightShoulder, J.rightShoulder, upperBodyRotation);
    armParentRotation(out, B.leftShoulder, upperBodyRotation, leftArmParent);
    armParentRotation(out, B.rightShoulder, upperBodyRotation, rightArmParent);
    limb(out, usable, leftArmParent, B.leftUpperArm, B.leftLowerArm, J.leftShoulder, J.leftElbow, J.leftHand, 'arm');
    limb(out, usable, rightArmParent, B.rightUpperArm, B.rightLowerArm, J.rightShoulder, J.rightElbow, J.rightHand, 'arm');
  }
  if (hipsKnown) {
    limb(out, usable, hipsRotation, B.leftUpperLeg, B.leftLowerLeg, J.leftHip, J.leftKnee, J.leftFoot, 'leg');
    limb(out, usable, hipsRotation, B.rightUpperLeg, B.rightLowerLeg, J.rightHip, J.rightKnee, J.rightFoot, 'leg');
  }
}
