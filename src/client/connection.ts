import { CLOSE_CODES } from '../protocol/closeCodes';
import { parseMessageObject } from '../protocol/decodeClientMessage';
import { decodeServerMessage } from '../protocol/decodeServerMessage';
import { encodeMessage } from '../protocol/encodeMessage';
import type { ServerConfig, ServerError, ServerFrame, ServerHello } from '../protocol/messages';
import type { ProtocolError, ProtocolErrorCode } from '../protocol/protocolErrors';
import { PROTOCOL_VERSION } from '../protocol/protocolLimits';
import { type BackoffOptions, backoffDelay, DEFAULT_BACKOFF } from './backoff';
import { type ConnectionState, noFramesAfterMs, OPEN_TIMEOUT_MS } from './connectionState';
import { describeClose } from './describeClose';

/** The part of the browser's WebSocket the connection uses (a fake one in tests). */
export interface WebSocketLike {
  readonly readyState: number;
  onopen: ((event: Event) => void) | null;
  onmessage: ((event: MessageEvent) => void) | null;
  onerror: ((event: Event) => void) | null;
  onclose: ((event: CloseEvent) => void) | null;
  send(data: string): void;
  close(code?: number, reason?: string): void;
}

/** WebSocket.OPEN. */
const OPEN = 1;

/** Clocks, timers, randomness and visibility, injected so the state machine runs in Node tests. */
export interface ConnectionEnvironment {
  createSocket(url: string): WebSocketLike;
  /** Monotonic ms (performance.now()). */
  now(): number;
  setTimer(callback: () => void, ms: number): unknown;
  clearTimer(handle: unknown): void;
  /** Uniform in [0, 1), for the backoff jitter. */
  random(): number;
  /** Calls back when the page becomes visible again; returns an unsubscribe function. */
  onVisible?(callback: () => void): () => void;
}

export interface ConnectionEvents {
  onState?(state: ConnectionState): void;
  /** A decoded frame; `receivedAt` is now() when the message arrived. */
  onFrame?(message: ServerFrame, receivedAt: number): void;
  onHello?(hello: ServerHello): void;
  /** The room's privacy flag changed. */
  onConfig?(config: ServerConfig): void;
  /** The bridge sent an error message (what it refused and why). */
  onServerError?(error: ServerError): void;
  /** The bridge refused this page's config: it may not change the room's privacy. */
  onConfigRefused?(error: ServerError): void;
  /** A message from the bridge could not be decoded; it is dropped. */
  onDecodeError?(error: ProtocolError): void;
}

/** Close codes after which retrying cannot help: the same request would be refused again. */
const PERMANENT_CLOSE_CODES: ReadonlySet<number> = new Set([CLOSE_CODES.BAD_ROOM, CLOSE_CODES.BAD_VERSION]);

/** Errors the bridge sends right before it closes the connection: they are the reason of the close. */
const CLOSING_ERRORS: ReadonlySet<ProtocolErrorCode> = new Set<ProtocolErrorCode>(['BAD_ROOM', 'BAD_VERSION', 'SERVER_FULL', 'TOKEN_REFUSED', 'ROOM_BUSY', 'TOO_MANY_BAD_MESSAGES']);

/** Server message types of protocol 1; others come from a newer bridge and are skipped (docs/protocol.md, Versioning). */
const KNOWN_TYPES: ReadonlySet<string> = new Set(['hello', 'frame', 'config', 'error']);

/** How often the "no sensor frames" watchdog looks, ms. */
const WATCHDOG_MS = 200;

/**
 * The page's connection to the bridge (docs/protocol.md): opens the WebSocket, says hello as a
 * viewer, decodes every message with the protocol's decoder, tracks the state shown to the
 * user, and reconnects after a loss with capped exponential backoff (DEFAULT_BACKOFF) — at
 * once when the page becomes visible again, since a hidden tab's timers are throttled.
 */
export class BridgeConnection {
  readonly url: string;
  private readonly env: ConnectionEnvironment;
  private readonly events: ConnectionEvents;
  private readonly backoff: BackoffOptions;
  private socket: WebSocketLike | null = null;
  private stateValue: ConnectionState = { kind: 'stopped' };
  private attempt = 0;
  private hello: ServerHello | null = null;
  private lastFrameAt: number | null = null;
  private helloAt = 0;
  /** Why the current socket is going away, as told by an error message or our own close. */
  private closeReason: string | null = null;
  /** A config was sent on this connection and not answered yet. */
  private configPending = false;
  /** The bridge refused this connection's config (NOT_ALLOWED). */
  private configRefused = false;
  private retryTimer: unknown = null;
  private openTimer: unknown = null;
  private watchdogTimer: unknown = null;
  private unsubscribeVisible: (() => void) | null = null;

