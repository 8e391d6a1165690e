import { describe, expect, it } from 'vitest';
import { EvaluationError } from '../../src/evaluation/EvaluationError';
import { EvaluationRun } from '../../src/evaluation/evaluateRecording';
import { SENSOR_JOINTS } from '../../src/skeleton/sensorJoints';
import { shippedDatabase } from '../synthesis/reliability/reliabilityTestKit';
import { HEADER, handMadeFrames, handMadeTakeFrames, writeRecording, evalCommand } from './handMadeRecording';


const TRUTH_FIELDS = ['mpjpe_mm', 'mpjpe_filled_mm', 'mpjpe_corrupt_mm', 'mpjpe_lower_mm', 'truth_jitter'] as const;
const METRIC_FIELDS = [...TRUTH_FIELDS, 'jitter', 'detect', 'rejected_rate', 'ms_per_frame'];
const TAKE_FIELDS = ['rejected_by_joint', 'longest_rejection_s', 'sensor_deviation_mm', 'input_jitter'];

type Metrics = Record<string, unknown> & { rejected_by_joint: Record<string, number | null> };

/** Every field there; the take fields and jitter numbers (`long`: the recording has at least four frames). */
function expectTakeShape(metrics: Metrics, method: string, long = true): void {
  for (const field of [...METRIC_FIELDS, ...TAKE_FIELDS]) expect(metrics, `${method}.${field}`).toHaveProperty(field);
  expect(Object.keys(metrics.rejected_by_joint)).toEqual([...SENSOR_JOINTS]);
  for (const field of ['longest_rejection_s', 'sensor_deviation_mm', 'rejected_rate']) expect(typeof metrics[field], `${method}.${field}`).toBe('number');
  for (const field of ['input_jitter', 'jitter']) expect(metrics[field] === null ? 'null' : typeof metrics[field], `${method}.${field}`).toBe(long ? 'number' : 'null');
}

