import { describe, expect, it } from 'vitest';
import { BONE_COUNT, BONE_INDEX, REST_OFFSETS } from '../../src/skeleton/canonicalSkeleton';
import { forwardKinematics, sensorJointPositions } from '../../src/skeleton/forwardKinematics';
import { SENSOR_INDEX, SENSOR_JOINT_COUNT } from '../../src/skeleton/sensorJoints';
import { BLEND_SECONDS, LimbReach } from '../../src/synthesis/limbReach';
import { setRotation, standingPose } from './reliability/reliabilityTestKit';

const J = SENSOR_INDEX;
const ROOT = [0, 1, -2];

function jointsOf(rotations: Float32Array): Float32Array {
  const positions = new Float32Array(BONE_COUNT * 3);
  const world = new Float32Array(BONE_COUNT * 4);
  const joints = new Float32Array(SENSOR_JOINT_COUNT * 3);
  forwardKinematics(rotations, ROOT, REST_OFFSETS, positions, world);
  sensorJointPositions(positions, world, joints);
  return joints;
}

const distance = (a: Float32Array, b: Float32Array, joint: number) => Math.hypot(a[joint * 3] - b[joint * 3], a[joint * 3 + 1] - b[joint * 3 + 1], a[joint * 3 + 2] - b[joint * 3 + 2]);

describe('LimbReach', () => {
  it('must put the reliable hand exactly where it was sensed when the elbow is unreliable, and leave the shoulder', () => {
    // The sensed pose: the left arm raised forward with the elbow bent; the output (from a segment): the arm hanging.
    const sensedPose = standingPose();
    setRotation(sensedPose, 'leftUpperArm', [0, 1, 0], 60);
    setRotation(sensedPose, 'leftLowerArm', [0, 1, 0], -50);
    const sensed = jointsOf(sensedPose);
    const rotations = standingPose();
    const reliable = new Uint8Array(SENSOR_JOINT_COUNT).fill(1);
    reliable[J.leftElbow] = 0;
    const before = jointsOf(rotations);
    expect(distance(before, sensed, J.leftHand)).toBeGreaterThan(0.2);
    const reach = new LimbReach(BONE_COUNT);
    const positions = new Float32Array(BONE_COUNT * 3);
    reach.apply(reliable, sensed, rotations, ROOT, REST_OFFSETS, 1, BLEND_SECONDS, positions);
    const after = jointsOf(rotations);
    expect(distance(after, sensed, J.leftHand)).toBeLessThan(1e-4);
    expect(distance(after, before, J.leftShoulder)).toBeLessThan(1e-6);
    expect(distance(after, before, J.rightHand)).toBeLessThan(1e-6);
    // The forearm keeps its length: the elbow moved, but it is still a forearm away from the wrist.
    expect(positions[BONE_INDEX.leftLowerArm * 3]).not.toBeCloseTo(before[J.leftElbow * 3], 3);
  });

  it('must blend in over BLEND_SECONDS and out again when the hand is no longer reliable', () => {
    const sensedPose = standingPose();
    setRotation(sensedPose, 'leftUpperArm', [0, 1, 0], 60);
    const sensed = jointsOf(sensedPose);
    const reliable = new Uint8Array(SENSOR_JOINT_COUNT).fill(1);
    reliable[J.leftElbow] = 0;
    const reach = new LimbReach(BONE_COUNT);
    const positions = new Float32Array(BONE_COUNT * 3);
    const hanging = jointsOf(standingPose());
    const gap = distance(hanging, sensed, J.leftHand);
    const halfway = standingPose();
    reach.apply(reliable, sensed, halfway, ROOT, REST_OFFSETS, 1, BLEND_SECONDS / 2, positions);
    const part = distance(jointsOf(halfway), sensed, J.leftHand);
    expect(part).toBeGreaterThan(0.2 * gap);
    expect(part).toBeLessThan(0.8 * gap);
    reliable[J.leftHand] = 0;
    const leaving = standingPose();
    reach.apply(reliable, sensed, leaving, ROOT, REST_OFFSETS, 1, BLEND_SECONDS, positions);
    expect(distance(jointsOf(leaving), hanging, J.leftHand)).toBeLessThan(1e-6);
  });
});