  constructor(url: string, env: ConnectionEnvironment, events: ConnectionEvents = {}, backoff: BackoffOptions = DEFAULT_BACKOFF) {
    this.url = url;
    this.env = env;
    this.events = events;
    this.backoff = backoff;
  }

  get state(): ConnectionState {
    return this.stateValue;
  }

  /** The bridge's hello on the current connection, or null. */
  get serverHello(): ServerHello | null {
    return this.hello;
  }

  /** Opens the connection (no-op when already running). */
  start(): void {
    if (this.stateValue.kind !== 'stopped') return;
    this.attempt = 0;
    this.unsubscribeVisible = this.env.onVisible?.(() => this.retryNow()) ?? null;
    this.open();
  }

  /** Closes the socket for good; no more reconnects. */
  stop(): void {
    this.clearTimers();
    this.unsubscribeVisible?.();
    this.unsubscribeVisible = null;
    const socket = this.socket;
    this.socket = null;
    if (socket !== null) {
      this.detach(socket);
      socket.close(1000, 'page closed');
    }
    this.setState({ kind: 'stopped' });
  }

  /** Skips the remaining backoff wait (the "Retry now" button, the page becoming visible). */
  retryNow(): void {
    if (this.stateValue.kind !== 'disconnected' && this.stateValue.kind !== 'failed') return;
    this.clearTimers();
    this.open();
  }

  /** False once the bridge refused this connection's config (it is not allowed to change privacy). */
  get maySendConfig(): boolean {
    return !this.configRefused;
  }

  /**
   * Sends `{type:'config', privacy}` (docs/protocol.md, Privacy): the room's publisher may, and
   * so may a page on the sensor's own computer for a room fed by the bridge's own source. The
   * hello's `mayConfigure` says which we are; a bridge without that field tells by its answer:
   * a `config` to everyone (onConfig), or NOT_ALLOWED (onConfigRefused), after which this
   * connection sends no more (each refusal counts as a bad message on the bridge).
   *
   * @returns true when sent; false when not connected, not allowed by the hello, or already refused.
   */
  sendPrivacy(privacy: boolean): boolean {
    if (this.socket === null || this.socket.readyState !== OPEN || this.hello === null || this.configRefused || this.hello.mayConfigure === false) return false;
    this.socket.send(encodeMessage({ type: 'config', privacy }));
    this.configPending = true;
    return true;
  }

  private open(): void {
    this.hello = null;
    this.lastFrameAt = null;
    this.configPending = false;
    this.configRefused = false;
    this.closeReason = null;
    this.setState({ kind: 'connecting', url: this.url, attempt: this.attempt });
    let socket: WebSocketLike;
    try {
      socket = this.env.createSocket(this.url);
    } catch (error) {
      // The browser throws synchronously only for a malformed URL or a blocked port: retrying cannot fix that.
      this.setState({ kind: 'failed', url: this.url, reason: `Cannot open ${this.url}: ${error instanceof Error ? error.message : String(error)}. Check the server= address.` });
      return;
    }
    this.socket = socket;
    socket.onopen = () => this.handleOpen(socket);
    socket.onmessage = (event) => this.handleMessage(socket, event.data);
    socket.onerror = () => {
      // The browser says nothing about the cause; the close event that follows carries the code.
      this.closeReason ??= this.hello === null ? `Could not reach the bridge at ${this.url}. Is it running (npm start)?` : 'The connection to the bridge was lost.';
    };
    socket.onclose = (event) => this.handleClose(socket, event.code, event.reason);
    this.openTimer = this.env.setTimer(() => {
      this.openTimer = null;
      if (this.socket !== socket || socket.readyState === OPEN) return;
      this.closeReason = `The bridge at ${this.url} did not answer within ${OPEN_TIMEOUT_MS / 1000} s.`;
      this.detach(socket);
      socket.close();
      this.handleClose(socket, 1006, '');
    }, OPEN_TIMEOUT_MS);
  }

  private handleOpen(socket: WebSocketLike): void {
    if (this.socket !== socket) return;
    this.clearTimer('openTimer');
    socket.send(encodeMessage({ type: 'hello', protocol: PROTOCOL_VERSION, role: 'viewer' }));
    this.scheduleWatchdog();
  }

