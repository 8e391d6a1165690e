import { describe, expect, it } from 'vitest';
import { BridgeConnection } from '../../src/client/connection';
import { describeClose } from '../../src/client/describeClose';
import type { ConnectionState } from '../../src/client/connectionState';
import { describeConnectionState } from '../../src/client/connectionState';
import { encodeFrameMessage } from '../../src/protocol/encodeMessage';
import type { ServerFrame } from '../../src/protocol/messages';
import type { RecordedFrame } from '../../src/recording/recordingTypes';
import { FakeEnvironment } from './fakeEnvironment';

const URL = 'ws://127.0.0.1:8080/ws';
const HELLO = { type: 'hello', protocol: 1, role: 'viewer', room: 'default', privacy: false, fps: 30, source: 'replay' };
const FRAME: RecordedFrame = { t: 0, frame: 0, users: [{ id: 1, state: 'tracked', joints: Array.from({ length: 15 }, () => [1, 2, 3, 1, 0, 0, 0, 1, 1] as [number, number, number, number, number, number, number, number, number]) }] };

function setup() {
  const env = new FakeEnvironment();
  const states: ConnectionState[] = [];
  const frames: { message: ServerFrame; receivedAt: number }[] = [];
  const events: string[] = [];
  const connection = new BridgeConnection(URL, env, {
    onState: (state) => states.push(state),
    onFrame: (message, receivedAt) => frames.push({ message, receivedAt }),
    onHello: () => events.push('hello'),
    onConfig: (config) => events.push(`config:${config.privacy}`),
    onServerError: (error) => events.push(`error:${error.code}`),
    onConfigRefused: (error) => events.push(`refused:${error.code}`),
    onDecodeError: (error) => events.push(`decode:${error.code}`),
  });
  const kinds = (): string[] => states.map((state) => state.kind);
  return { env, connection, states, frames, events, kinds };
}

/** Loses the connection `times` times, each time waiting exactly until the next attempt opens. */
function loseRepeatedly(env: FakeEnvironment, connection: BridgeConnection, times: number): void {
  for (let i = 0; i < times; i++) {
    env.socket.remoteClose(1006);
    const state = connection.state;
    if (state.kind !== 'disconnected') throw new Error(`expected disconnected, got ${state.kind}`);
    env.advance(state.retryAt - env.now());
  }
}

function frameText(seq: number): string {
  return encodeFrameMessage('default', seq, 1_700_000_000_000 + seq, { ...FRAME, t: seq * 33.3, frame: seq });
}

