import { SENSOR_JOINT_COUNT } from '../../skeleton/sensorJoints';
import type { SensorFrame } from '../sensorFrame';

/** Tracking states of a joint (cue a). */
export const TRACKING_UNUSABLE = 0;
export const TRACKING_INFERRED = 1;
export const TRACKING_CANDIDATE = 2;

/**
 * Cue (a), the sensor's own tracking state: a null joint or pc = 0 ("not tracked") is unusable;
 * a joint the tracker only infers (NiTE2 reports pc = 0.5 for joints it cannot see) is present
 * but unreliable; a joint at full confidence is only a candidate, because NiTE2 reports pc = 1
 * for many wrong joints and the other cues must still pass it.
 *
 * Writes out[15]: TRACKING_UNUSABLE, TRACKING_INFERRED or TRACKING_CANDIDATE. Pure, allocates nothing.
 *
 * @param candidateConfidence pc at or above which a present joint is a candidate.
 */
export function trackingCue(frame: SensorFrame, candidateConfidence: number, out: Uint8Array): void {
  for (let j = 0; j < SENSOR_JOINT_COUNT; j++) {
    const pc = frame.confidences[j];
    // A NaN position is as unusable as a missing one (a broken source, never a real joint).
    const finite = Number.isFinite(frame.positions[j * 3]) && Number.isFinite(frame.positions[j * 3 + 1]) && Number.isFinite(frame.positions[j * 3 + 2]);
    if (!(pc > 0) || !finite) out[j] = TRACKING_UNUSABLE;
    else if (pc < candidateConfidence) out[j] = TRACKING_INFERRED;
    else out[j] = TRACKING_CANDIDATE;
  }
}
