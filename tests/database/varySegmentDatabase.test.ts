import { describe, expect, it } from 'vitest';
import { buildSegmentDatabase } from '../../src/database/buildSegmentDatabase';
import { readSegmentDatabase } from '../../src/database/readSegmentDatabase';
import { decodeRotation, ROTATION_BYTES } from '../../src/database/rotationCodec';
import type { SegmentDatabaseContent } from '../../src/database/SegmentDatabase';
import { tileSegmentDatabase } from '../../src/database/tileSegmentDatabase';
import { clipsOfDatabase, MAX_BONE_OFFSET, varyClip, varySegmentDatabase, WARP_RANGE, type ClipVariation } from '../../src/database/varySegmentDatabase';
import { writeSegmentDatabase } from '../../src/database/writeSegmentDatabase';
import type { CanonicalClip } from '../../src/motion/bvhImport';
import { BONE_COUNT, BONE_MIRROR, REST_OFFSETS } from '../../src/skeleton/canonicalSkeleton';
import { forwardKinematics } from '../../src/skeleton/forwardKinematics';
import { SegmentSearch } from '../../src/synthesis/segmentSearch';
import { copyClip, sinusoidalClip } from '../motion/canonicalClips';
import { seededRandom } from '../math/quaternionHelpers';
import { SMALL_THRESHOLDS, smallContent } from './smallDatabase';

/** No change at all: not mirrored, no warp, no turn, identity offsets. */
function plainVariation(): ClipVariation {
  const offsets = new Float32Array(BONE_COUNT * 4);
  for (let b = 0; b < BONE_COUNT; b++) offsets[b * 4 + 3] = 1;
  return { clip: 0, mirrored: false, warp: 1, heading: 0, offsets };
}

/** Joint positions [frames × B × 3] of a clip by forward kinematics. */
function jointPositions(clip: CanonicalClip): Float32Array {
  const out = new Float32Array(clip.frames * BONE_COUNT * 3);
  const world = new Float32Array(BONE_COUNT * 4);
  for (let f = 0; f < clip.frames; f++) {
    forwardKinematics(clip.rotations, clip.rootPositions.subarray(f * 3, f * 3 + 3), REST_OFFSETS, out.subarray(f * BONE_COUNT * 3, (f + 1) * BONE_COUNT * 3), world, f * BONE_COUNT * 4);
  }
  return out;
}

function copyContent(content: SegmentDatabaseContent): SegmentDatabaseContent {
  return readSegmentDatabase(writeSegmentDatabase(content).slice());
}

/** The segment means, one string of bytes per segment. */
function meanRows(content: SegmentDatabaseContent): string[] {
  const row = BONE_COUNT * ROTATION_BYTES;
  return Array.from({ length: content.segmentRanges.length / 3 }, (_, s) => content.segmentMeans.subarray(s * row, (s + 1) * row).join(','));
}