describe('npm run eval -- --without-truth', () => {
  it('must score a take without truth: truth-based fields null, the take fields as worked out by hand', async () => {
    const take = writeRecording('take.skel.jsonl', [HEADER, ...handMadeTakeFrames()]);
    const { code, stdout, stderr } = await evalCommand(['--json', '--without-truth', take]);
    expect(code, stderr).toBe(0);
    expect(stdout.trim().split('\n')).toHaveLength(1);
    const report = JSON.parse(stdout);
    expect(report.version).toBe(1);
    expect(report.recordings).toBe(1);
    expect(report.frames).toBe(6);
    expect(Object.keys(report.methods)).toEqual(['synthesis', 'raw', 'hold', 'rest']);
    expect(report.perRecording).toHaveLength(1);
    expect(report.perRecording[0].file).toBe('take.skel.jsonl');
    for (const methods of [report.methods, report.perRecording[0].methods]) {
      for (const [name, metrics] of Object.entries(methods as Record<string, Metrics>)) {
        expectTakeShape(metrics, name);
        for (const field of TRUTH_FIELDS) expect(metrics[field], `${name}.${field}`).toBeNull();
        // detect is scored against truth.corrupt: null without truth, for the synthesis too.
        expect(metrics.detect, `${name}.detect`).toBeNull();
        expect(metrics.input_jitter, `${name}.input_jitter`).toBeCloseTo((3 * 162) / 41, 2);
      }
    }
    for (const name of ['raw', 'hold', 'rest']) {
      const metrics = report.methods[name] as Metrics;
      expect(metrics.rejected_rate).toBe(0);
      expect(Object.values(metrics.rejected_by_joint)).toEqual(Array(15).fill(0));
      expect(metrics.longest_rejection_s).toBe(0);
      expect(metrics.sensor_deviation_mm).toBe(0);
    }
    expect(report.methods.raw.jitter).toBeCloseTo((3 * 162) / 45, 2);
    const synthesis = report.methods.synthesis as Metrics;
    expect(synthesis.note).toBeTypeOf('string');
    expect(synthesis.longest_rejection_s as number).toBeLessThanOrEqual(6 / 30 + 1e-9);
    expect(synthesis.sensor_deviation_mm as number).toBeGreaterThan(0);
  });

  it('must still score a recording with truth as before, and add the take fields to it', async () => {
    const withTruth = writeRecording('three.skel.jsonl', [HEADER, ...handMadeFrames()]);
    const take = writeRecording('take.skel.jsonl', [HEADER, ...handMadeTakeFrames()]);
    const plain = JSON.parse((await evalCommand(['--json', withTruth])).stdout);
    const { code, stdout, stderr } = await evalCommand(['--json', '--without-truth', withTruth, take]);
    expect(code, stderr).toBe(0);
    const report = JSON.parse(stdout);
    expect(report.recordings).toBe(2);
    expect(report.frames).toBe(9);
    const scored = report.perRecording[0].methods.raw;
    for (const field of [...TRUTH_FIELDS, 'detect', 'rejected_rate']) expect(scored[field], field).toEqual(plain.methods.raw[field]);
    expect(scored.mpjpe_mm).toBeCloseTo(130 / 45, 2);
    expectTakeShape(scored, 'raw', false);
    // Three frames: too short for any jitter, input or output.
    expect(scored.input_jitter).toBeNull();
    // Pooled: the truth-based fields from the recording that has truth, the rest from both.
    expect(report.methods.raw.mpjpe_mm).toBeCloseTo(130 / 45, 2);
    expect(report.methods.raw.input_jitter).toBeCloseTo((3 * 162) / 41, 2);
    // Joint 2 is null in one frame of each recording: 9 − 2 present pairs, none rejected by raw.
    expect(report.methods.raw.rejected_by_joint.leftShoulder).toBe(0);
    expect(report.methods.synthesis.detect).not.toBeNull();
  });

  it('must leave the output as it was without the flag', async () => {
    const withTruth = writeRecording('three.skel.jsonl', [HEADER, ...handMadeFrames()]);
    const report = JSON.parse((await evalCommand(['--json', withTruth])).stdout);
    for (const field of TAKE_FIELDS) expect(report.methods.synthesis).not.toHaveProperty(field);
  });

  it('must refuse a take without the flag, naming the file, the line and the flag', async () => {
    const take = writeRecording('take.skel.jsonl', [HEADER, ...handMadeTakeFrames()]);
    const { code, stdout, stderr } = await evalCommand(['--json', take]);
    expect(code).toBe(2);
    expect(stdout).toBe('');
    expect(stderr.trim().split('\n').pop()).toMatch(/^eval: .*take\.skel\.jsonl:2: users\[0\]\.truth: missing.*--without-truth/);
  });

  it('must refuse a recording with truth in some frames only', async () => {
    const lines = [HEADER, ...handMadeTakeFrames()];
    // Truth in the first frame, none in the second; and none at first, truth in the fourth frame.
    const losesTruth = [HEADER, ...handMadeFrames()];
    const second = JSON.parse(losesTruth[2]);
    delete second.users[0].truth;
    losesTruth[2] = JSON.stringify(second);
    const withLateTruth = [...lines];
    const fourth = JSON.parse(withLateTruth[4]);
    fourth.users[0].truth = { positions: fourth.users[0].joints.map((joint: number[] | null) => (joint ?? [0, 0, 0]).slice(0, 3)), corrupt: [] };
    withLateTruth[4] = JSON.stringify(fourth);
    const run = new EvaluationRun(shippedDatabase(), {}, { withoutTruth: true });
    const lost = await run.evaluate(writeRecording('lost.skel.jsonl', losesTruth)).catch((error: unknown) => error);
    expect((lost as EvaluationError).code).toBe('NO_TRUTH');
    expect((lost as Error).message).toContain('lost.skel.jsonl:3:');
    const late = await run.evaluate(writeRecording('late.skel.jsonl', withLateTruth)).catch((error: unknown) => error);
    expect(late).toBeInstanceOf(EvaluationError);
    expect((late as EvaluationError).code).toBe('PARTIAL_TRUTH');
    expect((late as Error).message).toContain('late.skel.jsonl:5:');
  });

  it('must print the take fields in the readable table', async () => {
    const take = writeRecording('take.skel.jsonl', [HEADER, ...handMadeTakeFrames()]);
    const { code, stdout } = await evalCommand(['--without-truth', take]);
    expect(code).toBe(0);
    expect(stdout).toContain('without truth:');
    expect(stdout).toContain('longest s');
    expect(stdout).toContain('synthesis rejected by joint');
  });
});
