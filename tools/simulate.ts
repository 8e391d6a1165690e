/**
 * npm run simulate -- --bvh CLIP.bvh [--bvh MORE.bvh ...] --scenario NAME --seed N --out FILE.skel.jsonl
 *                     [--people 1..6] [--cross] [--profile nite2|kinect1|kinect2|azure|webcam]
 *                     [--start SECONDS] [--duration SECONDS] [--distance METRES] [--rate FACTOR]
 *                     [--no-truth] [--fps-override FPS]
 * Turns motion-capture clips into what a Kinect + NiTE2 (or the tracker of another sensor
 * profile, docs/sensor-profiles.md) would report (skeleton-recording v1), with ground truth
 * unless --no-truth; with --people N, N people side by side who hide each other and swap ids
 * when they cross (tests/fixtures/README.md). Deterministic: the same command gives the same bytes.
 * Bad input exits with status 2 and one line saying what is wrong.
 */
import { mkdirSync, readFileSync, writeFileSync } from 'node:fs';
import { dirname, resolve } from 'node:path';
import { MotionImportError } from '../src/motion/MotionImportError';
import { describeRecording } from '../src/simulation/describeRecording';
import { parseSimulateArgs, SIMULATE_USAGE, type SimulateCommand } from '../src/simulation/parseSimulateArgs';
import { simulateFromBvh } from '../src/simulation/simulateFromBvh';
import { SimulationError } from '../src/simulation/SimulationError';

function fail(message: string): never {
  process.stderr.write(`simulate: ${message}\n`);
  process.exit(2);
}

function readBvh(path: string): string {
  try {
    return readFileSync(path, 'utf8');
  } catch (error) {
    const code = (error as NodeJS.ErrnoException).code;
    const reason = code === 'ENOENT' ? 'file not found' : code === 'EISDIR' ? 'it is a folder' : (error as Error).message;
    throw new SimulationError('INPUT_NOT_FOUND', `--bvh ${path}: cannot read it (${reason}); give the path of a .bvh file, e.g. ../shared/mocap/cmu/29_03.bvh`);
  }
}

function writeOutput(out: string, text: string): void {
  try {
    mkdirSync(dirname(out), { recursive: true });
    writeFileSync(out, text);
  } catch (error) {
    throw new SimulationError('OUTPUT_FAILED', `--out ${out}: cannot write it (${(error as Error).message}); give a writable path`);
  }
}

let command: SimulateCommand;
try {
  const parsed = parseSimulateArgs(process.argv.slice(2));
  if (parsed.kind === 'help') {
    process.stdout.write(SIMULATE_USAGE + '\n');
    process.exit(0);
  }
  command = parsed.command;
  const moreBvh = (command.moreBvh ?? []).map((path) => readBvh(resolve(path)));
  const { recording, text } = simulateFromBvh(command, readBvh(resolve(command.bvh)), moreBvh);
  const out = resolve(command.out);
  writeOutput(out, text);
  process.stderr.write(`simulate: ${out}: ${Buffer.byteLength(text)} bytes\n${describeRecording(recording)}\n`);
} catch (error) {
  // Input problems are the user's to fix (exit 2); anything else is a bug and keeps its stack.
  if (error instanceof SimulationError || error instanceof MotionImportError) fail(error.message);
  throw error;
}
