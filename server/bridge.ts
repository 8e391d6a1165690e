import { createServer, type IncomingMessage, type Server } from 'node:http';
import type { AddressInfo } from 'node:net';
import type { Duplex } from 'node:stream';
import { WebSocketServer, type WebSocket } from 'ws';
import { CLOSE_CODES } from '../src/protocol/closeCodes';
import { encodeMessage } from '../src/protocol/encodeMessage';
import type { ProtocolErrorCode } from '../src/protocol/protocolErrors';
import { DEFAULT_ROOM, isValidRoomName, MAX_PAYLOAD_BYTES, SOCKET_PATH } from '../src/protocol/protocolLimits';
import { RecordingError } from '../src/recording/RecordingError';
import type { RecordedFrame } from '../src/recording/recordingTypes';
import { validateFrame } from '../src/recording/validateRecording';
import { createClientMessageHandler } from './clientMessages';
import { startHeartbeat } from './heartbeat';
import { createThrottledLog, stderrLog, type Log } from './log';
import { isOriginAllowed } from './originPolicy';
import { CLOSE_GRACE_MS, Peer, type PeerLimits } from './Peer';
import { applyPrivacy } from './privacy';
import { isLoopbackAddress } from './loopback';
import { createRecorder, type Recorder } from './recorder';
import { Room } from './Room';
import type { SkeletonSource } from './sources/SkeletonSource';
import { createStaticHandler } from './staticFiles';

/** Options of startBridge. Times in ms, sizes in bytes. */
export interface BridgeOptions {
  /** Interface to listen on. Default 127.0.0.1 (loopback only). */
  host?: string;
  /** TCP port; 0 picks a free one (see BridgeHandle.port). Default 8080. */
  port?: number;
  /** Directory of the built app, or null to serve only a short note at '/'. Default null. */
  staticRoot?: string | null;
  /** The bridge's own source; it publishes to the default room. Default none. */
  source?: SkeletonSource | null;
  /** Privacy mode for every room and for the recording. Default false. */
  privacy?: boolean;
  /** Write the local source's frames (after the privacy filter) to this file. */
  recordPath?: string;
  /** Token a remote publisher must present in its hello; without one, publishing is refused. */
  publishToken?: string;
  /** Most connections (viewers and publishers) at once. Default 1000. */
  maxViewers?: number;
  /** Largest accepted message. Default MAX_PAYLOAD_BYTES (64 KiB). */
  maxPayloadBytes?: number;
  /** Heartbeat period: a peer that has not answered the previous ping is terminated. Default 15000. */
  heartbeatMs?: number;
  /** Per-peer socket backlog above which frames are dropped. Default 256 KiB (~100 frames). */
  maxBufferedBytes?: number;
  /** This many bad messages within badMessageWindowMs close the connection (4002). Defaults 10 and 10000. */
  badMessageLimit?: number;
  badMessageWindowMs?: number;
  /** Messages per second a client may send, sustained and as a burst. Default 100. */
  messageRatePerSecond?: number;
  /** Browser origins allowed besides the bridge's own and loopback pages; "*" allows all. */
  allowedOrigins?: readonly string[];
  /** Called once when the local source has no more frames. */
  onSourceEnd?: () => void;
  /** Where log lines go. Default: stderr. */
  log?: Log;
}

/** Counters since start. */
export interface BridgeStats {
  connections: number;
  viewers: number;
  publishers: number;
  rooms: number;
  framesFromSource: number;
  framesFromPublishers: number;
  framesSent: number;
  droppedFrames: number;
  badMessages: number;
  closedForBadMessages: number;
  heartbeatTerminations: number;
  sourceErrors: number;
  /** Largest send backlog any peer had, bytes: stays near maxBufferedBytes + one frame however slow a viewer is. */
  peakBufferedBytes: number;
}

export interface BridgeHandle {
  readonly host: string;
  readonly port: number;
  /** http://host:port/ */
  readonly url: string;
  /** ws://host:port/ws */
  readonly socketUrl: string;
  stats(): BridgeStats;
  /** Closes every socket with 1001, stops the source, flushes the recording, closes the server. */
  close(): Promise<void>;
}

