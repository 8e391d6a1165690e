import { METHOD_NAMES, type MethodName, type RecordingResult } from './evaluateRecording';
import { MetricsAccumulator, type MethodMetrics } from './MetricsAccumulator';

/** The JSON of `npm run eval -- --json` (../shared/spec/evaluation.md). */
export interface EvaluationReport {
  version: 1;
  recordings: number;
  frames: number;
  methods: Record<MethodName, MethodMetrics>;
  perRecording: { file: string; frames: number; methods: Record<MethodName, MethodMetrics> }[];
}

function methodsJson(methods: Record<MethodName, MetricsAccumulator>, note: string): Record<MethodName, MethodMetrics> {
  const out = {} as Record<MethodName, MethodMetrics>;
  for (const name of METHOD_NAMES) out[name] = methods[name].toJson();
  out.synthesis.note = note;
  return out;
}

/**
 * Builds the report: pooled metrics over all recordings (every (frame, joint) pair counts once)
 * and the same per recording. `note` says what the synthesis method is.
 */
export function buildReport(results: readonly RecordingResult[], note: string): EvaluationReport {
  const pooled = {} as Record<MethodName, MetricsAccumulator>;
  for (const name of METHOD_NAMES) {
    pooled[name] = new MetricsAccumulator(name === 'synthesis');
    for (const result of results) pooled[name].merge(result.methods[name]);
  }
  return {
    version: 1,
    recordings: results.length,
    frames: results.reduce((sum, result) => sum + result.frames, 0),
    methods: methodsJson(pooled, note),
    perRecording: results.map((result) => ({ file: result.file, frames: result.frames, methods: methodsJson(result.methods, note) })),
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
  const header = ['method'.padEnd(10), ...COLUMNS.map((column) => column.title.padStart(11))].join(' ');
  const rows = METHOD_NAMES.map((name) =>
    [name.padEnd(10), ...COLUMNS.map((column) => {
      const value = column.value(methods[name]);
      return (value === null || value === undefined ? '–' : value.toFixed(column.digits)).padStart(11);
    })].join(' '),
  );
  return [header, ...rows].join('\n');
}

/** The readable form of the report (without --json). */
export function formatReport(report: EvaluationReport): string {
  const parts: string[] = [];
  parts.push(`${report.recordings} recording(s), ${report.frames} frames — all recordings pooled:`);
  parts.push(formatMethodsTable(report.methods));
  if (report.methods.synthesis.note) parts.push(`synthesis: ${report.methods.synthesis.note}`);
  if (report.perRecording.length > 1) {
    for (const recording of report.perRecording) {
      parts.push('');
      parts.push(`${recording.file} (${recording.frames} frames):`);
      parts.push(formatMethodsTable(recording.methods));
    }
  }
  return parts.join('\n') + '\n';
}
