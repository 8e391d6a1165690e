import { Quaternion } from 'three';
import { describe, expect, it } from 'vitest';
import { BONE_COUNT, BONE_INDEX, BONE_PARENT, REST_OFFSETS, type CanonicalBoneName } from '../../src/skeleton/canonicalSkeleton';
import { forwardKinematics, sensorJointPositions } from '../../src/skeleton/forwardKinematics';
import { NEVER_SENSED_BONES } from '../../src/skeleton/sensorMapping';
import { SENSOR_INDEX, SENSOR_JOINT_COUNT } from '../../src/skeleton/sensorJoints';
import type { SensorFrame } from '../../src/synthesis/sensorFrame';
import { createCanonicalObservation, toCanonical, type CanonicalObservation } from '../../src/synthesis/toCanonical';
import { axisAngle } from '../math/quaternionHelpers';
import { ALL_RELIABLE, restPose, sensorFrameOfPose, sensorJointsOfPose } from './synthesisTestKit';

/** The hips joint of every pose: canonical metres, 2.4 m in front of the sensor. */
const ROOT = [0.1, 0.95, -2.4];
const DEGREE = Math.PI / 180;

/** Sets bone `bone`'s local rotation in `pose` to `degrees` about `axis`. */
function turn(pose: Float32Array, bone: CanonicalBoneName, axis: readonly [number, number, number], degrees: number): Float32Array {
  pose.set(axisAngle(axis, degrees * DEGREE), BONE_INDEX[bone] * 4);
  return pose;
}

function armsRaisedElbowsBent(): Float32Array {
  const pose = restPose();
  turn(pose, 'leftShoulder', [0, 0, 1], 10);
  turn(pose, 'leftUpperArm', [0, 0, 1], 50);
  turn(pose, 'leftLowerArm', [0, 1, 0], -70);
  turn(pose, 'rightShoulder', [0, 0, 1], -10);
  turn(pose, 'rightUpperArm', [0, 0, 1], -50);
  return turn(pose, 'rightLowerArm', [0, 1, 0], 90);
}

function leftKneeBentForward(): Float32Array {
  const pose = restPose();
  turn(pose, 'leftUpperLeg', [1, 0, 0], -50);
  return turn(pose, 'leftLowerLeg', [1, 0, 0], 80);
}

function bodyTurned(degrees: number): Float32Array {
  const pose = restPose();
  turn(pose, 'leftUpperArm', [0, 0, 1], -70);
  turn(pose, 'rightUpperArm', [0, 0, 1], 70);
  return turn(pose, 'hips', [0, 1, 0], degrees);
}

/** The trunk leaning 30° forward at the hips (legs kept vertical), the head nodding 20°. */
function trunkLeaningForward(): Float32Array {
  const pose = restPose();
  turn(pose, 'hips', [1, 0, 0], 30);
  turn(pose, 'leftUpperLeg', [1, 0, 0], -30);
  turn(pose, 'rightUpperLeg', [1, 0, 0], -30);
  return turn(pose, 'neck', [1, 0, 0], 20);
}

/** The upper body turned 30° left about the vertical, 10° on each of spine, chest and upperChest. */
function upperBodyTurnedEvenly(): Float32Array {
  const pose = restPose();
  turn(pose, 'spine', [0, 1, 0], 10);
  turn(pose, 'chest', [0, 1, 0], 10);
  return turn(pose, 'upperChest', [0, 1, 0], 10);
}

function observe(frame: SensorFrame, use: Uint8Array = ALL_RELIABLE): CanonicalObservation {
  const out = createCanonicalObservation();
  toCanonical(frame, use, out);
  return out;
}

/** Per named bone: 1 where the observation marks it sensed. */
function sensed(observation: CanonicalObservation, bones: readonly CanonicalBoneName[]): number[] {
  return bones.map((bone) => observation.boneSensed[BONE_INDEX[bone]]);
}

const parentWorld = new Quaternion();
const boneWorld = new Quaternion();

/**
 * The sensor joints (canonical metres) of an observation's sensed world rotations put back through
 * forward kinematics with the rest proportions, from its root; a bone not sensed keeps its rest
 * rotation relative to its parent.
 */
