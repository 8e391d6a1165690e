import { describe, expect, it } from 'vitest';
import { SENSOR_INDEX } from '../../../src/skeleton/sensorJoints';
import { interferenceCue, mergedArmCue, pointSegmentDistance } from '../../../src/synthesis/reliability/interferenceCue';

const J = SENSOR_INDEX;

/** A body 2 m from the sensor: torso at the origin, neck 24 cm up, hips 9 cm to the sides and 30 cm down. */
function body(): Float32Array {
  const p = new Float32Array(45);
  p.set([0, 0.24, 0], J.neck * 3);
  p.set([0, 0, 0], J.torso * 3);
  p.set([0.09, -0.3, 0], J.leftHip * 3);
  p.set([-0.09, -0.3, 0], J.rightHip * 3);
  p.set([0.2, 0, 0], J.leftElbow * 3);
  p.set([-0.2, 0, 0], J.rightElbow * 3);
  p.set([0.3, -0.1, 0.2], J.leftHand * 3);
  p.set([-0.3, -0.1, 0.2], J.rightHand * 3);
  return p;
}

describe('interferenceCue', () => {
  it('must measure the distance from a point to a segment', () => {
    expect(pointSegmentDistance([0, 1, 0], 0, [-1, 0, 0], 0, [1, 0, 0], 0)).toBeCloseTo(1, 6);
    expect(pointSegmentDistance([3, 0, 0], 0, [-1, 0, 0], 0, [1, 0, 0], 0)).toBeCloseTo(2, 6);
  });

  it('must flag a hand on the outside of the hip and an elbow inside the torso, at any confidence', () => {
    const positions = body();
    positions.set([0.14, -0.3, 0.03], J.leftHand * 3);
    positions.set([-0.09, 0.05, 0], J.rightElbow * 3);
    const score = new Float32Array(15);
    interferenceCue(positions, new Uint8Array(15).fill(1), 1, { torsoRadius: 0.12, hipRadius: 0.08, limbRadius: 0 }, score);
    expect(score[J.leftHand]).toBeGreaterThan(1);
    expect(score[J.rightElbow]).toBeGreaterThan(1);
    expect(score[J.leftElbow]).toBeLessThan(1);
    expect(score[J.rightHand]).toBeLessThan(1);
  });

  it('must measure the hips as a pelvis of the person\'s size, whatever width the tracker puts its hip joints at', () => {
    const settings = { torsoRadius: 0.12, hipRadius: 0.08, limbRadius: 0 };
    const candidate = new Uint8Array(15).fill(1);
    const score = new Float32Array(15);
    // Kinect v1's hip joints 25 % outside the joint centres: 11 cm to each side instead of 9.
    const wide = body();
    wide.set([0.1125, -0.3, 0], J.leftHip * 3);
    wide.set([-0.1125, -0.3, 0], J.rightHip * 3);
    // A hand hanging beside the hip, 19 cm out: outside a canonical pelvis (9 cm + 8 cm), inside a capsule between the wide joints.
    wide.set([0.19, -0.3, 0], J.leftHand * 3);
    interferenceCue(wide, candidate, 1, settings, score);
    expect(score[J.leftHand]).toBeLessThan(1);
    // On the hip itself it is still inside.
    wide.set([0.12, -0.3, 0.03], J.leftHand * 3);
    interferenceCue(wide, candidate, 1, settings, score);
    expect(score[J.leftHand]).toBeGreaterThan(1);
  });

  it('must pull in the elbow of a merged hand whose forearm still fits, not of one whose forearm broke', () => {
    const score = new Float32Array(15);
    score[J.leftHand] = 1.4;
    score[J.rightHand] = 1.4;
    mergedArmCue(score, new Uint8Array(15).fill(1), new Uint8Array(15), 0.1, 3);
    expect(score[J.leftElbow]).toBeCloseTo(1.4, 6);
    expect(score[J.rightElbow]).toBe(0);
  });
});
