import { describe, expect, it } from 'vitest';
import { PagePublisher, type PublisherState } from '../../src/client/pagePublisher';
import { describePublisher } from '../../src/app/pageSource';
import type { RecordedFrame } from '../../src/recording/recordingTypes';
import { FakeEnvironment } from './fakeEnvironment';

const frame = (t: number): RecordedFrame => ({ t, frame: t, users: [{ id: 1, state: 'tracked', joints: Array.from({ length: 15 }, (_, j) => (j >= 8 ? null : [j, 1000, 1500, 1, 0, 0, 0, 1, 0])) }] });
const SERVER_HELLO = { type: 'hello', protocol: 1, room: 'desk', privacy: false, fps: 2, source: 'camera page', mayConfigure: true };

function setup(token?: string) {
  const env = new FakeEnvironment();
  const states: PublisherState[] = [];
  const publisher = new PagePublisher('ws://127.0.0.1:8080/ws?room=desk', env, { token, fps: 2, source: 'camera page' }, (state) => states.push(state));
  return { env, states, publisher };
}

describe('PagePublisher', () => {
  it('must say hello as a publisher (with the token when given) and send frames only once the bridge accepts it', () => {
    const { env, states, publisher } = setup('secret');
    publisher.start();
    env.socket.open();
    expect(JSON.parse(env.socket.sent[0])).toEqual({ type: 'hello', protocol: 1, role: 'publisher', token: 'secret', fps: 2, source: 'camera page' });
    publisher.send(frame(0));
    expect(env.socket.sent).toHaveLength(1);
    env.socket.message({ ...SERVER_HELLO, role: 'viewer' });
    publisher.send(frame(1));
    expect(env.socket.sent).toHaveLength(1);
    env.socket.message({ ...SERVER_HELLO, role: 'publisher' });
    publisher.send(frame(2));
    expect(JSON.parse(env.socket.sent[1])).toMatchObject({ type: 'frame', frame: { t: 2, users: [{ id: 1 }] } });
    expect(publisher.sent).toBe(1);
    expect(states.map((s) => s.kind)).toEqual(['connecting', 'publishing']);
    expect(describePublisher(states[1])).toBe('sent to room desk');
  });

  it('must stop for good when the bridge refuses (token, room taken) and say why', () => {
    const { env, states, publisher } = setup();
    publisher.start();
    env.socket.open();
    env.socket.message({ type: 'error', code: 'ROOM_BUSY', message: 'room "default" already has a publisher' });
    env.socket.remoteClose(4004, 'room already has a publisher');
    expect(states.at(-1)).toEqual({ kind: 'refused', reason: `The bridge refused to take this page's frames: room "default" already has a publisher (ROOM_BUSY).` });
    env.advance(60_000);
    expect(env.sockets).toHaveLength(1);
  });

  it('must try again after a lost connection, with backoff', () => {
    const { env, states, publisher } = setup();
    publisher.start();
    env.socket.open();
    env.socket.message({ ...SERVER_HELLO, role: 'publisher' });
    env.socket.remoteClose(1006);
    const retry = states.at(-1);
    expect(retry?.kind).toBe('retrying');
    env.advance(retry?.kind === 'retrying' ? retry.inMs : 0);
    expect(env.sockets).toHaveLength(2);
    publisher.stop();
    expect(states.at(-1)).toEqual({ kind: 'stopped' });
  });
});
