import { describe, expect, it } from 'vitest';
import { measureQuantisationError } from '../../src/database/measureQuantisationError';
import { readSegmentDatabase } from '../../src/database/readSegmentDatabase';
import { writeSegmentDatabase } from '../../src/database/writeSegmentDatabase';
import { buildSegmentDatabase } from '../../src/database/buildSegmentDatabase';
import { BONE_COUNT } from '../../src/skeleton/canonicalSkeleton';
import { axisAngle, multiply } from '../math/quaternionHelpers';
import { copyClip } from '../motion/canonicalClips';
import { SMALL_THRESHOLDS, smallClips } from './smallDatabase';

describe('measureQuantisationError', () => {
  it('must report the worst stored rotation error in degrees, under 0.1°', () => {
    const clips = smallClips();
    const before = clips.map(copyClip);
    const database = readSegmentDatabase(writeSegmentDatabase(buildSegmentDatabase(clips, SMALL_THRESHOLDS)));
    const worst = measureQuantisationError(clips, database);
    expect(worst).toBeGreaterThan(0);
    expect(worst).toBeLessThan(0.1);
    expect(clips).toEqual(before);
  });

  it('must see a rotation that differs from the stored one', () => {
    const clips = smallClips();
    const database = readSegmentDatabase(writeSegmentDatabase(buildSegmentDatabase(clips, SMALL_THRESHOLDS)));
    // Turn one bone of the second clip by 10° about x after building: the error is about 10°.
    const i = (17 * BONE_COUNT + 5) * 4;
    clips[1].rotations.set(multiply(axisAngle([1, 0, 0], (10 * Math.PI) / 180), clips[1].rotations.subarray(i, i + 4)), i);
    expect(measureQuantisationError(clips, database)).toBeCloseTo(10, 0);
  });
});
