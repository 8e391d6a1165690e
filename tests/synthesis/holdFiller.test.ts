import { describe, expect, it } from 'vitest';
import { BONE_INDEX } from '../../src/skeleton/canonicalSkeleton';
import { SENSOR_INDEX, SENSOR_JOINT_COUNT } from '../../src/skeleton/sensorJoints';
import { HoldFiller } from '../../src/synthesis/holdFiller';
import { SOURCE_NEVER_SENSED, SOURCE_REPLACED, SOURCE_SENSOR } from '../../src/synthesis/boneSource';
import { createCanonicalObservation, toCanonical } from '../../src/synthesis/toCanonical';
import { axisAngle } from '../math/quaternionHelpers';
import { ALL_RELIABLE, CANONICAL_PROPORTIONS, sensorFrameOfPose, sensorJointsOfPose, restPose } from './synthesisTestKit';

const proportions = CANONICAL_PROPORTIONS;
const ALL = ALL_RELIABLE;

/** One frame of the pose through toCanonical (with `reliable`) and the filler. */
function step(filler: HoldFiller, pose: Float32Array, root: number[], reliable: Uint8Array): void {
  const observation = createCanonicalObservation();
  toCanonical(sensorFrameOfPose(pose, root), reliable, observation);
  filler.step(observation, reliable, proportions);
}

function angleBetween(a: ArrayLike<number>, b: ArrayLike<number>, bone: number): number {
  const o = bone * 4;
  const dot = Math.abs(a[o] * b[o] + a[o + 1] * b[o + 1] + a[o + 2] * b[o + 2] + a[o + 3] * b[o + 3]);
  return 2 * Math.acos(Math.min(1, dot));
}

describe('HoldFiller', () => {
  it('must take the sensed bones from the sensor and mark the others replaced or never sensed', () => {
    const filler = new HoldFiller();
    const pose = restPose();
    pose.set(axisAngle([0, 0, 1], -1), BONE_INDEX.leftUpperArm * 4);
    const reliable = ALL.slice();
    reliable[SENSOR_INDEX.rightKnee] = 0;
    step(filler, pose, [0, 1, -2.5], reliable);
    expect(angleBetween(filler.rotations, pose, BONE_INDEX.leftUpperArm)).toBeLessThan(1e-3);
    expect(filler.boneSource[BONE_INDEX.leftUpperArm]).toBe(SOURCE_SENSOR);
    expect(filler.boneSource[BONE_INDEX.rightUpperLeg]).toBe(SOURCE_REPLACED);
    expect(filler.boneSource[BONE_INDEX.leftToes]).toBe(SOURCE_NEVER_SENSED);
    expect(filler.segment).toBe(-1);
  });

  it('must hold the last sensed local rotation of a bone the sensor stops giving', () => {
    const filler = new HoldFiller();
    const raised = restPose();
    raised.set(axisAngle([0, 0, 1], -1), BONE_INDEX.leftUpperArm * 4);
    step(filler, raised, [0, 1, -2.5], ALL);
    const held = filler.rotations.slice();
    const withoutLeftArm = ALL.slice();
    withoutLeftArm[SENSOR_INDEX.leftElbow] = 0;
    withoutLeftArm[SENSOR_INDEX.leftHand] = 0;
    for (let i = 0; i < 5; i++) step(filler, restPose(), [0, 1, -2.5], withoutLeftArm);
    expect(filler.boneSource[BONE_INDEX.leftUpperArm]).toBe(SOURCE_REPLACED);
    expect(angleBetween(filler.rotations, held, BONE_INDEX.leftUpperArm)).toBeLessThan(1e-6);
    expect(angleBetween(filler.rotations, restPose(), BONE_INDEX.rightUpperArm)).toBeLessThan(1e-3);
  });

  it('must put the root at the sensed hips, else under the reliable neck, else leave it', () => {
    const filler = new HoldFiller();
    expect([...filler.rootPosition]).toEqual([0, 0, -2.5]);
    step(filler, restPose(), [0.2, 1, -2], ALL);
    for (const [c, value] of [0.2, 1, -2].entries()) expect(filler.rootPosition[c]).toBeCloseTo(value, 3);

    const upperBody = ALL.slice();
    for (const name of ['leftHip', 'rightHip', 'leftKnee', 'rightKnee', 'leftFoot', 'rightFoot'] as const) upperBody[SENSOR_INDEX[name]] = 0;
    step(filler, restPose(), [-0.3, 0.9, -2.2], upperBody);
    // The neck sits where the sensor put it: the root is the sensed neck minus the pose's neck above the root.
    const neck = sensorJointsOfPose(restPose(), [-0.3, 0.9, -2.2]).subarray(SENSOR_INDEX.neck * 3, SENSOR_INDEX.neck * 3 + 3);
    const restNeck = sensorJointsOfPose(restPose(), [0, 0, 0]).subarray(SENSOR_INDEX.neck * 3, SENSOR_INDEX.neck * 3 + 3);
    for (let c = 0; c < 3; c++) expect(filler.rootPosition[c]).toBeCloseTo(neck[c] - restNeck[c], 3);

    const before = filler.rootPosition.slice();
    step(filler, restPose(), [1, 1, -3], new Uint8Array(SENSOR_JOINT_COUNT));
    expect([...filler.rootPosition]).toEqual([...before]);
  });

  it('must return to the rest pose in front of the sensor on reset', () => {
    const filler = new HoldFiller();
    const pose = restPose();
    pose.set(axisAngle([1, 0, 0], 0.7), BONE_INDEX.leftUpperLeg * 4);
    step(filler, pose, [0.5, 1, -2], ALL);
    filler.reset();
    expect([...filler.rotations]).toEqual([...restPose()]);
    expect([...filler.rootPosition]).toEqual([0, 0, -2.5]);
  });
});
