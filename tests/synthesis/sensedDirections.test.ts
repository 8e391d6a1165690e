import { Quaternion, Vector3 } from 'three';
import { describe, expect, it } from 'vitest';
import { BONE_INDEX } from '../../src/skeleton/canonicalSkeleton';
import { SENSOR_INDEX } from '../../src/skeleton/sensorJoints';
import { AIM_CHILD, AIM_JOINT, aimBone } from '../../src/synthesis/sensedDirections';

describe('aimBone', () => {
  it('must swing a bone so its child offset points from the drawn start at the sensed joint, keeping its twist', () => {
    // A bone turned 30° about its own length (twist) and pointing up; the sensed joint is off to the side.
    const twist = new Quaternion().setFromAxisAngle(new Vector3(0, 1, 0), Math.PI / 6);
    const world = new Float32Array(4);
    twist.toArray(world as unknown as number[], 0);
    const offset = [0, 0.3, 0];
    const start = [0.1, 1, 0];
    const target = [0.1 + 0.2, 1 + 0.2, 0.1];
    aimBone(world, 0, offset, 0, start, 0, target, 0);
    const rotation = new Quaternion().fromArray(world as unknown as number[]);
    const pointed = new Vector3(...offset).applyQuaternion(rotation).normalize();
    const wanted = new Vector3(0.2, 0.2, 0.1).normalize();
    expect(pointed.distanceTo(wanted)).toBeLessThan(1e-6);
    // The twist about the bone is the shortest-arc swing of the old one, not reset.
    const sideBefore = new Vector3(1, 0, 0).applyQuaternion(twist);
    const swing = new Quaternion().setFromUnitVectors(new Vector3(0, 1, 0), wanted);
    const sideAfter = new Vector3(1, 0, 0).applyQuaternion(rotation);
    expect(sideAfter.distanceTo(sideBefore.applyQuaternion(swing))).toBeLessThan(1e-6);
  });

  it('must leave a rotation alone when a direction is degenerate', () => {
    const world = Float32Array.from([0, 0, 0, 1]);
    aimBone(world, 0, [0, 0.3, 0], 0, [0, 0, 0], 0, [0, 0, 0], 0);
    expect(Array.from(world)).toEqual([0, 0, 0, 1]);
  });

  it('must aim each limb bone at the joint its child stands on', () => {
    expect(AIM_JOINT[BONE_INDEX.leftUpperArm]).toBe(SENSOR_INDEX.leftElbow);
    expect(AIM_CHILD[BONE_INDEX.leftUpperArm]).toBe(BONE_INDEX.leftLowerArm);
    expect(AIM_JOINT[BONE_INDEX.rightLowerLeg]).toBe(SENSOR_INDEX.rightFoot);
    expect(AIM_JOINT[BONE_INDEX.hips]).toBe(-1);
    expect(AIM_JOINT[BONE_INDEX.head]).toBe(-1);
  });
});
