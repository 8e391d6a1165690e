import { describe, expect, it } from 'vitest';
import type { EvaluationReport } from '../../src/evaluation/evaluationReport';
import { formatHeldOutTakeTable, formatProfileSummary } from '../../src/evaluation/heldoutTable';
import type { MethodMetrics } from '../../src/evaluation/MetricsAccumulator';
import { SENSOR_JOINTS } from '../../src/skeleton/sensorJoints';

function metrics(overrides: Partial<MethodMetrics>): MethodMetrics {
  return {
    mpjpe_mm: null,
    mpjpe_filled_mm: null,
    mpjpe_corrupt_mm: null,
    mpjpe_lower_mm: null,
    jitter: null,
    truth_jitter: null,
    detect: null,
    rejected_rate: 0,
    ms_per_frame: { median: 0.02, p99: 0.5 },
    ...overrides,
  };
}

function report(synthesis: Partial<MethodMetrics>, raw: Partial<MethodMetrics>): EvaluationReport {
  const methods = { synthesis: metrics(synthesis), raw: metrics(raw), hold: metrics(raw), rest: metrics(raw), standing: metrics(raw) };
  return { version: 1, recordings: 4, frames: 1954, methods, perRecording: [] };
}

const byJoint = Object.fromEntries(SENSOR_JOINTS.map((joint) => [joint, joint === 'leftHand' ? 0.25 : 0.01])) as MethodMetrics['rejected_by_joint'];

describe('held-out tables', () => {
  it('must show the worst joint, the longest rejection and the sensor deviation of a run without truth', () => {
    const table = formatHeldOutTakeTable({ clean: report({ rejected_rate: 0.0321, rejected_by_joint: byJoint, longest_rejection_s: 1.5, sensor_deviation_mm: 28.44, jitter: 60, input_jitter: 700 }, {}) });
    const row = table.split('\n')[1];
    expect(row).toMatch(/^clean\s+1954\s+0\.0321\s+leftHand\s+0\.2500\s+1\.500\s+28\.4\s+60\.0\s+700\.0$/);
  });

  it('must give one summary row per profile and scenario with the ratios the targets are stated in', () => {
    const clean = report({ mpjpe_mm: 33, jitter: 90, truth_jitter: 60, rejected_rate: 0.01 }, { mpjpe_mm: 30 });
    const table = formatProfileSummary({ nite2: { clean }, webcam: { clean, mixed: clean } }, false, { nite2: { clean: 1.25 } });
    const rows = table.trim().split('\n');
    expect(rows).toHaveLength(4);
    expect(rows[1]).toMatch(/^nite2\s+clean\s+33\.0\s+30\.0\s+1\.10\s+90\.0\s+60\.0\s+1\.50\s+0\.0100\s+1\.25$/);
    expect(rows[3]).toMatch(/^webcam\s+mixed.*–$/);
    const take = formatProfileSummary({ kinect1: { clean: report({ rejected_by_joint: byJoint, longest_rejection_s: 2, sensor_deviation_mm: 31 }, {}) } }, true);
    expect(take.trim().split('\n')[1]).toMatch(/^kinect1\s+clean\s+0\.0000\s+leftHand\s+0\.2500\s+2\.000\s+31\.0$/);
  });
});
