import { BONE_COUNT } from '../skeleton/canonicalSkeleton';
import type { SegmentDatabase } from './SegmentDatabase';
import { SegmentDatabaseError } from './SegmentDatabaseError';
import {
  BLOCK_ALIGNMENT,
  BLOCK_ENTRY_BYTES,
  BLOCKS,
  type BlockName,
  ELEMENT_I16,
  ELEMENT_I32,
  ELEMENT_F32,
  ELEMENT_SIZE,
  type ElementType,
  HEADER_BYTES,
  SEGMENTS_MAGIC,
  SEGMENTS_VERSION,
  type SegmentDatabaseMeta,
} from './segmentsFormat';

const KNOWN_TAGS: ReadonlySet<string> = new Set(Object.values(BLOCKS).map((spec) => spec.tag));

/** Throws BAD_VALUE naming the first value of a float block that is not finite (or negative, when `nonNegative`). */
function checkFinite(values: Float32Array, tag: string, cols: number, nonNegative: boolean): void {
  for (let i = 0; i < values.length; i++) {
    const value = values[i];
    if (Number.isFinite(value) && (!nonNegative || value >= 0)) continue;
    throw new SegmentDatabaseError('BAD_VALUE', `block ${tag} row ${Math.floor(i / cols)} column ${i % cols} is ${value}, not a finite number${nonNegative ? ' ≥ 0' : ''}; rebuild it with npm run build:segments`);
  }
}

/**
 * Reads segments.bin. Works in Node and in a Web Worker: ArrayBuffer in, typed-array views
 * out; the big blocks are not copied. (A Uint8Array whose byteOffset is not a multiple of 8,
 * e.g. a small pooled Node Buffer, is copied once to align the views.)
 * Checks magic, version, the skeleton, every block's type, shape and bounds against the
 * buffer (each block listed once), the consistency of the ranges, and the float values the
 * synthesis relies on (limits, priors: finite); throws SegmentDatabaseError with a stable code.
 */
