import { describe, expect, it } from 'vitest';
import { connectionNotice } from '../../src/app/connectionNotice';
import type { ServerHello } from '../../src/protocol/messages';

const HELLO: ServerHello = { type: 'hello', protocol: 1, role: 'viewer', room: 'default', privacy: false, fps: 30, source: 'replay' };
const URL = 'ws://127.0.0.1:8080/ws';

describe('connectionNotice', () => {
  it('must stay quiet on the first loss and speak when the retry fails too', () => {
    expect(connectionNotice({ kind: 'disconnected', url: URL, retryAt: 500, attempt: 0, reason: 'Could not reach the bridge.' })).toBeNull();
    expect(connectionNotice({ kind: 'disconnected', url: URL, retryAt: 1500, attempt: 1, reason: 'Could not reach the bridge.' })).toMatchObject({ kind: 'warning', key: 'connection', detail: 'Could not reach the bridge. The page keeps trying.' });
    expect(connectionNotice({ kind: 'disconnected', url: URL, retryAt: 3500, attempt: 2, reason: 'x' })).toBeNull();
  });

  it('must explain a refusal and clear once frames flow', () => {
    expect(connectionNotice({ kind: 'failed', url: URL, reason: 'The bridge refused the room name.' })).toMatchObject({ kind: 'error', detail: 'The bridge refused the room name.' });
    expect(connectionNotice({ kind: 'live', url: URL, hello: HELLO })).toBe('clear');
    expect(connectionNotice({ kind: 'no-frames', url: URL, hello: HELLO, lastFrameAt: null })).toBe('clear');
    expect(connectionNotice({ kind: 'connecting', url: URL, attempt: 3 })).toBeNull();
  });

  it('must name a port the browser refuses at once, instead of asking whether the bridge runs', () => {
    const url = 'ws://127.0.0.1:1/ws';
    const reason = `Could not reach the bridge at ${url}. Is it running (npm start)?`;
    const notice = connectionNotice({ kind: 'disconnected', url, retryAt: 500, attempt: 0, reason });
    expect(notice).toEqual({
      kind: 'error',
      key: 'connection',
      title: 'The browser will not connect to the bridge',
      detail: "The browser refuses to connect to port 1, whatever runs there: it is on the browsers' list of unsafe ports (Chrome says ERR_UNSAFE_PORT). Start the bridge on another port (npm start -- --port 8080) and use that port in server=.",
    });
    expect(connectionNotice({ kind: 'disconnected', url, retryAt: 3500, attempt: 2, reason })).toBeNull();
  });
});
