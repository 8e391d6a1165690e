import { describe, expect, it } from 'vitest';
import { BONE_COUNT, BONE_INDEX } from '../../src/skeleton/canonicalSkeleton';
import { canonicalToSensorPosition } from '../../src/skeleton/sensorSpace';
import { PRIVACY_KEEP, SENSOR_INDEX, SENSOR_JOINT_COUNT } from '../../src/skeleton/sensorJoints';
import { StandingBaseline } from '../../src/evaluation/standingBaseline';
import { databaseStandingPose } from '../../src/evaluation/standingPose';
import { restClip } from '../motion/canonicalClips';
import { databaseFrom, sensorFrameOfPose, sensorJointsOfPose } from '../synthesis/synthesisTestKit';

const J = SENSOR_INDEX;
const IDENTITY = (() => {
  const rotations = new Float32Array(BONE_COUNT * 4);
  for (let b = 0; b < BONE_COUNT; b++) rotations[b * 4 + 3] = 1;
  return rotations;
})();

/** The T-pose's sensor joints relative to the midpoint of its shoulders (canonical metres), worked out by hand from forward kinematics. */
function tPoseFromShoulders(): Float32Array {
  const joints = sensorJointsOfPose(IDENTITY, [0, 1, 0]);
  const out = new Float32Array(SENSOR_JOINT_COUNT * 3);
  for (let j = 0; j < SENSOR_JOINT_COUNT; j++) {
    for (let c = 0; c < 3; c++) out[j * 3 + c] = joints[j * 3 + c] - (joints[J.leftShoulder * 3 + c] + joints[J.rightShoulder * 3 + c]) / 2;
  }
  return out;
}

/** A clip that walks at 1.5 m/s along x with the left thigh raised 60° (not standing). */
function walkingClip() {
  const clip = restClip('walk', 60, [0, 1, 0]);
  const s = Math.sin(Math.PI / 6);
  const c = Math.cos(Math.PI / 6);
  for (let f = 0; f < clip.frames; f++) {
    clip.rootPositions[f * 3] = (1.5 * f) / clip.fps;
    clip.rotations.set([s, 0, 0, c], (f * BONE_COUNT + BONE_INDEX.leftUpperLeg) * 4);
  }
  return clip;
}

describe('databaseStandingPose', () => {
  it('must average the standing frames only, relative to the shoulders, facing +z', () => {
    const database = databaseFrom([restClip('still', 90, [0, 1, 0]), walkingClip()]);
    const pose = databaseStandingPose(database);
    const expected = tPoseFromShoulders();
    for (let i = 0; i < expected.length; i++) expect(pose[i]).toBeCloseTo(expected[i], 2); // the database stores rotations quantized (< 1 mm here)
  });
});

describe('StandingBaseline', () => {
  const pose = tPoseFromShoulders();

  it('must hang the pose from the sensed shoulders and keep the sensed joints as they are', () => {
    const baseline = new StandingBaseline(pose);
    const frame = sensorFrameOfPose(IDENTITY, [0.3, 1.1, -2.5], 0, PRIVACY_KEEP);
    const input = frame.positions.slice();
    baseline.processFrame(frame);
    expect(frame.positions).toEqual(input);
    const truth = new Float32Array(SENSOR_JOINT_COUNT * 3);
    const joints = sensorJointsOfPose(IDENTITY, [0.3, 1.1, -2.5]);
    for (let j = 0; j < SENSOR_JOINT_COUNT; j++) canonicalToSensorPosition(joints, j * 3, truth, j * 3);
    for (let j = 0; j < SENSOR_JOINT_COUNT; j++) {
      // Canonical proportions measured: scale 1, so the hidden joints land on the truth (mm).
      for (let c = 0; c < 3; c++) expect(Math.abs(baseline.predicted[j * 3 + c] - truth[j * 3 + c])).toBeLessThan(1);
    }
    expect(baseline.predicted[J.leftHand * 3]).toBe(frame.positions[J.leftHand * 3]);
  });

  it('must turn the lower body with the shoulder line, low-passed', () => {
    const baseline = new StandingBaseline(pose);
    const turned = IDENTITY.slice();
    turned.set([0, Math.sin(Math.PI / 4), 0, Math.cos(Math.PI / 4)], BONE_INDEX.hips * 4);
    baseline.processFrame(sensorFrameOfPose(IDENTITY, [0, 1, -2.5], 0, PRIVACY_KEEP));
    const frame = sensorFrameOfPose(turned, [0, 1, -2.5], 0, PRIVACY_KEEP);
    baseline.processFrame(frame);
    const hip = J.leftHip * 3;
    const joints = sensorJointsOfPose(turned, [0, 1, -2.5]);
    const truth = new Float32Array(3);
    canonicalToSensorPosition(joints, hip, truth, 0);
    // One frame after a 90° turn the heading has moved only part of the way (1.5 Hz low-pass)…
    expect(Math.hypot(baseline.predicted[hip] - truth[0], baseline.predicted[hip + 2] - truth[2])).toBeGreaterThan(20);
    for (let i = 0; i < 60; i++) baseline.processFrame(frame);
    // …and two seconds later all of it.
    expect(Math.hypot(baseline.predicted[hip] - truth[0], baseline.predicted[hip + 2] - truth[2])).toBeLessThan(1);
  });
});
