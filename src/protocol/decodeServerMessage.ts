import { RecordingError } from '../recording/RecordingError';
import { validateFrame } from '../recording/validateRecording';
import { parseMessageObject } from './decodeClientMessage';
import type { ServerHello, ServerMessage } from './messages';
import { isProtocolErrorCode, type DecodeResult, type ProtocolErrorCode } from './protocolErrors';
import { PROTOCOL_VERSION } from './protocolLimits';

/**
 * Decoding of bridge → client messages, for the browser client and for tests. Never throws;
 * failures come back as `{ok:false, error}`. The frame is validated as skeleton-recording v1.
 */

function failure(code: ProtocolErrorCode, message: string): DecodeResult<never> {
  return { ok: false, error: { code, message } };
}

function isNonNegativeInteger(value: unknown): value is number {
  return Number.isSafeInteger(value) && (value as number) >= 0;
}

/** Decodes one text message the bridge sent. */
export function decodeServerMessage(text: string): DecodeResult<ServerMessage> {
  const parsed = parseMessageObject(text);
  if (!parsed.ok) return parsed;
  const value = parsed.message;
  switch (value.type) {
    case 'hello': {
      if (value.protocol !== PROTOCOL_VERSION) return failure('BAD_VERSION', `hello.protocol: expected ${PROTOCOL_VERSION}`);
      if (value.role !== 'viewer' && value.role !== 'publisher') return failure('BAD_MESSAGE', 'hello.role: expected "viewer" or "publisher"');
      if (typeof value.room !== 'string') return failure('BAD_MESSAGE', 'hello.room: expected a string');
      if (typeof value.privacy !== 'boolean') return failure('BAD_MESSAGE', 'hello.privacy: expected true or false');
      if (typeof value.fps !== 'number' || !(value.fps > 0)) return failure('BAD_MESSAGE', 'hello.fps: expected a positive number');
      if (typeof value.source !== 'string') return failure('BAD_MESSAGE', 'hello.source: expected a string');
      if (value.mayConfigure !== undefined && typeof value.mayConfigure !== 'boolean') return failure('BAD_MESSAGE', 'hello.mayConfigure: expected true or false');
      const hello: ServerHello = { type: 'hello', protocol: PROTOCOL_VERSION, role: value.role, room: value.room, privacy: value.privacy, fps: value.fps, source: value.source };
      if (value.mayConfigure !== undefined) hello.mayConfigure = value.mayConfigure;
      return { ok: true, message: hello };
    }
    case 'frame': {
      if (typeof value.room !== 'string') return failure('BAD_MESSAGE', 'frame.room: expected a string');
      if (!isNonNegativeInteger(value.seq)) return failure('BAD_MESSAGE', 'seq: expected an integer >= 0');
      if (typeof value.sentAt !== 'number' || !Number.isFinite(value.sentAt)) return failure('BAD_MESSAGE', 'sentAt: expected a number (ms)');
      try {
        const frame = validateFrame(value.frame, {}, { fieldPrefix: 'frame.' });
        return { ok: true, message: { type: 'frame', room: value.room, seq: value.seq, sentAt: value.sentAt, frame } };
      } catch (error) {
        if (error instanceof RecordingError) return failure('BAD_FRAME', error.message);
        throw error;
      }
    }
    case 'config':
      if (typeof value.room !== 'string') return failure('BAD_MESSAGE', 'config.room: expected a string');
      if (typeof value.privacy !== 'boolean') return failure('BAD_MESSAGE', 'config.privacy: expected true or false');
      return { ok: true, message: { type: 'config', room: value.room, privacy: value.privacy } };
    case 'error':
      if (!isProtocolErrorCode(value.code)) return failure('BAD_MESSAGE', 'error.code: not a known error code');
      if (typeof value.message !== 'string') return failure('BAD_MESSAGE', 'error.message: expected a string');
      return { ok: true, message: { type: 'error', code: value.code, message: value.message } };
    default:
      return failure('BAD_MESSAGE', `type: unknown message type ${JSON.stringify(value.type.slice(0, 32))}`);
  }
}
