import { Vector3 } from 'three';
import { describe, expect, it } from 'vitest';
import { buildSegmentDatabase, CONTACT_SPEED } from '../../src/database/buildSegmentDatabase';
import { decodeRotation, ROTATION_BYTES } from '../../src/database/rotationCodec';
import { COVERAGE_GRID } from '../../src/database/segmentsFormat';
import { averageQuaternions } from '../../src/math/quaternionAverage';
import { octahedralCell } from '../../src/math/octahedral';
import { bodyCentredPositions } from '../../src/motion/bodyCentredPositions';
import { MotionImportError } from '../../src/motion/MotionImportError';
import { segmentClip } from '../../src/motion/segmentation';
import { BONE_COUNT, BONE_INDEX, CANONICAL_BONES, REST_END_SITES } from '../../src/skeleton/canonicalSkeleton';
import { axisAngle, rotationAngleDegrees } from '../math/quaternionHelpers';
import { copyClip, restClip, sinusoidalClip } from '../motion/canonicalClips';
import { bodySpaceRotations, SMALL_THRESHOLDS, smallClips } from './smallDatabase';

/** Direction at the centre of an octahedral cell (the inverse of octahedralCell, y the up pole). */
function cellCentre(cell: number): Vector3 {
  const u = (((cell % COVERAGE_GRID) + 0.5) / COVERAGE_GRID) * 2 - 1;
  const v = ((Math.floor(cell / COVERAGE_GRID) + 0.5) / COVERAGE_GRID) * 2 - 1;
  const y = 1 - Math.abs(u) - Math.abs(v);
  if (y >= 0) return new Vector3(u, y, v).normalize();
  return new Vector3((1 - Math.abs(v)) * Math.sign(u), y, (1 - Math.abs(u)) * Math.sign(v)).normalize();
}

