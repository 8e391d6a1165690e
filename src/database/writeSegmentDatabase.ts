import {
  BLOCK_ALIGNMENT,
  BLOCK_ENTRY_BYTES,
  BLOCKS,
  type BlockName,
  ELEMENT_SIZE,
  HEADER_BYTES,
  SEGMENTS_MAGIC,
  SEGMENTS_VERSION,
} from './segmentsFormat';
import { BONE_COUNT } from '../skeleton/canonicalSkeleton';
import type { SegmentDatabaseContent } from './SegmentDatabase';

type BlockArray = Uint8Array | Int16Array | Int32Array | Float32Array;

/**
 * Serialises a segment database into the segments.bin layout (segmentsFormat.ts).
 * Deterministic: the same content gives the same bytes. Allocates the output buffer.
 */
export function writeSegmentDatabase(content: SegmentDatabaseContent): Uint8Array {
  const metaBytes = new TextEncoder().encode(JSON.stringify(content.meta));
  const arrays: Record<BlockName, BlockArray | undefined> = {
    rotations: content.rotations,
    rootPositions: content.rootPositions,
    contacts: content.contacts,
    clipRanges: content.clipRanges,
    segmentRanges: content.segmentRanges,
    segmentMeans: content.segmentMeans,
    limits: content.limits,
    coverage: content.coverage,
    meta: metaBytes,
    meanLocal: content.meanLocal,
    jumpLimits: content.jumpLimits,
  };
  // Optional blocks are written when the content has them.
  const names = (Object.keys(BLOCKS) as BlockName[]).filter((name) => arrays[name] !== undefined);
  const align = (n: number) => Math.ceil(n / BLOCK_ALIGNMENT) * BLOCK_ALIGNMENT;
  let cursor = align(HEADER_BYTES + names.length * BLOCK_ENTRY_BYTES);
  const layout = names.map((name) => {
    const spec = BLOCKS[name];
    const array = arrays[name]!;
    const cols = spec.cols;
    if (array.length % cols !== 0) throw new RangeError(`block ${spec.tag}: ${array.length} values is not a whole number of rows of ${cols}`);
    const entry = { name, rows: array.length / cols, cols, offset: cursor, bytes: array.length * ELEMENT_SIZE[spec.type] };
    cursor = align(cursor + entry.bytes);
    return entry;
  });
  const out = new Uint8Array(cursor);
  const view = new DataView(out.buffer);
  for (let i = 0; i < SEGMENTS_MAGIC.length; i++) out[i] = SEGMENTS_MAGIC.charCodeAt(i);
  view.setUint32(8, SEGMENTS_VERSION, true);
  view.setUint32(12, BONE_COUNT, true);
  view.setUint32(16, names.length, true);
  view.setUint32(20, 0, true);
  layout.forEach((entry, index) => {
    const spec = BLOCKS[entry.name];
    const at = HEADER_BYTES + index * BLOCK_ENTRY_BYTES;
    for (let c = 0; c < 4; c++) out[at + c] = spec.tag.charCodeAt(c);
    view.setUint32(at + 4, spec.type, true);
    view.setUint32(at + 8, entry.rows, true);
    view.setUint32(at + 12, entry.cols, true);
    view.setUint32(at + 16, entry.offset, true);
    view.setUint32(at + 20, entry.bytes, true);
    const array = arrays[entry.name]!;
    // Typed arrays use the platform's byte order, little-endian on every platform this runs on
    // (x86-64, ARM); a big-endian host would need a byte swap here and in the reader.
    out.set(new Uint8Array(array.buffer, array.byteOffset, entry.bytes), entry.offset);
  });
  return out;
}
