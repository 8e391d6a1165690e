/**
 * Stable error codes of the wire protocol (docs/protocol.md). They travel in
 * `{type:'error', code, message}`; clients branch on `code`, never on the message.
 */
export const PROTOCOL_ERROR_CODES = [
  /** Not valid JSON (or not valid UTF-8 text). */
  'BAD_JSON',
  /** Valid JSON but not a known message, a missing/ill-typed field, or a binary message. */
  'BAD_MESSAGE',
  /** A frame inside a message that is not a valid skeleton-recording v1 frame. */
  'BAD_FRAME',
  /** The sender's role may not send this (a viewer sending `frame` or `config`). */
  'NOT_ALLOWED',
  /** The message is larger than MAX_PAYLOAD_BYTES. */
  'TOO_LARGE',
  /** More messages per second than MESSAGE_RATE_PER_SECOND. */
  'RATE_LIMITED',
  /** The hello's protocol version is not PROTOCOL_VERSION. */
  'BAD_VERSION',
  /** Publishing needs a token and none, or a wrong one, was given (or none is configured). */
  'TOKEN_REFUSED',
  /** The room name in the URL is not 1–64 characters of [A-Za-z0-9_-]. */
  'BAD_ROOM',
  /** The room already has a publisher. */
  'ROOM_BUSY',
  /** The bridge has as many connections as it accepts. */
  'SERVER_FULL',
  /** Too many bad messages in a short time; the connection is closed. */
  'TOO_MANY_BAD_MESSAGES',
] as const;

export type ProtocolErrorCode = (typeof PROTOCOL_ERROR_CODES)[number];

/** A decoding or protocol failure as a value (decoders return it, they never throw). */
export interface ProtocolError {
  code: ProtocolErrorCode;
  message: string;
}

/** Result of decoding one message. */
export type DecodeResult<T> = { ok: true; message: T } | { ok: false; error: ProtocolError };

/** Type guard for a received error code. */
export function isProtocolErrorCode(value: unknown): value is ProtocolErrorCode {
  return typeof value === 'string' && (PROTOCOL_ERROR_CODES as readonly string[]).includes(value);
}
