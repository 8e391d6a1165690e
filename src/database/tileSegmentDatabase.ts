import type { SegmentDatabaseContent } from './SegmentDatabase';
import { BONE_COUNT } from '../skeleton/canonicalSkeleton';
import { ROTATION_BYTES } from './rotationCodec';

/**
 * A synthetic database of about `targetFrames` frames made of whole copies of `content`
 * (clips, segments and their means repeated, ranges offset; boxes rebuilt), for benchmarks
 * of how cost grows with database size. Every copy of a segment has the same mean, so a k-NN
 * search over it is about as easy as over `content` itself: a floor for a database of that
 * size. varySegmentDatabase makes one whose segments all differ. Allocates the result.
 */
export function tileSegmentDatabase(content: SegmentDatabaseContent, targetFrames: number): SegmentDatabaseContent {
  const frames = content.rootPositions.length / 3;
  const copies = Math.max(1, Math.round(targetFrames / frames));
  const clips = content.clipRanges.length / 2;
  const segments = content.segmentRanges.length / 3;
  const repeat = <T extends Uint8Array | Int16Array | Int32Array>(source: T, make: (n: number) => T): T => {
    const out = make(source.length * copies);
    for (let c = 0; c < copies; c++) out.set(source, c * source.length);
    return out;
  };
  const clipRanges = new Int32Array(clips * 2 * copies);
  const segmentRanges = new Int32Array(segments * 3 * copies);
  for (let c = 0; c < copies; c++) {
    for (let i = 0; i < clips * 2; i++) clipRanges[c * clips * 2 + i] = content.clipRanges[i] + c * frames;
    for (let s = 0; s < segments; s++) {
      const o = (c * segments + s) * 3;
      segmentRanges[o] = content.segmentRanges[s * 3] + c * frames;
      segmentRanges[o + 1] = content.segmentRanges[s * 3 + 1] + c * frames;
      segmentRanges[o + 2] = content.segmentRanges[s * 3 + 2] + c * clips;
    }
  }
  const segmentMeans = repeat(content.segmentMeans, (n) => new Uint8Array(n));
  if (segmentMeans.length !== segments * copies * BONE_COUNT * ROTATION_BYTES) throw new RangeError('segment means do not match the segment count');
  return {
    meta: { ...content.meta, clips: Array.from({ length: copies }, (_, c) => content.meta.clips.map((name) => `${name}#${c}`)).flat() },
    rotations: repeat(content.rotations, (n) => new Uint8Array(n)),
    rootPositions: repeat(content.rootPositions, (n) => new Int16Array(n)),
    contacts: repeat(content.contacts, (n) => new Uint8Array(n)),
    clipRanges,
    segmentRanges,
    segmentMeans,
    limits: content.limits.slice(),
    coverage: content.coverage.slice(),
  };
}
