import { mkdtempSync, rmSync, writeFileSync } from 'node:fs';
import { connect, type Socket } from 'node:net';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { afterAll, afterEach, beforeAll, describe, expect, it } from 'vitest';
import { startBridge, type BridgeHandle, type BridgeOptions } from '../../server/bridge';
import { tokenMatches } from '../../server/clientMessages';
import { connectClient, createManualSource, createMemoryLog, delay, makeFrame, parseHttpHead, rawHttp, until, type ManualSource } from './bridgeTestKit';

/**
 * The bridge as an attacker meets it: pages of other sites (DNS rebinding, cross-site
 * origins), other machines, token guessing, idle and slow clients. Requests are written by
 * hand so that Host and Origin are exactly what a hostile page or tool would send.
 */

let bridge: BridgeHandle | undefined;
let source: ManualSource;
let memory: ReturnType<typeof createMemoryLog>;
let root: string;

beforeAll(() => {
  root = mkdtempSync(join(tmpdir(), 'hoten-security-'));
  writeFileSync(join(root, 'index.html'), '<!doctype html><title>app</title><script type="module" src="/app.js"></script>');
  writeFileSync(join(root, 'app.js'), 'export {};');
});

afterAll(() => rmSync(root, { recursive: true, force: true }));

async function start(options: BridgeOptions = {}): Promise<BridgeHandle> {
  source = createManualSource();
  memory = createMemoryLog();
  bridge = await startBridge({ port: 0, source, staticRoot: root, log: memory.log, ...options });
  return bridge;
}

afterEach(async () => {
  await bridge?.close();
  bridge = undefined;
});

const get = (port: number, path: string, host: string | null, extra = '') =>
  rawHttp(port, `GET ${path} HTTP/1.1\r\n${host === null ? '' : `Host: ${host}\r\n`}${extra}Connection: close\r\n\r\n`);

const upgrade = (port: number, host: string | null, origin: string | null, path = '/ws') =>
  rawHttp(
    port,
    `GET ${path} HTTP/1.1\r\n${host === null ? '' : `Host: ${host}\r\n`}${origin === null ? '' : `Origin: ${origin}\r\n`}Upgrade: websocket\r\nConnection: Upgrade\r\nSec-WebSocket-Key: dGhlIHNhbXBsZSBub25jZQ==\r\nSec-WebSocket-Version: 13\r\n\r\n`,
    { idleMs: 300 },
  );

describe('bridge Host allow-list', () => {
  it('must refuse the DNS-rebinding probe, a missing Host and a Host with another port, for HTTP and WebSocket', async () => {
    const b = await start();
    const rebound = `evil.example:${b.port}`;
    for (const response of [await get(b.port, '/', rebound), await get(b.port, '/', `127.0.0.1:${b.port + 1}`)]) {
      const { status, body } = parseHttpHead(response);
      expect(status).toBe(421);
      expect(body).toContain('does not answer to');
      expect(body).not.toContain('<title>app</title>');
    }
    expect(parseHttpHead(await rawHttp(b.port, 'GET / HTTP/1.0\r\n\r\n')).status).toBe(421);
    // HTTP/1.1 without Host is refused by Node's parser (400) before the bridge sees it.
    expect(parseHttpHead(await get(b.port, '/', null)).status).toBe(400);

    const probe = parseHttpHead(await upgrade(b.port, rebound, `http://${rebound}`));
    expect(probe.status).toBe(421);
    expect(parseHttpHead(await upgrade(b.port, `localhost:${b.port + 1}`, null)).status).toBe(421);
    expect(parseHttpHead(await upgrade(b.port, null, null)).status).toBe(421);
    expect(parseHttpHead(await upgrade(b.port, `127.0.0.1:${b.port}`, 'https://evil.example')).status).toBe(403);
    // Nothing was served to any of them: no WebSocket connection exists.
    expect(b.stats().connections).toBe(0);
    expect(b.stats().refusedHosts).toBe(6);
    expect(b.stats().refusedOrigins).toBe(1);
    expect(memory.lines.some((line) => line.includes('refused Hosts so far'))).toBe(true);
  });

  it('must serve the page and its socket on 127.0.0.1, localhost and an --allowed-host name', async () => {
    const b = await start({ allowedHosts: ['studio.lan'] });
    for (const host of [`127.0.0.1:${b.port}`, `localhost:${b.port}`, `studio.lan:${b.port}`, 'studio.lan']) {
      const { status, body } = parseHttpHead(await get(b.port, '/', host));
      expect(status, host).toBe(200);
      expect(body).toContain('<title>app</title>');
      const client = await connectClient(b.socketUrl, { headers: { host }, origin: `http://${host}` });
      expect(await client.waitFor((m) => m.type === 'hello')).toMatchObject({ room: 'default' });
      client.ws.close();
    }
    expect(b.stats().refusedHosts).toBe(0);
  });
});

