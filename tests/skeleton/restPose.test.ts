import { describe, expect, it } from 'vitest';
import { BONE_COUNT, BONE_INDEX, REST_OFFSETS, REST_ROOT_POSITION } from '../../src/skeleton/canonicalSkeleton';
import { forwardKinematics, sensorJointPositions } from '../../src/skeleton/forwardKinematics';
import { posedSensorJoints, REST_JOINT_POSITIONS, REST_ROTATIONS, REST_SENSOR_JOINTS, restSensorDistance } from '../../src/skeleton/restPose';
import { SENSOR_INDEX, SENSOR_JOINT_COUNT } from '../../src/skeleton/sensorJoints';
import { SENSOR_JOINT_SITES } from '../../src/skeleton/sensorMapping';

describe('restPose', () => {
  it('must stand the rest pose on the floor with its hips at REST_ROOT_POSITION', () => {
    expect([...REST_JOINT_POSITIONS.subarray(0, 3)]).toEqual([...REST_ROOT_POSITION]);
    expect(REST_JOINT_POSITIONS[BONE_INDEX.leftFoot * 3 + 1]).toBeCloseTo(0.08, 6);
    const positions = new Float32Array(BONE_COUNT * 3);
    forwardKinematics(REST_ROTATIONS, REST_ROOT_POSITION, REST_OFFSETS, positions, new Float32Array(BONE_COUNT * 4));
    for (let i = 0; i < BONE_COUNT * 3; i++) expect(REST_JOINT_POSITIONS[i]).toBeCloseTo(positions[i], 6);
  });

  it('must put the sensor joints at their sites: the head centre above the head joint, the palm past the wrist', () => {
    const head = SENSOR_INDEX.head * 3;
    expect(REST_SENSOR_JOINTS[head + 1] - REST_JOINT_POSITIONS[BONE_INDEX.head * 3 + 1]).toBeCloseTo(SENSOR_JOINT_SITES.head.offset[1], 6);
    const hand = SENSOR_INDEX.leftHand * 3;
    expect(REST_SENSOR_JOINTS[hand] - REST_JOINT_POSITIONS[BONE_INDEX.leftHand * 3]).toBeCloseTo(SENSOR_JOINT_SITES.leftHand.offset[0], 6);
    expect(restSensorDistance(SENSOR_INDEX.leftElbow, SENSOR_INDEX.leftHand)).toBeCloseTo(0.25 + 0.05, 6);
    expect(restSensorDistance(SENSOR_INDEX.leftHip, SENSOR_INDEX.leftHip)).toBe(0);
  });

  it('must give what forward kinematics and the sensor sites give, bit for bit, for any pose', () => {
    const rotations = REST_ROTATIONS.slice();
    rotations.set([0, 0, Math.sin(0.4), Math.cos(0.4)], BONE_INDEX.leftUpperArm * 4);
    const root = [0.1, 0.9, -2];
    const out = new Float32Array(SENSOR_JOINT_COUNT * 3);
    posedSensorJoints(rotations, root, REST_OFFSETS, out);
    const positions = new Float32Array(BONE_COUNT * 3);
    const world = new Float32Array(BONE_COUNT * 4);
    const expected = new Float32Array(SENSOR_JOINT_COUNT * 3);
    forwardKinematics(rotations, root, REST_OFFSETS, positions, world);
    sensorJointPositions(positions, world, expected);
    expect(out).toEqual(expected);
  });
});
