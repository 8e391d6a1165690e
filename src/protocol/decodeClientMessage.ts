import { RecordingError } from '../recording/RecordingError';
import { validateFrame } from '../recording/validateRecording';
import type { ClientMessage } from './messages';
import type { DecodeResult, ProtocolErrorCode } from './protocolErrors';
import { MAX_PAYLOAD_BYTES, MAX_SOURCE_TEXT_LENGTH, MAX_TOKEN_LENGTH, PROTOCOL_VERSION } from './protocolLimits';

/**
 * Decoding of client → bridge messages. Never throws: every failure comes back as
 * `{ok:false, error:{code, message}}`. Unknown extra keys in a message are ignored; the frame
 * is rebuilt from its validated fields only.
 */

function failure(code: ProtocolErrorCode, message: string): DecodeResult<never> {
  return { ok: false, error: { code, message } };
}

/** Parses JSON text into a plain object with a string `type`, or a failure. */
export function parseMessageObject(text: string): DecodeResult<Record<string, unknown> & { type: string }> {
  // String length counts UTF-16 units, at most the UTF-8 byte count: an early, cheap bound.
  if (text.length > MAX_PAYLOAD_BYTES) return failure('TOO_LARGE', `message longer than ${MAX_PAYLOAD_BYTES} bytes`);
  let value: unknown;
  try {
    value = JSON.parse(text);
  } catch (error) {
    return failure('BAD_JSON', `not valid JSON (${error instanceof Error ? error.message : String(error)})`);
  }
  if (typeof value !== 'object' || value === null || Array.isArray(value)) return failure('BAD_MESSAGE', 'expected a JSON object');
  const type = (value as Record<string, unknown>).type;
  if (typeof type !== 'string') return failure('BAD_MESSAGE', 'type: expected a string');
  return { ok: true, message: value as Record<string, unknown> & { type: string } };
}

/** Decodes one text message a client sent to the bridge. */
export function decodeClientMessage(text: string): DecodeResult<ClientMessage> {
  const parsed = parseMessageObject(text);
  if (!parsed.ok) return parsed;
  const value = parsed.message;
  switch (value.type) {
    case 'hello':
      return decodeHello(value);
    case 'frame':
      return decodeFrame(value.frame);
    case 'config':
      if (typeof value.privacy !== 'boolean') return failure('BAD_MESSAGE', 'config.privacy: expected true or false');
      return { ok: true, message: { type: 'config', privacy: value.privacy } };
    default:
      return failure('BAD_MESSAGE', `type: unknown message type ${JSON.stringify(value.type.slice(0, 32))}`);
  }
}

function decodeHello(value: Record<string, unknown>): DecodeResult<ClientMessage> {
  if (typeof value.protocol !== 'number') return failure('BAD_MESSAGE', 'hello.protocol: expected a number');
  if (value.protocol !== PROTOCOL_VERSION) {
    return failure('BAD_VERSION', `hello.protocol: version ${value.protocol} is not supported (this bridge speaks ${PROTOCOL_VERSION})`);
  }
  if (value.role !== 'viewer' && value.role !== 'publisher') return failure('BAD_MESSAGE', 'hello.role: expected "viewer" or "publisher"');
  const hello: ClientMessage = { type: 'hello', protocol: PROTOCOL_VERSION, role: value.role };
  if (value.token !== undefined) {
    if (typeof value.token !== 'string' || value.token.length > MAX_TOKEN_LENGTH) {
      return failure('BAD_MESSAGE', `hello.token: expected a string of at most ${MAX_TOKEN_LENGTH} characters`);
    }
    hello.token = value.token;
  }
  if (value.fps !== undefined) {
    if (typeof value.fps !== 'number' || !Number.isFinite(value.fps) || value.fps <= 0 || value.fps > 1000) {
      return failure('BAD_MESSAGE', 'hello.fps: expected a number in (0, 1000]');
    }
    hello.fps = value.fps;
  }
  if (value.source !== undefined) {
    if (typeof value.source !== 'string' || value.source.length > MAX_SOURCE_TEXT_LENGTH) {
      return failure('BAD_MESSAGE', `hello.source: expected a string of at most ${MAX_SOURCE_TEXT_LENGTH} characters`);
    }
    hello.source = value.source;
  }
  return { ok: true, message: hello };
}

function decodeFrame(value: unknown): DecodeResult<ClientMessage> {
  try {
    return { ok: true, message: { type: 'frame', frame: validateFrame(value, {}, { fieldPrefix: 'frame.' }) } };
  } catch (error) {
    // validateFrame reports bad input only through RecordingError; anything else is a bug.
    if (error instanceof RecordingError) return failure('BAD_FRAME', error.message);
    throw error;
  }
}
