import { createHash } from 'node:crypto';
import { execFile } from 'node:child_process';
import { existsSync } from 'node:fs';
import { mkdir, readdir, readFile, rename, stat, writeFile } from 'node:fs/promises';
import { join, resolve } from 'node:path';
import { promisify } from 'node:util';
import { importBvh } from '../motion/bvhImport';
import { formatSimulatedRecording } from '../simulation/formatSimulatedRecording';
import { DEFAULT_SENSOR_PROFILE, type SensorProfileName } from '../simulation/sensorProfiles';
import { simulateRecording } from '../simulation/simulateRecording';
import type { FillerKind } from '../synthesis/SynthesisPipeline';
import type { ReliabilityOptions } from '../synthesis/reliability/reliabilityOptions';
import { evaluateFilesWithTimes, loadDatabase } from './evaluationCommand';
import { percentile } from '../math/statistics';
import type { EvaluationReport } from './evaluationReport';
import { applyFamilyScenario, FAMILY_SEED_OFFSET, isFamilyScenario } from './heldoutFamilies';
import type { RecordedFrame } from '../recording/recordingTypes';

/**
 * The held-out evaluation (`npm run eval:heldout`): the clips of people left out of the
 * evaluation database, simulated in every failure scenario with fixed seeds, for one or more
 * sensor profiles, scored by the evaluation. Every profile uses the same seeds, so the same
 * person, placement, noise and failures appear in each: the profiles differ only in where the
 * tracker puts the joints and what it reports. Everything generated is cached under the cache
 * folder, keyed by a hash of its inputs (the BVH files, the database and simulator sources), so
 * a second run only evaluates.
 */

/** Clips held out of the evaluation database (never in it; the eval-* fixtures come from them). */
export const HELD_OUT_CLIPS: readonly string[] = Object.freeze(['29_03', '14_25', '14_31', '16_15']);
/** Scenarios scored, in report order. */
export const HELD_OUT_SCENARIOS: readonly string[] = Object.freeze(['clean', 'occlusion', 'interference', 'backwards-legs', 'jumps', 'swap', 'mixed', 'privacy', 'privacy-arm-failures']);
/** Longest window simulated per clip, seconds (shorter clips are used whole). */
export const HELD_OUT_SECONDS = 25;
/** Seed base of the reported evaluation (other bases give independent recordings, for tuning). */
export const HELD_OUT_SEED_BASE = 1000;
/** Seed of clip c in scenario s: fixed, different for every pair. */
export function heldOutSeed(scenarioIndex: number, clipIndex: number, base = HELD_OUT_SEED_BASE): number {
  return base + 10 * scenarioIndex + clipIndex;
}

/** What to run: which scenarios, which seeds, which sensor profiles, which pipeline. */
export interface HeldOutSettings {
  readonly filler: FillerKind;
  readonly reliability: Partial<ReliabilityOptions>;
  readonly seedBase: number;
  readonly scenarios: readonly string[];
  /** Sensor profiles, in report order (default: nite2 alone, the report as it always was). */
  readonly profiles?: readonly SensorProfileName[];
  /**
   * Simulate the recordings without truth and evaluate them as real takes (`eval --without-truth`):
   * every truth-based field is null, the take fields (rejected_by_joint, …) are filled.
   */
  readonly withoutTruth?: boolean;
}

export interface HeldOutPaths {
  /** The repository root (tools/build-segments.ts is run from there). */
  readonly repoRoot: string;
  /** Folder of the BVH clips. */
  readonly bvhFolder: string;
  /** Cache folder (gitignored). */
  readonly cacheFolder: string;
}

/** The reports of one sensor profile. */
export interface HeldOutProfileResult {
  readonly scenarios: Record<string, EvaluationReport>;
  /** Per scenario: the reliability stage alone (toCanonical + ReliabilityEstimator), ms per frame. */
  readonly reliabilityMs: Record<string, { median: number | null; p99: number | null }>;
  /** Per scenario: the synthesis's lag behind the truth on the joints it took from the sensor, frames (LagAccumulator). */
  readonly lagFrames: Record<string, number | null>;
}

export interface HeldOutResult {
  readonly database: string;
  /** Per sensor profile, in the order of the settings. */
  readonly profiles: Partial<Record<SensorProfileName, HeldOutProfileResult>>;
}

const run = promisify(execFile);

