import { worstJoint, type EvaluationReport } from './evaluationReport';

function ratio(a: number | null, b: number | null): number | null {
  return a === null || b === null || b === 0 ? null : a / b;
}

function cell(value: number | null | undefined, digits: number, width: number): string {
  return (value === null || value === undefined ? '–' : value.toFixed(digits)).padStart(width);
}

/**
 * The per-scenario table of `npm run eval:heldout`: the synthesis method's detection
 * (precision, recall, f1), rejected rate, the reliability stage's median ms per frame, the
 * whole pipeline's median and p99 ms per frame, then mpjpe (mm) of every method and
 * the error on the corrupted joints of synthesis against raw, the lower body's error (synthesis,
 * rest, standing), the
 * synthesis's jitter over the truth's and its lag behind the truth (frames; LagAccumulator).
 */
export function formatHeldOutTable(
  scenarios: Record<string, EvaluationReport>,
  reliabilityMs: Record<string, { median: number | null; p99: number | null }>,
  lagFrames: Record<string, number | null> = {},
): string {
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
    'stand'.padStart(6),
    'jitter÷truth'.padStart(12),
    'lag'.padStart(5),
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
      cell(m.standing?.mpjpe_lower_mm, 1, 6),
      cell(ratio(m.synthesis.jitter, m.synthesis.truth_jitter), 2, 12),
      cell(lagFrames[name], 2, 5),
    ].join(' ');
  });
  return [header, ...rows].join('\n') + '\n';
}

/**
 * The per-scenario table of a held-out run without truth (`--without-truth`): the synthesis
 * method's rejected rate, its worst joint (highest rejected_by_joint), the longest rejection,
 * the sensor deviation, and its jitter beside the input's.
 */
export function formatHeldOutTakeTable(scenarios: Record<string, EvaluationReport>): string {
  const header = [
    'scenario'.padEnd(15),
    'frames'.padStart(6),
    'rejected'.padStart(8),
    'worst joint'.padStart(14),
    'rate'.padStart(7),
    'longest s'.padStart(9),
    'sensor dev mm'.padStart(13),
    'jitter synth'.padStart(12),
    'input'.padStart(7),
  ].join(' ');
  const rows = Object.entries(scenarios).map(([name, report]) => {
    const synthesis = report.methods.synthesis;
    const worst = worstJoint(synthesis);
    return [
      name.padEnd(15),
      String(report.frames).padStart(6),
      cell(synthesis.rejected_rate, 4, 8),
      (worst?.joint ?? '–').padStart(14),
      cell(worst?.rate, 4, 7),
      cell(synthesis.longest_rejection_s, 3, 9),
      cell(synthesis.sensor_deviation_mm, 1, 13),
      cell(synthesis.jitter, 1, 12),
      cell(synthesis.input_jitter, 1, 7),
    ].join(' ');
  });
  return [header, ...rows].join('\n') + '\n';
}

/**
 * One row per profile and scenario with the figures the fidelity targets are stated in:
 * with truth, mpjpe of synthesis against raw and jitter against truth jitter (as ratios) and
 * the rejected rate; without truth, the worst joint's rejected rate, the longest rejection and
 * the sensor deviation.
 */
export function formatProfileSummary(profiles: Record<string, Record<string, EvaluationReport>>, withoutTruth: boolean, lagFrames: Record<string, Record<string, number | null>> = {}): string {
  const header = withoutTruth
    ? ['profile'.padEnd(8), 'scenario'.padEnd(15), 'rejected'.padStart(8), 'worst joint'.padStart(14), 'rate'.padStart(7), 'longest s'.padStart(9), 'sensor dev mm'.padStart(13)]
    : ['profile'.padEnd(8), 'scenario'.padEnd(15), 'mpjpe synth'.padStart(11), 'raw'.padStart(6), 'ratio'.padStart(6), 'jitter synth'.padStart(12), 'truth'.padStart(6), 'ratio'.padStart(6), 'rejected'.padStart(8), 'lag'.padStart(5)];
  const rows: string[] = [];
  for (const [profile, scenarios] of Object.entries(profiles)) {
    for (const [name, report] of Object.entries(scenarios)) {
      const { synthesis, raw } = report.methods;
      if (withoutTruth) {
        const worst = worstJoint(synthesis);
        rows.push([profile.padEnd(8), name.padEnd(15), cell(synthesis.rejected_rate, 4, 8), (worst?.joint ?? '–').padStart(14), cell(worst?.rate, 4, 7), cell(synthesis.longest_rejection_s, 3, 9), cell(synthesis.sensor_deviation_mm, 1, 13)].join(' '));
        continue;
      }
      rows.push([
        profile.padEnd(8),
        name.padEnd(15),
        cell(synthesis.mpjpe_mm, 1, 11),
        cell(raw.mpjpe_mm, 1, 6),
        cell(ratio(synthesis.mpjpe_mm, raw.mpjpe_mm), 2, 6),
        cell(synthesis.jitter, 1, 12),
        cell(synthesis.truth_jitter, 1, 6),
        cell(ratio(synthesis.jitter, synthesis.truth_jitter), 2, 6),
        cell(synthesis.rejected_rate, 4, 8),
        cell(lagFrames[profile]?.[name], 2, 5),
      ].join(' '));
    }
  }
  return [header.join(' '), ...rows].join('\n') + '\n';
}
