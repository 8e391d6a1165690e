import { SENSOR_JOINTS } from '../skeleton/sensorJoints';
import { METHOD_NAMES, type MethodName, type RecordingResult } from './evaluateRecording';
import { MetricsAccumulator, type MethodMetrics } from './MetricsAccumulator';
import { TakeMetricsAccumulator } from './TakeMetricsAccumulator';
import type { UserSelection } from './userSelection';

/**
 * The JSON of `npm run eval -- --json` (../shared/spec/evaluation.md). `user` and `users` are
 * this project's additions for recordings of several people (docs/evaluation.md): without
 * `--user` the output is exactly the contract's.
 */
export interface EvaluationReport {
  version: 1;
  recordings: number;
  frames: number;
  methods: Record<MethodName, MethodMetrics>;
  perRecording: { file: string; frames: number; methods: Record<MethodName, MethodMetrics> }[];
  /** `--user ID`: the id whose scores `methods` and `perRecording` are. */
  user?: number;
  /** `--user all`: every user id scored on its own, keyed by id (`methods` and `perRecording` stay the first user's). */
  users?: Record<string, UserReport>;
}

/** One user id of a `--user all` run, over the recordings in which the id appears. */
export interface UserReport {
  recordings: number;
  /** Frames read in those recordings. */
  frames: number;
  /** Frames in which the id was there to score. */
  framesWithUser: number;
  methods: Record<MethodName, MethodMetrics>;
  perRecording: { file: string; frames: number; framesWithUser: number; methods: Record<MethodName, MethodMetrics> }[];
}

function methodsJson(methods: Record<MethodName, MetricsAccumulator>, takes: Record<MethodName, TakeMetricsAccumulator> | null, note: string): Record<MethodName, MethodMetrics> {
  const out = {} as Record<MethodName, MethodMetrics>;
  for (const name of METHOD_NAMES) out[name] = takes === null ? methods[name].toJson() : { ...methods[name].toJson(), ...takes[name].toJson() };
  out.synthesis.note = note;
  return out;
}

/** The scores of one user over one recording, with the recording they come from. */
interface ScoredPart {
  readonly file: string;
  readonly frames: number;
  readonly methods: Record<MethodName, MetricsAccumulator>;
  readonly takes: Record<MethodName, TakeMetricsAccumulator> | null;
}

/** Pooled metrics of the parts (every (frame, joint) pair counts once; longest_rejection_s is the longest of any). */
function pooledJson(parts: readonly ScoredPart[], withTakes: boolean, note: string): Record<MethodName, MethodMetrics> {
  const pooled = {} as Record<MethodName, MetricsAccumulator>;
  const pooledTakes = withTakes ? ({} as Record<MethodName, TakeMetricsAccumulator>) : null;
  for (const name of METHOD_NAMES) {
    pooled[name] = new MetricsAccumulator(name === 'synthesis');
    for (const part of parts) pooled[name].merge(part.methods[name]);
    if (pooledTakes === null) continue;
    pooledTakes[name] = new TakeMetricsAccumulator();
    for (const part of parts) pooledTakes[name].merge(part.takes![name]);
  }
  return methodsJson(pooled, pooledTakes, note);
}

/**
 * Builds the report: pooled metrics over all recordings (every (frame, joint) pair counts once;
 * longest_rejection_s is the longest of any recording) and the same per recording. `note` says
 * what the synthesis method is. The take fields are there when the results have them (a
 * `--without-truth` run gives them to every recording). `selection` is the run's `--user`:
 * an id adds `user`; 'all' adds `users`, built the same way per user id.
 */
export function buildReport(results: readonly RecordingResult[], note: string, selection: UserSelection = 'first'): EvaluationReport {
  const withTakes = results.length > 0 && results.every((result) => result.takes !== null);
  const report: EvaluationReport = {
    version: 1,
    recordings: results.length,
    frames: results.reduce((sum, result) => sum + result.frames, 0),
    methods: pooledJson(results, withTakes, note),
    perRecording: results.map((result) => ({ file: result.file, frames: result.frames, methods: methodsJson(result.methods, withTakes ? result.takes : null, note) })),
  };
  if (typeof selection === 'number') report.user = selection;
  if (selection === 'all') report.users = usersJson(results, withTakes, note);
  return report;
}

