import { readFileSync } from 'node:fs';
import { resolve } from 'node:path';
import { describe, expect, it } from 'vitest';
import { readSegmentDatabase } from '../../src/database/readSegmentDatabase';
import type { SegmentDatabase } from '../../src/database/SegmentDatabase';
import { SegmentDatabaseError, type SegmentDatabaseErrorCode } from '../../src/database/SegmentDatabaseError';
import { BLOCK_ENTRY_BYTES, BLOCKS, ELEMENT_SIZE, type ElementType, HEADER_BYTES } from '../../src/database/segmentsFormat';
import { writeSegmentDatabase } from '../../src/database/writeSegmentDatabase';
import { ROTATION_BYTES } from '../../src/database/rotationCodec';
import { parseRecordingText } from '../../src/recording/parseRecordingLine';
import type { Rng } from '../../src/math/rng';
import { BONE_COUNT } from '../../src/skeleton/canonicalSkeleton';
import { SENSOR_JOINT_COUNT } from '../../src/skeleton/sensorJoints';
import { createSensorFrame, sensorFrameFromUser, type SensorFrame } from '../../src/synthesis/sensorFrame';
import { SynthesisPipeline } from '../../src/synthesis/SynthesisPipeline';
import { smallContent } from '../database/smallDatabase';
import {
  type ByteEditor,
  caseIndices,
  caseLabel,
  caseRng,
  createByteEditor,
  describeFindings,
  EDGE_U32,
  elapsed,
  externalBytes,
  flipBits,
  type FuzzFinding,
  memoryGrowth,
  MIB,
  mutateJsonText,
  nestedArrays,
  notCodedError,
  ONLY_CASE,
  settledMemory,
  startTiming,
} from './fuzzKit';

/**
 * Fuzzes readSegmentDatabase with the shipped public/segments.bin and a small database built in
 * code (with and without the optional prior blocks): truncations at every block boundary, bit
 * flips, block table fields set to edge values and to lengths whose product wraps 2^32, blocks
 * swapped, moved and duplicated, META rewritten, ranges and limits corrupted. Every case must
 * read as a consistent database or throw SegmentDatabaseError with a documented code, without
 * allocating more than its input, and quickly.
 */

const CASES = 12_000;
/** Accepted small databases that also drive the synthesis for a few frames (it must start and give finite poses). */
const PIPELINE_CHECKS = 100;

const CODES: Readonly<Record<SegmentDatabaseErrorCode, true>> = { BAD_MAGIC: true, BAD_VERSION: true, TRUNCATED: true, BAD_BLOCK: true, MISSING_BLOCK: true, BAD_SKELETON: true, BAD_VALUE: true };
const CODE_LIST = Object.keys(CODES);

interface BlockEntry {
  readonly tag: string;
  /** Byte offset of the entry in the table. */
  readonly at: number;
  readonly type: number;
  readonly rows: number;
  readonly cols: number;
  readonly offset: number;
  readonly bytes: number;
}

interface Base {
  readonly name: string;
  readonly bytes: Uint8Array;
  readonly pristine: Uint8Array;
  readonly entries: readonly BlockEntry[];
  /** Offsets worth cutting at: the header, the table, each block's start and end, ±1. */
  readonly cuts: readonly number[];
}

function tableOf(bytes: Uint8Array): BlockEntry[] {
  const view = new DataView(bytes.buffer, bytes.byteOffset, bytes.byteLength);
  const entries: BlockEntry[] = [];
  for (let i = 0; i < view.getUint32(16, true); i++) {
    const at = HEADER_BYTES + i * BLOCK_ENTRY_BYTES;
    entries.push({
      tag: String.fromCharCode(...bytes.subarray(at, at + 4)),
      at,
      type: view.getUint32(at + 4, true),
      rows: view.getUint32(at + 8, true),
      cols: view.getUint32(at + 12, true),
      offset: view.getUint32(at + 16, true),
      bytes: view.getUint32(at + 20, true),
    });
  }
  return entries;
}

function makeBase(name: string, source: Uint8Array): Base {
  // A copy of its own: aligned, and the original stays to compare against.
  const bytes = new Uint8Array(source);
  const entries = tableOf(bytes);
  const marks = [0, 8, 12, 16, 20, HEADER_BYTES, HEADER_BYTES + entries.length * BLOCK_ENTRY_BYTES, bytes.length];
  for (const entry of entries) marks.push(entry.at, entry.offset, entry.offset + entry.bytes);
  const cuts = [...new Set(marks.flatMap((mark) => [mark - 1, mark, mark + 1]).filter((cut) => cut >= 0 && cut < bytes.length))];
  return { name, bytes, pristine: new Uint8Array(source), entries, cuts };
}

