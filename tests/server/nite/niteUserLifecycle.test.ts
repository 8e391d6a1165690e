import { describe, expect, it } from 'vitest';
import { NITE_SKELETON_STATE, NITE_USER_FLAG } from '../../../server/nite2/niteConstants';
import type { NiteUserRecord } from '../../../server/nite2/niteStructs';
import { NiteUserLifecycle, niteSkeletonStateToUserState } from '../../../server/nite2/niteUserLifecycle';

function user(id: number, flags: number, skeletonState: number, x = 100): NiteUserRecord {
  const joints = Array.from({ length: 15 }, (_, j) => ({
    jointType: j,
    position: { x: x + j, y: 0, z: 2000 },
    positionConfidence: 1,
    orientation: { x: 0, y: 0, z: 0, w: 1 },
    orientationConfidence: 1,
  }));
  return { id, state: flags, skeleton: { joints, state: skeletonState } };
}

const { VISIBLE, NEW, LOST } = NITE_USER_FLAG;
const { NONE, CALIBRATING, TRACKED } = NITE_SKELETON_STATE;

describe('niteSkeletonStateToUserState', () => {
  it('must map TRACKED, CALIBRATING and everything else', () => {
    expect(niteSkeletonStateToUserState(TRACKED)).toBe('tracked');
    expect(niteSkeletonStateToUserState(CALIBRATING)).toBe('calibrating');
    for (const state of [NONE, 3, 4, 5, 6, 7]) expect(niteSkeletonStateToUserState(state)).toBe('lost');
  });
});

describe('NiteUserLifecycle', () => {
  it('must ask to start tracking for NEW users and emit only calibrating or tracked users', () => {
    const lifecycle = new NiteUserLifecycle();
    const first = lifecycle.update([user(1, VISIBLE | NEW, NONE)]);
    expect(first).toEqual({ users: [], newUserIds: [1] });
    const second = lifecycle.update([user(1, VISIBLE, CALIBRATING)]);
    expect(second.newUserIds).toEqual([]);
    expect(second.users.map((u) => [u.id, u.state])).toEqual([[1, 'calibrating']]);
    expect(lifecycle.trackingRequestedIds).toEqual([1]);
  });

  it('must report a LOST user once as lost with its last positions and zero confidences, then drop it', () => {
    const lifecycle = new NiteUserLifecycle();
    lifecycle.update([user(1, VISIBLE | NEW, NONE)]);
    lifecycle.update([user(1, VISIBLE, TRACKED, 300)]);
    const lost = lifecycle.update([user(1, LOST, NONE, 999)]);
    expect(lost.users).toHaveLength(1);
    expect(lost.users[0]?.state).toBe('lost');
    expect(lost.users[0]?.joints[2]).toEqual([302, 0, 2000, 0, 0, 0, 0, 1, 0]);
    expect(lifecycle.update([]).users).toEqual([]);
    expect(lifecycle.trackingRequestedIds).toEqual([]);
  });

  it('must report a tracked user that vanishes or loses its skeleton as lost once', () => {
    const lifecycle = new NiteUserLifecycle();
    lifecycle.update([user(1, VISIBLE, TRACKED), user(2, VISIBLE, TRACKED)]);
    const next = lifecycle.update([user(2, VISIBLE, NONE)]);
    expect(next.users.map((u) => [u.id, u.state])).toEqual([
      [2, 'lost'],
      [1, 'lost'],
    ]);
    expect(lifecycle.update([user(2, VISIBLE, NONE)]).users).toEqual([]);
  });

  it('must not report a user it never emitted as lost', () => {
    const lifecycle = new NiteUserLifecycle();
    lifecycle.update([user(4, VISIBLE | NEW, NONE)]);
    expect(lifecycle.update([user(4, LOST, NONE)]).users).toEqual([]);
  });

  it('must not modify the decoded users', () => {
    const input = [user(1, VISIBLE, TRACKED)];
    const before = structuredClone(input);
    new NiteUserLifecycle({ mirror: true, swapSides: true }).update(input);
    expect(input).toEqual(before);
  });
});
