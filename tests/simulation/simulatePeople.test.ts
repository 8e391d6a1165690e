import { describe, expect, it } from 'vitest';
import { parseRecordingText } from '../../src/recording/parseRecordingLine';
import type { RecordedFrame, RecordedUser } from '../../src/recording/recordingTypes';
import { SENSOR_INDEX, SENSOR_JOINT_COUNT } from '../../src/skeleton/sensorJoints';
import { markHiddenJoints } from '../../src/simulation/bodyOcclusion';
import { REUSE_OFFSET_SECONDS } from '../../src/simulation/clipWindows';
import { describeRecording } from '../../src/simulation/describeRecording';
import { formatSimulatedRecording } from '../../src/simulation/formatSimulatedRecording';
import { parseSimulateArgs } from '../../src/simulation/parseSimulateArgs';
import { simulateFromBvh } from '../../src/simulation/simulateFromBvh';
import { simulateRecording, type SimulatedRecording } from '../../src/simulation/simulateRecording';
import { SimulationError } from '../../src/simulation/SimulationError';
import { cmuBvhText } from '../motion/cmuBvh';
import { distance } from './recordingAccess';
import { gestureClip } from './syntheticClip';

const gesture = gestureClip(9);

/** The true mid-hip point of a user entry, mm. */
function hipsOf(user: RecordedUser): number[] {
  const truth = user.truth!.positions;
  return [0, 1, 2].map((axis) => (truth[SENSOR_INDEX.leftHip][axis] + truth[SENSOR_INDEX.rightHip][axis]) / 2);
}

/** The entry of the frame whose truth is nearest (n) or farthest (f) from the sensor. */
function byDepth(frame: RecordedFrame): { near: RecordedUser; far: RecordedUser } {
  const [a, b] = frame.users;
  return hipsOf(a)[2] < hipsOf(b)[2] ? { near: a, far: b } : { near: b, far: a };
}

/** Truth positions of an entry as a flat [15×3] buffer, for markHiddenJoints. */
function flatTruth(user: RecordedUser): Float64Array {
  return Float64Array.from(user.truth!.positions.flat());
}

function expectSimulationError(run: () => unknown, code: string): string {
  try {
    run();
  } catch (error) {
    expect(error).toBeInstanceOf(SimulationError);
    expect((error as SimulationError).code).toBe(code);
    expect((error as Error).message).not.toContain('\n');
    return (error as Error).message;
  }
  throw new Error(`expected SimulationError ${code}`);
}

// Two people exchange places in 4 s; the nearer one passes in front of the other.
const crossing: SimulatedRecording = simulateRecording(gesture, { scenario: 'clean', seed: 7, people: 2, cross: true, durationSeconds: 4 });