describe('varySegmentDatabase', () => {
  const source = smallContent();

  it('must make exactly the frames asked for, from varied copies of every clip', () => {
    const { content, variations } = varySegmentDatabase(source, 3000, 7);
    expect(content.rootPositions.length / 3).toBe(3000);
    expect(content.clipRanges[content.clipRanges.length - 1]).toBe(3000);
    expect(variations.length).toBe(content.clipRanges.length / 2);
    expect(content.meta.clips.slice(0, 4)).toEqual(['swing_a~0', 'swing_b~0', 'swing_a~1', 'swing_b~1']);
    expect(content.meta.thresholds).toEqual(SMALL_THRESHOLDS);
    expect(new Set(variations.map((v) => v.mirrored))).toEqual(new Set([true, false]));
    for (const v of variations) {
      expect(v.warp).toBeGreaterThanOrEqual(WARP_RANGE[0]);
      expect(v.warp).toBeLessThanOrEqual(WARP_RANGE[1]);
      expect(Math.abs(v.heading)).toBeLessThanOrEqual(Math.PI);
      for (let b = 0; b < BONE_COUNT; b++) expect(2 * Math.acos(Math.min(1, v.offsets[b * 4 + 3]))).toBeLessThanOrEqual(MAX_BONE_OFFSET + 1e-6);
    }
  });

  it('must build its copies exactly as buildSegmentDatabase builds them', () => {
    const { content, variations } = varySegmentDatabase(source, 1500, 3);
    const sources = clipsOfDatabase(source);
    const clips = variations.map((variation, c) => {
      const clip = varyClip(sources[variation.clip], variation, content.meta.clips[c]);
      const frames = content.clipRanges[c * 2 + 1] - content.clipRanges[c * 2];
      return { ...clip, frames, rootPositions: clip.rootPositions.slice(0, frames * 3), rotations: clip.rotations.slice(0, frames * BONE_COUNT * 4) };
    });
    expect(writeSegmentDatabase(content)).toEqual(writeSegmentDatabase(buildSegmentDatabase(clips, SMALL_THRESHOLDS)));
  });

  it('must give the same bytes for the same seed and others for another seed, and leave its input unchanged', () => {
    const before = copyContent(source);
    const a = writeSegmentDatabase(varySegmentDatabase(source, 1000, 5).content);
    const b = writeSegmentDatabase(varySegmentDatabase(source, 1000, 5).content);
    const c = writeSegmentDatabase(varySegmentDatabase(source, 1000, 6).content);
    expect(a).toEqual(b);
    expect(a).not.toEqual(c);
    expect(writeSegmentDatabase(source)).toEqual(writeSegmentDatabase(before));
  });

  it('must make no two segments the same, where whole copies repeat every segment', () => {
    const varied = varySegmentDatabase(source, 6000, 1).content;
    const rows = meanRows(varied);
    expect(rows.length).toBeGreaterThan(400);
    expect(new Set(rows).size).toBe(rows.length);
    const copies = meanRows(tileSegmentDatabase(source, 6000));
    expect(new Set(copies).size).toBe(source.segmentRanges.length / 3);
  });

  it('must give a k-d tree that does not collapse: a search visits clearly more of it than of copies of the same size', () => {
    const varied = new SegmentSearch(readSegmentDatabase(writeSegmentDatabase(varySegmentDatabase(source, 40_000, 2).content)));
    const copies = new SegmentSearch(readSegmentDatabase(writeSegmentDatabase(tileSegmentDatabase(source, 40_000))));
    expect(Math.abs(varied.segments - copies.segments) / copies.segments).toBeLessThan(0.25);
    const random = seededRandom(11);
    const means = new Float32Array(BONE_COUNT * 4);
    const mask = new Uint8Array(BONE_COUNT).fill(1);
    const weights = new Float32Array(BONE_COUNT).fill(1);
    let visitedVaried = 0;
    let visitedCopies = 0;
    for (let trial = 0; trial < 30; trial++) {
      // A source segment's mean, perturbed: a pose like the stored ones but not one of them.
      copies.segmentMean(Math.floor(random() * copies.segments), means);
      const query = means.map((v) => v + (random() - 0.5) * 0.1);
      for (let b = 0; b < BONE_COUNT; b++) {
        const norm = Math.hypot(query[b * 4], query[b * 4 + 1], query[b * 4 + 2], query[b * 4 + 3]);
        for (let c = 0; c < 4; c++) query[b * 4 + c] /= norm;
      }
      varied.nearest(query, mask, weights, 10, new Int32Array(10), new Float64Array(10));
      copies.nearest(query, mask, weights, 10, new Int32Array(10), new Float64Array(10));
      visitedVaried += varied.visited;
      visitedCopies += copies.visited;
    }
    expect(visitedVaried).toBeGreaterThan(2 * visitedCopies);
  });
});

