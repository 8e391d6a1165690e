import { setFlagsFromString } from 'node:v8';
import { runInNewContext } from 'node:vm';
import { afterAll, describe, expect, it } from 'vitest';
import { WebSocket } from 'ws';
import { decodeServerMessage } from '../../src/protocol/decodeServerMessage';
import { startBridge, type BridgeHandle } from '../../server/bridge';
import { connectClient, createManualSource, createMemoryLog, delay, makeFrame } from './bridgeTestKit';

/** Seeded generator (LCG): the same malformed messages on every run. */
function seeded(seed: number): () => number {
  let state = seed >>> 0;
  return () => {
    state = (Math.imul(state, 1664525) + 1013904223) >>> 0;
    return state / 2 ** 32;
  };
}

type Payload = { data: string | Buffer; binary: boolean };

function makeFuzzer(random: () => number) {
  const pick = <T>(items: readonly T[]): T => items[Math.floor(random() * items.length)];
  const validFrame = () => makeFrame(random() * 1e5, Math.floor(random() * 1e6));
  const oddValues = [null, true, false, 0, -1, 1.5, 1e308, -1e308, 'x', '', [], {}, [[[]]], '\u0000', '__proto__', 2 ** 53 + 1];
  const mutateFrame = (): unknown => {
    const frame = validFrame() as unknown as Record<string, unknown>;
    const user = (frame.users as Record<string, unknown>[])[0];
    const joints = user.joints as unknown[];
    switch (Math.floor(random() * 8)) {
      case 0:
        joints.length = Math.floor(random() * 30);
        break;
      case 1:
        joints[Math.floor(random() * 15)] = Array.from({ length: Math.floor(random() * 12) }, () => pick(oddValues));
        break;
      case 2:
        frame.t = pick(oddValues);
        break;
      case 3:
        user.id = pick(oddValues);
        break;
      case 4:
        user.state = pick(oddValues);
        break;
      case 5:
        frame.users = Array.from({ length: 40 }, () => user);
        break;
      case 6:
        user.truth = { positions: pick(oddValues), corrupt: [random() * 20] };
        break;
      default:
        (frame as Record<string, unknown>)[pick(['__proto__', 'constructor', 'extra', 'format'])] = pick(oddValues);
    }
    return frame;
  };
  const generators: (() => Payload)[] = [
    () => ({ data: Buffer.from(Array.from({ length: 1 + Math.floor(random() * 200) }, () => Math.floor(random() * 256))), binary: true }),
    () => ({ data: JSON.stringify({ type: 'frame', frame: validFrame() }).slice(0, Math.floor(random() * 300)), binary: false }),
    () => ({ data: JSON.stringify({ type: pick(oddValues), frame: pick(oddValues), privacy: pick(oddValues) }), binary: false }),
    () => ({ data: JSON.stringify({ type: 'frame', frame: mutateFrame() }), binary: false }),
    () => ({ data: JSON.stringify({ type: 'hello', protocol: pick([1, '1', null, true]), role: pick(['viewer', 'publisher', 'admin', 7]), token: pick(['x', 7, 'correct horse', undefined]) }), binary: false }),
    () => ({ data: JSON.stringify({ type: 'config', privacy: pick(oddValues) }), binary: false }),
    () => ({ data: '['.repeat(1 + Math.floor(random() * 5000)), binary: false }),
    () => ({ data: `{"type":"frame","frame":{"t":1e${Math.floor(random() * 999)},"frame":0,"users":[]}}`, binary: false }),
    () => ({ data: pick(['', ' ', 'null', '0', '"frame"', '{}', '{"type":"frame"}', '\ud800', '{"type":"hello","protocol":1,"role":"viewer"}']), binary: false }),
    () => ({ data: JSON.stringify({ type: 'frame', frame: validFrame() }), binary: false }),
  ];
  return (): Payload => {
    const roll = random();
    // Rare ones close the connection by design: oversize (1009), invalid UTF-8 text (1007),
    // another protocol version (4003).
    if (roll < 0.002) return { data: 'x'.repeat(70 * 1024), binary: false };
    if (roll < 0.004) return { data: Buffer.from([0xc3, 0x28, 0xff]), binary: false };
    if (roll < 0.006) return { data: JSON.stringify({ type: 'hello', protocol: pick([0, 2, 1e308]), role: 'viewer' }), binary: false };
    return pick(generators)();
  };
}