describe('simulateRecording with several people', () => {
  it('must give one user per person in every frame, with ids 1..N, side by side at different depths', () => {
    for (const people of [2, 4, 6]) {
      const recording = simulateRecording(gesture, { scenario: 'mixed', seed: 11, people, durationSeconds: 1 });
      const { header, frames } = parseRecordingText(formatSimulatedRecording(recording), `people-${people}.skel.jsonl`);
      expect((header.extra?.simulator as { people: unknown[] }).people).toHaveLength(people);
      for (const frame of frames) {
        expect(frame.users.map((user) => user.id)).toEqual(Array.from({ length: people }, (_, k) => k + 1));
        const hips = frame.users.map(hipsOf);
        for (let a = 0; a < people; a++) for (let b = a + 1; b < people; b++) expect(distance(hips[a], hips[b])).toBeGreaterThan(500);
      }
      // Neighbours along x: 0.8–1 m apart and 0.3–0.9 m apart in depth (rows 0.4–0.8 m, ±0.1 m each).
      const placements = recording.settings.people.map((person) => person.placement);
      const order = [...placements].sort((a, b) => a.lateralMetres - b.lateralMetres);
      for (let k = 1; k < people; k++) {
        const gap = order[k].lateralMetres - order[k - 1].lateralMetres;
        expect(gap).toBeGreaterThanOrEqual(0.8);
        expect(gap).toBeLessThanOrEqual(1.0);
        const depth = Math.abs(order[k].distanceMetres - order[k - 1].distanceMetres);
        expect(depth).toBeGreaterThanOrEqual(0.2);
        expect(depth).toBeLessThanOrEqual(1.0);
      }
      expect(new Set(placements.map((placement) => placement.sensorHeightMetres)).size).toBe(1);
      expect(describeRecording(recording)).toContain(`${people} people`);
    }
  });

  it('must keep a one-person recording byte for byte as it was, however the one person is asked for', () => {
    const options = { scenario: 'mixed', seed: 5, rate: 3 } as const;
    const plain = formatSimulatedRecording(simulateRecording(gesture, options));
    expect(formatSimulatedRecording(simulateRecording(gesture, { ...options, people: 1 }))).toBe(plain);
    expect(formatSimulatedRecording(simulateRecording([gesture], { ...options, cross: false }))).toBe(plain);
    expect(plain).not.toContain('"people"');
  });

  it('must start each further person on the same clip later, so that people do not move in lockstep', () => {
    const recording = simulateRecording(gesture, { scenario: 'clean', seed: 2, people: 3, durationSeconds: 1, noiseScale: 0 });
    const offset = Math.round(REUSE_OFFSET_SECONDS * gesture.fps);
    expect(recording.settings.people.map((person) => person.startFrame)).toEqual([0, offset, 2 * offset]);
    // The left hand relative to the torso: the same clip, another moment of it.
    const relative = (user: RecordedUser): number[] => [0, 1, 2].map((axis) => user.truth!.positions[SENSOR_INDEX.leftHand][axis] - user.truth!.positions[SENSOR_INDEX.torso][axis]);
    const frame = recording.frames[10];
    expect(distance(relative(frame.users[0]), relative(frame.users[1]))).toBeGreaterThan(50);
  });

  it('must hide the joints of the person behind the nearer body, lost or inferred, and list them in that user’s truth only', () => {
    let hiddenFrames = 0;
    let mostHidden = 0;
    const confidences = new Set<number>();
    for (const frame of crossing.frames) {
      const { near, far } = byDepth(frame);
      // Clean scenario: the nearer person is reported untouched.
      expect(near.truth!.corrupt).toEqual([]);
      expect(near.joints.every((joint) => joint![3] === 1)).toBe(true);
      const lowered = far.joints.flatMap((joint, j) => (joint![3] < 1 ? [j] : []));
      expect(far.truth!.corrupt).toEqual(lowered);
      if (lowered.length === 0) continue;
      hiddenFrames++;
      mostHidden = Math.max(mostHidden, lowered.length);
      const behind = new Uint8Array(SENSOR_JOINT_COUNT);
      markHiddenJoints(flatTruth(far), 0, flatTruth(near), 0, behind);
      for (const j of lowered) {
        expect(behind[j], `joint ${j} of frame ${frame.frame}`).toBe(1);
        confidences.add(far.joints[j]![3]);
      }
    }
    expect(hiddenFrames).toBeGreaterThan(20);
    expect(mostHidden).toBeGreaterThanOrEqual(10);
    expect([...confidences].every((pc) => pc === 0 || pc === 0.5)).toBe(true);
    expect(crossing.people[0].hidden).toEqual([]);
    expect(crossing.people[1].hidden.length).toBeGreaterThan(0);
    expect(crossing.people[1].hidden.every((stretch) => stretch.occluders.length === 1 && stretch.occluders[0] === 0)).toBe(true);
  });

  it('must exchange the ids of two people who cross, the truth staying with its user entry', () => {
    const [first, second] = crossing.settings.people;
    expect(first.crossToMetres).toBeCloseTo(second.placement.lateralMetres, 9);
    expect(second.crossToMetres).toBeCloseTo(first.placement.lateralMetres, 9);
    expect(crossing.idSwaps).toHaveLength(1);
    const swap = crossing.idSwaps[0];
    expect(swap.people).toEqual([0, 1]);
    const frames = crossing.frames.length;
    expect(swap.frame).toBeGreaterThan(0.3 * frames);
    expect(swap.frame).toBeLessThan(0.7 * frames);
    const nearDepth = Math.min(first.placement.distanceMetres, second.placement.distanceMetres) * 1000;
    const depthOfId = (frame: RecordedFrame, id: number): number => hipsOf(frame.users.find((user) => user.id === id)!)[2];
    const firstIsNear = first.placement.distanceMetres * 1000 === nearDepth;
    // Before the swap id 1 is the first person, after it the second one (each stays at its own depth).
    const expectId1Near = (frame: RecordedFrame, near: boolean): void => expect(depthOfId(frame, 1) < depthOfId(frame, 2)).toBe(near);
    for (const frame of crossing.frames) expectId1Near(frame, frame.frame < swap.frame ? firstIsNear : !firstIsNear);
    // Every entry's visible joints lie on its own truth, before and after the swap.
    for (const frame of [crossing.frames[0], crossing.frames[swap.frame], crossing.frames[frames - 1]]) {
      for (const user of frame.users) {
        user.joints.forEach((joint, j) => {
          if (joint![3] === 1) expect(distance(joint!, user.truth!.positions[j])).toBeLessThan(150);
        });
      }
    }
    expect(describeRecording(crossing)).toContain(`ids of person 1 and person 2 exchanged at frame ${swap.frame}`);
    expect(crossing.header.source).toContain('persons 1 and 2 exchange places');
  });

  it('must give the same bytes for the same seed', () => {
    const again = simulateRecording(gesture, { scenario: 'clean', seed: 7, people: 2, cross: true, durationSeconds: 4 });
    expect(formatSimulatedRecording(again)).toBe(formatSimulatedRecording(crossing));
  });

  it('must refuse group options that cannot be simulated, saying what to give', () => {
    expectSimulationError(() => simulateRecording(gesture, { scenario: 'clean', seed: 1, people: 0 }), 'BAD_OPTION');
    expectSimulationError(() => simulateRecording(gesture, { scenario: 'clean', seed: 1, people: 7 }), 'BAD_OPTION');
    expectSimulationError(() => simulateRecording(gesture, { scenario: 'clean', seed: 1, people: 1.5 }), 'BAD_OPTION');
    expectSimulationError(() => simulateRecording(gesture, { scenario: 'clean', seed: 1, cross: true }), 'BAD_OPTION');
    expectSimulationError(() => simulateRecording([gesture, gesture], { scenario: 'clean', seed: 1 }), 'BAD_OPTION');
    const tooShort = expectSimulationError(() => simulateRecording(gestureClip(3), { scenario: 'clean', seed: 1, people: 2, durationSeconds: 2 }), 'BAD_WINDOW');
    expect(tooShort).toContain('give a duration of at most 1.50 s');
  });
});

