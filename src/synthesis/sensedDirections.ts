import { Quaternion, Vector3 } from 'three';
import { BONE_COUNT, BONE_INDEX } from '../skeleton/canonicalSkeleton';
import { SENSOR_INDEX } from '../skeleton/sensorJoints';

/**
 * Which sensed joint each sensed bone points at, and the swing that makes it point there from
 * where the output skeleton actually puts the bone. toCanonical turns every bone from the sensed
 * joints alone, as if the output's parent joints stood where the sensor put them; with the
 * person's estimated bone lengths they do not quite, and the errors add up along a chain (a hand
 * 45 mm off where the shoulder is 23 mm off, on clean held-out recordings). Aiming each bone from
 * its drawn start at the sensed joint its child stands on stops that: only the bone's length is
 * left to differ. The twist of the sensed rotation is kept (the swing is the shortest arc).
 */

const B = BONE_INDEX;
const J = SENSOR_INDEX;
/** Each aiming bone, its child bone, and the sensor joint that child stands on. */
const AIMS: readonly (readonly [number, number, number])[] = [
  [B.upperChest, B.neck, J.neck],
  [B.leftShoulder, B.leftUpperArm, J.leftShoulder],
  [B.rightShoulder, B.rightUpperArm, J.rightShoulder],
  [B.leftUpperArm, B.leftLowerArm, J.leftElbow],
  [B.rightUpperArm, B.rightLowerArm, J.rightElbow],
  [B.leftLowerArm, B.leftHand, J.leftHand],
  [B.rightLowerArm, B.rightHand, J.rightHand],
  [B.leftUpperLeg, B.leftLowerLeg, J.leftKnee],
  [B.rightUpperLeg, B.rightLowerLeg, J.rightKnee],
  [B.leftLowerLeg, B.leftFoot, J.leftFoot],
  [B.rightLowerLeg, B.rightFoot, J.rightFoot],
];

/** Per bone: the sensor joint its child stands on (the one it aims at), or −1. */
export const AIM_JOINT: Int8Array = new Int8Array(BONE_COUNT).fill(-1);
/** Per bone: the child bone that stands on its AIM_JOINT, or −1. */
export const AIM_CHILD: Int8Array = new Int8Array(BONE_COUNT).fill(-1);
for (const [bone, child, joint] of AIMS) {
  AIM_JOINT[bone] = joint;
  AIM_CHILD[bone] = child;
}

const drawn = new Vector3();
const wanted = new Vector3();
const swing = new Quaternion();
const rotation = new Quaternion();

/**
 * Swings the world rotation `worldRotations[bone]` (x,y,z,w, in place) so that the bone's child
 * offset `childOffset` (metres, in the bone's frame) points from `start` (the bone's drawn joint,
 * metres) at `target` (the sensed joint, metres). Does nothing when either direction is degenerate.
 */
export function aimBone(worldRotations: Float32Array, bone: number, childOffset: ArrayLike<number>, childOffsetIndex: number, start: ArrayLike<number>, startIndex: number, target: ArrayLike<number>, targetIndex: number): void {
  rotation.fromArray(worldRotations as unknown as number[], bone * 4);
  drawn.set(childOffset[childOffsetIndex], childOffset[childOffsetIndex + 1], childOffset[childOffsetIndex + 2]).applyQuaternion(rotation);
  wanted.set(target[targetIndex] - start[startIndex], target[targetIndex + 1] - start[startIndex + 1], target[targetIndex + 2] - start[startIndex + 2]);
  if (drawn.lengthSq() < 1e-10 || wanted.lengthSq() < 1e-10) return;
  swing.setFromUnitVectors(drawn.normalize(), wanted.normalize());
  rotation.premultiply(swing).normalize().toArray(worldRotations as unknown as number[], bone * 4);
}
