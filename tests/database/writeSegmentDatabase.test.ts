import { describe, expect, it } from 'vitest';
import { writeSegmentDatabase } from '../../src/database/writeSegmentDatabase';
import { BLOCK_ALIGNMENT, BLOCK_ENTRY_BYTES, BLOCKS, ELEMENT_SIZE, HEADER_BYTES, SEGMENTS_MAGIC, SEGMENTS_VERSION } from '../../src/database/segmentsFormat';
import type { SegmentDatabaseContent } from '../../src/database/SegmentDatabase';
import { readSegmentDatabase } from '../../src/database/readSegmentDatabase';
import { BONE_COUNT } from '../../src/skeleton/canonicalSkeleton';
import { SENSOR_JOINT_COUNT } from '../../src/skeleton/sensorJoints';
import { smallContent } from './smallDatabase';

/** smallContent() with the optional blocks too (made-up priors: the writer does not read them). */
function fullContent(): SegmentDatabaseContent {
  const meanLocal = new Float32Array(BONE_COUNT * 4).map((_, i) => (i % 4 === 3 ? 1 : 0.01 * i));
  const jumpLimits = Float32Array.from({ length: SENSOR_JOINT_COUNT }, (_, j) => 0.02 + 0.001 * j);
  return { ...smallContent(), meanLocal, jumpLimits };
}

function copyContent(content: SegmentDatabaseContent): SegmentDatabaseContent {
  return structuredClone(content);
}

describe('writeSegmentDatabase', () => {
  it('must give identical bytes for the same content, from one build or two, and leave the content unchanged', () => {
    const content = smallContent();
    const before = copyContent(content);
    const a = writeSegmentDatabase(content);
    const b = writeSegmentDatabase(content);
    const c = writeSegmentDatabase(smallContent());
    expect(Buffer.compare(a, b)).toBe(0);
    expect(Buffer.compare(a, c)).toBe(0);
    expect(content).toEqual(before);
  });

  it('must write the header: magic, version, bone count, block count, reserved 0', () => {
    const bytes = writeSegmentDatabase(fullContent());
    const view = new DataView(bytes.buffer, bytes.byteOffset, bytes.byteLength);
    expect(new TextDecoder().decode(bytes.subarray(0, 8))).toBe(SEGMENTS_MAGIC);
    expect(view.getUint32(8, true)).toBe(SEGMENTS_VERSION);
    expect(view.getUint32(12, true)).toBe(BONE_COUNT);
    expect(view.getUint32(16, true)).toBe(Object.keys(BLOCKS).length);
    expect(view.getUint32(20, true)).toBe(0);
  });

  it('must lay the blocks out in table order on 8-byte boundaries, zero padded, rows × cols × size long', () => {
    const content = fullContent();
    const bytes = writeSegmentDatabase(content);
    const view = new DataView(bytes.buffer, bytes.byteOffset, bytes.byteLength);
    const names = Object.keys(BLOCKS) as (keyof typeof BLOCKS)[];
    let previousEnd = HEADER_BYTES + names.length * BLOCK_ENTRY_BYTES;
    names.forEach((name, index) => {
      const spec = BLOCKS[name];
      const at = HEADER_BYTES + index * BLOCK_ENTRY_BYTES;
      expect(String.fromCharCode(...bytes.subarray(at, at + 4))).toBe(spec.tag);
      const [type, rows, cols, offset, length] = [4, 8, 12, 16, 20].map((field) => view.getUint32(at + field, true));
      expect(type).toBe(spec.type);
      expect(cols).toBe(spec.cols);
      expect(length).toBe(rows * cols * ELEMENT_SIZE[spec.type]);
      expect(offset % BLOCK_ALIGNMENT).toBe(0);
      expect(offset).toBeGreaterThanOrEqual(previousEnd);
      expect(offset - previousEnd).toBeLessThan(BLOCK_ALIGNMENT);
      expect(bytes.subarray(previousEnd, offset).every((byte) => byte === 0)).toBe(true);
      previousEnd = offset + length;
      if (name !== 'meta') {
        const array = content[name]!;
        expect(length).toBe(array.byteLength);
        expect(Buffer.compare(bytes.subarray(offset, offset + length), new Uint8Array(array.buffer, array.byteOffset, array.byteLength))).toBe(0);
      } else {
        expect(JSON.parse(new TextDecoder().decode(bytes.subarray(offset, offset + length)))).toEqual(JSON.parse(JSON.stringify(content.meta)));
      }
    });
    expect(bytes.byteLength).toBe(Math.ceil(previousEnd / BLOCK_ALIGNMENT) * BLOCK_ALIGNMENT);
  });

  it('must leave out the optional blocks (the reliability priors) when the content has none', () => {
    const bytes = writeSegmentDatabase(smallContent());
    const view = new DataView(bytes.buffer, bytes.byteOffset, bytes.byteLength);
    const required = Object.values(BLOCKS).filter((spec) => !('optional' in spec));
    expect(view.getUint32(16, true)).toBe(required.length);
    const tags = Array.from({ length: required.length }, (_, i) => String.fromCharCode(...bytes.subarray(HEADER_BYTES + i * BLOCK_ENTRY_BYTES, HEADER_BYTES + i * BLOCK_ENTRY_BYTES + 4)));
    expect(tags).toEqual(required.map((spec) => spec.tag));
    const database = readSegmentDatabase(bytes);
    expect(database.meanLocal).toBeUndefined();
    expect(database.jumpLimits).toBeUndefined();
  });

  it('must read back the optional blocks it wrote', () => {
    const content = fullContent();
    const database = readSegmentDatabase(writeSegmentDatabase(content));
    expect([...database.meanLocal!]).toEqual([...content.meanLocal!]);
    expect([...database.jumpLimits!]).toEqual([...content.jumpLimits!]);
  });

  it('must write little-endian numbers', () => {
    const content = smallContent();
    const bytes = writeSegmentDatabase(content);
    const view = new DataView(bytes.buffer, bytes.byteOffset, bytes.byteLength);
    const at = HEADER_BYTES + (Object.keys(BLOCKS) as string[]).indexOf('clipRanges') * BLOCK_ENTRY_BYTES;
    const offset = view.getUint32(at + 16, true);
    expect([view.getInt32(offset, true), view.getInt32(offset + 4, true), view.getInt32(offset + 8, true), view.getInt32(offset + 12, true)]).toEqual([...content.clipRanges]);
  });

  it('must refuse a block that is not a whole number of rows', () => {
    const content = smallContent();
    content.rootPositions = content.rootPositions.subarray(0, content.rootPositions.length - 1);
    expect(() => writeSegmentDatabase(content)).toThrow(/block ROOT: .* not a whole number of rows of 3/);
  });
});
