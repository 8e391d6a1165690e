import { describe, expect, it } from 'vitest';
import { SENSOR_INDEX } from '../../../src/skeleton/sensorJoints';
import { EDGE_COUNT, EDGE_JOINTS } from '../../../src/synthesis/reliability/boneLengthCue';
import { edgeBlame } from '../../../src/synthesis/reliability/edgeBlame';

const J = SENSOR_INDEX;

function edge(a: number, b: number): number {
  for (let e = 0; e < EDGE_COUNT; e++) {
    if ((EDGE_JOINTS[e * 2] === a && EDGE_JOINTS[e * 2 + 1] === b) || (EDGE_JOINTS[e * 2] === b && EDGE_JOINTS[e * 2 + 1] === a)) return e;
  }
  throw new Error('no such edge');
}

function blame(failing: [number, number, number][], failed: number[] = []): Float32Array {
  const scores = new Float32Array(EDGE_COUNT);
  for (const [a, b, score] of failing) scores[edge(a, b)] = score;
  const candidate = new Uint8Array(15).fill(1);
  const failedMask = new Uint8Array(15);
  for (const joint of failed) failedMask[joint] = 1;
  const out = new Float32Array(15);
  edgeBlame(EDGE_JOINTS, scores, candidate, failedMask, out);
  return out;
}

describe('edgeBlame', () => {
  it('must blame a jumped elbow, not the hand whose forearm it broke', () => {
    const out = blame([[J.leftShoulder, J.leftElbow, 2], [J.leftElbow, J.leftHand, 3]]);
    expect(out[J.leftElbow]).toBe(3);
    expect(out[J.leftHand]).toBe(0);
    expect(out[J.leftShoulder]).toBe(0);
  });

  it('must blame a jumped hand, the only joint all of whose edges fail', () => {
    const out = blame([[J.rightElbow, J.rightHand, 1.5]]);
    expect(out[J.rightHand]).toBe(1.5);
    expect(out[J.rightElbow]).toBe(0);
  });

  it('must blame a jumped torso for all the trunk edges it breaks', () => {
    const out = blame([[J.torso, J.neck, 2], [J.torso, J.leftHip, 2], [J.torso, J.rightHip, 2], [J.torso, J.leftShoulder, 1.2], [J.torso, J.rightShoulder, 1.2]]);
    expect(out[J.torso]).toBe(2);
    expect(out[J.neck] + out[J.leftHip] + out[J.rightHip]).toBe(0);
  });

  it('must let a joint another cue failed explain its broken edges first', () => {
    const out = blame([[J.leftElbow, J.leftHand, 2]], [J.leftElbow]);
    expect(out[J.leftElbow]).toBe(2);
    expect(out[J.leftHand]).toBe(0);
  });
});
