import { describe, expect, it } from 'vitest';
import { bodyCentredPositions } from '../../src/motion/bodyCentredPositions';
import { BONE_COUNT, BONE_INDEX } from '../../src/skeleton/canonicalSkeleton';
import { axisAngle, multiply } from '../math/quaternionHelpers';
import { copyClip, sinusoidalClip } from './canonicalClips';

describe('bodyCentredPositions', () => {
  it('must put the hips at the origin and give [frames × B × 3] positions', () => {
    const clip = sinusoidalClip('centre', 12, 1);
    const positions = bodyCentredPositions(clip);
    expect(positions.length).toBe(12 * BONE_COUNT * 3);
    for (let f = 0; f < clip.frames; f++) expect([...positions.subarray(f * BONE_COUNT * 3, f * BONE_COUNT * 3 + 3)]).toEqual([0, 0, 0]);
  });

  it('must give the same positions for the same motion done elsewhere and facing another way', () => {
    const clip = sinusoidalClip('here', 30, 2);
    const before = copyClip(clip);
    const moved = copyClip(clip);
    const turn = axisAngle([0, 1, 0], 2.2);
    for (let f = 0; f < moved.frames; f++) {
      moved.rootPositions[f * 3] += 3;
      moved.rootPositions[f * 3 + 2] -= 1.5;
      const hips = (f * BONE_COUNT + BONE_INDEX.hips) * 4;
      moved.rotations.set(multiply(turn, moved.rotations.subarray(hips, hips + 4)), hips);
    }
    const a = bodyCentredPositions(clip);
    const b = bodyCentredPositions(moved);
    for (let i = 0; i < a.length; i++) expect(b[i]).toBeCloseTo(a[i], 5);
    expect(clip).toEqual(before);
  });

  it('must face +z: in the rest pose with any heading the left hand is at +x', () => {
    const clip = sinusoidalClip('turned', 1, 3);
    for (let bone = 0; bone < BONE_COUNT; bone++) clip.rotations.set([0, 0, 0, 1], bone * 4);
    clip.rotations.set(axisAngle([0, 1, 0], -2.5), BONE_INDEX.hips * 4);
    const positions = bodyCentredPositions(clip);
    expect(positions[BONE_INDEX.leftHand * 3]).toBeCloseTo(0.71, 5);
    expect(positions[BONE_INDEX.leftHand * 3 + 2]).toBeCloseTo(0, 5);
  });
});
