import { describe, expect, it } from 'vitest';
import { REST_SENSOR_JOINTS } from '../../src/skeleton/restPose';
import { SENSOR_INDEX, SENSOR_JOINT_COUNT } from '../../src/skeleton/sensorJoints';
import { markHiddenJoints } from '../../src/simulation/bodyOcclusion';

/** A standing T-pose (sensor space, mm) with its torso at x, depth z. */
function standing(x: number, z: number): Float64Array {
  const pose = new Float64Array(SENSOR_JOINT_COUNT * 3);
  for (let j = 0; j < SENSOR_JOINT_COUNT; j++) {
    pose[j * 3] = REST_SENSOR_JOINTS[j * 3] * 1000 + x;
    pose[j * 3 + 1] = REST_SENSOR_JOINTS[j * 3 + 1] * 1000 - 900;
    pose[j * 3 + 2] = z - REST_SENSOR_JOINTS[j * 3 + 2] * 1000;
  }
  return pose;
}

function hiddenOf(target: Float64Array, occluder: Float64Array): number[] {
  const hidden = new Uint8Array(SENSOR_JOINT_COUNT);
  const count = markHiddenJoints(target, 0, occluder, 0, hidden);
  const joints = [...hidden].flatMap((flag, j) => (flag === 1 ? [j] : []));
  expect(count).toBe(joints.length);
  return joints;
}

describe('markHiddenJoints', () => {
  it('must hide the body of a person straight behind another one, and nothing of the one in front', () => {
    const front = standing(0, 2000);
    const back = standing(0, 2600);
    // The outstretched arms of the one behind are above the sensor's height and farther away, so they are seen below the front arms: visible.
    const arms = [SENSOR_INDEX.leftElbow, SENSOR_INDEX.rightElbow, SENSOR_INDEX.leftHand, SENSOR_INDEX.rightHand];
    const body = Array.from({ length: SENSOR_JOINT_COUNT }, (_, j) => j).filter((j) => !arms.includes(j));
    expect(hiddenOf(back, front)).toEqual(body);
    expect(hiddenOf(front, back)).toEqual([]);
  });

  it('must hide nothing of people side by side a metre apart, or of two people at the same depth', () => {
    expect(hiddenOf(standing(1000, 2600), standing(-200, 2000))).toEqual([]);
    expect(hiddenOf(standing(2000, 2600), standing(0, 2000))).toEqual([]);
    expect(hiddenOf(standing(300, 2000), standing(0, 2000))).toEqual([]);
  });

  it('must hide only the joints behind the body when the person behind stands half aside', () => {
    // The one behind stands 35 cm to the right (larger x): its right side is behind the front body, its left hand is not.
    const hidden = hiddenOf(standing(350, 2600), standing(0, 2000));
    expect(hidden).toContain(SENSOR_INDEX.rightShoulder);
    expect(hidden).not.toContain(SENSOR_INDEX.leftHand);
    expect(hidden.length).toBeLessThan(SENSOR_JOINT_COUNT);
  });

  it('must accumulate over occluders and leave its inputs unchanged', () => {
    const target = standing(0, 3000);
    const copy = target.slice();
    const hidden = new Uint8Array(SENSOR_JOINT_COUNT);
    hidden[SENSOR_INDEX.head] = 1;
    markHiddenJoints(target, 0, standing(5000, 2000), 0, hidden);
    expect(hidden[SENSOR_INDEX.head]).toBe(1);
    expect(target).toEqual(copy);
  });
});
