import { randomBytes } from 'node:crypto';
import { connect, type Socket } from 'node:net';
import { afterAll, describe, expect, it } from 'vitest';
import { startBridge, type BridgeHandle } from '../../server/bridge';
import { connectClient, createManualSource, createMemoryLog, delay, makeFrame, until } from './bridgeTestKit';

/** Opens a WebSocket by hand on a raw TCP socket, so the test can stop reading from it. */
async function rawUpgrade(port: number): Promise<Socket> {
  const socket = connect(port, '127.0.0.1');
  socket.on('error', () => {
    // The bridge may reset this socket at shutdown; the test does not read it any more.
  });
  await new Promise<void>((resolve) => socket.once('connect', () => resolve()));
  socket.write(
    `GET /ws HTTP/1.1\r\nHost: 127.0.0.1:${port}\r\nUpgrade: websocket\r\nConnection: Upgrade\r\n` +
      `Sec-WebSocket-Key: ${randomBytes(16).toString('base64')}\r\nSec-WebSocket-Version: 13\r\n\r\n`,
  );
  await new Promise<void>((resolve) => {
    const onData = (data: Buffer) => {
      if (data.toString('latin1').startsWith('HTTP/1.1 101')) {
        socket.off('data', onData);
        resolve();
      }
    };
    socket.on('data', onData);
  });
  socket.pause();
  return socket;
}

describe('bridge with a slow viewer', () => {
  let bridge: BridgeHandle;
  afterAll(() => bridge.close());

  it('must drop frames for a viewer that does not read, keep its backlog bounded, and serve the others fully', async () => {
    const source = createManualSource();
    const maxBufferedBytes = 64 * 1024;
    // A long heartbeat: the paused socket must be dropped by the backlog rule, not by a missing pong.
    bridge = await startBridge({ port: 0, source, maxBufferedBytes, heartbeatMs: 60_000, log: createMemoryLog().log });
    const slow = await rawUpgrade(bridge.port);
    const healthy = await connectClient(bridge.socketUrl);
    await until(() => bridge.stats().connections === 2);

    // Frames with 10 users (~9 KiB) fill the kernel's socket buffers (several MiB on loopback) sooner.
    const bigFrame = (i: number) => {
      const frame = makeFrame(i, i);
      frame.users = Array.from({ length: 10 }, (_, u) => ({ ...frame.users[0], id: u + 1 }));
      return frame;
    };
    let emitted = 0;
    let dropsSeenAt = -1;
    // Emit until the slow viewer has been skipped for 200 frames, giving the event loop a turn
    // every 20 frames as a real source would, so the healthy viewer keeps draining.
    while (emitted < 5000 && (dropsSeenAt < 0 || emitted < dropsSeenAt + 200)) {
      source.emit(bigFrame(emitted));
      emitted++;
      if (dropsSeenAt < 0 && bridge.stats().droppedFrames > 0) dropsSeenAt = emitted;
      if (emitted % 20 === 0) await delay(1);
    }
    await until(() => healthy.messages.filter((m) => m.type === 'frame').length === emitted, 10_000, 'healthy viewer frames');

    const stats = bridge.stats();
    const frameBytes = Buffer.byteLength(healthy.texts[1]);
    expect(dropsSeenAt).toBeGreaterThan(0);
    expect(stats.droppedFrames).toBeGreaterThanOrEqual(200);
    expect(stats.framesSent + stats.droppedFrames).toBe(2 * emitted);
    // What the bridge holds for the slow viewer is its socket's backlog, never a queue of the skipped frames
    // (a heap bound could not tell: 200 skipped frames are under 2 MiB).
    expect(stats.peakBufferedBytes).toBeLessThanOrEqual(maxBufferedBytes + 2 * frameBytes);
    const seqs = healthy.messages.filter((m) => m.type === 'frame').map((m) => m.seq as number);
    expect(seqs).toEqual([...Array(emitted).keys()]);
    slow.destroy();
  });
});
