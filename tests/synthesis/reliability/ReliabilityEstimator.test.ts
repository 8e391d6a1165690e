import { readFileSync } from 'node:fs';
import { resolve } from 'node:path';
import { describe, expect, it } from 'vitest';
import { SENSOR_INDEX, SENSOR_JOINT_COUNT } from '../../../src/skeleton/sensorJoints';
import { importBvh } from '../../../src/motion/bvhImport';
import { simulateRecording } from '../../../src/simulation/simulateRecording';
import { CANONICAL_EDGE_LENGTHS, EDGE_COUNT, EDGE_JOINTS } from '../../../src/synthesis/reliability/boneLengthCue';
import { ReliabilityEstimator } from '../../../src/synthesis/reliability/ReliabilityEstimator';
import { TRACKING_INFERRED, TRACKING_UNUSABLE } from '../../../src/synthesis/reliability/trackingCue';
import { createSensorFrame, sensorFrameFromUser } from '../../../src/synthesis/sensorFrame';
import { createCanonicalObservation } from '../../../src/synthesis/toCanonical';
import { frameOf, jitter, observe, sensorJoints, setRotation, shippedDatabase, standingPose } from './reliabilityTestKit';

const J = SENSOR_INDEX;
const DT = 1 / 30;
const TORSO_NECK = Array.from({ length: EDGE_COUNT }, (_, e) => e).find((e) => EDGE_JOINTS[e * 2] === J.torso && EDGE_JOINTS[e * 2 + 1] === J.neck)!;

/** Runs `frames` frames of a standing person through a fresh estimator; returns it. */
function warmedUp(frames = 40): { estimator: ReliabilityEstimator; standing: Float32Array } {
  const estimator = new ReliabilityEstimator(shippedDatabase());
  const standing = sensorJoints(standingPose());
  const observation = createCanonicalObservation();
  for (let f = 0; f < frames; f++) {
    const frame = frameOf(jitter(standing, f));
    estimator.update(frame, observe(frame, observation), DT);
  }
  return { estimator, standing };
}

