import type { Quaternion, Vector3 } from 'three';
import { SENSOR_JOINT_COUNT } from '../../skeleton/sensorJoints';
import type { SensorFrame } from '../sensorFrame';
import type { CanonicalObservation } from '../toCanonical';

/**
 * Reading and writing a CanonicalObservation's flat arrays (jointPositions [15×3] metres,
 * worldRotations [B×4] x,y,z,w) through three.js scratch objects, without allocating.
 */

/**
 * Marks in `mask` [15] the joints toCanonical may read: the caller lets us use them (use[j] = 1)
 * and the sensor tracks them (pc > 0). Returns `mask`. A module-level mask filled once a frame,
 * rather than a predicate closing over the frame, so nothing is allocated per frame.
 */
export function usableJointMask(frame: SensorFrame, use: Uint8Array, mask: Uint8Array): Uint8Array {
  for (let j = 0; j < SENSOR_JOINT_COUNT; j++) mask[j] = use[j] === 1 && frame.confidences[j] > 0 ? 1 : 0;
  return mask;
}

/** Sensor joint `joint`'s canonical position (metres) → `target`. */
export function jointPosition(out: CanonicalObservation, joint: number, target: Vector3): Vector3 {
  return target.fromArray(out.jointPositions as unknown as number[], joint * 3);
}

/** Bone `bone`'s stored world rotation (rounded to float32 as stored) → `target`. */
export function storedRotation(out: CanonicalObservation, bone: number, target: Quaternion): Quaternion {
  return target.fromArray(out.worldRotations as unknown as number[], bone * 4);
}

/** Stores `rotation` as bone `bone`'s world rotation and marks the bone sensed. */
export function storeBone(out: CanonicalObservation, bone: number, rotation: Quaternion): void {
  rotation.toArray(out.worldRotations as unknown as number[], bone * 4);
  out.boneSensed[bone] = 1;
}
