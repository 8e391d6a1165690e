import { connect } from 'node:net';
import { WebSocket, type ClientOptions } from 'ws';
import type { RecordedFrame, RecordingHeader } from '../../src/recording/recordingTypes';
import { SENSOR_JOINTS } from '../../src/skeleton/sensorJoints';
import type { SkeletonSource, SkeletonSourceEvents } from '../../server/sources/SkeletonSource';

/** Helpers for the bridge tests: a source driven by the test and a recording WebSocket client. */

export interface ManualSource extends SkeletonSource {
  emit(frame: RecordedFrame): void;
  end(): void;
  readonly started: boolean;
}

/** A source whose frames the test emits by hand. */
export function createManualSource(source = 'manual test source'): ManualSource {
  let events: SkeletonSourceEvents | undefined;
  const header: RecordingHeader = { format: 'skeleton-recording', version: 1, fps: 30, units: 'mm', joints: SENSOR_JOINTS, source };
  return {
    header,
    get started() {
      return events !== undefined;
    },
    async start(given) {
      events = given;
    },
    async stop() {
      events = undefined;
    },
    emit(frame) {
      events?.onFrame(frame);
    },
    end() {
      events?.onEnd();
    },
  };
}

/** A frame with one tracked user whose joint j sits at (j*100 + t/10, 1000, 2000). */
export function makeFrame(t: number, frame: number): RecordedFrame {
  return {
    t,
    frame,
    users: [{ id: 1, state: 'tracked', joints: SENSOR_JOINTS.map((_, j) => [j * 100 + t / 10, 1000, 2000, 1, 0, 0, 0, 1, 1]) }],
  };
}

export interface TestClient {
  readonly ws: WebSocket;
  /** Raw text of every message received, in order. */
  readonly texts: string[];
  /** Parsed messages received, in order. */
  readonly messages: Record<string, unknown>[];
  readonly closed: Promise<{ code: number; reason: string }>;
  /** Resolves with the first message (already received or future) that matches. */
  waitFor(match: (message: Record<string, unknown>) => boolean, timeoutMs?: number): Promise<Record<string, unknown>>;
  send(value: unknown): void;
}

/** Opens a client and waits until it is connected. */
export async function connectClient(url: string, options: ClientOptions = {}): Promise<TestClient> {
  const ws = new WebSocket(url, { perMessageDeflate: false, ...options });
  const texts: string[] = [];
  const messages: Record<string, unknown>[] = [];
  const waiters: { match: (message: Record<string, unknown>) => boolean; resolve: (message: Record<string, unknown>) => void }[] = [];
  ws.on('error', () => {
    // Errors end in 'close', which the tests assert on.
  });
  ws.on('message', (data: Buffer, isBinary) => {
    const text = data.toString('utf8');
    texts.push(text);
    const message = isBinary ? { type: 'binary' } : (JSON.parse(text) as Record<string, unknown>);
    messages.push(message);
    for (let i = waiters.length - 1; i >= 0; i--) {
      if (waiters[i].match(message)) waiters.splice(i, 1)[0].resolve(message);
    }
  });
  const closed = new Promise<{ code: number; reason: string }>((resolve) => ws.once('close', (code, reason) => resolve({ code, reason: reason.toString() })));
  await new Promise<void>((resolve, reject) => {
    ws.once('open', () => resolve());
    ws.once('close', (code) => reject(new Error(`closed before open (${code})`)));
    ws.once('unexpected-response', (_request, response) => reject(new Error(`HTTP ${response.statusCode}`)));
  });
  return {
    ws,
    texts,
    messages,
    closed,
    waitFor(match, timeoutMs = 3000) {
      const found = messages.find(match);
      if (found !== undefined) return Promise.resolve(found);
      return new Promise((resolve, reject) => {
        const timer = setTimeout(() => reject(new Error(`no matching message within ${timeoutMs} ms; got ${texts.map((t) => t.slice(0, 80)).join(' | ')}`)), timeoutMs);
        waiters.push({
          match,
          resolve: (message) => {
            clearTimeout(timer);
            resolve(message);
          },
        });
      });
    },
    send(value) {
      ws.send(typeof value === 'string' ? value : JSON.stringify(value));
    },
  };
}

/** A log that keeps its lines for assertions instead of printing them. */
export function createMemoryLog(): { log: (line: string) => void; lines: string[] } {
  const lines: string[] = [];
  return { log: (line) => lines.push(line), lines };
}

/** Resolves after `ms` milliseconds. */
export function delay(ms: number): Promise<void> {
  return new Promise((resolve) => setTimeout(resolve, ms));
}

/** Polls `condition` every 10 ms until true, or rejects after timeoutMs. */
export async function until(condition: () => boolean, timeoutMs = 3000, what = 'condition'): Promise<void> {
  const deadline = Date.now() + timeoutMs;
  while (!condition()) {
    if (Date.now() > deadline) throw new Error(`timed out waiting for ${what}`);
    await delay(10);
  }
}

/** Sends `request` (raw HTTP text) on a new TCP connection, from `localAddress` when given; resolves with everything received until the server closes or `idleMs` pass without data. */
export function rawHttp(port: number, request: string, options: { localAddress?: string; idleMs?: number } = {}): Promise<string> {
  return new Promise((resolve) => {
    const socket = connect({ port, host: '127.0.0.1', localAddress: options.localAddress }, () => socket.write(request));
    let text = '';
    let timer = setTimeout(() => socket.destroy(), options.idleMs ?? 1000);
    socket.on('data', (data) => {
      text += data.toString('utf8');
      clearTimeout(timer);
      timer = setTimeout(() => socket.destroy(), options.idleMs ?? 1000);
    });
    socket.on('error', () => undefined);
    socket.on('close', () => {
      clearTimeout(timer);
      resolve(text);
    });
  });
}

/** The status code and lower-cased headers of a raw HTTP response. */
export function parseHttpHead(response: string): { status: number; headers: Record<string, string>; body: string } {
  const [head, ...rest] = response.split('\r\n\r\n');
  const [statusLine, ...lines] = head.split('\r\n');
  const headers: Record<string, string> = {};
  for (const line of lines) {
    const colon = line.indexOf(':');
    headers[line.slice(0, colon).trim().toLowerCase()] = line.slice(colon + 1).trim();
  }
  return { status: Number(statusLine.split(' ')[1]), headers, body: rest.join('\r\n\r\n') };
}
