/**
 * A hand-made 3-frame evaluation recording whose scores can be worked out by hand, written to a
 * temporary folder. Joint j stands at B_j = (100·j, 1000, 2000) mm and everything rises 10 mm per
 * frame; every joint is reported with pc = 1 except:
 *   frame 0: truth of joint 0 is 30 mm off the report (x); joint 0 is listed as corrupt
 *   frame 1: truth of joint 1 is 40 mm off the report (z)
 *   frame 2: joint 2 is null (raw and hold keep frame 1's report: 10 mm low);
 *            joint 3 has pc = 0 at a position 50 mm off (raw uses it; hold keeps frame 1's: 10 mm)
 * So raw errs 30 + 40 + 10 + 50 = 130 mm over 45 pairs, hold 30 + 40 + 10 + 10 = 90 mm.
 */
import { mkdtempSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join, resolve } from 'node:path';
import { runEvaluationCommand } from '../../src/evaluation/evaluationCommand';
import { SENSOR_JOINTS } from '../../src/skeleton/sensorJoints';

type Joint = [number, number, number, number, number, number, number, number, number] | null;

export const HEADER = JSON.stringify({ format: 'skeleton-recording', version: 1, fps: 30, units: 'mm', joints: SENSOR_JOINTS, source: 'hand-made evaluation fixture' });

/** The three frame lines. */
export function handMadeFrames(): string[] {
  const lines: string[] = [];
  for (let t = 0; t < 3; t++) {
    const joints: Joint[] = [];
    const truth: [number, number, number][] = [];
    for (let j = 0; j < 15; j++) {
      const reported: [number, number, number] = [100 * j, 1000 + 10 * t, 2000];
      joints.push([...reported, 1, 0, 0, 0, 1, 0]);
      truth.push([...reported]);
    }
    const corrupt: number[] = [];
    if (t === 0) {
      truth[0][0] += 30;
      corrupt.push(0);
    }
    if (t === 1) truth[1][2] += 40;
    if (t === 2) {
      joints[2] = null;
      joints[3] = [300, 1020, 2050, 0, 0, 0, 0, 1, 0];
    }
    lines.push(JSON.stringify({ t: (t * 1000) / 30, frame: t, users: [{ id: 1, state: 'tracked', joints, truth: { positions: truth, corrupt } }] }));
  }
  return lines;
}

/** Writes `lines` (header first) to a new temporary file and returns its path. */
export function writeRecording(name: string, lines: string[]): string {
  const folder = mkdtempSync(join(tmpdir(), 'hoten-eval-'));
  const file = join(folder, name);
  writeFileSync(file, lines.join('\n') + '\n');
  return file;
}

/**
 * A hand-made 6-frame take without truth (a real sensor's recording, as `--without-truth` reads
 * it). Joint j stands still at (100·j, 1000, 2000) mm with pc = 1, except:
 *   joint 0 moves along x by f³ mm in frame f (third difference 6 mm: 6 mm · 30³ / 1000 = 162 m/s³)
 *   joint 2 is null in frame 4
 *   joint 3 has pc = 0 in frame 1 (present, not tracked)
 *   joint 5 has pc = 0.5 throughout (inferred, still present with pc > 0)
 * The input jitter counts the joints present with pc > 0 in four consecutive frames: 14 in
 * frame 3 (not joint 3), 13 in frame 4 (not 2, not 3), 14 in frame 5 (not 2), so it is
 * 3 · 162 / 41 m/s³. raw's own jitter is over all 15 joints: 3 · 162 / 45.
 */
export function handMadeTakeFrames(): string[] {
  const lines: string[] = [];
  for (let f = 0; f < 6; f++) {
    const joints: Joint[] = [];
    for (let j = 0; j < 15; j++) joints.push([100 * j, 1000, 2000, j === 5 ? 0.5 : 1, 0, 0, 0, 1, 0]);
    joints[0]![0] = f ** 3;
    if (f === 4) joints[2] = null;
    if (f === 1) joints[3]![3] = 0;
    lines.push(JSON.stringify({ t: (f * 1000) / 30, frame: f, users: [{ id: 1, state: 'tracked', joints }] }));
  }
  return lines;
}

/** The shipped segment database, for in-process eval runs. */
export const SHIPPED_DATABASE = resolve(__dirname, '../../public/segments.bin');

/** Runs `npm run eval` in-process on the shipped database; resolves with its exit code and output. */
export async function evalCommand(args: string[]): Promise<{ code: number; stdout: string; stderr: string }> {
  let stdout = '';
  let stderr = '';
  const code = await runEvaluationCommand(args, { stdout: (text) => (stdout += text), stderr: (text) => (stderr += text) }, { database: SHIPPED_DATABASE });
  return { code, stdout, stderr };
}
