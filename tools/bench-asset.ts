/**
 * npm run bench:asset [-- --json] [--database FILE] [--frames N] [--runs N]
 *
 * Size and load time of the segment database: the shipped public/segments.bin, and a varied
 * database of --frames frames (default 1,000,000) in which no two segments are the same
 * (varySegmentDatabase, with its reliability priors stored as build:segments stores them).
 *
 * load_ms is what a synthesis worker spends between having the bytes of segments.bin and its
 * first pose: readSegmentDatabase on the bytes, new SynthesisPipeline (the k-d tree of the k-NN
 * search, the reliability priors — read from the file or computed —, the coverage distances,
 * the connection search's window) and the first processFrame (a first k-NN search and segment
 * choice), as SynthesisWorkerHandler does for `init` and its first `frame`. Each run is a fresh
 * Node process, so nothing of this code is compiled or cached yet, as in a new worker: the
 * process loads its modules and the file (untimed; the worker's download is not counted), then
 * times those three steps. The first frame is a recorded one (the 30th frame of a simulated
 * take, prepared by the parent). What a fresh process does not reproduce: the OS has the file
 * in its page cache (the worker gets the bytes from fetch in memory as well), and a browser's
 * JIT tiers differ from Node's. The median of --runs runs (default 5) is reported.
 * Size is what the file holds: bytes per stored frame, all blocks together.
 * With --json: one JSON object on stdout, nothing else (progress goes to stderr):
 *   {"frames", "bytes_per_frame", "load_ms": {"shipped", "varied_1m"}, "varied_1m": {"frames", "segments", "bytes_per_frame"}}
 * Targets (docs/segments-format.md): ≤ 150 bytes per stored frame; load ≤ 100 ms for the
 * shipped database and ≤ 1.5 s for the varied 1,000,000 frames.
 */
