import { connect } from 'node:net';
import { afterEach, describe, expect, it } from 'vitest';
import { WebSocket } from 'ws';
import { startBridge, type BridgeHandle, type BridgeOptions } from '../../server/bridge';
import { connectClient, createManualSource, createMemoryLog, delay, makeFrame, until, type ManualSource } from './bridgeTestKit';

let bridge: BridgeHandle | undefined;
let source: ManualSource;

async function start(options: BridgeOptions = {}): Promise<BridgeHandle> {
  source = createManualSource();
  bridge = await startBridge({ port: 0, source, log: createMemoryLog().log, ...options });
  return bridge;
}

afterEach(async () => {
  await bridge?.close();
  bridge = undefined;
});

const isFrame = (message: Record<string, unknown>) => message.type === 'frame';
const PUBLISHER_HELLO = { type: 'hello', protocol: 1, role: 'publisher', token: 'correct horse' };

describe('bridge', () => {
  it('must greet a viewer and relay the local source to the default room only', async () => {
    const b = await start();
    const viewer = await connectClient(b.socketUrl);
    const other = await connectClient(`${b.socketUrl}?room=elsewhere`);
    expect(await viewer.waitFor((m) => m.type === 'hello')).toEqual({ type: 'hello', protocol: 1, role: 'viewer', room: 'default', privacy: false, fps: 30, source: 'manual test source', mayConfigure: true });
    // A room the bridge's own source does not feed: only its publisher may change it.
    expect(await other.waitFor((m) => m.type === 'hello')).toMatchObject({ room: 'elsewhere', source: '', mayConfigure: false });
    source.emit(makeFrame(0, 0));
    source.emit(makeFrame(33, 1));
    const second = await viewer.waitFor((m) => isFrame(m) && m.seq === 1);
    expect(second).toMatchObject({ type: 'frame', room: 'default', frame: { t: 33, frame: 1 } });
    expect(typeof second.sentAt).toBe('number');
    await delay(50);
    expect(other.messages.filter(isFrame)).toHaveLength(0);
    expect(b.stats()).toMatchObject({ framesFromSource: 2, framesSent: 2, viewers: 2, rooms: 2 });
  });

  it('must strip truth even without privacy', async () => {
    const b = await start();
    const viewer = await connectClient(b.socketUrl);
    const frame = makeFrame(0, 0);
    frame.users[0].truth = { positions: Array.from({ length: 15 }, () => [1, 2, 3]), corrupt: [2] };
    source.emit(frame);
    await viewer.waitFor(isFrame);
    expect(viewer.texts.join('')).not.toContain('truth');
  });

  it('must refuse bad room names with 4000', async () => {
    const b = await start();
    for (const room of ['', 'a%20b', 'x'.repeat(65), '..%2F..', 'a&room=b']) {
      const client = await connectClient(`${b.socketUrl}?room=${room}`);
      expect(await client.closed).toEqual({ code: 4000, reason: 'invalid room name' });
      expect(client.messages[0]).toMatchObject({ type: 'error', code: 'BAD_ROOM' });
    }
  });

  it('must refuse publishing when no token is configured (4001)', async () => {
    const b = await start();
    const client = await connectClient(`${b.socketUrl}?room=studio`);
    client.send(PUBLISHER_HELLO);
    expect(await client.closed).toEqual({ code: 4001, reason: 'publishing disabled: no publish token configured' });
    expect(client.messages.some((m) => m.type === 'error' && m.code === 'TOKEN_REFUSED')).toBe(true);
  });

  it('must refuse a wrong or missing token (4001) and accept the right one', async () => {
    const b = await start({ publishToken: 'correct horse' });
    const wrong = await connectClient(`${b.socketUrl}?room=studio`);
    wrong.send({ ...PUBLISHER_HELLO, token: 'battery staple' });
    expect(await wrong.closed).toEqual({ code: 4001, reason: 'publish token refused' });
    const missing = await connectClient(`${b.socketUrl}?room=studio`);
    missing.send({ type: 'hello', protocol: 1, role: 'publisher' });
    expect(await missing.closed).toEqual({ code: 4001, reason: 'publish token required' });

    const viewer = await connectClient(`${b.socketUrl}?room=studio`);
    const publisher = await connectClient(`${b.socketUrl}?room=studio`);
    publisher.send({ ...PUBLISHER_HELLO, fps: 60, source: 'laptop kinect' });
    expect(await publisher.waitFor((m) => m.type === 'hello' && m.role === 'publisher')).toMatchObject({ room: 'studio', fps: 60, source: 'laptop kinect' });
    publisher.send({ type: 'frame', frame: makeFrame(5, 0) });
    expect(await viewer.waitFor(isFrame)).toMatchObject({ room: 'studio', seq: 0, frame: { t: 5 } });
    expect(publisher.messages.filter(isFrame)).toHaveLength(0);

    const second = await connectClient(`${b.socketUrl}?room=studio`);
    second.send(PUBLISHER_HELLO);
    expect(await second.closed).toEqual({ code: 4004, reason: 'room already has a publisher' });
    const local = await connectClient(b.socketUrl);
    local.send(PUBLISHER_HELLO);
    expect((await local.closed).code).toBe(4004);
  });

  it('must let a publisher switch its room to privacy mode', async () => {
    const b = await start({ publishToken: 'correct horse' });
    const viewer = await connectClient(`${b.socketUrl}?room=studio`);
    const publisher = await connectClient(`${b.socketUrl}?room=studio`);
    expect(await viewer.waitFor((m) => m.type === 'hello')).toMatchObject({ mayConfigure: false });
    publisher.send(PUBLISHER_HELLO);
    expect(await publisher.waitFor((m) => m.role === 'publisher')).toMatchObject({ mayConfigure: true });
    publisher.send({ type: 'config', privacy: true });
    expect(await viewer.waitFor((m) => m.type === 'config')).toEqual({ type: 'config', room: 'studio', privacy: true });
    expect(await publisher.waitFor((m) => m.type === 'config')).toMatchObject({ privacy: true });
    publisher.send({ type: 'frame', frame: makeFrame(7, 0) });
    const frame = (await viewer.waitFor(isFrame)).frame as { users: { joints: unknown[] }[] };
    expect(frame.users[0].joints.slice(8)).toEqual(Array(7).fill(null));
    expect(frame.users[0].joints[0]).not.toBeNull();
    const late = await connectClient(`${b.socketUrl}?room=studio`);
    expect(await late.waitFor((m) => m.type === 'hello')).toMatchObject({ privacy: true });
  });

  it('must let a page on the sensor computer switch privacy for the local source, for every viewer', async () => {
    const b = await start();
    const sender = await connectClient(b.socketUrl);
    const other = await connectClient(b.socketUrl);
    await sender.waitFor((m) => m.type === 'hello');
    sender.send({ type: 'config', privacy: true });
    expect(await other.waitFor((m) => m.type === 'config')).toEqual({ type: 'config', room: 'default', privacy: true });
    source.emit(makeFrame(3, 0));
    const frame = (await other.waitFor(isFrame)).frame as { users: { joints: unknown[] }[] };
    expect(frame.users[0].joints.slice(8)).toEqual(Array(7).fill(null));
    sender.send({ type: 'config', privacy: false });
    await until(() => other.messages.filter((m) => m.type === 'config').length === 2);
    expect(other.messages.filter((m) => m.type === 'config').at(-1)).toMatchObject({ privacy: false });
  });

  it('must answer a viewer that sends frames, or config for a room it does not feed, with NOT_ALLOWED and keep it connected', async () => {
    const b = await start();
    const viewer = await connectClient(b.socketUrl);
    const remoteRoomViewer = await connectClient(`${b.socketUrl}?room=studio`);
    remoteRoomViewer.send({ type: 'config', privacy: false });
    await remoteRoomViewer.waitFor((m) => m.type === 'error');
    expect(remoteRoomViewer.messages.find((m) => m.type === 'error')?.code).toBe('NOT_ALLOWED');
    viewer.send({ type: 'frame', frame: makeFrame(0, 0) });
    viewer.send({ type: 'frame', frame: makeFrame(1, 0) });
    await until(() => viewer.messages.filter((m) => m.type === 'error').length === 2);
    expect(viewer.messages.filter((m) => m.type === 'error').map((m) => m.code)).toEqual(['NOT_ALLOWED', 'NOT_ALLOWED']);
    source.emit(makeFrame(0, 0));
    await viewer.waitFor(isFrame);
    expect(viewer.ws.readyState).toBe(WebSocket.OPEN);
  });

  it('must close a client after repeated bad messages with 4002, and keep serving the others', async () => {
    const b = await start();
    const healthy = await connectClient(b.socketUrl);
    const noisy = await connectClient(b.socketUrl);
    for (let i = 0; i < 12; i++) noisy.send(i % 2 === 0 ? '{"type":' : '{"type":"bogus"}');
    expect(await noisy.closed).toEqual({ code: 4002, reason: 'too many bad messages' });
    const codes = noisy.messages.filter((m) => m.type === 'error').map((m) => m.code);
    expect(codes.slice(0, 3)).toEqual(['BAD_JSON', 'BAD_MESSAGE', 'BAD_JSON']);
    expect(codes.at(-1)).toBe('TOO_MANY_BAD_MESSAGES');
    source.emit(makeFrame(0, 0));
    await healthy.waitFor(isFrame);
    expect(b.stats().closedForBadMessages).toBe(1);
  });

  it('must close a hello with another protocol version with 4003', async () => {
    const b = await start();
    const client = await connectClient(b.socketUrl);
    client.send({ type: 'hello', protocol: 2, role: 'viewer' });
    expect(await client.closed).toEqual({ code: 4003, reason: 'protocol version not supported (use 1)' });
  });

  it('must reject binary messages and close oversize ones with 1009', async () => {
    const b = await start({ maxPayloadBytes: 1024 });
    const client = await connectClient(b.socketUrl);
    client.ws.send(Buffer.from([1, 2, 3]), { binary: true });
    expect(await client.waitFor((m) => m.type === 'error')).toMatchObject({ code: 'BAD_MESSAGE' });
    client.ws.send('x'.repeat(2048));
    expect((await client.closed).code).toBe(1009);
    const next = await connectClient(b.socketUrl);
    expect(await next.waitFor((m) => m.type === 'hello')).toBeDefined();
  });

  it('must rate-limit a client that sends too fast', async () => {
    const b = await start({ messageRatePerSecond: 20, badMessageLimit: 1000 });
    const client = await connectClient(b.socketUrl);
    for (let i = 0; i < 40; i++) client.send({ type: 'hello', protocol: 1, role: 'viewer' });
    await client.waitFor((m) => m.code === 'RATE_LIMITED');
  });

  it('must terminate a peer that stops answering pings', async () => {
    const b = await start({ heartbeatMs: 50 });
    const alive = await connectClient(b.socketUrl);
    const dead = await connectClient(b.socketUrl, { autoPong: false });
    const closed = await dead.closed;
    expect(closed.code).toBe(1006);
    expect(b.stats().heartbeatTerminations).toBe(1);
    await delay(150);
    expect(alive.ws.readyState).toBe(WebSocket.OPEN);
    expect(b.stats().connections).toBe(1);
  });

  it('must refuse connections beyond --max-viewers with 1013', async () => {
    const b = await start({ maxViewers: 2 });
    await connectClient(b.socketUrl);
    await connectClient(b.socketUrl);
    const third = await connectClient(b.socketUrl);
    expect(await third.closed).toEqual({ code: 1013, reason: 'too many connections' });
    expect(third.messages[0]).toMatchObject({ code: 'SERVER_FULL' });
  });

  it('must accept its own pages and allowed origins and refuse other sites', async () => {
    const b = await start({ allowedOrigins: ['https://studio.example', 'http://127.0.0.1:5173'] });
    await connectClient(b.socketUrl, { origin: `http://127.0.0.1:${b.port}` });
    await connectClient(b.socketUrl, { origin: `http://localhost:${b.port}` });
    await connectClient(b.socketUrl, { origin: 'https://studio.example' });
    await connectClient(b.socketUrl, { origin: 'http://127.0.0.1:5173' });
    await expect(connectClient(b.socketUrl, { origin: 'https://evil.example' })).rejects.toThrow('HTTP 403');
    // A loopback page on another port is another web server's page: only --allow-origin admits it.
    await expect(connectClient(b.socketUrl, { origin: 'http://localhost:5174' })).rejects.toThrow('HTTP 403');
    await expect(connectClient(`ws://127.0.0.1:${b.port}/other`)).rejects.toThrow('HTTP 404');
    expect(b.stats().refusedOrigins).toBe(2);
  });

  it('must survive a raw socket that sends garbage instead of an upgrade', async () => {
    const b = await start();
    await new Promise<void>((resolve) => {
      const socket = connect(b.port, '127.0.0.1', () => socket.end('GARBAGE \x00\x01\x02\r\n\r\n'));
      socket.on('error', () => resolve());
      socket.on('close', () => resolve());
    });
    const viewer = await connectClient(b.socketUrl);
    expect(await viewer.waitFor((m) => m.type === 'hello')).toBeDefined();
  });

  it('must close viewers with 1001 on shutdown', async () => {
    const b = await start();
    const viewer = await connectClient(b.socketUrl);
    await b.close();
    bridge = undefined;
    expect(await viewer.closed).toEqual({ code: 1001, reason: 'bridge shutting down' });
    expect(source.started).toBe(false);
  });
});

describe('bridge upgrade requests', () => {
  it('must answer an unparsable upgrade URL with 400 and stay up', async () => {
    const b = await start();
    const response = await new Promise<string>((resolve) => {
      const socket = connect(b.port, '127.0.0.1', () =>
        socket.write(`GET http://[ HTTP/1.1\r\nHost: 127.0.0.1:${b.port}\r\nUpgrade: websocket\r\nConnection: Upgrade\r\nSec-WebSocket-Key: dGhlIHNhbXBsZSBub25jZQ==\r\nSec-WebSocket-Version: 13\r\n\r\n`),
      );
      let text = '';
      socket.on('data', (data) => (text += data.toString()));
      socket.on('error', () => resolve(text));
      socket.on('close', () => resolve(text));
    });
    expect(response.startsWith('HTTP/1.1 400')).toBe(true);
    const viewer = await connectClient(b.socketUrl);
    expect(await viewer.waitFor((m) => m.type === 'hello')).toBeDefined();
  });
});
