import { describe, expect, it } from 'vitest';
import type { RecordedFrame } from '../../src/recording/recordingTypes';
import { PRIVACY_KEEP, SENSOR_INDEX, SENSOR_JOINT_COUNT } from '../../src/skeleton/sensorJoints';
import { LIMB_JOINTS } from '../../src/simulation/failureEpisode';
import { CORRUPTION_THRESHOLDS } from '../../src/simulation/labelCorruptJoints';
import { SCENARIO_NAMES } from '../../src/simulation/scenarios';
import { simulateRecording, type SimulatedRecording } from '../../src/simulation/simulateRecording';
import { corruptOf, distance, quaternionAngleDegrees, reportedJoint, truthPosition } from './recordingAccess';
import { gestureClip } from './syntheticClip';

const clip = gestureClip(20);
const simulate = (scenario: string, seed: number, extra: { noiseScale?: number; rate?: number } = {}): SimulatedRecording =>
  simulateRecording(clip, { scenario, seed, distanceMetres: 2.5, ...extra });

/** Signed distance of the knee in front of (+) or behind (−) the hip–foot line, along the body's forward, mm. */
function kneeInFront(positions: (joint: number) => number[], side: 'left' | 'right', truth: (joint: number) => number[]): number {
  const hip = positions(side === 'left' ? SENSOR_INDEX.leftHip : SENSOR_INDEX.rightHip);
  const knee = positions(side === 'left' ? SENSOR_INDEX.leftKnee : SENSOR_INDEX.rightKnee);
  const foot = positions(side === 'left' ? SENSOR_INDEX.leftFoot : SENSOR_INDEX.rightFoot);
  const l = truth(SENSOR_INDEX.leftHip);
  const r = truth(SENSOR_INDEX.rightHip);
  const lx = l[0] - r[0];
  const lz = l[2] - r[2];
  const length = Math.hypot(lx, lz);
  const forward = [lz / length, 0, -lx / length];
  const d = [foot[0] - hip[0], foot[1] - hip[1], foot[2] - hip[2]];
  const dLength = Math.hypot(d[0], d[1], d[2]);
  const k = [knee[0] - hip[0], knee[1] - hip[1], knee[2] - hip[2]];
  const along = (k[0] * d[0] + k[1] * d[1] + k[2] * d[2]) / (dLength * dLength);
  const off = [k[0] - along * d[0], k[1] - along * d[1], k[2] - along * d[2]];
  return off[0] * forward[0] + off[1] * forward[1] + off[2] * forward[2];
}

const privacyNulls = Array.from(PRIVACY_KEEP, (keep) => keep === 0);
const reportedOf = (frame: RecordedFrame) => (joint: number) => reportedJoint(frame, joint);
const truthOf = (frame: RecordedFrame) => (joint: number) => truthPosition(frame, joint);