function sensorJointsOfObservation(observation: CanonicalObservation): Float32Array {
  const local = restPose();
  for (let bone = 0; bone < BONE_COUNT; bone++) {
    if (!observation.boneSensed[bone]) continue;
    const parent = BONE_PARENT[bone];
    if (parent >= 0) expect(observation.boneSensed[parent], `parent of bone ${bone} sensed`).toBe(1);
    if (parent >= 0) parentWorld.fromArray(observation.worldRotations as unknown as number[], parent * 4);
    else parentWorld.identity();
    boneWorld.fromArray(observation.worldRotations as unknown as number[], bone * 4);
    parentWorld.invert().multiply(boneWorld).toArray(local as unknown as number[], bone * 4);
  }
  const positions = new Float32Array(BONE_COUNT * 3);
  const world = new Float32Array(BONE_COUNT * 4);
  const joints = new Float32Array(SENSOR_JOINT_COUNT * 3);
  forwardKinematics(local, observation.rootPosition, REST_OFFSETS, positions, world);
  sensorJointPositions(positions, world, joints);
  return joints;
}

/** Largest distance (metres) between the same sensor joints of two [15×3] arrays. */
function largestJointError(a: Float32Array, b: Float32Array): number {
  let largest = 0;
  for (let j = 0; j < SENSOR_JOINT_COUNT; j++) {
    largest = Math.max(largest, Math.hypot(a[j * 3] - b[j * 3], a[j * 3 + 1] - b[j * 3 + 1], a[j * 3 + 2] - b[j * 3 + 2]));
  }
  return largest;
}

/** Bones a full frame of the 15 joints senses: all but feet and toes (the foot joint is the ankle; nothing is sensed past it). */
const SENSED_IN_A_FULL_FRAME = Uint8Array.from({ length: BONE_COUNT }, (_, bone) =>
  NEVER_SENSED_BONES.some((name) => BONE_INDEX[name] === bone) ? 0 : 1,
);

