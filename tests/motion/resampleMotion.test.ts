import { describe, expect, it } from 'vitest';
import { resampleMotion } from '../../src/motion/resampleMotion';
import { BONE_COUNT } from '../../src/skeleton/canonicalSkeleton';
import { axisAngle, rotationAngleDegrees } from '../math/quaternionHelpers';
import { copyClip, sinusoidalClip } from './canonicalClips';

describe('resampleMotion', () => {
  it('must return a copy when the rate is already right', () => {
    const clip = sinusoidalClip('same', 20, 1);
    const out = resampleMotion(clip, 30);
    expect(out.frames).toBe(20);
    expect(out.rotations).toEqual(clip.rotations);
    expect(out.rootPositions).toEqual(clip.rootPositions);
    expect(out.rotations).not.toBe(clip.rotations);
    expect(out.rootPositions).not.toBe(clip.rootPositions);
  });

  it('must take every other frame from 60 fps to 30 fps and leave the input unchanged', () => {
    const clip = sinusoidalClip('sixty', 61, 2, 60);
    const before = copyClip(clip);
    const out = resampleMotion(clip, 30);
    expect(out.fps).toBe(30);
    expect(out.frames).toBe(31);
    for (let k = 0; k < out.frames; k++) {
      for (let axis = 0; axis < 3; axis++) expect(out.rootPositions[k * 3 + axis]).toBeCloseTo(clip.rootPositions[2 * k * 3 + axis], 6);
      for (let bone = 0; bone < BONE_COUNT; bone++) {
        expect(rotationAngleDegrees(out.rotations, (k * BONE_COUNT + bone) * 4, clip.rotations, (2 * k * BONE_COUNT + bone) * 4)).toBeLessThan(1e-3);
      }
    }
    expect(clip).toEqual(before);
  });

  it('must interpolate between frames: linear root, shortest-arc slerp even across a sign flip', () => {
    // Two frames at 1 fps, resampled to 2 fps: the middle frame is halfway.
    const clip = sinusoidalClip('two', 2, 3, 1);
    clip.rootPositions.set([0, 1, 0, 2, 1, -4]);
    const start = axisAngle([0, 0, 1], 0.2);
    const end = axisAngle([0, 0, 1], 0.6).map((c) => -c);
    clip.rotations.set(start, 0);
    clip.rotations.set(end, BONE_COUNT * 4);
    const out = resampleMotion(clip, 2);
    expect(out.frames).toBe(3);
    expect([...out.rootPositions.subarray(3, 6)]).toEqual([1, 1, -2]);
    expect(rotationAngleDegrees(out.rotations, BONE_COUNT * 4, axisAngle([0, 0, 1], 0.4), 0)).toBeLessThan(1e-3);
  });

  it('must end at or before the last input frame', () => {
    // 10 frames at 30 fps last 0.3 s: 7 frames at 20 fps (0 … 0.3 s), never past the end.
    expect(resampleMotion(sinusoidalClip('short', 10, 4), 20).frames).toBe(7);
    expect(resampleMotion(sinusoidalClip('short', 11, 4), 20).frames).toBe(7);
  });
});