/** Starts the bridge: HTTP static files, the WebSocket endpoint at /ws, and the local source. */
export async function startBridge(options: BridgeOptions = {}): Promise<BridgeHandle> {
  const host = options.host ?? '127.0.0.1';
  const log = options.log ?? stderrLog;
  const privacy = options.privacy ?? false;
  const maxViewers = options.maxViewers ?? 1000;
  const allowedOrigins = options.allowedOrigins ?? [];
  const limits: PeerLimits = {
    maxBufferedBytes: options.maxBufferedBytes ?? 256 * 1024,
    badMessageLimit: options.badMessageLimit ?? 10,
    badMessageWindowMs: options.badMessageWindowMs ?? 10_000,
    messageRatePerSecond: options.messageRatePerSecond ?? 100,
  };
  const counters = { framesFromSource: 0, framesFromPublishers: 0, framesSent: 0, droppedFrames: 0, badMessages: 0, closedForBadMessages: 0, heartbeatTerminations: 0, sourceErrors: 0 };
  const rooms = new Map<string, Room>();
  const peers = new Set<Peer>();
  const refused = new Set<WebSocket>();
  const socketErrorLog = createThrottledLog(log);
  const sourceErrorLog = createThrottledLog(log);
  const source = options.source ?? null;
  const recorder: Recorder | null = source !== null && options.recordPath !== undefined ? createRecorder(options.recordPath, () => source.header, privacy, log) : null;

  const roomNamed = (name: string): Room => {
    let room = rooms.get(name);
    if (room === undefined) {
      room = new Room(name, privacy);
      rooms.set(name, room);
    }
    return room;
  };
  const defaultRoom = roomNamed(DEFAULT_ROOM);
  if (source !== null) defaultRoom.localSource = () => ({ fps: source.header.fps, source: source.header.source });

  /** The pipeline for every frame: privacy filter first, then recording (local only), then the wire. */
  const publish = (room: Room, frame: RecordedFrame, isLocal: boolean): void => {
    const outgoing = room.privacy ? applyPrivacy(frame) : frame;
    if (isLocal) recorder?.write(outgoing);
    const { sent, dropped } = room.broadcast(outgoing, Date.now());
    counters.framesSent += sent;
    counters.droppedFrames += dropped;
  };

  const handleMessage = createClientMessageHandler({
    limits,
    publishToken: options.publishToken,
    counters,
    publish: (room, frame) => publish(room, frame, false),
    log,
  });

  let peakBufferedOfClosedPeers = 0;
  const removePeer = (peer: Peer): void => {
    if (!peers.delete(peer)) return;
    peakBufferedOfClosedPeers = Math.max(peakBufferedOfClosedPeers, peer.peakBufferedBytes);
    const room = peer.room;
    room.viewers.delete(peer);
    if (room.publisher === peer) {
      room.publisher = null;
      log(`publisher left room "${room.name}"`);
    }
    if (room.isEmpty && room.name !== DEFAULT_ROOM) rooms.delete(room.name);
  };

  /** Closes a connection that is not admitted (full, bad room); it never becomes a peer. */
  const refuse = (ws: WebSocket, code: ProtocolErrorCode, message: string, closeCode: number, reason: string): void => {
    refused.add(ws);
    ws.once('close', () => refused.delete(ws));
    ws.send(encodeMessage({ type: 'error', code, message }));
    ws.close(closeCode, reason);
    setTimeout(() => ws.terminate(), CLOSE_GRACE_MS).unref();
  };

  const onConnection = (ws: WebSocket, roomName: string | null, local: boolean): void => {
    ws.on('error', (error) => socketErrorLog(`socket: ${(error as NodeJS.ErrnoException).code ?? ''} ${error.message}`.trim()));
    if (peers.size >= maxViewers) return refuse(ws, 'SERVER_FULL', `the bridge accepts at most ${maxViewers} connections`, CLOSE_CODES.TRY_AGAIN_LATER, 'too many connections');
    if (roomName === null || !isValidRoomName(roomName)) {
      return refuse(ws, 'BAD_ROOM', 'room names are 1-64 characters of A-Z a-z 0-9 _ -', CLOSE_CODES.BAD_ROOM, 'invalid room name');
    }
    const peer = new Peer(ws, roomNamed(roomName), limits, Date.now(), local);
    peers.add(peer);
    peer.room.viewers.add(peer);
    ws.on('message', (data, isBinary) => handleMessage(peer, data, isBinary));
    ws.on('pong', () => {
      peer.alive = true;
    });
    ws.on('close', () => removePeer(peer));
    peer.sendHello();
  };

  const wss = new WebSocketServer({ noServer: true, maxPayload: options.maxPayloadBytes ?? MAX_PAYLOAD_BYTES, perMessageDeflate: false, clientTracking: false });
  const server: Server = createServer(createStaticHandler(options.staticRoot ?? null));
  server.on('clientError', (error, socket) => {
    socketErrorLog(`http: ${error.message}`);
    socket.destroy();
  });
  server.on('upgrade', (request: IncomingMessage, socket: Duplex, head: Buffer) => {
    socket.on('error', (error) => socketErrorLog(`upgrade: ${error.message}`));
    const url = URL.canParse(request.url ?? '/', 'http://bridge.invalid') ? new URL(request.url ?? '/', 'http://bridge.invalid') : null;
    if (url === null) return refuseUpgrade(socket, 400, 'Bad Request');
    if (url.pathname !== SOCKET_PATH) return refuseUpgrade(socket, 404, 'Not Found');
    if (!isOriginAllowed(request, allowedOrigins)) return refuseUpgrade(socket, 403, 'Forbidden');
    const roomParam = url.searchParams.getAll('room');
    const roomName = roomParam.length === 0 ? DEFAULT_ROOM : roomParam.length === 1 ? roomParam[0] : null;
    wss.handleUpgrade(request, socket, head, (ws) => onConnection(ws, roomName, isLoopbackAddress(request.socket.remoteAddress)));
  });

  const stopHeartbeat = startHeartbeat(peers, options.heartbeatMs ?? 15_000, () => counters.heartbeatTerminations++);

  await new Promise<void>((resolve, reject) => {
    server.once('error', reject);
    server.listen(options.port ?? 8080, host, () => {
      server.off('error', reject);
      resolve();
    });
  }).catch((error: unknown) => {
    stopHeartbeat();
    throw error;
  });
  server.on('error', (error) => log(`server: ${error.message}`));
  const port = (server.address() as AddressInfo).port;

  let closing: Promise<void> | undefined;
  const close = (): Promise<void> => {
    closing ??= (async () => {
      stopHeartbeat();
      await source?.stop();
      await recorder?.close();
      const closed = [...peers].map((peer) => new Promise<void>((resolve) => {
        if (peer.ws.readyState === peer.ws.CLOSED) return resolve();
        peer.ws.once('close', () => resolve());
        peer.close(CLOSE_CODES.GOING_AWAY, 'bridge shutting down');
      }));
      await Promise.all(closed);
      for (const ws of refused) ws.terminate();
      await new Promise<void>((resolve) => {
        server.close(() => resolve());
        server.closeAllConnections();
      });
    })();
    return closing;
  };

  if (source !== null) {
    const validationLog = createThrottledLog(log);
    try {
      await source.start({
        onFrame(frame) {
          let checked: RecordedFrame;
          try {
            checked = validateFrame(frame, { file: 'source' });
          } catch (error) {
            // Only RecordingError reaches here; the frame is not sent, recorded or logged.
            validationLog(`source frame dropped: ${error instanceof RecordingError ? error.message : String(error)}`);
            return;
          }
          counters.framesFromSource++;
          publish(defaultRoom, checked, true);
        },
        onError(error) {
          counters.sourceErrors++;
          sourceErrorLog(`source ${error.code}: ${error.message}`);
        },
        onEnd() {
          log('source ended');
          void recorder?.close();
          options.onSourceEnd?.();
        },
      });
    } catch (error) {
      await close();
      throw error;
    }
  }

  return {
    host,
    port,
    url: `http://${host.includes(':') ? `[${host}]` : host}:${port}/`,
    socketUrl: `ws://${host.includes(':') ? `[${host}]` : host}:${port}${SOCKET_PATH}`,
    stats: (): BridgeStats => ({
      ...counters,
      connections: peers.size,
      viewers: [...rooms.values()].reduce((sum, room) => sum + room.viewers.size, 0),
      publishers: [...rooms.values()].reduce((sum, room) => sum + (room.publisher === null ? 0 : 1), 0),
      rooms: rooms.size,
      peakBufferedBytes: [...peers].reduce((peak, peer) => Math.max(peak, peer.peakBufferedBytes), peakBufferedOfClosedPeers),
    }),
    close,
  };
}

function refuseUpgrade(socket: Duplex, status: number, text: string): void {
  socket.end(`HTTP/1.1 ${status} ${text}\r\nConnection: close\r\nContent-Length: 0\r\n\r\n`);
}
