import { SENSOR_JOINTS } from '../skeleton/sensorJoints';
import { METHOD_NAMES, type MethodName, type RecordingResult } from './evaluateRecording';
import { MetricsAccumulator, type MethodMetrics } from './MetricsAccumulator';
import { TakeMetricsAccumulator } from './TakeMetricsAccumulator';

/** The JSON of `npm run eval -- --json` (../shared/spec/evaluation.md). */
export interface EvaluationReport {
  version: 1;
  recordings: number;
  frames: number;
  methods: Record<MethodName, MethodMetrics>;
  perRecording: { file: string; frames: number; methods: Record<MethodName, MethodMetrics> }[];
}

function methodsJson(methods: Record<MethodName, MetricsAccumulator>, takes: Record<MethodName, TakeMetricsAccumulator> | null, note: string): Record<MethodName, MethodMetrics> {
  const out = {} as Record<MethodName, MethodMetrics>;
  for (const name of METHOD_NAMES) out[name] = takes === null ? methods[name].toJson() : { ...methods[name].toJson(), ...takes[name].toJson() };
  out.synthesis.note = note;
  return out;
}

/**
 * Builds the report: pooled metrics over all recordings (every (frame, joint) pair counts once;
 * longest_rejection_s is the longest of any recording) and the same per recording. `note` says
 * what the synthesis method is. The take fields are there when the results have them (a
 * `--without-truth` run gives them to every recording).
 */
export function buildReport(results: readonly RecordingResult[], note: string): EvaluationReport {
  const pooled = {} as Record<MethodName, MetricsAccumulator>;
  const withTakes = results.length > 0 && results.every((result) => result.takes !== null);
  const pooledTakes = withTakes ? ({} as Record<MethodName, TakeMetricsAccumulator>) : null;
  for (const name of METHOD_NAMES) {
    pooled[name] = new MetricsAccumulator(name === 'synthesis');
    for (const result of results) pooled[name].merge(result.methods[name]);
    if (pooledTakes === null) continue;
    pooledTakes[name] = new TakeMetricsAccumulator();
    for (const result of results) pooledTakes[name].merge(result.takes![name]);
  }
  return {
    version: 1,
    recordings: results.length,
    frames: results.reduce((sum, result) => sum + result.frames, 0),
    methods: methodsJson(pooled, pooledTakes, note),
    perRecording: results.map((result) => ({ file: result.file, frames: result.frames, methods: methodsJson(result.methods, withTakes ? result.takes : null, note) })),
  };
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

/** The readable form of the report (without --json). */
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
  parts.push(`${report.recordings} recording(s), ${report.frames} frames — all recordings pooled:`);
  tables(report.methods);
  if (report.methods.synthesis.note) parts.push(`synthesis: ${report.methods.synthesis.note}`);
  if (report.perRecording.length > 1) {
    for (const recording of report.perRecording) {
      parts.push('');
      parts.push(`${recording.file} (${recording.frames} frames):`);
      tables(recording.methods);
    }
  }
  return parts.join('\n') + '\n';
}