describe('failure scenarios', () => {
  it('must list, sorted and unique, exactly the joints whose report a failure changed (noise-free check)', () => {
    // Mismatches are collected and compared once: one expect per joint and frame is slow.
    const mismatches: string[] = [];
    const exact = simulate('clean', 31, { noiseScale: 0 });
    for (const scenario of SCENARIO_NAMES) {
      const recording = simulate(scenario, 31, { noiseScale: 0, rate: 2 });
      recording.frames.forEach((frame, f) => {
        const corrupt = corruptOf(frame);
        if (corrupt.join() !== [...new Set(corrupt)].sort((a, b) => a - b).join()) mismatches.push(`${scenario} frame ${f}: unsorted ${corrupt}`);
        for (let j = 0; j < SENSOR_JOINT_COUNT; j++) {
          const joint = frame.users[0].joints[j];
          if (joint === null) continue;
          const wrong =
            joint[3] < 1 ||
            distance(joint, truthPosition(frame, j)) >= CORRUPTION_THRESHOLDS.positionMm ||
            (joint[8] > 0 && quaternionAngleDegrees(joint, 4, reportedJoint(exact.frames[f], j), 4) >= CORRUPTION_THRESHOLDS.orientationDegrees);
          if (corrupt.includes(j) !== wrong) mismatches.push(`${scenario} frame ${f} joint ${j}: listed ${corrupt.includes(j)}, wrong ${wrong}`);
        }
      });
    }
    expect(mismatches).toEqual([]);
  });

  it('must keep every unlisted joint with pc > 0 within noise of the truth', () => {
    let worst = 0;
    for (const scenario of SCENARIO_NAMES) {
      const recording = simulate(scenario, 32, { rate: 2 });
      for (const frame of recording.frames) {
        const corrupt = corruptOf(frame);
        for (let j = 0; j < SENSOR_JOINT_COUNT; j++) {
          const joint = frame.users[0].joints[j];
          if (joint === null || joint[3] === 0 || corrupt.includes(j)) continue;
          worst = Math.max(worst, distance(joint, truthPosition(frame, j)));
        }
      }
    }
    // 6σ of hand depth noise at ~2.6 m (1.4 × 1.6 × 8.4 mm), ×1.5 for three axes, plus the 20 mm listing threshold.
    expect(worst).toBeLessThan(6 * 1.4 * 1.6 * 8.4 * 1.5 + CORRUPTION_THRESHOLDS.positionMm);
  });

  it('must occlude one limb in lost (pc 0, frozen) and inferred (pc 0.5, drifting) episodes', () => {
    const recording = simulate('occlusion', 33);
    const limbs = new Set(recording.episodes.map((episode) => (episode.kind === 'occlusion' ? episode.limb : 'other')));
    expect(limbs.size).toBe(1);
    const variants = new Set(recording.episodes.map((episode) => (episode.kind === 'occlusion' ? episode.variant : 'other')));
    expect([...variants].sort()).toEqual(['inferred', 'lost']);
    const { middle, end } = LIMB_JOINTS[[...limbs][0] as keyof typeof LIMB_JOINTS];
    for (const episode of recording.episodes) {
      const frames = recording.frames.slice(episode.start, episode.start + episode.frames);
      const before = recording.frames[episode.start - 1];
      for (const joint of [middle, end]) {
        for (const frame of frames) {
          expect(corruptOf(frame)).toContain(joint);
          const entry = reportedJoint(frame, joint);
          if (episode.kind === 'occlusion' && episode.variant === 'lost') {
            expect(entry[3]).toBe(0);
            expect(entry.slice(0, 3)).toEqual(reportedJoint(before, joint).slice(0, 3));
          } else {
            expect(entry[3]).toBe(0.5);
          }
        }
        if (episode.kind === 'occlusion' && episode.variant === 'inferred' && frames.length >= 30) {
          const errors = frames.map((frame) => distance(reportedJoint(frame, joint), truthPosition(frame, joint)));
          expect(Math.max(...errors)).toBeGreaterThan(40);
        }
      }
    }
  });

  it('must pull an arm into the hip at full confidence while the true hand is far from it', () => {
    const recording = simulate('interference', 34);
    expect(recording.episodes.length).toBeGreaterThan(3);
    let checked = 0;
    for (const episode of recording.episodes) {
      if (episode.kind !== 'interference') throw new Error('interference scenario with another failure');
      const hand = episode.side === 'left' ? SENSOR_INDEX.leftHand : SENSOR_INDEX.rightHand;
      const hip = episode.side === 'left' ? SENSOR_INDEX.leftHip : SENSOR_INDEX.rightHip;
      // Inside the 3-frame ramps the hand is still sliding.
      for (let f = episode.start + 2; f < episode.start + episode.frames - 2; f++) {
        const frame = recording.frames[f];
        const reported = reportedJoint(frame, hand);
        expect(reported[3]).toBe(1);
        expect(corruptOf(frame)).toContain(hand);
        expect(distance(reported, truthPosition(frame, hip))).toBeLessThan(100);
        expect(distance(truthPosition(frame, hand), truthPosition(frame, hip))).toBeGreaterThan(200);
        checked++;
      }
    }
    expect(checked).toBeGreaterThan(60);
  });

  it('must bend knees the wrong way at full confidence', () => {
    const recording = simulate('backwards-legs', 35);
    let checked = 0;
    for (const episode of recording.episodes) {
      if (episode.kind !== 'backwardsLegs') throw new Error('backwards-legs scenario with another failure');
      for (let f = episode.start + 2; f < episode.start + episode.frames - 2; f++) {
        const frame = recording.frames[f];
        for (const side of episode.sides) {
          const knee = side === 'left' ? SENSOR_INDEX.leftKnee : SENSOR_INDEX.rightKnee;
          expect(reportedJoint(frame, knee)[3]).toBe(1);
          expect(corruptOf(frame)).toContain(knee);
          // Truth: knee in front of the hip–foot line (or on it); reported: well behind it.
          expect(kneeInFront(truthOf(frame), side, truthOf(frame))).toBeGreaterThan(-5);
          expect(kneeInFront(reportedOf(frame), side, truthOf(frame))).toBeLessThan(-60);
          checked++;
        }
      }
    }
    expect(checked).toBeGreaterThan(60);
  });

  it('must make joints jump 20–40 cm for 2–6 frames at full confidence', () => {
    const recording = simulate('jumps', 36);
    // Runs of consecutive frames in which a joint is listed, found from the recording alone.
    const runs: { joint: number; start: number; length: number }[] = [];
    for (let j = 0; j < SENSOR_JOINT_COUNT; j++) {
      let start = -1;
      recording.frames.forEach((frame, f) => {
        const listed = corruptOf(frame).includes(j);
        if (listed && start < 0) start = f;
        if (!listed && start >= 0) {
          runs.push({ joint: j, start, length: f - start });
          start = -1;
        }
      });
      if (start >= 0) runs.push({ joint: j, start, length: recording.frames.length - start });
    }
    expect(runs.length).toBeGreaterThan(10);
    for (const run of runs) {
      if (run.start + run.length < recording.frames.length) {
        expect(run.length).toBeGreaterThanOrEqual(2);
        expect(run.length).toBeLessThanOrEqual(6);
      }
      for (let f = run.start; f < run.start + run.length; f++) {
        const frame = recording.frames[f];
        const jump = distance(reportedJoint(frame, run.joint), truthPosition(frame, run.joint));
        expect(reportedJoint(frame, run.joint)[3]).toBe(1);
        expect(jump).toBeGreaterThan(200 - 60);
        expect(jump).toBeLessThan(400 + 60);
      }
    }
  });

  it('must swap left and right limbs for short episodes', () => {
    const recording = simulate('swap', 37);
    let checked = 0;
    for (const episode of recording.episodes) {
      if (episode.kind !== 'swap') throw new Error('swap scenario with another failure');
      expect(episode.frames).toBeLessThanOrEqual(30);
      const [left, right] = episode.pair === 'arms' ? [SENSOR_INDEX.leftHand, SENSOR_INDEX.rightHand] : [SENSOR_INDEX.leftFoot, SENSOR_INDEX.rightFoot];
      for (let f = episode.start; f < episode.start + episode.frames; f++) {
        const frame = recording.frames[f];
        expect(distance(reportedJoint(frame, left), truthPosition(frame, right))).toBeLessThan(80);
        expect(distance(reportedJoint(frame, right), truthPosition(frame, left))).toBeLessThan(80);
        if (distance(truthPosition(frame, left), truthPosition(frame, right)) > 100) expect(corruptOf(frame)).toEqual(expect.arrayContaining([left, right]));
        checked++;
      }
    }
    expect(checked).toBeGreaterThan(30);
  });

  it('must interleave every kind of failure in mixed, with roughly 10–20% of frames corrupted', () => {
    const long = gestureClip(120);
    const kinds = new Set<string>();
    const fractions: number[] = [];
    for (const seed of [41, 42, 43]) {
      const recording = simulateRecording(long, { scenario: 'mixed', seed });
      recording.episodes.forEach((episode) => kinds.add(episode.kind));
      fractions.push(recording.frames.filter((frame) => corruptOf(frame).length > 0).length / recording.frames.length);
    }
    expect([...kinds].sort()).toEqual(['backwardsLegs', 'interference', 'jump', 'occlusion', 'swap']);
    const mean = fractions.reduce((sum, fraction) => sum + fraction, 0) / fractions.length;
    expect(mean).toBeGreaterThan(0.08);
    expect(mean).toBeLessThan(0.25);
  });

  it('must send only the privacy joints, keep all 15 in truth and corrupt nothing in privacy mode', () => {
    const recording = simulate('privacy', 38);
    for (const frame of recording.frames) {
      const joints = frame.users[0].joints;
      expect(joints.filter((joint) => joint === null)).toHaveLength(7);
      expect(joints.map((joint) => joint === null)).toEqual(privacyNulls);
      expect(frame.users[0].truth?.positions).toHaveLength(15);
      expect(corruptOf(frame)).toEqual([]);
    }
  });

  it('must send only the privacy joints and corrupt only them, in every arm failure kind, in privacy-arm-failures', () => {
    const recording = simulate('privacy-arm-failures', 41, { rate: 3 });
    let corruptFrames = 0;
    const corruptedJoints = new Set<number>();
    for (const frame of recording.frames) {
      const joints = frame.users[0].joints;
      expect(joints.map((joint) => joint === null)).toEqual(privacyNulls);
      const corrupt = corruptOf(frame);
      for (const j of corrupt) {
        expect(PRIVACY_KEEP[j]).toBe(1);
        corruptedJoints.add(j);
      }
      if (corrupt.length > 0) corruptFrames++;
    }
    // Both arms, elbows and hands, are hit over the recording.
    for (const j of [SENSOR_INDEX.leftElbow, SENSOR_INDEX.rightElbow, SENSOR_INDEX.leftHand, SENSOR_INDEX.rightHand]) expect(corruptedJoints.has(j)).toBe(true);
    expect(corruptFrames / recording.frames.length).toBeGreaterThan(0.05);
  });
});
