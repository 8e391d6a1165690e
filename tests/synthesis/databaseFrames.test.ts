import { describe, expect, it } from 'vitest';
import { BONE_COUNT } from '../../src/skeleton/canonicalSkeleton';
import { DatabaseFrames } from '../../src/synthesis/databaseFrames';
import { headingOf } from '../../src/math/heading';
import { bodySpaceRotations, smallClips } from '../database/smallDatabase';
import { smallDatabase } from './synthesisTestKit';

/** 1 − |a·b| of the quaternions at offsets ao and bo: 0 for the same rotation. */
function rotationGap(a: ArrayLike<number>, ao: number, b: ArrayLike<number>, bo: number): number {
  return 1 - Math.abs(a[ao] * b[bo] + a[ao + 1] * b[bo + 1] + a[ao + 2] * b[bo + 2] + a[ao + 3] * b[bo + 3]);
}

describe('DatabaseFrames', () => {
  const database = smallDatabase();
  const frames = new DatabaseFrames(database);
  const clip = smallClips()[0];
  const first = database.clipRanges[0];

  it('must decode the local rotations of a frame, whole or one bone at a time, at the given offset', () => {
    const out = new Float32Array(4 + BONE_COUNT * 4).fill(5);
    const one = new Float64Array(4);
    for (const f of [0, 17, clip.frames - 1]) {
      frames.local(first + f, out, 4);
      expect([...out.subarray(0, 4)]).toEqual([5, 5, 5, 5]);
      for (let b = 0; b < BONE_COUNT; b++) {
        expect(rotationGap(out, 4 + b * 4, clip.rotations, (f * BONE_COUNT + b) * 4)).toBeLessThan(1e-5);
        frames.boneLocal(first + f, b, one);
        for (let c = 0; c < 4; c++) expect(one[c]).toBeCloseTo(out[4 + b * 4 + c], 6);
      }
    }
  });

  it('must give body-space rotations: world rotations with the hips heading taken off', () => {
    const expected = bodySpaceRotations(clip);
    const out = new Float32Array(BONE_COUNT * 4);
    for (const f of [0, 40, 99]) {
      frames.bodySpace(first + f, out);
      expect(Math.abs(headingOf(out, 0))).toBeLessThan(1e-3);
      for (let b = 0; b < BONE_COUNT; b++) expect(rotationGap(out, b * 4, expected, (f * BONE_COUNT + b) * 4)).toBeLessThan(1e-4);
    }
  });

  it('must give the hips heading, the root in metres and the contact bits as stored', () => {
    const local = new Float32Array(BONE_COUNT * 4);
    const root = new Float64Array(3);
    for (const f of [first, first + 50, database.frames - 1]) {
      frames.local(f, local);
      expect(frames.heading(f)).toBeCloseTo(headingOf(local, 0), 6);
      frames.root(f, root);
      for (let c = 0; c < 3; c++) expect(root[c]).toBeCloseTo(database.rootPositions[f * 3 + c] / 1000, 9);
      expect(frames.contacts(f)).toBe(database.contacts[f]);
    }
  });
});
