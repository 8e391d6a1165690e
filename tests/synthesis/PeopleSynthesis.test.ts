import { readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { describe, expect, it } from 'vitest';
import { readSegmentDatabase } from '../../src/database/readSegmentDatabase';
import { parseRecordingText } from '../../src/recording/parseRecordingLine';
import type { RecordedFrame, RecordedUser } from '../../src/recording/recordingTypes';
import { FORGET_AFTER_MS, MAX_PEOPLE, PeopleSynthesis } from '../../src/synthesis/PeopleSynthesis';
import { createSensorFrame, sensorFrameFromUser } from '../../src/synthesis/sensorFrame';
import { SynthesisPipeline } from '../../src/synthesis/SynthesisPipeline';
import { importBvh } from '../../src/motion/bvhImport';
import { simulateRecording } from '../../src/simulation/simulateRecording';

const database = readSegmentDatabase(new Uint8Array(readFileSync(fileURLToPath(new URL('../../public/segments.bin', import.meta.url)))));
const load = (name: string): RecordedFrame[] => parseRecordingText(readFileSync(fileURLToPath(new URL(`../fixtures/${name}`, import.meta.url)), 'utf8')).frames;

/** The user of a frame as a pipeline sees it (no truth), moved by dx mm and given an id. */
function person(frame: RecordedFrame, id: number, dx: number): RecordedUser {
  const user = frame.users[0];
  return { id, state: user.state, joints: user.joints.map((j) => (j === null ? null : [j[0] + dx, ...j.slice(1)] as RecordedUser['joints'][number])) };
}

/** Two people who walk past each other: A from the left to the right, B the other way. */
function swappingPlaces(): { frames: { t: number; users: RecordedUser[] }[]; a: RecordedUser[]; b: RecordedUser[] } {
  const first = load('eval-occlusion.skel.jsonl');
  const second = load('eval-interference.skel.jsonl');
  const n = Math.min(first.length, second.length);
  const a: RecordedUser[] = [];
  const b: RecordedUser[] = [];
  const frames = [];
  for (let i = 0; i < n; i++) {
    const shift = -900 + (1800 * i) / (n - 1);
    a.push(person(first[i], 1, shift));
    b.push(person(second[i], 2, -shift));
    frames.push({ t: first[i].t, users: i % 2 === 0 ? [a[i], b[i]] : [b[i], a[i]] });
  }
  return { frames, a, b };
}

/** What one pipeline alone gives for one person's frames: the predicted positions per frame. */
function alone(users: RecordedUser[], times: number[]): Float32Array[] {
  const pipeline = new SynthesisPipeline(database);
  const frame = createSensorFrame();
  return users.map((user, i) => {
    sensorFrameFromUser(user, frame);
    return Float32Array.from(pipeline.processFrame(frame, times[i]).predictedPositions);
  });
}

describe('PeopleSynthesis', () => {
  it('must give each of two people who swap places exactly what a pipeline of their own gives (no shared state)', () => {
    const { frames, a, b } = swappingPlaces();
    const times = frames.map((f) => f.t);
    const people = new PeopleSynthesis(database);
    const together: Record<number, Float32Array[]> = { 1: [], 2: [] };
    for (const frame of frames) {
      const result = people.processFrame(frame.users, frame.t);
      expect(result.people.map((p) => p.userId)).toEqual(frame.users.map((u) => u.id));
      for (const p of result.people) together[p.userId].push(Float32Array.from(p.output.predictedPositions));
    }
    const aloneA = alone(a, times);
    const aloneB = alone(b, times);
    for (let i = 0; i < frames.length; i++) {
      expect(together[1][i]).toEqual(aloneA[i]);
      expect(together[2][i]).toEqual(aloneB[i]);
    }
    // And the two really are different people in different places.
    expect(Math.abs(together[1][0][0] - together[2][0][0])).toBeGreaterThan(1000);
  });

  it('must forget an id missing for FORGET_AFTER_MS and start a returning person fresh', () => {
    const frames = load('eval-clean.skel.jsonl');
    const people = new PeopleSynthesis(database);
    for (let i = 0; i < 30; i++) people.processFrame([person(frames[i], 1, 0), person(frames[i], 2, 1200)], frames[i].t);
    const firstTwo = people.pipelineOf(2);
    const last = frames[29].t;
    // Person 2 is missing for a while: kept until FORGET_AFTER_MS, then dropped.
    people.processFrame([person(frames[30], 1, 0)], last + FORGET_AFTER_MS - 100);
    expect(people.userIds).toEqual([1, 2]);
    people.processFrame([person(frames[31], 1, 0)], last + FORGET_AFTER_MS + 100);
    expect(people.userIds).toEqual([1]);
    people.processFrame([person(frames[32], 1, 0), person(frames[32], 2, 1200)], last + FORGET_AFTER_MS + 133);
    expect(people.pipelineOf(2)).toBeDefined();
    expect(people.pipelineOf(2)).not.toBe(firstTwo);
  });

  it('must keep the nearest MAX_PEOPLE of a crowd and say how many it left out', () => {
    const frame = load('eval-clean.skel.jsonl')[0];
    const crowd = Array.from({ length: MAX_PEOPLE + 2 }, (_, k) => {
      const user = person(frame, k + 1, k * 400);
      // Users 2 and 5 stand 2 m further back.
      if (k === 1 || k === 4) for (const j of user.joints) if (j) j[2] += 2000;
      return user;
    });
    const result = new PeopleSynthesis(database).processFrame(crowd, 0);
    expect(result.truncated).toBe(2);
    expect(result.people.map((p) => p.userId)).toEqual([1, 3, 4, 6, 7, 8]);
  });

  it('must apply a config change to every person', () => {
    const frames = load('eval-clean.skel.jsonl');
    const people = new PeopleSynthesis(database);
    for (let i = 0; i < 45; i++) people.processFrame([person(frames[i], 1, 0), person(frames[i], 2, 1200)], frames[i].t);
    people.configure({ privacy: true });
    const result = people.processFrame([person(frames[45], 1, 0), person(frames[45], 2, 1200), person(frames[45], 3, -1200)], frames[45].t);
    for (const p of result.people) expect(p.output.jointReliable[8]).toBe(0); // the torso is never kept in privacy
    expect(() => people.configure({ k: 0 })).toThrow(RangeError);
  });
});

describe('PeopleSynthesis on simulated people', () => {
  const clip = (name: string) => importBvh(readFileSync(fileURLToPath(new URL(`../../../shared/mocap/cmu/${name}.bvh`, import.meta.url)), 'utf8'), { name }).clip;
  const heldOut = [clip('29_03'), clip('14_25')];

  const take = simulateRecording(heldOut, { scenario: 'clean', seed: 21, people: 2, cross: true, durationSeconds: 6, includeTruth: true });

  /** Runs the take through PeopleSynthesis: per person (pipeline), the mean error against the truth of the entry it was given; and the hidden joints' verdicts. */
  function run() {
    const people = new PeopleSynthesis(database);
    const error: Record<number, { sum: number; n: number }> = {};
    let hidden = 0;
    let hiddenRejected = 0;
    for (const frame of take.frames) {
      const users = frame.users.map(({ truth: _truth, ...user }) => user);
      const result = people.processFrame(users, frame.t);
      for (const p of result.people) {
        const truth = frame.users.find((u) => u.id === p.userId)!.truth!;
        const e = (error[p.person] ??= { sum: 0, n: 0 });
        for (let j = 0; j < 15; j++) {
          const [x, y, z] = truth.positions[j];
          e.sum += Math.hypot(p.output.predictedPositions[j * 3] - x, p.output.predictedPositions[j * 3 + 1] - y, p.output.predictedPositions[j * 3 + 2] - z);
          e.n++;
          if (truth.corrupt.includes(j)) {
            hidden++;
            if (p.output.jointReliable[j] === 0) hiddenRejected++;
          }
        }
      }
    }
    return { people, mean: Object.fromEntries(Object.entries(error).map(([person, e]) => [person, e.sum / e.n])), hidden, hiddenRejected };
  }

  it('must keep each pipeline with its person when the sensor exchanges the ids of two people who cross', () => {
    const { people, mean } = run();
    expect(people.swaps).toBe(1);
    // Person 1 walks in front and is never hidden: under id 1 and then id 2, its pipeline stays on it.
    // (Given the other person's skeleton at the exchange, it would jump by the half metre between them.)
    expect(mean[1]).toBeLessThan(30);
  });

  it('must replace the joints of a person hidden behind another, not take them from the sensor', () => {
    const { hidden, hiddenRejected } = run();
    expect(hidden).toBeGreaterThan(50);
    expect(hiddenRejected / hidden).toBeGreaterThan(0.9);
  });
});
