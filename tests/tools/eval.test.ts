import { execFile } from 'node:child_process';
import { resolve } from 'node:path';
import { promisify } from 'node:util';
import { describe, expect, it } from 'vitest';
import { HEADER, handMadeFrames, writeRecording } from '../evaluation/handMadeRecording';

const root = resolve(__dirname, '../..');
const run = promisify(execFile);

/** Runs the eval CLI; resolves with its exit code and output (never rejects on exit 2). */
async function evalCommand(args: string[], viaNpm = false): Promise<{ code: number; stdout: string; stderr: string }> {
  const [command, argv] = viaNpm ? ['npm', ['run', '--silent', 'eval', '--', ...args]] : [process.execPath, [resolve(root, 'node_modules/tsx/dist/cli.mjs'), resolve(root, 'tools/eval.ts'), ...args]];
  try {
    const { stdout, stderr } = await run(command as string, argv as string[], { cwd: root, maxBuffer: 64 * 1024 * 1024 });
    return { code: 0, stdout, stderr };
  } catch (error) {
    const failure = error as { code: number; stdout: string; stderr: string };
    return { code: failure.code, stdout: failure.stdout, stderr: failure.stderr };
  }
}

const METRIC_FIELDS = ['mpjpe_mm', 'mpjpe_filled_mm', 'mpjpe_corrupt_mm', 'mpjpe_lower_mm', 'jitter', 'truth_jitter', 'detect', 'rejected_rate', 'ms_per_frame'];

function expectMetrics(metrics: Record<string, unknown>, method: string): void {
  for (const field of METRIC_FIELDS) expect(metrics, `${method}.${field}`).toHaveProperty(field);
  for (const field of ['mpjpe_mm', 'mpjpe_filled_mm', 'mpjpe_corrupt_mm', 'mpjpe_lower_mm', 'jitter', 'truth_jitter', 'rejected_rate']) {
    const value = metrics[field];
    expect(value === null || typeof value === 'number', `${method}.${field}`).toBe(true);
  }
  const time = metrics.ms_per_frame as { median: number; p99: number };
  expect(typeof time.median).toBe('number');
  expect(typeof time.p99).toBe('number');
  if (method === 'synthesis') {
    const detect = metrics.detect as Record<string, unknown>;
    for (const field of ['precision', 'recall', 'f1']) expect(detect).toHaveProperty(field);
  } else {
    expect(metrics.detect).toBeNull();
  }
}

describe('npm run eval', () => {
  it('must print one JSON object with every field of every method, and exit 0', async () => {
    const mixed = resolve(root, 'tests/fixtures/eval-mixed.skel.jsonl');
    const handMade = writeRecording('hand-made.skel.jsonl', [HEADER, ...handMadeFrames()]);
    const { code, stdout, stderr } = await evalCommand(['--json', mixed, handMade], true);
    expect(code, stderr).toBe(0);
    const report = JSON.parse(stdout);
    expect(report.version).toBe(1);
    expect(report.recordings).toBe(2);
    expect(report.frames).toBe(183);
    // Exactly the contract's four methods (the project's `standing` baseline is left out of the JSON).
    expect(Object.keys(report.methods)).toEqual(['synthesis', 'raw', 'hold', 'rest']);
    for (const [name, metrics] of Object.entries(report.methods)) expectMetrics(metrics as Record<string, unknown>, name);
    expect(report.perRecording.map((r: { file: string }) => r.file)).toEqual(['eval-mixed.skel.jsonl', 'hand-made.skel.jsonl']);
    expect(report.perRecording[1].frames).toBe(3);
    for (const recording of report.perRecording) {
      for (const [name, metrics] of Object.entries(recording.methods)) expectMetrics(metrics as Record<string, unknown>, name);
    }
    expect(report.perRecording[1].methods.raw.mpjpe_mm).toBeCloseTo(130 / 45, 2);
    expect(report.methods.synthesis.detect.f1).toBeGreaterThan(0.5);
  }, 60_000);

  it('must exit 2 with one line naming the file and line for an invalid recording', async () => {
    const lines = [HEADER, ...handMadeFrames()];
    lines[2] = '{"t": 33.3, "frame": 1, "users": [';
    const file = writeRecording('broken.skel.jsonl', lines);
    const { code, stdout, stderr } = await evalCommand(['--json', file]);
    expect(code).toBe(2);
    expect(stdout).toBe('');
    expect(stderr.trim().split('\n').pop()).toMatch(new RegExp(`^eval: .*broken\\.skel\\.jsonl:3: `));
  }, 60_000);

  it('must exit 2 naming the file and line for a recording without truth', async () => {
    const tiny = resolve(root, 'tests/fixtures/tiny/tiny.skel.jsonl');
    const { code, stdout, stderr } = await evalCommand([tiny]);
    expect(code).toBe(2);
    expect(stdout).toBe('');
    const last = stderr.trim().split('\n').pop() ?? '';
    expect(last).toContain('tiny.skel.jsonl:2:');
    expect(last).toContain('truth');
  }, 60_000);

  it('must exit 2 for a missing file and for no file at all', async () => {
    const missing = await evalCommand(['--json', resolve(root, 'tests/fixtures/no-such.skel.jsonl')]);
    expect(missing.code).toBe(2);
    expect(missing.stderr).toContain('no-such.skel.jsonl');
    const none = await evalCommand(['--json']);
    expect(none.code).toBe(2);
    expect(none.stderr).toContain('usage');
  }, 60_000);
});
