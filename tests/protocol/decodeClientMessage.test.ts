import { describe, expect, it } from 'vitest';
import { decodeClientMessage } from '../../src/protocol/decodeClientMessage';
import type { ProtocolErrorCode } from '../../src/protocol/protocolErrors';
import { MAX_PAYLOAD_BYTES } from '../../src/protocol/protocolLimits';

const JOINT = [1, 2, 3, 1, 0, 0, 0, 1, 1];
const FRAME = { t: 0, frame: 0, users: [{ id: 1, state: 'tracked', joints: Array.from({ length: 15 }, () => JOINT) }] };

function expectFailure(text: string, code: ProtocolErrorCode, message?: string | RegExp): void {
  const result = decodeClientMessage(text);
  expect(result.ok).toBe(false);
  if (result.ok) return;
  expect(result.error.code).toBe(code);
  if (typeof message === 'string') expect(result.error.message).toBe(message);
  else if (message !== undefined) expect(result.error.message).toMatch(message);
}

describe('decodeClientMessage', () => {
  it('must decode viewer and publisher hellos', () => {
    expect(decodeClientMessage('{"type":"hello","protocol":1,"role":"viewer"}')).toEqual({ ok: true, message: { type: 'hello', protocol: 1, role: 'viewer' } });
    const publisher = decodeClientMessage('{"type":"hello","protocol":1,"role":"publisher","token":"s3cret","fps":30,"source":"kinect","other":1}');
    expect(publisher).toEqual({ ok: true, message: { type: 'hello', protocol: 1, role: 'publisher', token: 's3cret', fps: 30, source: 'kinect' } });
  });

  it('must decode a frame, rebuilding it from validated fields only', () => {
    const result = decodeClientMessage(JSON.stringify({ type: 'frame', frame: FRAME }));
    expect(result).toEqual({ ok: true, message: { type: 'frame', frame: FRAME } });
  });

  it('must decode config', () => {
    expect(decodeClientMessage('{"type":"config","privacy":true}')).toEqual({ ok: true, message: { type: 'config', privacy: true } });
  });

  it('must return error codes for bad input and never throw', () => {
    expectFailure('', 'BAD_JSON');
    expectFailure('{"type":"hello"', 'BAD_JSON', /^not valid JSON/);
    expectFailure('[1,2]', 'BAD_MESSAGE', 'expected a JSON object');
    expectFailure('null', 'BAD_MESSAGE');
    expectFailure('"hello"', 'BAD_MESSAGE');
    expectFailure('{"kind":"hello"}', 'BAD_MESSAGE', 'type: expected a string');
    expectFailure('{"type":"subscribe"}', 'BAD_MESSAGE', 'type: unknown message type "subscribe"');
    expectFailure('{"type":"hello","role":"viewer"}', 'BAD_MESSAGE', 'hello.protocol: expected a number');
    expectFailure('{"type":"hello","protocol":2,"role":"viewer"}', 'BAD_VERSION');
    expectFailure('{"type":"hello","protocol":1,"role":"admin"}', 'BAD_MESSAGE', 'hello.role: expected "viewer" or "publisher"');
    expectFailure('{"type":"hello","protocol":1,"role":"publisher","token":5}', 'BAD_MESSAGE');
    expectFailure(`{"type":"hello","protocol":1,"role":"publisher","token":"${'x'.repeat(300)}"}`, 'BAD_MESSAGE');
    expectFailure('{"type":"hello","protocol":1,"role":"publisher","fps":-1}', 'BAD_MESSAGE');
    expectFailure('{"type":"config","privacy":"yes"}', 'BAD_MESSAGE', 'config.privacy: expected true or false');
    expectFailure('{"type":"frame"}', 'BAD_FRAME', 'frame: expected a frame object {"t":...,"frame":...,"users":[...]}');
    expectFailure(JSON.stringify({ type: 'frame', frame: { ...FRAME, t: 1e400 } }), 'BAD_FRAME');
    const shortJoints = { ...FRAME, users: [{ ...FRAME.users[0], joints: FRAME.users[0].joints.slice(0, 14) }] };
    expectFailure(JSON.stringify({ type: 'frame', frame: shortJoints }), 'BAD_FRAME', 'frame.users[0].joints: expected an array of 15 entries');
    expectFailure('x'.repeat(MAX_PAYLOAD_BYTES + 1), 'TOO_LARGE');
  });

  it('must survive deeply nested and odd JSON', () => {
    expectFailure('['.repeat(20_000) + ']'.repeat(20_000), 'BAD_MESSAGE');
    expectFailure('{"type":"frame","frame":' + '['.repeat(10_000) + ']'.repeat(10_000) + '}', 'BAD_FRAME');
    expectFailure('{"type":"frame","frame":{"t":0,"frame":0,"users":[],"__proto__":{"polluted":true}}}', 'BAD_FRAME');
    expect(({} as Record<string, unknown>).polluted).toBeUndefined();
  });
});