/** Hash of the files the database and the recordings depend on. */
async function inputsHash(paths: HeldOutPaths): Promise<string> {
  const hash = createHash('sha256');
  const sources = ['src/database', 'src/math', 'src/motion', 'src/simulation', 'src/skeleton', 'src/recording'];
  for (const folder of sources) {
    const names = (await readdir(resolve(paths.repoRoot, folder))).filter((name) => name.endsWith('.ts')).sort();
    for (const name of names) hash.update(name).update(await readFile(resolve(paths.repoRoot, folder, name)));
  }
  for (const folder of ['src/simulation/failures']) {
    const names = (await readdir(resolve(paths.repoRoot, folder))).filter((name) => name.endsWith('.ts')).sort();
    for (const name of names) hash.update(name).update(await readFile(resolve(paths.repoRoot, folder, name)));
  }
  const clips = (await readdir(paths.bvhFolder)).filter((name) => name.endsWith('.bvh')).sort();
  for (const clip of clips) {
    const info = await stat(join(paths.bvhFolder, clip));
    hash.update(`${clip}:${info.size}:${info.mtimeMs}`);
  }
  hash.update(`${HELD_OUT_SECONDS}`);
  return hash.digest('hex').slice(0, 16);
}

/** Writes a file atomically (a crash never leaves half a cached file). */
async function writeAtomically(file: string, data: string | Uint8Array): Promise<void> {
  const partial = `${file}.partial`;
  await writeFile(partial, data);
  await rename(partial, file);
}

/** Builds (or reuses) the database without the held-out clips; returns its path. */
export async function heldOutDatabase(paths: HeldOutPaths, key: string, log: (line: string) => void): Promise<string> {
  const file = join(paths.cacheFolder, `segments-heldout-${key}.bin`);
  if (existsSync(file)) {
    log(`eval:heldout: database ${file} (cached)`);
    return file;
  }
  log(`eval:heldout: building the database without ${HELD_OUT_CLIPS.join(', ')}`);
  const partial = `${file}.partial.bin`;
  await run(process.execPath, [resolve(paths.repoRoot, 'node_modules/tsx/dist/cli.mjs'), resolve(paths.repoRoot, 'tools/build-segments.ts'), '--bvh', paths.bvhFolder, '--exclude', HELD_OUT_CLIPS.join(','), '--out', partial, '--json'], {
    cwd: paths.repoRoot,
    maxBuffer: 16 * 1024 * 1024,
  });
  await rename(partial, file);
  return file;
}

/** Which recordings of a scenario: the sensor profile, and whether they carry truth. */
export interface HeldOutRecordingKind {
  readonly profile: SensorProfileName;
  readonly includeTruth: boolean;
}

const NITE2_WITH_TRUTH: HeldOutRecordingKind = Object.freeze({ profile: DEFAULT_SENSOR_PROFILE, includeTruth: true });

/**
 * Simulates (or reuses) every held-out clip in one scenario; returns the recording paths. The
 * NiTE2 recordings with truth keep the names they always had (`clean-29_03-1000.skel.jsonl`);
 * other profiles are prefixed (`kinect1-clean-…`), recordings without truth end in `-notruth`.
 */
export async function heldOutRecordings(
  paths: HeldOutPaths,
  key: string,
  scenario: string,
  seedBase: number,
  log: (line: string) => void,
  kind: HeldOutRecordingKind = NITE2_WITH_TRUTH,
): Promise<string[]> {
  if (isFamilyScenario(scenario)) return familyRecordings(paths, key, scenario, seedBase, log, kind);
  const scenarioIndex = HELD_OUT_SCENARIOS.indexOf(scenario);
  const folder = join(paths.cacheFolder, `heldout-${key}`);
  await mkdir(folder, { recursive: true });
  const prefix = kind.profile === DEFAULT_SENSOR_PROFILE ? '' : `${kind.profile}-`;
  const suffix = kind.includeTruth ? '' : '-notruth';
  const files: string[] = [];
  for (let c = 0; c < HELD_OUT_CLIPS.length; c++) {
    const clipName = HELD_OUT_CLIPS[c];
    const seed = heldOutSeed(scenarioIndex, c, seedBase);
    const file = join(folder, `${prefix}${scenario}-${clipName}-${seed}${suffix}.skel.jsonl`);
    files.push(file);
    if (existsSync(file)) continue;
    log(`eval:heldout: simulating ${clipName} (${kind.profile}, ${scenario}, seed ${seed}${kind.includeTruth ? '' : ', no truth'})`);
    const { clip } = importBvh(await readFile(join(paths.bvhFolder, `${clipName}.bvh`), 'utf8'), { name: clipName, fps: 30 });
    const seconds = Math.min(HELD_OUT_SECONDS, (clip.frames - 1) / clip.fps);
    const recording = simulateRecording(clip, { scenario, profile: kind.profile, seed, durationSeconds: seconds, clipName, includeTruth: kind.includeTruth });
    await writeAtomically(file, formatSimulatedRecording(recording));
  }
  return files;
}

