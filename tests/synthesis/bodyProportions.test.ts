import { describe, expect, it } from 'vitest';
import { BONE_COUNT, BONE_INDEX, REST_OFFSETS } from '../../src/skeleton/canonicalSkeleton';
import { forwardKinematics, sensorJointPositions } from '../../src/skeleton/forwardKinematics';
import { SENSOR_INDEX, SENSOR_JOINT_COUNT, PRIVACY_KEEP } from '../../src/skeleton/sensorJoints';
import { BodyProportions, WARM_UP_SAMPLES } from '../../src/synthesis/bodyProportions';
import { gaussian, seededRandom } from '../math/quaternionHelpers';

/** Sensor joints (canonical metres) of a person `scale` × canonical, arms `armFactor` × that, in the T-pose. */
function personJoints(scale: number, armFactor = 1): Float32Array {
  const offsets = new Float32Array(BONE_COUNT * 3);
  for (let bone = 0; bone < BONE_COUNT; bone++) {
    const arm = bone === BONE_INDEX.leftLowerArm || bone === BONE_INDEX.rightLowerArm ? armFactor : 1;
    for (let axis = 0; axis < 3; axis++) offsets[bone * 3 + axis] = REST_OFFSETS[bone * 3 + axis] * scale * arm;
  }
  const rotations = new Float32Array(BONE_COUNT * 4);
  for (let bone = 0; bone < BONE_COUNT; bone++) rotations[bone * 4 + 3] = 1;
  const positions = new Float32Array(BONE_COUNT * 3);
  const world = new Float32Array(BONE_COUNT * 4);
  forwardKinematics(rotations, [0, 1, 0], offsets, positions, world);
  const joints = new Float32Array(SENSOR_JOINT_COUNT * 3);
  sensorJointPositions(positions, world, joints, scale);
  return joints;
}

