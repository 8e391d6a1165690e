import { existsSync, readFileSync, statSync } from 'node:fs';
import { resolve } from 'node:path';
import { describe, expect, it } from 'vitest';
import { parseRecordingText } from '../../src/recording/parseRecordingLine';
import type { RecordedFrame, RecordingHeader } from '../../src/recording/recordingTypes';
import { PRIVACY_KEEP, SENSOR_INDEX, SENSOR_JOINT_COUNT } from '../../src/skeleton/sensorJoints';
import { FIXTURE_BUDGET, FIXTURE_SPECS, fixtureCommand, HELD_OUT_CLIPS } from '../../src/simulation/fixtureSpecs';
import { parseSimulateArgs } from '../../src/simulation/parseSimulateArgs';
import { simulateFromBvh } from '../../src/simulation/simulateFromBvh';
import { corruptOf, distance, reportedJoint, truthPosition } from './recordingAccess';

const root = resolve(__dirname, '../..');
const readme = readFileSync(resolve(root, 'tests/fixtures/README.md'), 'utf8');
const recordings = new Map<string, { header: RecordingHeader; frames: RecordedFrame[]; text: string }>();
for (const fixture of FIXTURE_SPECS) {
  const text = readFileSync(resolve(root, fixture.file), 'utf8');
  recordings.set(fixture.file.replace(/^tests\/fixtures\/|\.skel\.jsonl$/g, ''), { ...parseRecordingText(text, fixture.file), text });
}
const privacyNulls = Array.from(PRIVACY_KEEP, (keep) => keep === 0);
const recording = (name: string) => recordings.get(name)!;

/** Frames in which `joint` is listed together with the two frames before and after (inside an episode, past its ramps). */
function interiorListedFrames(frames: RecordedFrame[], joint: number): RecordedFrame[] {
  return frames.filter((_, f) => f >= 2 && f + 2 < frames.length && [-2, -1, 0, 1, 2].every((k) => corruptOf(frames[f + k]).includes(joint)));
}