describe('BridgeConnection', () => {
  it('must say hello as a viewer once open and go live with the first frame', () => {
    const { env, connection, frames, kinds } = setup();
    connection.start();
    expect(kinds()).toEqual(['connecting']);
    expect(env.socket.url).toBe(URL);
    env.socket.open();
    expect(env.socket.sent.map((text) => JSON.parse(text))).toEqual([{ type: 'hello', protocol: 1, role: 'viewer' }]);
    env.socket.message(HELLO);
    expect(kinds()).toEqual(['connecting']);
    env.advance(100);
    env.socket.message(frameText(1));
    expect(kinds()).toEqual(['connecting', 'live']);
    expect(frames).toHaveLength(1);
    expect(frames[0].receivedAt).toBe(100);
    expect(frames[0].message.sentAt).toBe(1_700_000_000_001);
    expect(frames[0].message.frame.users[0].joints).toHaveLength(15);
    expect(connection.serverHello?.room).toBe('default');
  });

  it('must report no sensor frames after more than a second without one, and live again when they return', () => {
    const { env, connection, kinds } = setup();
    connection.start();
    env.socket.open();
    env.socket.message(HELLO);
    env.socket.message(frameText(1));
    env.advance(900);
    expect(connection.state.kind).toBe('live');
    env.advance(400);
    expect(connection.state.kind).toBe('no-frames');
    if (connection.state.kind === 'no-frames') expect(connection.state.lastFrameAt).toBe(0);
    env.socket.message(frameText(2));
    expect(kinds()).toEqual(['connecting', 'live', 'no-frames', 'live']);
  });

  it('must give a slow stream (a camera page announcing 1 fps) three of its intervals before reporting no frames', () => {
    const { env, connection } = setup();
    connection.start();
    env.socket.open();
    env.socket.message({ ...HELLO, fps: 1, source: 'camera page' });
    env.socket.message(frameText(1));
    env.advance(2500);
    expect(connection.state.kind).toBe('live');
    env.advance(800);
    expect(connection.state.kind).toBe('no-frames');
  });

  it('must report no sensor frames when a bridge never sends any', () => {
    const { env, connection } = setup();
    connection.start();
    env.socket.open();
    env.socket.message(HELLO);
    env.advance(1300);
    expect(connection.state).toMatchObject({ kind: 'no-frames', lastFrameAt: null });
    expect(describeConnectionState(connection.state, env.now())).toMatch(/waiting for sensor frames/);
  });

  it('must reconnect with capped exponential backoff and show the countdown', () => {
    const { env, connection } = setup();
    connection.start();
    const delays: number[] = [];
    for (let attempt = 0; attempt < 7; attempt++) {
      env.socket.error();
      env.socket.remoteClose(1006);
      const state = connection.state;
      expect(state.kind).toBe('disconnected');
      if (state.kind !== 'disconnected') return;
      expect(state.reason).toMatch(/Could not reach the bridge/);
      delays.push(state.retryAt - env.now());
      const sockets = env.sockets.length;
      env.advance(state.retryAt - env.now() - 1);
      expect(env.sockets.length).toBe(sockets);
      env.advance(1);
      expect(env.sockets.length).toBe(sockets + 1);
      expect(connection.state.kind).toBe('connecting');
    }
    expect(delays).toEqual([500, 1000, 2000, 4000, 8000, 10_000, 10_000]);
  });

  it('must count down in whole seconds', () => {
    const { env, connection } = setup();
    connection.start();
    loseRepeatedly(env, connection, 4);
    env.socket.remoteClose(1006);
    expect(describeConnectionState(connection.state, env.now())).toBe('Disconnected · retrying in 8 s');
    env.advance(2500);
    expect(describeConnectionState(connection.state, env.now())).toBe('Disconnected · retrying in 6 s');
  });

  it('must start the backoff afresh after the bridge accepted the connection', () => {
    const { env, connection } = setup();
    connection.start();
    env.socket.remoteClose(1006);
    env.advance(500);
    env.socket.remoteClose(1006);
    env.advance(1000);
    env.socket.open();
    env.socket.message(HELLO);
    env.socket.remoteClose(1001, 'bridge shutting down');
    const state = connection.state;
    expect(state).toMatchObject({ kind: 'disconnected', attempt: 0, reason: 'The bridge is shutting down (bridge shutting down). Start it again (npm start).' });
    if (state.kind === 'disconnected') expect(state.retryAt - env.now()).toBe(500);
  });

  it('must apply jitter from the environment', () => {
    const { env, connection } = setup();
    env.randomValue = 0.5;
    connection.start();
    env.socket.remoteClose(1006);
    const state = connection.state;
    if (state.kind !== 'disconnected') throw new Error('expected disconnected');
    expect(state.retryAt).toBeCloseTo(450, 9);
  });

  it('must retry at once when the page becomes visible, and not while connected', () => {
    const { env, connection } = setup();
    connection.start();
    env.socket.open();
    env.socket.message(HELLO);
    env.becomeVisible();
    expect(env.sockets).toHaveLength(1);
    loseRepeatedly(env, connection, 3);
    env.socket.remoteClose(1006);
    expect(connection.state).toMatchObject({ kind: 'disconnected', attempt: 3 });
    const before = env.sockets.length;
    env.becomeVisible();
    expect(env.sockets.length).toBe(before + 1);
    expect(connection.state.kind).toBe('connecting');
    env.socket.open();
    env.socket.message(HELLO);
    env.socket.message(frameText(1));
    // The cancelled backoff timer does not open a second socket later.
    env.advance(8000);
    expect(env.sockets.length).toBe(before + 1);
  });

  it('must give up on an open that hangs and retry', () => {
    const { env, connection } = setup();
    connection.start();
    env.advance(5000);
    expect(connection.state).toMatchObject({ kind: 'disconnected', reason: expect.stringMatching(/did not answer within 5 s/) });
    expect(env.sockets[0].closedWith).not.toBeNull();
  });

  it('must not retry when the bridge refuses the room, and explain why', () => {
    const { env, connection, events } = setup();
    connection.start();
    env.socket.open();
    env.socket.message({ type: 'error', code: 'BAD_ROOM', message: 'room names are 1-64 characters of A-Z a-z 0-9 _ -' });
    env.socket.remoteClose(4000, 'invalid room name');
    expect(events).toEqual(['error:BAD_ROOM']);
    expect(connection.state).toMatchObject({ kind: 'failed', reason: expect.stringMatching(/refused: room names/) });
    env.advance(60_000);
    expect(env.sockets).toHaveLength(1);
    connection.retryNow();
    expect(env.sockets).toHaveLength(2);
  });

  it('must report undecodable messages and keep going', () => {
    const { env, connection, events, frames } = setup();
    connection.start();
    env.socket.open();
    env.socket.message(HELLO);
    env.socket.message('{not json');
    env.socket.message({ type: 'frame', room: 'default', seq: 1, sentAt: 0, frame: { t: 0 } });
    env.socket.onmessage?.({ data: new ArrayBuffer(4) } as MessageEvent);
    env.socket.message(frameText(3));
    expect(events).toEqual(['hello', 'decode:BAD_JSON', 'decode:BAD_FRAME', 'decode:BAD_MESSAGE']);
    expect(frames).toHaveLength(1);
  });

  it('must skip message types of a newer protocol without reporting them', () => {
    const { env, connection, events, frames } = setup();
    connection.start();
    env.socket.open();
    env.socket.message(HELLO);
    env.socket.message({ type: 'stats', viewers: 3 });
    env.socket.message(frameText(1));
    expect(events).toEqual(['hello']);
    expect(frames).toHaveLength(1);
  });

  it('must ignore frames before the hello', () => {
    const { env, connection, frames } = setup();
    connection.start();
    env.socket.open();
    env.socket.message(frameText(1));
    expect(frames).toHaveLength(0);
    expect(connection.state.kind).toBe('connecting');
  });

  it('must pass config on and update the hello privacy', () => {
    const { env, connection, events } = setup();
    connection.start();
    env.socket.open();
    env.socket.message(HELLO);
    env.socket.message({ type: 'config', room: 'default', privacy: true });
    expect(events).toEqual(['hello', 'config:true']);
    expect(connection.serverHello?.privacy).toBe(true);
  });

  it('must not send privacy config where the hello says mayConfigure: false', () => {
    const { env, connection } = setup();
    connection.start();
    env.socket.open();
    env.socket.message({ ...HELLO, mayConfigure: false });
    expect(connection.sendPrivacy(true)).toBe(false);
    expect(env.socket.sent.some((text) => JSON.parse(text).type === 'config')).toBe(false);
  });

  it('must send privacy config once connected, and stop after the bridge refused it', () => {
    const { env, connection, events } = setup();
    connection.start();
    expect(connection.sendPrivacy(true)).toBe(false);
    env.socket.open();
    expect(connection.sendPrivacy(true)).toBe(false);
    env.socket.message(HELLO);
    expect(connection.sendPrivacy(true)).toBe(true);
    expect(JSON.parse(env.socket.sent[1])).toEqual({ type: 'config', privacy: true });
    env.socket.message({ type: 'error', code: 'NOT_ALLOWED', message: "only the room's publisher, or a page on the sensor's own computer, may change its config" });
    expect(events).toEqual(['hello', 'refused:NOT_ALLOWED']);
    expect(connection.maySendConfig).toBe(false);
    expect(connection.sendPrivacy(false)).toBe(false);
    expect(env.socket.sent).toHaveLength(2);
    // A refusal is not a reason for a later close, and a new connection may try again.
    env.socket.remoteClose(1006);
    expect(connection.state).toMatchObject({ kind: 'disconnected', reason: 'The connection to the bridge was lost.' });
    env.advance(500);
    env.socket.open();
    env.socket.message(HELLO);
    expect(connection.maySendConfig).toBe(true);
  });

  it('must take the config announcement as the answer to its config', () => {
    const { env, connection, events } = setup();
    connection.start();
    env.socket.open();
    env.socket.message(HELLO);
    expect(connection.sendPrivacy(true)).toBe(true);
    env.socket.message({ type: 'config', room: 'default', privacy: true });
    // A later NOT_ALLOWED (not ours) is an ordinary server error.
    env.socket.message({ type: 'error', code: 'NOT_ALLOWED', message: 'x' });
    expect(events).toEqual(['hello', 'config:true', 'error:NOT_ALLOWED']);
    expect(connection.maySendConfig).toBe(true);
  });

  it('must stop for good: socket closed, no timers, no visibility listener', () => {
    const { env, connection, kinds } = setup();
    connection.start();
    expect(env.visibilityListeners).toBe(1);
    env.socket.open();
    env.socket.message(HELLO);
    connection.stop();
    expect(env.sockets[0].closedWith).toEqual({ code: 1000, reason: 'page closed' });
    expect(kinds().at(-1)).toBe('stopped');
    expect(env.pendingTimers).toBe(0);
    expect(env.visibilityListeners).toBe(0);
    // A late error from the released socket is handled (no throw, no state change).
    env.sockets[0].onerror?.({} as Event);
    env.advance(30_000);
    expect(env.sockets).toHaveLength(1);
    expect(connection.state.kind).toBe('stopped');
  });

  it('must fail without retrying when the socket cannot even be created', () => {
    const env = new FakeEnvironment();
    env.createSocket = () => {
      throw new SyntaxError("The URL 'ws://x:99999/ws' is invalid.");
    };
    const connection = new BridgeConnection('ws://x:99999/ws', env);
    connection.start();
    expect(connection.state).toMatchObject({ kind: 'failed', reason: expect.stringMatching(/Check the server= address/) });
  });
});

describe('describeClose', () => {
  it('must say what happened for the protocol close codes', () => {
    expect(describeClose(1013, 'too many connections', URL)).toMatch(/full/);
    expect(describeClose(4003, '', URL)).toMatch(/protocol version/);
    expect(describeClose(4002, 'too many bad messages', URL)).toMatch(/bad messages/);
    expect(describeClose(1006, '', URL)).toMatch(/npm start/);
    expect(describeClose(3999, 'x', URL)).toBe('The connection closed with code 3999 (x).');
  });
});