describe('varyClip', () => {
  const clip = sinusoidalClip('swing', 90, 3);

  it('must mirror a clip left to right: every joint at x → −x, left and right swapped', () => {
    const before = copyClip(clip);
    const mirrored = varyClip(clip, { ...plainVariation(), mirrored: true }, 'mirrored');
    expect(clip).toEqual(before);
    const a = jointPositions(clip);
    const m = jointPositions(mirrored);
    for (let f = 0; f < clip.frames; f++) {
      for (let b = 0; b < BONE_COUNT; b++) {
        const o = (f * BONE_COUNT + b) * 3;
        const p = (f * BONE_COUNT + BONE_MIRROR[b]) * 3;
        expect(m[p]).toBeCloseTo(-a[o], 5);
        expect(m[p + 1]).toBeCloseTo(a[o + 1], 5);
        expect(m[p + 2]).toBeCloseTo(a[o + 2], 5);
      }
    }
  });

  it('must turn the whole clip about +y by its heading', () => {
    const heading = 1.1;
    const turned = varyClip(clip, { ...plainVariation(), heading }, 'turned');
    const a = jointPositions(clip);
    const t = jointPositions(turned);
    for (let i = 0; i < clip.frames * BONE_COUNT; i++) {
      expect(t[i * 3]).toBeCloseTo(Math.cos(heading) * a[i * 3] + Math.sin(heading) * a[i * 3 + 2], 5);
      expect(t[i * 3 + 1]).toBeCloseTo(a[i * 3 + 1], 5);
      expect(t[i * 3 + 2]).toBeCloseTo(-Math.sin(heading) * a[i * 3] + Math.cos(heading) * a[i * 3 + 2], 5);
    }
  });

  it('must play the clip `warp` times as fast, resampled at the same frame rate', () => {
    const warped = varyClip(clip, { ...plainVariation(), warp: 1.25 }, 'fast');
    expect(warped.fps).toBe(clip.fps);
    expect(warped.frames).toBe(Math.floor((clip.frames - 1) / 1.25) + 1);
    // Output frame 4 is at source frame 5 exactly.
    for (let i = 0; i < BONE_COUNT * 4; i++) expect(warped.rotations[4 * BONE_COUNT * 4 + i]).toBeCloseTo(clip.rotations[5 * BONE_COUNT * 4 + i], 6);
    expect(varyClip(clip, { ...plainVariation(), warp: 0.8 }, 'slow').frames).toBe(Math.floor((clip.frames - 1) / 0.8) + 1);
  });

  it('must add each bone its constant offset after its own rotation', () => {
    const variation = plainVariation();
    variation.offsets.set([Math.sin(0.02), 0, 0, Math.cos(0.02)], 7 * 4);
    const offset = varyClip(clip, variation, 'offset');
    for (let f = 0; f < clip.frames; f += 17) {
      const o = (f * BONE_COUNT + 7) * 4;
      const [x, y, z, w] = clip.rotations.subarray(o, o + 4);
      const s = Math.sin(0.02), c = Math.cos(0.02);
      // q · (s, 0, 0, c)
      expect(offset.rotations[o]).toBeCloseTo(x * c + w * s, 6);
      expect(offset.rotations[o + 1]).toBeCloseTo(y * c + z * s, 6);
      expect(offset.rotations[o + 2]).toBeCloseTo(z * c - y * s, 6);
      expect(offset.rotations[o + 3]).toBeCloseTo(w * c - x * s, 6);
      expect(Array.from(offset.rotations.subarray(o + 4, o + 8))).toEqual(Array.from(clip.rotations.subarray(o + 4, o + 8)));
    }
  });
});

describe('clipsOfDatabase', () => {
  it('must give back the clips a database was built from, within the codec and millimetre steps', () => {
    const clips = [sinusoidalClip('a', 60, 1), sinusoidalClip('b', 45, 2)];
    const decoded = clipsOfDatabase(buildSegmentDatabase(clips, SMALL_THRESHOLDS));
    const q = new Float32Array(4);
    expect(decoded.map((clip) => [clip.name, clip.frames, clip.fps])).toEqual([['a', 60, 30], ['b', 45, 30]]);
    clips.forEach((clip, c) => {
      for (let i = 0; i < clip.frames * BONE_COUNT; i++) {
        q.set(decoded[c].rotations.subarray(i * 4, i * 4 + 4));
        const dot = Math.abs(q[0] * clip.rotations[i * 4] + q[1] * clip.rotations[i * 4 + 1] + q[2] * clip.rotations[i * 4 + 2] + q[3] * clip.rotations[i * 4 + 3]);
        expect((2 * Math.acos(Math.min(1, dot)) * 180) / Math.PI).toBeLessThan(0.1);
      }
      for (let f = 0; f < clip.frames; f++) {
        // Root x and z are stored relative to the clip's first frame.
        const relative = [clip.rootPositions[f * 3] - clip.rootPositions[0], clip.rootPositions[f * 3 + 1], clip.rootPositions[f * 3 + 2] - clip.rootPositions[2]];
        for (let axis = 0; axis < 3; axis++) expect(Math.abs(decoded[c].rootPositions[f * 3 + axis] - relative[axis])).toBeLessThanOrEqual(0.0005 + 1e-6);
      }
    });
    const decodedRotation = new Float32Array(4);
    decodeRotation(buildSegmentDatabase(clips, SMALL_THRESHOLDS).rotations, 0, decodedRotation, 0);
    expect(Array.from(decoded[0].rotations.subarray(0, 4))).toEqual(Array.from(decodedRotation));
  });
});