import { spawnSync } from 'node:child_process';
import { mkdtempSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';
import { parseArgs } from 'node:util';
import { performance } from 'node:perf_hooks';
import { readSegmentDatabase } from '../src/database/readSegmentDatabase';
import { writeSegmentDatabase } from '../src/database/writeSegmentDatabase';
import { varySegmentDatabase } from '../src/database/varySegmentDatabase';
import type { SegmentDatabase, SegmentDatabaseContent } from '../src/database/SegmentDatabase';
import { importBvh } from '../src/motion/bvhImport';
import type { RecordedUser } from '../src/recording/recordingTypes';
import { simulateRecording } from '../src/simulation/simulateRecording';
import { computeReliabilityPriors } from '../src/synthesis/reliability/reliabilityPriors';
import { SynthesisPipeline } from '../src/synthesis/SynthesisPipeline';
import { createSensorFrame, sensorFrameFromUser } from '../src/synthesis/sensorFrame';
import { DEFAULT_BVH_FOLDER, DEFAULT_DATABASE } from './repoPaths';
import { percentile } from '../src/math/statistics';

/** Size budget, bytes per stored frame (all blocks together). */
const BYTES_PER_FRAME_BUDGET = 150;
/** Load targets, ms: the shipped database, and the varied one of 1,000,000 frames. */
const LOAD_TARGET_SHIPPED_MS = 100;
const LOAD_TARGET_1M_MS = 1500;
/** Seed of the varied database: the same bytes every run. */
const VARIED_SEED = 1;

function fail(message: string): never {
  process.stderr.write(`bench-asset: ${message}\n`);
  process.exit(2);
}

function log(message: string): void {
  process.stderr.write(`bench-asset: ${message}\n`);
}

/** A copy of `bytes` in an ArrayBuffer of its own, as a worker receives it from fetch(). */
function ownBuffer(bytes: Uint8Array): ArrayBuffer {
  const buffer = new ArrayBuffer(bytes.byteLength);
  new Uint8Array(buffer).set(bytes);
  return buffer;
}

interface LoadTimes {
  read_ms: number;
  pipeline_ms: number;
  first_frame_ms: number;
  total_ms: number;
}

/**
 * The timed part of one load, run in a fresh process (--load-once FILE --first-frame JSON):
 * read, pipeline, first frame, as the worker does them. Prints LoadTimes as JSON on stdout.
 */
function loadOnce(file: string, firstFrame: string): void {
  const buffer = ownBuffer(readFileSync(file));
  const user = JSON.parse(readFileSync(firstFrame, 'utf8')) as RecordedUser | null;
  const frame = createSensorFrame();
  const started = performance.now();
  const database = readSegmentDatabase(buffer);
  const read = performance.now();
  const pipeline = new SynthesisPipeline(database);
  const built = performance.now();
  sensorFrameFromUser(user, frame);
  pipeline.processFrame(frame, 0);
  const posed = performance.now();
  const times: LoadTimes = { read_ms: read - started, pipeline_ms: built - read, first_frame_ms: posed - built, total_ms: posed - started };
  process.stdout.write(JSON.stringify(times) + '\n');
}

/** Median LoadTimes of `runs` fresh processes loading `file`. */
function medianLoad(file: string, firstFrame: string, runs: number, label: string): LoadTimes {
  const script = fileURLToPath(import.meta.url);
  const all: LoadTimes[] = [];
  for (let run = 0; run < runs; run++) {
    // process.execArgv carries the TypeScript loader this process was started with (tsx).
    const child = spawnSync(process.execPath, [...process.execArgv, script, '--load-once', file, '--first-frame', firstFrame], { encoding: 'utf8', maxBuffer: 1 << 20 });
    if (child.status !== 0) fail(`${label}: the load run failed (exit ${child.status}): ${child.stderr.trim()}`);
    all.push(JSON.parse(child.stdout.trim().split('\n').pop()!) as LoadTimes);
  }
  const median = (key: keyof LoadTimes) => percentile(all.map((t) => t[key]).sort((a, b) => a - b), 0.5) ?? Number.NaN;
  const times: LoadTimes = { read_ms: median('read_ms'), pipeline_ms: median('pipeline_ms'), first_frame_ms: median('first_frame_ms'), total_ms: median('total_ms') };
  const totals = all.map((t) => t.total_ms.toFixed(1)).join(', ');
  log(`${label}: load ${times.total_ms.toFixed(1)} ms (median of ${runs} fresh processes: ${totals}); read ${times.read_ms.toFixed(1)}, pipeline ${times.pipeline_ms.toFixed(1)}, first frame ${times.first_frame_ms.toFixed(1)} ms`);
  return times;
}

/** A recorded first frame with a user in it, for the load runs (the 30th of a simulated take). */
function firstFrameUser(): RecordedUser | null {
  const { clip } = importBvh(readFileSync(resolve(DEFAULT_BVH_FOLDER, '14_25.bvh'), 'utf8'), { name: '14_25' });
  const frames = simulateRecording(clip, { scenario: 'mixed', seed: 11, includeTruth: false }).frames;
  return frames[Math.min(29, frames.length - 1)].users[0] ?? null;
}

function contentOf(database: SegmentDatabase): SegmentDatabaseContent {
  return { meta: database.meta, rotations: database.rotations, rootPositions: database.rootPositions, contacts: database.contacts, clipRanges: database.clipRanges, segmentRanges: database.segmentRanges, segmentMeans: database.segmentMeans, limits: database.limits, coverage: database.coverage };
}

const { values } = parseArgs({
  options: {
    json: { type: 'boolean' },
    database: { type: 'string' },
    frames: { type: 'string' },
    runs: { type: 'string' },
    help: { type: 'boolean' },
    'load-once': { type: 'string' },
    'first-frame': { type: 'string' },
  },
  strict: true,
});
if (values['load-once'] !== undefined) {
  loadOnce(values['load-once'], values['first-frame'] ?? fail('--load-once needs --first-frame'));
  process.exit(0);
}
if (values.help) {
  process.stdout.write('usage: npm run bench:asset -- [--json] [--database FILE] [--frames N] [--runs N]\n');
  process.exit(0);
}
const databasePath = resolve(values.database ?? DEFAULT_DATABASE);
const variedFrames = values.frames === undefined ? 1_000_000 : Number(values.frames);
if (!(Number.isInteger(variedFrames) && variedFrames > 0)) fail(`--frames ${values.frames}: expected a whole number of frames > 0`);
const runs = values.runs === undefined ? 5 : Number(values.runs);
if (!(Number.isInteger(runs) && runs > 0)) fail(`--runs ${values.runs}: expected a whole number > 0`);

let shippedBytes: Uint8Array;
try {
  shippedBytes = new Uint8Array(readFileSync(databasePath));
} catch (error) {
  fail(`cannot read ${databasePath} (${(error as Error).message}); build it with npm run build:segments`);
}
// A corrupt asset ends the bench with the reader's own error (code and message), not a number.
const shipped = readSegmentDatabase(ownBuffer(shippedBytes));
log(`${databasePath}: ${shipped.frames} frames, ${shipped.segments} segments, ${shipped.clips} clips, ${shippedBytes.byteLength} bytes`);

const scratch = mkdtempSync(join(tmpdir(), 'hoten-bench-asset-'));
try {
  const firstFrame = join(scratch, 'first-frame.json');
  writeFileSync(firstFrame, JSON.stringify(firstFrameUser()));
  const shippedLoad = medianLoad(databasePath, firstFrame, runs, 'shipped');

  log(`building a varied database of ${variedFrames} frames from the shipped clips (about 2 minutes for 1,000,000)`);
  const started = performance.now();
  const { content } = varySegmentDatabase(contentOf(shipped), variedFrames, VARIED_SEED);
  const priors = computeReliabilityPriors(readSegmentDatabase(writeSegmentDatabase(content)));
  const variedBytes = writeSegmentDatabase({ ...content, meanLocal: priors.meanLocal, jumpLimits: priors.jumpLimits });
  const varied = readSegmentDatabase(ownBuffer(variedBytes));
  log(`varied: ${varied.frames} frames, ${varied.segments} segments, ${varied.clips} clips, ${variedBytes.byteLength} bytes; built in ${((performance.now() - started) / 1000).toFixed(1)} s`);
  const variedFile = join(scratch, 'varied.bin');
  writeFileSync(variedFile, variedBytes);
  const variedLoad = medianLoad(variedFile, firstFrame, runs, 'varied');

  const round = (value: number, digits: number) => Number(value.toFixed(digits));
  const result = {
    frames: shipped.frames,
    bytes_per_frame: round(shippedBytes.byteLength / shipped.frames, 2),
    load_ms: { shipped: round(shippedLoad.total_ms, 1), varied_1m: round(variedLoad.total_ms, 1) },
    varied_1m: { frames: varied.frames, segments: varied.segments, bytes_per_frame: round(variedBytes.byteLength / varied.frames, 2) },
  };

  if (values.json) {
    process.stdout.write(JSON.stringify(result) + '\n');
  } else {
    const verdict = (ok: boolean) => (ok ? 'within target' : 'OVER TARGET');
    const lines = [
      `segments.bin (${databasePath})`,
      `  ${shipped.frames} frames, ${shipped.segments} segments, ${shippedBytes.byteLength} bytes: ${result.bytes_per_frame} bytes per frame (budget ${BYTES_PER_FRAME_BUDGET}: ${verdict(result.bytes_per_frame <= BYTES_PER_FRAME_BUDGET)})`,
      `  load ${result.load_ms.shipped} ms (median of ${runs} fresh processes; target ≤ ${LOAD_TARGET_SHIPPED_MS}: ${verdict(result.load_ms.shipped <= LOAD_TARGET_SHIPPED_MS)})`,
      `varied database of ${varied.frames} frames`,
      `  ${varied.segments} segments, ${variedBytes.byteLength} bytes: ${result.varied_1m.bytes_per_frame} bytes per frame (budget ${BYTES_PER_FRAME_BUDGET}: ${verdict(result.varied_1m.bytes_per_frame <= BYTES_PER_FRAME_BUDGET)})`,
      `  load ${result.load_ms.varied_1m} ms (median of ${runs} fresh processes; target ≤ ${LOAD_TARGET_1M_MS}: ${verdict(result.load_ms.varied_1m <= LOAD_TARGET_1M_MS)})`,
    ];
    process.stdout.write(lines.join('\n') + '\n');
  }
} finally {
  rmSync(scratch, { recursive: true, force: true });
}
