import { describe, expect, it } from 'vitest';
import { decodeServerMessage } from '../../src/protocol/decodeServerMessage';
import { encodeFrameMessage, encodeMessage } from '../../src/protocol/encodeMessage';
import type { RecordedFrame } from '../../src/recording/recordingTypes';

const JOINT: [number, number, number, number, number, number, number, number, number] = [1.04, 2, 3, 1, 0, 0, 0, 1, 1];
const FRAME: RecordedFrame = {
  t: 33.3333,
  frame: 1,
  users: [{ id: 1, state: 'tracked', joints: Array.from({ length: 15 }, () => JOINT), truth: { positions: Array.from({ length: 15 }, () => [9, 9, 9]), corrupt: [1] } }],
};

describe('encodeMessage and decodeServerMessage', () => {
  it('must round-trip hello, config and error', () => {
    const hello = { type: 'hello', protocol: 1, role: 'viewer', room: 'default', privacy: true, fps: 30, source: 'replay' } as const;
    expect(decodeServerMessage(encodeMessage(hello))).toEqual({ ok: true, message: hello });
    const allowed = { ...hello, mayConfigure: true };
    expect(decodeServerMessage(encodeMessage(allowed))).toEqual({ ok: true, message: allowed });
    expect(decodeServerMessage(JSON.stringify({ ...hello, mayConfigure: 'yes' }))).toMatchObject({ ok: false, error: { code: 'BAD_MESSAGE' } });
    const config = { type: 'config', room: 'r', privacy: false } as const;
    expect(decodeServerMessage(encodeMessage(config))).toEqual({ ok: true, message: config });
    const error = { type: 'error', code: 'NOT_ALLOWED', message: 'no' } as const;
    expect(decodeServerMessage(encodeMessage(error))).toEqual({ ok: true, message: error });
  });

  it('must encode frames without truth, rounded like the recording writer', () => {
    const text = encodeFrameMessage('default', 7, 1700000000123, FRAME);
    expect(text).not.toContain('truth');
    const decoded = decodeServerMessage(text);
    expect(decoded.ok).toBe(true);
    if (!decoded.ok || decoded.message.type !== 'frame') return;
    expect(decoded.message.seq).toBe(7);
    expect(decoded.message.sentAt).toBe(1700000000123);
    expect(decoded.message.frame.t).toBe(33.333);
    expect(decoded.message.frame.users[0].joints[0]).toEqual([1, 2, 3, 1, 0, 0, 0, 1, 1]);
    expect(decoded.message.frame.users[0].truth).toBeUndefined();
    expect(FRAME.users[0].truth).toBeDefined();
  });

  it('must reject bad server messages with codes', () => {
    expect(decodeServerMessage('{"type":"hello","protocol":2}')).toMatchObject({ ok: false, error: { code: 'BAD_VERSION' } });
    expect(decodeServerMessage('{"type":"frame","room":"r","seq":-1,"sentAt":0,"frame":{}}')).toMatchObject({ ok: false, error: { code: 'BAD_MESSAGE' } });
    expect(decodeServerMessage('{"type":"frame","room":"r","seq":1,"sentAt":0,"frame":{}}')).toMatchObject({ ok: false, error: { code: 'BAD_FRAME' } });
    expect(decodeServerMessage('{"type":"error","code":"WHATEVER","message":""}')).toMatchObject({ ok: false, error: { code: 'BAD_MESSAGE' } });
    expect(decodeServerMessage('{')).toMatchObject({ ok: false, error: { code: 'BAD_JSON' } });
  });
});