/** `users` of a `--user all` report: per id (ascending), the recordings in which it appears. */
function usersJson(results: readonly RecordingResult[], withTakes: boolean, note: string): Record<string, UserReport> {
  const ids = [...new Set(results.flatMap((result) => [...(result.users?.keys() ?? [])]))].sort((a, b) => a - b);
  const users: Record<string, UserReport> = {};
  for (const id of ids) {
    const parts = results.flatMap((result) => {
      const scores = result.users?.get(id);
      return scores === undefined ? [] : [{ file: result.file, frames: result.frames, framesWithUser: scores.scoredFrames, methods: scores.methods, takes: scores.takes }];
    });
    users[String(id)] = {
      recordings: parts.length,
      frames: parts.reduce((sum, part) => sum + part.frames, 0),
      framesWithUser: parts.reduce((sum, part) => sum + part.framesWithUser, 0),
      methods: pooledJson(parts, withTakes, note),
      perRecording: parts.map((part) => ({ file: part.file, frames: part.frames, framesWithUser: part.framesWithUser, methods: methodsJson(part.methods, withTakes ? part.takes : null, note) })),
    };
  }
  return users;
}

const COLUMNS: readonly { title: string; value: (m: MethodMetrics) => number | null | undefined; digits: number }[] = [
  { title: 'mpjpe mm', value: (m) => m.mpjpe_mm, digits: 1 },
  { title: 'filled', value: (m) => m.mpjpe_filled_mm, digits: 1 },
  { title: 'corrupt', value: (m) => m.mpjpe_corrupt_mm, digits: 1 },
  { title: 'lower', value: (m) => m.mpjpe_lower_mm, digits: 1 },
  { title: 'jitter m/s³', value: (m) => m.jitter, digits: 1 },
  { title: 'truth jit', value: (m) => m.truth_jitter, digits: 1 },
  { title: 'precision', value: (m) => m.detect?.precision, digits: 3 },
  { title: 'recall', value: (m) => m.detect?.recall, digits: 3 },
  { title: 'f1', value: (m) => m.detect?.f1, digits: 3 },
  { title: 'rejected', value: (m) => m.rejected_rate, digits: 4 },
  { title: 'ms med', value: (m) => m.ms_per_frame.median, digits: 4 },
  { title: 'ms p99', value: (m) => m.ms_per_frame.p99, digits: 4 },
];

/** One table of the four methods (a blank for a null field). */
export function formatMethodsTable(methods: Record<MethodName, MethodMetrics>): string {
  return formatTable(methods, COLUMNS);
}

const TAKE_COLUMNS: readonly { title: string; value: (m: MethodMetrics) => number | null | undefined; digits: number }[] = [
  { title: 'rejected', value: (m) => m.rejected_rate, digits: 4 },
  { title: 'worst joint', value: (m) => worstJoint(m)?.rate, digits: 4 },
  { title: 'longest s', value: (m) => m.longest_rejection_s, digits: 3 },
  { title: 'sensor dev', value: (m) => m.sensor_deviation_mm, digits: 1 },
  { title: 'jitter m/s³', value: (m) => m.jitter, digits: 1 },
  { title: 'input jit', value: (m) => m.input_jitter, digits: 1 },
];

/** The joint with the highest rejected_by_joint (the first of equals), or null. */
export function worstJoint(metrics: MethodMetrics): { joint: string; rate: number } | null {
  let worst: { joint: string; rate: number } | null = null;
  for (const joint of SENSOR_JOINTS) {
    const rate = metrics.rejected_by_joint?.[joint];
    if (rate !== null && rate !== undefined && (worst === null || rate > worst.rate)) worst = { joint, rate };
  }
  return worst;
}

