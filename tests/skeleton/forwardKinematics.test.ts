import { describe, expect, it } from 'vitest';
import { BONE_COUNT, BONE_INDEX, REST_OFFSETS, REST_ROOT_POSITION } from '../../src/skeleton/canonicalSkeleton';
import { forwardKinematics, sensorJointPositions } from '../../src/skeleton/forwardKinematics';
import { SENSOR_INDEX, SENSOR_JOINT_COUNT } from '../../src/skeleton/sensorJoints';
import { REST_TOE_HEIGHT } from '../../src/motion/alignToFloor';
import { axisAngle } from '../math/quaternionHelpers';

function identityPose(): Float32Array {
  const rotations = new Float32Array(BONE_COUNT * 4);
  for (let bone = 0; bone < BONE_COUNT; bone++) rotations[bone * 4 + 3] = 1;
  return rotations;
}

function position(positions: Float32Array, bone: number): [number, number, number] {
  return [positions[bone * 3], positions[bone * 3 + 1], positions[bone * 3 + 2]];
}

describe('forwardKinematics', () => {
  it('must put the feet at floor level in the identity pose', () => {
    const positions = new Float32Array(BONE_COUNT * 3);
    const world = new Float32Array(BONE_COUNT * 4);
    forwardKinematics(identityPose(), REST_ROOT_POSITION, REST_OFFSETS, positions, world);
    // Hips at 1.0 m, thigh 0.08 below, two 0.42 m leg bones, then the foot bone 0.06 down to the toes.
    expect(position(positions, BONE_INDEX.hips)).toEqual([0, 1, 0]);
    for (const [ankle, toes] of [[BONE_INDEX.leftFoot, BONE_INDEX.leftToes], [BONE_INDEX.rightFoot, BONE_INDEX.rightToes]]) {
      expect(positions[ankle * 3 + 1]).toBeCloseTo(0.08, 6);
      expect(positions[toes * 3 + 1]).toBeCloseTo(REST_TOE_HEIGHT, 6);
      expect(positions[toes * 3 + 1]).toBeGreaterThan(0);
      expect(positions[toes * 3 + 1]).toBeLessThan(0.05);
      // The toes are in front of the ankle: the body faces +z.
      expect(positions[toes * 3 + 2]).toBeGreaterThan(positions[ankle * 3 + 2]);
    }
  });

  it('must give a T-pose for identity rotations: hands at shoulder height, left hand at +x', () => {
    const positions = new Float32Array(BONE_COUNT * 3);
    const world = new Float32Array(BONE_COUNT * 4);
    forwardKinematics(identityPose(), REST_ROOT_POSITION, REST_OFFSETS, positions, world);
    for (const side of ['left', 'right'] as const) {
      const shoulder = position(positions, BONE_INDEX[`${side}UpperArm`]);
      const elbow = position(positions, BONE_INDEX[`${side}LowerArm`]);
      const hand = position(positions, BONE_INDEX[`${side}Hand`]);
      expect(hand[1]).toBeCloseTo(shoulder[1], 6);
      expect(elbow[1]).toBeCloseTo(shoulder[1], 6);
      expect(hand[2]).toBeCloseTo(0, 6);
    }
    expect(positions[BONE_INDEX.leftHand * 3]).toBeCloseTo(0.71, 6);
    expect(positions[BONE_INDEX.rightHand * 3]).toBeCloseTo(-0.71, 6);
    // World rotations of the rest pose are all identity.
    for (let bone = 0; bone < BONE_COUNT; bone++) expect([...world.subarray(bone * 4, bone * 4 + 4)]).toEqual([0, 0, 0, 1]);
  });

  it('must carry a parent rotation down the chain', () => {
    const rotations = identityPose();
    // Upper arm turned −90° about z: the left arm hangs straight down from the shoulder.
    rotations.set(axisAngle([0, 0, 1], -Math.PI / 2), BONE_INDEX.leftUpperArm * 4);
    const positions = new Float32Array(BONE_COUNT * 3);
    const world = new Float32Array(BONE_COUNT * 4);
    forwardKinematics(rotations, [0, 1, 0], REST_OFFSETS, positions, world);
    const shoulder = position(positions, BONE_INDEX.leftUpperArm);
    const hand = position(positions, BONE_INDEX.leftHand);
    expect(hand[0]).toBeCloseTo(shoulder[0], 6);
    expect(hand[1]).toBeCloseTo(shoulder[1] - 0.53, 6);
    expect(hand[2]).toBeCloseTo(shoulder[2], 6);
    // The child's world rotation is the parent's (its own local rotation is identity).
    expect(world[BONE_INDEX.leftHand * 4 + 2]).toBeCloseTo(-Math.SQRT1_2, 6);
    expect(world[BONE_INDEX.leftHand * 4 + 3]).toBeCloseTo(Math.SQRT1_2, 6);
  });

  it('must read the rotations of one frame of a clip at localOffset and leave the input unchanged', () => {
    const frames = 3;
    const clip = new Float32Array(frames * BONE_COUNT * 4);
    for (let f = 0; f < frames; f++) clip.set(identityPose(), f * BONE_COUNT * 4);
    clip.set(axisAngle([0, 1, 0], Math.PI), (2 * BONE_COUNT + BONE_INDEX.hips) * 4);
    const before = clip.slice();
    const positions = new Float32Array(BONE_COUNT * 3);
    const world = new Float32Array(BONE_COUNT * 4);
    forwardKinematics(clip, [0, 1, 0], REST_OFFSETS, positions, world, 2 * BONE_COUNT * 4);
    // Turned half round: the left hand is now at −x.
    expect(positions[BONE_INDEX.leftHand * 3]).toBeCloseTo(-0.71, 6);
    expect(clip).toEqual(before);
  });
});

describe('sensorJointPositions', () => {
  it('must place the sensor joints on their bones in the T-pose', () => {
    const positions = new Float32Array(BONE_COUNT * 3);
    const world = new Float32Array(BONE_COUNT * 4);
    forwardKinematics(identityPose(), REST_ROOT_POSITION, REST_OFFSETS, positions, world);
    const sensor = new Float32Array(SENSOR_JOINT_COUNT * 3);
    sensorJointPositions(positions, world, sensor);
    const joint = (name: keyof typeof SENSOR_INDEX) => [...sensor.subarray(SENSOR_INDEX[name] * 3, SENSOR_INDEX[name] * 3 + 3)];
    expect(joint('torso')).toEqual(position(positions, BONE_INDEX.chest));
    expect(joint('head')[1]).toBeCloseTo(positions[BONE_INDEX.head * 3 + 1] + 0.09, 6);
    expect(joint('leftHand')[0]).toBeCloseTo(0.76, 6);
    expect(joint('rightHand')[0]).toBeCloseTo(-0.76, 6);
    // siteScale scales the offsets from the bone joint only.
    sensorJointPositions(positions, world, sensor, 2);
    expect(joint('head')[1]).toBeCloseTo(positions[BONE_INDEX.head * 3 + 1] + 0.18, 6);
  });
});
