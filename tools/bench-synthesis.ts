/**
 * npm run bench [-- --json] [--seconds S] [--database FILE]
 * Per-frame time of reliability + synthesis (the worker's per-frame work, SynthesisPipeline)
 * over a long simulated recording (the mixed-failure scenario on clips held out of nothing —
 * timing does not depend on it), for the shipped database and for tiled synthetic databases of
 * about 10×, 100× its size and 1,000,000 frames. Prints one JSON object with --json:
 *   {"databases": [{"frames": n, "median_ms": a, "p99_ms": b}, ...]} (shipped first). Logs go to stderr.
 */
import { readFileSync } from 'node:fs';
import { resolve } from 'node:path';
import { parseArgs } from 'node:util';
import { readSegmentDatabase } from '../src/database/readSegmentDatabase';
import { writeSegmentDatabase } from '../src/database/writeSegmentDatabase';
import { tileSegmentDatabase } from '../src/database/tileSegmentDatabase';
import type { SegmentDatabase, SegmentDatabaseContent } from '../src/database/SegmentDatabase';
import { importBvh } from '../src/motion/bvhImport';
import { simulateRecording } from '../src/simulation/simulateRecording';
import { SynthesisPipeline } from '../src/synthesis/SynthesisPipeline';
import { createSensorFrame, sensorFrameFromUser } from '../src/synthesis/sensorFrame';
import type { RecordedFrame } from '../src/recording/recordingTypes';
import { DEFAULT_BVH_FOLDER, DEFAULT_DATABASE } from './repoPaths';

const { values } = parseArgs({ options: { json: { type: 'boolean' }, seconds: { type: 'string' }, database: { type: 'string' } } });
const log = (message: string) => process.stderr.write(`bench: ${message}\n`);
const seconds = values.seconds ? Number(values.seconds) : 120;
if (!(seconds > 0)) {
  process.stderr.write(`bench: --seconds ${values.seconds}: expected a positive number\n`);
  process.exit(2);
}

function recordingFrames(): RecordedFrame[] {
  const frames: RecordedFrame[] = [];
  for (const [clip, seed] of [['14_25', 11], ['29_03', 12], ['14_31', 13]] as const) {
    const { clip: canonical } = importBvh(readFileSync(resolve(DEFAULT_BVH_FOLDER, `${clip}.bvh`), 'utf8'), { name: clip });
    frames.push(...simulateRecording(canonical, { scenario: 'mixed', seed, includeTruth: false }).frames);
  }
  return frames;
}

function contentOf(database: SegmentDatabase): SegmentDatabaseContent {
  return { meta: database.meta, rotations: database.rotations, rootPositions: database.rootPositions, contacts: database.contacts, clipRanges: database.clipRanges, segmentRanges: database.segmentRanges, segmentMeans: database.segmentMeans, segmentBoxes: database.segmentBoxes, limits: database.limits, coverage: database.coverage };
}

function measure(database: SegmentDatabase, recording: RecordedFrame[]): { frames: number; median_ms: number; p99_ms: number } {
  const pipeline = new SynthesisPipeline(database);
  const frame = createSensorFrame();
  const total = Math.round(seconds * 30);
  const times = new Float64Array(total);
  // Warm-up: one pass over a few seconds, so the JIT has compiled the hot path.
  for (let i = 0; i < 300; i++) {
    sensorFrameFromUser(recording[i % recording.length].users[0] ?? null, frame);
    pipeline.processFrame(frame, recording[i % recording.length].t);
  }
  pipeline.reset();
  let t = 0;
  for (let i = 0; i < total; i++) {
    const recorded = recording[i % recording.length];
    sensorFrameFromUser(recorded.users[0] ?? null, frame);
    t += 1000 / 30;
    const started = performance.now();
    pipeline.processFrame(frame, t);
    times[i] = performance.now() - started;
  }
  times.sort();
  const round = (x: number) => Number(x.toFixed(4));
  return { frames: database.frames, median_ms: round(times[Math.floor(total / 2)]), p99_ms: round(times[Math.min(total - 1, Math.floor(total * 0.99))]) };
}

const shipped = readSegmentDatabase(new Uint8Array(readFileSync(resolve(values.database ?? DEFAULT_DATABASE))));
log(`simulating the recording (${seconds} s of frames, looping)`);
const recording = recordingFrames();
const results = [];
for (const target of [0, shipped.frames * 10, shipped.frames * 100, 1_000_000]) {
  const database = target === 0 ? shipped : readSegmentDatabase(writeSegmentDatabase(tileSegmentDatabase(contentOf(shipped), target)));
  log(`database of ${database.frames} frames, ${database.segments} segments`);
  results.push(measure(database, recording));
  log(JSON.stringify(results[results.length - 1]));
}
const output = { databases: results };
if (values.json) process.stdout.write(JSON.stringify(output) + '\n');
else for (const r of results) process.stdout.write(`${String(r.frames).padStart(9)} frames: median ${r.median_ms} ms, p99 ${r.p99_ms} ms per frame\n`);