const shippedFile = readFileSync(resolve(__dirname, '../../public/segments.bin'));
const content = smallContent();
const meanLocal = new Float32Array(BONE_COUNT * 4).map((_, i) => (i % 4 === 3 ? 1 : 0));
const jumpLimits = new Float32Array(SENSOR_JOINT_COUNT).fill(0.03);
const BASES: readonly Base[] = [
  makeBase('shipped', shippedFile),
  makeBase('small', writeSegmentDatabase(content)),
  makeBase('small+priors', writeSegmentDatabase({ ...content, meanLocal, jumpLimits })),
];

/** META texts longer than any META block: deeply nested, and 50,000 clip names. */
const LONG_META: readonly string[] = [`{"fps":30,"clips":${nestedArrays(20_000)}}`, `{"fps":30,"clips":[${'"x",'.repeat(50_000)}"x"]}`];

/** Recorded frames to drive the synthesis with: three tracked, then seven with an arm at pc 0, which the segments must fill. */
const SENSOR_FRAMES: ReadonlyArray<{ frame: SensorFrame; t: number }> = parseRecordingText(readFileSync(resolve(__dirname, '../fixtures/occluded-arm.skel.jsonl'), 'utf8'))
  .frames.slice(26, 36)
  .map((recorded) => {
    const frame = createSensorFrame();
    sensorFrameFromUser(recorded.users[0] ?? null, frame);
    return { frame, t: recorded.t };
  });

/** Null when the synthesis starts from the database and gives finite poses for a few frames; else what went wrong. */
function synthesisProblem(database: SegmentDatabase): string | null {
  try {
    const pipeline = new SynthesisPipeline(database);
    for (const { frame, t } of SENSOR_FRAMES) {
      const output = pipeline.processFrame(frame, t);
      if (!output.rotations.every(Number.isFinite) || !output.rootPosition.every(Number.isFinite)) return `the synthesis gave a pose that is not finite at t = ${t}`;
    }
    return null;
  } catch (error) {
    return `the synthesis failed on it: ${String(error).slice(0, 200)}`;
  }
}

const FIELDS = ['type', 'rows', 'cols', 'offset', 'bytes'] as const;
const FIELD_OFFSET: Readonly<Record<(typeof FIELDS)[number], number>> = { type: 4, rows: 8, cols: 12, offset: 16, bytes: 20 };

function specOf(tag: string): (typeof BLOCKS)[keyof typeof BLOCKS] | undefined {
  return Object.values(BLOCKS).find((spec) => spec.tag === tag);
}