describe('bridge response headers', () => {
  it('must send the security headers on every page, asset and error', async () => {
    const b = await start({ allowConnect: ['https://models.example'] });
    const host = `127.0.0.1:${b.port}`;
    const responses = [
      await get(b.port, '/', host),
      await get(b.port, '/app.js', host),
      await get(b.port, '/missing.js', host),
      await rawHttp(b.port, `POST / HTTP/1.1\r\nHost: ${host}\r\nContent-Length: 0\r\nConnection: close\r\n\r\n`),
      await rawHttp(b.port, `HEAD /app.js HTTP/1.1\r\nHost: ${host}\r\nConnection: close\r\n\r\n`),
      await get(b.port, '/', 'evil.example'),
    ];
    expect(responses.map((response) => parseHttpHead(response).status)).toEqual([200, 200, 404, 405, 200, 421]);
    for (const response of responses) {
      const { headers } = parseHttpHead(response);
      expect(headers['x-content-type-options']).toBe('nosniff');
      expect(headers['referrer-policy']).toBe('no-referrer');
      expect(headers['cross-origin-opener-policy']).toBe('same-origin');
      expect(headers['cross-origin-resource-policy']).toBe('same-origin');
      expect(headers['content-security-policy']).toContain("default-src 'none'");
      expect(headers['content-security-policy']).toContain("frame-ancestors 'none'");
    }
    const csp = parseHttpHead(responses[0]).headers['content-security-policy'];
    // WebAssembly may be compiled (the camera source's pose estimator); scripts may not be evaluated.
    expect(csp).toContain("script-src 'self' 'wasm-unsafe-eval';");
    expect(csp).not.toContain('unsafe-inline');
    expect(csp).not.toContain("'unsafe-eval'");
    expect(csp).toContain("media-src 'self' blob: https://models.example");
    expect(csp).toContain(`connect-src 'self' ws://${host} wss://${host} blob: data: https://models.example`);
    expect(csp).toContain("worker-src 'self'");
  });

  it('must send them with the short note of a bridge that serves no app', async () => {
    const b = await start({ staticRoot: null });
    const { status, headers } = parseHttpHead(await get(b.port, '/', `localhost:${b.port}`));
    expect(status).toBe(200);
    expect(headers['content-security-policy']).toContain("script-src 'self'");
  });

  it('must refuse an --allow-connect value that is not an origin', async () => {
    await expect(start({ allowConnect: ['https://a.example/path'] })).rejects.toThrow('--allow-connect');
  });
});

