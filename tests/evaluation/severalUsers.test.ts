import { beforeAll, describe, expect, it } from 'vitest';
import type { EvaluationReport, UserReport } from '../../src/evaluation/evaluationReport';
import { parseUserSelection } from '../../src/evaluation/userSelection';
import { EvaluationError } from '../../src/evaluation/EvaluationError';
import { formatFrameLine, formatHeaderLine } from '../../src/recording/formatRecording';
import type { RecordedFrame, RecordedUser } from '../../src/recording/recordingTypes';
import { simulateRecording } from '../../src/simulation/simulateRecording';
import { gestureClip } from '../simulation/syntheticClip';
import { writeRecording, evalCommand } from './handMadeRecording';


async function evalJson(args: string[]): Promise<EvaluationReport> {
  const { code, stdout, stderr } = await evalCommand(['--json', ...args]);
  expect(code, stderr).toBe(0);
  return JSON.parse(stdout);
}

/** The metrics without the wall times (which differ from run to run). */
function withoutTimes(value: unknown): unknown {
  return JSON.parse(JSON.stringify(value, (key, field) => (key === 'ms_per_frame' ? undefined : field)));
}

/**
 * Two simulated people, 3 s, mixed failures, crossing (so they hide each other and swap ids),
 * and person 2 only entering in frame 10: users of a frame are listed by id.
 */
const simulated = simulateRecording(gestureClip(6), { scenario: 'mixed', seed: 3, rate: 3, people: 2, cross: true, durationSeconds: 3 });
const LATE_FRAMES = 10;
const frames: RecordedFrame[] = simulated.frames.map((frame) => ({ ...frame, users: frame.frame < LATE_FRAMES ? frame.users.filter((user) => user.id === 1) : frame.users }));

/** A recording of these frames keeping only the users `keep` accepts (the frames stay, possibly empty). */
function recordingOf(name: string, keep: (users: RecordedUser[]) => RecordedUser[]): string {
  const lines = [formatHeaderLine(simulated.header), ...frames.map((frame) => formatFrameLine({ ...frame, users: keep(frame.users) }))];
  return writeRecording(name, lines);
}

const both = recordingOf('both.skel.jsonl', (users) => users);
const onlyId = (id: number) => (users: RecordedUser[]) => users.filter((user) => user.id === id);

let all: EvaluationReport;
let plain: EvaluationReport;
/** `all.users` of one id. */
const userOf = (id: number): UserReport => all.users![String(id)];
beforeAll(async () => {
  [all, plain] = await Promise.all([evalJson(['--user', 'all', both]), evalJson([both])]);
}, 60_000);

describe('npm run eval with several users', () => {
  it('must keep the contract’s output without --user: the first user of each frame, and no new fields', async () => {
    expect(Object.keys(plain)).toEqual(['version', 'recordings', 'frames', 'methods', 'perRecording']);
    const firstOnly = await evalJson([recordingOf('first.skel.jsonl', (users) => users.slice(0, 1))]);
    expect(withoutTimes(plain.methods)).toEqual(withoutTimes(firstOnly.methods));
  });

  it('must report every user id under `users` with --user all, the contract’s fields staying the first user’s', () => {
    expect(Object.keys(all.users!)).toEqual(['1', '2']);
    expect(all.recordings).toBe(1);
    expect(all.frames).toBe(frames.length);
    expect(withoutTimes(all.methods)).toEqual(withoutTimes(plain.methods));
    expect(withoutTimes(all.perRecording)).toEqual(withoutTimes(plain.perRecording));
    expect(userOf(1)).toMatchObject({ recordings: 1, frames: frames.length, framesWithUser: frames.length });
    expect(userOf(2)).toMatchObject({ recordings: 1, frames: frames.length, framesWithUser: frames.length - LATE_FRAMES });
    expect(userOf(2).perRecording).toMatchObject([{ file: 'both.skel.jsonl', frames: frames.length, framesWithUser: frames.length - LATE_FRAMES }]);
    expect(Object.keys(userOf(1).methods)).toEqual(['synthesis', 'raw', 'hold', 'rest']);
    expect(userOf(1).methods.synthesis.mpjpe_mm).not.toBe(userOf(2).methods.synthesis.mpjpe_mm);
    expect(userOf(1).methods.raw.mpjpe_corrupt_mm).not.toBe(userOf(2).methods.raw.mpjpe_corrupt_mm);
  });

  it('must score each user exactly as a recording of that user alone, on a pipeline of its own', async () => {
    for (const id of [1, 2]) {
      const alone = await evalJson([recordingOf(`alone-${id}.skel.jsonl`, onlyId(id))]);
      expect(withoutTimes(userOf(id).methods), `user ${id}`).toEqual(withoutTimes(alone.methods));
    }
  }, 60_000);

  it('must score the user with the given id with --user ID, and say which', async () => {
    const second = await evalJson(['--user', '2', both]);
    expect(second.user).toBe(2);
    expect(second.users).toBeUndefined();
    expect(withoutTimes(second.methods)).toEqual(withoutTimes(userOf(2).methods));
  }, 60_000);

  it('must exit 2 with one line naming the file for an id no frame has', async () => {
    const { code, stdout, stderr } = await evalCommand(['--json', '--user', '7', both]);
    expect(code).toBe(2);
    expect(stdout).toBe('');
    // The progress line `eval: FILE`, then the message.
    expect(stderr.trim().split('\n')).toEqual([`eval: ${both}`, expect.stringMatching(/^eval: .*: --user 7: no user with id 7 .*ids present: 1, 2/)]);
    expect(stderr).toContain(`eval: ${both}: --user 7`);
  }, 60_000);

  it('must print a section per user in the readable table', async () => {
    const { code, stdout } = await evalCommand(['--user', 'all', both]);
    expect(code).toBe(0);
    expect(stdout).toContain('the first user of each frame, all recordings pooled');
    expect(stdout).toContain(`user 1 (in ${frames.length} of ${frames.length} frames, 1 recording(s)) — pooled:`);
    expect(stdout).toContain(`user 2 (in ${frames.length - LATE_FRAMES} of ${frames.length} frames, 1 recording(s)) — pooled:`);
  }, 60_000);
});

describe('parseUserSelection', () => {
  it('must take a positive id or all, and refuse anything else with BAD_ARGUMENT', () => {
    expect(parseUserSelection('3')).toBe(3);
    expect(parseUserSelection('all')).toBe('all');
    for (const bad of ['0', '-1', '1.5', 'first', '', undefined]) {
      expect(() => parseUserSelection(bad)).toThrow(EvaluationError);
      try {
        parseUserSelection(bad);
      } catch (error) {
        expect((error as EvaluationError).code).toBe('BAD_ARGUMENT');
      }
    }
  });
});
