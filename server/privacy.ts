import type { RecordedFrame, RecordedJoint, RecordedUser } from '../src/recording/recordingTypes';
import { PRIVACY_KEEP } from '../src/skeleton/sensorJoints';

/**
 * The one place hidden joints are removed. In privacy mode only the joints of PRIVACY_JOINTS
 * (head, neck, shoulders, elbows, hands) leave the machine; the others become null, and
 * `truth` is dropped. The bridge applies this to a frame before it is sent, recorded or logged.
 */

/** Returns a new frame with every joint outside PRIVACY_JOINTS set to null and no `truth`. Does not modify `frame`. */
export function applyPrivacy(frame: RecordedFrame): RecordedFrame {
  return {
    t: frame.t,
    frame: frame.frame,
    users: frame.users.map(
      (user): RecordedUser => ({
        id: user.id,
        state: user.state,
        joints: user.joints.map((joint, index): RecordedJoint => (PRIVACY_KEEP[index] === 1 && joint !== null ? (joint.slice() as RecordedJoint) : null)),
      }),
    ),
  };
}

/** True when no user of `frame` carries a hidden joint or `truth` (what applyPrivacy guarantees). */
export function isPrivacySafe(frame: RecordedFrame): boolean {
  return frame.users.every((user) => user.truth === undefined && user.joints.every((joint, index) => joint === null || PRIVACY_KEEP[index] === 1));
}
