import { describe, expect, it } from 'vitest';
import { alignClipToFloor, REST_TOE_HEIGHT } from '../../src/motion/alignToFloor';
import { BONE_COUNT, BONE_INDEX, REST_OFFSETS, REST_ROOT_POSITION } from '../../src/skeleton/canonicalSkeleton';
import { forwardKinematics } from '../../src/skeleton/forwardKinematics';
import { restClip, sinusoidalClip } from './canonicalClips';

describe('alignClipToFloor', () => {
  it('must compute the rest toe height from the rest offsets', () => {
    expect(REST_TOE_HEIGHT).toBeCloseTo(0.02, 6);
  });

  it('must shift a rest-pose clip so that the hips stand at the rest height', () => {
    const clip = restClip('high', 5, [0.4, 5, -2]);
    alignClipToFloor(clip);
    for (let f = 0; f < clip.frames; f++) {
      expect(clip.rootPositions[f * 3 + 1]).toBeCloseTo(REST_ROOT_POSITION[1], 5);
      expect(clip.rootPositions[f * 3]).toBeCloseTo(0.4, 6);
      expect(clip.rootPositions[f * 3 + 2]).toBeCloseTo(-2, 6);
    }
  });

  it('must put the lowest toe of the whole clip at the rest toe height and keep the vertical motion', () => {
    const clip = sinusoidalClip('moving', 60, 5);
    const heights = Array.from({ length: clip.frames }, (_, f) => clip.rootPositions[f * 3 + 1]);
    alignClipToFloor(clip);
    const positions = new Float32Array(BONE_COUNT * 3);
    const world = new Float32Array(BONE_COUNT * 4);
    let lowest = Infinity;
    for (let f = 0; f < clip.frames; f++) {
      expect(clip.rootPositions[f * 3 + 1] - clip.rootPositions[1]).toBeCloseTo(heights[f] - heights[0], 5);
      forwardKinematics(clip.rotations, clip.rootPositions.subarray(f * 3, f * 3 + 3), REST_OFFSETS, positions, world, f * BONE_COUNT * 4);
      lowest = Math.min(lowest, positions[BONE_INDEX.leftToes * 3 + 1], positions[BONE_INDEX.rightToes * 3 + 1]);
    }
    expect(lowest).toBeCloseTo(REST_TOE_HEIGHT, 5);
  });
});