export function readSegmentDatabase(input: ArrayBuffer | Uint8Array): SegmentDatabase {
  let buffer: ArrayBuffer;
  let base = 0;
  let length: number;
  if (input instanceof Uint8Array) {
    if (input.byteOffset % BLOCK_ALIGNMENT !== 0) input = input.slice();
    buffer = input.buffer as ArrayBuffer;
    base = input.byteOffset;
    length = input.byteLength;
  } else {
    buffer = input;
    length = input.byteLength;
  }
  if (length < HEADER_BYTES) throw new SegmentDatabaseError('TRUNCATED', `segment database is ${length} bytes, shorter than its ${HEADER_BYTES}-byte header; rebuild it with npm run build:segments`);
  const bytes = new Uint8Array(buffer, base, length);
  const view = new DataView(buffer, base, length);
  const magic = String.fromCharCode(...bytes.subarray(0, 8));
  if (magic !== SEGMENTS_MAGIC) throw new SegmentDatabaseError('BAD_MAGIC', `not a segment database: starts with ${JSON.stringify(magic)}, expected "${SEGMENTS_MAGIC}"`);
  const version = view.getUint32(8, true);
  if (version !== SEGMENTS_VERSION) throw new SegmentDatabaseError('BAD_VERSION', `segment database version ${version} is not supported (this build reads version ${SEGMENTS_VERSION}); rebuild it with npm run build:segments`);
  const bones = view.getUint32(12, true);
  if (bones !== BONE_COUNT) throw new SegmentDatabaseError('BAD_SKELETON', `segment database has ${bones} bones, the canonical skeleton has ${BONE_COUNT}; rebuild it with npm run build:segments`);
  const blockCount = view.getUint32(16, true);
  if (blockCount > 64) throw new SegmentDatabaseError('BAD_BLOCK', `segment database declares ${blockCount} blocks; at most 64 are allowed`);
  if (HEADER_BYTES + blockCount * BLOCK_ENTRY_BYTES > length) throw new SegmentDatabaseError('TRUNCATED', `segment database block table (${blockCount} entries) runs past the end of the ${length}-byte buffer`);

  const found = new Map<string, { index: number; type: number; rows: number; cols: number; offset: number; bytes: number }>();
  for (let i = 0; i < blockCount; i++) {
    const at = HEADER_BYTES + i * BLOCK_ENTRY_BYTES;
    const tag = String.fromCharCode(...bytes.subarray(at, at + 4));
    // Two entries for one block would leave it to the reader which one counts; unknown tags are skipped whatever they repeat.
    const earlier = found.get(tag);
    if (earlier !== undefined && KNOWN_TAGS.has(tag)) throw new SegmentDatabaseError('BAD_BLOCK', `block table lists ${tag} twice (entries ${earlier.index} and ${i}); rebuild it with npm run build:segments`);
    found.set(tag, { index: i, type: view.getUint32(at + 4, true), rows: view.getUint32(at + 8, true), cols: view.getUint32(at + 12, true), offset: view.getUint32(at + 16, true), bytes: view.getUint32(at + 20, true) });
  }

  const views = {} as Record<BlockName, Uint8Array | Int16Array | Int32Array | Float32Array>;
  const rows = {} as Record<BlockName, number>;
  for (const name of Object.keys(BLOCKS) as BlockName[]) {
    const spec = BLOCKS[name];
    const entry = found.get(spec.tag);
    if (!entry && 'optional' in spec) continue;
    if (!entry) throw new SegmentDatabaseError('MISSING_BLOCK', `segment database has no ${spec.tag} block (${spec.what})`);
    if (entry.type !== spec.type) throw new SegmentDatabaseError('BAD_BLOCK', `block ${spec.tag} has element type ${entry.type}, expected ${spec.type}`);
    if (entry.cols !== spec.cols) throw new SegmentDatabaseError('BAD_BLOCK', `block ${spec.tag} has ${entry.cols} columns, expected ${spec.cols}`);
    const size = ELEMENT_SIZE[spec.type as ElementType];
    if (entry.bytes !== entry.rows * entry.cols * size) throw new SegmentDatabaseError('BAD_BLOCK', `block ${spec.tag} says ${entry.bytes} bytes for ${entry.rows} × ${entry.cols} elements of ${size} bytes`);
    if (entry.offset % BLOCK_ALIGNMENT !== 0) throw new SegmentDatabaseError('BAD_BLOCK', `block ${spec.tag} starts at ${entry.offset}, not on an ${BLOCK_ALIGNMENT}-byte boundary`);
    if (entry.offset + entry.bytes > length) throw new SegmentDatabaseError('TRUNCATED', `block ${spec.tag} (bytes ${entry.offset}–${entry.offset + entry.bytes}) runs past the end of the ${length}-byte buffer`);
    const count = entry.rows * entry.cols;
    const at = base + entry.offset;
    views[name] = spec.type === ELEMENT_I16 ? new Int16Array(buffer, at, count) : spec.type === ELEMENT_I32 ? new Int32Array(buffer, at, count) : spec.type === ELEMENT_F32 ? new Float32Array(buffer, at, count) : new Uint8Array(buffer, at, count);
    rows[name] = entry.rows;
    if ('rows' in spec && entry.rows !== spec.rows) throw new SegmentDatabaseError('BAD_BLOCK', `block ${spec.tag} has ${entry.rows} rows, expected ${spec.rows}`);
  }
  if ((views.meanLocal === undefined) !== (views.jumpLimits === undefined)) {
    throw new SegmentDatabaseError('BAD_BLOCK', `blocks ${BLOCKS.meanLocal.tag} and ${BLOCKS.jumpLimits.tag} (the reliability priors) come together or not at all; rebuild it with npm run build:segments`);
  }

  let meta: SegmentDatabaseMeta;
  try {
    meta = JSON.parse(new TextDecoder().decode(views.meta as Uint8Array)) as SegmentDatabaseMeta;
  } catch (error) {
    throw new SegmentDatabaseError('BAD_VALUE', `block META is not valid JSON (${(error as Error).message})`);
  }
  const frames = rows.rotations;
  const segments = rows.segmentRanges;
  const clips = rows.clipRanges;
  for (const name of ['rootPositions', 'contacts'] as const) {
    if (rows[name] !== frames) throw new SegmentDatabaseError('BAD_BLOCK', `block ${BLOCKS[name].tag} has ${rows[name]} rows, expected one per frame (${frames})`);
  }
  if (rows.segmentMeans !== segments) throw new SegmentDatabaseError('BAD_BLOCK', `block SEGM has ${rows.segmentMeans} rows, expected one per segment (${segments})`);
  if (rows.limits !== BONE_COUNT || rows.coverage !== BONE_COUNT) throw new SegmentDatabaseError('BAD_BLOCK', `blocks LIMT and DIRC need one row per bone (${BONE_COUNT})`);
  // JSON.parse accepts "null", numbers and arrays too: check for an object before reading fields.
  // JSON reads 1e400 as Infinity, so "a number" is not enough for fps.
  if (meta === null || typeof meta !== 'object' || !(Number.isFinite(meta.fps) && meta.fps > 0) || !Array.isArray(meta.clips) || meta.clips.length !== clips || !meta.clips.every((name) => typeof name === 'string')) {
    throw new SegmentDatabaseError('BAD_VALUE', `block META must give a finite fps > 0 and one name per clip (${clips})`);
  }
  if (clips === 0 || segments === 0) throw new SegmentDatabaseError('BAD_VALUE', `segment database has ${clips} clips and ${segments} segments, nothing to fill joints from; rebuild it with npm run build:segments`);
  const clipRanges = views.clipRanges as Int32Array;
  for (let c = 0; c < clips; c++) {
    const start = clipRanges[c * 2], stop = clipRanges[c * 2 + 1];
    if (!(start >= 0 && start < stop && stop <= frames)) throw new SegmentDatabaseError('BAD_VALUE', `clip ${c} has range [${start}, ${stop}) outside the ${frames} frames`);
  }
  const segmentRanges = views.segmentRanges as Int32Array;
  for (let s = 0; s < segments; s++) {
    const start = segmentRanges[s * 3], stop = segmentRanges[s * 3 + 1], clip = segmentRanges[s * 3 + 2];
    if (!(clip >= 0 && clip < clips && start >= clipRanges[clip * 2] && start < stop && stop <= clipRanges[clip * 2 + 1])) {
      throw new SegmentDatabaseError('BAD_VALUE', `segment ${s} has range [${start}, ${stop}) that is not inside its clip ${clip}`);
    }
  }
  // The synthesis reads these as rates, distances and rotations: NaN or a negative limit would silently switch a check off.
  checkFinite(views.limits as Float32Array, BLOCKS.limits.tag, 4, true);
  if (views.jumpLimits !== undefined) checkFinite(views.jumpLimits as Float32Array, BLOCKS.jumpLimits.tag, 1, true);
  if (views.meanLocal !== undefined) checkFinite(views.meanLocal as Float32Array, BLOCKS.meanLocal.tag, 4, false);
  return {
    meta,
    frames,
    segments,
    clips,
    fps: meta.fps,
    rotations: views.rotations as Uint8Array,
    rootPositions: views.rootPositions as Int16Array,
    contacts: views.contacts as Uint8Array,
    clipRanges,
    segmentRanges,
    segmentMeans: views.segmentMeans as Uint8Array,
    limits: views.limits as Float32Array,
    coverage: views.coverage as Uint8Array,
    ...(views.meanLocal === undefined ? {} : { meanLocal: views.meanLocal as Float32Array, jumpLimits: views.jumpLimits as Float32Array }),
  };
}
