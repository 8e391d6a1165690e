import { describe, expect, it } from 'vitest';
import { CLOSE_CODES } from '../../src/protocol/closeCodes';
import { isValidRoomName, socketPathForRoom } from '../../src/protocol/protocolLimits';

describe('protocolLimits', () => {
  it('must accept room names of 1-64 characters of [A-Za-z0-9_-] only', () => {
    for (const good of ['default', 'a', 'Studio_2-b', 'x'.repeat(64)]) expect(isValidRoomName(good)).toBe(true);
    for (const bad of ['', 'x'.repeat(65), 'a b', 'ä', '../x', 'a/b', 'a.b', 'room\n']) expect(isValidRoomName(bad)).toBe(false);
  });

  it('must build socket paths', () => {
    expect(socketPathForRoom()).toBe('/ws');
    expect(socketPathForRoom('studio')).toBe('/ws?room=studio');
  });

  it('must keep close codes stable', () => {
    expect(CLOSE_CODES).toEqual({ GOING_AWAY: 1001, TOO_LARGE: 1009, TRY_AGAIN_LATER: 1013, BAD_ROOM: 4000, TOKEN_REFUSED: 4001, TOO_MANY_BAD_MESSAGES: 4002, BAD_VERSION: 4003, ROOM_BUSY: 4004 });
  });
});
