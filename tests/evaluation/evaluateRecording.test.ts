import { describe, expect, it } from 'vitest';
import { EvaluationError } from '../../src/evaluation/EvaluationError';
import { EvaluationRun, METHOD_NAMES } from '../../src/evaluation/evaluateRecording';
import { buildReport } from '../../src/evaluation/evaluationReport';
import { RecordingError } from '../../src/recording/RecordingError';
import { shippedDatabase } from '../synthesis/reliability/reliabilityTestKit';
import { HEADER, handMadeFrames, writeRecording } from './handMadeRecording';

describe('EvaluationRun', () => {
  it('must give the hand-computed scores of the baselines on a 3-frame recording', async () => {
    const file = writeRecording('three.skel.jsonl', [HEADER, ...handMadeFrames()]);
    const result = await new EvaluationRun(shippedDatabase()).evaluate(file);
    expect(result.file).toBe('three.skel.jsonl');
    expect(result.frames).toBe(3);
    const raw = result.methods.raw.toJson();
    expect(raw.mpjpe_mm).toBeCloseTo(130 / 45, 2);
    expect(raw.mpjpe_filled_mm).toBeCloseTo((30 + 10 + 50) / 3, 2);
    expect(raw.mpjpe_corrupt_mm).toBeCloseTo(30, 2);
    expect(raw.mpjpe_lower_mm).toBe(0);
    expect(raw.jitter).toBeNull();
    expect(raw.truth_jitter).toBeNull();
    expect(raw.detect).toBeNull();
    expect(raw.rejected_rate).toBe(0);
    const hold = result.methods.hold.toJson();
    expect(hold.mpjpe_mm).toBeCloseTo(90 / 45, 2);
    expect(hold.mpjpe_filled_mm).toBeCloseTo((30 + 10 + 10) / 3, 2);
    const rest = result.methods.rest.toJson();
    expect(rest.mpjpe_corrupt_mm).toBeCloseTo(30, 2);
    const synthesis = result.methods.synthesis.toJson();
    expect(synthesis.detect).not.toBeNull();
    expect(synthesis.mpjpe_mm).toBeGreaterThan(0);
    expect(synthesis.ms_per_frame.median).toBeGreaterThan(0);
    const report = buildReport([result], 'test');
    expect(report.methods.synthesis.note).toBe('test');
    expect(Object.keys(report.methods)).toEqual([...METHOD_NAMES]);
  });

  it('must refuse a recording without truth, naming the file and line', async () => {
    const lines = [HEADER, ...handMadeFrames()];
    const second = JSON.parse(lines[2]);
    delete second.users[0].truth;
    lines[2] = JSON.stringify(second);
    const file = writeRecording('no-truth.skel.jsonl', lines);
    const failure = await new EvaluationRun(shippedDatabase()).evaluate(file).catch((error: unknown) => error);
    expect(failure).toBeInstanceOf(EvaluationError);
    expect((failure as EvaluationError).code).toBe('NO_TRUTH');
    expect((failure as Error).message).toContain(`${file}:3:`);
  });

  it('must pass on the reader’s error for an invalid line', async () => {
    const lines = [HEADER, ...handMadeFrames()];
    lines[3] = lines[3].replace('"state":"tracked"', '"state":"asleep"');
    const file = writeRecording('bad.skel.jsonl', lines);
    const failure = await new EvaluationRun(shippedDatabase()).evaluate(file).catch((error: unknown) => error);
    expect(failure).toBeInstanceOf(RecordingError);
    expect((failure as Error).message).toContain(`${file}:4:`);
  });
});
