/**
 * Limits and names shared by the bridge and its clients (docs/protocol.md).
 */

/** Current protocol version; a hello with another version is closed with BAD_VERSION (4003). */
export const PROTOCOL_VERSION = 1;

/** Largest accepted message, bytes. A 2-user frame is ~3 KiB, so this leaves ample room. */
export const MAX_PAYLOAD_BYTES = 64 * 1024;

/** Path of the WebSocket endpoint. */
export const SOCKET_PATH = '/ws';

/** Room used when the URL names none; the bridge's own source publishes here. */
export const DEFAULT_ROOM = 'default';

/** Room names: 1–64 characters of A–Z, a–z, 0–9, '_' and '-'. */
export const ROOM_NAME_PATTERN = /^[A-Za-z0-9_-]{1,64}$/;

/** Longest publish token accepted in a hello, characters. */
export const MAX_TOKEN_LENGTH = 256;

/** Longest `source` text accepted in a publisher's hello, characters. */
export const MAX_SOURCE_TEXT_LENGTH = 256;

/** True when `name` is a valid room name. */
export function isValidRoomName(name: string): boolean {
  return ROOM_NAME_PATTERN.test(name);
}

/** The path and query a client connects to for `room`, e.g. `/ws?room=studio`. */
export function socketPathForRoom(room: string = DEFAULT_ROOM): string {
  return room === DEFAULT_ROOM ? SOCKET_PATH : `${SOCKET_PATH}?room=${encodeURIComponent(room)}`;
}
