import { spawn } from 'node:child_process';
import { existsSync, mkdtempSync, readFileSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join, resolve } from 'node:path';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { parseSimulateArgs } from '../../src/simulation/parseSimulateArgs';
import { simulateFromBvh } from '../../src/simulation/simulateFromBvh';

const root = resolve(__dirname, '../..');
const tsx = resolve(root, 'node_modules/.bin/tsx');
const walkClip = resolve(root, '../shared/mocap/cmu/16_15.bvh');
const teapotClip = resolve(root, '../shared/mocap/cmu/29_03.bvh');
const hasWalkClip = existsSync(walkClip) && existsSync(teapotClip);
const scratch = mkdtempSync(join(tmpdir(), 'simulate-cli-'));

interface Run {
  status: number | null;
  /** The tool's own lines on stderr (Node may add deprecation warnings of dependencies). */
  lines: string[];
}

function simulate(args: string[]): Promise<Run> {
  return new Promise((resolveRun, reject) => {
    const child = spawn(tsx, ['tools/simulate.ts', ...args], { cwd: root });
    let stderr = '';
    child.stderr.on('data', (chunk: Buffer) => (stderr += chunk.toString('utf8')));
    child.on('error', reject);
    child.on('close', (status) => resolveRun({ status, lines: stderr.split('\n').filter((line) => line.startsWith('simulate:')) }));
  });
}

const walkArgs = ['--bvh', walkClip, '--scenario', 'jumps', '--seed', '3', '--duration', '2', '--out', join(scratch, 'walk.skel.jsonl')];
const webcamArgs = ['--bvh', walkClip, '--scenario', 'occlusion', '--profile', 'webcam', '--seed', '3', '--duration', '2', '--out', join(scratch, 'webcam.skel.jsonl')];
const groupArgs = ['--bvh', walkClip, '--bvh', teapotClip, '--people', '2', '--cross', '--scenario', 'clean', '--seed', '3', '--duration', '2', '--out', join(scratch, 'group.skel.jsonl')];
let group: Run;
let missing: Run;
let badSeed: Run;
let walk: Run;
let webcam: Run;
let badProfile: Run;

// The runs start together: each tsx start-up takes a second or two.
beforeAll(async () => {
  [missing, badSeed, walk, webcam, badProfile, group] = await Promise.all([
    simulate(['--bvh', 'no/such/clip.bvh', '--scenario', 'clean', '--seed', '1', '--out', join(scratch, 'x.skel.jsonl')]),
    simulate(['--bvh', walkClip, '--scenario', 'clean', '--seed', 'abc', '--out', join(scratch, 'x.skel.jsonl')]),
    hasWalkClip ? simulate(walkArgs) : Promise.resolve({ status: null, lines: [] }),
    hasWalkClip ? simulate(webcamArgs) : Promise.resolve({ status: null, lines: [] }),
    simulate(['--bvh', walkClip, '--scenario', 'clean', '--profile', 'kinect3', '--seed', '1', '--out', join(scratch, 'x.skel.jsonl')]),
    hasWalkClip ? simulate(groupArgs) : Promise.resolve({ status: null, lines: [] }),
  ]);
}, 30_000);

afterAll(() => rmSync(scratch, { recursive: true, force: true }));

describe('tools/simulate.ts', () => {
  it('must exit with 2 and one line naming a missing BVH file', () => {
    expect(missing.status).toBe(2);
    expect(missing.lines).toHaveLength(1);
    expect(missing.lines[0]).toContain('no/such/clip.bvh');
    expect(missing.lines[0]).toContain('file not found');
  });

  // Unknown scenarios and the other bad options take the same path (parseSimulateArgs.test.ts).
  it('must exit with 2 and one line for a bad seed', () => {
    expect(badSeed.status).toBe(2);
    expect(badSeed.lines).toHaveLength(1);
    expect(badSeed.lines[0]).toContain('--seed abc');
  });

  it('must write exactly the text simulateFromBvh makes for the command', () => {
    expect(hasWalkClip, 'the walk clip of ../shared/mocap/cmu is missing beside the repository').toBe(true);
    for (const [run, args, file] of [[walk, walkArgs, 'walk.skel.jsonl'], [webcam, webcamArgs, 'webcam.skel.jsonl']] as const) {
      expect(run.status).toBe(0);
      const parsed = parseSimulateArgs(args);
      if (parsed.kind !== 'run') throw new Error('expected a run command');
      const { text } = simulateFromBvh(parsed.command, readFileSync(walkClip, 'utf8'));
      expect(readFileSync(join(scratch, file), 'utf8')).toBe(text);
    }
    expect(readFileSync(join(scratch, 'webcam.skel.jsonl'), 'utf8')).toContain('(sensor profile webcam)');
  });

  it('must read every --bvh file of a group and write what simulateFromBvh makes of them', () => {
    expect(hasWalkClip, 'the clips of ../shared/mocap/cmu are missing beside the repository').toBe(true);
    expect(group.status).toBe(0);
    const parsed = parseSimulateArgs(groupArgs);
    if (parsed.kind !== 'run') throw new Error('expected a run command');
    const { text } = simulateFromBvh(parsed.command, readFileSync(walkClip, 'utf8'), [readFileSync(teapotClip, 'utf8')]);
    expect(readFileSync(join(scratch, 'group.skel.jsonl'), 'utf8')).toBe(text);
    expect(text).toContain('"clip":"29_03"');
  });

  it('must exit with 2 and one line for an unknown sensor profile', () => {
    expect(badProfile.status).toBe(2);
    expect(badProfile.lines).toHaveLength(1);
    expect(badProfile.lines[0]).toContain('--profile kinect3');
  });
});
