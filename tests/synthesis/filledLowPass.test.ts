import { describe, expect, it } from 'vitest';
import { Quaternion, Vector3 } from 'three';
import { BONE_COUNT, BONE_INDEX } from '../../src/skeleton/canonicalSkeleton';
import { FILLED_LOW_PASS_BONE, FILLED_LOW_PASS_HZ, lowPassRotation } from '../../src/synthesis/filledLowPass';

describe('filledLowPass', () => {
  it('must follow a 90° step of a bone as a first-order filter of its cutoff does', () => {
    const dt = 1 / 30;
    const bone = BONE_INDEX.leftLowerLeg;
    const previous = new Float32Array(BONE_COUNT * 4);
    const rotations = new Float32Array(BONE_COUNT * 4);
    for (let b = 0; b < BONE_COUNT; b++) previous[b * 4 + 3] = 1;
    const target = new Quaternion().setFromAxisAngle(new Vector3(1, 0, 0), Math.PI / 2);
    for (let f = 1; f <= 15; f++) {
      target.toArray(rotations as unknown as number[], bone * 4);
      lowPassRotation(previous, rotations, bone, FILLED_LOW_PASS_HZ, dt);
      const angle = 2 * Math.acos(Math.min(1, Math.abs(rotations[bone * 4 + 3])));
      expect(angle).toBeCloseTo((Math.PI / 2) * (1 - Math.exp(-2 * Math.PI * FILLED_LOW_PASS_HZ * dt * f)), 4);
      previous.set(rotations);
    }
  });

  it('must leave the other bones of the arrays alone', () => {
    const previous = new Float32Array(BONE_COUNT * 4);
    const rotations = new Float32Array(BONE_COUNT * 4).map((_, i) => (i % 4 === 3 ? 1 : 0));
    const before = rotations.slice();
    for (let b = 0; b < BONE_COUNT; b++) previous[b * 4] = 1;
    lowPassRotation(previous, rotations, BONE_INDEX.hips, 2, 1 / 30);
    for (let i = 4; i < rotations.length; i++) expect(rotations[i]).toBe(before[i]);
  });

  it('must apply to the trunk below the neck and the legs only', () => {
    const named = Object.entries(BONE_INDEX).filter(([, b]) => FILLED_LOW_PASS_BONE[b] === 1).map(([name]) => name).sort();
    expect(named).toEqual(['chest', 'hips', 'leftFoot', 'leftLowerLeg', 'leftToes', 'leftUpperLeg', 'rightFoot', 'rightLowerLeg', 'rightToes', 'rightUpperLeg', 'spine', 'upperChest']);
  });
});
