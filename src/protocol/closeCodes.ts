/**
 * WebSocket close codes the bridge uses (docs/protocol.md). 1000–1015 are the standard
 * codes of RFC 6455; 4000–4999 are this protocol's own. A close reason (≤ 123 bytes of
 * UTF-8) always says what happened in words.
 */
export const CLOSE_CODES = Object.freeze({
  /** The bridge shuts down (SIGINT/SIGTERM). Reconnect later. */
  GOING_AWAY: 1001,
  /** A message exceeded MAX_PAYLOAD_BYTES (sent by ws itself, without a reason text). */
  TOO_LARGE: 1009,
  /** The bridge accepts no more connections; retry with backoff. */
  TRY_AGAIN_LATER: 1013,
  /** The room name in the URL is not valid. */
  BAD_ROOM: 4000,
  /** Publishing refused: no token configured on the bridge, or a missing or wrong token. */
  TOKEN_REFUSED: 4001,
  /** Too many bad messages within the window. */
  TOO_MANY_BAD_MESSAGES: 4002,
  /** The hello asked for an unsupported protocol version. */
  BAD_VERSION: 4003,
  /** The room already has a publisher (the bridge's own source, or another client). */
  ROOM_BUSY: 4004,
});

export type CloseCode = (typeof CLOSE_CODES)[keyof typeof CLOSE_CODES];