/**
 * The recordings of a family scenario (heldoutFamilies.ts): the clean recordings of the same
 * profile and seed base with the family's failures laid over them. They need truth (the
 * failures move truth-relative); cached beside the others as `[PROFILE-]family-…-SEED.skel.jsonl`.
 */
async function familyRecordings(paths: HeldOutPaths, key: string, scenario: string, seedBase: number, log: (line: string) => void, kind: HeldOutRecordingKind): Promise<string[]> {
  if (!kind.includeTruth) throw new RangeError(`the family scenario ${scenario} needs truth; run it without --without-truth`);
  const clean = await heldOutRecordings(paths, key, 'clean', seedBase, log, kind);
  const folder = join(paths.cacheFolder, `heldout-${key}`);
  const prefix = kind.profile === DEFAULT_SENSOR_PROFILE ? '' : `${kind.profile}-`;
  const files: string[] = [];
  for (let c = 0; c < HELD_OUT_CLIPS.length; c++) {
    const seed = seedBase + FAMILY_SEED_OFFSET + c;
    const file = join(folder, `${prefix}${scenario}-${HELD_OUT_CLIPS[c]}-${seed}.skel.jsonl`);
    files.push(file);
    if (existsSync(file)) continue;
    log(`eval:heldout: laying ${scenario} over ${HELD_OUT_CLIPS[c]} (${kind.profile}, seed ${seed})`);
    const lines = (await readFile(clean[c], 'utf8')).trim().split('\n');
    const frames = lines.slice(1).map((line) => JSON.parse(line) as RecordedFrame);
    const fps = (JSON.parse(lines[0]) as { fps?: number }).fps ?? 30;
    applyFamilyScenario(scenario, frames, seed, fps);
    await writeAtomically(file, [lines[0], ...frames.map((frame) => JSON.stringify(frame))].join('\n') + '\n');
  }
  return files;
}

/** The whole held-out evaluation. */
export async function runHeldOut(paths: HeldOutPaths, settings: HeldOutSettings, log: (line: string) => void): Promise<HeldOutResult> {
  await mkdir(paths.cacheFolder, { recursive: true });
  const key = await inputsHash(paths);
  const databaseFile = await heldOutDatabase(paths, key, log);
  const database = await loadDatabase(databaseFile);
  const withoutTruth = settings.withoutTruth ?? false;
  const profiles: Partial<Record<SensorProfileName, HeldOutProfileResult>> = {};
  for (const profile of settings.profiles ?? [DEFAULT_SENSOR_PROFILE]) {
    const scenarios: Record<string, EvaluationReport> = {};
    const reliabilityMs: Record<string, { median: number | null; p99: number | null }> = {};
    const lagFrames: Record<string, number | null> = {};
    for (const scenario of settings.scenarios) {
      const files = await heldOutRecordings(paths, key, scenario, settings.seedBase, log, { profile, includeTruth: !withoutTruth });
      const { report, reliabilityTimes, lagFrames: lag } = await evaluateFilesWithTimes(files, database, { filler: settings.filler, reliability: settings.reliability }, log, { withoutTruth });
      scenarios[scenario] = report;
      lagFrames[scenario] = lag;
      const sorted = Float64Array.from(reliabilityTimes).sort();
      const round = (value: number | null) => (value === null ? null : Number(value.toFixed(4)));
      reliabilityMs[scenario] = { median: round(percentile(sorted, 0.5)), p99: round(percentile(sorted, 0.99)) };
    }
    profiles[profile] = { scenarios, reliabilityMs, lagFrames };
  }
  return { database: databaseFile, profiles };
}
