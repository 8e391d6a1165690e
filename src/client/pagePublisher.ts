import { CLOSE_CODES } from '../protocol/closeCodes';
import { decodeServerMessage } from '../protocol/decodeServerMessage';
import { encodeClientFrameMessage, encodeMessage } from '../protocol/encodeMessage';
import type { ClientHello } from '../protocol/messages';
import { PROTOCOL_VERSION } from '../protocol/protocolLimits';
import type { RecordedFrame } from '../recording/recordingTypes';
import { backoffDelay } from './backoff';
import type { ConnectionEnvironment, WebSocketLike } from './connection';

/** What the publisher is doing, for the status line. */
export type PublisherState =
  | { readonly kind: 'connecting' }
  | { readonly kind: 'publishing'; readonly room: string }
  /** The bridge said no (no token, wrong token, room taken): retrying would not help. */
  | { readonly kind: 'refused'; readonly reason: string }
  | { readonly kind: 'retrying'; readonly reason: string; readonly inMs: number }
  | { readonly kind: 'stopped' };

export interface PagePublisherOptions {
  /** The bridge's publish token, when this page is not on the bridge's own machine. */
  readonly token?: string;
  /** Frames per second announced in the hello (the source's rate, roughly). */
  readonly fps: number;
  /** What the frames come from, for the bridge's log and its viewers' hello. */
  readonly source: string;
}

/** Close codes after which the page does not try again: the bridge refused this publisher for a reason the page cannot change. */
const FINAL_CLOSES = new Set<number>([CLOSE_CODES.TOKEN_REFUSED, CLOSE_CODES.ROOM_BUSY, CLOSE_CODES.BAD_ROOM, CLOSE_CODES.BAD_VERSION]);

/**
 * Sends a source in the page's frames (the camera's, after privacy) to a bridge room as its
 * publisher, so that other viewers (OBS elsewhere, a second screen) see the same avatar. A page
 * the bridge served on its own machine needs no token; any other needs the bridge's
 * `--publish-token`. Frames are only sent while publishing; a lost connection is retried with
 * backoff, a refusal (token, room taken) is final and says why. Never throws.
 */
export class PagePublisher {
  private readonly url: string;
  private readonly env: ConnectionEnvironment;
  private readonly options: PagePublisherOptions;
  private readonly onState: (state: PublisherState) => void;
  private socket: WebSocketLike | null = null;
  private publishing = false;
  private attempt = 0;
  private lastError = '';
  private stopped = false;
  private retryTimer: unknown = null;
  /** Frames sent since publishing began. */
  sent = 0;

  constructor(url: string, env: ConnectionEnvironment, options: PagePublisherOptions, onState: (state: PublisherState) => void) {
    this.url = url;
    this.env = env;
    this.options = options;
    this.onState = onState;
  }

  start(): void {
    this.stopped = false;
    this.open();
  }

  stop(): void {
    this.stopped = true;
    if (this.retryTimer !== null) this.env.clearTimer(this.retryTimer);
    this.retryTimer = null;
    const socket = this.socket;
    this.socket = null;
    this.publishing = false;
    if (socket !== null) {
      socket.onclose = null;
      socket.close(1000, 'page closed');
    }
    this.onState({ kind: 'stopped' });
  }

  /** Sends one frame when publishing (dropped otherwise: the bridge would refuse it). */
  send(frame: RecordedFrame): void {
    if (!this.publishing || this.socket === null || this.socket.readyState !== 1) return;
    this.socket.send(encodeClientFrameMessage(frame));
    this.sent++;
  }

  private open(): void {
    this.onState({ kind: 'connecting' });
    let socket: WebSocketLike;
    try {
      socket = this.env.createSocket(this.url);
    } catch (error) {
      this.onState({ kind: 'refused', reason: `Cannot open ${this.url}: ${error instanceof Error ? error.message : String(error)}.` });
      return;
    }
    this.socket = socket;
    this.lastError = '';
    socket.onopen = () => {
      const hello: ClientHello = { type: 'hello', protocol: PROTOCOL_VERSION, role: 'publisher', fps: this.options.fps, source: this.options.source };
      if (this.options.token !== undefined) hello.token = this.options.token;
      socket.send(encodeMessage(hello));
    };
    socket.onmessage = (event) => {
      if (typeof event.data !== 'string') return;
      const decoded = decodeServerMessage(event.data);
      if (!decoded.ok) return;
      const message = decoded.message;
      if (message.type === 'hello' && message.role === 'publisher') {
        this.publishing = true;
        this.attempt = 0;
        this.onState({ kind: 'publishing', room: message.room });
      } else if (message.type === 'error') {
        this.lastError = `${message.message} (${message.code})`;
      }
    };
    socket.onerror = () => {
      // 'close' follows with the code.
    };
    socket.onclose = (event) => {
      this.socket = null;
      this.publishing = false;
      if (this.stopped) return;
      const reason = this.lastError !== '' ? `The bridge refused to take this page's frames: ${this.lastError}.` : `The connection to the bridge closed (${event.code}${event.reason ? `, ${event.reason}` : ''}).`;
      if (FINAL_CLOSES.has(event.code)) {
        this.onState({ kind: 'refused', reason });
        return;
      }
      const inMs = backoffDelay(this.attempt++, this.env.random());
      this.onState({ kind: 'retrying', reason, inMs });
      this.retryTimer = this.env.setTimer(() => {
        this.retryTimer = null;
        if (!this.stopped) this.open();
      }, inMs);
    };
  }
}