describe('bridge publishing from its own page', () => {
  const PAGE_HELLO = { type: 'hello', protocol: 1, role: 'publisher', fps: 2, source: 'camera page' };

  it('must let a page it served on this machine publish without the token, and nobody else', async () => {
    const b = await start({ allowedOrigins: ['http://127.0.0.1:5173'] });
    const viewer = await connectClient(`${b.socketUrl}?room=desk`);
    await viewer.waitFor((m) => m.type === 'hello');
    const page = await connectClient(`${b.socketUrl}?room=desk`, { origin: `http://127.0.0.1:${b.port}` });
    page.send(PAGE_HELLO);
    expect(await page.waitFor((m) => m.type === 'hello' && m.role === 'publisher')).toMatchObject({ room: 'desk', fps: 2, source: 'camera page' });
    page.send({ type: 'frame', frame: makeFrame(3, 0) });
    expect(await viewer.waitFor((m) => m.type === 'frame')).toMatchObject({ room: 'desk' });

    // A page of another origin, or the bridge's own page through a proxy, needs the token (none is configured).
    for (const options of [{ origin: 'http://127.0.0.1:5173' }, { origin: `http://127.0.0.1:${b.port}`, headers: { 'X-Forwarded-For': '203.0.113.9' } }]) {
      const other = await connectClient(`${b.socketUrl}?room=other`, options);
      other.send(PAGE_HELLO);
      expect(await other.waitFor((m) => m.type === 'error')).toMatchObject({ code: 'TOKEN_REFUSED' });
      expect((await other.closed).code).toBe(4001);
    }
  });

  it('must refuse the own page a room the bridge\'s own source feeds, saying how to free it', async () => {
    const b = await start();
    const page = await connectClient(b.socketUrl, { origin: `http://127.0.0.1:${b.port}` });
    page.send(PAGE_HELLO);
    const error = await page.waitFor((m) => m.type === 'error');
    expect(error).toMatchObject({ code: 'ROOM_BUSY' });
    expect(error.message).toContain('--source none');
    expect((await page.closed).code).toBe(4004);
  });
});

