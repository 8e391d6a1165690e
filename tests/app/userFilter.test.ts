import { describe, expect, it } from 'vitest';
import type { UserMessage } from '../../src/app/messageArea';
import { CROWD_NOTICE_INTERVAL_MS, CrowdNotice, NEAREST_SWITCH_MM, UserSelection } from '../../src/app/userFilter';
import { parseAppOptions } from '../../src/app/urlOptions';
import type { RecordedUser } from '../../src/recording/recordingTypes';
import { nearestUsers, userDepth } from '../../src/recording/selectUsers';

/** A tracked user whose 15 joints stand at depth z (mm); the torso is joint 8. */
function user(id: number, z: number, state: RecordedUser['state'] = 'tracked'): RecordedUser {
  return { id, state, joints: Array.from({ length: 15 }, (_, j) => [j * 10, 1000, z + (j === 8 ? 0 : 50), 1, 0, 0, 0, 1, 1]) };
}

describe('userDepth and nearestUsers', () => {
  it('must take the torso depth, else the mean of the tracked joints, else Infinity', () => {
    expect(userDepth(user(1, 2000))).toBe(2000);
    const privacy = user(2, 2000);
    for (let j = 8; j < 15; j++) privacy.joints[j] = null;
    expect(userDepth(privacy)).toBe(2050);
    expect(userDepth(user(3, 2000, 'calibrating'))).toBe(Number.POSITIVE_INFINITY);
  });

  it('must keep the nearest in the frame order', () => {
    const users = [user(1, 3000), user(2, 1500), user(3, 4000), user(4, 2000)];
    expect(nearestUsers(users, 2).map((u) => u.id)).toEqual([2, 4]);
    expect(nearestUsers(users, 6)).toBe(users);
  });
});

describe('UserSelection', () => {
  it('must pass everyone up to six, leaving out the farthest', () => {
    const users = Array.from({ length: 8 }, (_, k) => user(k + 1, k === 0 ? 5000 : 2000 + k));
    const selected = new UserSelection({ kind: 'all' }).select(users);
    expect(selected.truncated).toBe(2);
    expect(selected.users.map((u) => u.id)).toEqual([2, 3, 4, 5, 6, 7]);
  });

  it('must follow one id, and nobody while that id is absent', () => {
    const selection = new UserSelection({ kind: 'id', id: 2 });
    expect(selection.select([user(1, 2000), user(2, 3000)]).users.map((u) => u.id)).toEqual([2]);
    expect(selection.select([user(1, 2000)]).users).toEqual([]);
  });

  it('must follow the nearest person and switch only when another is clearly nearer', () => {
    const selection = new UserSelection({ kind: 'nearest' });
    expect(selection.select([user(1, 2500), user(2, 2400)]).users.map((u) => u.id)).toEqual([2]);
    // Person 1 comes a little nearer than person 2: not enough to switch.
    expect(selection.select([user(1, 2400 - NEAREST_SWITCH_MM / 2), user(2, 2400)]).users.map((u) => u.id)).toEqual([2]);
    expect(selection.select([user(1, 2400 - NEAREST_SWITCH_MM - 10), user(2, 2400)]).users.map((u) => u.id)).toEqual([1]);
    // The followed person leaves: the nearest of the rest.
    expect(selection.select([user(2, 2400), user(3, 3000)]).users.map((u) => u.id)).toEqual([2]);
    expect(selection.select([user(3, 3000, 'calibrating')]).users.map((u) => u.id)).toEqual([3]);
    expect(selection.select([]).users).toEqual([]);
  });

  it('must read ?user= and warn about a bad value', () => {
    expect(parseAppOptions('').user).toEqual({ kind: 'all' });
    expect(parseAppOptions('?user=nearest').user).toEqual({ kind: 'nearest' });
    expect(parseAppOptions('?user=3').user).toEqual({ kind: 'id', id: 3 });
    const bad = parseAppOptions('?user=bob');
    expect(bad.user).toEqual({ kind: 'all' });
    expect(bad.warnings).toEqual([expect.stringContaining('user=bob')]);
    expect(parseAppOptions('?user=0').user).toEqual({ kind: 'all' });
  });
});

describe('CrowdNotice', () => {
  it('must say once, and again only after a while, that people were left out', () => {
    let now = 0;
    const shown: UserMessage[] = [];
    const notice = new CrowdNotice({ show: (m) => shown.push(m) }, () => now);
    notice.note(0);
    expect(shown).toHaveLength(0);
    notice.note(2);
    notice.note(2);
    expect(shown).toHaveLength(1);
    expect(shown[0].title).toContain('6 people nearest');
    expect(shown[0].detail).toContain('tracks 8 people');
    now = CROWD_NOTICE_INTERVAL_MS + 1;
    notice.note(1);
    expect(shown).toHaveLength(2);
  });
});
