import { describe, expect, it } from 'vitest';
import type { NiteJoint } from '../../../server/nite2/niteStructs';
import { DEFAULT_NITE_AXES, niteJointsToSensor, SIDE_SWAP } from '../../../server/nite2/niteToSensorSpace';

/** A NiTE skeleton whose joint j sits at x = 10·j + 1 and carries a quaternion tied to j. */
function skeleton(): NiteJoint[] {
  return Array.from({ length: 15 }, (_, j) => ({
    jointType: j,
    position: { x: 10 * j + 1, y: 500 + j, z: 2000 + j },
    positionConfidence: 1,
    orientation: { x: 0.5, y: 0.5, z: -0.5, w: 0.5 },
    orientationConfidence: 0.5,
  }));
}

const HANDS_AND_FEET = [6, 7, 13, 14];

describe('niteJointsToSensor', () => {
  it('must keep NiTE positions and orientations as they are by default (NiTE space is sensor space)', () => {
    const joints = niteJointsToSensor(skeleton());
    expect(DEFAULT_NITE_AXES).toEqual({ mirror: false, swapSides: false });
    expect(joints[2]).toEqual([21, 502, 2002, 1, 0.5, 0.5, -0.5, 0.5, 0.5]);
    expect(joints[0]).toEqual([1, 500, 2000, 1, 0.5, 0.5, -0.5, 0.5, 0.5]);
  });

  it('must give hands and feet identity orientation with qc 0', () => {
    const joints = niteJointsToSensor(skeleton());
    for (const index of HANDS_AND_FEET) {
      expect(joints[index]?.slice(4)).toEqual([0, 0, 0, 1, 0]);
    }
  });

  it('must negate x and mirror orientations (x, −y, −z, w) with mirror', () => {
    const joints = niteJointsToSensor(skeleton(), { mirror: true, swapSides: false });
    expect(joints[2]).toEqual([-21, 502, 2002, 1, 0.5, -0.5, 0.5, 0.5, 0.5]);
  });

  it('must never produce −0 when mirroring a coordinate of 0', () => {
    const input = skeleton();
    input[0].position.x = 0;
    input[0].orientation = { x: 0, y: 0, z: 0, w: 1 };
    const [head] = niteJointsToSensor(input, { mirror: true, swapSides: false });
    expect(Object.is(head?.[0], 0)).toBe(true);
    expect(Object.is(head?.[5], 0)).toBe(true);
    expect(Object.is(head?.[6], 0)).toBe(true);
  });

  it('must exchange left and right joints with swapSides', () => {
    const joints = niteJointsToSensor(skeleton(), { mirror: false, swapSides: true });
    // Sensor joint 2 (leftShoulder) takes NiTE joint 3 (RIGHT_SHOULDER); midline joints stay.
    expect(joints[2]?.[0]).toBe(31);
    expect(joints[3]?.[0]).toBe(21);
    expect(joints[8]?.[0]).toBe(81);
    expect(SIDE_SWAP).toEqual([0, 1, 3, 2, 5, 4, 7, 6, 8, 10, 9, 12, 11, 14, 13]);
  });

  it('must clamp confidences to [0, 1] and treat NaN as 0', () => {
    const input = skeleton();
    input[0].positionConfidence = 1.5;
    input[1].positionConfidence = -0.25;
    input[2].positionConfidence = Number.NaN;
    input[0].orientationConfidence = 2;
    input[1].orientationConfidence = Number.NaN;
    const joints = niteJointsToSensor(input);
    expect([joints[0]?.[3], joints[1]?.[3], joints[2]?.[3]]).toEqual([1, 0, 0]);
    expect([joints[0]?.[8], joints[1]?.[8]]).toEqual([1, 0]);
  });

  it('must mark a joint with a non-finite coordinate as not tracked', () => {
    const input = skeleton();
    input[4].position.y = Number.POSITIVE_INFINITY;
    expect(niteJointsToSensor(input)[4]?.slice(0, 4)).toEqual([0, 0, 0, 0]);
  });

  it('must replace a zero quaternion by identity with qc 0 and normalise the others', () => {
    const input = skeleton();
    input[0].orientation = { x: 0, y: 0, z: 0, w: 0 };
    input[1].orientation = { x: 0, y: 0, z: 0, w: 2 };
    const joints = niteJointsToSensor(input);
    expect(joints[0]?.slice(4)).toEqual([0, 0, 0, 1, 0]);
    expect(joints[1]?.slice(4)).toEqual([0, 0, 0, 1, 0.5]);
  });

  it('must not modify its input', () => {
    const input = skeleton();
    const before = structuredClone(input);
    niteJointsToSensor(input, { mirror: true, swapSides: true });
    expect(input).toEqual(before);
  });

  it('must refuse a skeleton without 15 joints', () => {
    expect(() => niteJointsToSensor(skeleton().slice(0, 14))).toThrow(RangeError);
  });
});
