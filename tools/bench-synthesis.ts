/**
 * npm run bench [-- --json] [--seconds S] [--database FILE]
 * Per-frame time of reliability + synthesis (the worker's per-frame work, SynthesisPipeline)
 * over a long simulated recording (the mixed-failure scenario on three clips, looped; timing
 * does not depend on which), for three kinds of database:
 *   shipped  public/segments.bin (or --database FILE);
 *   copies   whole copies of it (tileSegmentDatabase) to about 10×, 100× its size and
 *            1,000,000 frames. Every copy of a segment has the same mean, so the k-d tree puts
 *            them in one leaf and a search is hardly harder than on the shipped database: this
 *            is a floor, not what a real database of that size costs;
 *   varied   about 200,000 and 1,000,000 frames in which no two segments are the same
 *            (varySegmentDatabase: each copy of a clip mirrored or not, time-warped 0.8–1.25×,
 *            turned, small rotation offsets per bone, then built as build:segments builds,
 *            reliability priors stored), so the search has the work a real database gives it.
 * Each database is timed over --seconds seconds of frames (default 120: 3,600 frames, run as
 * fast as they go) after a warm-up pass over the recording. The frames that choose a new segment
 * (k-NN search, then the connection cost; about one in five) make the p99; `select_*` are over
 * those frames alone. `growth` fits ms = a · (frames / 1e6)^b by least squares on log ms against
 * log frames over the shipped and the varied databases: b is how the cost grows with the
 * database (1 linear, 0 flat). With --json, one JSON object on stdout:
 *   {"databases": [{"kind", "frames", "segments", "median_ms", "p99_ms", "select_median_ms",
 *    "select_p99_ms", "selections"}, ...], "growth": {"median_ms": {"a", "b"}, "p99_ms": {...},
 *    "select_median_ms": {...}}}
 * (shipped first), and "people": {"1": {"median_ms", "p99_ms"}, "6": {...}}: the time of one
 * frame for all its people together (PeopleSynthesis, a pipeline per person, as the worker
 * runs them) on the shipped database, each person the same recording started at another frame
 * and standing elsewhere. Logs go to stderr. Building the varied databases takes about 2 minutes.
 */
import { readFileSync } from 'node:fs';
import { resolve } from 'node:path';
import { parseArgs } from 'node:util';
import { readSegmentDatabase } from '../src/database/readSegmentDatabase';
import { writeSegmentDatabase } from '../src/database/writeSegmentDatabase';
import { tileSegmentDatabase } from '../src/database/tileSegmentDatabase';
import { varySegmentDatabase } from '../src/database/varySegmentDatabase';
import type { SegmentDatabase, SegmentDatabaseContent } from '../src/database/SegmentDatabase';
import { importBvh } from '../src/motion/bvhImport';
import { simulateRecording } from '../src/simulation/simulateRecording';
import { computeReliabilityPriors } from '../src/synthesis/reliability/reliabilityPriors';
import { SynthesisPipeline } from '../src/synthesis/SynthesisPipeline';
import { PeopleSynthesis } from '../src/synthesis/PeopleSynthesis';
import { Synthesizer } from '../src/synthesis/Synthesizer';
import { createSensorFrame, sensorFrameFromUser } from '../src/synthesis/sensorFrame';
import type { RecordedFrame, RecordedUser } from '../src/recording/recordingTypes';
import { DEFAULT_BVH_FOLDER, DEFAULT_DATABASE } from './repoPaths';
import { percentile } from '../src/math/statistics';

type Kind = 'shipped' | 'copies' | 'varied';

interface Measurement {
  kind: Kind;
  frames: number;
  segments: number;
  median_ms: number;
  p99_ms: number;
  select_median_ms: number;
  select_p99_ms: number;
  selections: number;
}

const { values } = parseArgs({ options: { json: { type: 'boolean' }, seconds: { type: 'string' }, database: { type: 'string' } } });
const log = (message: string) => process.stderr.write(`bench: ${message}\n`);
const seconds = values.seconds ? Number(values.seconds) : 120;
if (!(seconds > 0)) {
  process.stderr.write(`bench: --seconds ${values.seconds}: expected a positive number\n`);
  process.exit(2);
}
const VARIED_FRAMES = [200_000, 1_000_000];
/** Seed of the varied databases: the same bytes every run. */
const VARIED_SEED = 1;