describe('simulateFromBvh with several clips', () => {
  const frameTime = '0.0333333';
  const waving = cmuBvhText({ frames: 150, frameTime, rotation: (joint, f) => (joint === 'LeftArm' ? [50 * Math.sin(f / 8), 0, 0] : [0, 0, 0]) });
  const kicking = cmuBvhText({ frames: 150, frameTime, rotation: (joint, f) => (joint === 'RightUpLeg' ? [0, 0, 40 * Math.sin(f / 6)] : [0, 0, 0]) });

  it('must give each person the next --bvh clip and reuse them in turn, later each time', () => {
    const parsed = parseSimulateArgs(['--bvh', 'clips/wave.bvh', '--bvh', 'clips/kick.bvh', '--people', '3', '--scenario', 'occlusion', '--seed', '4', '--duration', '2', '--out', 'group.skel.jsonl']);
    if (parsed.kind !== 'run') throw new Error('expected a run command');
    const { recording, text } = simulateFromBvh(parsed.command, waving, [kicking]);
    const simulator = parseRecordingText(text, 'group.skel.jsonl').header.extra?.simulator as { clip: string; people: { clip: string; startFrame: number }[] };
    expect(simulator.clip).toBe('wave');
    expect(simulator.people.map((person) => person.clip)).toEqual(['wave', 'kick', 'wave']);
    expect(simulator.people.map((person) => person.startFrame)).toEqual([0, 0, Math.round(REUSE_OFFSET_SECONDS * 30)]);
    expect(recording.people.every((person) => person.episodes.length > 0)).toBe(true);
    expect(recording.frames.every((frame) => frame.users.length === 3)).toBe(true);
  });
});
