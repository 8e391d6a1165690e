import { describe, expect, it } from 'vitest';
import { TRACKING_CANDIDATE, TRACKING_INFERRED, TRACKING_UNUSABLE, trackingCue } from '../../../src/synthesis/reliability/trackingCue';
import { createSensorFrame } from '../../../src/synthesis/sensorFrame';
import { DEFAULT_RELIABILITY_OPTIONS } from '../../../src/synthesis/reliability/reliabilityOptions';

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

  it('must take a webcam tracker\'s ordinary visibility as a candidate and its inferred joints (0.4 × visibility) as inferred, with the defaults', () => {
    const frame = createSensorFrame();
    // MediaPipe-style visibilities of a person in full view (ankles down to 0.65 now and then), then the same joints inferred.
    frame.confidences.set([0.998, 0.97, 0.93, 0.8, 0.65, 0.4 * 0.998, 0.4 * 0.93, 0.4 * 0.65]);
    const out = new Uint8Array(15);
    trackingCue(frame, DEFAULT_RELIABILITY_OPTIONS.candidateConfidence, out);
    expect(Array.from(out.subarray(0, 8))).toEqual([TRACKING_CANDIDATE, TRACKING_CANDIDATE, TRACKING_CANDIDATE, TRACKING_CANDIDATE, TRACKING_CANDIDATE, TRACKING_INFERRED, TRACKING_INFERRED, TRACKING_INFERRED]);
    // NiTE2's and Kinect's three states are unchanged: 0.5 inferred, 1 tracked.
    frame.confidences.set([0.5, 1]);
    trackingCue(frame, DEFAULT_RELIABILITY_OPTIONS.candidateConfidence, out);
    expect([out[0], out[1]]).toEqual([TRACKING_INFERRED, TRACKING_CANDIDATE]);
  });
});
