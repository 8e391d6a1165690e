import { describe, expect, it } from 'vitest';
import { readSegmentDatabase } from '../../src/database/readSegmentDatabase';
import { writeSegmentDatabase } from '../../src/database/writeSegmentDatabase';
import { SegmentDatabaseError, type SegmentDatabaseErrorCode } from '../../src/database/SegmentDatabaseError';
import { BLOCKS } from '../../src/database/segmentsFormat';
import { decodeRotation, ROTATION_BYTES } from '../../src/database/rotationCodec';
import { averageQuaternions } from '../../src/math/quaternionAverage';
import { BONE_COUNT } from '../../src/skeleton/canonicalSkeleton';
import { SENSOR_JOINT_COUNT } from '../../src/skeleton/sensorJoints';
import { rotationAngleDegrees } from '../math/quaternionHelpers';
import { blockEntry, bodySpaceRotations, SMALL_THRESHOLDS, smallClips, smallContent } from './smallDatabase';
import { buildSegmentDatabase } from '../../src/database/buildSegmentDatabase';

const clips = smallClips();
const content = buildSegmentDatabase(clips, SMALL_THRESHOLDS);
const bytes = writeSegmentDatabase(content);

/** A fresh, aligned copy of the asset to corrupt. */
function copy(): Uint8Array {
  return bytes.slice();
}

function view(buffer: Uint8Array): DataView {
  return new DataView(buffer.buffer, buffer.byteOffset, buffer.byteLength);
}

function expectReadError(input: Uint8Array | ArrayBuffer, code: SegmentDatabaseErrorCode, message: RegExp): void {
  let caught: unknown;
  try {
    readSegmentDatabase(input);
  } catch (error) {
    caught = error;
  }
  expect(caught).toBeInstanceOf(SegmentDatabaseError);
  expect((caught as SegmentDatabaseError).code).toBe(code);
  expect((caught as SegmentDatabaseError).message).toMatch(message);
}

/** Replaces the META block's JSON with `text`, padded with spaces to the same length. */
function withMeta(text: string): Uint8Array {
  const corrupt = copy();
  const entry = blockEntry(corrupt, BLOCKS.meta.tag);
  const offset = view(corrupt).getUint32(entry + 16, true);
  const length = view(corrupt).getUint32(entry + 20, true);
  expect(text.length).toBeLessThanOrEqual(length);
  corrupt.set(new TextEncoder().encode(text.padEnd(length, ' ')), offset);
  return corrupt;
}

