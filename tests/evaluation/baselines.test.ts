import { describe, expect, it } from 'vitest';
import { SENSOR_INDEX } from '../../src/skeleton/sensorJoints';
import { HoldBaseline } from '../../src/evaluation/holdBaseline';
import { NEUTRAL_POSE } from '../../src/evaluation/neutralPose';
import { RawBaseline } from '../../src/evaluation/rawBaseline';
import { RestBaseline } from '../../src/evaluation/restBaseline';
import { createSensorFrame } from '../../src/synthesis/sensorFrame';

const J = SENSOR_INDEX;

/** A frame with only the torso (at 0, 100, 2000 mm) and the left hand, at the given pcs. */
function frame(handPc: number, handX: number) {
  const f = createSensorFrame();
  f.positions.set([0, 100, 2000], J.torso * 3);
  f.confidences[J.torso] = 1;
  if (handPc >= 0) {
    f.positions.set([handX, 0, 2000], J.leftHand * 3);
    f.confidences[J.leftHand] = handPc;
  }
  return f;
}

describe('baselines', () => {
  it('must stand the neutral pose upright, hands beside the hips', () => {
    const hand = J.leftHand * 3;
    expect(NEUTRAL_POSE[hand + 1]).toBeLessThan(-0.2);
    expect(NEUTRAL_POSE[hand]).toBeGreaterThan(0.1);
    expect(NEUTRAL_POSE[J.torso * 3]).toBe(0);
  });

  it('raw must use a pc = 0 joint as it is and keep the last value of a null one', () => {
    const raw = new RawBaseline();
    raw.processFrame(frame(1, 300));
    raw.processFrame(frame(0, 999));
    expect(raw.predicted[J.leftHand * 3]).toBe(999);
    raw.processFrame(frame(-1, 0));
    expect(raw.predicted[J.leftHand * 3]).toBe(999);
  });

  it('hold must keep the last value seen with pc > 0', () => {
    const hold = new HoldBaseline();
    hold.processFrame(frame(1, 300));
    hold.processFrame(frame(0, 999));
    expect(hold.predicted[J.leftHand * 3]).toBe(300);
  });

  it('rest must put a missing joint on the neutral pose attached to the sensed torso', () => {
    const rest = new RestBaseline();
    rest.processFrame(frame(-1, 0));
    const x = rest.predicted[J.leftHand * 3];
    const y = rest.predicted[J.leftHand * 3 + 1];
    expect(x).toBeCloseTo(NEUTRAL_POSE[J.leftHand * 3] * 1000, 0);
    expect(y).toBeCloseTo(100 + NEUTRAL_POSE[J.leftHand * 3 + 1] * 1000, 0);
    rest.processFrame(frame(1, 300));
    expect(rest.predicted[J.leftHand * 3]).toBe(300);
  });
});