/** One attack on the base's bytes (through the editor); returns what it did, and the length to read. */
function attack(base: Base, editor: ByteEditor, rng: Rng): { what: string; length: number } {
  const { entries } = base;
  const length = base.bytes.length;
  const entry = rng.pick(entries);
  const kind = rng.int(0, 16);
  switch (kind) {
    case 0: {
      const cut = rng.next() < 0.8 ? rng.pick(base.cuts) : rng.int(0, length - 1);
      return { what: `truncated to ${cut} bytes`, length: cut };
    }
    case 1: {
      const bits = rng.int(1, 8);
      flipBits(editor, rng, bits, 0, rng.next() < 0.6 ? HEADER_BYTES + entries.length * BLOCK_ENTRY_BYTES : length);
      return { what: `${bits} bits flipped`, length };
    }
    case 2:
    case 3: {
      const field = rng.pick(FIELDS);
      const current = (entry as unknown as Record<string, number>)[field];
      const value = rng.next() < 0.6 ? rng.pick(EDGE_U32) : (current + rng.pick([-8, -4, -1, 1, 4, 8, 2 ** 31, 2 ** 32 - 1])) >>> 0;
      editor.setU32(entry.at + FIELD_OFFSET[field], value);
      return { what: `${entry.tag}.${field} = ${value}`, length };
    }
    case 4: {
      // rows × cols × size wraps 2^32 to a small number; bytes is set to the wrapped value.
      const size = ELEMENT_SIZE[entry.type as ElementType] ?? 1;
      const rows = (Math.ceil(2 ** 32 / (entry.cols * size)) + rng.int(0, 3)) >>> 0;
      const wrapped = (rows * entry.cols * size) % 2 ** 32;
      editor.setU32(entry.at + 8, rows);
      editor.setU32(entry.at + 20, wrapped);
      return { what: `${entry.tag} rows = ${rows}, bytes = ${wrapped} (the product wrapped)`, length };
    }
    case 5: {
      editor.setU32(entry.at + 8, 0xffffffff);
      editor.setU32(entry.at + 20, rng.pick([0xffffffff, 0xfffffffe, entry.bytes]));
      return { what: `${entry.tag} rows = 0xffffffff`, length };
    }
    case 6: {
      // Blocks out of order: two entries trade their data (offset, rows, bytes) but keep their tags.
      const other = rng.pick(entries);
      for (const field of ['rows', 'offset', 'bytes'] as const) {
        editor.setU32(entry.at + FIELD_OFFSET[field], other[field]);
        editor.setU32(other.at + FIELD_OFFSET[field], entry[field]);
      }
      return { what: `${entry.tag} and ${other.tag} swapped their data`, length };
    }
    case 7: {
      // The table reordered: two whole entries swapped (the reader finds blocks by tag, so this must still read).
      const other = rng.pick(entries);
      const saved = base.bytes.slice(entry.at, entry.at + BLOCK_ENTRY_BYTES);
      editor.copy(other.at, entry.at, BLOCK_ENTRY_BYTES);
      editor.write(other.at, saved);
      return { what: `table entries ${entry.tag} and ${other.tag} swapped`, length };
    }
    case 8: {
      // A duplicated block: one entry copied over another, or appended as one more entry (over the first block's bytes).
      const other = rng.pick(entries);
      const append = rng.next() < 0.5;
      const to = append ? HEADER_BYTES + entries.length * BLOCK_ENTRY_BYTES : other.at;
      editor.copy(entry.at, to, BLOCK_ENTRY_BYTES);
      if (append) editor.setU32(16, entries.length + 1);
      return { what: append ? `${entry.tag} entry appended a second time` : `${entry.tag} entry copied over ${other.tag}`, length };
    }
    case 9: {
      const field = rng.pick([8, 12, 16, 20]);
      const value = rng.pick(EDGE_U32);
      editor.setU32(field, value);
      return { what: `header u32 at ${field} = ${value}`, length };
    }
    case 10:
    case 11: {
      // META rewritten: mutated JSON text (same length, padded) or a long text placed over ROTQ and pointed to.
      const meta = entries.find((e) => e.tag === BLOCKS.meta.tag)!;
      const original = new TextDecoder().decode(base.bytes.subarray(meta.offset, meta.offset + meta.bytes));
      const text = kind === 10 ? mutateMeta(original, rng) : rng.pick([...LONG_META, original.replace('"fps":30', `"fps":${rng.pick(['1e400', '-1', '0', '1e-400', '"30"', 'null'])}`)]);
      const encoded = new TextEncoder().encode(text);
      const rotations = entries.find((e) => e.tag === BLOCKS.rotations.tag)!;
      if (encoded.length <= meta.bytes) {
        editor.write(meta.offset, encoded);
        editor.write(meta.offset + encoded.length, new Uint8Array(meta.bytes - encoded.length).fill(0x20));
      } else {
        const room = Math.min(encoded.length, rotations.bytes);
        editor.write(rotations.offset, encoded.subarray(0, room));
        editor.setU32(meta.at + 8, room);
        editor.setU32(meta.at + 16, rotations.offset);
        editor.setU32(meta.at + 20, room);
      }
      return { what: `META = ${JSON.stringify(text.slice(0, 60))}… (${encoded.length} bytes)`, length };
    }
    case 12: {
      // A clip or segment range value corrupted.
      const tag = rng.pick([BLOCKS.clipRanges.tag, BLOCKS.segmentRanges.tag]);
      const target = entries.find((e) => e.tag === tag)!;
      const index = rng.int(0, Math.max(0, target.bytes / 4 - 1));
      const value = rng.pick([-1, 0, 1, 2 ** 31 - 1, -(2 ** 31), 99, 100, 101, 219, 220, 221, 19_775, 19_776, rng.int(-5, 300)]);
      editor.setU32(target.offset + index * 4, value >>> 0);
      return { what: `${target.tag}[${index}] = ${value}`, length };
    }
    case 13: {
      // Values the synthesis reads as numbers: limits and priors set to NaN, ±Infinity or a negative.
      const floats = entries.filter((e) => e.type === 4);
      const target = rng.pick(floats);
      const index = rng.int(0, target.bytes / 4 - 1);
      const value = rng.pick([Number.NaN, Number.POSITIVE_INFINITY, Number.NEGATIVE_INFINITY, -1, -0, 3.4e38]);
      const scratch = new DataView(new ArrayBuffer(4));
      scratch.setFloat32(0, value, true);
      editor.setU32(target.offset + index * 4, scratch.getUint32(0, true));
      return { what: `${target.tag}[${index}] = ${value}`, length };
    }
    case 14: {
      // A run of random bytes somewhere.
      const at = rng.int(0, length - 1);
      const run = rng.int(1, 64);
      editor.write(at, Array.from({ length: run }, () => rng.int(0, 255)));
      return { what: `${run} random bytes at ${at}`, length };
    }
    case 15: {
      // Emptied: every per-frame, per-clip and per-segment block has no rows, and META names no clips.
      const emptied: string[] = [BLOCKS.rotations, BLOCKS.rootPositions, BLOCKS.contacts, BLOCKS.clipRanges, BLOCKS.segmentRanges, BLOCKS.segmentMeans].map((spec) => spec.tag);
      for (const e of entries) {
        if (!emptied.includes(e.tag)) continue;
        editor.setU32(e.at + 8, 0);
        editor.setU32(e.at + 20, 0);
      }
      const meta = entries.find((e) => e.tag === BLOCKS.meta.tag)!;
      const text = new TextEncoder().encode('{"fps":30,"clips":[]}');
      editor.write(meta.offset, text);
      editor.setU32(meta.at + 8, text.length);
      editor.setU32(meta.at + 20, text.length);
      return { what: 'emptied: no frames, clips or segments', length };
    }
    default: {
      const first = attack(base, editor, rng);
      const second = attack(base, editor, rng);
      return { what: `${first.what}; ${second.what}`, length: Math.min(first.length, second.length) };
    }
  }
}

