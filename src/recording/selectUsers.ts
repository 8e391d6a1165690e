import { SENSOR_INDEX, SENSOR_JOINT_COUNT } from '../skeleton/sensorJoints';
import type { RecordedUser } from './recordingTypes';

/**
 * Distance of a user from the sensor, mm: the torso's z where it is tracked (pc > 0), else the
 * mean z of the tracked joints; Infinity for a user with none (calibrating, lost, or every
 * joint null), so such a user counts as the farthest.
 */
export function userDepth(user: RecordedUser): number {
  const torso = user.joints[SENSOR_INDEX.torso];
  if (user.state === 'tracked' && torso && torso[3] > 0) return torso[2];
  if (user.state !== 'tracked') return Number.POSITIVE_INFINITY;
  let sum = 0;
  let count = 0;
  for (let j = 0; j < SENSOR_JOINT_COUNT; j++) {
    const joint = user.joints[j];
    if (joint && joint[3] > 0) {
      sum += joint[2];
      count++;
    }
  }
  return count > 0 ? sum / count : Number.POSITIVE_INFINITY;
}

/**
 * The nearest `max` users of a frame, in the frame's own order (so a person keeps their place
 * in the list while others come and go). Returns `users` itself when it has no more than `max`.
 */
export function nearestUsers(users: readonly RecordedUser[], max: number): readonly RecordedUser[] {
  if (users.length <= max) return users;
  const kept = users
    .map((user, index) => ({ index, depth: userDepth(user) }))
    .sort((a, b) => a.depth - b.depth || a.index - b.index)
    .slice(0, max)
    .map((entry) => entry.index)
    .sort((a, b) => a - b);
  return kept.map((index) => users[index]);
}