describe('readSegmentDatabase', () => {
  it('must read back the same numbers: counts, ranges exact, root within 0.5 mm, rotations within 0.1°', () => {
    const database = readSegmentDatabase(copy());
    expect([database.frames, database.clips, database.segments, database.fps]).toEqual([220, 2, content.segmentRanges.length / 3, 30]);
    expect(database.meta).toEqual(JSON.parse(JSON.stringify(content.meta)));
    expect([...database.clipRanges]).toEqual([...content.clipRanges]);
    expect([...database.segmentRanges]).toEqual([...content.segmentRanges]);
    expect([...database.contacts]).toEqual([...content.contacts]);
    expect([...database.limits]).toEqual([...content.limits]);
    expect([...database.coverage]).toEqual([...content.coverage]);
    const decoded = new Float32Array(4);
    clips.forEach((clip, c) => {
      const base = database.clipRanges[c * 2];
      for (let f = 0; f < clip.frames; f++) {
        for (let bone = 0; bone < BONE_COUNT; bone++) {
          decodeRotation(database.rotations, ((base + f) * BONE_COUNT + bone) * ROTATION_BYTES, decoded, 0);
          expect(rotationAngleDegrees(decoded, 0, clip.rotations, (f * BONE_COUNT + bone) * 4)).toBeLessThan(0.1);
        }
        const origin = [clip.rootPositions[0], 0, clip.rootPositions[2]];
        for (let axis = 0; axis < 3; axis++) {
          const metres = database.rootPositions[(base + f) * 3 + axis] / 1000;
          expect(Math.abs(metres - (clip.rootPositions[f * 3 + axis] - origin[axis]))).toBeLessThanOrEqual(0.0005);
        }
      }
    });
  });

  it('must read segment means within 0.1° of the average of the body-space rotations', () => {
    const database = readSegmentDatabase(copy());
    const body = clips.map(bodySpaceRotations);
    const mean = new Float64Array(4);
    const stored = new Float32Array(4);
    let worst = 0;
    for (let s = 0; s < database.segments; s++) {
      const [start, stop, clip] = database.segmentRanges.subarray(s * 3, s * 3 + 3);
      for (let bone = 0; bone < BONE_COUNT; bone++) {
        averageQuaternions(body[clip], ((start - database.clipRanges[clip * 2]) * BONE_COUNT + bone) * 4, stop - start, BONE_COUNT * 4, mean, 0);
        decodeRotation(database.segmentMeans, (s * BONE_COUNT + bone) * ROTATION_BYTES, stored, 0);
        worst = Math.max(worst, rotationAngleDegrees(stored, 0, mean, 0));
      }
    }
    expect(worst).toBeLessThan(0.1);
  });

  it('must return views into the input buffer, not copies, and leave the input unchanged', () => {
    const input = copy();
    const arrayBuffer = input.buffer as ArrayBuffer;
    const before = input.slice();
    for (const source of [arrayBuffer, input]) {
      const database = readSegmentDatabase(source);
      for (const array of [database.rotations, database.rootPositions, database.contacts, database.clipRanges, database.segmentRanges, database.segmentMeans, database.limits, database.coverage]) {
        expect(array.buffer === arrayBuffer).toBe(true);
      }
    }
    expect(Buffer.compare(input, before)).toBe(0);
  });

  it('must read a Uint8Array at an 8-byte offset in place and copy one that is not aligned', () => {
    const padded = new Uint8Array(bytes.byteLength + 16);
    padded.set(bytes, 8);
    const aligned = readSegmentDatabase(padded.subarray(8, 8 + bytes.byteLength));
    expect(aligned.rotations.buffer).toBe(padded.buffer);
    expect(aligned.rotations.byteOffset % 8).toBe(0);
    padded.copyWithin(3, 8, 8 + bytes.byteLength);
    const unaligned = padded.subarray(3, 3 + bytes.byteLength);
    const before = unaligned.slice();
    const database = readSegmentDatabase(unaligned);
    expect(database.rotations.buffer).not.toBe(padded.buffer);
    expect([...database.segmentRanges]).toEqual([...content.segmentRanges]);
    expect(Buffer.compare(unaligned, before)).toBe(0);
  });

  it('must refuse a buffer shorter than the header or the block table with TRUNCATED', () => {
    expectReadError(copy().subarray(0, 10), 'TRUNCATED', /10 bytes, shorter than its 24-byte header/);
    expectReadError(new ArrayBuffer(0), 'TRUNCATED', /0 bytes/);
    expectReadError(copy().slice(0, 100), 'TRUNCATED', /block table \(9 entries\) runs past the end of the 100-byte buffer/);
  });

  it('must refuse a wrong magic with BAD_MAGIC', () => {
    const corrupt = copy();
    corrupt.set(new TextEncoder().encode('GLTFSEGS'), 0);
    expectReadError(corrupt, 'BAD_MAGIC', /starts with "GLTFSEGS", expected "HOTENSEG"/);
  });

  it('must refuse another version (1, the layout with SBOX, or 3) with BAD_VERSION', () => {
    const corrupt = copy();
    view(corrupt).setUint32(8, 1, true);
    expectReadError(corrupt, 'BAD_VERSION', /version 1 is not supported \(this build reads version 2\)/);
    view(corrupt).setUint32(8, 3, true);
    expectReadError(corrupt, 'BAD_VERSION', /version 3 is not supported \(this build reads version 2\)/);
  });

  it('must refuse a changed bone count with BAD_SKELETON', () => {
    const corrupt = copy();
    view(corrupt).setUint32(12, BONE_COUNT - 1, true);
    expectReadError(corrupt, 'BAD_SKELETON', /21 bones, the canonical skeleton has 22/);
  });

  it('must refuse a block whose byte length, columns, element type, alignment or row count is wrong with BAD_BLOCK', () => {
    const lengthChanged = copy();
    const rootEntry = blockEntry(lengthChanged, 'ROOT');
    view(lengthChanged).setUint32(rootEntry + 20, view(lengthChanged).getUint32(rootEntry + 20, true) - 2, true);
    expectReadError(lengthChanged, 'BAD_BLOCK', /block ROOT says \d+ bytes for 220 × 3 elements of 2 bytes/);

    const columnsChanged = copy();
    view(columnsChanged).setUint32(blockEntry(columnsChanged, 'SEGR') + 12, 2, true);
    expectReadError(columnsChanged, 'BAD_BLOCK', /block SEGR has 2 columns, expected 3/);

    const typeChanged = copy();
    view(typeChanged).setUint32(blockEntry(typeChanged, 'LIMT') + 4, 3, true);
    expectReadError(typeChanged, 'BAD_BLOCK', /block LIMT has element type 3, expected 4/);

    const misaligned = copy();
    const limitsEntry = blockEntry(misaligned, 'LIMT');
    view(misaligned).setUint32(limitsEntry + 16, view(misaligned).getUint32(limitsEntry + 16, true) + 4, true);
    expectReadError(misaligned, 'BAD_BLOCK', /block LIMT starts at \d+, not on an 8-byte boundary/);

    // ROOT one row short (and its byte length to match): no longer one row per frame.
    const rowsChanged = copy();
    const entry = blockEntry(rowsChanged, 'ROOT');
    view(rowsChanged).setUint32(entry + 8, 219, true);
    view(rowsChanged).setUint32(entry + 20, 219 * 3 * 2, true);
    expectReadError(rowsChanged, 'BAD_BLOCK', /block ROOT has 219 rows, expected one per frame \(220\)/);

    const tooMany = copy();
    view(tooMany).setUint32(16, 65, true);
    expectReadError(tooMany, 'BAD_BLOCK', /declares 65 blocks; at most 64/);
  });

  it('must refuse a block that runs past the end of the buffer with TRUNCATED', () => {
    // The last block (META) is cut short.
    expectReadError(copy().slice(0, bytes.byteLength - 16), 'TRUNCATED', /block META \(bytes \d+–\d+\) runs past the end of the \d+-byte buffer/);
    // A block moved beyond the end.
    const moved = copy();
    view(moved).setUint32(blockEntry(moved, 'ROTQ') + 16, bytes.byteLength, true);
    expectReadError(moved, 'TRUNCATED', /block ROTQ .* runs past the end/);
  });

  it('must refuse a renamed tag with MISSING_BLOCK naming the block', () => {
    const corrupt = copy();
    corrupt.set(new TextEncoder().encode('CONX'), blockEntry(corrupt, 'CONT'));
    expectReadError(corrupt, 'MISSING_BLOCK', /no CONT block \(frames × foot contact bits/);
  });

  it('must read the reliability priors when both blocks are there, and refuse one without the other or a wrong row count', () => {
    const meanLocal = new Float32Array(BONE_COUNT * 4).map((_, i) => (i % 4 === 3 ? 1 : 0));
    const jumpLimits = new Float32Array(SENSOR_JOINT_COUNT).fill(0.03);
    const withPriors = writeSegmentDatabase({ ...content, meanLocal, jumpLimits });
    expect([...readSegmentDatabase(withPriors.slice()).jumpLimits!]).toEqual([...jumpLimits]);
    expect(readSegmentDatabase(copy()).jumpLimits).toBeUndefined();

    const alone = withPriors.slice();
    alone.set(new TextEncoder().encode('PRJX'), blockEntry(alone, 'PRJL'));
    expectReadError(alone, 'BAD_BLOCK', /blocks PRML and PRJL \(the reliability priors\) come together or not at all/);

    const short = withPriors.slice();
    const entry = blockEntry(short, 'PRJL');
    view(short).setUint32(entry + 8, SENSOR_JOINT_COUNT - 1, true);
    view(short).setUint32(entry + 20, (SENSOR_JOINT_COUNT - 1) * 4, true);
    expectReadError(short, 'BAD_BLOCK', new RegExp(`block PRJL has ${SENSOR_JOINT_COUNT - 1} rows, expected ${SENSOR_JOINT_COUNT}`));
  });

  it('must refuse a segment range outside its clip with BAD_VALUE', () => {
    const corrupt = copy();
    const rangesAt = view(corrupt).getUint32(blockEntry(corrupt, 'SEGR') + 16, true);
    // Segment 0 of clip 0 ends at frame 150, past clip 0's end (100).
    view(corrupt).setInt32(rangesAt + 4, 150, true);
    expectReadError(corrupt, 'BAD_VALUE', /segment 0 has range \[0, 150\) that is not inside its clip 0/);
    const badClip = copy();
    view(badClip).setInt32(rangesAt + 8, 7, true);
    expectReadError(badClip, 'BAD_VALUE', /segment 0 .* not inside its clip 7/);
    const clipAt = view(corrupt).getUint32(blockEntry(corrupt, 'CLIP') + 16, true);
    const badClipRange = copy();
    view(badClipRange).setInt32(clipAt + 12, 500, true);
    expectReadError(badClipRange, 'BAD_VALUE', /clip 1 has range \[100, 500\) outside the 220 frames/);
  });

  it('must refuse broken META JSON and META without fps or clip names with BAD_VALUE', () => {
    expectReadError(withMeta('{"fps": 30, "clips": ['), 'BAD_VALUE', /block META is not valid JSON/);
    expectReadError(withMeta('{"fps": 0, "clips": ["swing_a", "swing_b"]}'), 'BAD_VALUE', /fps > 0 and one name per clip \(2\)/);
    expectReadError(withMeta('{"fps": 30, "clips": ["swing_a"]}'), 'BAD_VALUE', /one name per clip \(2\)/);
    expectReadError(withMeta('null'), 'BAD_VALUE', /block META/);
  });

  it('must refuse a block table that lists a block twice with BAD_BLOCK, whichever entry is valid', () => {
    const corrupt = copy();
    // The CONT entry becomes a second ROOT entry: both ROOT entries are complete and in bounds.
    corrupt.copyWithin(blockEntry(corrupt, 'CONT'), blockEntry(corrupt, 'ROOT'), blockEntry(corrupt, 'ROOT') + 24);
    expectReadError(corrupt, 'BAD_BLOCK', /block table lists ROOT twice \(entries 1 and 2\)/);
  });

  it('must refuse rows whose byte length wraps 2^32 with BAD_BLOCK, not read a few bytes as billions of rows', () => {
    const corrupt = copy();
    const entry = blockEntry(corrupt, 'ROTQ');
    const rows = Math.ceil(2 ** 32 / 110);
    view(corrupt).setUint32(entry + 8, rows, true);
    view(corrupt).setUint32(entry + 20, (rows * 110) % 2 ** 32, true);
    expectReadError(corrupt, 'BAD_BLOCK', new RegExp(`block ROTQ says ${(rows * 110) % 2 ** 32} bytes for ${rows} × 110 elements`));
  });

  it('must refuse META whose fps overflows to Infinity or whose clip names are not strings with BAD_VALUE', () => {
    expectReadError(withMeta('{"fps": 1e400, "clips": ["swing_a", "swing_b"]}'), 'BAD_VALUE', /finite fps > 0/);
    expectReadError(withMeta('{"fps": 30, "clips": ["swing_a", 7]}'), 'BAD_VALUE', /one name per clip \(2\)/);
  });

  it('must refuse limits and priors that are NaN, infinite or negative with BAD_VALUE naming row and column', () => {
    const withFloat = (source: Uint8Array, tag: string, index: number, value: number): Uint8Array => {
      const corrupt = source.slice();
      view(corrupt).setFloat32(view(corrupt).getUint32(blockEntry(corrupt, tag) + 16, true) + index * 4, value, true);
      return corrupt;
    };
    expectReadError(withFloat(bytes, 'LIMT', 9, Number.NaN), 'BAD_VALUE', /block LIMT row 2 column 1 is NaN, not a finite number ≥ 0/);
    expectReadError(withFloat(bytes, 'LIMT', 0, -1), 'BAD_VALUE', /block LIMT row 0 column 0 is -1/);
    const meanLocal = new Float32Array(BONE_COUNT * 4).map((_, i) => (i % 4 === 3 ? 1 : 0));
    const withPriors = writeSegmentDatabase({ ...content, meanLocal, jumpLimits: new Float32Array(SENSOR_JOINT_COUNT).fill(0.03) });
    expectReadError(withFloat(withPriors, 'PRJL', 4, Number.POSITIVE_INFINITY), 'BAD_VALUE', /block PRJL row 4 column 0 is Infinity/);
    expectReadError(withFloat(withPriors, 'PRML', 7, Number.NaN), 'BAD_VALUE', /block PRML row 1 column 3 is NaN, not a finite number;/);
  });

  it('must refuse a database without clips or segments with BAD_VALUE', () => {
    const empty = { ...content, meta: { ...content.meta, clips: [] }, rotations: new Uint8Array(0), rootPositions: new Int16Array(0), contacts: new Uint8Array(0), clipRanges: new Int32Array(0), segmentRanges: new Int32Array(0), segmentMeans: new Uint8Array(0) };
    expectReadError(writeSegmentDatabase(empty), 'BAD_VALUE', /has 0 clips and 0 segments, nothing to fill joints from/);
  });

  it('must read the content a fresh build writes', () => {
    // Guards the helpers above: the uncorrupted copy reads.
    expect(readSegmentDatabase(writeSegmentDatabase(smallContent())).segments).toBe(content.segmentRanges.length / 3);
  });
});