describe('BodyProportions', () => {
  it('must measure the trunk from the hips to the neck wherever the tracker puts its torso, and refuse one twice too long', () => {
    const upperChest = BONE_INDEX.upperChest;
    const trunkRatio = (move: (joints: Float32Array) => void) => {
      const proportions = new BodyProportions();
      const joints = personJoints(1);
      move(joints);
      const reliable = new Uint8Array(SENSOR_JOINT_COUNT).fill(1);
      for (let frame = 0; frame < WARM_UP_SAMPLES * 2; frame++) proportions.update(joints, reliable);
      return proportions.offsets[upperChest * 3 + 1] / REST_OFFSETS[upperChest * 3 + 1];
    };
    const neck = SENSOR_INDEX.neck * 3;
    const torso = SENSOR_INDEX.torso * 3;
    // Kinect v1's Spine joint: the torso 12 cm lower on the spine. The trunk's bones keep their length.
    expect(trunkRatio((joints) => (joints[torso + 1] -= 0.12))).toBeCloseTo(1, 3);
    // A neck 1.3 × as far above the hips is learned; 2.2 × is a tracking error.
    const stretch = (factor: number) => (joints: Float32Array) => {
      const l = SENSOR_INDEX.leftHip * 3;
      const r = SENSOR_INDEX.rightHip * 3;
      for (let c = 0; c < 3; c++) {
        const mid = (joints[l + c] + joints[r + c]) / 2;
        joints[neck + c] = mid + (joints[neck + c] - mid) * factor;
      }
    };
    expect(trunkRatio(stretch(1.3))).toBeCloseTo(1.3, 2);
    expect(trunkRatio(stretch(2.2))).toBeLessThan(1.2);
  });

  it('must converge to the person’s scale from noisy reliable frames', () => {
    const proportions = new BodyProportions();
    const truth = personJoints(1.07);
    const noisy = new Float32Array(truth.length);
    const reliable = new Uint8Array(SENSOR_JOINT_COUNT).fill(1);
    const random = seededRandom(7);
    for (let frame = 0; frame < 600; frame++) {
      for (let i = 0; i < truth.length; i++) noisy[i] = truth[i] + 0.01 * gaussian(random);
      proportions.update(noisy, reliable);
    }
    expect(proportions.samples).toBe(600);
    expect(proportions.scale).toBeCloseTo(1.07, 1);
    expect(Math.abs(proportions.scale - 1.07)).toBeLessThan(0.02);
    const thigh = BONE_INDEX.leftLowerLeg;
    expect(Math.abs(proportions.offsets[thigh * 3 + 1] - REST_OFFSETS[thigh * 3 + 1] * 1.07)).toBeLessThan(0.01);
  });

  it('must take the scale from the shoulders and upper arms, not from a tracker hand at the wrist (privacy mode)', () => {
    // MediaPipe's hand is the wrist: the forearm measures 0.83 × canonical. With only the
    // privacy joints, the median of all measurements made such a person 8 % small.
    const proportions = new BodyProportions();
    const joints = personJoints(1.05);
    for (const [elbow, hand] of [[SENSOR_INDEX.leftElbow, SENSOR_INDEX.leftHand], [SENSOR_INDEX.rightElbow, SENSOR_INDEX.rightHand]]) {
      for (let c = 0; c < 3; c++) joints[hand * 3 + c] = joints[elbow * 3 + c] + (joints[hand * 3 + c] - joints[elbow * 3 + c]) * 0.8;
    }
    const reliable = Uint8Array.from(PRIVACY_KEEP);
    for (let frame = 0; frame < WARM_UP_SAMPLES * 2; frame++) proportions.update(joints, reliable);
    expect(proportions.scale).toBeCloseTo(1.05, 3);
    // The forearm itself keeps its own measurement.
    const forearm = BONE_INDEX.leftHand;
    expect(proportions.offsets[forearm * 3] / REST_OFFSETS[forearm * 3]).toBeCloseTo(1.05 * 0.8, 2);
  });

  it('must keep canonical offsets until a measurement has warmed up', () => {
    const proportions = new BodyProportions();
    const joints = personJoints(1.1);
    const reliable = new Uint8Array(SENSOR_JOINT_COUNT).fill(1);
    for (let frame = 0; frame < WARM_UP_SAMPLES - 1; frame++) proportions.update(joints, reliable);
    expect(proportions.scale).toBe(1);
    expect(Array.from(proportions.offsets)).toEqual(Array.from(REST_OFFSETS));
    proportions.update(joints, reliable);
    expect(proportions.scale).toBeCloseTo(1.1, 5);
  });

  it('must ignore outlier frames after the warm-up', () => {
    const proportions = new BodyProportions();
    const good = personJoints(1, 1);
    const stretched = personJoints(1, 1.5);
    const reliable = new Uint8Array(SENSOR_JOINT_COUNT).fill(1);
    for (let frame = 0; frame < 60; frame++) proportions.update(good, reliable);
    for (let frame = 0; frame < 30; frame++) proportions.update(stretched, reliable);
    const upperArm = BONE_INDEX.leftLowerArm;
    expect(proportions.offsets[upperArm * 3]).toBeCloseTo(REST_OFFSETS[upperArm * 3], 4);
  });

  it('must measure only between reliable joints and scale the unmeasured legs in privacy mode', () => {
    const proportions = new BodyProportions();
    const joints = personJoints(0.9);
    // Corrupt the hidden joints: they must not be read.
    for (let j = 0; j < SENSOR_JOINT_COUNT; j++) if (!PRIVACY_KEEP[j]) joints[j * 3 + 1] = 50;
    const reliable = Uint8Array.from(PRIVACY_KEEP);
    for (let frame = 0; frame < 60; frame++) proportions.update(joints, reliable);
    expect(proportions.scale).toBeCloseTo(0.9, 4);
    const shin = BONE_INDEX.leftFoot;
    expect(proportions.offsets[shin * 3 + 1]).toBeCloseTo(REST_OFFSETS[shin * 3 + 1] * 0.9, 4);
  });

  it('must not modify its inputs and must start over on reset', () => {
    const proportions = new BodyProportions();
    const joints = personJoints(1.05);
    const copy = Float32Array.from(joints);
    const reliable = new Uint8Array(SENSOR_JOINT_COUNT).fill(1);
    reliable[SENSOR_INDEX.head] = 0;
    for (let frame = 0; frame < 30; frame++) proportions.update(joints, reliable);
    expect(Array.from(joints)).toEqual(Array.from(copy));
    expect(proportions.scale).not.toBe(1);
    proportions.reset();
    expect(proportions.scale).toBe(1);
    expect(proportions.samples).toBe(0);
  });
});