function recordingFrames(): RecordedFrame[] {
  const frames: RecordedFrame[] = [];
  for (const [clip, seed] of [['14_25', 11], ['29_03', 12], ['14_31', 13]] as const) {
    const { clip: canonical } = importBvh(readFileSync(resolve(DEFAULT_BVH_FOLDER, `${clip}.bvh`), 'utf8'), { name: clip });
    frames.push(...simulateRecording(canonical, { scenario: 'mixed', seed, includeTruth: false }).frames);
  }
  return frames;
}

function contentOf(database: SegmentDatabase): SegmentDatabaseContent {
  return { meta: database.meta, rotations: database.rotations, rootPositions: database.rootPositions, contacts: database.contacts, clipRanges: database.clipRanges, segmentRanges: database.segmentRanges, segmentMeans: database.segmentMeans, limits: database.limits, coverage: database.coverage };
}

/** A varied database as build:segments would ship it: with its reliability priors, written and read back. */
function variedDatabase(shipped: SegmentDatabase, frames: number): SegmentDatabase {
  const started = performance.now();
  const { content } = varySegmentDatabase(contentOf(shipped), frames, VARIED_SEED);
  const priors = computeReliabilityPriors(readSegmentDatabase(writeSegmentDatabase(content)));
  const database = readSegmentDatabase(writeSegmentDatabase({ ...content, meanLocal: priors.meanLocal, jumpLimits: priors.jumpLimits }));
  log(`built the varied database of ${frames} frames in ${((performance.now() - started) / 1000).toFixed(1)} s`);
  return database;
}

function quantile(sorted: Float64Array, p: number): number {
  return percentile(sorted, p) ?? 0;
}

function measure(kind: Kind, database: SegmentDatabase, recording: RecordedFrame[]): Measurement {
  const pipeline = new SynthesisPipeline(database);
  const synthesizer = pipeline.filler as Synthesizer;
  const frame = createSensorFrame();
  const total = Math.round(seconds * 30);
  const times = new Float64Array(total);
  const selected = new Uint8Array(total);
  // Warm-up: one pass over the whole recording, so the JIT has compiled the hot path, the segment
  // choice included (a few seconds of frames left the first database's p99 several times too high).
  for (let i = 0; i < recording.length; i++) {
    sensorFrameFromUser(recording[i].users[0] ?? null, frame);
    pipeline.processFrame(frame, recording[i].t);
  }
  pipeline.reset();
  let t = 0;
  for (let i = 0; i < total; i++) {
    const recorded = recording[i % recording.length];
    sensorFrameFromUser(recorded.users[0] ?? null, frame);
    t += 1000 / 30;
    const selections = synthesizer.selections;
    const started = performance.now();
    pipeline.processFrame(frame, t);
    times[i] = performance.now() - started;
    selected[i] = synthesizer.selections !== selections ? 1 : 0;
  }
  const selectionTimes = Float64Array.from(times.filter((_, i) => selected[i] === 1)).sort();
  times.sort();
  const round = (x: number) => Number(x.toFixed(4));
  return {
    kind,
    frames: database.frames,
    segments: database.segments,
    median_ms: round(quantile(times, 0.5)),
    p99_ms: round(quantile(times, 0.99)),
    select_median_ms: round(quantile(selectionTimes, 0.5)),
    select_p99_ms: round(quantile(selectionTimes, 0.99)),
    selections: selectionTimes.length,
  };
}

/** Person k of a crowd: the recording's user `k * 211` frames on, 0.9 m further to the side per person. */
function crowdUser(recording: RecordedFrame[], i: number, k: number): RecordedUser {
  const user = recording[(i + k * 211) % recording.length].users[0];
  return { id: k + 1, state: user.state, joints: user.joints.map((j) => (j === null ? null : [j[0] + 900 * k, ...j.slice(1)] as RecordedUser['joints'][number])) };
}

