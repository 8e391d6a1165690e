import type { ConnectionEnvironment, WebSocketLike } from '../../src/client/connection';

/** A WebSocket the test drives: open(), message(), close(); sent texts are recorded. */
export class FakeSocket implements WebSocketLike {
  readyState = 0;
  onopen: WebSocketLike['onopen'] = null;
  onmessage: WebSocketLike['onmessage'] = null;
  onerror: WebSocketLike['onerror'] = null;
  onclose: WebSocketLike['onclose'] = null;
  readonly sent: string[] = [];
  closedWith: { code?: number; reason?: string } | null = null;
  readonly url: string;

  constructor(url: string) {
    this.url = url;
  }

  send(data: string): void {
    if (this.readyState !== 1) throw new Error('FakeSocket: send while not open');
    this.sent.push(data);
  }

  close(code?: number, reason?: string): void {
    this.closedWith = { code, reason };
    this.readyState = 3;
  }

  open(): void {
    this.readyState = 1;
    this.onopen?.({} as Event);
  }

  message(value: unknown): void {
    this.onmessage?.({ data: typeof value === 'string' ? value : JSON.stringify(value) } as MessageEvent);
  }

  error(): void {
    this.onerror?.({} as Event);
  }

  /** The far end closes (or the network drops: code 1006). */
  remoteClose(code: number, reason = ''): void {
    this.readyState = 3;
    this.onclose?.({ code, reason } as CloseEvent);
  }
}

interface Timer {
  due: number;
  callback: () => void;
  id: number;
}

/** Manual clock and timers; advance() runs due timers in order. */
export class FakeEnvironment implements ConnectionEnvironment {
  time = 0;
  randomValue = 0;
  readonly sockets: FakeSocket[] = [];
  private timers: Timer[] = [];
  private nextId = 1;
  private visibleListeners = new Set<() => void>();

  createSocket(url: string): WebSocketLike {
    const socket = new FakeSocket(url);
    this.sockets.push(socket);
    return socket;
  }

  get socket(): FakeSocket {
    return this.sockets[this.sockets.length - 1];
  }

  now(): number {
    return this.time;
  }

  setTimer(callback: () => void, ms: number): unknown {
    const timer = { due: this.time + ms, callback, id: this.nextId++ };
    this.timers.push(timer);
    return timer.id;
  }

  clearTimer(handle: unknown): void {
    this.timers = this.timers.filter((timer) => timer.id !== handle);
  }

  random(): number {
    return this.randomValue;
  }

  onVisible(callback: () => void): () => void {
    this.visibleListeners.add(callback);
    return () => this.visibleListeners.delete(callback);
  }

  becomeVisible(): void {
    for (const listener of this.visibleListeners) listener();
  }

  get visibilityListeners(): number {
    return this.visibleListeners.size;
  }

  /** Moves the clock forward by `ms`, running every timer that falls due on the way. */
  advance(ms: number): void {
    const end = this.time + ms;
    for (;;) {
      const next = this.timers.filter((timer) => timer.due <= end).sort((a, b) => a.due - b.due || a.id - b.id)[0];
      if (next === undefined) break;
      this.timers = this.timers.filter((timer) => timer !== next);
      this.time = next.due;
      next.callback();
    }
    this.time = end;
  }

  get pendingTimers(): number {
    return this.timers.length;
  }
}
