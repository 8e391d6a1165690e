import { Quaternion, Vector3 } from 'three';
import { SENSOR_INDEX, SENSOR_JOINTS, SENSOR_JOINT_COUNT, type SensorJointName } from '../skeleton/sensorJoints';
import type { SensorFrameState } from './sensorFrameState';

/**
 * The sensor joint at the far end of the bone whose orientation each joint reports
 * (skeleton-recording v1: shoulder → upper arm → elbow, …), or −1 (head, hands, feet).
 */
const ORIENTATION_BONE_END: Readonly<Partial<Record<SensorJointName, SensorJointName>>> = {
  neck: 'head',
  torso: 'neck',
  leftShoulder: 'leftElbow',
  rightShoulder: 'rightElbow',
  leftElbow: 'leftHand',
  rightElbow: 'rightHand',
  leftHip: 'leftKnee',
  rightHip: 'rightKnee',
  leftKnee: 'leftFoot',
  rightKnee: 'rightFoot',
};

const BONE_END: Int8Array = Int8Array.from(SENSOR_JOINTS, (name) => {
  const end = ORIENTATION_BONE_END[name];
  return end === undefined ? -1 : SENSOR_INDEX[end];
});

const from = new Vector3();
const to = new Vector3();
const swing = new Quaternion();
const rotation = new Quaternion();

/**
 * A tracker's orientations come from the skeleton it fitted, so a joint that a failure moved
 * reports its bone pointing where it was moved to: its nominal orientation is swung (shortest
 * arc) from the nominal bone direction to the reported one. Only the moved joint's own
 * orientation changes; its parent keeps the reported orientation it had. Clears `moved`.
 */
export function reorientMovedJoints(state: SensorFrameState): void {
  for (let joint = 0; joint < SENSOR_JOINT_COUNT; joint++) {
    if (state.moved[joint] === 0) continue;
    state.moved[joint] = 0;
    const end = BONE_END[joint];
    if (end < 0 || state.qc[joint] === 0) continue;
    const n = state.nominalPositions;
    const p = state.positions;
    from.set(n[end * 3] - n[joint * 3], n[end * 3 + 1] - n[joint * 3 + 1], n[end * 3 + 2] - n[joint * 3 + 2]);
    to.set(p[end * 3] - p[joint * 3], p[end * 3 + 1] - p[joint * 3 + 1], p[end * 3 + 2] - p[joint * 3 + 2]);
    if (from.lengthSq() < 1 || to.lengthSq() < 1) continue;
    swing.setFromUnitVectors(from.normalize(), to.normalize());
    rotation.fromArray(state.nominalOrientations as unknown as number[], joint * 4).premultiply(swing).normalize();
    if (rotation.w < 0) rotation.set(-rotation.x, -rotation.y, -rotation.z, -rotation.w);
    rotation.toArray(state.orientations as unknown as number[], joint * 4);
  }
}
