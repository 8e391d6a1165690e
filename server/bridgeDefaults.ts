import { MAX_PAYLOAD_BYTES } from '../src/protocol/protocolLimits';

/**
 * The bridge's defaults, shared by startBridge (the library) and the command line, so both
 * start the same bridge. Times in ms, sizes in bytes.
 */
export const BRIDGE_DEFAULTS = Object.freeze({
  /** Loopback only: nothing outside this machine can reach the bridge until --host says so. */
  host: '127.0.0.1',
  port: 8080,
  /** WebSocket connections (viewers and publishers) at once. */
  maxViewers: 1000,
  /** TCP connections at once, and from one remote address (a browser opens ~6 per page, OBS a few more). */
  maxConnections: 2000,
  maxConnectionsPerAddress: 128,
  /** Loopback addresses are not capped per address (a reverse proxy on this machine sends every viewer from 127.0.0.1). */
  capLoopbackPerAddress: false,
  /** A connection that sends no byte within this is closed (Node's timeouts never close one). */
  firstByteTimeoutMs: 10_000,
  /** Whole request headers within this (slow-header clients), and the whole request within requestTimeoutMs. */
  headersTimeoutMs: 10_000,
  requestTimeoutMs: 30_000,
  /** An idle keep-alive HTTP connection is closed after this. */
  keepAliveTimeoutMs: 5_000,
  /** How often the timeouts above are checked. */
  connectionsCheckIntervalMs: 1_000,
  maxPayloadBytes: MAX_PAYLOAD_BYTES,
  heartbeatMs: 15_000,
  /** Per-peer socket backlog above which frames are dropped (~100 frames). */
  maxBufferedBytes: 256 * 1024,
  badMessageLimit: 10,
  badMessageWindowMs: 10_000,
  messageRatePerSecond: 100,
  /** Wrong publish tokens from one address within the window before that address must wait. */
  tokenFailureLimit: 5,
  tokenFailureWindowMs: 60_000,
});
