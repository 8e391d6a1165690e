import type { WebSocket } from 'ws';
import { encodeMessage } from '../src/protocol/encodeMessage';
import type { Role } from '../src/protocol/messages';
import type { ProtocolErrorCode } from '../src/protocol/protocolErrors';
import { PROTOCOL_VERSION } from '../src/protocol/protocolLimits';
import type { Room } from './Room';

/** A closing peer that has not finished the close handshake after this long is terminated, ms. */
export const CLOSE_GRACE_MS = 2000;

/** Per-connection limits (see BridgeOptions for defaults and units). */
export interface PeerLimits {
  /** Bytes buffered for a peer above which new frames are dropped instead of queued. */
  maxBufferedBytes: number;
  /** Bad messages within badMessageWindowMs that close the connection. */
  badMessageLimit: number;
  badMessageWindowMs: number;
  /** Sustained messages per second a client may send (token bucket of the same depth). */
  messageRatePerSecond: number;
}

/** Where a connection comes from, as its admission found it. */
export interface PeerOrigin {
  /** On the bridge's own machine (loopback, no proxy): the person at the sensor. */
  local: boolean;
  /** The page was served by this bridge, or the client is no web page. */
  ownPage: boolean;
  /** Remote address (plain IPv4 for IPv4-mapped). */
  address: string;
  /** The browser's Origin header, if any. */
  origin: string | undefined;
}

const REMOTE_CLIENT: PeerOrigin = Object.freeze({ local: false, ownPage: false, address: '', origin: undefined });

/**
 * One WebSocket connection: its room and role, heartbeat flag, abuse accounting and the
 * bounded send used for frames. Frames are never queued in the bridge: when more than
 * maxBufferedBytes wait in the socket already, the new frame is dropped and counted, so a
 * slow viewer gets the newest frame as soon as it catches up and never grows memory.
 */
export class Peer {
  readonly ws: WebSocket;
  readonly room: Room;
  role: Role = 'viewer';
  helloReceived = false;
  /** Set by a pong, cleared by each heartbeat ping; still false at the next beat means dead. */
  alive = true;
  /** The bridge has started closing this connection; further messages are ignored. */
  closing = false;
  framesSent = 0;
  droppedFrames = 0;
  /** Largest socket backlog seen right after sending a frame, bytes (bounded by maxBufferedBytes + one frame). */
  peakBufferedBytes = 0;
  private readonly limits: PeerLimits;
  private readonly badMessageTimes: number[] = [];
  private messageTokens: number;
  private tokensUpdatedAt: number;

  /** Where the connection comes from (see UpgradeTicket): decides who may switch privacy. */
  readonly from: PeerOrigin;

  constructor(ws: WebSocket, room: Room, limits: PeerLimits, now: number, from: PeerOrigin = REMOTE_CLIENT) {
    this.ws = ws;
    this.from = from;
    this.room = room;
    this.limits = limits;
    this.messageTokens = limits.messageRatePerSecond;
    this.tokensUpdatedAt = now;
  }

  /** Sends one serialised frame unless the socket is backed up ('dropped', counted) or no longer open ('closed'). */
  sendFrame(data: Buffer): 'sent' | 'dropped' | 'closed' {
    if (this.closing || this.ws.readyState !== this.ws.OPEN) return 'closed';
    if (this.ws.bufferedAmount > this.limits.maxBufferedBytes) {
      this.droppedFrames++;
      return 'dropped';
    }
    this.ws.send(data, { binary: false });
    this.framesSent++;
    const buffered = this.ws.bufferedAmount;
    if (buffered > this.peakBufferedBytes) this.peakBufferedBytes = buffered;
    return 'sent';
  }

  /**
   * Sends a control message unless the socket is backed up. State messages (hello, config)
   * may use twice the frame backlog, so a slow viewer still learns that privacy changed;
   * error replies use the frame limit, so a client flooding bad messages cannot grow it.
   */
  sendControl(text: string, kind: 'state' | 'error' = 'state'): void {
    const limit = kind === 'state' ? 2 * this.limits.maxBufferedBytes : this.limits.maxBufferedBytes;
    if (this.ws.readyState !== this.ws.OPEN || this.ws.bufferedAmount > limit) return;
    this.ws.send(text);
  }

  /** Sends `{type:'error', code, message}`. */
  sendError(code: ProtocolErrorCode, message: string): void {
    this.sendControl(encodeMessage({ type: 'error', code, message }), 'error');
  }

  /**
   * Whether this peer may send config (the room's privacy): the room's publisher, or a page
   * that the bridge served, open on the bridge's own machine, watching a room fed by the
   * bridge's own source (the privacy switch at the sensor).
   */
  get mayConfigure(): boolean {
    return this.role === 'publisher' || (this.from.local && this.from.ownPage && this.room.localSource !== null);
  }

  /** Where a config from this peer was made, for the rule that privacy is lifted only where it was set, and for the log. */
  get configPlace(): string {
    return this.role === 'publisher' ? `the publisher at ${this.from.address || 'an unknown address'}` : "a page on the sensor's computer";
  }

  /** Sends the hello describing this peer's role and room. */
  sendHello(): void {
    const room = this.room;
    const info = room.sourceInfo;
    this.sendControl(encodeMessage({ type: 'hello', protocol: PROTOCOL_VERSION, role: this.role, room: room.name, privacy: room.privacy, fps: info.fps, source: info.source, mayConfigure: this.mayConfigure }));
  }

  /** Starts the close handshake with `code` and `reason`; terminates the socket if the client does not finish it. */
  close(code: number, reason: string): void {
    if (this.closing) return;
    // A closing peer gets no more frames (sendFrame answers 'closed', which is not counted as dropping).
    this.closing = true;
    this.ws.close(code, reason);
    setTimeout(() => this.ws.terminate(), CLOSE_GRACE_MS).unref();
  }

  /** Takes one message from the rate budget; false when the client sends too fast. `now` in ms. */
  takeMessageToken(now: number): boolean {
    const rate = this.limits.messageRatePerSecond;
    this.messageTokens = Math.min(rate, this.messageTokens + ((now - this.tokensUpdatedAt) * rate) / 1000);
    this.tokensUpdatedAt = now;
    if (this.messageTokens < 1) return false;
    this.messageTokens -= 1;
    return true;
  }

  /** Counts a bad message; true when badMessageLimit were seen within the window. `now` in ms. */
  noteBadMessage(now: number): boolean {
    const times = this.badMessageTimes;
    times.push(now);
    if (times.length > this.limits.badMessageLimit) times.shift();
    return times.length >= this.limits.badMessageLimit && now - times[0] <= this.limits.badMessageWindowMs;
  }
}
