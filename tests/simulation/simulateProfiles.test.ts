import { describe, expect, it } from 'vitest';
import { parseRecordingText } from '../../src/recording/parseRecordingLine';
import { BONE_INDEX, REST_OFFSETS } from '../../src/skeleton/canonicalSkeleton';
import { SENSOR_INDEX, SENSOR_JOINTS, SENSOR_JOINT_COUNT } from '../../src/skeleton/sensorJoints';
import { SENSOR_ORIENTATION_BONE } from '../../src/skeleton/sensorMapping';
import { formatSimulatedRecording } from '../../src/simulation/formatSimulatedRecording';
import { SENSOR_PROFILE_NAMES, SENSOR_PROFILES } from '../../src/simulation/sensorProfiles';
import { simulateRecording } from '../../src/simulation/simulateRecording';
import { SimulationError } from '../../src/simulation/SimulationError';
import { corruptOf, distance, reportedJoint, truthPosition } from './recordingAccess';
import { gestureClip, tPoseClip } from './syntheticClip';

const gesture = gestureClip(8);

describe('simulateRecording with a sensor profile', () => {
  it('must give NiTE2 the same bytes whether the profile is named or not', () => {
    const named = formatSimulatedRecording(simulateRecording(gesture, { scenario: 'mixed', seed: 5, rate: 3, profile: 'nite2' }));
    const unnamed = formatSimulatedRecording(simulateRecording(gesture, { scenario: 'mixed', seed: 5, rate: 3 }));
    expect(named).toBe(unnamed);
    expect(unnamed).not.toContain('"profile"');
    expect(unnamed).toContain('"source":"simulated Kinect/NiTE2 from motion capture');
  });

  it('must give the same bytes for the same seed and profile, and another recording for another profile', () => {
    const texts = new Set<string>();
    for (const profile of SENSOR_PROFILE_NAMES) {
      const first = formatSimulatedRecording(simulateRecording(gesture, { scenario: 'occlusion', seed: 8, profile }));
      const again = formatSimulatedRecording(simulateRecording(gesture, { scenario: 'occlusion', seed: 8, profile }));
      expect(again, profile).toBe(first);
      texts.add(first);
    }
    expect(texts.size).toBe(SENSOR_PROFILE_NAMES.length);
  });

  it('must name the profile in the header, and the reader must accept the recording', () => {
    for (const profile of SENSOR_PROFILE_NAMES.filter((name) => name !== 'nite2')) {
      const recording = simulateRecording(gesture, { scenario: 'clean', seed: 3, profile, clipName: '29_03' });
      expect(recording.header.source).toContain(`sensor profile ${profile}`);
      expect(recording.header.source).toContain(SENSOR_PROFILES[profile].tracker);
      expect(recording.header.source).toContain('clip 29_03');
      expect((recording.header.extra?.simulator as { profile: string }).profile).toBe(profile);
      expect(recording.settings.profile).toBe(profile);
      const { header, frames } = parseRecordingText(formatSimulatedRecording(recording), `${profile}.skel.jsonl`);
      expect(header.joints).toEqual(SENSOR_JOINTS);
      expect(frames).toHaveLength(recording.frames.length);
    }
  });

  it('must draw the same person, placement and noise for a seed whatever the profile', () => {
    const nite2 = simulateRecording(tPoseClip(30), { scenario: 'clean', seed: 14 });
    for (const profile of SENSOR_PROFILE_NAMES) {
      const other = simulateRecording(tPoseClip(30), { scenario: 'clean', seed: 14, profile });
      expect(other.settings.proportions).toEqual(nite2.settings.proportions);
      expect(other.settings.placement).toEqual(nite2.settings.placement);
      // The elbows are the same mocap joint in every profile: the same noisy report.
      for (const frame of [0, 17, 29]) {
        const a = reportedJoint(nite2.frames[frame], SENSOR_INDEX.leftElbow);
        const b = reportedJoint(other.frames[frame], SENSOR_INDEX.leftElbow);
        expect(b.slice(0, 3)).toEqual(a.slice(0, 3));
      }
    }
  });

  it('must report the profile’s joints with the ordinary noise around truth', () => {
    for (const profile of SENSOR_PROFILE_NAMES) {
      const recording = simulateRecording(gesture, { scenario: 'clean', seed: 6, profile, distanceMetres: 2 });
      let worst = 0;
      for (const frame of recording.frames) {
        for (let j = 0; j < SENSOR_JOINT_COUNT; j++) worst = Math.max(worst, distance(reportedJoint(frame, j), truthPosition(frame, j)));
      }
      // σ ≤ 1.4 × 5.1 mm per axis at 2 m (hands), depth 1.6× that: well inside 80 mm.
      expect(worst, profile).toBeLessThan(80);
      expect(worst, profile).toBeGreaterThan(5);
    }
    // Kinect v1's torso is lower on the spine than NiTE2's: its truth differs by about the 12 cm between them.
    const nite2 = simulateRecording(tPoseClip(2), { scenario: 'clean', seed: 2, noiseScale: 0 });
    const kinect1 = simulateRecording(tPoseClip(2), { scenario: 'clean', seed: 2, noiseScale: 0, profile: 'kinect1' });
    const drop = truthPosition(nite2.frames[0], SENSOR_INDEX.torso)[1] - truthPosition(kinect1.frames[0], SENSOR_INDEX.torso)[1];
    const scale = nite2.settings.proportions.scale * nite2.settings.proportions.trunk;
    expect(drop).toBeCloseTo(120 * scale, 0);
  });

  it('must report pc on the tracker’s own scale: three states for NiTE2, Kinect and Azure', () => {
    for (const profile of ['nite2', 'kinect1', 'kinect2', 'azure'] as const) {
      const recording = simulateRecording(gesture, { scenario: 'occlusion', seed: 6, profile, rate: 3 });
      const values = new Set<number>();
      for (const frame of recording.frames) for (let j = 0; j < SENSOR_JOINT_COUNT; j++) values.add(reportedJoint(frame, j)[3]);
      expect([...values].sort(), profile).toEqual([0, 0.5, 1]);
    }
  });

  it('must report webcam visibility: high and varying for tracked joints, low for inferred, 0 for lost', () => {
    const recording = simulateRecording(gesture, { scenario: 'occlusion', seed: 6, profile: 'webcam', rate: 3 });
    const nite2 = simulateRecording(gesture, { scenario: 'occlusion', seed: 6, rate: 3 });
    const tracked: number[] = [];
    const inferred: number[] = [];
    let lost = 0;
    recording.frames.forEach((frame, f) => {
      for (let j = 0; j < SENSOR_JOINT_COUNT; j++) {
        const pc = reportedJoint(frame, j)[3];
        const state = reportedJoint(nite2.frames[f], j)[3];
        if (state === 1) tracked.push(pc);
        else if (state === 0.5) inferred.push(pc);
        else {
          expect(pc).toBe(0);
          lost++;
        }
      }
    });
    expect(inferred.length).toBeGreaterThan(20);
    expect(lost).toBeGreaterThan(20);
    expect(Math.min(...tracked)).toBeGreaterThan(0.6);
    expect(Math.max(...tracked)).toBeLessThan(1);
    expect(new Set(tracked).size).toBeGreaterThan(50);
    expect(Math.max(...inferred)).toBeLessThan(0.45);
    expect(Math.min(...inferred)).toBeGreaterThan(0);
  });

  it('must keep the webcam’s visibility near each joint’s documented mean, and out of truth.corrupt', () => {
    const recording = simulateRecording(gestureClip(20), { scenario: 'clean', seed: 9, profile: 'webcam' });
    const base = SENSOR_PROFILES.webcam.confidence;
    if (base.kind !== 'visibility') throw new Error('expected the visibility model');
    SENSOR_JOINTS.forEach((name, j) => {
      const values = recording.frames.map((frame) => reportedJoint(frame, j)[3]);
      const meanGap = values.reduce((sum, value) => sum + (1 - value), 0) / values.length;
      // E[1 − v] = (1 − base)·exp(spread²/2) for the log-normal gap.
      expect(meanGap / ((1 - base.base[name]) * Math.exp(base.spread ** 2 / 2)), name).toBeGreaterThan(0.6);
      expect(meanGap / ((1 - base.base[name]) * Math.exp(base.spread ** 2 / 2)), name).toBeLessThan(1.6);
    });
    for (const frame of recording.frames) expect(corruptOf(frame)).toEqual([]);
  });

  it('must write qc = 0 and the identity quaternion for every webcam joint, and the usual orientations otherwise', () => {
    for (const scenario of ['clean', 'mixed'] as const) {
      const webcam = simulateRecording(gesture, { scenario, seed: 4, profile: 'webcam', rate: 3 });
      for (const frame of webcam.frames) for (let j = 0; j < SENSOR_JOINT_COUNT; j++) expect(reportedJoint(frame, j).slice(4)).toEqual([0, 0, 0, 1, 0]);
    }
    for (const profile of ['kinect1', 'kinect2', 'azure'] as const) {
      const recording = simulateRecording(gesture, { scenario: 'clean', seed: 4, profile });
      for (let j = 0; j < SENSOR_JOINT_COUNT; j++) expect(reportedJoint(recording.frames[10], j)[8], `${profile} ${SENSOR_JOINTS[j]}`).toBe(SENSOR_ORIENTATION_BONE[j] < 0 ? 0 : 1);
    }
  });

  it('must spread people’s proportions by seed, as documented, the same for every profile', () => {
    const upperArm = REST_OFFSETS[BONE_INDEX.leftLowerArm * 3] * 1000;
    const scales: number[] = [];
    for (let seed = 0; seed < 40; seed++) {
      const recording = simulateRecording(tPoseClip(2), { scenario: 'clean', seed, noiseScale: 0, profile: 'kinect2' });
      const { scale, arms, legs, trunk } = recording.settings.proportions;
      expect(Math.abs(scale - 1)).toBeLessThanOrEqual(0.08);
      expect(Math.abs(arms - 1)).toBeLessThanOrEqual(0.04);
      expect(Math.abs(legs - 1)).toBeLessThanOrEqual(0.03);
      expect(Math.abs(trunk - 1)).toBeLessThanOrEqual(0.04);
      const frame = recording.frames[0];
      expect(distance(reportedJoint(frame, SENSOR_INDEX.leftShoulder), reportedJoint(frame, SENSOR_INDEX.leftElbow))).toBeCloseTo(upperArm * scale * arms, 0);
      scales.push(scale);
    }
    // Drawn uniformly over ±8 %: 40 people cover most of it.
    expect(Math.max(...scales) - Math.min(...scales)).toBeGreaterThan(0.12);
  });

  it('must reject an unknown profile with a stable code', () => {
    try {
      simulateRecording(gesture, { scenario: 'clean', seed: 1, profile: 'kinect3' });
    } catch (error) {
      expect(error).toBeInstanceOf(SimulationError);
      expect((error as SimulationError).code).toBe('UNKNOWN_PROFILE');
      expect((error as Error).message).toContain('webcam');
      return;
    }
    throw new Error('expected SimulationError UNKNOWN_PROFILE');
  });
});
