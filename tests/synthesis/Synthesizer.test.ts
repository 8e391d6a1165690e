import { describe, expect, it } from 'vitest';
import { BONE_COUNT, BONE_INDEX, REST_OFFSETS } from '../../src/skeleton/canonicalSkeleton';
import { PRIVACY_KEEP, SENSOR_INDEX, SENSOR_JOINT_COUNT } from '../../src/skeleton/sensorJoints';
import { Synthesizer } from '../../src/synthesis/Synthesizer';
import { forwardKinematics, sensorJointPositions } from '../../src/skeleton/forwardKinematics';
import { toCanonical, createCanonicalObservation } from '../../src/synthesis/toCanonical';
import { SOURCE_NEVER_SENSED, SOURCE_REPLACED, SOURCE_SENSOR } from '../../src/synthesis/boneSource';
import { restClip, sinusoidalClip } from '../motion/canonicalClips';
import { axisAngle } from '../math/quaternionHelpers';
import { ALL_RELIABLE, CANONICAL_PROPORTIONS, databaseFrom, sensorFrameOfPose, sensorJointsOfPose, smallDatabase, restPose } from './synthesisTestKit';
import type { SensorFrame } from '../../src/synthesis/sensorFrame';

const proportions = CANONICAL_PROPORTIONS;
const ALL = ALL_RELIABLE;

/** Runs one frame through toCanonical (with `reliable`) and the synthesizer. */
function run(synthesizer: Synthesizer, frame: SensorFrame, reliable: Uint8Array) {
  const observation = createCanonicalObservation();
  toCanonical(frame, reliable, observation);
  synthesizer.step(observation, reliable, proportions, 1 / 30);
  return observation;
}

function angleBetween(a: Float32Array, b: Float32Array, bone: number): number {
  const o = bone * 4;
  const dot = Math.abs(a[o] * b[o] + a[o + 1] * b[o + 1] + a[o + 2] * b[o + 2] + a[o + 3] * b[o + 3]);
  return 2 * Math.acos(Math.min(1, dot));
}

