import { execFile } from 'node:child_process';
import { existsSync, mkdtempSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { dirname, join, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';
import { promisify } from 'node:util';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { readSegmentDatabase } from '../../src/database/readSegmentDatabase';
import { cmuBvhText } from '../motion/cmuBvh';

const run = promisify(execFile);
// Each case starts `npx tsx` (about a second before the build itself); the full rebuild takes
// about 7 s on an idle 2-core machine, but more than 60 s was seen while the two cores ran other
// test suites as well. The timeouts leave room for that.
/** The repository root, from this file's place in it (tests/tools/). */
const REPO_ROOT = resolve(dirname(fileURLToPath(import.meta.url)), '../..');
/** The shared motion capture beside the repository, as in a fresh clone on CI. */
const SHARED_CMU = resolve(REPO_ROOT, '../shared/mocap/cmu');
const SHIPPED = resolve(REPO_ROOT, 'public/segments.bin');

let scratch: string;

/** Runs tools/build-segments.ts through npx tsx, as `npm run build:segments` does. */
async function buildSegments(args: string[]): Promise<{ stdout: string; stderr: string }> {
  return run('npx', ['tsx', 'tools/build-segments.ts', ...args], { cwd: REPO_ROOT, maxBuffer: 16 * 1024 * 1024 });
}

beforeAll(() => {
  scratch = mkdtempSync(join(tmpdir(), 'hoten-build-segments-'));
  const frameTime = (1 / 120).toFixed(12);
  // Two short takes: arms waving at different rates, the second one walking forward.
  writeFileSync(
    join(scratch, 'wave.bvh'),
    cmuBvhText({ frames: 240, frameTime, rotation: (joint, f) => (joint === 'LeftArm' ? [60 * Math.sin(f / 15), 0, 10] : joint === 'RightForeArm' ? [0, 40 * Math.sin(f / 9), 0] : [0, 0, 0]) }),
  );
  writeFileSync(
    join(scratch, 'walk.bvh'),
    cmuBvhText({
      frames: 180,
      frameTime,
      root: (f) => [0, 17 + 0.2 * Math.sin(f / 10), 0.12 * f],
      rotation: (joint, f) => (joint === 'LeftUpLeg' ? [0, 0, 25 * Math.sin(f / 12)] : joint === 'RightUpLeg' ? [0, 0, -25 * Math.sin(f / 12)] : joint === 'Spine' ? [3, 0, 0] : [0, 0, 0]),
    }),
  );
});

afterAll(() => {
  rmSync(scratch, { recursive: true, force: true });
});

describe('build-segments', () => {
  it('must build the same bytes twice from the same BVH folder, and a database the reader accepts', async () => {
    const outA = join(scratch, 'a.bin');
    const outB = join(scratch, 'b.bin');
    const [a, b] = await Promise.all([buildSegments(['--bvh', scratch, '--out', outA, '--json']), buildSegments(['--bvh', scratch, '--out', outB, '--json'])]);
    const bytesA = readFileSync(outA);
    const bytesB = readFileSync(outB);
    expect(bytesA.equals(bytesB)).toBe(true);
    expect(a.stdout).toBe(b.stdout.replace(outB, outA));
    const summary = JSON.parse(a.stdout) as { clips: number; frames: number; segments: number; bytes: number; maxQuantisationErrorDeg: number; out: string };
    const database = readSegmentDatabase(new Uint8Array(bytesA));
    expect(database.meta.clips).toEqual(['walk', 'wave']);
    expect(summary.clips).toBe(2);
    expect(summary.frames).toBe(database.frames);
    expect(summary.segments).toBe(database.segments);
    expect(summary.bytes).toBe(bytesA.byteLength);
    expect(summary.maxQuantisationErrorDeg).toBeLessThan(0.1);
    expect(summary.out).toBe(outA);
    expect(a.stderr).toMatch(/imported 2 clips/);
  }, 60_000);

  it('must refuse bad thresholds and a missing folder with a message and exit code 2', async () => {
    const cases = [['--g', '0'], ['--T', '1.5'], ['--bvh', join(scratch, 'missing')]];
    const failures = await Promise.all(
      cases.map((args) =>
        buildSegments([...args, '--out', join(scratch, 'never.bin')]).then(
          () => undefined,
          (error: { code: number; stderr: string }) => error,
        ),
      ),
    );
    for (const failure of failures) {
      expect(failure?.code).toBe(2);
      expect(failure?.stderr).toMatch(/^build-segments: /);
    }
    expect(failures[0]?.stderr).toMatch(/--g 0: expected a positive number of metres/);
    expect(failures[1]?.stderr).toMatch(/--T 1.5: expected a whole number of frames ≥ 2/);
    expect(failures[2]?.stderr).toMatch(/cannot read the motion folder/);
    expect(existsSync(join(scratch, 'never.bin'))).toBe(false);
  }, 60_000);

  it('must match the committed public/segments.bin when rebuilt from ../shared/mocap/cmu', async () => {
    const out = join(scratch, 'shipped.bin');
    await buildSegments(['--bvh', SHARED_CMU, '--out', out]);
    const rebuilt = readFileSync(out);
    const shipped = readFileSync(SHIPPED);
    // Byte for byte: the build is deterministic, so any difference means the committed asset is
    // stale (the importer, the segmentation or the thresholds changed): run npm run build:segments.
    expect(shipped.byteLength, 'public/segments.bin size differs from a fresh build; run npm run build:segments and commit it').toBe(rebuilt.byteLength);
    expect(shipped.equals(rebuilt), 'public/segments.bin differs from a fresh build; run npm run build:segments and commit it').toBe(true);
  }, 180_000);
});
