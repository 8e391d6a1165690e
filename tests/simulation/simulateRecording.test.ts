import { Quaternion, Vector3 } from 'three';
import { describe, expect, it } from 'vitest';
import { parseRecordingText } from '../../src/recording/parseRecordingLine';
import { BONE_COUNT, BONE_INDEX, REST_OFFSETS } from '../../src/skeleton/canonicalSkeleton';
import { SENSOR_INDEX, SENSOR_JOINT_COUNT } from '../../src/skeleton/sensorJoints';
import { SENSOR_ORIENTATION_BONE } from '../../src/skeleton/sensorMapping';
import { formatSimulatedRecording } from '../../src/simulation/formatSimulatedRecording';
import { SCENARIO_NAMES } from '../../src/simulation/scenarios';
import { simulateRecording } from '../../src/simulation/simulateRecording';
import { SimulationError } from '../../src/simulation/SimulationError';
import { corruptOf, distance, quaternionAngleDegrees, reportedJoint, truthPosition } from './recordingAccess';
import { gestureClip, tPoseClip } from './syntheticClip';

const gesture = gestureClip(6);

function expectSimulationError(run: () => unknown, code: string): void {
  try {
    run();
  } catch (error) {
    expect(error).toBeInstanceOf(SimulationError);
    expect((error as SimulationError).code).toBe(code);
    return;
  }
  throw new Error(`expected SimulationError ${code}`);
}