describe('toCanonical', () => {
  // Round trip: pose → forward kinematics → the 15 sensor joints → toCanonical → forward
  // kinematics again, with the same (rest) proportions. The joints come back within 0.01 mm (the
  // largest error on these poses is 0.00015 mm: float32 millimetres 2.4 m from the sensor, and
  // float32 quaternions). What does not come back, and so is kept out of these poses:
  // - a bend of the spine: toCanonical spreads hips⁻¹ · upper body evenly over spine, chest and
  //   upperChest and aims the hips' up axis at the torso, so an even turn of the upper body about
  //   the vertical comes back but an evenly spread forward bend does not (15 mm for 10° on each
  //   spine bone); the trunk here leans at the hips;
  // - the hands and feet have no twist or bend of their own: a hand continues its forearm (a
  //   wrist bend moves the hand joint), and the feet and toes are never sensed (the foot joint is
  //   the ankle), so the observation leaves them out;
  // - the head follows the neck when the frame has no head orientation (these frames have none),
  //   so a nod of the head on the neck is not kept.
  // The twists of the upper arms, forearms and thighs about themselves come from bend planes, not
  // from the pose, and move no sensor joint.
  const poses: [string, () => Float32Array][] = [
    ['the rest pose', restPose],
    ['arms raised with the elbows bent and the shoulders shrugged', armsRaisedElbowsBent],
    ['the left knee bent forward', leftKneeBentForward],
    ['the body turned 60° about the vertical', () => bodyTurned(60)],
    ['the trunk leaning forward', trunkLeaningForward],
    ['the upper body turned 30° about the vertical, evenly over the spine', upperBodyTurnedEvenly],
  ];
  for (const [name, makePose] of poses) {
    it(`must put the sensor joints back where they were for ${name}`, () => {
      const pose = makePose();
      const observation = observe(sensorFrameOfPose(pose, ROOT));
      expect(Array.from(observation.boneSensed)).toEqual(Array.from(SENSED_IN_A_FULL_FRAME));
      expect(observation.boneDirectionOnly.every((flag) => flag === 0)).toBe(true);
      expect(observation.rootSensed).toBe(true);
      expect(largestJointError(sensorJointsOfObservation(observation), sensorJointsOfPose(pose, ROOT))).toBeLessThan(1e-5);
    });
  }

  it('must spread the turn between the hips and the upper body evenly over spine, chest and upperChest', () => {
    const pose = restPose();
    turn(pose, 'upperChest', [0, 1, 0], 30);
    const observation = observe(sensorFrameOfPose(pose, ROOT));
    const third = axisAngle([0, 1, 0], 10 * DEGREE);
    for (const bone of ['spine', 'chest', 'upperChest'] as const) {
      parentWorld.fromArray(observation.worldRotations as unknown as number[], BONE_PARENT[BONE_INDEX[bone]] * 4);
      boneWorld.fromArray(observation.worldRotations as unknown as number[], BONE_INDEX[bone] * 4);
      const local = parentWorld.invert().multiply(boneWorld);
      // Components, not angleTo: acos near 1 turns float32 rounding into 5e-4 rad.
      expect(Math.hypot(local.x - third[0], local.y - third[1], local.z - third[2], local.w - third[3]), bone).toBeLessThan(1e-6);
    }
  });

  it('must report the root at the hips joint', () => {
    const observation = observe(sensorFrameOfPose(trunkLeaningForward(), ROOT));
    expect(Math.hypot(observation.rootPosition[0] - ROOT[0], observation.rootPosition[1] - ROOT[1], observation.rootPosition[2] - ROOT[2])).toBeLessThan(1e-5);
  });

  it('must give a body turned by θ the heading θ, from the hips or else the shoulders', () => {
    const noHips = ALL_RELIABLE.slice();
    noHips[SENSOR_INDEX.leftHip] = 0;
    noHips[SENSOR_INDEX.rightHip] = 0;
    for (const degrees of [-150, -60, 0, 60, 150]) {
      const frame = sensorFrameOfPose(bodyTurned(degrees), ROOT);
      const fromHips = observe(frame);
      expect(fromHips.headingSensed).toBe(true);
      expect(fromHips.heading).toBeCloseTo(degrees * DEGREE, 5);
      const fromShoulders = observe(frame, noHips);
      expect(fromShoulders.rootSensed).toBe(false);
      expect(fromShoulders.headingSensed).toBe(true);
      expect(fromShoulders.heading).toBeCloseTo(degrees * DEGREE, 5);
    }
  });

  it('must not use a joint with use = 0: its bones are not sensed and its position changes nothing', () => {
    const frame = sensorFrameOfPose(armsRaisedElbowsBent(), ROOT);
    const full = observe(frame);
    const noElbow = ALL_RELIABLE.slice();
    noElbow[SENSOR_INDEX.leftElbow] = 0;
    const withoutElbow = observe(frame, noElbow);
    expect(sensed(withoutElbow, ['leftUpperArm', 'leftLowerArm', 'leftHand'])).toEqual([0, 0, 0]);
    // The other bones are as they were, and moving the unused elbow away does not change them.
    frame.positions[SENSOR_INDEX.leftElbow * 3 + 1] += 300;
    const movedElbow = observe(frame, noElbow);
    for (let bone = 0; bone < BONE_COUNT; bone++) {
      if (!withoutElbow.boneSensed[bone]) continue;
      expect(full.boneSensed[bone]).toBe(1);
      expect(Array.from(withoutElbow.worldRotations.subarray(bone * 4, bone * 4 + 4))).toEqual(Array.from(full.worldRotations.subarray(bone * 4, bone * 4 + 4)));
      expect(Array.from(movedElbow.worldRotations.subarray(bone * 4, bone * 4 + 4))).toEqual(Array.from(full.worldRotations.subarray(bone * 4, bone * 4 + 4)));
    }
    expect(Array.from(movedElbow.boneSensed)).toEqual(Array.from(withoutElbow.boneSensed));
  });

  it('must sense an upper arm whose hand is not used by its direction only', () => {
    const noHand = ALL_RELIABLE.slice();
    noHand[SENSOR_INDEX.leftHand] = 0;
    const observation = observe(sensorFrameOfPose(armsRaisedElbowsBent(), ROOT), noHand);
    expect(sensed(observation, ['leftUpperArm', 'leftLowerArm', 'leftHand'])).toEqual([1, 0, 0]);
    expect(observation.boneDirectionOnly[BONE_INDEX.leftUpperArm]).toBe(1);
    expect(observation.boneDirectionOnly[BONE_INDEX.rightUpperArm]).toBe(0);
  });

  it('must not use a joint the sensor does not track (pc = 0) even with use = 1', () => {
    const frame = sensorFrameOfPose(leftKneeBentForward(), ROOT);
    frame.confidences[SENSOR_INDEX.leftKnee] = 0;
    const observation = observe(frame);
    expect(sensed(observation, ['leftUpperLeg', 'leftLowerLeg', 'rightUpperLeg'])).toEqual([0, 0, 1]);
  });

  it('must not modify the input frame or the use mask', () => {
    const frame = sensorFrameOfPose(trunkLeaningForward(), ROOT);
    frame.orientationConfidences[SENSOR_INDEX.head] = 1;
    const use = ALL_RELIABLE.slice();
    use[SENSOR_INDEX.rightHand] = 0;
    const before = [frame.positions, frame.confidences, frame.orientations, frame.orientationConfidences, use].map((array) => Array.from(array));
    observe(frame, use);
    const after = [frame.positions, frame.confidences, frame.orientations, frame.orientationConfidences, use].map((array) => Array.from(array));
    expect(after).toEqual(before);
  });
});
