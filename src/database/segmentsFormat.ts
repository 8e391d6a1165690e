import { BONE_COUNT } from '../skeleton/canonicalSkeleton';
import { SENSOR_JOINT_COUNT } from '../skeleton/sensorJoints';
import { ROTATION_BYTES } from './rotationCodec';

/**
 * Layout of public/segments.bin (docs/segments-format.md has the full description).
 *
 * All numbers little-endian.
 *   header (24 bytes): magic "HOTENSEG" (8 bytes) · u32 version · u32 bone count · u32 block count · u32 reserved (0)
 *   block table: block count × 24 bytes: u32 tag (4 ASCII chars) · u32 element type · u32 rows · u32 cols ·
 *                u32 byte offset (from the start of the file, a multiple of 8) · u32 byte length (= rows × cols × element size)
 *   blocks: raw rows × cols elements, each block starting on an 8-byte boundary (zero padding between).
 */
export const SEGMENTS_MAGIC = 'HOTENSEG';
/** 2: the SBOX block (boxes over consecutive segments, which the search stopped reading) is gone. */
export const SEGMENTS_VERSION = 2;
export const HEADER_BYTES = 24;
export const BLOCK_ENTRY_BYTES = 24;
export const BLOCK_ALIGNMENT = 8;
/** Side of the octahedral direction-coverage grid per bone (DIRC block). */
export const COVERAGE_GRID = 16;

export const ELEMENT_U8 = 1;
export const ELEMENT_I16 = 2;
export const ELEMENT_I32 = 3;
export const ELEMENT_F32 = 4;
export type ElementType = typeof ELEMENT_U8 | typeof ELEMENT_I16 | typeof ELEMENT_I32 | typeof ELEMENT_F32;
export const ELEMENT_SIZE: Readonly<Record<ElementType, number>> = { 1: 1, 2: 2, 3: 4, 4: 4 };

/** Each block's tag, element type and expected column count (null: free, e.g. text). */
export interface BlockSpec {
  readonly tag: string;
  readonly type: ElementType;
  readonly cols: number | null;
  readonly what: string;
  /** Rows the block must have (absent: set by other blocks, checked by the reader). */
  readonly rows?: number;
  /** May be absent: the reader leaves the field undefined (what it holds is then computed at load). */
  readonly optional?: true;
}

export const BLOCKS = {
  rotations: { tag: 'ROTQ', type: ELEMENT_U8, cols: BONE_COUNT * ROTATION_BYTES, what: 'frames × bones local rotations, 5-byte packed (hips: world)' },
  rootPositions: { tag: 'ROOT', type: ELEMENT_I16, cols: 3, what: 'frames × root position, mm (x, z relative to the clip start; y above the floor)' },
  contacts: { tag: 'CONT', type: ELEMENT_U8, cols: 1, what: 'frames × foot contact bits (1 left, 2 right)' },
  clipRanges: { tag: 'CLIP', type: ELEMENT_I32, cols: 2, what: 'clips × [start, stop) frame range' },
  segmentRanges: { tag: 'SEGR', type: ELEMENT_I32, cols: 3, what: 'segments × [start, stop) frame range, clip index' },
  segmentMeans: { tag: 'SEGM', type: ELEMENT_U8, cols: BONE_COUNT * ROTATION_BYTES, what: 'segments × bones time-averaged body-space rotation, packed' },
  limits: { tag: 'LIMT', type: ELEMENT_F32, cols: 4, what: 'bones × [p99.9 angular speed rad/s, p99.9 angular acceleration rad/s², max speed, max acceleration]' },
  coverage: { tag: 'DIRC', type: ELEMENT_U8, cols: COVERAGE_GRID * COVERAGE_GRID, what: 'bones × octahedral grid of the bone direction in its parent frame: frames seen (saturating at 255)' },
  meta: { tag: 'META', type: ELEMENT_U8, cols: 1, what: 'UTF-8 JSON: clip names, fps, thresholds, codec' },
  meanLocal: { tag: 'PRML', type: ELEMENT_F32, cols: 4, rows: BONE_COUNT, optional: true, what: 'bones × time-averaged local rotation x, y, z, w (the clavicles; identity for the other bones): a reliability prior' },
  jumpLimits: { tag: 'PRJL', type: ELEMENT_F32, cols: 1, rows: SENSOR_JOINT_COUNT, optional: true, what: 'sensor joints × p99.9 one-frame displacement relative to the body centre, metres: a reliability prior' },
} as const satisfies Record<string, BlockSpec>;

export type BlockName = keyof typeof BLOCKS;

/** The JSON of the META block. */
export interface SegmentDatabaseMeta {
  fps: number;
  clips: string[];
  thresholds: { gThreshold: number; tThreshold: number };
  rotationCodec: 'smallest-three-12bit';
  rootUnits: 'mm';
  bones: readonly string[];
}