describe('bridge privacy changes', () => {
  it('must let only its own pages on this machine switch privacy, and log each change without frame data', async () => {
    const b = await start({ allowedOrigins: ['http://127.0.0.1:5173'] });
    const own = await connectClient(b.socketUrl, { origin: `http://127.0.0.1:${b.port}` });
    const devServerPage = await connectClient(b.socketUrl, { origin: 'http://127.0.0.1:5173' });
    const proxied = await connectClient(b.socketUrl, { origin: `http://127.0.0.1:${b.port}`, headers: { 'X-Forwarded-For': '203.0.113.9' } });
    expect(await own.waitFor((m) => m.type === 'hello')).toMatchObject({ mayConfigure: true });
    expect(await devServerPage.waitFor((m) => m.type === 'hello')).toMatchObject({ mayConfigure: false });
    expect(await proxied.waitFor((m) => m.type === 'hello')).toMatchObject({ mayConfigure: false });

    devServerPage.send({ type: 'config', privacy: true });
    expect(await devServerPage.waitFor((m) => m.type === 'error')).toMatchObject({ code: 'NOT_ALLOWED' });
    proxied.send({ type: 'config', privacy: true });
    expect(await proxied.waitFor((m) => m.type === 'error')).toMatchObject({ code: 'NOT_ALLOWED' });

    source.emit(makeFrame(1, 0));
    own.send({ type: 'config', privacy: true });
    await own.waitFor((m) => m.type === 'config' && m.privacy === true);
    own.send({ type: 'config', privacy: false });
    await own.waitFor((m) => m.type === 'config' && m.privacy === false);
    const changes = memory.lines.filter((line) => line.includes('privacy '));
    expect(changes).toHaveLength(2);
    expect(changes[0]).toMatch(/^\d{4}-\d\d-\d\dT[\d:.]+Z privacy on in room "default" by a page on the sensor's computer, page http:\/\/127\.0\.0\.1:\d+$/);
    expect(changes[1]).toContain('privacy off');
    expect(memory.lines.join('\n')).not.toMatch(/\[\s*-?\d+(\.\d+)?,\s*1000,\s*2000/);
  });

  it('must lift a publisher\'s privacy only from where it was switched on', async () => {
    const b = await start({ publishToken: 'correct horse' });
    const url = `${b.socketUrl}?room=studio`;
    const viewer = await connectClient(url);
    const first = await connectClient(url, { localAddress: '127.0.0.2' });
    first.send({ type: 'hello', protocol: 1, role: 'publisher', token: 'correct horse' });
    await first.waitFor((m) => m.role === 'publisher');
    first.send({ type: 'config', privacy: true });
    await viewer.waitFor((m) => m.type === 'config' && m.privacy === true);
    first.ws.close();
    await until(() => b.stats().publishers === 0);

    const second = await connectClient(url, { localAddress: '127.0.0.3' });
    second.send({ type: 'hello', protocol: 1, role: 'publisher', token: 'correct horse' });
    expect(await second.waitFor((m) => m.role === 'publisher')).toMatchObject({ privacy: true });
    second.send({ type: 'config', privacy: false });
    expect(await second.waitFor((m) => m.type === 'error')).toMatchObject({ code: 'NOT_ALLOWED', message: expect.stringContaining('127.0.0.2') });
    second.send({ type: 'frame', frame: makeFrame(5, 0) });
    const frame = (await viewer.waitFor((m) => m.type === 'frame')).frame as { users: { joints: unknown[] }[] };
    expect(frame.users[0].joints.slice(8)).toEqual(Array(7).fill(null));
    second.ws.close();
    await until(() => b.stats().publishers === 0);

    const again = await connectClient(url, { localAddress: '127.0.0.2' });
    again.send({ type: 'hello', protocol: 1, role: 'publisher', token: 'correct horse' });
    await again.waitFor((m) => m.role === 'publisher');
    again.send({ type: 'config', privacy: false });
    expect(await viewer.waitFor((m) => m.type === 'config' && m.privacy === false)).toBeDefined();
  });
});

describe('bridge publish token', () => {
  it('must compare tokens of any length without throwing, and match only the same token', () => {
    expect(tokenMatches('correct horse', 'correct horse')).toBe(true);
    for (const given of ['correct hors', 'correct horse ', '', 'x'.repeat(10_000), 'Correct horse', undefined]) {
      expect(tokenMatches('correct horse', given), String(given).slice(0, 20)).toBe(false);
    }
  });

  it('must make an address that sent too many wrong tokens wait, other addresses not, and never log a token', async () => {
    const b = await start({ publishToken: 'correct horse', tokenFailureLimit: 3 });
    const tryToken = async (token: string, localAddress: string) => {
      const client = await connectClient(`${b.socketUrl}?room=studio`, { localAddress });
      client.send({ type: 'hello', protocol: 1, role: 'publisher', token });
      const reply = await client.waitFor((m) => m.type === 'error' || m.role === 'publisher');
      client.ws.close();
      await client.closed;
      await until(() => b.stats().connections === 0);
      return reply;
    };
    for (let i = 0; i < 3; i++) expect(await tryToken(`guess-${i}`, '127.0.0.4')).toMatchObject({ code: 'TOKEN_REFUSED', message: 'the publish token is wrong' });
    expect(await tryToken('correct horse', '127.0.0.4')).toMatchObject({ code: 'TOKEN_REFUSED', message: expect.stringContaining('too many wrong publish tokens') });
    expect(await tryToken('correct horse', '127.0.0.5')).toMatchObject({ role: 'publisher' });
    const logged = memory.lines.join('\n');
    expect(logged).not.toContain('guess-');
    expect(logged).not.toContain('correct horse');
  });
});

describe('bridge connection limits', () => {
  it('must close connections over the per-address and total caps at once, and keep the others', async () => {
    // Loopback addresses stand in for other machines here (capLoopbackPerAddress): tests reach no other address.
    const b = await start({ maxConnectionsPerAddress: 3, maxConnections: 5, capLoopbackPerAddress: true });
    const open = (localAddress: string) =>
      new Promise<Socket>((resolve) => {
        const socket = connect({ port: b.port, host: '127.0.0.1', localAddress }, () => resolve(socket));
        socket.on('error', () => undefined);
      });
    const sockets = await Promise.all([1, 2, 3, 4].map(() => open('127.0.0.6')));
    await until(() => sockets[3].destroyed || sockets[3].readableEnded, 2000, 'the fourth socket to be closed');
    expect(b.stats().refusedConnections).toBe(1);
    sockets.push(...(await Promise.all([1, 2, 3].map(() => open('127.0.0.7')))));
    await until(() => b.stats().refusedConnections === 2, 2000, 'the total cap');
    expect(b.stats().tcpConnections).toBe(5);
    for (const socket of sockets) socket.destroy();
    await until(() => b.stats().tcpConnections === 0);
    const { status } = parseHttpHead(await get(b.port, '/', `127.0.0.1:${b.port}`));
    expect(status).toBe(200);
  });

  it('must not cap loopback addresses per address by default (a reverse proxy on this machine sends every viewer from 127.0.0.1)', async () => {
    const b = await start({ maxConnectionsPerAddress: 3 });
    const viewers = await Promise.all([1, 2, 3, 4, 5].map(() => connectClient(b.socketUrl)));
    for (const viewer of viewers) expect(await viewer.waitFor((m) => m.type === 'hello')).toBeDefined();
    expect(b.stats().refusedConnections).toBe(0);
  });

  it('must keep a viewer served and answer GET / within 1 s while 300 idle and 50 slow-header clients hold connections, and close them by the timeouts', async () => {
    const b = await start({ firstByteTimeoutMs: 1500, headersTimeoutMs: 2000, connectionsCheckIntervalMs: 250 });
    const viewer = await connectClient(b.socketUrl);
    await viewer.waitFor((m) => m.type === 'hello');
    let emitted = 0;
    const emitter = setInterval(() => source.emit(makeFrame(emitted * 33, emitted++)), 20);
    const held: Socket[] = [];
    const hold = (localAddress: string, onConnect: (socket: Socket) => void) => {
      const socket = connect({ port: b.port, host: '127.0.0.1', localAddress }, () => onConnect(socket));
      socket.on('error', () => undefined);
      held.push(socket);
    };
    for (let i = 0; i < 300; i++) hold(`127.0.1.${1 + (i % 3)}`, () => undefined);
    const drips: NodeJS.Timeout[] = [];
    for (let i = 0; i < 50; i++) {
      hold('127.0.1.9', (socket) => {
        socket.write(`GET / HTTP/1.1\r\nHost: 127.0.0.1:${b.port}\r\n`);
        drips.push(setInterval(() => socket.writable && socket.write('X-Slow: 1\r\n'), 200));
      });
    }
    try {
      await until(() => b.stats().tcpConnections >= 351, 3000, 'every client to connect');
      const startedAt = performance.now();
      const { status } = parseHttpHead(await get(b.port, '/', `127.0.0.1:${b.port}`));
      const answeredMs = performance.now() - startedAt;
      expect(status).toBe(200);
      expect(answeredMs).toBeLessThan(1000);
      await until(() => b.stats().tcpConnections <= 1, 5000, 'the idle and slow clients to be closed');
      expect(b.stats().silentConnectionsClosed).toBe(300);
      expect(held.every((socket) => socket.destroyed || socket.readableEnded)).toBe(true);
    } finally {
      clearInterval(emitter);
      for (const drip of drips) clearInterval(drip);
      for (const socket of held) socket.destroy();
    }
    await delay(100);
    const frames = viewer.messages.filter((m) => m.type === 'frame').map((m) => m.seq as number);
    expect(frames.length).toBe(emitted);
    expect(frames.every((seq, i) => i === 0 || seq === frames[i - 1] + 1)).toBe(true);
  });
});
