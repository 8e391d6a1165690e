import { createServer, type IncomingMessage, type Server } from 'node:http';
import type { AddressInfo } from 'node:net';
import type { Duplex } from 'node:stream';
import { WebSocketServer, type WebSocket } from 'ws';
import { CLOSE_CODES } from '../src/protocol/closeCodes';
import { encodeMessage } from '../src/protocol/encodeMessage';
import type { ProtocolErrorCode } from '../src/protocol/protocolErrors';
import { DEFAULT_ROOM, isValidRoomName, SOCKET_PATH } from '../src/protocol/protocolLimits';
import { RecordingError } from '../src/recording/RecordingError';
import type { RecordedFrame } from '../src/recording/recordingTypes';
import { validateFrame } from '../src/recording/validateRecording';
import { type Admission, createAdmission, type UpgradeTicket } from './admission';
import { BRIDGE_DEFAULTS } from './bridgeDefaults';
import { createClientMessageHandler } from './clientMessages';
import { guardConnections } from './connectionGuard';
import { FailedAttempts } from './FailedAttempts';
import { createHostPolicy } from './hostPolicy';
import { startHeartbeat } from './heartbeat';
import { createThrottledLog, stderrLog, type Log } from './log';
import { CLOSE_GRACE_MS, Peer, type PeerLimits } from './Peer';
import { applyPrivacy } from './privacy';
import { createRecorder, type Recorder } from './recorder';
import type { Room } from './Room';
import { Rooms } from './Rooms';
import { parseConnectSource } from './securityHeaders';
import type { SkeletonSource } from './sources/SkeletonSource';
import { createStaticHandler } from './staticFiles';