/** Per-frame time of `count` people together on one database (the worker's PeopleSynthesis). */
function measurePeople(database: SegmentDatabase, recording: RecordedFrame[], count: number): { median_ms: number; p99_ms: number } {
  const total = Math.round(seconds * 30);
  const frames = Array.from({ length: recording.length }, (_, i) => Array.from({ length: count }, (_, k) => crowdUser(recording, i, k)));
  const warmUp = new PeopleSynthesis(database);
  for (let i = 0; i < recording.length; i++) warmUp.processFrame(frames[i], recording[i].t);
  const people = new PeopleSynthesis(database);
  const times = new Float64Array(total);
  let t = 0;
  for (let i = 0; i < total; i++) {
    t += 1000 / 30;
    const users = frames[i % frames.length];
    const started = performance.now();
    people.processFrame(users, t);
    times[i] = performance.now() - started;
  }
  times.sort();
  return { median_ms: Number(quantile(times, 0.5).toFixed(4)), p99_ms: Number(quantile(times, 0.99).toFixed(4)) };
}

/** Least-squares fit of log y = log a + b · log(frames / 1e6). */
function powerLaw(points: readonly { frames: number; y: number }[]): { a: number; b: number } {
  const xs = points.map((p) => Math.log(p.frames / 1e6));
  const ys = points.map((p) => Math.log(p.y));
  const mx = xs.reduce((s, x) => s + x, 0) / xs.length;
  const my = ys.reduce((s, y) => s + y, 0) / ys.length;
  let sxy = 0;
  let sxx = 0;
  xs.forEach((x, i) => {
    sxy += (x - mx) * (ys[i] - my);
    sxx += (x - mx) * (x - mx);
  });
  const b = sxx > 0 ? sxy / sxx : 0;
  return { a: Number(Math.exp(my - b * mx).toFixed(4)), b: Number(b.toFixed(3)) };
}

const shipped = readSegmentDatabase(new Uint8Array(readFileSync(resolve(values.database ?? DEFAULT_DATABASE))));
log(`simulating the recording (${seconds} s of frames, looping)`);
const recording = recordingFrames();
const plan: { kind: Kind; make: () => SegmentDatabase }[] = [
  { kind: 'shipped', make: () => shipped },
  ...[shipped.frames * 10, shipped.frames * 100, 1_000_000].map((target) => ({ kind: 'copies' as const, make: () => readSegmentDatabase(writeSegmentDatabase(tileSegmentDatabase(contentOf(shipped), target))) })),
  ...VARIED_FRAMES.map((target) => ({ kind: 'varied' as const, make: () => variedDatabase(shipped, target) })),
];
const people: Record<string, { median_ms: number; p99_ms: number }> = {};
for (const count of [1, 6]) {
  people[String(count)] = measurePeople(shipped, recording, count);
  log(`${count} ${count === 1 ? 'person' : 'people'} on the shipped database: ${JSON.stringify(people[String(count)])}`);
}
const results: Measurement[] = [];
for (const { kind, make } of plan) {
  const database = make();
  log(`${kind} database of ${database.frames} frames, ${database.segments} segments`);
  results.push(measure(kind, database, recording));
  log(JSON.stringify(results[results.length - 1]));
}
const fitted = results.filter((r) => r.kind !== 'copies');
const growth = {
  median_ms: powerLaw(fitted.map((r) => ({ frames: r.frames, y: r.median_ms }))),
  p99_ms: powerLaw(fitted.map((r) => ({ frames: r.frames, y: r.p99_ms }))),
  select_median_ms: powerLaw(fitted.map((r) => ({ frames: r.frames, y: r.select_median_ms }))),
};
const output = { databases: results, growth, people };
if (values.json) process.stdout.write(JSON.stringify(output) + '\n');
else {
  for (const r of results) process.stdout.write(`${r.kind.padEnd(8)}${String(r.frames).padStart(9)} frames: median ${r.median_ms} ms, p99 ${r.p99_ms} ms per frame; frames that choose a segment: median ${r.select_median_ms}, p99 ${r.select_p99_ms} ms\n`);
  for (const [name, fit] of Object.entries(growth)) process.stdout.write(`growth of ${name}: ${fit.a} · (frames / 1e6)^${fit.b}\n`);
  for (const [count, time] of Object.entries(people)) process.stdout.write(`${count} ${count === '1' ? 'person' : 'people'} per frame: median ${time.median_ms} ms, p99 ${time.p99_ms} ms\n`);
}