describe('Synthesizer', () => {
  const database = smallDatabase();

  it('must choose a segment when the set of reliable bones changes, and not otherwise mid-segment', () => {
    const synthesizer = new Synthesizer(database);
    const frame = sensorFrameOfPose(restPose(), [0, 1, -2.5]);
    run(synthesizer, frame, ALL);
    const afterFirst = synthesizer.selections;
    const segment = synthesizer.segment;
    const stop = database.segmentRanges[segment * 3 + 1];
    // The first choice leaves frames of its segment to play: the next step is mid-segment.
    expect(synthesizer.frame).toBeLessThan(stop);
    run(synthesizer, frame, ALL);
    expect(synthesizer.selections).toBe(afterFirst);
    expect(synthesizer.segment).toBe(segment);
    const withoutLeftArm = ALL.slice();
    withoutLeftArm[SENSOR_INDEX.leftElbow] = 0;
    withoutLeftArm[SENSOR_INDEX.leftHand] = 0;
    const before = synthesizer.selections;
    run(synthesizer, frame, withoutLeftArm);
    expect(synthesizer.selections).toBe(before + 1);
  });

  it('must play the current segment forward and choose again after its last frame', () => {
    const synthesizer = new Synthesizer(database);
    const frame = sensorFrameOfPose(restPose(), [0, 1, -2.5]);
    const played: { segment: number; frame: number; selections: number }[] = [];
    for (let i = 0; i < 80; i++) {
      run(synthesizer, frame, ALL);
      played.push({ segment: synthesizer.segment, frame: synthesizer.frame - 1, selections: synthesizer.selections });
    }
    let reselections = 0;
    for (let i = 1; i < played.length; i++) {
      const previous = played[i - 1];
      const stop = database.segmentRanges[previous.segment * 3 + 1];
      if (played[i].selections > previous.selections) {
        reselections++;
        // Only after the previous frame used the segment's last frame.
        expect(previous.frame).toBe(stop - 1);
      } else {
        expect(played[i].segment).toBe(previous.segment);
        expect(played[i].frame).toBe(previous.frame + 1);
      }
    }
    expect(reselections).toBeGreaterThan(0);
  });

  it('must take reliable bones from the sensor and mark the others replaced or never sensed', () => {
    const synthesizer = new Synthesizer(database);
    const pose = restPose();
    pose.set(axisAngle([0, 0, 1], -1.0), BONE_INDEX.leftUpperArm * 4);
    const frame = sensorFrameOfPose(pose, [0, 1, -2.5]);
    const reliable = ALL.slice();
    reliable[SENSOR_INDEX.rightKnee] = 0;
    const observation = run(synthesizer, frame, reliable);
    // The left upper arm's world rotation is the sensed one.
    const world = new Float32Array(BONE_COUNT * 4);
    for (let b = 0; b < BONE_COUNT; b++) world.set(synthesizer.rotations.subarray(b * 4, b * 4 + 4), b * 4);
    expect(synthesizer.boneSource[BONE_INDEX.leftUpperArm]).toBe(SOURCE_SENSOR);
    expect(synthesizer.boneSource[BONE_INDEX.rightUpperLeg]).toBe(SOURCE_REPLACED);
    expect(synthesizer.boneSource[BONE_INDEX.rightLowerLeg]).toBe(SOURCE_REPLACED);
    expect(synthesizer.boneSource[BONE_INDEX.leftToes]).toBe(SOURCE_NEVER_SENSED);
    expect(synthesizer.boneSource[BONE_INDEX.leftFoot]).toBe(SOURCE_NEVER_SENSED);
    expect(synthesizer.boneSource[BONE_INDEX.leftShoulder]).toBe(SOURCE_SENSOR);
    expect(observation.boneSensed[BONE_INDEX.leftUpperArm]).toBe(1);
    // The left elbow and wrist sit where the sensed pose puts them (FK of the output with the same proportions).
    const truth = new Float32Array(BONE_COUNT * 3);
    forwardKinematics(pose, [0, 1, -2.5], REST_OFFSETS, truth, new Float32Array(BONE_COUNT * 4));
    for (const bone of [BONE_INDEX.leftLowerArm, BONE_INDEX.leftHand]) {
      const p = synthesizer.positions;
      expect(Math.hypot(p[bone * 3] - truth[bone * 3], p[bone * 3 + 1] - truth[bone * 3 + 1], p[bone * 3 + 2] - truth[bone * 3 + 2])).toBeLessThan(0.015);
    }
  });

  it('must leave no step in rotation or angular velocity when a bone switches from sensor to segment', () => {
    const synthesizer = new Synthesizer(database, { halfLife: 0.15 });
    const pose = restPose();
    pose.set(axisAngle([0, 0, 1], 1.2), BONE_INDEX.leftUpperArm * 4); // left arm raised high: far from any segment
    const frame = sensorFrameOfPose(pose, [0, 1, -2.5]);
    const withoutLeftArm = ALL.slice();
    withoutLeftArm[SENSOR_INDEX.leftElbow] = 0;
    withoutLeftArm[SENSOR_INDEX.leftHand] = 0;
    const outputs: Float32Array[] = [];
    for (let i = 0; i < 10; i++) {
      run(synthesizer, frame, ALL);
      outputs.push(synthesizer.rotations.slice());
    }
    for (let i = 0; i < 45; i++) {
      run(synthesizer, frame, withoutLeftArm);
      outputs.push(synthesizer.rotations.slice());
    }
    const bone = BONE_INDEX.leftUpperArm;
    const settled = angleBetween(outputs[9], outputs[outputs.length - 1], bone);
    expect(settled).toBeGreaterThan(0.3); // the segment's arm really differs from the sensed one
    // Before the switch the arm was still: at the switch it must not move at all, and then
    // speed up gradually (no velocity step), staying far below the jump a hard switch makes.
    expect(angleBetween(outputs[9], outputs[10], bone)).toBeLessThan(2e-3); // float32 noise only
    const steps = [];
    for (let i = 10; i < 20; i++) steps.push(angleBetween(outputs[i], outputs[i + 1], bone));
    expect(steps[0]).toBeLessThan(settled * 0.15);
    for (let i = 1; i < steps.length; i++) expect(Math.abs(steps[i] - steps[i - 1])).toBeLessThan(settled * 0.12);
  });

  it('must not spin a bent arm about itself when only its hand stops being reliable', () => {
    // The hand's bend plane sets the upper arm's twist; without the hand only the arm's direction
    // is known, and the forearm (now from the segment) must not swing round with a new twist.
    const synthesizer = new Synthesizer(database, { halfLife: 0.15 });
    const pose = restPose();
    pose.set(axisAngle([0, 0, 1], -0.6), BONE_INDEX.leftUpperArm * 4);
    pose.set(axisAngle([0, 1, 0], 1.5), BONE_INDEX.leftLowerArm * 4); // elbow bent 86°, forearm forward
    const frame = sensorFrameOfPose(pose, [0, 1, -2.5]);
    const withoutLeftHand = ALL.slice();
    withoutLeftHand[SENSOR_INDEX.leftHand] = 0;
    const hands: number[][] = [];
    const upperArm: Float32Array[] = [];
    for (let i = 0; i < 40; i++) {
      const observation = run(synthesizer, frame, i < 10 ? ALL : withoutLeftHand);
      if (i === 10) expect(observation.boneDirectionOnly[BONE_INDEX.leftUpperArm]).toBe(1);
      hands.push(Array.from(synthesizer.positions.subarray(BONE_INDEX.leftHand * 3, BONE_INDEX.leftHand * 3 + 3)));
      upperArm.push(synthesizer.rotations.slice());
    }
    const step = (i: number) => Math.hypot(hands[i][0] - hands[i - 1][0], hands[i][1] - hands[i - 1][1], hands[i][2] - hands[i - 1][2]);
    expect(step(10)).toBeLessThan(0.002); // metres: the still arm does not move at the switch
    // Then the forearm blends toward the segment's without a jump in speed.
    const settled = Math.hypot(hands[39][0] - hands[9][0], hands[39][1] - hands[9][1], hands[39][2] - hands[9][2]);
    for (let i = 11; i < 40; i++) {
      expect(step(i)).toBeLessThan(settled * 0.25);
      expect(Math.abs(step(i) - step(i - 1))).toBeLessThan(settled * 0.12);
    }
    expect(angleBetween(upperArm[9], upperArm[10], BONE_INDEX.leftUpperArm)).toBeLessThan(2e-3);
    // The elbow stays where the sensor put it.
    const elbow = synthesizer.positions.subarray(BONE_INDEX.leftLowerArm * 3, BONE_INDEX.leftLowerArm * 3 + 3);
    const sensedElbow = frame.positions.subarray(SENSOR_INDEX.leftElbow * 3, SENSOR_INDEX.leftElbow * 3 + 3);
    expect(Math.hypot(elbow[0] * 1000 - sensedElbow[0], elbow[1] * 1000 - sensedElbow[1], -elbow[2] * 1000 - sensedElbow[2])).toBeLessThan(15);
  });

  it('must never read hidden joints in privacy mode', () => {
    const pose = restPose();
    const results: Float32Array[] = [];
    for (const garbage of [0, 1e9, Number.NaN]) {
      const synthesizer = new Synthesizer(database, { privacy: true });
      const frame = sensorFrameOfPose(pose, [0, 1, -2.5], 0, PRIVACY_KEEP);
      for (let j = 0; j < SENSOR_JOINT_COUNT; j++) {
        if (PRIVACY_KEEP[j]) continue;
        frame.positions.fill(garbage, j * 3, j * 3 + 3);
        frame.orientations.fill(garbage, j * 4, j * 4 + 4);
      }
      for (let i = 0; i < 20; i++) run(synthesizer, frame, PRIVACY_KEEP);
      results.push(Float32Array.from([...synthesizer.rotations, ...synthesizer.rootPosition]));
    }
    expect(results[1]).toEqual(results[0]);
    expect(results[2]).toEqual(results[0]);
    expect(results[0].every(Number.isFinite)).toBe(true);
  });

  it('must keep the feet planted while a standing body is moved under the sensed head (privacy mode)', () => {
    const standing = databaseFrom([restClip('stand', 120, [0, 1, 0]), sinusoidalClip('swing', 100, 1)]);
    const synthesizer = new Synthesizer(standing, { privacy: true });
    const ankles: number[][] = [];
    let hipsTravel = 0;
    for (let i = 0; i < 60; i++) {
      // The person sways 8 cm sideways and back over two seconds.
      const x = 0.08 * Math.sin((Math.PI * i) / 60);
      run(synthesizer, sensorFrameOfPose(restPose(), [x, 1, -2.5], 0, PRIVACY_KEEP), PRIVACY_KEEP);
      const p = synthesizer.positions;
      ankles.push([p[BONE_INDEX.leftFoot * 3], p[BONE_INDEX.leftFoot * 3 + 2], p[BONE_INDEX.rightFoot * 3], p[BONE_INDEX.rightFoot * 3 + 2]]);
      hipsTravel = Math.max(hipsTravel, Math.abs(p[BONE_INDEX.hips * 3] - ankles[0][0] / 2 - ankles[0][2] / 2));
    }
    // The hips follow the neck, the planted ankles stay (within 1 cm) where they were planted.
    expect(Math.abs(synthesizer.rootPosition[0])).toBeLessThan(0.09);
    const settledFrom = 10;
    for (let i = settledFrom; i < ankles.length; i++) {
      for (let c = 0; c < 4; c++) expect(Math.abs(ankles[i][c] - ankles[settledFrom][c])).toBeLessThan(0.01);
    }
    // And the body did move: the hips swayed sideways over the planted feet (the neck went 8 cm).
    expect(hipsTravel).toBeGreaterThan(0.04);
  });

  it('must hang the body by the shoulders, not by a tracker neck that sits higher up the neck (privacy mode)', () => {
    // The same standing person twice; the second tracker reports its neck 5 cm higher (as Azure
    // does). The body must stand at the same height: the neck's site is measured against the
    // shoulders, which every tracker puts at the shoulder joints.
    const hipsHeights: number[] = [];
    for (const neckRaise of [0, 0.05]) {
      const synthesizer = new Synthesizer(databaseFrom([restClip('stand', 120, [0, 1, 0])]), { privacy: true });
      for (let i = 0; i < 60; i++) {
        const frame = sensorFrameOfPose(restPose(), [0, 1, -2.5], 0, PRIVACY_KEEP);
        frame.positions[SENSOR_INDEX.neck * 3 + 1] += neckRaise * 1000;
        run(synthesizer, frame, PRIVACY_KEEP);
      }
      hipsHeights.push(synthesizer.rootPosition[1]);
    }
    expect(Math.abs(hipsHeights[1] - hipsHeights[0])).toBeLessThan(0.005);
  });

  it('must put the sensed shoulders, elbows and hands where they were sensed (privacy mode)', () => {
    // The person's estimated clavicles start wider and lower on the chest than the sensor's
    // (proportions are estimates): each sensed bone must be aimed from where the output draws
    // it, as in full mode, or the whole arm is off by the clavicle's error (about 6 cm here).
    const offsets = REST_OFFSETS.slice();
    offsets.set([0.06, 0.06, 0], BONE_INDEX.leftShoulder * 3);
    offsets.set([-0.06, 0.06, 0], BONE_INDEX.rightShoulder * 3);
    const person = { offsets, scale: 1 };
    const synthesizer = new Synthesizer(databaseFrom([restClip('stand', 120, [0, 1, 0])]), { privacy: true });
    const observation = createCanonicalObservation();
    for (let i = 0; i < 60; i++) {
      toCanonical(sensorFrameOfPose(restPose(), [0, 1, -2.5], 0, PRIVACY_KEEP), PRIVACY_KEEP, observation);
      synthesizer.step(observation, PRIVACY_KEEP, person, 1 / 30);
    }
    const sensed = sensorJointsOfPose(restPose(), [0, 1, -2.5]);
    const positions = new Float32Array(BONE_COUNT * 3);
    const world = new Float32Array(BONE_COUNT * 4);
    const output = new Float32Array(SENSOR_JOINT_COUNT * 3);
    forwardKinematics(synthesizer.rotations, synthesizer.rootPosition, offsets, positions, world);
    sensorJointPositions(positions, world, output);
    for (const joint of ['leftShoulder', 'rightShoulder', 'leftElbow', 'rightElbow', 'leftHand', 'rightHand'] as const) {
      const j = SENSOR_INDEX[joint] * 3;
      expect(Math.hypot(output[j] - sensed[j], output[j + 1] - sensed[j + 1], output[j + 2] - sensed[j + 2]), joint).toBeLessThan(0.03);
    }
  });

  it('must not lean a standing body about its planted feet while the sensed upright person walks on (privacy mode)', () => {
    // Every segment stands still with both feet planted; the sensed (upright) head and shoulders
    // walk 0.6 m/s forward. The hips follow the neck, so a lock that is never let go tilts the
    // legs further and further: the whole body leans about its ankles as if falling.
    const standing = databaseFrom([restClip('stand', 120, [0, 1, 0])]);
    const synthesizer = new Synthesizer(standing, { privacy: true });
    const legTilts: number[] = [];
    const trunkTilts: number[] = [];
    for (let i = 0; i < 90; i++) {
      run(synthesizer, sensorFrameOfPose(restPose(), [0, 1, -3 + (0.6 * i) / 30], 0, PRIVACY_KEEP), PRIVACY_KEEP);
      const p = synthesizer.positions;
      const at = (bone: number) => [p[bone * 3], p[bone * 3 + 1], p[bone * 3 + 2]];
      const hips = at(BONE_INDEX.hips);
      const ankles = at(BONE_INDEX.leftFoot).map((v, c) => (v + at(BONE_INDEX.rightFoot)[c]) / 2);
      legTilts.push(tiltFromVertical(ankles, hips));
      trunkTilts.push(tiltFromVertical(hips, at(BONE_INDEX.head)));
    }
    for (const tilt of trunkTilts) expect(tilt).toBeLessThan(5);
    // A lock holds a foot until the segment's own leg is UNLOCK_RADIUS (0.25 m) from it, about
    // 17° on a 0.84 m leg; then the foot slides back under the body for good. (Measured against
    // the output's own leg, which the lock drags along, the legs tilted to 23° first.)
    for (const tilt of legTilts) expect(tilt).toBeLessThan(18);
    for (const tilt of legTilts.slice(60)) expect(tilt).toBeLessThan(5);
  });

  it('must keep a filled arm near its last reliable pose instead of raising it overhead with the segment', () => {
    // The only segment holds the left arm up overhead; the sensor sees it lowered, the hand in
    // front of the chest, then loses the elbow and hand (the sensed hand stays at the chest).
    const overhead = restClip('arm up', 120, [0, 1, 0]);
    for (let f = 0; f < overhead.frames; f++) overhead.rotations.set(axisAngle([0, 0, 1], 1.4), (f * BONE_COUNT + BONE_INDEX.leftUpperArm) * 4);
    const synthesizer = new Synthesizer(databaseFrom([overhead]));
    const pose = restPose();
    pose.set(axisAngle([0, 0, 1], -1.2), BONE_INDEX.leftUpperArm * 4);
    pose.set(axisAngle([0, 1, 0], 1.5), BONE_INDEX.leftLowerArm * 4);
    const frame = sensorFrameOfPose(pose, [0, 1, -2.5]);
    const withoutLeftArm = ALL.slice();
    withoutLeftArm[SENSOR_INDEX.leftElbow] = 0;
    withoutLeftArm[SENSOR_INDEX.leftHand] = 0;
    const hand = () => Array.from(synthesizer.positions.subarray(BONE_INDEX.leftHand * 3, BONE_INDEX.leftHand * 3 + 3));
    for (let i = 0; i < 30; i++) run(synthesizer, frame, ALL);
    const lastReliable = hand();
    const neckY = synthesizer.positions[BONE_INDEX.neck * 3 + 1];
    expect(lastReliable[1]).toBeLessThan(neckY); // the reliable hand is at chest height
    const filled: number[][] = [];
    for (let i = 0; i < 45; i++) {
      run(synthesizer, frame, withoutLeftArm);
      filled.push(hand());
    }
    const headY = synthesizer.positions[BONE_INDEX.head * 3 + 1];
    const distance = (a: number[], b: number[]) => Math.hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]);
    // For 0.3 s the hand stays below the head, and for 0.2 s within 0.3 m of where it was last
    // seen (the segment's arm alone, inertialized, is overhead and 0.54 m away by then).
    for (const position of filled.slice(0, 9)) expect(position[1]).toBeLessThan(headY);
    for (const position of filled.slice(0, 6)) expect(distance(position, lastReliable)).toBeLessThan(0.3);
    // Then it goes over to the segment's arm as the pull of the last reliable pose fades, without a jump.
    expect(filled[44][1]).toBeGreaterThan(headY);
    const step = (i: number) => distance(filled[i], filled[i - 1]);
    for (let i = 1; i < filled.length; i++) expect(step(i)).toBeLessThan(0.08);
    for (let i = 2; i < filled.length; i++) expect(Math.abs(step(i) - step(i - 1))).toBeLessThan(0.02);
  });
});

/** Angle of the line from `from` to `to` from the vertical, degrees. */
function tiltFromVertical(from: number[], to: number[]): number {
  const d = [to[0] - from[0], to[1] - from[1], to[2] - from[2]];
  return (Math.acos(d[1] / Math.hypot(d[0], d[1], d[2])) * 180) / Math.PI;
}
