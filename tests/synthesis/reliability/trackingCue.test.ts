import { describe, expect, it } from 'vitest';
import { TRACKING_CANDIDATE, TRACKING_INFERRED, TRACKING_UNUSABLE, trackingCue } from '../../../src/synthesis/reliability/trackingCue';
import { createSensorFrame } from '../../../src/synthesis/sensorFrame';

describe('trackingCue', () => {
  it('must make null and pc 0 unusable, pc 0.5 inferred and pc 1 a candidate', () => {
    const frame = createSensorFrame();
    frame.confidences.set([-1, 0, 0.5, 1, 0.75]);
    frame.positions[4 * 3] = Number.NaN;
    frame.confidences[4] = 1;
    const out = new Uint8Array(15);
    trackingCue(frame, 0.75, out);
    expect(Array.from(out.subarray(0, 5))).toEqual([TRACKING_UNUSABLE, TRACKING_UNUSABLE, TRACKING_INFERRED, TRACKING_CANDIDATE, TRACKING_UNUSABLE]);
  });
});
