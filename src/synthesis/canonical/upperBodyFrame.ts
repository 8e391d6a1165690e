import { Quaternion, Vector3 } from 'three';
import { BONE_INDEX } from '../../skeleton/canonicalSkeleton';
import { SENSOR_INDEX } from '../../skeleton/sensorJoints';
import type { CanonicalObservation } from '../toCanonical';
import { jointPosition, storeBone } from './observationBuffers';
import { trunkFrameRotation } from './trunkFrame';

const J = SENSOR_INDEX;
const B = BONE_INDEX;
// Canonical metres.
const rightShoulder = new Vector3();
const shoulderLine = new Vector3();
const upperBodyUp = new Vector3();
const upperBodyBase = new Vector3();

/**
 * The upper body's world rotation → `target`: the shoulder line (right → left shoulder) gives x;
 * the neck above the torso (or, with `hipsKnown`, above out.rootPosition) gives up, or else the
 * vertical. Returns false (and leaves `target` alone) when a shoulder is missing or the frame is
 * degenerate. Stores nothing: spreadSpine does, once the hips are known too.
 */
export function upperBodyFrame(out: CanonicalObservation, usable: Uint8Array, hipsKnown: boolean, target: Quaternion): boolean {
  if (!(usable[J.leftShoulder] && usable[J.rightShoulder])) return false;
  jointPosition(out, J.leftShoulder, shoulderLine).sub(jointPosition(out, J.rightShoulder, rightShoulder));
  if (usable[J.neck] && usable[J.torso]) {
    jointPosition(out, J.neck, upperBodyUp).sub(jointPosition(out, J.torso, upperBodyBase));
  } else if (usable[J.neck] && hipsKnown) {
    // The root as stored (float32), not the hips frame's own double-precision sum.
    jointPosition(out, J.neck, upperBodyUp).sub(upperBodyBase.fromArray(out.rootPosition as unknown as number[]));
  } else {
    upperBodyUp.set(0, 1, 0);
  }
  return trunkFrameRotation(shoulderLine, upperBodyUp, target);
}

const IDENTITY = new Quaternion();
const hipsToUpperBody = new Quaternion();
const spineStep = new Quaternion();
const spineRotation = new Quaternion();

/**
 * Stores spine, chest and upperChest from the hips' and the upper body's world rotations:
 * hips⁻¹ · upper spread evenly over the three spine bones (upperChest = the upper body). The torso
 * only tilts the upper body (neck − torso): trackers put it anywhere from the chest (NiTE2) to the
 * bottom of the spine (Kinect v1's Spine, 10 cm above the hips joint), and splitting the chain at
 * it bent the spine by the convention and made Kinect v1's neck and head jitter
 * (docs/evaluation.md, "Sensor sites").
 */
export function spreadSpine(out: CanonicalObservation, hipsRotation: Quaternion, upperBodyRotation: Quaternion): void {
  hipsToUpperBody.copy(hipsRotation).invert().multiply(upperBodyRotation);
  spineStep.copy(IDENTITY).slerp(hipsToUpperBody, 1 / 3);
  spineRotation.copy(hipsRotation).multiply(spineStep);
  storeBone(out, B.spine, spineRotation);
  spineRotation.multiply(spineStep);
  storeBone(out, B.chest, spineRotation);
  storeBone(out, B.upperChest, upperBodyRotation);
}