  private handleMessage(socket: WebSocketLike, data: unknown): void {
    if (this.socket !== socket) return;
    const receivedAt = this.env.now();
    if (typeof data !== 'string') {
      this.events.onDecodeError?.({ code: 'BAD_MESSAGE', message: 'the bridge sent a binary message; the protocol uses JSON text' });
      return;
    }
    const decoded = decodeServerMessage(data);
    if (!decoded.ok) {
      // The protocol asks clients to skip message types they do not know, so a newer bridge can add some.
      const parsed = decoded.error.code === 'BAD_MESSAGE' ? parseMessageObject(data) : null;
      if (parsed?.ok === true && !KNOWN_TYPES.has(parsed.message.type)) {
        console.debug(`hoten: skipped a "${parsed.message.type.slice(0, 32)}" message from the bridge (not in protocol 1)`);
        return;
      }
      this.events.onDecodeError?.(decoded.error);
      return;
    }
    const message = decoded.message;
    switch (message.type) {
      case 'hello':
        this.hello = message;
        this.helloAt = receivedAt;
        // A hello means the bridge accepted us: the next loss starts the backoff afresh.
        this.attempt = 0;
        this.events.onHello?.(message);
        break;
      case 'frame':
        if (this.hello === null) return;
        this.lastFrameAt = receivedAt;
        if (this.stateValue.kind !== 'live') this.setState({ kind: 'live', url: this.url, hello: this.hello });
        this.events.onFrame?.(message, receivedAt);
        break;
      case 'config':
        this.configPending = false;
        if (this.hello !== null) this.hello = { ...this.hello, privacy: message.privacy };
        this.events.onConfig?.(message);
        break;
      case 'error':
        // This page sends only hello and config: a NOT_ALLOWED is the answer to its config.
        if (message.code === 'NOT_ALLOWED' && this.configPending) {
          this.configPending = false;
          this.configRefused = true;
          this.events.onConfigRefused?.(message);
          break;
        }
        if (CLOSING_ERRORS.has(message.code)) this.closeReason = `The bridge refused: ${message.message} (${message.code}).`;
        this.events.onServerError?.(message);
        break;
      default: {
        const unknown: never = message;
        this.events.onDecodeError?.({ code: 'BAD_MESSAGE', message: `unexpected message ${JSON.stringify(unknown)}` });
      }
    }
  }

  private handleClose(socket: WebSocketLike, code: number, reason: string): void {
    if (this.socket !== socket) return;
    this.detach(socket);
    this.socket = null;
    const wasAccepted = this.hello !== null;
    this.hello = null;
    this.clearTimers();
    // 1006 (no close frame) means "unreachable" before the hello, "connection lost" after it.
    const why = this.closeReason ?? (code === 1006 && wasAccepted ? 'The connection to the bridge was lost.' : describeClose(code, reason, this.url));
    if (PERMANENT_CLOSE_CODES.has(code)) {
      this.setState({ kind: 'failed', url: this.url, reason: why });
      return;
    }
    const delay = backoffDelay(this.attempt, this.env.random(), this.backoff);
    const retryAt = this.env.now() + delay;
    this.setState({ kind: 'disconnected', url: this.url, retryAt, attempt: this.attempt, reason: why });
    this.attempt++;
    this.retryTimer = this.env.setTimer(() => {
      this.retryTimer = null;
      this.open();
    }, delay);
  }

  /** Re-checks "no sensor frames" every WATCHDOG_MS while the socket is open. */
  private scheduleWatchdog(): void {
    this.watchdogTimer = this.env.setTimer(() => {
      this.watchdogTimer = null;
      if (this.socket === null) return;
      const now = this.env.now();
      if (this.hello !== null) {
        const since = this.lastFrameAt ?? this.helloAt;
        if (now - since > noFramesAfterMs(this.hello.fps) && this.stateValue.kind !== 'no-frames') {
          this.setState({ kind: 'no-frames', url: this.url, hello: this.hello, lastFrameAt: this.lastFrameAt });
        }
      }
      this.scheduleWatchdog();
    }, WATCHDOG_MS);
  }

  private detach(socket: WebSocketLike): void {
    socket.onopen = null;
    socket.onmessage = null;
    socket.onclose = null;
    // An error listener stays: a late error on a socket we let go must not go unhandled.
    socket.onerror = () => undefined;
  }

  private clearTimer(name: 'retryTimer' | 'openTimer' | 'watchdogTimer'): void {
    if (this[name] !== null) this.env.clearTimer(this[name]);
    this[name] = null;
  }

  private clearTimers(): void {
    this.clearTimer('retryTimer');
    this.clearTimer('openTimer');
    this.clearTimer('watchdogTimer');
  }

  private setState(state: ConnectionState): void {
    this.stateValue = state;
    this.events.onState?.(state);
  }
}
