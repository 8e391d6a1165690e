import { describe, expect, it } from 'vitest';
import { SENSOR_INDEX, SENSOR_JOINT_COUNT } from '../../../src/skeleton/sensorJoints';
import { legChainCue, legChainDistance } from '../../../src/synthesis/reliability/legChainCue';
import { ReliabilityEstimator } from '../../../src/synthesis/reliability/ReliabilityEstimator';
import { createCanonicalObservation } from '../../../src/synthesis/toCanonical';
import { frameOf, jitter, observe, sensorJoints, setRotation, shippedDatabase, standingPose } from './reliabilityTestKit';

const J = SENSOR_INDEX;
const DT = 1 / 30;

/** Canonical joint positions (m) and the leg lengths of a pose. */
function chainInputs(pose: Float32Array): { positions: Float32Array; legLengths: Float32Array } {
  const positions = observe(frameOf(sensorJoints(pose))).jointPositions;
  const d = (a: number, b: number) => Math.hypot(positions[a * 3] - positions[b * 3], positions[a * 3 + 1] - positions[b * 3 + 1], positions[a * 3 + 2] - positions[b * 3 + 2]);
  return { positions, legLengths: Float32Array.of(d(J.leftHip, J.leftKnee) + d(J.leftKnee, J.leftFoot), d(J.rightHip, J.rightKnee) + d(J.rightKnee, J.rightFoot)) };
}

describe('legChainCue', () => {
  const distance = legChainDistance(shippedDatabase());
  const candidate = new Uint8Array(SENSOR_JOINT_COUNT).fill(1);

  it('must pass both legs of a person standing', () => {
    const { positions, legLengths } = chainInputs(standingPose());
    const score = new Float32Array(SENSOR_JOINT_COUNT);
    legChainCue(positions, candidate, legLengths, distance, 1, score);
    expect(Math.max(...score)).toBeLessThan(1);
  });

  it('must flag the foot of a leg thrown back and lifted (thigh 50° back, shin folded 100° behind it), not the other leg', () => {
    const pose = standingPose();
    setRotation(pose, 'leftUpperLeg', [1, 0, 0], 50);
    setRotation(pose, 'leftLowerLeg', [1, 0, 0], 100);
    const { positions, legLengths } = chainInputs(pose);
    const score = new Float32Array(SENSOR_JOINT_COUNT);
    legChainCue(positions, candidate, legLengths, distance, 1, score);
    expect(score[J.leftFoot]).toBeGreaterThanOrEqual(1);
    expect(score[J.rightFoot]).toBeLessThan(1);
    expect(score[J.rightKnee]).toBeLessThan(1);
  });

  it('must say nothing without both hips and the neck', () => {
    const pose = standingPose();
    setRotation(pose, 'leftUpperLeg', [1, 0, 0], 50);
    setRotation(pose, 'leftLowerLeg', [1, 0, 0], 100);
    const { positions, legLengths } = chainInputs(pose);
    const partial = candidate.slice();
    partial[J.neck] = 0;
    const score = new Float32Array(SENSOR_JOINT_COUNT).fill(7);
    legChainCue(positions, partial, legLengths, distance, 1, score);
    expect(Array.from(score)).toEqual(new Array(SENSOR_JOINT_COUNT).fill(0));
  });

  it('must be reproducible and not modify its inputs', () => {
    const { positions, legLengths } = chainInputs(standingPose());
    const copy = positions.slice();
    const a = new Float32Array(SENSOR_JOINT_COUNT);
    const b = new Float32Array(SENSOR_JOINT_COUNT);
    legChainCue(positions, candidate, legLengths, distance, 1, a);
    legChainCue(positions, candidate, legLengths, legChainDistance(shippedDatabase()), 1, b);
    expect(Array.from(a)).toEqual(Array.from(b));
    expect(Array.from(positions)).toEqual(Array.from(copy));
  });
});

describe('ReliabilityEstimator with the leg chain', () => {
  it('must flag a leg thrown back and lifted at full confidence', () => {
    const estimator = new ReliabilityEstimator(shippedDatabase());
    const standing = standingPose();
    const observation = createCanonicalObservation();
    for (let f = 0; f < 40; f++) {
      const frame = frameOf(jitter(sensorJoints(standing), f));
      estimator.update(frame, observe(frame, observation), DT);
    }
    const pose = standingPose();
    setRotation(pose, 'leftUpperLeg', [1, 0, 0], 50);
    setRotation(pose, 'leftLowerLeg', [1, 0, 0], 100);
    let flagged = 0;
    for (let f = 0; f < 10; f++) {
      const frame = frameOf(jitter(sensorJoints(pose), 40 + f));
      const reliable = estimator.update(frame, observe(frame, observation), DT);
      if (reliable[J.leftFoot] === 0) flagged++;
      expect(reliable[J.rightFoot]).toBe(1);
    }
    expect(flagged).toBe(10);
  });
});