describe('tests/fixtures (simulated recordings)', () => {
  it('must all be valid recordings within the size budgets', () => {
    let total = 0;
    for (const fixture of FIXTURE_SPECS) total += statSync(resolve(root, fixture.file)).size;
    expect(total).toBeLessThan(FIXTURE_BUDGET.totalBytes);
    expect(statSync(resolve(root, 'tests/fixtures/default.skel.jsonl')).size).toBeLessThan(FIXTURE_BUDGET.defaultBytes);
    expect(recordings.size).toBe(FIXTURE_SPECS.length);
  });

  it('must be listed in the README with the exact command that made them', () => {
    for (const fixture of FIXTURE_SPECS) expect(readme).toContain(fixtureCommand(fixture));
  });

  it('must carry truth in the eval fixtures, made only from held-out clips, and none in the others', () => {
    for (const [name, { header, frames }] of recordings) {
      const simulator = header.extra?.simulator as { clip: string };
      const evaluation = name.startsWith('eval-');
      if (evaluation) expect(HELD_OUT_CLIPS).toContain(simulator.clip);
      expect(frames.every((frame) => (frame.users[0].truth !== undefined) === evaluation)).toBe(true);
    }
  });

  it('must null exactly the seven hidden joints in the privacy fixtures', () => {
    for (const name of ['eval-privacy', 'privacy-standing']) {
      for (const frame of recording(name).frames) {
        expect(frame.users[0].joints.map((joint) => joint === null)).toEqual(privacyNulls);
      }
    }
  });

  it('must lose an arm at pc 0 for several seconds in occluded-arm', () => {
    const { frames } = recording('occluded-arm');
    let longest = 0;
    for (const hand of [SENSOR_INDEX.leftHand, SENSOR_INDEX.rightHand]) {
      let run = 0;
      for (const frame of frames) {
        run = reportedJoint(frame, hand)[3] === 0 ? run + 1 : 0;
        longest = Math.max(longest, run);
      }
    }
    expect(longest).toBeGreaterThanOrEqual(90);
  });

  it('must put the merged hand within 10 cm of its hip while the true hand is away, in eval-interference', () => {
    const { frames } = recording('eval-interference');
    let checked = 0;
    for (const [hand, hip] of [[SENSOR_INDEX.leftHand, SENSOR_INDEX.leftHip], [SENSOR_INDEX.rightHand, SENSOR_INDEX.rightHip]]) {
      for (const frame of interiorListedFrames(frames, hand)) {
        expect(reportedJoint(frame, hand)[3]).toBe(1);
        expect(distance(reportedJoint(frame, hand), truthPosition(frame, hip))).toBeLessThan(100);
        if (distance(truthPosition(frame, hand), truthPosition(frame, hip)) > 200) checked++;
      }
    }
    expect(checked).toBeGreaterThan(30);
  });

  it('must bend a knee the wrong way in eval-backwards-legs', () => {
    const { frames } = recording('eval-backwards-legs');
    let checked = 0;
    for (const side of ['left', 'right'] as const) {
      const [hip, knee, foot] = side === 'left' ? [SENSOR_INDEX.leftHip, SENSOR_INDEX.leftKnee, SENSOR_INDEX.leftFoot] : [SENSOR_INDEX.rightHip, SENSOR_INDEX.rightKnee, SENSOR_INDEX.rightFoot];
      for (const frame of interiorListedFrames(frames, knee)) {
        // Knee flexion seen from the side: the reported knee lies behind the hip–foot line, the true one in front.
        const l = truthPosition(frame, SENSOR_INDEX.leftHip);
        const r = truthPosition(frame, SENSOR_INDEX.rightHip);
        const forward = [l[2] - r[2], 0, -(l[0] - r[0])];
        const offset = (positions: (j: number) => number[]): number => {
          const h = positions(hip);
          const k = positions(knee);
          const f = positions(foot);
          const d = [f[0] - h[0], f[1] - h[1], f[2] - h[2]];
          const along = ((k[0] - h[0]) * d[0] + (k[1] - h[1]) * d[1] + (k[2] - h[2]) * d[2]) / (d[0] ** 2 + d[1] ** 2 + d[2] ** 2);
          const off = [k[0] - h[0] - along * d[0], k[1] - h[1] - along * d[1], k[2] - h[2] - along * d[2]];
          return (off[0] * forward[0] + off[2] * forward[2]) / Math.hypot(forward[0], forward[2]);
        };
        expect(reportedJoint(frame, knee)[3]).toBe(1);
        expect(offset((j) => truthPosition(frame, j))).toBeGreaterThan(-10);
        expect(offset((j) => reportedJoint(frame, j))).toBeLessThan(-50);
        checked++;
      }
    }
    expect(checked).toBeGreaterThan(40);
  });

  it('must keep every corruption of eval-jumps to 2–6 frames of 20–40 cm', () => {
    const { frames } = recording('eval-jumps');
    for (let j = 0; j < SENSOR_JOINT_COUNT; j++) {
      let run = 0;
      frames.forEach((frame, f) => {
        if (corruptOf(frame).includes(j)) {
          run++;
          const jump = distance(reportedJoint(frame, j), truthPosition(frame, j));
          expect(jump).toBeGreaterThan(150);
          expect(jump).toBeLessThan(450);
        }
        if (run > 0 && (!corruptOf(frame).includes(j) || f === frames.length - 1)) {
          expect(run).toBeGreaterThanOrEqual(2);
          expect(run).toBeLessThanOrEqual(6);
          run = 0;
        }
      });
    }
  });

  it('must mark lost and inferred joints of eval-occlusion as corrupt', () => {
    const confidences = new Set<number>();
    for (const frame of recording('eval-occlusion').frames) {
      frame.users[0].joints.forEach((joint, j) => {
        if (joint === null || joint[3] === 1) return;
        confidences.add(joint[3]);
        expect(corruptOf(frame)).toContain(j);
      });
    }
    expect([...confidences].sort()).toEqual([0, 0.5]);
  });

  const swap = FIXTURE_SPECS.find((fixture) => fixture.file.endsWith('/eval-swap.skel.jsonl'))!;
  const swapCommand = parseSimulateArgs(swap.args);
  const swapBvh = swapCommand.kind === 'run' ? resolve(root, swapCommand.command.bvh) : '';
  it('must come out byte for byte the same when rebuilt (eval-swap)', () => {
    expect(existsSync(swapBvh), `${swapBvh} is missing: the motion capture is read from ../shared/mocap/cmu beside the repository`).toBe(true);
    if (swapCommand.kind !== 'run') throw new Error('expected a run command');
    const { text } = simulateFromBvh(swapCommand.command, readFileSync(swapBvh, 'utf8'));
    expect(text).toBe(recording('eval-swap').text);
  });
});
