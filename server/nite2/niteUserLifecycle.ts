import type { RecordedJoint, RecordedUser, UserState } from '../../src/recording/recordingTypes';
import { NITE_SKELETON_STATE, NITE_USER_FLAG } from './niteConstants';
import type { NiteUserRecord } from './niteStructs';
import { DEFAULT_NITE_AXES, type NiteAxisOptions, niteJointsToSensor } from './niteToSensorSpace';

/** Recording state of a NiTE skeleton state: TRACKED, CALIBRATING, anything else is lost. */
export function niteSkeletonStateToUserState(skeletonState: number): UserState {
  if (skeletonState === NITE_SKELETON_STATE.TRACKED) return 'tracked';
  if (skeletonState === NITE_SKELETON_STATE.CALIBRATING) return 'calibrating';
  return 'lost';
}

/** What one NiTE frame means for the recording: the users to emit and whom to start tracking. */
export interface NiteUserUpdate {
  /** Users of the recorded frame, in NiTE's order; users that vanished come last. */
  users: RecordedUser[];
  /** Users that carry NiTE's NEW flag: call niteStartSkeletonTracking for each. */
  newUserIds: number[];
}

/**
 * Follows NiTE users from frame to frame and decides what the recording sees:
 * - a user whose skeleton is TRACKED or CALIBRATING is emitted with that state;
 * - a user that was emitted and is now LOST (flag), no longer tracked (NONE, calibration
 *   error) or missing from the frame is emitted once as "lost", with its last emitted
 *   positions and every confidence 0, then dropped until NiTE tracks it again;
 * - a user never emitted is not reported lost (the recording never saw it).
 */
export class NiteUserLifecycle {
  /** Last emitted joints of each user currently reported as tracked or calibrating. */
  private readonly reported = new Map<number, RecordedJoint[]>();
  /** Users NiTE announced as NEW and has not lost since: tracking was requested for them. */
  private readonly requested = new Set<number>();

  constructor(private readonly axes: NiteAxisOptions = DEFAULT_NITE_AXES) {}

  /** Users for which skeleton tracking was requested and that NiTE still sees. */
  get trackingRequestedIds(): number[] {
    return [...this.requested];
  }

  /** Processes one frame's users (decoded NiteUserData). Does not modify `frameUsers`. */
  update(frameUsers: readonly NiteUserRecord[]): NiteUserUpdate {
    const users: RecordedUser[] = [];
    const newUserIds: number[] = [];
    const seen = new Set<number>();
    for (const user of frameUsers) {
      seen.add(user.id);
      const lostFlag = (user.state & NITE_USER_FLAG.LOST) !== 0;
      if (lostFlag) this.requested.delete(user.id);
      else if ((user.state & NITE_USER_FLAG.NEW) !== 0) {
        newUserIds.push(user.id);
        this.requested.add(user.id);
      }
      const state = lostFlag ? 'lost' : niteSkeletonStateToUserState(user.skeleton.state);
      if (state === 'lost') {
        const lost = this.dropReported(user.id);
        if (lost !== null) users.push(lost);
        continue;
      }
      const joints = niteJointsToSensor(user.skeleton.joints, this.axes);
      this.reported.set(user.id, joints);
      users.push({ id: user.id, state, joints });
    }
    for (const id of [...this.reported.keys()]) {
      if (seen.has(id)) continue;
      this.requested.delete(id);
      const lost = this.dropReported(id);
      if (lost !== null) users.push(lost);
    }
    return { users, newUserIds };
  }

  /** The one "lost" entry of a reported user, or null if the user was not being reported. */
  private dropReported(id: number): RecordedUser | null {
    const last = this.reported.get(id);
    if (last === undefined) return null;
    this.reported.delete(id);
    const joints = last.map((joint): RecordedJoint => (joint === null ? null : [joint[0], joint[1], joint[2], 0, joint[4], joint[5], joint[6], joint[7], 0]));
    return { id, state: 'lost', joints };
  }
}
