/**
 * npm run build:segments [-- --bvh DIR] [--out FILE] [--exclude A,B] [--fps NAME=FPS ...]
 *                           [--g METRES] [--T FRAMES] [--drop-tpose auto|yes|no] [--sweep] [--json]
 * Builds the segment database from a folder of BVH files (default ../shared/mocap/cmu) into
 * public/segments.bin (deterministic: same input, same bytes) and prints a summary.
 */
import { mkdirSync, writeFileSync } from 'node:fs';
import { dirname, resolve } from 'node:path';
import { parseArgs } from 'node:util';
import { loadBvhFolder } from '../src/motion/loadBvhFolder';
import { buildSegmentDatabase } from '../src/database/buildSegmentDatabase';
import { writeSegmentDatabase } from '../src/database/writeSegmentDatabase';
import { computeReliabilityPriors } from '../src/synthesis/reliability/reliabilityPriors';
import { readSegmentDatabase } from '../src/database/readSegmentDatabase';
import { summarizeDatabase } from '../src/database/summarizeDatabase';
import { measureQuantisationError } from '../src/database/measureQuantisationError';
import { DEFAULT_THRESHOLDS } from '../src/motion/segmentation';
import { DEFAULT_BVH_FOLDER, DEFAULT_DATABASE } from './repoPaths';

function fail(message: string): never {
  process.stderr.write(`build-segments: ${message}\n`);
  process.exit(2);
}

const { values } = parseArgs({
  options: {
    bvh: { type: 'string' },
    out: { type: 'string' },
    exclude: { type: 'string' },
    fps: { type: 'string', multiple: true },
    g: { type: 'string' },
    T: { type: 'string' },
    'drop-tpose': { type: 'string' },
    sweep: { type: 'boolean' },
    json: { type: 'boolean' },
    help: { type: 'boolean' },
  },
  strict: true,
});
if (values.help) {
  process.stdout.write('usage: npm run build:segments -- [--bvh DIR] [--out FILE] [--exclude CLIP,CLIP] [--fps CLIP=FPS] [--g METRES] [--T FRAMES] [--drop-tpose auto|yes|no] [--sweep] [--json]\n');
  process.exit(0);
}
const folder = resolve(values.bvh ?? DEFAULT_BVH_FOLDER);
const out = resolve(values.out ?? DEFAULT_DATABASE);
const fpsOverrides: Record<string, number> = {};
for (const item of values.fps ?? []) {
  const match = /^([^=]+)=(\d+(?:\.\d+)?)$/.exec(item);
  if (!match) fail(`--fps ${item}: expected CLIP=FPS, e.g. --fps 01_01=60`);
  fpsOverrides[match[1]] = Number(match[2]);
}
const dropOption = values['drop-tpose'] ?? 'auto';
if (!['auto', 'yes', 'no'].includes(dropOption)) fail(`--drop-tpose ${dropOption}: expected auto, yes or no`);
const thresholds = {
  gThreshold: values.g === undefined ? DEFAULT_THRESHOLDS.gThreshold : Number(values.g),
  tThreshold: values.T === undefined ? DEFAULT_THRESHOLDS.tThreshold : Number(values.T),
};
if (!(thresholds.gThreshold > 0)) fail(`--g ${values.g}: expected a positive number of metres`);
if (!(Number.isInteger(thresholds.tThreshold) && thresholds.tThreshold >= 2)) fail(`--T ${values.T}: expected a whole number of frames ≥ 2`);

let imported;
try {
  imported = loadBvhFolder(folder, {
    exclude: values.exclude ? values.exclude.split(',').map((name) => name.trim()).filter(Boolean) : [],
    fpsOverrides,
    dropTPose: dropOption === 'auto' ? 'auto' : dropOption === 'yes',
  });
} catch (error) {
  fail((error as Error).message);
}
const clips = imported.map((result) => result.clip);
process.stderr.write(`build-segments: imported ${clips.length} clips from ${folder}\n`);

if (values.sweep) {
  // Segment lengths for a grid of thresholds: how the defaults were chosen (docs/segments-format.md).
  const rows = [];
  for (const g of [0.5, 1, 1.5, 2, 3, 4]) {
    for (const T of [15, 30, 60]) {
      const summary = summarizeDatabase(buildSegmentDatabase(clips, { gThreshold: g, tThreshold: T }));
      rows.push({ g, T, segments: summary.segments, median: summary.segmentLength.median, mean: Number(summary.segmentLength.mean.toFixed(1)) });
    }
  }
  process.stdout.write(JSON.stringify({ sweep: rows }) + '\n');
  process.exit(0);
}

const built = buildSegmentDatabase(clips, thresholds);
// The reliability priors are stored too, so a page does not compute them at every start.
const priors = computeReliabilityPriors(readSegmentDatabase(writeSegmentDatabase(built)));
const content = { ...built, meanLocal: priors.meanLocal, jumpLimits: priors.jumpLimits };
const bytes = writeSegmentDatabase(content);
mkdirSync(dirname(out), { recursive: true });
writeFileSync(out, bytes);
const database = readSegmentDatabase(bytes);
const summary = {
  ...summarizeDatabase(content),
  thresholds,
  droppedTPoseFrames: imported.filter((result) => result.droppedTPose).map((result) => result.clip.name),
  bytes: bytes.byteLength,
  bytesPerFrame: Number((bytes.byteLength / database.frames).toFixed(2)),
  maxQuantisationErrorDeg: Number(measureQuantisationError(clips, database).toFixed(4)),
  out,
};
if (values.json) {
  process.stdout.write(JSON.stringify(summary) + '\n');
} else {
  const lines = [
    `segments.bin: ${summary.bytes} bytes, ${summary.bytesPerFrame} bytes per frame → ${out}`,
    `clips ${summary.clips}, frames ${summary.frames} (${summary.seconds.toFixed(1)} s at ${content.meta.fps} fps), segments ${summary.segments}`,
    `thresholds g = ${thresholds.gThreshold} m, T = ${thresholds.tThreshold} frames; segment length min ${summary.segmentLength.min}, median ${summary.segmentLength.median}, mean ${summary.segmentLength.mean.toFixed(1)}, max ${summary.segmentLength.max}`,
    'length histogram (frames: segments):',
    ...Object.entries(summary.histogram).map(([bin, count]) => `  ${bin.padStart(7)}: ${count}`),
    `worst rotation quantisation error: ${summary.maxQuantisationErrorDeg}°`,
  ];
  process.stdout.write(lines.join('\n') + '\n');
}