describe('buildSegmentDatabase', () => {
  it('must segment each clip by equations 2 and 3 into ranges inside the clip, and leave the clips unchanged', () => {
    const clips = smallClips();
    const before = clips.map(copyClip);
    const content = buildSegmentDatabase(clips, SMALL_THRESHOLDS);
    expect(clips).toEqual(before);
    expect([...content.clipRanges]).toEqual([0, 100, 100, 220]);
    const expected: number[] = [];
    let base = 0;
    clips.forEach((clip, c) => {
      const ranges = segmentClip(bodyCentredPositions(clip), clip.frames, BONE_COUNT, SMALL_THRESHOLDS);
      for (let i = 0; i < ranges.length; i += 2) expected.push(base + ranges[i], base + ranges[i + 1], c);
      base += clip.frames;
    });
    expect([...content.segmentRanges]).toEqual(expected);
    expect(content.segmentRanges.length / 3).toBeGreaterThan(16);
  });

  it('must store every frame: rotations within 0.1°, root in mm relative to the clip start', () => {
    const clips = smallClips();
    const content = buildSegmentDatabase(clips, SMALL_THRESHOLDS);
    const decoded = new Float32Array(4);
    let base = 0;
    for (const clip of clips) {
      for (let f = 0; f < clip.frames; f++) {
        for (let bone = 0; bone < BONE_COUNT; bone++) {
          decodeRotation(content.rotations, ((base + f) * BONE_COUNT + bone) * ROTATION_BYTES, decoded, 0);
          expect(rotationAngleDegrees(decoded, 0, clip.rotations, (f * BONE_COUNT + bone) * 4)).toBeLessThan(0.1);
        }
        const root = content.rootPositions.subarray((base + f) * 3, (base + f) * 3 + 3);
        expect(Math.abs(root[0] - (clip.rootPositions[f * 3] - clip.rootPositions[0]) * 1000)).toBeLessThanOrEqual(0.5);
        expect(Math.abs(root[1] - clip.rootPositions[f * 3 + 1] * 1000)).toBeLessThanOrEqual(0.5);
        expect(Math.abs(root[2] - (clip.rootPositions[f * 3 + 2] - clip.rootPositions[2]) * 1000)).toBeLessThanOrEqual(0.5);
      }
      base += clip.frames;
    }
  });

  it('must store each segment mean within 0.1° of the average of its body-space rotations', () => {
    const clips = smallClips();
    const content = buildSegmentDatabase(clips, SMALL_THRESHOLDS);
    const body = clips.map(bodySpaceRotations);
    const mean = new Float64Array(4);
    const stored = new Float32Array(4);
    for (let s = 0; s < content.segmentRanges.length / 3; s++) {
      const clip = content.segmentRanges[s * 3 + 2];
      const start = content.segmentRanges[s * 3] - content.clipRanges[clip * 2];
      const count = content.segmentRanges[s * 3 + 1] - content.segmentRanges[s * 3];
      for (let bone = 0; bone < BONE_COUNT; bone++) {
        averageQuaternions(body[clip], (start * BONE_COUNT + bone) * 4, count, BONE_COUNT * 4, mean, 0);
        decodeRotation(content.segmentMeans, (s * BONE_COUNT + bone) * ROTATION_BYTES, stored, 0);
        expect(rotationAngleDegrees(stored, 0, mean, 0)).toBeLessThan(0.1);
      }
    }
  });

  it('must record the metadata: fps, clip names, thresholds, codec and bones', () => {
    const content = buildSegmentDatabase(smallClips(), SMALL_THRESHOLDS);
    expect(content.meta).toEqual({
      fps: 30,
      clips: ['swing_a', 'swing_b'],
      thresholds: SMALL_THRESHOLDS,
      rotationCodec: 'smallest-three-12bit',
      rootUnits: 'mm',
      bones: CANONICAL_BONES,
    });
  });

  it('must mark both feet planted when standing still and a swinging foot as not planted', () => {
    const still = restClip('still', 40, [0, 1, 0]);
    expect([...buildSegmentDatabase([still], SMALL_THRESHOLDS).contacts]).toEqual(new Array(40).fill(3));
    // The left thigh swings ±0.8 rad at 1.5 Hz: the foot is fast where it is low and high where it is slow.
    const kick = restClip('kick', 60, [0, 1, 0]);
    for (let f = 0; f < kick.frames; f++) kick.rotations.set(axisAngle([1, 0, 0], 0.8 * Math.sin((2 * Math.PI * 1.5 * f) / 30)), (f * BONE_COUNT + BONE_INDEX.leftUpperLeg) * 4);
    const contacts = buildSegmentDatabase([kick], SMALL_THRESHOLDS).contacts;
    expect(contacts.every((bits) => bits === 2)).toBe(true);
    expect(CONTACT_SPEED).toBe(0.15);
  });

  it('must measure per-bone angular speed limits', () => {
    // The left forearm turns at a steady 2 rad/s; everything else is still.
    const clip = restClip('turn', 90, [0, 1, 0]);
    for (let f = 0; f < clip.frames; f++) clip.rotations.set(axisAngle([0, 0, 1], (2 * f) / 30), (f * BONE_COUNT + BONE_INDEX.leftLowerArm) * 4);
    const { limits } = buildSegmentDatabase([clip], SMALL_THRESHOLDS);
    const forearm = BONE_INDEX.leftLowerArm * 4;
    expect(limits[forearm]).toBeCloseTo(2, 1);
    expect(limits[forearm + 2]).toBeGreaterThanOrEqual(limits[forearm]);
    expect(limits[forearm + 2]).toBeLessThan(2.1);
    // Quantisation noise only: far below the acceleration of any real motion.
    expect(limits[forearm + 1]).toBeLessThan(10);
    expect(limits[BONE_INDEX.rightLowerArm * 4]).toBe(0);
  });

  it('must count each bone direction in its octahedral cell, saturating at 255', () => {
    const clip = restClip('rest', 300, [0, 1, 0]);
    const { coverage } = buildSegmentDatabase([clip], SMALL_THRESHOLDS);
    const cells = COVERAGE_GRID * COVERAGE_GRID;
    for (let bone = 0; bone < BONE_COUNT; bone++) {
      const row = coverage.subarray(bone * cells, (bone + 1) * cells);
      // One pose: one cell, seen 300 times, stored as 255.
      const used = [...row.keys()].filter((cell) => row[cell] > 0);
      expect(used.length).toBe(1);
      expect(row[used[0]]).toBe(255);
      // Rest directions lie on cell edges (x = 0 or z = 0, and straight down is all four corners
      // of the map) and the stored identity is 0.03° off, so compare directions, not cell numbers:
      // the used cell's centre is within a cell's size of the bone's rest direction.
      const rest = new Vector3(REST_END_SITES[bone * 3], REST_END_SITES[bone * 3 + 1], REST_END_SITES[bone * 3 + 2]);
      expect(cellCentre(used[0]).angleTo(rest)).toBeLessThan((20 * Math.PI) / 180);
      expect(octahedralCell(cellCentre(used[0]).x, cellCentre(used[0]).y, cellCentre(used[0]).z, COVERAGE_GRID)).toBe(used[0]);
    }
  });

  it('must refuse no clips, clips at different rates and a root too far from the clip start', () => {
    expect(() => buildSegmentDatabase([], SMALL_THRESHOLDS)).toThrow(RangeError);
    expect(() => buildSegmentDatabase([sinusoidalClip('a', 10, 1), sinusoidalClip('b', 10, 1, 60)], SMALL_THRESHOLDS)).toThrow(/b is at 60 fps/);
    const far = restClip('far', 3, [0, 1, 0]);
    far.rootPositions[2 * 3] = 40;
    let caught: unknown;
    try {
      buildSegmentDatabase([far], SMALL_THRESHOLDS);
    } catch (error) {
      caught = error;
    }
    expect(caught).toBeInstanceOf(MotionImportError);
    expect((caught as MotionImportError).code).toBe('BVH_ROOT_OUT_OF_RANGE');
    expect((caught as MotionImportError).message).toMatch(/far: frame 2/);
  });

  it('must be deterministic', () => {
    const a = buildSegmentDatabase(smallClips(), SMALL_THRESHOLDS);
    const b = buildSegmentDatabase(smallClips(), SMALL_THRESHOLDS);
    expect(b).toEqual(a);
  });
});
