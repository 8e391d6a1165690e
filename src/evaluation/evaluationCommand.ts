import { readFile } from 'node:fs/promises';
import { readSegmentDatabase } from '../database/readSegmentDatabase';
import { SegmentDatabaseError } from '../database/SegmentDatabaseError';
import type { SegmentDatabase } from '../database/SegmentDatabase';
import { RecordingError } from '../recording/RecordingError';
import type { FillerKind, PipelineOptions } from '../synthesis/SynthesisPipeline';
import { EvaluationError } from './EvaluationError';
import { EvaluationRun, type EvaluationSettings, type RecordingResult } from './evaluateRecording';
import { buildReport, formatReport, toContractJson, type EvaluationReport } from './evaluationReport';
import { parseUserSelection, type UserSelection } from './userSelection';

/** Where the command writes (process.stdout/stderr in the CLI, buffers in tests). */
export interface CommandIo {
  stdout(text: string): void;
  stderr(text: string): void;
}

export const EVAL_USAGE = 'usage: npm run eval -- [--json] [--without-truth] [--user ID|all] [--database FILE] [--filler segments|hold] RECORDING.skel.jsonl [MORE.skel.jsonl ...]';

/** What the synthesis method is, for the report's `note`. */
export const FILLER_NOTES: Readonly<Record<FillerKind, string>> = Object.freeze({
  segments: 'reliable joints from the sensor, the rest from stored motion segments (k-NN over segment means, equation 4 connection, inertialized switches, foot lock)',
  hold: 'interim: unreliable joints hold their last reliable value; segment synthesis not wired',
});

export interface ParsedEvalArgs {
  json: boolean;
  /** Accept recordings without truth (real takes) and add the take fields to every method. */
  withoutTruth: boolean;
  database: string | null;
  filler: FillerKind;
  /** `--user`: which user of each frame to score (default the first, as the contract says). */
  user: UserSelection;
  files: string[];
}

/** Parses the command line. Throws EvaluationError (BAD_ARGUMENT). */
export function parseEvalArgs(args: readonly string[]): ParsedEvalArgs | 'help' {
  const parsed: ParsedEvalArgs = { json: false, withoutTruth: false, database: null, filler: 'segments', user: 'first', files: [] };
  for (let i = 0; i < args.length; i++) {
    const arg = args[i];
    if (arg === '--help' || arg === '-h') return 'help';
    if (arg === '--json') {
      parsed.json = true;
    } else if (arg === '--without-truth') {
      parsed.withoutTruth = true;
    } else if (arg === '--database' || arg.startsWith('--database=')) {
      const value = arg === '--database' ? args[++i] : arg.slice('--database='.length);
      if (!value) throw new EvaluationError('BAD_ARGUMENT', `--database needs a file, e.g. --database public/segments.bin; ${EVAL_USAGE}`);
      parsed.database = value;
    } else if (arg === '--filler' || arg.startsWith('--filler=')) {
      const value = arg === '--filler' ? args[++i] : arg.slice('--filler='.length);
      if (value !== 'segments' && value !== 'hold') throw new EvaluationError('BAD_ARGUMENT', `--filler ${value ?? ''}: expected segments or hold`);
      parsed.filler = value;
    } else if (arg === '--user' || arg.startsWith('--user=')) {
      parsed.user = parseUserSelection(arg === '--user' ? args[++i] : arg.slice('--user='.length));
    } else if (arg.startsWith('--')) {
      throw new EvaluationError('BAD_ARGUMENT', `unknown option ${arg}; ${EVAL_USAGE}`);
    } else {
      parsed.files.push(arg);
    }
  }
  if (parsed.files.length === 0) throw new EvaluationError('BAD_ARGUMENT', `no recording given; ${EVAL_USAGE}`);
  return parsed;
}

/** Reads a segment database file. Throws EvaluationError (BAD_DATABASE). */
export async function loadDatabase(file: string): Promise<SegmentDatabase> {
  let bytes: Uint8Array;
  try {
    bytes = new Uint8Array(await readFile(file));
  } catch (error) {
    throw new EvaluationError('BAD_DATABASE', `${file}: cannot read the segment database (${(error as Error).message}); build one with npm run build:segments`);
  }
  try {
    return readSegmentDatabase(bytes);
  } catch (error) {
    if (error instanceof SegmentDatabaseError) throw new EvaluationError('BAD_DATABASE', `${file}: ${error.message}`);
    throw error;
  }
}

/** Scores recordings with one database; progress lines go to `log`. */
export async function evaluateFiles(
  files: readonly string[],
  database: SegmentDatabase,
  filler: FillerKind,
  log: (line: string) => void,
  settings: EvaluationSettings = { withoutTruth: false },
): Promise<EvaluationReport> {
  return (await evaluateFilesWithTimes(files, database, { filler }, log, settings)).report;
}

/** evaluateFiles with any pipeline options, plus the reliability stage's time per frame (ms) of every frame and the synthesis's lag (LagAccumulator), both of the selected user. */
export async function evaluateFilesWithTimes(
  files: readonly string[],
  database: SegmentDatabase,
  options: Partial<PipelineOptions>,
  log: (line: string) => void,
  settings: EvaluationSettings = { withoutTruth: false },
): Promise<{ report: EvaluationReport; reliabilityTimes: number[]; lagFrames: number | null }> {
  const run = new EvaluationRun(database, options, settings);
  const results: RecordingResult[] = [];
  for (const file of files) {
    log(`eval: ${file}`);
    results.push(await run.evaluate(file));
  }
  return { report: buildReport(results, FILLER_NOTES[options.filler ?? 'segments'], settings.user), reliabilityTimes: run.reliabilityTimes, lagFrames: run.lag.lagFrames };
}

/** True for the errors that mean "this input cannot be evaluated" (exit 2), not a bug. */
export function isInputError(error: unknown): error is Error {
  return error instanceof RecordingError || error instanceof EvaluationError || error instanceof SegmentDatabaseError;
}

/**
 * The whole `npm run eval` command: returns the exit code (0 scored, 2 bad input). Input errors
 * become one line on stderr; anything else is a bug and is thrown with its stack.
 */
export async function runEvaluationCommand(args: readonly string[], io: CommandIo, defaults: { database: string }): Promise<number> {
  try {
    const parsed = parseEvalArgs(args);
    if (parsed === 'help') {
      io.stdout(EVAL_USAGE + '\n');
      return 0;
    }
    const databaseFile = parsed.database ?? defaults.database;
    const database = await loadDatabase(databaseFile);
    const report = await evaluateFiles(parsed.files, database, parsed.filler, (line) => io.stderr(line + '\n'), { withoutTruth: parsed.withoutTruth, user: parsed.user });
    io.stdout(parsed.json ? JSON.stringify(toContractJson(report)) + '\n' : formatReport(report));
    return 0;
  } catch (error) {
    if (isInputError(error)) {
      io.stderr(`eval: ${error.message.replace(/\s*\n\s*/g, ' ')}\n`);
      return 2;
    }
    throw error;
  }
}