describe('simulateRecording', () => {
  it('must give the same bytes for the same seed and different bytes for another seed', () => {
    const first = formatSimulatedRecording(simulateRecording(gesture, { scenario: 'mixed', seed: 5, rate: 3 }));
    const again = formatSimulatedRecording(simulateRecording(gesture, { scenario: 'mixed', seed: 5, rate: 3 }));
    const other = formatSimulatedRecording(simulateRecording(gesture, { scenario: 'mixed', seed: 6, rate: 3 }));
    expect(again).toBe(first);
    expect(other).not.toBe(first);
  });

  it('must keep placement and noise of a seed when only the scenario changes', () => {
    const clean = simulateRecording(gesture, { scenario: 'clean', seed: 9 });
    const jumps = simulateRecording(gesture, { scenario: 'jumps', seed: 9 });
    let untouched = 0;
    jumps.frames.forEach((frame, f) => {
      if (corruptOf(frame).length > 0) return;
      untouched++;
      expect(frame.users[0].joints).toEqual(clean.frames[f].users[0].joints);
    });
    expect(untouched).toBeGreaterThan(100);
  });

  it('must not modify the input clip', () => {
    const clip = gestureClip(2);
    const rotations = clip.rotations.slice();
    const rootPositions = clip.rootPositions.slice();
    simulateRecording(clip, { scenario: 'mixed', seed: 1, rate: 5 });
    expect(clip.rotations).toEqual(rotations);
    expect(clip.rootPositions).toEqual(rootPositions);
  });

  it('must report positions within a few sigma of the truth and an empty corrupt list in the clean scenario', () => {
    const recording = simulateRecording(gesture, { scenario: 'clean', seed: 3, distanceMetres: 3.5 });
    const worst = [0, 0, 0];
    const confidences = new Set<string>();
    for (const frame of recording.frames) {
      expect(corruptOf(frame)).toEqual([]);
      for (let j = 0; j < SENSOR_JOINT_COUNT; j++) {
        const joint = reportedJoint(frame, j);
        const truth = truthPosition(frame, j);
        for (let axis = 0; axis < 3; axis++) worst[axis] = Math.max(worst[axis], Math.abs(joint[axis] - truth[axis]));
        confidences.add(`${j}:${joint[3]}:${joint[8]}`);
      }
    }
    // σ_xy ≤ 1.4 × 15.5 mm near 3.5 m (hands), depth 1.6× that: 6σ bounds.
    expect(worst[0]).toBeLessThan(6 * 1.4 * 15.5);
    expect(worst[1]).toBeLessThan(6 * 1.4 * 15.5);
    expect(worst[2]).toBeLessThan(6 * 1.4 * 15.5 * 1.6);
    expect([...confidences].sort()).toEqual(Array.from({ length: SENSOR_JOINT_COUNT }, (_, j) => `${j}:1:${SENSOR_ORIENTATION_BONE[j] < 0 ? 0 : 1}`).sort());
  });

  it('must report identity orientations for a T-pose facing the sensor', () => {
    const exact = simulateRecording(tPoseClip(2), { scenario: 'clean', seed: 1, noiseScale: 0 });
    const noisy = simulateRecording(tPoseClip(2), { scenario: 'clean', seed: 1 });
    for (let f = 0; f < 2; f++) {
      for (let j = 0; j < SENSOR_JOINT_COUNT; j++) {
        const joint = reportedJoint(exact.frames[f], j);
        expect(joint.slice(4, 8).map((value) => Math.abs(value) < 1e-9 ? 0 : value)).toEqual([0, 0, 0, 1]);
        expect(quaternionAngleDegrees(reportedJoint(noisy.frames[f], j), 4, [0, 0, 0, 1], 0)).toBeLessThan(8);
      }
    }
    // Facing the sensor: the person's left is at larger x, the head above the feet.
    const frame = exact.frames[0];
    expect(reportedJoint(frame, SENSOR_INDEX.leftHand)[0]).toBeGreaterThan(reportedJoint(frame, SENSOR_INDEX.rightHand)[0] + 1000);
    expect(reportedJoint(frame, SENSOR_INDEX.head)[1]).toBeGreaterThan(reportedJoint(frame, SENSOR_INDEX.leftFoot)[1] + 1400);
  });

  it('must report each orientation as the rotation of its bone from the T-pose, in sensor space', () => {
    const recording = simulateRecording(gesture, { scenario: 'clean', seed: 2, noiseScale: 0 });
    const bones: [number, number, Vector3][] = [
      [SENSOR_INDEX.leftElbow, SENSOR_INDEX.leftHand, new Vector3(1, 0, 0)],
      [SENSOR_INDEX.rightElbow, SENSOR_INDEX.rightHand, new Vector3(-1, 0, 0)],
      [SENSOR_INDEX.leftKnee, SENSOR_INDEX.leftFoot, new Vector3(0, -1, 0)],
      [SENSOR_INDEX.rightHip, SENSOR_INDEX.rightKnee, new Vector3(0, -1, 0)],
    ];
    const q = new Quaternion();
    for (const frame of recording.frames.filter((_, f) => f % 10 === 0)) {
      for (const [from, to, restDirection] of bones) {
        const start = reportedJoint(frame, from);
        const end = reportedJoint(frame, to);
        const direction = new Vector3(end[0] - start[0], end[1] - start[1], end[2] - start[2]).normalize();
        q.set(start[4], start[5], start[6], start[7]);
        expect(restDirection.clone().applyQuaternion(q).angleTo(direction)).toBeLessThan(0.02);
      }
    }
  });

  it('must place the mean hips at the requested distance, the feet near the documented floor', () => {
    const recording = simulateRecording(gesture, { scenario: 'clean', seed: 4, distanceMetres: 2.2, noiseScale: 0 });
    const simulator = recording.header.extra?.simulator as { floorYmm: number; distanceMetres: number };
    let meanZ = 0;
    let lowestFoot = Infinity;
    for (const frame of recording.frames) {
      meanZ += (reportedJoint(frame, SENSOR_INDEX.leftHip)[2] + reportedJoint(frame, SENSOR_INDEX.rightHip)[2]) / 2 / recording.frames.length;
      lowestFoot = Math.min(lowestFoot, reportedJoint(frame, SENSOR_INDEX.leftFoot)[1], reportedJoint(frame, SENSOR_INDEX.rightFoot)[1]);
    }
    expect(simulator.distanceMetres).toBe(2.2);
    expect(meanZ).toBeCloseTo(2200, 0);
    // The ankle joint is about 8 cm above the floor.
    expect(lowestFoot - simulator.floorYmm).toBeGreaterThan(40);
    expect(lowestFoot - simulator.floorYmm).toBeLessThan(130);
    expect(simulator.floorYmm).toBeGreaterThanOrEqual(-1000);
    expect(simulator.floorYmm).toBeLessThanOrEqual(-800);
  });

  it('must turn the clip to face the sensor at the start and keep its later turning', () => {
    const clip = tPoseClip(40);
    const turn = new Quaternion();
    for (let f = 0; f < clip.frames; f++) {
      // 60° at the start, turning to 90° over the clip.
      turn.setFromAxisAngle(new Vector3(0, 1, 0), ((60 + (30 * f) / (clip.frames - 1)) * Math.PI) / 180);
      turn.toArray(clip.rotations as unknown as number[], (f * BONE_COUNT + BONE_INDEX.hips) * 4);
    }
    const recording = simulateRecording(clip, { scenario: 'clean', seed: 1, noiseScale: 0 });
    const heading = (f: number): number => {
      const left = reportedJoint(recording.frames[f], SENSOR_INDEX.leftHip);
      const right = reportedJoint(recording.frames[f], SENSOR_INDEX.rightHip);
      // Facing the sensor, left − right points along +x; a turn to the person's left moves the left hip away (+z).
      return (Math.atan2(left[2] - right[2], left[0] - right[0]) * 180) / Math.PI;
    };
    // The removed heading is the mean over the first 15 frames (60°–71°): frame 7 faces the sensor.
    expect(Math.abs(heading(7))).toBeLessThan(2);
    expect(Math.abs(heading(0))).toBeLessThan(8);
    expect(Math.abs(heading(39) - heading(0))).toBeGreaterThan(25);
  });

  it('must give people different sizes for different seeds, within 0.92–1.08 overall', () => {
    const upperArm = REST_OFFSETS[BONE_INDEX.leftLowerArm * 3] * 1000;
    const lengths = new Set<number>();
    for (let seed = 0; seed < 6; seed++) {
      const recording = simulateRecording(tPoseClip(2), { scenario: 'clean', seed, noiseScale: 0 });
      const simulator = recording.header.extra?.simulator as { bodyScale: number; armScale: number };
      const frame = recording.frames[0];
      const length = distance(reportedJoint(frame, SENSOR_INDEX.leftShoulder), reportedJoint(frame, SENSOR_INDEX.leftElbow));
      expect(length).toBeCloseTo(upperArm * simulator.bodyScale * simulator.armScale, 0);
      expect(simulator.bodyScale).toBeGreaterThanOrEqual(0.92);
      expect(simulator.bodyScale).toBeLessThanOrEqual(1.08);
      lengths.add(Math.round(length));
    }
    expect(lengths.size).toBeGreaterThan(3);
  });

  it('must write lines that the recording reader accepts, for every scenario, with and without truth', () => {
    for (const scenario of SCENARIO_NAMES) {
      for (const includeTruth of [true, false]) {
        const text = formatSimulatedRecording(simulateRecording(gestureClip(3), { scenario, seed: 11, includeTruth, rate: 4 }));
        const { header, frames } = parseRecordingText(text, `${scenario}.skel.jsonl`);
        expect(header.fps).toBe(30);
        expect(frames).toHaveLength(90);
        expect(frames.every((frame) => (frame.users[0].truth !== undefined) === includeTruth)).toBe(true);
        expect(text.includes('"truth"')).toBe(includeTruth);
      }
    }
  });

  it('must describe clip, scenario, seed, distance and body scale in the header source', () => {
    const { header } = simulateRecording(gesture, { scenario: 'jumps', seed: 12, distanceMetres: 3.1, clipName: '29_03' });
    expect(header.source).toContain('clip 29_03');
    expect(header.source).toContain('scenario jumps');
    expect(header.source).toContain('seed 12');
    expect(header.source).toContain('3.10 m');
    expect(header.source).toMatch(/body scale \d\.\d{3}/);
    expect(header.source).toMatch(/floor y = -\d+ mm/);
  });

  it('must reject bad options with stable codes', () => {
    expectSimulationError(() => simulateRecording(gesture, { scenario: 'sideways', seed: 1 }), 'UNKNOWN_SCENARIO');
    expectSimulationError(() => simulateRecording(gesture, { scenario: 'clean', seed: -1 }), 'BAD_SEED');
    expectSimulationError(() => simulateRecording(gesture, { scenario: 'clean', seed: 1.5 }), 'BAD_SEED');
    expectSimulationError(() => simulateRecording(gesture, { scenario: 'clean', seed: 2 ** 32 }), 'BAD_SEED');
    expectSimulationError(() => simulateRecording(gesture, { scenario: 'clean', seed: 1, distanceMetres: 12 }), 'BAD_OPTION');
    expectSimulationError(() => simulateRecording(gesture, { scenario: 'clean', seed: 1, rate: 0 }), 'BAD_OPTION');
    expectSimulationError(() => simulateRecording(gesture, { scenario: 'clean', seed: 1, startSeconds: 6 }), 'BAD_WINDOW');
    expectSimulationError(() => simulateRecording(gesture, { scenario: 'clean', seed: 1, startSeconds: 4, durationSeconds: 3 }), 'BAD_WINDOW');
    expectSimulationError(() => simulateRecording(gesture, { scenario: 'clean', seed: 1, durationSeconds: 0 }), 'BAD_WINDOW');
  });

  it('must simulate only the requested window', () => {
    const recording = simulateRecording(gesture, { scenario: 'clean', seed: 1, startSeconds: 1, durationSeconds: 2 });
    expect(recording.frames).toHaveLength(60);
    expect(recording.settings.startFrame).toBe(30);
    expect(recording.frames[59].t).toBeCloseTo((59 * 1000) / 30, 9);
    expect(recording.frames.map((frame) => frame.frame)).toEqual(Array.from({ length: 60 }, (_, f) => f));
  });
});
