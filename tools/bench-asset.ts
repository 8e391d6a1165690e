/**
 * npm run bench:asset [-- --json] [--database FILE] [--frames N] [--runs N]
 *
 * Size and parse time of the segment database: the shipped public/segments.bin, and a synthetic
 * asset of --frames frames (default 1,000,000) made by tiling the shipped content (frames,
 * segments with offset ranges, clips) in memory, written with writeSegmentDatabase and parsed
 * with readSegmentDatabase. Parse times are the median of --runs runs after a warm-up.
 * With --json: one JSON object on stdout, nothing else (progress goes to stderr):
 *   {"frames", "bytes_per_frame", "parse_ms_per_100k_frames", "synthetic_1m": {"bytes_per_frame", "parse_ms"}}
 * Targets (docs/segments-format.md): parse < 20 ms per 100k frames; ≤ 150 bytes per stored frame.
 */
import { segmentBoxes } from '../src/database/buildSegmentDatabase';
import { readFileSync } from 'node:fs';
import { resolve } from 'node:path';
import { parseArgs } from 'node:util';
import { performance } from 'node:perf_hooks';
import { readSegmentDatabase } from '../src/database/readSegmentDatabase';
import { writeSegmentDatabase } from '../src/database/writeSegmentDatabase';
import { ROTATION_BYTES } from '../src/database/rotationCodec';
import type { SegmentDatabase, SegmentDatabaseContent } from '../src/database/SegmentDatabase';
import { BONE_COUNT } from '../src/skeleton/canonicalSkeleton';
import { DEFAULT_DATABASE } from './repoPaths';

/** Parse-time target, ms per 100,000 frames. */
const PARSE_TARGET_MS_PER_100K = 20;
/** Size budget, bytes per stored frame (all blocks together). */
const BYTES_PER_FRAME_BUDGET = 150;
const WARM_UP_RUNS = 5;

function fail(message: string): never {
  process.stderr.write(`bench-asset: ${message}\n`);
  process.exit(2);
}

function log(message: string): void {
  process.stderr.write(`bench-asset: ${message}\n`);
}

/** Median wall time (ms) of parsing `buffer`, after WARM_UP_RUNS parses that are not counted. */
function medianParseMs(buffer: ArrayBuffer, runs: number): number {
  for (let i = 0; i < WARM_UP_RUNS; i++) readSegmentDatabase(buffer);
  const times: number[] = [];
  for (let i = 0; i < runs; i++) {
    const start = performance.now();
    readSegmentDatabase(buffer);
    times.push(performance.now() - start);
  }
  times.sort((a, b) => a - b);
  return times[Math.floor(times.length / 2)];
}

/**
 * The shipped content repeated clip by clip until `targetFrames` frames; the last clip is cut
 * short (and its segments with it) so that the total is exactly `targetFrames`. Clip names get
 * the copy number so that META stays one name per clip, as a real database of that size would.
 */
function tileDatabase(source: SegmentDatabase, targetFrames: number): SegmentDatabaseContent {
  const rowBytes = BONE_COUNT * ROTATION_BYTES;
  const rotations = new Uint8Array(targetFrames * rowBytes);
  const rootPositions = new Int16Array(targetFrames * 3);
  const contacts = new Uint8Array(targetFrames);
  const clipRanges: number[] = [];
  const clipNames: string[] = [];
  const segmentRanges: number[] = [];
  const meanRows: Uint8Array[] = [];
  // Segments of each source clip (the builder writes them in clip order, but do not rely on it).
  const segmentsOfClip: number[][] = Array.from({ length: source.clips }, () => []);
  for (let s = 0; s < source.segments; s++) segmentsOfClip[source.segmentRanges[s * 3 + 2]].push(s);

  let total = 0;
  for (let copy = 0; total < targetFrames; copy++) {
    for (let c = 0; c < source.clips && total < targetFrames; c++) {
      const clipStart = source.clipRanges[c * 2];
      const frames = Math.min(source.clipRanges[c * 2 + 1] - clipStart, targetFrames - total);
      rotations.set(source.rotations.subarray(clipStart * rowBytes, (clipStart + frames) * rowBytes), total * rowBytes);
      rootPositions.set(source.rootPositions.subarray(clipStart * 3, (clipStart + frames) * 3), total * 3);
      contacts.set(source.contacts.subarray(clipStart, clipStart + frames), total);
      const clipIndex = clipNames.length;
      clipRanges.push(total, total + frames);
      clipNames.push(`${source.meta.clips[c]}#${copy}`);
      for (const s of segmentsOfClip[c]) {
        const start = source.segmentRanges[s * 3] - clipStart;
        if (start >= frames) break;
        const stop = Math.min(source.segmentRanges[s * 3 + 1] - clipStart, frames);
        segmentRanges.push(total + start, total + stop, clipIndex);
        meanRows.push(source.segmentMeans.subarray(s * rowBytes, (s + 1) * rowBytes));
      }
      total += frames;
    }
  }
  const segmentMeans = new Uint8Array(meanRows.length * rowBytes);
  meanRows.forEach((row, s) => segmentMeans.set(row, s * rowBytes));
  return {
    meta: { ...source.meta, clips: clipNames },
    rotations,
    rootPositions,
    contacts,
    clipRanges: Int32Array.from(clipRanges),
    segmentRanges: Int32Array.from(segmentRanges),
    segmentMeans,
    // Tiling shifts which segments share a box, so the boxes are rebuilt as the builder makes them.
    segmentBoxes: segmentBoxes(segmentMeans, meanRows.length),
    limits: source.limits.slice(),
    coverage: source.coverage.slice(),
  };
}