function mutateMeta(original: string, rng: Rng): string {
  let text = original;
  for (let k = rng.int(1, 3); k > 0; k--) text = mutateJsonText(text, rng);
  return text;
}

/** What is wrong with a database the reader accepted, or null when it is consistent. */
function inconsistency(database: SegmentDatabase, input: Uint8Array): string | null {
  const { frames, segments, clips } = database;
  const expected: Array<[string, number, number]> = [
    ['rotations', database.rotations.length, frames * BONE_COUNT * ROTATION_BYTES],
    ['rootPositions', database.rootPositions.length, frames * 3],
    ['contacts', database.contacts.length, frames],
    ['clipRanges', database.clipRanges.length, clips * 2],
    ['segmentRanges', database.segmentRanges.length, segments * 3],
    ['segmentMeans', database.segmentMeans.length, segments * BONE_COUNT * ROTATION_BYTES],
    ['limits', database.limits.length, BONE_COUNT * 4],
    ['coverage', database.coverage.length, BONE_COUNT * 256],
  ];
  for (const [name, actual, wanted] of expected) if (actual !== wanted) return `${name} has ${actual} values, expected ${wanted}`;
  for (const array of [database.rotations, database.rootPositions, database.contacts, database.clipRanges, database.segmentRanges, database.segmentMeans, database.limits, database.coverage]) {
    if (array.buffer !== input.buffer || array.byteOffset + array.byteLength > input.byteOffset + input.byteLength) return 'a block view lies outside the input';
  }
  if (!(Number.isFinite(database.fps) && database.fps > 0)) return `fps is ${database.fps}`;
  if (clips < 1 || segments < 1) return `${clips} clips and ${segments} segments: nothing to fill joints from`;
  const tags = tableOf(input).map((entry) => entry.tag).filter((tag) => specOf(tag) !== undefined);
  if (new Set(tags).size !== tags.length) return `the block table lists a block twice (${tags.join(' ')})`;
  if (!database.meta.clips.every((name) => typeof name === 'string')) return 'a clip name is not a string';
  for (let c = 0; c < clips; c++) {
    const start = database.clipRanges[c * 2];
    const stop = database.clipRanges[c * 2 + 1];
    if (!(start >= 0 && start < stop && stop <= frames)) return `clip ${c} is [${start}, ${stop})`;
  }
  for (let s = 0; s < segments; s++) {
    const [start, stop, clip] = database.segmentRanges.subarray(s * 3, s * 3 + 3);
    if (!(clip >= 0 && clip < clips && start >= database.clipRanges[clip * 2] && start < stop && stop <= database.clipRanges[clip * 2 + 1])) return `segment ${s} is [${start}, ${stop}) in clip ${clip}`;
  }
  if (!database.limits.every((value) => Number.isFinite(value) && value >= 0)) return 'a LIMT value is not a finite number ≥ 0';
  if (database.jumpLimits !== undefined && !database.jumpLimits.every((value) => Number.isFinite(value) && value >= 0)) return 'a PRJL value is not a finite number ≥ 0';
  if (database.meanLocal !== undefined && !database.meanLocal.every(Number.isFinite)) return 'a PRML value is not finite';
  return null;
}

