import type { RecordedUser } from '../recording/recordingTypes';
import { nearestUsers, userDepth } from '../recording/selectUsers';
import { MAX_PEOPLE } from '../synthesis/PeopleSynthesis';
import type { UserMessage } from './messageArea';
import type { UserFilter } from './urlOptions';

/**
 * How much nearer (mm) another person must be before `?user=nearest` switches to them: two
 * people at about the same distance would otherwise make the avatar jump between them with
 * every bit of sensor noise.
 */
export const NEAREST_SWITCH_MM = 250;

/** What the filter kept of one frame. */
export interface FilteredUsers {
  readonly users: RecordedUser[];
  /** Users beyond MAX_PEOPLE that were left out (the farthest). */
  readonly truncated: number;
}

/**
 * Chooses the users of each frame that the page synthesizes and shows (`?user=`): everyone up to
 * MAX_PEOPLE (the nearest), one sensor user id, or the nearest person. The nearest is held
 * until someone else is NEAREST_SWITCH_MM nearer, or leaves.
 */
export class UserSelection {
  private readonly filter: UserFilter;
  private followed: number | null = null;

  constructor(filter: UserFilter) {
    this.filter = filter;
  }

  select(users: readonly RecordedUser[]): FilteredUsers {
    if (this.filter.kind === 'id') {
      const id = this.filter.id;
      return { users: users.filter((user) => user.id === id).slice(0, 1), truncated: 0 };
    }
    if (this.filter.kind === 'nearest') return { users: this.nearest(users), truncated: 0 };
    const kept = nearestUsers(users, MAX_PEOPLE);
    return { users: [...kept], truncated: users.length - kept.length };
  }

  private nearest(users: readonly RecordedUser[]): RecordedUser[] {
    let best: RecordedUser | null = null;
    let bestDepth = Number.POSITIVE_INFINITY;
    for (const user of users) {
      const depth = userDepth(user);
      if (depth < bestDepth) {
        best = user;
        bestDepth = depth;
      }
    }
    const current = this.followed === null ? undefined : users.find((user) => user.id === this.followed);
    // Nobody tracked (calibrating, lost): stay with the one followed, else take the first.
    if (best === null) {
      const kept = current ?? users[0];
      this.followed = kept?.id ?? null;
      return kept === undefined ? [] : [kept];
    }
    if (current !== undefined && best !== null && userDepth(current) - bestDepth < NEAREST_SWITCH_MM) return [current];
    this.followed = best.id;
    return [best];
  }
}

/** Shortest time between two repeats of the crowd notice, ms. */
export const CROWD_NOTICE_INTERVAL_MS = 30_000;

/**
 * Tells the person when the sensor tracks more people than the page shows (MAX_PEOPLE): once,
 * and again at most every CROWD_NOTICE_INTERVAL_MS while it lasts.
 */
export class CrowdNotice {
  private readonly report: { show(message: UserMessage): void };
  private readonly now: () => number;
  private lastShownAt = Number.NEGATIVE_INFINITY;

  constructor(report: { show(message: UserMessage): void }, now: () => number = () => performance.now()) {
    this.report = report;
    this.now = now;
  }

  /** The number of users the last frame left out. */
  note(truncated: number): void {
    if (truncated <= 0) return;
    const now = this.now();
    if (now - this.lastShownAt < CROWD_NOTICE_INTERVAL_MS) return;
    this.lastShownAt = now;
    this.report.show({
      kind: 'warning',
      key: 'crowd',
      title: `Showing the ${MAX_PEOPLE} people nearest the sensor`,
      detail: `The sensor tracks ${MAX_PEOPLE + truncated} people; the page shows at most ${MAX_PEOPLE}, and leaves out whoever stands farthest away. Use ?user=nearest or ?user=ID to show one person.`,
      timeoutMs: 10_000,
    });
  }
}