/** Sends `count` fuzz messages, reconnecting whenever the bridge closes the socket. */
async function fuzz(url: string, count: number, seed: number, hello?: object): Promise<{ sent: number; connections: number; closeCodes: Map<number, number> }> {
  const next = makeFuzzer(seeded(seed));
  const closeCodes = new Map<number, number>();
  let sent = 0;
  let connections = 0;
  while (sent < count) {
    const ws = new WebSocket(url, { perMessageDeflate: false });
    ws.on('error', () => {
      // Expected: the bridge closes fuzzing sockets; the close code is counted below.
    });
    const closed = new Promise<void>((resolve) =>
      ws.once('close', (code) => {
        closeCodes.set(code, (closeCodes.get(code) ?? 0) + 1);
        resolve();
      }),
    );
    const opened = await new Promise<boolean>((resolve) => {
      ws.once('open', () => resolve(true));
      ws.once('close', () => resolve(false));
    });
    connections++;
    if (!opened) continue;
    if (hello !== undefined) ws.send(JSON.stringify(hello));
    while (sent < count && ws.readyState === WebSocket.OPEN) {
      for (let i = 0; i < 25 && ws.readyState === WebSocket.OPEN; i++) {
        const payload = next();
        ws.send(payload.data, { binary: payload.binary });
        sent++;
      }
      await delay(1);
    }
    ws.close();
    await closed;
  }
  return { sent, connections, closeCodes };
}

function getGc(): (() => void) | undefined {
  setFlagsFromString('--expose-gc');
  return runInNewContext('gc') as () => void;
}

describe('bridge under fuzzing', () => {
  let bridge: BridgeHandle;
  afterAll(() => bridge.close());

  it('must stay up, keep serving a healthy viewer and not grow memory under 10,000+ malformed messages', async () => {
    const gc = getGc();
    const source = createManualSource();
    // Looser limits than the defaults so that most fuzz messages reach the decoder before the
    // connection is closed for abuse; closing and reconnecting is exercised as well.
    bridge = await startBridge({ port: 0, source, publishToken: 'correct horse', badMessageLimit: 200, messageRatePerSecond: 2000, log: createMemoryLog().log });
    const healthy = await connectClient(bridge.socketUrl);
    const roomWatcher = await connectClient(`${bridge.socketUrl}?room=fuzz`);
    let emitted = 0;
    const emitter = setInterval(() => source.emit(makeFrame(emitted * 10, emitted++)), 10);

    const warm = await fuzz(`${bridge.socketUrl}?room=warmup`, 500, 99);
    expect(warm.sent).toBe(500);
    gc?.();
    const heapBefore = process.memoryUsage().heapUsed;
    const rssBefore = process.memoryUsage().rss;

    const framesSeen: number[] = [];
    const sampler = setInterval(() => framesSeen.push(healthy.messages.length), 500);
    const [publisher, viewer] = await Promise.all([
      fuzz(`${bridge.socketUrl}?room=fuzz`, 6000, 1, { type: 'hello', protocol: 1, role: 'publisher', token: 'correct horse' }),
      fuzz(bridge.socketUrl, 6000, 2),
    ]);
    clearInterval(sampler);
    clearInterval(emitter);

    expect(publisher.sent + viewer.sent).toBeGreaterThanOrEqual(10_000);
    // Most messages reach the decoder; those sent after a close (1007, 1009, 4001, 4003) do not.
    expect(bridge.stats().badMessages).toBeGreaterThan(7000);
    // The healthy viewer got new frames in every half second of the run.
    for (let i = 1; i < framesSeen.length; i++) expect(framesSeen[i]).toBeGreaterThan(framesSeen[i - 1]);
    expect(healthy.ws.readyState).toBe(WebSocket.OPEN);
    await delay(50);
    const frames = healthy.messages.filter((m) => m.type === 'frame');
    expect(frames.length).toBeGreaterThanOrEqual(emitted - 5);
    // Whatever the fuzzing publisher got through is a valid frame message.
    for (const text of roomWatcher.texts) expect(decodeServerMessage(text).ok, text.slice(0, 200)).toBe(true);
    expect(roomWatcher.messages.filter((m) => m.type === 'frame').length).toBeGreaterThan(0);

    gc?.();
    const heapGrowth = process.memoryUsage().heapUsed - heapBefore;
    const rssGrowth = process.memoryUsage().rss - rssBefore;
    if (gc !== undefined) expect(heapGrowth).toBeLessThan(30 * 1024 * 1024);
    else expect(rssGrowth).toBeLessThan(100 * 1024 * 1024);
    const stats = bridge.stats();
    expect(stats.connections).toBe(2);
    expect(stats.rooms).toBeLessThanOrEqual(2);
  });
});