describe('readSegmentDatabase under fuzzing', () => {
  it(`must read or refuse with a documented code each of ${CASES.toLocaleString('en')} corrupted databases, quickly and without allocating what they declare`, async () => {
    const findings: FuzzFinding[] = [];
    const editors = BASES.map((base) => createByteEditor(base.bytes));
    const outcomes = new Map<string, number>();
    let pipelineChecks = 0;
    let slowest = { ms: 0, label: '' };
    let largestAllocation = { bytes: 0, label: '' };
    const before = await settledMemory();
    const started = startTiming();

    const indices = caseIndices(CASES);
    for (const index of indices) {
      const rng = caseRng('segments', index);
      const baseIndex = rng.pick([0, 1, 2], [1, 2, 1]);
      const base = BASES[baseIndex];
      const editor = editors[baseIndex];
      const { what, length } = attack(base, editor, rng);
      const label = caseLabel('segments', index, `${base.name}: ${what}`);
      // A few cases read through an unaligned Uint8Array, which the reader copies once.
      const unaligned = rng.next() < 0.02;
      let input = base.bytes.subarray(0, Math.max(0, length));
      if (unaligned) {
        const padded = new Uint8Array(input.length + 3);
        padded.set(input, 3);
        input = padded.subarray(3);
      }
      const buffersBefore = externalBytes();
      const caseStarted = performance.now();
      let database: SegmentDatabase | undefined;
      try {
        database = readSegmentDatabase(input);
        outcomes.set('read', (outcomes.get('read') ?? 0) + 1);
      } catch (error) {
        const problem = notCodedError(error, SegmentDatabaseError, CODE_LIST);
        if (problem !== null) findings.push({ label, problem });
        else outcomes.set((error as SegmentDatabaseError).code, (outcomes.get((error as SegmentDatabaseError).code) ?? 0) + 1);
      }
      const ms = performance.now() - caseStarted;
      const allocated = externalBytes() - buffersBefore - (unaligned ? input.length + 3 : 0);
      if (ms > slowest.ms) slowest = { ms, label };
      if (allocated > largestAllocation.bytes) largestAllocation = { bytes: allocated, label };
      if (database !== undefined) {
        const problem = unaligned ? null : inconsistency(database, input);
        if (problem !== null) findings.push({ label, problem: `read, but ${problem}` });
        else if (base.name !== 'shipped' && pipelineChecks < PIPELINE_CHECKS) {
          pipelineChecks++;
          const synthesis = synthesisProblem(database);
          if (synthesis !== null) findings.push({ label, problem: `read, but ${synthesis}` });
        }
      }
      editor.undo();
    }

    const time = elapsed(started);
    const after = await settledMemory();
    console.log(
      `segments fuzz: ${indices.length} cases in ${time}; outcomes ${JSON.stringify(Object.fromEntries(outcomes))}; ${pipelineChecks} accepted databases started the synthesis; ` +
        `slowest case ${slowest.ms.toFixed(1)} ms (${slowest.label}); largest allocation in one case ${(largestAllocation.bytes / MIB).toFixed(2)} MiB; ` +
        memoryGrowth(before, after),
    );
    expect(findings.length, describeFindings(findings)).toBe(0);
    // The inputs were edited in place and restored: the reader wrote nothing into them.
    for (const base of BASES) expect(Buffer.compare(base.bytes, base.pristine), `${base.name} changed`).toBe(0);
    // Every kind of outcome happened: the attacks reach the checks they aim at.
    if (ONLY_CASE === undefined) for (const code of ['read', ...CODE_LIST]) expect(outcomes.get(code) ?? 0, `no case ended in ${code}`).toBeGreaterThan(0);
    expect(slowest.ms, `slowest: ${slowest.label}`).toBeLessThan(1000);
    // Views, not copies: no case allocated anything near a declared length (up to 4 GiB).
    expect(largestAllocation.bytes, `largest: ${largestAllocation.label}`).toBeLessThan(8 * MIB);
    expect(after.heapUsed - before.heapUsed).toBeLessThan(16 * MIB);
    expect(after.arrayBuffers - before.arrayBuffers).toBeLessThan(8 * MIB);
    expect(after.peakRss - before.peakRss).toBeLessThan(256 * MIB);
  });
});
