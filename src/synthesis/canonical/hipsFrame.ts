import { Vector3, type Quaternion } from 'three';
import { BONE_INDEX } from '../../skeleton/canonicalSkeleton';
import { SENSOR_INDEX } from '../../skeleton/sensorJoints';
import type { CanonicalObservation } from '../toCanonical';
import { jointPosition, storeBone } from './observationBuffers';
import { headingOf, trunkFrameRotation } from './trunkFrame';

/** Height of the hips joint above the hip joints in the rest pose, metres. */
const HIP_JOINT_DROP = 0.08;

const J = SENSOR_INDEX;
// Canonical metres.
const rightHip = new Vector3();
const hipLine = new Vector3();
const midHip = new Vector3();
const hipsUp = new Vector3();
const hipJointsToHips = new Vector3();
const hipsJoint = new Vector3();

/**
 * The hips' world rotation → `target`: the hip line (right → left hip) gives x; the torso (or
 * else the neck) above the hips' midpoint gives up. When it is known, stores the hips bone, the
 * root position (the hips joint) and the heading, and returns true; otherwise writes nothing.
 */
export function hipsFrame(out: CanonicalObservation, usable: Uint8Array, target: Quaternion): boolean {
  if (!(usable[J.leftHip] && usable[J.rightHip] && (usable[J.torso] || usable[J.neck]))) return false;
  jointPosition(out, J.rightHip, rightHip);
  jointPosition(out, J.leftHip, hipLine).sub(rightHip);
  jointPosition(out, J.leftHip, midHip).add(rightHip).multiplyScalar(0.5);
  jointPosition(out, usable[J.torso] ? J.torso : J.neck, hipsUp).sub(midHip);
  if (!trunkFrameRotation(hipLine, hipsUp, target)) return false;
  storeBone(out, BONE_INDEX.hips, target);
  hipJointsToHips.set(0, HIP_JOINT_DROP, 0).applyQuaternion(target);
  hipsJoint.copy(midHip).add(hipJointsToHips).toArray(out.rootPosition as unknown as number[]);
  out.rootSensed = true;
  out.heading = headingOf(target);
  out.headingSensed = true;
  return true;
}