/** Options of startBridge; every default is in BRIDGE_DEFAULTS. Times in ms, sizes in bytes. */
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
  /** Most WebSocket connections (viewers and publishers) at once. */
  maxViewers?: number;
  /** Most TCP connections at once, and from one remote address. */
  maxConnections?: number;
  maxConnectionsPerAddress?: number;
  /** Whether loopback addresses count against maxConnectionsPerAddress (default false). */
  capLoopbackPerAddress?: boolean;
  /** Timeouts against slow and idle clients (see BRIDGE_DEFAULTS). */
  firstByteTimeoutMs?: number;
  headersTimeoutMs?: number;
  requestTimeoutMs?: number;
  keepAliveTimeoutMs?: number;
  connectionsCheckIntervalMs?: number;
  /** Largest accepted message. Default MAX_PAYLOAD_BYTES (64 KiB). */
  maxPayloadBytes?: number;
  /** Heartbeat period: a peer that has not answered the previous ping is terminated. */
  heartbeatMs?: number;
  /** Per-peer socket backlog above which frames are dropped. */
  maxBufferedBytes?: number;
  /** This many bad messages within badMessageWindowMs close the connection (4002). */
  badMessageLimit?: number;
  badMessageWindowMs?: number;
  /** Messages per second a client may send, sustained and as a burst. */
  messageRatePerSecond?: number;
  /** Wrong publish tokens from one address within the window before it must wait. */
  tokenFailureLimit?: number;
  tokenFailureWindowMs?: number;
  /** Host names the bridge answers to besides loopback and its --host: NAME (any port) or NAME:PORT. */
  allowedHosts?: readonly string[];
  /** Browser origins whose pages may open the socket besides the bridge's own; "*" allows all. */
  allowedOrigins?: readonly string[];
  /** Origins the page may fetch from or connect to besides its own (its Content-Security-Policy). */
  allowConnect?: readonly string[];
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
  /** Requests and upgrades refused for their Host (421) or a WebSocket's Origin (403). */
  refusedHosts: number;
  refusedOrigins: number;
  /** TCP connections closed at once for a connection cap, and silent ones closed by the first-byte timeout. */
  refusedConnections: number;
  silentConnectionsClosed: number;
  /** Open TCP connections (HTTP and WebSocket). */
  tcpConnections: number;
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
  const settings = { ...BRIDGE_DEFAULTS, ...definedOnly(options) };
  const host = settings.host;
  const log = options.log ?? stderrLog;
  const privacy = options.privacy ?? false;
  const connectSources = (options.allowConnect ?? []).map((text) => {
    const source = parseConnectSource(text);
    if (source === null) throw new Error(`--allow-connect: "${text}" is not an origin like https://example.org or ws://host:port`);
    return source;
  });
  const limits: PeerLimits = {
    maxBufferedBytes: settings.maxBufferedBytes,
    badMessageLimit: settings.badMessageLimit,
    badMessageWindowMs: settings.badMessageWindowMs,
    messageRatePerSecond: settings.messageRatePerSecond,
  };
  const counters = { framesFromSource: 0, framesFromPublishers: 0, framesSent: 0, droppedFrames: 0, badMessages: 0, closedForBadMessages: 0, heartbeatTerminations: 0, sourceErrors: 0 };
  const rooms = new Rooms(privacy, log);
  const peers = new Set<Peer>();
  const refused = new Set<WebSocket>();
  const socketErrorLog = createThrottledLog(log);
  const sourceErrorLog = createThrottledLog(log);
  const refusalLog = createThrottledLog(log);
  const source = options.source ?? null;
  const recorder: Recorder | null = source !== null && options.recordPath !== undefined ? createRecorder(options.recordPath, () => source.header, privacy, log) : null;

  const defaultRoom = rooms.named(DEFAULT_ROOM);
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
    rooms,
    failedTokens: new FailedAttempts(settings.tokenFailureLimit, settings.tokenFailureWindowMs),
    publish: (room, frame) => publish(room, frame, false),
    log,
  });

  let peakBufferedOfClosedPeers = 0;
  const removePeer = (peer: Peer): void => {
    if (!peers.delete(peer)) return;
    peakBufferedOfClosedPeers = Math.max(peakBufferedOfClosedPeers, peer.peakBufferedBytes);
    rooms.leave(peer);
  };

  /** Closes a connection that is not admitted (full, bad room); it never becomes a peer. */
  const refuse = (ws: WebSocket, code: ProtocolErrorCode, message: string, closeCode: number, reason: string): void => {
    refused.add(ws);
    ws.once('close', () => refused.delete(ws));
    ws.send(encodeMessage({ type: 'error', code, message }));
    ws.close(closeCode, reason);
    setTimeout(() => ws.terminate(), CLOSE_GRACE_MS).unref();
  };

  const onConnection = (ws: WebSocket, ticket: UpgradeTicket): void => {
    ws.on('error', (error) => socketErrorLog(`socket: ${(error as NodeJS.ErrnoException).code ?? ''} ${error.message}`.trim()));
    if (peers.size >= settings.maxViewers) return refuse(ws, 'SERVER_FULL', `the bridge accepts at most ${settings.maxViewers} connections`, CLOSE_CODES.TRY_AGAIN_LATER, 'too many connections');
    if (ticket.roomName === null || !isValidRoomName(ticket.roomName)) {
      return refuse(ws, 'BAD_ROOM', 'room names are 1-64 characters of A-Z a-z 0-9 _ -', CLOSE_CODES.BAD_ROOM, 'invalid room name');
    }
    const peer = new Peer(ws, rooms.named(ticket.roomName), limits, Date.now(), ticket);
    peers.add(peer);
    rooms.join(peer);
    ws.on('message', (data, isBinary) => handleMessage(peer, data, isBinary));
    ws.on('pong', () => {
      peer.alive = true;
    });
    ws.on('close', () => removePeer(peer));
    peer.sendHello();
  };

  let port = settings.port;
  // The policy needs the real port, known only once listening; requests cannot arrive before then.
  let admission: Admission | undefined;
  const wss = new WebSocketServer({ noServer: true, maxPayload: settings.maxPayloadBytes, perMessageDeflate: false, clientTracking: false });
  const staticHandler = createStaticHandler(options.staticRoot ?? null);
  const server: Server = createServer({
    headersTimeout: settings.headersTimeoutMs,
    requestTimeout: settings.requestTimeoutMs,
    keepAliveTimeout: settings.keepAliveTimeoutMs,
    connectionsCheckingInterval: settings.connectionsCheckIntervalMs,
  }, (request, response) => admission?.guardRequests(staticHandler)(request, response));
  const guard = guardConnections(server, {
    maxConnections: settings.maxConnections,
    maxConnectionsPerAddress: settings.maxConnectionsPerAddress,
    capLoopback: settings.capLoopbackPerAddress,
    firstByteTimeoutMs: settings.firstByteTimeoutMs,
    sweepIntervalMs: settings.connectionsCheckIntervalMs,
  }, (reason) => refusalLog(`closed a connection: ${reason}`));
  server.on('clientError', (error, socket) => {
    // A client that goes away mid-request (ECONNRESET) or times out is normal, not an error to log.
    const code = (error as NodeJS.ErrnoException).code;
    if (code !== 'ECONNRESET' && code !== 'ERR_HTTP_REQUEST_TIMEOUT') socketErrorLog(`http: ${error.message}`);
    socket.destroy();
  });
  server.on('upgrade', (request: IncomingMessage, socket: Duplex, head: Buffer) => {
    socket.on('error', (error) => {
      // A page closing its socket resets the connection: normal, not worth a log line.
      if ((error as NodeJS.ErrnoException).code !== 'ECONNRESET') socketErrorLog(`upgrade: ${error.message}`);
    });
    const ticket = admission?.admitUpgrade(request, socket) ?? null;
    if (ticket === null) return;
    wss.handleUpgrade(request, socket, head, (ws) => onConnection(ws, ticket));
  });

  const stopHeartbeat = startHeartbeat(peers, settings.heartbeatMs, () => counters.heartbeatTerminations++);

  await new Promise<void>((resolve, reject) => {
    server.once('error', reject);
    server.listen(settings.port, host, () => {
      server.off('error', reject);
      resolve();
    });
  }).catch((error: unknown) => {
    stopHeartbeat();
    guard.stop();
    throw error;
  });
  server.on('error', (error) => log(`server: ${error.message}`));
  port = (server.address() as AddressInfo).port;
  try {
    admission = createAdmission(createHostPolicy({ port, listenHost: host, allowedHosts: options.allowedHosts, allowedOrigins: options.allowedOrigins }), connectSources, refusalLog);
  } catch (error) {
    stopHeartbeat();
    guard.stop();
    await new Promise<void>((resolve) => server.close(() => resolve()));
    throw error;
  }

  let closing: Promise<void> | undefined;
  const close = (): Promise<void> => {
    closing ??= (async () => {
      stopHeartbeat();
      guard.stop();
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
      viewers: rooms.viewerCount,
      publishers: rooms.publisherCount,
      rooms: rooms.size,
      peakBufferedBytes: [...peers].reduce((peak, peer) => Math.max(peak, peer.peakBufferedBytes), peakBufferedOfClosedPeers),
      refusedHosts: admission?.counters.refusedHosts ?? 0,
      refusedOrigins: admission?.counters.refusedOrigins ?? 0,
      refusedConnections: guard.refused,
      silentConnectionsClosed: guard.silentClosed,
      tcpConnections: guard.open,
    }),
    close,
  };
}

/** The options that were given (not undefined), so that spreading them over the defaults keeps every default. */
function definedOnly<T extends object>(options: T): Partial<T> {
  return Object.fromEntries(Object.entries(options).filter(([, value]) => value !== undefined)) as Partial<T>;
}