/** A copy of `bytes` in an ArrayBuffer of its own, as a worker receives it from fetch(). */
function ownBuffer(bytes: Uint8Array): ArrayBuffer {
  const buffer = new ArrayBuffer(bytes.byteLength);
  new Uint8Array(buffer).set(bytes);
  return buffer;
}

const { values } = parseArgs({
  options: {
    json: { type: 'boolean' },
    database: { type: 'string' },
    frames: { type: 'string' },
    runs: { type: 'string' },
    help: { type: 'boolean' },
  },
  strict: true,
});
if (values.help) {
  process.stdout.write('usage: npm run bench:asset -- [--json] [--database FILE] [--frames N] [--runs N]\n');
  process.exit(0);
}
const databasePath = resolve(values.database ?? DEFAULT_DATABASE);
const syntheticFrames = values.frames === undefined ? 1_000_000 : Number(values.frames);
if (!(Number.isInteger(syntheticFrames) && syntheticFrames > 0)) fail(`--frames ${values.frames}: expected a whole number of frames > 0`);
const runs = values.runs === undefined ? 21 : Number(values.runs);
if (!(Number.isInteger(runs) && runs > 0)) fail(`--runs ${values.runs}: expected a whole number > 0`);

let shippedBytes: Uint8Array;
try {
  shippedBytes = new Uint8Array(readFileSync(databasePath));
} catch (error) {
  fail(`cannot read ${databasePath} (${(error as Error).message}); build it with npm run build:segments`);
}
const shippedBuffer = ownBuffer(shippedBytes);
// A corrupt asset ends the bench with the reader's own error (code and message), not a number.
// The first parse runs before the JIT has compiled the reader: it is what a page load pays.
let coldStart = performance.now();
const shipped = readSegmentDatabase(shippedBuffer);
log(`${databasePath}: ${shipped.frames} frames, ${shipped.segments} segments, ${shipped.clips} clips, ${shippedBytes.byteLength} bytes; first parse ${(performance.now() - coldStart).toFixed(3)} ms`);
const shippedParseMs = medianParseMs(shippedBuffer, runs);
log(`shipped: median parse ${shippedParseMs.toFixed(3)} ms over ${runs} runs`);

log(`tiling the shipped content to ${syntheticFrames} frames`);
const syntheticBytes = writeSegmentDatabase(tileDatabase(shipped, syntheticFrames));
const syntheticBuffer = ownBuffer(syntheticBytes);
coldStart = performance.now();
const synthetic = readSegmentDatabase(syntheticBuffer);
log(`synthetic: ${synthetic.frames} frames, ${synthetic.segments} segments, ${synthetic.clips} clips, ${syntheticBytes.byteLength} bytes; first parse ${(performance.now() - coldStart).toFixed(3)} ms`);
const syntheticParseMs = medianParseMs(syntheticBuffer, runs);
log(`synthetic: median parse ${syntheticParseMs.toFixed(3)} ms over ${runs} runs`);

const round = (value: number, digits: number) => Number(value.toFixed(digits));
const result = {
  frames: shipped.frames,
  bytes_per_frame: round(shippedBytes.byteLength / shipped.frames, 2),
  parse_ms_per_100k_frames: round((shippedParseMs / shipped.frames) * 100_000, 4),
  synthetic_1m: {
    bytes_per_frame: round(syntheticBytes.byteLength / synthetic.frames, 2),
    parse_ms: round(syntheticParseMs, 4),
  },
};

if (values.json) {
  process.stdout.write(JSON.stringify(result) + '\n');
} else {
  const syntheticPer100k = (syntheticParseMs / synthetic.frames) * 100_000;
  const verdict = (ok: boolean) => (ok ? 'within target' : 'OVER TARGET');
  const lines = [
    `segments.bin (${databasePath})`,
    `  ${shipped.frames} frames, ${shipped.segments} segments, ${shippedBytes.byteLength} bytes: ${result.bytes_per_frame} bytes per frame (budget ${BYTES_PER_FRAME_BUDGET}: ${verdict(result.bytes_per_frame <= BYTES_PER_FRAME_BUDGET)})`,
    `  parse ${shippedParseMs.toFixed(3)} ms (median of ${runs}): ${result.parse_ms_per_100k_frames} ms per 100k frames (target < ${PARSE_TARGET_MS_PER_100K}: ${verdict(result.parse_ms_per_100k_frames < PARSE_TARGET_MS_PER_100K)})`,
    `synthetic asset, the shipped content tiled to ${synthetic.frames} frames`,
    `  ${synthetic.segments} segments, ${syntheticBytes.byteLength} bytes: ${result.synthetic_1m.bytes_per_frame} bytes per frame (budget ${BYTES_PER_FRAME_BUDGET}: ${verdict(result.synthetic_1m.bytes_per_frame <= BYTES_PER_FRAME_BUDGET)})`,
    `  parse ${syntheticParseMs.toFixed(3)} ms (median of ${runs}): ${syntheticPer100k.toFixed(4)} ms per 100k frames (target < ${PARSE_TARGET_MS_PER_100K}: ${verdict(syntheticPer100k < PARSE_TARGET_MS_PER_100K)})`,
  ];
  process.stdout.write(lines.join('\n') + '\n');
}