function formatTable(methods: Record<MethodName, MethodMetrics>, columns: typeof COLUMNS): string {
  const header = ['method'.padEnd(10), ...columns.map((column) => column.title.padStart(11))].join(' ');
  const rows = METHOD_NAMES.map((name) =>
    [name.padEnd(10), ...columns.map((column) => {
      const value = column.value(methods[name]);
      return (value === null || value === undefined ? '–' : value.toFixed(column.digits)).padStart(11);
    })].join(' '),
  );
  return [header, ...rows].join('\n');
}

/** The take fields of a `--without-truth` run: one table, then the synthesis's rejected rate per joint. */
export function formatTakeTable(methods: Record<MethodName, MethodMetrics>): string {
  const synthesis = methods.synthesis;
  const worst = worstJoint(synthesis);
  const perJoint = SENSOR_JOINTS.map((joint) => {
    const rate = synthesis.rejected_by_joint?.[joint];
    return `${joint} ${rate === null || rate === undefined ? '–' : rate.toFixed(4)}`;
  });
  return [
    formatTable(methods, TAKE_COLUMNS),
    `synthesis rejected by joint (worst: ${worst === null ? '–' : worst.joint}): ${perJoint.join(', ')}`,
  ].join('\n');
}

/**
 * The readable form of the report (without --json): the pooled tables, then one per recording;
 * with `--user ID` the heading names the user; with `--user all` a section per user id follows
 * (pooled, then per recording when the id appears in several).
 */
export function formatReport(report: EvaluationReport): string {
  const parts: string[] = [];
  const withTakes = report.methods.synthesis.rejected_by_joint !== undefined;
  const tables = (methods: Record<MethodName, MethodMetrics>): void => {
    parts.push(formatMethodsTable(methods));
    if (withTakes) {
      parts.push('without truth:');
      parts.push(formatTakeTable(methods));
    }
  };
  const whose = report.user !== undefined ? `user ${report.user}` : report.users !== undefined ? 'the first user of each frame' : '';
  parts.push(`${report.recordings} recording(s), ${report.frames} frames — ${whose === '' ? '' : `${whose}, `}all recordings pooled:`);
  tables(report.methods);
  if (report.methods.synthesis.note) parts.push(`synthesis: ${report.methods.synthesis.note}`);
  if (report.perRecording.length > 1) {
    for (const recording of report.perRecording) {
      parts.push('');
      parts.push(`${recording.file} (${recording.frames} frames):`);
      tables(recording.methods);
    }
  }
  for (const [id, user] of Object.entries(report.users ?? {})) {
    parts.push('');
    parts.push(`user ${id} (in ${user.framesWithUser} of ${user.frames} frames, ${user.recordings} recording(s)) — pooled:`);
    tables(user.methods);
    if (user.perRecording.length > 1) {
      for (const recording of user.perRecording) {
        parts.push('');
        parts.push(`user ${id}, ${recording.file} (in ${recording.framesWithUser} of ${recording.frames} frames):`);
        tables(recording.methods);
      }
    }
  }
  return parts.join('\n') + '\n';
}

/** The methods the evaluation contract names (../shared/spec/evaluation.md); the others are this project's references. */
const CONTRACT_METHODS: readonly MethodName[] = ['synthesis', 'raw', 'hold', 'rest'];

/** The contract's four methods of a methods object. */
function contractMethods(methods: Record<MethodName, MethodMetrics>): Record<string, MethodMetrics> {
  return Object.fromEntries(CONTRACT_METHODS.map((name) => [name, methods[name]]));
}

/**
 * The report as `npm run eval -- --json` prints it: exactly the contract's fields, every
 * `methods` object with its synthesis, raw, hold and rest only. This project's further
 * baselines (`standing`) are in the readable table and in eval:heldout's report.
 */
export function toContractJson(report: EvaluationReport): Record<string, unknown> {
  const part = <T extends { methods: Record<MethodName, MethodMetrics> }>(entry: T) => ({ ...entry, methods: contractMethods(entry.methods) });
  const out: Record<string, unknown> = { ...part(report), perRecording: report.perRecording.map(part) };
  if (report.users !== undefined) out.users = Object.fromEntries(Object.entries(report.users).map(([id, user]) => [id, { ...part(user), perRecording: user.perRecording.map(part) }]));
  return out;
}
