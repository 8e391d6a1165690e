import type { EvaluationReport } from './evaluationReport';

function cell(value: number | null | undefined, digits: number, width: number): string {
  return (value === null || value === undefined ? '–' : value.toFixed(digits)).padStart(width);
}

/**
 * The per-scenario table of `npm run eval:heldout`: the synthesis method's detection
 * (precision, recall, f1), rejected rate, the reliability stage's median ms per frame, the
 * whole pipeline's median and p99 ms per frame, then mpjpe (mm) of every method and
 * the error on the corrupted joints of synthesis against raw.
 */
export function formatHeldOutTable(scenarios: Record<string, EvaluationReport>, reliabilityMs: Record<string, { median: number | null; p99: number | null }>): string {
  const header = [
    'scenario'.padEnd(15),
    'frames'.padStart(6),
    'precision'.padStart(9),
    'recall'.padStart(7),
    'f1'.padStart(6),
    'rejected'.padStart(8),
    'rel ms'.padStart(7),
    'ms med'.padStart(7),
    'ms p99'.padStart(7),
    'mpjpe synth'.padStart(11),
    'raw'.padStart(6),
    'hold'.padStart(6),
    'rest'.padStart(6),
    'corrupt synth'.padStart(13),
    'raw'.padStart(6),
    'lower synth'.padStart(11),
    'rest'.padStart(6),
  ].join(' ');
  const rows = Object.entries(scenarios).map(([name, report]) => {
    const m = report.methods;
    return [
      name.padEnd(15),
      String(report.frames).padStart(6),
      cell(m.synthesis.detect?.precision, 3, 9),
      cell(m.synthesis.detect?.recall, 3, 7),
      cell(m.synthesis.detect?.f1, 3, 6),
      cell(m.synthesis.rejected_rate, 4, 8),
      cell(reliabilityMs[name]?.median, 4, 7),
      cell(m.synthesis.ms_per_frame.median, 3, 7),
      cell(m.synthesis.ms_per_frame.p99, 3, 7),
      cell(m.synthesis.mpjpe_mm, 1, 11),
      cell(m.raw.mpjpe_mm, 1, 6),
      cell(m.hold.mpjpe_mm, 1, 6),
      cell(m.rest.mpjpe_mm, 1, 6),
      cell(m.synthesis.mpjpe_corrupt_mm, 1, 13),
      cell(m.raw.mpjpe_corrupt_mm, 1, 6),
      cell(m.synthesis.mpjpe_lower_mm, 1, 11),
      cell(m.rest.mpjpe_lower_mm, 1, 6),
    ].join(' ');
  });
  return [header, ...rows].join('\n') + '\n';
}