describe('ReliabilityEstimator', () => {
  it('must trust every joint of a person standing still', () => {
    const { estimator, standing } = warmedUp();
    const frame = frameOf(jitter(standing, 40));
    expect(Array.from(estimator.update(frame, observe(frame), DT))).toEqual(new Array(SENSOR_JOINT_COUNT).fill(1));
  });

  it('must flag an inferred joint (pc 0.5) as unreliable and a null one as unusable', () => {
    const { estimator, standing } = warmedUp();
    const frame = frameOf(jitter(standing, 40));
    frame.confidences[J.leftElbow] = 0.5;
    frame.confidences[J.rightKnee] = -1;
    const reliable = estimator.update(frame, observe(frame), DT);
    expect(reliable[J.leftElbow]).toBe(0);
    expect(reliable[J.rightKnee]).toBe(0);
    expect(estimator.cues.tracking[J.leftElbow]).toBe(TRACKING_INFERRED);
    expect(estimator.cues.tracking[J.rightKnee]).toBe(TRACKING_UNUSABLE);
    expect(reliable[J.leftShoulder]).toBe(1);
  });

  it('must flag an arm moved into the hip at full confidence', () => {
    const { estimator, standing } = warmedUp();
    const observation = createCanonicalObservation();
    // The hand slides onto the outside of the left hip (5 cm out, 3 cm in front) over three frames.
    const hip = J.leftHip * 3;
    const target = [standing[hip] + 50, standing[hip + 1], standing[hip + 2] - 30];
    const hand = J.leftHand * 3;
    const flagged: number[] = [];
    for (let f = 0; f < 25; f++) {
      const positions = jitter(standing, 40 + f);
      const weight = Math.min(1, (f + 1) / 3);
      for (let c = 0; c < 3; c++) positions[hand + c] = standing[hand + c] + weight * (target[c] - standing[hand + c]);
      const frame = frameOf(positions);
      const reliable = estimator.update(frame, observe(frame, observation), DT);
      if (f >= 2) {
        flagged.push(reliable[J.leftHand] === 0 ? 1 : 0);
        expect(estimator.cues.interference[J.leftHand]).toBeGreaterThanOrEqual(1);
      }
    }
    expect(flagged.every((value) => value === 1)).toBe(true);
  });

  it('must flag a knee bent backwards', () => {
    const { estimator } = warmedUp();
    const observation = createCanonicalObservation();
    const pose = standingPose();
    for (let f = 0; f < 40; f++) {
      // Bend the left knee the wrong way (shin forward of the thigh), 2° per frame up to 40°.
      setRotation(pose, 'leftLowerLeg', [1, 0, 0], -Math.min(40, 2 * (f + 1)));
      const frame = frameOf(jitter(sensorJoints(pose), 40 + f));
      const reliable = estimator.update(frame, observe(frame, observation), DT);
      if (f >= 25) {
        expect(reliable[J.leftKnee]).toBe(0);
        expect(estimator.cues.pose[J.leftKnee]).toBeGreaterThanOrEqual(1);
        expect(reliable[J.rightKnee]).toBe(1);
      }
    }
  });

  it('must reject a hand that jumps 30 cm for one frame for at most 3 frames, and nothing else', () => {
    const { estimator, standing } = warmedUp();
    const observation = createCanonicalObservation();
    const rejectedFrames = new Int32Array(SENSOR_JOINT_COUNT);
    for (let f = 0; f < 20; f++) {
      const positions = jitter(standing, 40 + f);
      if (f === 5) positions[J.rightHand * 3] += 300;
      const frame = frameOf(positions);
      const reliable = estimator.update(frame, observe(frame, observation), DT);
      for (let j = 0; j < SENSOR_JOINT_COUNT; j++) if (reliable[j] === 0) rejectedFrames[j]++;
    }
    expect(rejectedFrames[J.rightHand]).toBeGreaterThanOrEqual(1);
    expect(rejectedFrames[J.rightHand]).toBeLessThanOrEqual(3);
    for (let j = 0; j < SENSOR_JOINT_COUNT; j++) if (j !== J.rightHand) expect(rejectedFrames[j], `joint ${j}`).toBe(0);
  });

  it('must flag a 30 cm jump for the frames it lasts, and trust the joint again right after', () => {
    const { estimator, standing } = warmedUp();
    const observation = createCanonicalObservation();
    const decisions: number[] = [];
    for (let f = 0; f < 20; f++) {
      const positions = jitter(standing, 40 + f);
      if (f >= 5 && f < 10) positions[J.rightHand * 3 + 1] += 300;
      const frame = frameOf(positions);
      decisions.push(estimator.update(frame, observe(frame, observation), DT)[J.rightHand]);
    }
    expect(decisions.slice(5, 10)).toEqual([0, 0, 0, 0, 0]);
    expect(decisions.slice(0, 5)).toEqual([1, 1, 1, 1, 1]);
    // Back within the hysteresis limit (returnFrames) and stays back.
    expect(decisions.slice(12)).toEqual(new Array(8).fill(1));
  });

  it('must not flag a fast but real wave (directing traffic, hands up to 4.5 m/s)', () => {
    const bvh = readFileSync(resolve(__dirname, '../../../../shared/mocap/cmu/14_25.bvh'), 'utf8');
    const { clip } = importBvh(bvh, { name: '14_25', fps: 30 });
    const recording = simulateRecording(clip, { scenario: 'clean', seed: 3, startSeconds: 9, durationSeconds: 5, distanceMetres: 2.5 });
    const estimator = new ReliabilityEstimator(shippedDatabase());
    const frame = createSensorFrame();
    const observation = createCanonicalObservation();
    let handFrames = 0;
    let handRejections = 0;
    let continuityFailures = 0;
    let previousT = 0;
    for (const recorded of recording.frames) {
      sensorFrameFromUser(recorded.users[0], frame);
      const reliable = estimator.update(frame, observe(frame, observation), (recorded.t - previousT) / 1000 || DT);
      previousT = recorded.t;
      for (const hand of [J.leftHand, J.rightHand]) {
        handFrames++;
        if (reliable[hand] === 0) handRejections++;
        if (estimator.cues.jump[hand] >= 1) continuityFailures++;
      }
    }
    expect(continuityFailures).toBe(0);
    expect(handRejections / handFrames).toBeLessThan(0.02);
  });

  it('must accept every joint of a tracker whose torso sits lower on the spine than the database\'s (self-calibration)', () => {
    // Kinect v1 style: the torso joint well below the chest, so torso→neck is 60 % longer than the
    // database's neck→torso (as Kinect v1 puts it, docs/sensor-profiles.md); a fixed band would fail the trunk every frame.
    const bvh = readFileSync(resolve(__dirname, '../../../../shared/mocap/cmu/14_25.bvh'), 'utf8');
    const { clip } = importBvh(bvh, { name: '14_25', fps: 30 });
    const recording = simulateRecording(clip, { scenario: 'clean', seed: 4, startSeconds: 2, durationSeconds: 12, distanceMetres: 2.5 });
    const estimator = new ReliabilityEstimator(shippedDatabase());
    const frame = createSensorFrame();
    const observation = createCanonicalObservation();
    const rejected = new Array(SENSOR_JOINT_COUNT).fill(0);
    let judged = 0;
    let edgeOverCanonical = 0;
    for (const [index, recorded] of recording.frames.entries()) {
      sensorFrameFromUser(recorded.users[0], frame);
      for (let c = 0; c < 3; c++) {
        const neck = frame.positions[J.neck * 3 + c];
        frame.positions[J.torso * 3 + c] = neck + (frame.positions[J.torso * 3 + c] - neck) * 1.6;
      }
      const reliable = estimator.update(frame, observe(frame, observation), DT);
      const trunk = Math.hypot(...[0, 1, 2].map((c) => frame.positions[J.torso * 3 + c] - frame.positions[J.neck * 3 + c]) as [number, number, number]) / 1000;
      if (trunk > CANONICAL_EDGE_LENGTHS[TORSO_NECK] * 1.5) edgeOverCanonical++;
      // The first two seconds calibrate.
      if (index < 60) continue;
      judged++;
      for (let j = 0; j < SENSOR_JOINT_COUNT; j++) if (reliable[j] === 0) rejected[j]++;
    }
    // The edge is beyond what the canonical guess tolerates (10 % + 30 %) in nearly every frame ...
    expect(edgeOverCanonical / recording.frames.length).toBeGreaterThan(0.9);
    // ... and yet no joint is rejected in more than 2 % of the frames after the calibration.
    expect(Math.max(...rejected) / judged).toBeLessThan(0.02);
  });

  it('must start over on reset and not modify its inputs', () => {
    const { estimator, standing } = warmedUp();
    const frame = frameOf(jitter(standing, 50));
    const before = Float32Array.from(frame.positions);
    estimator.update(frame, observe(frame), DT);
    expect(Array.from(frame.positions)).toEqual(Array.from(before));
    estimator.reset();
    expect(estimator.proportions.samples).toBe(0);
  });
});
