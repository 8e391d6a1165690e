import { describe, expect, it } from 'vitest';
import { BONE_COUNT, BONE_INDEX } from '../../src/skeleton/canonicalSkeleton';
import { ARM_HOLD_BONES, ARM_HOLD_HALF_LIFE, holdWeight, ReliablePoseHold } from '../../src/synthesis/reliablePoseHold';
import { axisAngle } from '../math/quaternionHelpers';

/** Angle between two rotations [x,y,z,w] at offsets, radians (q and −q are the same rotation). */
function angleBetween(a: ArrayLike<number>, ao: number, b: ArrayLike<number>, bo: number): number {
  const dot = Math.abs(a[ao] * b[bo] + a[ao + 1] * b[bo + 1] + a[ao + 2] * b[bo + 2] + a[ao + 3] * b[bo + 3]);
  return 2 * Math.acos(Math.min(1, dot));
}

describe('holdWeight', () => {
  it('must be 1 when the bone was just seen, halve every half-life and be 0 for a bone never seen', () => {
    expect(holdWeight(0, 0.5)).toBe(1);
    expect(holdWeight(0.5, 0.5)).toBeCloseTo(0.5, 12);
    expect(holdWeight(1.5, 0.5)).toBeCloseTo(0.125, 12);
    expect(holdWeight(Infinity, 0.5)).toBe(0);
    expect(holdWeight(Number.NaN, 0.5)).toBe(0);
    // A frame "before" the last sighting (age − dt < 0) is still the held pose itself.
    expect(holdWeight(-1 / 30, 0.5)).toBe(1);
  });
});

describe('ReliablePoseHold', () => {
  it('must hold the arms only: upper arm, forearm and hand of each side', () => {
    const held = [...ARM_HOLD_BONES.keys()].filter((bone) => ARM_HOLD_BONES[bone] === 1);
    expect(held).toEqual([BONE_INDEX.leftUpperArm, BONE_INDEX.leftLowerArm, BONE_INDEX.leftHand, BONE_INDEX.rightUpperArm, BONE_INDEX.rightLowerArm, BONE_INDEX.rightHand]);
    expect(ARM_HOLD_HALF_LIFE).toBeGreaterThan(0);
  });

  it('must count the time since a bone was remembered, and forget it on reset', () => {
    const hold = new ReliablePoseHold();
    const bone = BONE_INDEX.leftLowerArm;
    expect(hold.age[bone]).toBe(Infinity);
    hold.remember(bone, Float32Array.from([0, 0, 0, 1]), 0);
    expect(hold.age[bone]).toBe(0);
    for (let i = 0; i < 3; i++) hold.advance(bone, 0.1);
    expect(hold.age[bone]).toBeCloseTo(0.3, 6);
    hold.reset();
    expect(hold.age[bone]).toBe(Infinity);
  });

  it('must pull a target towards the remembered rotation by the weight, without changing its inputs', () => {
    const hold = new ReliablePoseHold();
    const bone = BONE_INDEX.rightUpperArm;
    const seen = new Float32Array(BONE_COUNT * 4);
    seen.set(axisAngle([0, 0, 1], -1.2), bone * 4);
    const seenCopy = seen.slice();
    hold.remember(bone, seen, bone * 4);
    expect(seen).toEqual(seenCopy);
    const segment = Float32Array.from(axisAngle([0, 0, 1], 1.4));
    const target = segment.slice();
    hold.pull(bone, target, 0, 0);
    expect(target).toEqual(segment); // weight 0: the segment as it is
    hold.pull(bone, target, 0, 1);
    expect(angleBetween(target, 0, seen, bone * 4)).toBeLessThan(1e-6); // weight 1: the held rotation
    const half = segment.slice();
    hold.pull(bone, half, 0, 0.5);
    expect(angleBetween(half, 0, segment, 0)).toBeCloseTo(1.3, 5); // halfway along the 2.6 rad arc
    expect(angleBetween(half, 0, seen, bone * 4)).toBeCloseTo(1.3, 5);
  });
});
