import { mkdirSync, mkdtempSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { loadBvhFolder } from '../../src/motion/loadBvhFolder';
import { MotionImportError } from '../../src/motion/MotionImportError';
import { cmuBvhText } from './cmuBvh';

let folder: string;

beforeAll(() => {
  folder = mkdtempSync(join(tmpdir(), 'hoten-bvh-folder-'));
  const frameTime = (1 / 120).toFixed(12);
  // Written out of order: the loader sorts by name.
  writeFileSync(join(folder, 'b_walk.bvh'), cmuBvhText({ frames: 25, frameTime, root: (f) => [0.1 * f, 17, 0], rotation: (joint, f) => (joint === 'LeftArm' ? [f, 0, 0] : [0, 0, 0]) }));
  writeFileSync(join(folder, 'a_wave.bvh'), cmuBvhText({ frames: 49, frameTime, rotation: (joint, f) => (joint === 'RightArm' ? [10 + f, 0, 0] : [0, 0, 0]) }));
  writeFileSync(join(folder, 'notes.txt'), 'not motion');
  mkdirSync(join(folder, 'empty'));
});

afterAll(() => {
  rmSync(folder, { recursive: true, force: true });
});

function codeOf(run: () => unknown): string | undefined {
  try {
    run();
  } catch (error) {
    expect(error).toBeInstanceOf(MotionImportError);
    return (error as MotionImportError).code;
  }
  return undefined;
}

describe('loadBvhFolder', () => {
  it('must import every .bvh file, sorted by name, named after the file', () => {
    const results = loadBvhFolder(folder);
    expect(results.map((result) => result.clip.name)).toEqual(['a_wave', 'b_walk']);
    // 49 frames at 120 fps = 0.4 s → 13 frames at 30 fps; b_walk's frame 0 is an all-zero T-pose and is dropped.
    expect(results[0].clip.frames).toBe(13);
    expect(results[1].droppedTPose).toBe(true);
    expect(results[1].sourceFrames).toBe(24);
  });

  it('must leave out excluded clips and apply per-file frame rates', () => {
    const results = loadBvhFolder(folder, { exclude: ['b_walk'], fpsOverrides: { a_wave: 60 } });
    expect(results.map((result) => result.clip.name)).toEqual(['a_wave']);
    expect(results[0].sourceFps).toBe(60);
    expect(results[0].clip.frames).toBe(25);
  });

  it('must refuse an exclusion that names no file, an empty folder and a missing folder', () => {
    expect(codeOf(() => loadBvhFolder(folder, { exclude: ['c_none'] }))).toBe('BVH_PARSE_FAILED');
    expect(codeOf(() => loadBvhFolder(join(folder, 'empty')))).toBe('BVH_NO_FRAMES');
    expect(codeOf(() => loadBvhFolder(join(folder, 'missing')))).toBe('BVH_PARSE_FAILED');
    expect(codeOf(() => loadBvhFolder(join(folder, 'notes.txt')))).toBe('BVH_PARSE_FAILED');
  });
});
